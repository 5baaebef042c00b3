/* sys.h - the operating system's clock, processors and threads, behind one
 * header: sys_posix.c (clock_gettime, sysconf, C11 threads, madvise) or
 * sys_win32.c (QueryPerformanceCounter, GetSystemInfo, CreateThread),
 * chosen by the build (CMakeLists.txt, the os layer). */
#ifndef SHADING_OS_SYS_H
#define SHADING_OS_SYS_H

#include <stddef.h>

/* Milliseconds on a monotonic clock (its zero is arbitrary). */
double sl_os_now_ms(void);

/* Processors online, at least 1. */
int sl_os_cpu_count(void);

/* Runs job(items + i * size) for each i below n: items 1..n-1 on threads
 * of their own, item 0 on the caller's, and returns when all are done.  A
 * thread that cannot be started leaves its item to the caller, so every
 * item runs exactly once whatever the system allows. */
void sl_os_run_parallel(int (*job)(void *), void *items, size_t size, int n);

/* Advice that [p, p + n) will be written soon and all of it: transparent
 * huge pages where the kernel has them; nothing elsewhere. */
void sl_os_advise_huge_pages(void *p, size_t n);

#endif
