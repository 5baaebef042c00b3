/* sys_posix.c - sys.h on POSIX: clock_gettime, sysconf, C11 threads. */
#define _DEFAULT_SOURCE /* MADV_HUGEPAGE */
#include "os/sys.h"

#include <stdbool.h>
#include <stdint.h>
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
