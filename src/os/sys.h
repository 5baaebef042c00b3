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

/* Threads that live as long as their owner (core/light/row_pool.c), with
 * a lock and a condition variable to hand them work.  Each handle is
 * allocated; NULL when the system or the memory refuses (a thread that
 * cannot start leaves the caller to do its share). */
typedef struct sl_os_thread sl_os_thread;
typedef struct sl_os_lock sl_os_lock;
typedef struct sl_os_cond sl_os_cond;

sl_os_thread *sl_os_thread_start(int (*fn)(void *), void *arg);
void sl_os_thread_join(sl_os_thread *t); /* waits for fn to return, frees t */
sl_os_lock *sl_os_lock_new(void);
void sl_os_lock_free(sl_os_lock *l);
void sl_os_lock_take(sl_os_lock *l);
void sl_os_lock_give(sl_os_lock *l);
sl_os_cond *sl_os_cond_new(void);
void sl_os_cond_free(sl_os_cond *c);
void sl_os_cond_wait(sl_os_cond *c, sl_os_lock *l); /* l taken; may wake spuriously */
void sl_os_cond_signal(sl_os_cond *c);
void sl_os_cond_broadcast(sl_os_cond *c);

/* Advice that [p, p + n) will be written soon and all of it: transparent
 * huge pages where the kernel has them; nothing elsewhere. */
void sl_os_advise_huge_pages(void *p, size_t n);

#endif
