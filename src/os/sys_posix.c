/* sys_posix.c - sys.h on POSIX: clock_gettime, sysconf, C11 threads. */
#define _DEFAULT_SOURCE /* MADV_HUGEPAGE */
#include "os/sys.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>
#if !defined(__STDC_NO_THREADS__)
#include <threads.h>
#endif

/* The most threads one call starts: the job tables stay on the stack. */
#define MAX_THREADS 64

double sl_os_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

int sl_os_cpu_count(void)
{
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    return cpus < 1 ? 1 : cpus > 4096 ? 4096 : (int)cpus;
}

void sl_os_run_parallel(int (*job)(void *), void *items, size_t size, int n)
{
    char *base = items;
#if !defined(__STDC_NO_THREADS__)
    thrd_t th[MAX_THREADS];
    bool started[MAX_THREADS] = {false};
    if (n > MAX_THREADS)
        n = MAX_THREADS;
    for (int i = 1; i < n; i++)
        started[i] = thrd_create(&th[i], job, base + (size_t)i * size) == thrd_success;
    job(base);
    for (int i = 1; i < n; i++) {
        if (started[i])
            thrd_join(th[i], NULL);
        else
            job(base + (size_t)i * size);
    }
#else
    for (int i = 0; i < n; i++)
        job(base + (size_t)i * size);
#endif
}

#if !defined(__STDC_NO_THREADS__)
struct sl_os_thread {
    thrd_t t;
};
struct sl_os_lock {
    mtx_t m;
};
struct sl_os_cond {
    cnd_t c;
};

sl_os_thread *sl_os_thread_start(int (*fn)(void *), void *arg)
{
    sl_os_thread *t = malloc(sizeof *t);
    if (t && thrd_create(&t->t, fn, arg) != thrd_success) {
        free(t);
        t = NULL;
    }
    return t;
}

void sl_os_thread_join(sl_os_thread *t)
{
    thrd_join(t->t, NULL);
    free(t);
}

sl_os_lock *sl_os_lock_new(void)
{
    sl_os_lock *l = malloc(sizeof *l);
    if (l && mtx_init(&l->m, mtx_plain) != thrd_success) {
        free(l);
        l = NULL;
    }
    return l;
}

void sl_os_lock_free(sl_os_lock *l)
{
    if (l)
        mtx_destroy(&l->m);
    free(l);
}

void sl_os_lock_take(sl_os_lock *l)
{
    mtx_lock(&l->m);
}

void sl_os_lock_give(sl_os_lock *l)
{
    mtx_unlock(&l->m);
}

sl_os_cond *sl_os_cond_new(void)
{
    sl_os_cond *c = malloc(sizeof *c);
    if (c && cnd_init(&c->c) != thrd_success) {
        free(c);
        c = NULL;
    }
    return c;
}

void sl_os_cond_free(sl_os_cond *c)
{
    if (c)
        cnd_destroy(&c->c);
    free(c);
}

void sl_os_cond_wait(sl_os_cond *c, sl_os_lock *l)
{
    cnd_wait(&c->c, &l->m);
}

void sl_os_cond_signal(sl_os_cond *c)
{
    cnd_signal(&c->c);
}

void sl_os_cond_broadcast(sl_os_cond *c)
{
    cnd_broadcast(&c->c);
}
#else
/* No threads: nothing starts, and the callers work alone. */
sl_os_thread *sl_os_thread_start(int (*fn)(void *), void *arg)
{
    (void)fn;
    (void)arg;
    return NULL;
}
void sl_os_thread_join(sl_os_thread *t) { (void)t; }
sl_os_lock *sl_os_lock_new(void) { return NULL; }
void sl_os_lock_free(sl_os_lock *l) { (void)l; }
void sl_os_lock_take(sl_os_lock *l) { (void)l; }
void sl_os_lock_give(sl_os_lock *l) { (void)l; }
sl_os_cond *sl_os_cond_new(void) { return NULL; }
void sl_os_cond_free(sl_os_cond *c) { (void)c; }
void sl_os_cond_wait(sl_os_cond *c, sl_os_lock *l) { (void)c; (void)l; }
void sl_os_cond_signal(sl_os_cond *c) { (void)c; }
void sl_os_cond_broadcast(sl_os_cond *c) { (void)c; }
#endif

void sl_os_advise_huge_pages(void *p, size_t n)
{
#if defined(MADV_HUGEPAGE)
    const uintptr_t huge = (uintptr_t)2 << 20;
    uintptr_t a = ((uintptr_t)p + huge - 1) & ~(huge - 1);
    uintptr_t b = ((uintptr_t)p + n) & ~(huge - 1);
    if (b > a)
        (void)madvise((void *)a, (size_t)(b - a), MADV_HUGEPAGE);
#else
    (void)p;
    (void)n;
#endif
}
