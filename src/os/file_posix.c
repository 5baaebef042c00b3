/* file_posix.c - file.h on POSIX. */
/* realpath(3) and fchmod are XSI in glibc's headers (POSIX.1-2008 has
 * realpath in base, the build's _POSIX_C_SOURCE alone does not declare it). */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#include "os/file.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "os/fault.h"

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

static void fill(const struct stat *st, sl_os_info *info)
{
    const mode_t m = st->st_mode;
    info->kind = S_ISLNK(m)   ? SL_OS_LINK
                 : S_ISREG(m) ? SL_OS_REGULAR
                 : S_ISDIR(m) ? SL_OS_DIRECTORY
                 : S_ISCHR(m) || S_ISFIFO(m) || S_ISSOCK(m) ? SL_OS_STREAM
                                                            : SL_OS_OTHER;
    info->write_bits = (m & (S_IWUSR | S_IWGRP | S_IWOTH)) != 0;
    info->size = st->st_size > 0 ? (size_t)st->st_size : 0;
}

int sl_os_stat(const char *path, sl_os_info *info)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return -1;
    fill(&st, info);
    return 0;
}

int sl_os_lstat(const char *path, sl_os_info *info)
{
    struct stat st;
    if (lstat(path, &st) != 0)
        return -1;
    fill(&st, info);
    return 0;
}

char *sl_os_readlink(const char *path, size_t size_hint)
{
    size_t cap = size_hint > 0 ? size_hint + 1 : 256;
    for (;;) {
        char *buf = malloc(cap);
        ssize_t n;
        if (!buf)
            return NULL;
        n = readlink(path, buf, cap);
        if (n < 0) {
            free(buf);
            return NULL;
        }
        if ((size_t)n < cap) {
            buf[n] = '\0';
            return buf;
        }
        /* The link changed size since lstat (or /proc's report 0): retry. */
        free(buf);
        if (cap > (size_t)PATH_MAX * 4) {
            errno = ENAMETOOLONG;
            return NULL;
        }
        cap *= 2;
    }
}

char *sl_os_realpath(const char *path)
{
    return realpath(path, NULL);
}

bool sl_os_can_write(const char *path)
{
    return access(path, W_OK) == 0;
}

FILE *sl_os_create_temp(char *name)
{
    int fd;
    FILE *f;
    if (sl_os_fault("open"))
        return NULL;
    fd = mkstemp(name);
    if (fd < 0)
        return NULL;
    if (sl_os_fault("write")) {
        /* A stream on the file that takes no byte: every write fails. */
        f = fdopen(fd, "rb");
        errno = EIO;
    } else {
        f = fdopen(fd, "wb");
    }
    if (!f) {
        int e = errno;
        close(fd);
        unlink(name);
        errno = e;
    }
    return f;
}

/* mkstemp creates mode 0600; the file should get what open(2) would give
 * it.  umask(2) can only be read by setting it, which races with threads
 * creating files meanwhile, so Linux's /proc/self/status (Umask: field,
 * since 4.7) is asked first. */
static mode_t current_umask(void)
{
    FILE *f = fopen("/proc/self/status", "r");
    char line[256];
    mode_t mask;

    if (f) {
        while (fgets(line, sizeof line, f)) {
            unsigned int m;
            if (sscanf(line, "Umask: %o", &m) == 1) {
                fclose(f);
                return (mode_t)(m & 0777);
            }
        }
        fclose(f);
    }
    mask = umask(022);
    umask(mask);
    return mask;
}

int sl_os_set_new_mode(FILE *f)
{
    return fchmod(fileno(f), 0666 & ~current_umask());
}

int sl_os_sync(FILE *f)
{
    if (sl_os_fault("fsync"))
        return -1;
    return fsync(fileno(f));
}

int sl_os_rename_over(const char *from, const char *to)
{
    if (sl_os_fault("rename"))
        return -1;
    return rename(from, to);
}

int sl_os_remove(const char *path)
{
    return unlink(path);
}

/* A binary stream on fd (closed when that fails), NULL for fd < 0. */
static FILE *stream_on(int fd)
{
    FILE *f;
    if (fd < 0)
        return NULL;
    f = fdopen(fd, "wb");
    if (!f) {
        int e = errno;
        close(fd);
        errno = e;
    }
    return f;
}

FILE *sl_os_open_stream(const char *path)
{
    return stream_on(open(path, O_WRONLY | O_NOCTTY | O_CLOEXEC));
}

FILE *sl_os_dup_stdout(void)
{
    return stream_on(dup(STDOUT_FILENO));
}

int sl_os_create_new(const char *path)
{
    int fd = open(path, O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd < 0)
        return -1;
    close(fd);
    return 0;
}

int sl_os_getcwd(char *buf, size_t len)
{
    return getcwd(buf, len) ? 0 : -1;
}

void sl_os_sync_dir(const char *dir)
{
    int fd = open(dir, O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
        (void)fsync(fd);
        close(fd);
    }
}
