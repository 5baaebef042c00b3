/* file.h - the file calls the writer (core/image/file_write.c) needs,
 * behind one header: file_posix.c (stat, mkstemp, fsync, rename) or
 * file_win32.c (_stat, _open, _commit, MoveFileExA), chosen by the build
 * (CMakeLists.txt, the os layer).  Each int function returns 0, or -1 with
 * errno set, as POSIX calls do; each pointer function NULL with errno set.
 *
 * Windows, against POSIX: no links (lstat is stat), no FIFOs or sockets
 * (NUL and CON are character devices), no umask to honour, and a rename
 * that must be told to replace an existing file (msvcrt's rename refuses).
 *
 * SHADING_OS_FAIL=open|write|fsync|rename in the environment makes that
 * step of writing a new file fail with EIO (write: the stream refuses every
 * byte, EBADF), on both platforms: the writer's failure tests use it, since no
 * real disk fails on cue. */
#ifndef SHADING_OS_FILE_H
#define SHADING_OS_FILE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

typedef enum sl_os_kind {
    SL_OS_REGULAR,   /* a file */
    SL_OS_DIRECTORY, /* a directory */
    SL_OS_STREAM,    /* a character device, FIFO or socket: written in place */
    SL_OS_LINK,      /* a symbolic link (sl_os_lstat only) */
    SL_OS_OTHER,     /* a block device or anything else */
} sl_os_kind;

typedef struct sl_os_info {
    sl_os_kind kind;
    bool write_bits; /* some write permission bit is set (Windows: not read-only) */
    size_t size;     /* a link's target length, 0 when the system does not say */
} sl_os_info;

/* What path is, links followed; -1 with errno ENOENT when it is missing. */
int sl_os_stat(const char *path, sl_os_info *info);

/* What path is itself: SL_OS_LINK for a link. */
int sl_os_lstat(const char *path, sl_os_info *info);

/* The text of the link at path, as stored (malloc'ed). */
char *sl_os_readlink(const char *path, size_t size_hint);

/* path made absolute, links resolved (malloc'ed); path must exist. */
char *sl_os_realpath(const char *path);

/* True when this process may write path (access(W_OK)). */
bool sl_os_can_write(const char *path);

/* Creates a new file whose name is name with its last six X's replaced
 * (name is changed in place) and opens it for binary writing. */
FILE *sl_os_create_temp(char *name);

/* Gives a file made by sl_os_create_temp the mode a plain open(2) would
 * (0666 less the umask); nothing to do on Windows. */
int sl_os_set_new_mode(FILE *f);

/* Sends f's written data to the disk (fsync, FlushFileBuffers); EINVAL
 * when the file system has no such call.  Flush f first. */
int sl_os_sync(FILE *f);

/* Renames from onto to, replacing to when it exists, atomically where the
 * system can (both in one directory). */
int sl_os_rename_over(const char *from, const char *to);

/* Removes the file at path. */
int sl_os_remove(const char *path);

/* Opens an existing device or FIFO for writing in place. */
FILE *sl_os_open_stream(const char *path);

/* A binary stream of its own on standard output (fd 1). */
FILE *sl_os_dup_stdout(void);

/* Creates path as a new empty file (O_CREAT | O_EXCL): -1 with errno
 * EEXIST when something has the name already. */
int sl_os_create_new(const char *path);

/* The working directory into buf (len bytes); -1 when it does not fit. */
int sl_os_getcwd(char *buf, size_t len);

/* Best effort: makes a rename in dir durable (fsync of the directory on
 * POSIX; NTFS journals its directories itself). */
void sl_os_sync_dir(const char *dir);

#endif
