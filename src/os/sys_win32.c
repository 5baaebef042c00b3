/* sys_win32.c - sys.h on Windows: QueryPerformanceCounter, GetSystemInfo,
 * CreateThread. */
#include "os/sys.h"

#include <stdbool.h>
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

void sl_os_advise_huge_pages(void *p, size_t n)
{
    /* Large pages need a privilege students do not have: nothing to do. */
    (void)p;
    (void)n;
}
