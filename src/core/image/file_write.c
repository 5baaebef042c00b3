/* file_write.c - atomic file writes (see file_write.h).  Over 500 lines:
 * each kind of target (a file, a chain of links, a FIFO or device, "-")
 * has its own path and failure handling under one contract. */

#include "core/image/file_write.h"

#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "os/file.h"
#include "os/path.h"

#ifndef NAME_MAX
#define NAME_MAX 255
#endif

/* Symlinks followed before giving up with ELOOP: Linux's own limit. */
#define MAX_LINK_HOPS 40
/* The longest stretch of a path quoted in a message: keeps the reason in
 * the buffer and the message one readable line. */
#define QUOTE_MAX 240

enum target_kind {
    TARGET_REPLACE, /* regular file or new name: temporary file + rename */
    TARGET_STREAM,  /* character device, FIFO, socket: written in place */
    TARGET_STDOUT,  /* "-" */
};

struct target {
    const char *path; /* as the caller gave it: what messages name */
    enum target_kind kind;
    char *real;       /* TARGET_REPLACE: the name to rename onto (malloc'ed),
                         the final name when path is a link */
    bool via_link;    /* path is a symlink: messages name real too */
};

static void set_fail(sl_write_fail *fail, sl_write_fail v)
{
    if (fail)
        *fail = v;
}

/* "'PATH'" or "'PATH' (a link to 'REAL')", control bytes as '?', each
 * name cut at QUOTE_MAX bytes. */
static void quote_target(const struct target *t, char *out, size_t len)
{
    const char *names[2] = {t->path, t->via_link && t->real ? t->real : NULL};
    size_t used = 0;
    int k;

    out[0] = '\0';
    for (k = 0; k < 2 && names[k]; k++) {
        const char *s = names[k];
        size_t i, n = strlen(s);
        int w = snprintf(out + used, len - used, "%s'", k ? " (a link to " : "");
        if (w < 0 || (size_t)w >= len - used)
            return;
        used += (size_t)w;
        for (i = 0; i < n && i < QUOTE_MAX && used + 1 < len; i++) {
            unsigned char c = (unsigned char)s[i];
            out[used++] = c < 0x20 || c == 0x7f ? '?' : (char)c;
        }
        out[used] = '\0';
        w = snprintf(out + used, len - used, "%s'%s", n > QUOTE_MAX ? "..." : "",
                     k ? ")" : "");
        if (w < 0 || (size_t)w >= len - used)
            return;
        used += (size_t)w;
    }
}

/* "cannot write 'PATH': REASON", REASON formatted from fmt. */
static bool fail_with(const struct target *t, sl_write_fail *fail, sl_write_fail kind,
                      char *err, size_t errlen, const char *fmt, ...)
{
    char name[2 * QUOTE_MAX + 64], reason[512];
    va_list ap;

    set_fail(fail, kind);
    if (!err || errlen == 0)
        return false;
    va_start(ap, fmt);
    vsnprintf(reason, sizeof reason, fmt, ap);
    va_end(ap);
    /* An emitter's reason is text too: keep it on one line. */
    for (char *c = reason; *c; c++)
        if ((unsigned char)*c < 0x20 || (unsigned char)*c == 0x7f)
            *c = '?';
    quote_target(t, name, sizeof name);
    snprintf(err, errlen, "cannot write %s: %s", name, reason);
    return false;
}

/* Splits p at its last separator (os/path.h): the directory ("." when
 * there is none, the root for a name in it) into dir (malloc'ed); returns
 * the last part. */
static const char *split_dir(const char *p, char **dir)
{
    size_t cap = strlen(p) + 2;
    *dir = malloc(cap);
    if (!*dir) {
        const char *sep = sl_path_last_sep(p);
        return sep ? sep + 1 : p;
    }
    return sl_path_split(p, *dir, cap);
}

static char *join(const char *dir, const char *name)
{
    size_t dl = strlen(dir), nl = strlen(name);
    bool slash = dl > 0 && !sl_path_is_sep(dir[dl - 1]);
    char *s = malloc(dl + slash + nl + 1);
    if (!s)
        return NULL;
    memcpy(s, dir, dl);
    if (slash)
        s[dl] = '/';
    memcpy(s + dl + slash, name, nl + 1);
    return s;
}

/* The target of the symlink at link (malloc'ed), relative targets taken
 * from the link's own directory, as the kernel does. */
static char *read_link(const char *link, const sl_os_info *lst)
{
    char *buf = sl_os_readlink(link, lst->size), *dir, *full;
    if (!buf || sl_path_is_absolute(buf))
        return buf;
    split_dir(link, &dir);
    full = dir ? join(dir, buf) : NULL;
    free(dir);
    free(buf);
    if (!full)
        errno = ENOMEM;
    return full;
}

/* A dangling link: follows the chain from path to the first name that
 * does not exist, and makes it canonical (realpath of its directory, which
 * must exist, plus its last part) into t->real. */
static bool follow_dangling(struct target *t, sl_write_fail *fail, char *err, size_t errlen)
{
    char *cur = strdup(t->path), *dir = NULL, *real_dir;
    const char *base;
    int hops;

    if (!cur)
        return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "%s", strerror(ENOMEM));
    for (hops = 0;; hops++) {
        sl_os_info lst;
        char *next;
        if (sl_os_lstat(cur, &lst) != 0) {
            int e = errno;
            if (e == ENOENT)
                break;
            free(cur);
            return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "%s", strerror(e));
        }
        if (lst.kind != SL_OS_LINK) {
            /* It appeared since stat said it did not: the caller's race
             * with another process; say so rather than guess. */
            free(cur);
            return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen,
                             "the file appeared while it was being checked");
        }
        if (hops == MAX_LINK_HOPS) {
            free(cur);
            return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "%s", strerror(ELOOP));
        }
        t->via_link = true;
        next = read_link(cur, &lst);
        if (!next) {
            int e = errno;
            free(cur);
            return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "%s", strerror(e));
        }
        free(cur);
        cur = next;
    }

    base = split_dir(cur, &dir);
    if (!dir) {
        free(cur);
        return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "%s", strerror(ENOMEM));
    }
    if (!*base || strcmp(base, ".") == 0 || strcmp(base, "..") == 0) {
        t->real = cur;
        free(dir);
        return fail_with(t, fail, SL_WRITE_BAD_INPUT, err, errlen,
                         "the name is a directory's: expected a file name");
    }
    if (!t->via_link) {
        /* A plain new name: keep it as given, the directory must exist. */
        sl_os_info st;
        int e = sl_os_stat(dir, &st) != 0 ? errno : st.kind == SL_OS_DIRECTORY ? 0 : ENOTDIR;
        free(dir);
        t->real = cur;
        if (e)
            return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "%s", strerror(e));
        return true;
    }
    real_dir = sl_os_realpath(dir);
    if (!real_dir) {
        int e = errno;
        free(dir);
        t->real = cur;
        return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "%s", strerror(e));
    }
    t->real = join(real_dir, base);
    free(real_dir);
    free(dir);
    free(cur);
    if (!t->real)
        return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "%s", strerror(ENOMEM));
    return true;
}

/* Everything up to creating a file: classifies path into t. */
static bool prepare(struct target *t, const char *path, sl_write_fail *fail, char *err,
                    size_t errlen)
{
    sl_os_info st, lst;
    size_t len;

    t->path = path ? path : "";
    t->kind = TARGET_REPLACE;
    t->real = NULL;
    t->via_link = false;
    set_fail(fail, SL_WRITE_OK);
    if (!path || !*path)
        return fail_with(t, fail, SL_WRITE_BAD_INPUT, err, errlen,
                         "the file name is empty: expected a path");
    if (strcmp(path, "-") == 0) {
        t->kind = TARGET_STDOUT;
        return true;
    }
    len = strlen(path);
    if (sl_path_is_sep(path[len - 1]))
        return fail_with(t, fail, SL_WRITE_BAD_INPUT, err, errlen,
                         "the name ends in '%c', a directory's: expected a file name",
                         path[len - 1]);

    if (sl_os_stat(path, &st) != 0) {
        int e = errno;
        if (e != ENOENT)
            return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "%s", strerror(e));
        return follow_dangling(t, fail, err, errlen);
    }
    if (sl_os_lstat(path, &lst) == 0 && lst.kind == SL_OS_LINK)
        t->via_link = true;
    if (st.kind == SL_OS_DIRECTORY)
        return fail_with(t, fail, SL_WRITE_BAD_INPUT, err, errlen,
                         "%s: expected a file name, not a directory", strerror(EISDIR));
    if (st.kind == SL_OS_STREAM) {
        /* Opened by the name given: /dev/stdout's chain runs through
         * /proc/self/fd, whose links name no file ("pipe:[123]"). */
        t->kind = TARGET_STREAM;
        t->via_link = false;
        return true;
    }
    if (st.kind != SL_OS_REGULAR)
        return fail_with(t, fail, SL_WRITE_BAD_INPUT, err, errlen,
                         "not a regular file (a block device or another special file): "
                         "expected a file, a FIFO or a character device");
    if (!st.write_bits || !sl_os_can_write(path))
        return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "read-only file (%s)",
                         strerror(EACCES));
    t->real = t->via_link ? sl_os_realpath(path) : strdup(path);
    if (!t->real)
        return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "%s",
                         strerror(errno ? errno : ENOMEM));
    return true;
}

/* Runs emit on f and checks what it left: false with the reason in
 * reason (an errno string, or the emitter's own). */
static bool run_emit(FILE *f, sl_write_emit emit, void *ctx, char *reason, size_t len)
{
    bool ok;
    int e;

    reason[0] = '\0';
    errno = 0;
    ok = emit(f, ctx, reason, len);
    e = errno;
    if (!ok) {
        if (!reason[0])
            snprintf(reason, len, "%s", e ? strerror(e) : "the content could not be made");
        return false;
    }
    if (ferror(f)) {
        snprintf(reason, len, "%s", strerror(e ? e : EIO));
        return false;
    }
    if (fflush(f) != 0) {
        snprintf(reason, len, "%s", strerror(errno ? errno : EIO));
        return false;
    }
    return true;
}

static bool write_in_place(const struct target *t, sl_write_emit emit, void *ctx,
                           sl_write_fail *fail, char *err, size_t errlen)
{
    char reason[512];
    FILE *f;
    bool ok;

    if (t->kind == TARGET_STDOUT) {
        /* Whatever was printf'ed before goes first. */
        if (fflush(stdout) != 0)
            return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen,
                             "standard output: %s", strerror(errno ? errno : EIO));
        f = sl_os_dup_stdout();
    } else {
        f = sl_os_open_stream(t->path);
    }
    if (!f)
        return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "%s%s",
                         t->kind == TARGET_STDOUT ? "standard output: " : "", strerror(errno));
    ok = run_emit(f, emit, ctx, reason, sizeof reason);
    if (fclose(f) != 0 && ok) {
        ok = false;
        snprintf(reason, sizeof reason, "%s", strerror(errno ? errno : EIO));
    }
    if (!ok)
        return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "%s", reason);
    return true;
}

/* The temporary name: "<real>.tmpXXXXXX", the last part shortened so that
 * the suffix never pushes it past NAME_MAX. */
static char *temp_name(const char *real)
{
    static const char suffix[] = ".tmpXXXXXX";
    char *dir, *s;
    const char *base = split_dir(real, &dir);
    size_t keep = strlen(base), prefix = (size_t)(base - real);

    free(dir);
    if (keep > NAME_MAX - (sizeof suffix - 1))
        keep = NAME_MAX - (sizeof suffix - 1);
    s = malloc(prefix + keep + sizeof suffix);
    if (!s)
        return NULL;
    memcpy(s, real, prefix + keep);
    memcpy(s + prefix + keep, suffix, sizeof suffix);
    return s;
}

/* After the rename the new name lives in the directory's data: sync it
 * too, or a crash may bring back the old file.  Best effort: the file is
 * already complete and in place, so a failure here changes nothing the
 * caller could act on. */
static void sync_dir_of(const char *real)
{
    char *dir;
    split_dir(real, &dir);
    if (!dir)
        return;
    sl_os_sync_dir(dir);
    free(dir);
}

static bool write_replace(const struct target *t, sl_write_emit emit, void *ctx,
                          sl_write_fail *fail, char *err, size_t errlen)
{
    char reason[512];
    char *tmp = temp_name(t->real);
    FILE *f;
    int e;

    if (!tmp)
        return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "%s", strerror(ENOMEM));
    f = sl_os_create_temp(tmp);
    if (!f) {
        e = errno;
        free(tmp);
        return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen,
                         "cannot create a temporary file beside it (%s)", strerror(e));
    }
    if (sl_os_set_new_mode(f) != 0) {
        snprintf(reason, sizeof reason, "cannot set the file mode (%s)", strerror(errno));
        fclose(f);
        goto fail_unlink;
    }
    if (!run_emit(f, emit, ctx, reason, sizeof reason)) {
        fclose(f);
        goto fail_unlink;
    }
    /* EINVAL: this file system has no fsync (some FUSE ones); the data
     * went as far as it can. */
    if (sl_os_sync(f) != 0 && errno != EINVAL) {
        snprintf(reason, sizeof reason, "%s", strerror(errno));
        fclose(f);
        goto fail_unlink;
    }
    if (fclose(f) != 0) {
        snprintf(reason, sizeof reason, "%s", strerror(errno));
        goto fail_unlink;
    }
    if (sl_os_rename_over(tmp, t->real) != 0) {
        snprintf(reason, sizeof reason, "cannot replace it (%s)", strerror(errno));
        goto fail_unlink;
    }
    free(tmp);
    sync_dir_of(t->real);
    return true;

fail_unlink:
    sl_os_remove(tmp);
    free(tmp);
    return fail_with(t, fail, SL_WRITE_RUNTIME, err, errlen, "%s", reason);
}

bool sl_write_file(const char *path, sl_write_emit emit, void *ctx, sl_write_fail *fail,
                   char *err, size_t errlen)
{
    struct target t;
    bool ok;

    if (!prepare(&t, path, fail, err, errlen)) {
        free(t.real);
        return false;
    }
    if (!emit) {
        free(t.real);
        return fail_with(&t, fail, SL_WRITE_RUNTIME, err, errlen, "nothing to write");
    }
    if (t.kind == TARGET_REPLACE)
        ok = write_replace(&t, emit, ctx, fail, err, errlen);
    else
        ok = write_in_place(&t, emit, ctx, fail, err, errlen);
    free(t.real);
    return ok;
}

bool sl_write_check(const char *path, sl_write_fail *fail, char *err, size_t errlen)
{
    struct target t;
    bool ok = prepare(&t, path, fail, err, errlen);
    free(t.real);
    return ok;
}

struct bytes {
    const void *data;
    size_t size;
};

static bool emit_bytes(FILE *f, void *ctx, char *err, size_t errlen)
{
    const struct bytes *b = ctx;
    (void)err;
    (void)errlen;
    return b->size == 0 || fwrite(b->data, 1, b->size, f) == b->size;
}

bool sl_write_bytes(const char *path, const void *data, size_t size, sl_write_fail *fail,
                    char *err, size_t errlen)
{
    struct bytes b;
    b.data = data;
    b.size = data ? size : 0;
    return sl_write_file(path, emit_bytes, &b, fail, err, errlen);
}

bool sl_write_in_place(const char *path)
{
    sl_os_info st;
    if (!path || !*path)
        return false;
    if (strcmp(path, "-") == 0)
        return true;
    return sl_os_stat(path, &st) == 0 && st.kind == SL_OS_STREAM;
}

int sl_write_exit_status(sl_write_fail fail)
{
    switch (fail) {
    case SL_WRITE_OK:
        return 0;
    case SL_WRITE_BAD_INPUT:
        return 2;
    case SL_WRITE_RUNTIME:
        break;
    }
    return 1;
}
