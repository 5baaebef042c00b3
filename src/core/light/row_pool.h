/*
 * row_pool.h - a few threads that share the rows of an image, kept for as
 * long as their owner (the renderer's view cache) lives, so a frame pays
 * for no thread start.  The one interface the per-pixel views thread
 * through: an OS without C11 threads ports this file alone.
 *
 * A job is fn(ctx, row0, row1) over [0, rows), handed out in small chunks
 * to whichever thread is free (the disc's rows differ in cost); each row
 * is computed by one thread with the same arithmetic, so the result does
 * not depend on the number of threads.
 */
#ifndef SHADING_ROW_POOL_H
#define SHADING_ROW_POOL_H

typedef struct sl_row_pool sl_row_pool;

typedef void (*sl_row_fn)(void *ctx, int row0, int row1);

/* At most this many threads, the caller's included. */
#define SL_ROW_POOL_MAX 16

/* A pool of n threads, the caller's included: n <= 0 asks for the
 * machine's cores, or for SL_THREADS from the environment when that is
 * set (SL_THREADS=1: one thread, for the sanitizer and valgrind runs).
 * NULL when out of memory; a thread that cannot start leaves the pool
 * smaller, never broken. */
sl_row_pool *sl_row_pool_create(int n);
void sl_row_pool_destroy(sl_row_pool *p);
/* The threads a job runs on, the caller's included; 1 for NULL. */
int sl_row_pool_threads(const sl_row_pool *p);
/* Runs fn over the rows and returns when every row is done.  NULL or a
 * one-thread pool: fn(ctx, 0, rows) on the caller's thread. */
void sl_row_pool_run(sl_row_pool *p, int rows, sl_row_fn fn, void *ctx);

#endif
