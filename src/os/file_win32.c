/* file_win32.c - file.h on Windows (msvcrt and kernel32). */
#include "os/file.h"

#include <errno.h>
#include <direct.h>
#include <fcntl.h>
#include <io.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <windows.h>

#include "os/fault.h"

int sl_os_stat(const char *path, sl_os_info *info)
{
    struct _stat64 st;
    if (_stat64(path, &st) != 0)
        return -1;
    const unsigned m = (unsigned)st.st_mode & _S_IFMT;
    info->kind = m == _S_IFREG   ? SL_OS_REGULAR
                 : m == _S_IFDIR ? SL_OS_DIRECTORY
                 : m == _S_IFCHR || m == _S_IFIFO ? SL_OS_STREAM
                                                  : SL_OS_OTHER;
    info->write_bits = (st.st_mode & _S_IWRITE) != 0;
    info->size = 0;
    return 0;
}

int sl_os_lstat(const char *path, sl_os_info *info)
{
    /* A student's folders hold no links the writer must keep as links. */
    return sl_os_stat(path, info);
}

char *sl_os_readlink(const char *path, size_t size_hint)
{
    (void)path;
    (void)size_hint;
    errno = EINVAL; /* readlink(2) on a name that is no link */
    return NULL;
}

char *sl_os_realpath(const char *path)
{
    if (_access(path, 0) != 0)
        return NULL;
    return _fullpath(NULL, path, 0);
}

bool sl_os_can_write(const char *path)
{
    return _access(path, 2) == 0;
}

FILE *sl_os_create_temp(char *name)
{
    const size_t n = strlen(name);
    char *x = n >= 6 ? name + n - 6 : name;
    /* mkstemp's loop: a fresh name made of the process, a counter and the
     * clock, created with O_EXCL until one was free. */
    unsigned seed = (unsigned)GetCurrentProcessId() * 2654435761u ^ (unsigned)GetTickCount();
    static const char digits[] = "abcdefghijklmnopqrstuvwxyz0123456789";
    if (sl_os_fault("open"))
        return NULL;
    for (int attempt = 0; attempt < 100; attempt++) {
        unsigned v = seed + (unsigned)attempt * 7919u;
        for (int i = 0; i < 6; i++, v /= 36)
            x[i] = digits[v % 36];
        int fd = _open(name, _O_WRONLY | _O_CREAT | _O_EXCL | _O_BINARY, _S_IREAD | _S_IWRITE);
        if (fd < 0) {
            if (errno == EEXIST)
                continue;
            return NULL;
        }
        /* "write": a stream on the file that takes no byte. */
        const bool refuse = sl_os_fault("write");
        FILE *f = _fdopen(fd, refuse ? "rb" : "wb");
        if (!f) {
            int e = errno;
            _close(fd);
            _unlink(name);
            errno = e;
        } else if (refuse) {
            errno = EIO;
        }
        return f;
    }
    errno = EEXIST;
    return NULL;
}

int sl_os_set_new_mode(FILE *f)
{
    (void)f;
    return 0;
}

int sl_os_sync(FILE *f)
{
    if (sl_os_fault("fsync"))
        return -1;
    return _commit(_fileno(f));
}

/* The errno a failed MoveFileExA stands for. */
static int errno_of(DWORD e)
{
    switch (e) {
    case ERROR_FILE_NOT_FOUND:
    case ERROR_PATH_NOT_FOUND:
        return ENOENT;
    case ERROR_ACCESS_DENIED:
    case ERROR_SHARING_VIOLATION:
    case ERROR_LOCK_VIOLATION:
        return EACCES;
    case ERROR_NOT_SAME_DEVICE:
        return EXDEV;
    case ERROR_DISK_FULL:
    case ERROR_HANDLE_DISK_FULL:
        return ENOSPC;
    case ERROR_WRITE_PROTECT:
        return EROFS;
    default:
        return EIO;
    }
}

int sl_os_rename_over(const char *from, const char *to)
{
    if (sl_os_fault("rename"))
        return -1;
    /* msvcrt's rename refuses an existing target: MoveFileExA replaces. */
    if (!MoveFileExA(from, to, MOVEFILE_REPLACE_EXISTING | MOVEFILE_WRITE_THROUGH)) {
        errno = errno_of(GetLastError());
        return -1;
    }
    return 0;
}

int sl_os_remove(const char *path)
{
    return _unlink(path);
}

FILE *sl_os_open_stream(const char *path)
{
    return fopen(path, "wb");
}

FILE *sl_os_dup_stdout(void)
{
    int fd = _dup(1);
    FILE *f;
    if (fd < 0)
        return NULL;
    _setmode(fd, _O_BINARY); /* a PNG's "\n" bytes must stay one byte */
    f = _fdopen(fd, "wb");
    if (!f) {
        int e = errno;
        _close(fd);
        errno = e;
    }
    return f;
}

int sl_os_create_new(const char *path)
{
    int fd = _open(path, _O_WRONLY | _O_CREAT | _O_EXCL | _O_BINARY, _S_IREAD | _S_IWRITE);
    if (fd < 0)
        return -1;
    _close(fd);
    return 0;
}

int sl_os_getcwd(char *buf, size_t len)
{
    return len <= INT_MAX && _getcwd(buf, (int)len) ? 0 : -1;
}

void sl_os_sync_dir(const char *dir)
{
    (void)dir;
}
