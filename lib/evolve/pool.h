/* Internal: a fixed pool of POSIX threads that runs "for i in [0, n): job(ctx, i, worker)".
 * Created once, reused for many batches; the calling thread takes part as worker 0, so a pool
 * of 1 starts no thread at all. Indices are handed out one at a time, so the order in which
 * items run is unspecified: a job must depend only on its index. Not installed. */
#ifndef TENTOU_POOL_H
#define TENTOU_POOL_H

#include "tentou/base.h"

typedef struct tni_pool tni_pool;
/* One item of a batch: index in [0, n), worker in [0, threads). */
typedef void (*tni_pool_job)(void *ctx, int index, int worker);

/* Starts threads - 1 helper threads (threads >= 1); *out is owned by the caller. */
tn_status tni_pool_new(tni_pool **out, int threads, tn_error *err);
/* Runs job for every index in [0, n) and returns when all are done. */
void tni_pool_run(tni_pool *p, int n, tni_pool_job job, void *ctx);
void tni_pool_free(tni_pool *p); /* joins the helpers and frees p; p may be NULL */

#endif
