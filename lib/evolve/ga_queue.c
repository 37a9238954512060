/* The queue of a generation's genomes for tn_ga_fitness_many: workers take the individuals
 * still without a fitness that are this process's share (tn_ga_problem.share_count), in
 * index order, and put their fitness back. */
#include "ga_internal.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>

struct tn_ga_queue {
    tn_ga *ga;
    pthread_mutex_t lock;
    int next;             /* first index not yet handed out */
};

tn_ga_queue *tni_ga_queue_new(tn_ga *ga)
{
    tn_ga_queue *q = calloc(1, sizeof *q);
    if (!q)
        return NULL;
    q->ga = ga;
    pthread_mutex_init(&q->lock, NULL);
    return q;
}

void tni_ga_queue_free(tn_ga_queue *q)
{
    if (!q)
        return;
    pthread_mutex_destroy(&q->lock);
    free(q);
}

void tni_ga_queue_rewind(tn_ga_queue *q)
{
    q->next = 0;
}

int tn_ga_queue_take(tn_ga_queue *q, double *genes)
{
    tn_ga *ga = q->ga;
    int i;
    pthread_mutex_lock(&q->lock);
    for (i = q->next; i < ga->pop && !ga->mine[i]; i++)
        ; /* elites keep their fitness; other processes evaluate their share */
    q->next = i < ga->pop ? i + 1 : i;
    pthread_mutex_unlock(&q->lock);
    if (i >= ga->pop)
        return -1;
    tni_ga_decode(ga, ga->genes + (size_t)i * ga->ngene, genes);
    return i;
}

void tn_ga_queue_put(tn_ga_queue *q, int ticket, double fitness)
{
    if (ticket >= 0 && ticket < q->ga->pop) /* each ticket is one worker's: no lock needed */
        q->ga->fit[ticket] = isfinite(fitness) ? fitness : INFINITY;
}
