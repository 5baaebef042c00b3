/* sys_win32.c - sys.h on Windows: QueryPerformanceCounter, GetSystemInfo,
 * CreateThread. */
#include "os/sys.h"

#include <stdbool.h>
#include <stdlib.h>
#include <windows.h>

/* The most threads one call starts: the job tables stay on the stack. */
#define MAX_THREADS 64

double sl_os_now_ms(void)
{
    LARGE_INTEGER f, c;
    QueryPerformanceFrequency(&f); /* fixed at boot; never 0 since XP */
    QueryPerformanceCounter(&c);
    return (double)c.QuadPart * 1e3 / (double)f.QuadPart;
}

int sl_os_cpu_count(void)
{
    SYSTEM_INFO si;
    GetSystemInfo(&si);
    return si.dwNumberOfProcessors < 1 ? 1 : (int)si.dwNumberOfProcessors;
}

typedef struct job_call {
    int (*job)(void *);
    void *item;
} job_call;

static DWORD WINAPI run_job(LPVOID arg)
{
    const job_call *c = arg;
    return (DWORD)c->job(c->item);
}

void sl_os_run_parallel(int (*job)(void *), void *items, size_t size, int n)
{
    char *base = items;
    HANDLE th[MAX_THREADS] = {NULL};
    job_call calls[MAX_THREADS];
    if (n > MAX_THREADS)
        n = MAX_THREADS;
    for (int i = 1; i < n; i++) {
        calls[i] = (job_call){job, base + (size_t)i * size};
        th[i] = CreateThread(NULL, 0, run_job, &calls[i], 0, NULL);
    }
    job(base);
    for (int i = 1; i < n; i++) {
        if (th[i]) {
            WaitForSingleObject(th[i], INFINITE);
            CloseHandle(th[i]);
        } else {
            job(base + (size_t)i * size);
        }
    }
}

struct sl_os_thread {
    HANDLE h;
    job_call call;
};
struct sl_os_lock {
    SRWLOCK l;
};
struct sl_os_cond {
    CONDITION_VARIABLE c;
};

sl_os_thread *sl_os_thread_start(int (*fn)(void *), void *arg)
{
    sl_os_thread *t = malloc(sizeof *t);
    if (!t)
        return NULL;
    t->call = (job_call){fn, arg};
    t->h = CreateThread(NULL, 0, run_job, &t->call, 0, NULL);
    if (!t->h) {
        free(t);
        return NULL;
    }
    return t;
}

void sl_os_thread_join(sl_os_thread *t)
{
    WaitForSingleObject(t->h, INFINITE);
    CloseHandle(t->h);
    free(t);
}

sl_os_lock *sl_os_lock_new(void)
{
    sl_os_lock *l = malloc(sizeof *l);
    if (l)
        InitializeSRWLock(&l->l);
    return l;
}

void sl_os_lock_free(sl_os_lock *l)
{
    free(l); /* an SRW lock holds no resource */
}

void sl_os_lock_take(sl_os_lock *l)
{
    AcquireSRWLockExclusive(&l->l);
}

void sl_os_lock_give(sl_os_lock *l)
{
    ReleaseSRWLockExclusive(&l->l);
}

sl_os_cond *sl_os_cond_new(void)
{
    sl_os_cond *c = malloc(sizeof *c);
    if (c)
        InitializeConditionVariable(&c->c);
    return c;
}

void sl_os_cond_free(sl_os_cond *c)
{
    free(c);
}

void sl_os_cond_wait(sl_os_cond *c, sl_os_lock *l)
{
    SleepConditionVariableSRW(&c->c, &l->l, INFINITE, 0);
}

void sl_os_cond_signal(sl_os_cond *c)
{
    WakeConditionVariable(&c->c);
}

void sl_os_cond_broadcast(sl_os_cond *c)
{
    WakeAllConditionVariable(&c->c);
}

void sl_os_advise_huge_pages(void *p, size_t n)
{
    /* Large pages need a privilege students do not have: nothing to do. */
    (void)p;
    (void)n;
}
