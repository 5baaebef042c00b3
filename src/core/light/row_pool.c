/* row_pool.c - the rows of an image over a few threads (see row_pool.h;
 * the threads, lock and condition variables are os/sys.h's).  The caller
 * works too: a job on n threads wakes n - 1. */
#include "core/light/row_pool.h"

#include <stdatomic.h>
#include <stdbool.h>
#include <stdlib.h>

#include "os/sys.h"

/* Rows per chunk: small enough that the threads finish together (a row
 * of the disc at 1280x960 is some 0.1 ms), large enough that the shared
 * counter is touched rarely. */
#define CHUNK 8

struct sl_row_pool {
    int n; /* threads, the caller's included */
    sl_os_thread *t[SL_ROW_POOL_MAX];
    sl_os_lock *mu;
    sl_os_cond *go, *done;
    unsigned long gen; /* the job's number: a worker runs each once */
    int busy;          /* workers still on the job */
    bool quit;
    sl_row_fn fn;
    void *ctx;
    int rows;
    atomic_int next; /* the first row not yet handed out */
};

static int cores(void)
{
    const char *e = getenv("SL_THREADS");
    long n = 0;
    if (e && *e) {
        char *end;
        n = strtol(e, &end, 10);
        if (*end || n < 1)
            n = 1;
    } else {
        n = sl_os_cpu_count();
    }
    if (n < 1)
        return 1;
    return n < SL_ROW_POOL_MAX ? (int)n : SL_ROW_POOL_MAX;
}

static void work(sl_row_pool *p)
{
    for (;;) {
        int r0 = atomic_fetch_add(&p->next, CHUNK);
        if (r0 >= p->rows)
            return;
        int r1 = r0 + CHUNK < p->rows ? r0 + CHUNK : p->rows;
        p->fn(p->ctx, r0, r1);
    }
}

static int worker(void *arg)
{
    sl_row_pool *p = arg;
    unsigned long seen = 0;
    sl_os_lock_take(p->mu);
    for (;;) {
        while (!p->quit && p->gen == seen)
            sl_os_cond_wait(p->go, p->mu);
        if (p->quit)
            break;
        seen = p->gen;
        sl_os_lock_give(p->mu);
        work(p);
        sl_os_lock_take(p->mu);
        if (--p->busy == 0)
            sl_os_cond_signal(p->done);
    }
    sl_os_lock_give(p->mu);
    return 0;
}

static void free_sync(sl_row_pool *p)
{
    sl_os_cond_free(p->done);
    sl_os_cond_free(p->go);
    sl_os_lock_free(p->mu);
}

sl_row_pool *sl_row_pool_create(int n)
{
    sl_row_pool *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    if (n <= 0)
        n = cores();
    if (n > SL_ROW_POOL_MAX)
        n = SL_ROW_POOL_MAX;
    p->n = 1;
    if (n > 1) {
        p->mu = sl_os_lock_new();
        p->go = sl_os_cond_new();
        p->done = sl_os_cond_new();
        if (!p->mu || !p->go || !p->done) {
            free_sync(p);
            return p;
        }
        atomic_init(&p->next, 0);
        while (p->n < n && (p->t[p->n - 1] = sl_os_thread_start(worker, p)) != NULL)
            p->n++;
        if (p->n == 1)
            free_sync(p);
    }
    return p;
}

void sl_row_pool_destroy(sl_row_pool *p)
{
    if (!p)
        return;
    if (p->n > 1) {
        sl_os_lock_take(p->mu);
        p->quit = true;
        sl_os_cond_broadcast(p->go);
        sl_os_lock_give(p->mu);
        for (int i = 0; i < p->n - 1; i++)
            sl_os_thread_join(p->t[i]);
        free_sync(p);
    }
    free(p);
}

int sl_row_pool_threads(const sl_row_pool *p)
{
    return p ? p->n : 1;
}

void sl_row_pool_run(sl_row_pool *p, int rows, sl_row_fn fn, void *ctx)
{
    if (rows <= 0)
        return;
    if (!p || p->n == 1 || rows <= CHUNK) {
        fn(ctx, 0, rows);
        return;
    }
    sl_os_lock_take(p->mu);
    p->fn = fn;
    p->ctx = ctx;
    p->rows = rows;
    atomic_store(&p->next, 0);
    p->busy = p->n - 1;
    p->gen++;
    sl_os_cond_broadcast(p->go);
    sl_os_lock_give(p->mu);
    work(p);
    sl_os_lock_take(p->mu);
    while (p->busy > 0)
        sl_os_cond_wait(p->done, p->mu);
    sl_os_lock_give(p->mu);
}
