/*
 * file_write.h - the one way the lab writes a file: PNGs (png.c), the C
 * export (export_c.c) and the golden failure page (golden.c).
 *
 * Conventions, as in the rest of core and in stb: a function returns false
 * on failure and leaves a one-line reason in err that names the path and
 * what went wrong ("cannot write 'x.png': No space left on device"); it
 * never prints, exits or aborts.  Control bytes of a path are shown as '?'
 * so that the reason stays one line.  When fail is not NULL it says which
 * kind of failure it was, so that the caller picks the exit status:
 *
 *   SL_WRITE_BAD_INPUT  the name can never be written as an output file:
 *                       empty, a directory, a block device   (exit 2)
 *   SL_WRITE_RUNTIME    the name is fine, writing it failed here and now:
 *                       a missing directory, a read-only file, a full disk,
 *                       a failing emit callback              (exit 1)
 *
 * What each target gets:
 *   - A regular file, or a name that does not exist yet: the content goes to
 *     a temporary file in the same directory (mkstemp, then fchmod to
 *     0666 & ~umask, the mode open(2) would have given it), which is
 *     flushed, fsync'ed, closed and renamed over the target.  rename(2) is
 *     atomic only within one file system, hence the same directory.  On any
 *     failure the temporary file is unlinked and the target is untouched:
 *     never half-written, never clobbered.  Without the fsync a crash soon
 *     after the rename can leave an empty file on some file systems (ext4
 *     with delalloc), the very thing the rename is there to avoid.
 *   - A regular file that nobody may write (no write bit in its mode, or
 *     access(W_OK) refuses it): refused (runtime).  rename(2) would replace
 *     it needing only the directory's permission, and root passes access().
 *   - A symbolic link, or a chain of them, dangling or not: followed to the
 *     name it finally points to, which is written as above in *that* name's
 *     directory (its directory must exist).  The link stays a link.
 *   - An existing character device, FIFO or socket: opened O_WRONLY and
 *     written in place, no temporary file and no rename, so that
 *     `-o /dev/stdout | display -` and a named pipe work.  Not atomic: a
 *     failure midway leaves what was already written (a pipe cannot take
 *     bytes back).  Opening a FIFO waits for its reader, as open(2) does.
 *   - "-": standard output (fd 1), written in place like a FIFO; stdout's
 *     own buffer is flushed first so that the bytes stay in order.
 *   - A directory (or a name ending in '/') or a block device: refused (bad
 *     input), nothing created.
 */
#ifndef SHADING_FILE_WRITE_H
#define SHADING_FILE_WRITE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

typedef enum sl_write_fail {
    SL_WRITE_OK = 0,    /* no failure */
    SL_WRITE_BAD_INPUT, /* exit 2: the name itself is wrong */
    SL_WRITE_RUNTIME,   /* exit 1: the write failed */
} sl_write_fail;

/* Writes the whole content into f (a binary stream; a temporary file or
 * the device).  Return false to abandon the write, with a reason in err
 * without the path (sl_write_file adds "cannot write 'PATH': "); with err
 * left empty the reason is errno as it was when emit returned (so a failed
 * fwrite can simply return false).  Return true and sl_write_file still
 * checks ferror(f), fflush and fsync: an emitter may ignore fwrite's
 * result. */
typedef bool (*sl_write_emit)(FILE *f, void *ctx, char *err, size_t errlen);

/* Writes path through emit, as the opening comment says.  fail may be
 * NULL; it is SL_WRITE_OK on success. */
bool sl_write_file(const char *path, sl_write_emit emit, void *ctx, sl_write_fail *fail,
                   char *err, size_t errlen);

/* sl_write_file with size bytes of data as the content. */
bool sl_write_bytes(const char *path, const void *data, size_t size, sl_write_fail *fail,
                    char *err, size_t errlen);

/* Everything sl_write_file checks before it creates or opens anything:
 * the name, what it is (following links), that a new file's directory
 * exists, a read-only target.  Creates nothing and never opens the target
 * (a FIFO would wait for its reader), so a front end can refuse an output
 * before it does the work (exit 2 or 1 at once, not after the render).
 * The write itself may still fail. */
bool sl_write_check(const char *path, sl_write_fail *fail, char *err, size_t errlen);

/* True when path would be written in place rather than replaced: "-" or
 * an existing character device, FIFO or socket (links followed).  Such a
 * target has no name to judge a format by (-o /dev/stdout, a named pipe),
 * so a front end that checks a file name's suffix exempts it. */
bool sl_write_in_place(const char *path);

/* The exit status for a failure kind: 0 for SL_WRITE_OK, 2 for bad input,
 * 1 for a runtime failure. */
int sl_write_exit_status(sl_write_fail fail);

#endif
