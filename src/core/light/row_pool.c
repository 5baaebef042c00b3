/* row_pool.c - the rows of an image over a few C11 threads (see
 * row_pool.h).  The caller works too: a job on n threads wakes n - 1. */
#include "core/light/row_pool.h"

#include <stdatomic.h>
#include <stdbool.h>
#include <stdlib.h>
#include <unistd.h>

#if !defined(__STDC_NO_THREADS__)
#include <threads.h>
#endif

/* Rows per chunk: small enough that the threads finish together (a row
 * of the disc at 1280x960 is some 0.1 ms), large enough that the shared
 * counter is touched rarely. */
#define CHUNK 8

struct sl_row_pool {
    int n; /* threads, the caller's included */
#if !defined(__STDC_NO_THREADS__)
    thrd_t t[SL_ROW_POOL_MAX];
    mtx_t mu;
    cnd_t go, done;
    unsigned long gen; /* the job's number: a worker runs each once */
    int busy;          /* workers still on the job */
    bool quit;
    sl_row_fn fn;
    void *ctx;
    int rows;
    atomic_int next; /* the first row not yet handed out */
#endif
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
        n = sysconf(_SC_NPROCESSORS_ONLN);
    }
    if (n < 1)
        return 1;
    return n < SL_ROW_POOL_MAX ? (int)n : SL_ROW_POOL_MAX;
}

#if !defined(__STDC_NO_THREADS__)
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
    mtx_lock(&p->mu);
    for (;;) {
        while (!p->quit && p->gen == seen)
            cnd_wait(&p->go, &p->mu);
        if (p->quit)
            break;
        seen = p->gen;
        mtx_unlock(&p->mu);
        work(p);
        mtx_lock(&p->mu);
        if (--p->busy == 0)
            cnd_signal(&p->done);
    }
    mtx_unlock(&p->mu);
    return 0;
}
#endif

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
#if !defined(__STDC_NO_THREADS__)
    if (n > 1) {
        if (mtx_init(&p->mu, mtx_plain) != thrd_success)
            return p;
        if (cnd_init(&p->go) != thrd_success) {
            mtx_destroy(&p->mu);
            return p;
        }
        if (cnd_init(&p->done) != thrd_success) {
            cnd_destroy(&p->go);
            mtx_destroy(&p->mu);
            return p;
        }
        atomic_init(&p->next, 0);
        while (p->n < n && thrd_create(&p->t[p->n - 1], worker, p) == thrd_success)
            p->n++;
        if (p->n == 1) {
            cnd_destroy(&p->done);
            cnd_destroy(&p->go);
            mtx_destroy(&p->mu);
        }
    }
#endif
    return p;
}

void sl_row_pool_destroy(sl_row_pool *p)
{
    if (!p)
        return;
#if !defined(__STDC_NO_THREADS__)
    if (p->n > 1) {
        mtx_lock(&p->mu);
        p->quit = true;
        cnd_broadcast(&p->go);
        mtx_unlock(&p->mu);
        for (int i = 0; i < p->n - 1; i++)
            thrd_join(p->t[i], NULL);
        cnd_destroy(&p->done);
        cnd_destroy(&p->go);
        mtx_destroy(&p->mu);
    }
#endif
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
#if !defined(__STDC_NO_THREADS__)
    mtx_lock(&p->mu);
    p->fn = fn;
    p->ctx = ctx;
    p->rows = rows;
    atomic_store(&p->next, 0);
    p->busy = p->n - 1;
    p->gen++;
    cnd_broadcast(&p->go);
    mtx_unlock(&p->mu);
    work(p);
    mtx_lock(&p->mu);
    while (p->busy > 0)
        cnd_wait(&p->done, &p->mu);
    mtx_unlock(&p->mu);
#endif
}
