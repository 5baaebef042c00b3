/* shot.c - screenshot names (see shot.h). */
#include "core/image/shot.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "os/file.h"
#include "os/path.h"

bool sl_shot_reserve(sl_shot *s, char *err, size_t errlen)
{
    int r = -1;
    for (int i = 1; i <= SL_SHOT_MAX && r < 0; i++) {
        snprintf(s->name, sizeof s->name, "lab-%04d.png", i);
        r = sl_os_create_new(s->name);
        if (r < 0 && errno != EEXIST)
            break;
    }
    if (r < 0) {
        snprintf(err, errlen, "no free name lab-NNNN.png in the working directory (%s)",
                 strerror(errno));
        return false;
    }
    snprintf(s->ini, sizeof s->ini, "%.8s.ini", s->name);
    char cwd[PATH_MAX];
    if (sl_os_getcwd(cwd, sizeof cwd) != 0)
        snprintf(cwd, sizeof cwd, ".");
    size_t n = strlen(cwd);
    if (n + 1 + strlen(s->name) + 1 > sizeof s->path)
        n = sizeof s->path - strlen(s->name) - 2;
    memcpy(s->path, cwd, n);
    /* A root ("/", the page's working directory, or "C:\") ends in its
     * separator already. */
    if (n == 0 || (s->path[n - 1] != '/' && s->path[n - 1] != SL_PATH_SEP))
        s->path[n++] = SL_PATH_SEP;
    memcpy(s->path + n, s->name, strlen(s->name) + 1);
    return true;
}

void sl_shot_release(const sl_shot *s)
{
    sl_os_remove(s->name);
}
