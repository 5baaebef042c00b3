/*
 * test_file_write.c - the one atomic writer (src/core/image/file_write.c).
 *
 * Everything happens inside one fresh directory per test, made with
 * mkdtemp under the build tree and removed afterwards (sl_fixture.h): the
 * tests run as root, so nothing outside it (least of all /dev) is
 * touched.  Root passes every permission check, so the failures are
 * forced in ways that bite as root too: an emit callback that gives up, a
 * parent that is a regular file.
 */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sl_test.h"
#include "sl_fixture.h"

#include "core/image/file_write.h"

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

/* A FIFO test that goes wrong would otherwise wait for ever in open(2). */
#define FIFO_TIMEOUT_S 20

static void assert_file_is(const char *path, const char *want)
{
    char *got = slurp_text(path);
    assert_string_equal(got, want);
    free(got);
}

static bool write_text(const char *path, const char *text, sl_write_fail *fail, char *err,
                       size_t errlen)
{
    return sl_write_bytes(path, text, strlen(text), fail, err, errlen);
}

/* ------------------------------------------------------------------ */
/* Emitters that fail on purpose                                       */

struct partial {
    const char *text; /* written before giving up */
    const char *why;  /* the reason, or NULL to leave err empty */
};

static bool emit_then_fail(FILE *f, void *ctx, char *err, size_t errlen)
{
    const struct partial *p = ctx;
    fputs(p->text, f);
    fflush(f); /* the bytes reach the temporary file: only the rename is left */
    if (p->why)
        snprintf(err, errlen, "%s", p->why);
    else
        errno = ENOSPC;
    return false;
}

/* ------------------------------------------------------------------ */
/* Tests                                                               */

static void new_file_is_written(void **state)
{
    struct tmpdir *t = *state;
    char path[PATH_MAX], err[512] = "", names[1024];
    sl_write_fail fail = SL_WRITE_RUNTIME;

    in_dir(state, "new.txt", path, sizeof path);
    assert_true(write_text(path, "first\n", &fail, err, sizeof err));
    assert_int_equal(fail, SL_WRITE_OK);
    assert_file_is(path, "first\n");
    assert_true(write_text(path, "second, longer\n", NULL, err, sizeof err));
    assert_file_is(path, "second, longer\n");
    assert_true(write_text(path, "", NULL, err, sizeof err));
    assert_file_is(path, "");
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "new.txt");
}

static void fifo_is_written_in_place(void **state)
{
    struct tmpdir *t = *state;
    char fifo[PATH_MAX], got[PATH_MAX], err[512] = "", names[1024];
    const char *text = "through the pipe\n";
    struct stat st;
    pid_t child;
    int status;
    bool ok;

    in_dir(state, "pipe", fifo, sizeof fifo);
    in_dir(state, "got", got, sizeof got);
    assert_int_equal(mkfifo(fifo, 0600), 0);
    child = fork();
    assert_true(child >= 0);
    if (child == 0) {
        /* The reader: copies what comes through the FIFO into "got". */
        char buf[256];
        ssize_t n;
        int in, out;
        alarm(FIFO_TIMEOUT_S);
        in = open(fifo, O_RDONLY);
        out = open(got, O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (in < 0 || out < 0)
            _exit(3);
        while ((n = read(in, buf, sizeof buf)) > 0)
            if (write(out, buf, (size_t)n) != n)
                _exit(4);
        _exit(n == 0 && close(out) == 0 ? 0 : 5);
    }
    alarm(FIFO_TIMEOUT_S);
    ok = write_text(fifo, text, NULL, err, sizeof err);
    alarm(0);
    assert_int_equal(waitpid(child, &status, 0), child);
    if (!ok)
        fail_msg("write into the FIFO: %s", err);
    assert_true(WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), 0);
    assert_file_is(got, text);
    assert_int_equal(lstat(fifo, &st), 0);
    assert_true(S_ISFIFO(st.st_mode));
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "got,pipe");
}

static void symlink_is_followed(void **state)
{
    struct tmpdir *t = *state;
    char link[PATH_MAX], chain[PATH_MAX], sub[PATH_MAX], real[PATH_MAX], err[512] = "";
    char names[1024], target[PATH_MAX];
    struct stat st;
    ssize_t n;
    int round;

    in_dir(state, "out.png", link, sizeof link);
    in_dir(state, "chain.png", chain, sizeof chain);
    in_dir(state, "sub", sub, sizeof sub);
    in_dir(state, "sub/real.png", real, sizeof real);
    assert_int_equal(mkdir(sub, 0755), 0);
    /* Relative, as ln -s makes them: resolved from the link's directory,
     * not the process's. */
    assert_int_equal(symlink("sub/real.png", link), 0);
    assert_int_equal(symlink("out.png", chain), 0);

    /* Round 0: the link dangles (real.png does not exist yet); round 1:
     * it points at the file round 0 wrote; round 2: through two links. */
    for (round = 0; round < 3; round++) {
        const char *text = round == 0 ? "made through the link\n"
                           : round == 1 ? "replaced through the link\n"
                                        : "through a chain of two\n";
        if (!write_text(round == 2 ? chain : link, text, NULL, err, sizeof err))
            fail_msg("round %d: %s", round, err);
        assert_int_equal(lstat(link, &st), 0);
        assert_true(S_ISLNK(st.st_mode));
        n = readlink(link, target, sizeof target - 1);
        assert_true(n > 0);
        target[n] = '\0';
        assert_string_equal(target, "sub/real.png");
        assert_int_equal(lstat(chain, &st), 0);
        assert_true(S_ISLNK(st.st_mode));
        assert_int_equal(lstat(real, &st), 0);
        assert_true(S_ISREG(st.st_mode));
        assert_file_is(real, text);
        list_dir(t->path, names, sizeof names);
        assert_string_equal(names, "chain.png,out.png,sub");
        list_dir(sub, names, sizeof names);
        assert_string_equal(names, "real.png");
    }
}

static void symlink_into_missing_directory_fails(void **state)
{
    struct tmpdir *t = *state;
    char link[PATH_MAX], err[512] = "", names[1024];
    sl_write_fail fail = SL_WRITE_OK;

    in_dir(state, "out.png", link, sizeof link);
    assert_int_equal(symlink("nowhere/real.png", link), 0);
    assert_false(write_text(link, "x", &fail, err, sizeof err));
    assert_int_equal(fail, SL_WRITE_RUNTIME);
    assert_contains(err, link);
    assert_contains(err, "nowhere/real.png");
    assert_contains(err, strerror(ENOENT));
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "out.png");
}

static void directory_is_refused(void **state)
{
    struct tmpdir *t = *state;
    char dir[PATH_MAX], slash[PATH_MAX], link[PATH_MAX], err[512] = "", names[1024];
    const char *targets[3];
    sl_write_fail fail;
    int i;

    in_dir(state, "d.png", dir, sizeof dir);
    in_dir(state, "d.png/", slash, sizeof slash);
    in_dir(state, "link.png", link, sizeof link);
    assert_int_equal(mkdir(dir, 0755), 0);
    assert_int_equal(symlink("d.png", link), 0);
    targets[0] = dir;
    targets[1] = slash;
    targets[2] = link;
    for (i = 0; i < 3; i++) {
        fail = SL_WRITE_OK;
        err[0] = '\0';
        assert_false(write_text(targets[i], "x", &fail, err, sizeof err));
        assert_int_equal(fail, SL_WRITE_BAD_INPUT);
        assert_int_equal(sl_write_exit_status(fail), 2);
        assert_contains(err, targets[i]);
        assert_contains(err, "directory");
        fail = SL_WRITE_OK;
        assert_false(sl_write_check(targets[i], &fail, err, sizeof err));
        assert_int_equal(fail, SL_WRITE_BAD_INPUT);
    }
    list_dir(dir, names, sizeof names);
    assert_string_equal(names, "");
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "d.png,link.png");
}

static void empty_name_is_refused(void **state)
{
    char err[512] = "";
    sl_write_fail fail = SL_WRITE_OK;
    (void)state;

    assert_false(write_text("", "x", &fail, err, sizeof err));
    assert_int_equal(fail, SL_WRITE_BAD_INPUT);
    assert_contains(err, "empty");
    fail = SL_WRITE_OK;
    assert_false(sl_write_bytes(NULL, "x", 1, &fail, err, sizeof err));
    assert_int_equal(fail, SL_WRITE_BAD_INPUT);
}

/* The emit callback gives up after writing into the temporary file: the
 * old target stays byte-identical and the temporary file is gone. */
static void failed_write_keeps_target(void **state)
{
    struct tmpdir *t = *state;
    char path[PATH_MAX], err[512] = "", names[1024];
    struct partial with_reason = {"half of the new", "the encoder gave up"};
    struct partial with_errno = {"half of the new", NULL};
    sl_write_fail fail = SL_WRITE_OK;

    in_dir(state, "keep.png", path, sizeof path);
    spit_text(path, "precious old content\n");

    assert_false(sl_write_file(path, emit_then_fail, &with_reason, &fail, err, sizeof err));
    assert_int_equal(fail, SL_WRITE_RUNTIME);
    assert_int_equal(sl_write_exit_status(fail), 1);
    assert_contains(err, "cannot write '");
    assert_contains(err, path);
    assert_contains(err, "the encoder gave up");
    assert_file_is(path, "precious old content\n");
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "keep.png");

    /* No reason given: errno as the emitter left it. */
    err[0] = '\0';
    assert_false(sl_write_file(path, emit_then_fail, &with_errno, &fail, err, sizeof err));
    assert_contains(err, strerror(ENOSPC));
    assert_file_is(path, "precious old content\n");
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "keep.png");
}

/* Each OS step of writing a file made to fail in turn (SHADING_OS_FAIL,
 * os/file.h): open (the temporary file), write, fsync, rename.  Each must
 * give a runtime failure with the one-line message, keep the existing
 * target byte for byte, and leave nothing else in the directory; a new
 * name must not appear at all.  A writer that ignored fsync's result
 * would rename the unsynced file over the target and pass no check here. */
static void os_step_fails(void **state, const char *step, const char *why)
{
    struct tmpdir *t = *state;
    char path[PATH_MAX], fresh[PATH_MAX], err[512] = "", names[1024];
    sl_write_fail fail = SL_WRITE_OK;

    in_dir(state, "keep.png", path, sizeof path);
    in_dir(state, "new.png", fresh, sizeof fresh);
    spit_text(path, "precious old content\n");
    assert_int_equal(setenv("SHADING_OS_FAIL", step, 1), 0);
    bool wrote_old = write_text(path, "the new content\n", &fail, err, sizeof err);
    sl_write_fail fail_old = fail;
    char err_old[512];
    snprintf(err_old, sizeof err_old, "%s", err);
    bool wrote_new = write_text(fresh, "the new content\n", &fail, err, sizeof err);
    unsetenv("SHADING_OS_FAIL");

    assert_false(wrote_old);
    assert_int_equal(fail_old, SL_WRITE_RUNTIME);
    assert_int_equal(sl_write_exit_status(fail_old), 1);
    assert_contains(err_old, "cannot write '");
    assert_contains(err_old, path);
    assert_contains(err_old, why);
    assert_null(strchr(err_old, '\n'));
    assert_file_is(path, "precious old content\n");
    assert_false(wrote_new);
    assert_int_equal(fail, SL_WRITE_RUNTIME);
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "keep.png");
    /* And without the fault the same calls write. */
    assert_true(write_text(path, "the new content\n", NULL, err, sizeof err));
    assert_file_is(path, "the new content\n");
}

static void open_failure_keeps_target(void **state)
{
    os_step_fails(state, "open", "cannot create a temporary file beside it");
}

static void write_failure_keeps_target(void **state)
{
    os_step_fails(state, "write", "'");
}

static void fsync_failure_keeps_target(void **state)
{
    os_step_fails(state, "fsync", strerror(EIO));
}

static void rename_failure_keeps_target(void **state)
{
    os_step_fails(state, "rename", "cannot replace it");
}

/* A path whose parent is a regular file fails as root too (ENOTDIR). */
static void parent_is_a_file_fails(void **state)
{
    struct tmpdir *t = *state;
    char file[PATH_MAX], path[PATH_MAX], err[512] = "", names[1024];
    sl_write_fail fail = SL_WRITE_OK;

    in_dir(state, "plain", file, sizeof file);
    in_dir(state, "plain/x.png", path, sizeof path);
    spit_text(file, "a file, not a directory\n");
    assert_false(write_text(path, "x", &fail, err, sizeof err));
    assert_int_equal(fail, SL_WRITE_RUNTIME);
    assert_contains(err, path);
    assert_contains(err, strerror(ENOTDIR));
    fail = SL_WRITE_OK;
    assert_false(sl_write_check(path, &fail, err, sizeof err));
    assert_int_equal(fail, SL_WRITE_RUNTIME);
    assert_file_is(file, "a file, not a directory\n");
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "plain");
}

static void missing_directory_fails(void **state)
{
    struct tmpdir *t = *state;
    char path[PATH_MAX], err[512] = "", names[1024];
    sl_write_fail fail = SL_WRITE_OK;

    in_dir(state, "missing/x.png", path, sizeof path);
    assert_false(sl_write_check(path, &fail, err, sizeof err));
    assert_int_equal(fail, SL_WRITE_RUNTIME);
    assert_false(write_text(path, "x", &fail, err, sizeof err));
    assert_int_equal(fail, SL_WRITE_RUNTIME);
    assert_contains(err, path);
    assert_contains(err, strerror(ENOENT));
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "");
}

/* rename(2) needs only the directory's permission, and root passes
 * access(): a file with no write bit is refused by its mode. */
static void readonly_file_is_refused(void **state)
{
    struct tmpdir *t = *state;
    char path[PATH_MAX], err[512] = "", names[1024];
    sl_write_fail fail = SL_WRITE_OK;

    in_dir(state, "ro.png", path, sizeof path);
    spit_text(path, "read-only\n");
    assert_int_equal(chmod(path, 0444), 0);
    assert_false(write_text(path, "x", &fail, err, sizeof err));
    assert_int_equal(fail, SL_WRITE_RUNTIME);
    assert_contains(err, path);
    assert_contains(err, "read-only");
    assert_file_is(path, "read-only\n");
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "ro.png");
}

static void new_file_mode_follows_umask(void **state)
{
    char path[PATH_MAX], err[512] = "";
    static const mode_t masks[] = {027, 077, 002};
    struct stat st;
    size_t i;

    in_dir(state, "mode.png", path, sizeof path);
    for (i = 0; i < sizeof masks / sizeof masks[0]; i++) {
        umask(masks[i]);
        /* A new file, then a replacement of an existing one. */
        unlink(path);
        assert_true(write_text(path, "x", NULL, err, sizeof err));
        assert_int_equal(stat(path, &st), 0);
        assert_int_equal(st.st_mode & 07777, 0666 & ~masks[i]);
        assert_int_equal(chmod(path, 0611), 0); /* no mode the umask gives */
        assert_true(write_text(path, "y", NULL, err, sizeof err));
        assert_int_equal(stat(path, &st), 0);
        assert_int_equal(st.st_mode & 07777, 0666 & ~masks[i]);
    }
    /* The fixture restores the test's umask. */
}

static void dash_writes_stdout(void **state)
{
    struct tmpdir *t = *state;
    char path[PATH_MAX], err[512] = "", names[1024];
    int fd, saved;
    bool ok;

    in_dir(state, "stdout.txt", path, sizeof path);
    fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    assert_true(fd >= 0);
    fflush(stdout);
    saved = dup(STDOUT_FILENO);
    assert_true(saved >= 0);
    assert_int_equal(dup2(fd, STDOUT_FILENO), STDOUT_FILENO);
    close(fd);
    /* Printed before: must come first (stdout's buffer is flushed). */
    fputs("before,", stdout);
    ok = write_text("-", "the bytes", NULL, err, sizeof err);
    fflush(stdout);
    assert_int_equal(dup2(saved, STDOUT_FILENO), STDOUT_FILENO);
    close(saved);
    if (!ok)
        fail_msg("write to '-': %s", err);
    assert_file_is(path, "before,the bytes");
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "stdout.txt");
}

/* sl_write_check classifies and creates nothing; on a FIFO it returns at
 * once (it never opens the target). */
static void check_creates_nothing(void **state)
{
    struct tmpdir *t = *state;
    char path[PATH_MAX], fifo[PATH_MAX], err[512] = "", names[1024];
    sl_write_fail fail = SL_WRITE_RUNTIME;

    in_dir(state, "new.png", path, sizeof path);
    in_dir(state, "pipe", fifo, sizeof fifo);
    assert_int_equal(mkfifo(fifo, 0600), 0);
    alarm(FIFO_TIMEOUT_S);
    assert_true(sl_write_check(path, &fail, err, sizeof err));
    assert_int_equal(fail, SL_WRITE_OK);
    assert_true(sl_write_check(fifo, &fail, err, sizeof err));
    assert_true(sl_write_check("-", &fail, err, sizeof err));
    alarm(0);
    list_dir(t->path, names, sizeof names);
    assert_string_equal(names, "pipe");
}

/* A path holding a newline must not break the one-line message. */
static void message_is_one_line(void **state)
{
    char path[PATH_MAX], err[512] = "";
    (void)state;

    in_dir(state, "missing\n/x.png", path, sizeof path);
    assert_false(write_text(path, "x", NULL, err, sizeof err));
    assert_null(strchr(err, '\n'));
    assert_contains(err, "missing?/x.png");
}

/* What a front end exempts from its file-name check: "-", FIFOs and
 * devices (here a FIFO, and a link to it), never a file or a new name. */
static void in_place_targets(void **state)
{
    char fifo[PATH_MAX], link[PATH_MAX], file[PATH_MAX], dir[PATH_MAX], missing[PATH_MAX];

    in_dir(state, "pipe", fifo, sizeof fifo);
    in_dir(state, "link", link, sizeof link);
    in_dir(state, "file", file, sizeof file);
    in_dir(state, "dir", dir, sizeof dir);
    in_dir(state, "missing", missing, sizeof missing);
    assert_int_equal(mkfifo(fifo, 0600), 0);
    assert_int_equal(symlink("pipe", link), 0);
    spit_text(file, "x");
    assert_int_equal(mkdir(dir, 0755), 0);
    assert_true(sl_write_in_place("-"));
    assert_true(sl_write_in_place(fifo));
    assert_true(sl_write_in_place(link));
    assert_false(sl_write_in_place(file));
    assert_false(sl_write_in_place(dir));
    assert_false(sl_write_in_place(missing));
    assert_false(sl_write_in_place(""));
    assert_false(sl_write_in_place(NULL));
}

static void exit_status_of_each_kind(void **state)
{
    (void)state;
    assert_int_equal(sl_write_exit_status(SL_WRITE_OK), 0);
    assert_int_equal(sl_write_exit_status(SL_WRITE_BAD_INPUT), 2);
    assert_int_equal(sl_write_exit_status(SL_WRITE_RUNTIME), 1);
}

static const struct CMUnitTest file_write_tests[] = {
    cmocka_unit_test_setup_teardown(new_file_is_written, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(fifo_is_written_in_place, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(symlink_is_followed, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(symlink_into_missing_directory_fails, make_tmpdir,
                                    remove_tmpdir),
    cmocka_unit_test_setup_teardown(directory_is_refused, make_tmpdir, remove_tmpdir),
    cmocka_unit_test(empty_name_is_refused),
    cmocka_unit_test_setup_teardown(failed_write_keeps_target, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(open_failure_keeps_target, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(write_failure_keeps_target, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(fsync_failure_keeps_target, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(rename_failure_keeps_target, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(parent_is_a_file_fails, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(missing_directory_fails, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(readonly_file_is_refused, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(new_file_mode_follows_umask, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(dash_writes_stdout, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(check_creates_nothing, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(message_is_one_line, make_tmpdir, remove_tmpdir),
    cmocka_unit_test_setup_teardown(in_place_targets, make_tmpdir, remove_tmpdir),
    cmocka_unit_test(exit_status_of_each_kind),
};

SL_TEST_MAIN(file_write_tests)
