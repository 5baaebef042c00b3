/*
 * shot.h - the window's screenshot names (no GL): the first free
 * lab-NNNN.png of the working directory, reserved so that no file is ever
 * overwritten, with the state's lab-NNNN.ini beside it and the absolute
 * path the HUD and stdout show.
 */
#ifndef SHADING_SHOT_H
#define SHADING_SHOT_H

#include <limits.h>
#include <stdbool.h>
#include <stddef.h>

#define SL_SHOT_MAX 9999 /* lab-0001.png ... lab-9999.png */

typedef struct sl_shot {
    char name[16];              /* "lab-0002.png", in the working directory */
    char ini[16];               /* "lab-0002.ini" */
    char path[PATH_MAX + 16];   /* the PNG's absolute path */
} sl_shot;

/* Reserves the first lab-NNNN.png that does not exist by creating it
 * empty (O_EXCL: another lab's, or an earlier run's, is never taken), for
 * the caller to write through file_write.h.  False with a reason when no
 * name is free or the directory cannot be written. */
bool sl_shot_reserve(sl_shot *s, char *err, size_t errlen);
/* Removes the reserved name after a failed write. */
void sl_shot_release(const sl_shot *s);

#endif
