/* A fixed thread pool for batches of independent items (see pool.h). */
#include "pool.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

typedef struct helper_arg {
    struct tni_pool *pool;
    int worker;
} helper_arg;

struct tni_pool {
    int threads;          /* workers, the caller included */
    pthread_t *helpers;   /* (threads) helper threads; slot 0 unused (the caller) */
    helper_arg *args;     /* (threads) what each helper is started with; slot 0 unused */
    pthread_mutex_t lock;
    pthread_cond_t wake;  /* a new batch, or shutdown */
    pthread_cond_t idle;  /* the last busy worker finished */
    /* the current batch, guarded by lock */
    tni_pool_job job;
    void *ctx;
    int n;                /* items in the batch */
    int next;             /* next index to hand out */
    int busy;             /* workers still inside the batch */
    unsigned long batch;  /* batch counter, so a helper never joins one batch twice */
    int quit;
};

/* takes items of the current batch until none is left; called with lock held, returns so */
static void drain(tni_pool *p, int worker)
{
    while (p->next < p->n) {
        int i = p->next++;
        pthread_mutex_unlock(&p->lock);
        p->job(p->ctx, i, worker);
        pthread_mutex_lock(&p->lock);
    }
}

static void *helper_main(void *arg)
{
    tni_pool *p = ((helper_arg *)arg)->pool;
    int worker = ((helper_arg *)arg)->worker;
    unsigned long seen = 0;
    pthread_mutex_lock(&p->lock);
    for (;;) {
        while (!p->quit && p->batch == seen)
            pthread_cond_wait(&p->wake, &p->lock);
        if (p->quit)
            break;
        seen = p->batch;
        drain(p, worker);
        if (--p->busy == 0)
            pthread_cond_signal(&p->idle);
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

tn_status tni_pool_new(tni_pool **out, int threads, tn_error *err)
{
    tni_pool *p;
    helper_arg *args;
    int i;
    *out = NULL;
    if (threads < 1)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "thread pool needs at least 1 thread, got %d",
                            threads);
    p = calloc(1, sizeof *p);
    args = calloc((size_t)threads, sizeof *args);
    if (!p || !args) {
        free(p);
        free(args);
        return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "out of memory for a thread pool");
    }
    p->threads = threads;
    p->helpers = calloc((size_t)threads, sizeof *p->helpers);
    p->args = args;
    if (!p->helpers) {
        free(args);
        free(p);
        return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "out of memory for a thread pool");
    }
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->wake, NULL);
    pthread_cond_init(&p->idle, NULL);
    for (i = 1; i < threads; i++) {
        args[i].pool = p;
        args[i].worker = i;
        if (pthread_create(&p->helpers[i], NULL, helper_main, &args[i]) != 0) {
            p->threads = i; /* join only the helpers that started */
            tni_pool_free(p);
            return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0,
                                "could not start thread %d of %d", i + 1, threads);
        }
    }
    *out = p;
    return TN_OK;
}

void tni_pool_run(tni_pool *p, int n, tni_pool_job job, void *ctx)
{
    int i;
    if (p->threads == 1) {
        for (i = 0; i < n; i++)
            job(ctx, i, 0);
        return;
    }
    pthread_mutex_lock(&p->lock);
    p->job = job;
    p->ctx = ctx;
    p->n = n;
    p->next = 0;
    p->busy = p->threads; /* every helper joins the batch, even if there is nothing left */
    p->batch++;
    pthread_cond_broadcast(&p->wake);
    drain(p, 0);
    p->busy--;
    while (p->busy > 0)
        pthread_cond_wait(&p->idle, &p->lock);
    pthread_mutex_unlock(&p->lock);
}

void tni_pool_free(tni_pool *p)
{
    int i;
    if (!p)
        return;
    pthread_mutex_lock(&p->lock);
    p->quit = 1;
    pthread_cond_broadcast(&p->wake);
    pthread_mutex_unlock(&p->lock);
    for (i = 1; i < p->threads; i++)
        pthread_join(p->helpers[i], NULL);
    pthread_cond_destroy(&p->idle);
    pthread_cond_destroy(&p->wake);
    pthread_mutex_destroy(&p->lock);
    free(p->helpers);
    free(p->args);
    free(p);
}
