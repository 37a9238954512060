/* Several GAs evaluated by one set of workers (tentou/fitness.h, tn_fitness_shared).
 *
 * Each GA's generation opens its queue here and waits; the workers' lanes take genomes from
 * every open queue, the GA furthest behind first, a ticket naming the GA (ticket % n) and the
 * individual (ticket / n), and a lane's episode starts from its own GA's scenario (settled
 * start, stance, movable ranges: tnl_source.scenario). A queue closes when it has no genome left;
 * its GA goes on once the last of its genomes taken has been put back. */
#include "tentou/fitness.h"
#include "sim/lanes.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

typedef struct member { /* one GA's side */
    struct tn_fitness_shared *f;
    int k;
    tn_fitness *own;    /* its scenario's bounds and fingerprint, its one-by-one episodes */
    tn_ga_queue *queue; /* the generation being evaluated */
    int open;           /* the queue may have genomes left */
    int out;            /* genomes taken and not yet put back */
    long batches;       /* generations evaluated */
    pthread_cond_t done;
} member;

typedef struct shared_worker {
    struct tn_fitness_shared *f;
    int index;
    void *lanes; /* its lane states when width > 1 */
    pthread_t thread;
} shared_worker;

struct tn_fitness_shared {
    int n, nworker, started, width, ngene;
    const tn_scenario *sc[TN_FITNESS_SHARED_MAX];
    member member[TN_FITNESS_SHARED_MAX];
    shared_worker *worker;
    pthread_mutex_t lock;
    pthread_cond_t work; /* a queue opened, or quit */
    int opened;          /* members whose queue is open */
    int quit;
};

/* whether b is a's scenario but for its range table -- movable ranges, stance (start angles,
 * the stance held before the onset), settled start -- and the reflex of its own that the
 * genome replaces: the same model, control and fingerprint once those are a's */
static int alike(const tn_scenario *a, const tn_scenario *b)
{
    tn_scenario *t = malloc(sizeof *t);
    int same;
    if (!t)
        return 0;
    *t = *b;
    memcpy(t->ranges_path, a->ranges_path, sizeof t->ranges_path);
    memcpy(t->model.dof_range, a->model.dof_range, sizeof t->model.dof_range);
    memcpy(t->model.dof_start, a->model.dof_start, sizeof t->model.dof_start);
    memcpy(t->start_dof, a->start_dof, sizeof t->start_dof);
    t->start_pitch = a->start_pitch;
    memcpy(t->control.stand_target, a->control.stand_target, sizeof t->control.stand_target);
    memcpy(t->start_q, a->start_q, sizeof t->start_q);
    memcpy(t->start_anchor, a->start_anchor, sizeof t->start_anchor);
    memcpy(t->start_stuck, a->start_stuck, sizeof t->start_stuck);
    memcpy(t->control.kp, a->control.kp, sizeof t->control.kp);
    memcpy(t->control.target, a->control.target, sizeof t->control.target);
    same = !memcmp(&t->model, &a->model, sizeof t->model) &&
           !memcmp(&t->control, &a->control, sizeof t->control) &&
           tn_fitness_fingerprint(t, NULL) == tn_fitness_fingerprint(a, NULL);
    free(t);
    return same;
}

/* ---- the lanes' source: every open queue ---- */

static int shared_take(void *user, double *genes)
{
    tn_fitness_shared *f = user;
    int ticket = -1;
    pthread_mutex_lock(&f->lock);
    while (f->opened > 0) {
        member *mb = NULL;
        int k, i;
        for (k = 0; k < f->n; k++)
            if (f->member[k].open && (!mb || f->member[k].batches < mb->batches))
                mb = &f->member[k];
        if ((i = tn_ga_queue_take(mb->queue, genes)) >= 0) {
            mb->out++;
            ticket = i * f->n + mb->k;
            break;
        }
        mb->open = 0; /* drained: its GA goes on once the genomes out are back */
        f->opened--;
        if (mb->out == 0)
            pthread_cond_signal(&mb->done);
    }
    pthread_mutex_unlock(&f->lock);
    return ticket;
}

static void shared_put(void *user, int ticket, double damage)
{
    tn_fitness_shared *f = user;
    member *mb = &f->member[ticket % f->n];
    tn_ga_queue_put(mb->queue, ticket / f->n, damage); /* the ticket's alone: no lock */
    pthread_mutex_lock(&f->lock);
    if (--mb->out == 0 && !mb->open)
        pthread_cond_signal(&mb->done);
    pthread_mutex_unlock(&f->lock);
}

static const tn_scenario *shared_scenario(void *user, int ticket)
{
    tn_fitness_shared *f = user;
    return f->sc[ticket % f->n];
}

static int shared_waiting(void *user)
{
    tn_fitness_shared *f = user;
    int opened;
    pthread_mutex_lock(&f->lock);
    opened = f->opened;
    pthread_mutex_unlock(&f->lock);
    return opened > 0;
}

static void *worker_main(void *arg)
{
    shared_worker *w = arg;
    tn_fitness_shared *f = w->f;
    tnl_source src = {shared_take, shared_put, NULL, NULL, shared_scenario, shared_waiting};
    double genes[2 * TN_MAX_DOFS];
    int ticket;
    src.user = f;
    for (;;) {
        int quit;
        pthread_mutex_lock(&f->lock);
        while (!f->quit && f->opened == 0)
            pthread_cond_wait(&f->work, &f->lock);
        quit = f->quit;
        pthread_mutex_unlock(&f->lock);
        if (quit)
            return NULL;
        if (f->width > 1)
            tni_lanes_run(f->width, f->sc[0], w->lanes, &src);
        else
            while ((ticket = shared_take(f, genes)) >= 0)
                shared_put(f, ticket, tn_fitness_eval(genes, f->ngene,
                                                      f->member[ticket % f->n].own, w->index));
    }
}

/* ---- a GA's side ---- */

/* tn_ga_fitness_many: opens the generation's queue to the workers and waits for it */
static void shared_many(tn_ga_queue *q, void *user, int worker)
{
    member *mb = user;
    tn_fitness_shared *f = mb->f;
    if (worker != 0)
        return; /* the GA's other threads: the workers evaluate */
    pthread_mutex_lock(&f->lock);
    mb->queue = q;
    mb->open = 1;
    f->opened++;
    pthread_cond_broadcast(&f->work);
    while (mb->open || mb->out > 0)
        pthread_cond_wait(&mb->done, &f->lock);
    mb->batches++;
    pthread_mutex_unlock(&f->lock);
}

/* tn_ga_fitness, which the GA does not call while fitness_many is set: on the scratch set
 * kept for it (the last), one by one */
static double shared_one(const double *genes, int ngene, void *user, int worker)
{
    member *mb = user;
    (void)worker;
    return tn_fitness_eval(genes, ngene, mb->own, mb->f->nworker);
}

void tn_fitness_shared_free(tn_fitness_shared *f)
{
    int i;
    if (!f)
        return;
    pthread_mutex_lock(&f->lock);
    f->quit = 1;
    pthread_cond_broadcast(&f->work);
    pthread_mutex_unlock(&f->lock);
    for (i = 0; i < f->started; i++)
        pthread_join(f->worker[i].thread, NULL);
    for (i = 0; f->worker && i < f->nworker; i++)
        tni_lanes_free(f->worker[i].lanes);
    for (i = 0; i < f->n; i++) {
        tn_fitness_free(f->member[i].own);
        pthread_cond_destroy(&f->member[i].done);
    }
    pthread_cond_destroy(&f->work);
    pthread_mutex_destroy(&f->lock);
    free(f->worker);
    free(f);
}

tn_status tn_fitness_shared_new(tn_fitness_shared **out, const tn_scenario *const *sc, int n,
                                int workers, int most, tn_error *err)
{
    tn_fitness_shared *f;
    tn_status st;
    int k, w;
    if (!out || !sc)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "shared fitness: no scenarios");
    *out = NULL;
    if (n < 1 || n > TN_FITNESS_SHARED_MAX)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "shared fitness: %d scenarios (1 .. %d)", n, TN_FITNESS_SHARED_MAX);
    if (workers < 1)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "shared fitness: %d workers (needs >= 1)", workers);
    for (k = 0; k < n; k++) {
        if (!sc[k])
            return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "shared fitness: scenario %d is "
                                "missing", k + 1);
        if (k > 0 && !alike(sc[0], sc[k]))
            return tn_error_set(err, TN_ERR_ARG, sc[k]->path, 0, 0,
                                "scenario %d differs from scenario 1 (%s) in more than its "
                                "range table (movable ranges, stance): GAs share their lanes "
                                "only over one body, floor, push, control and episode", k + 1,
                                sc[0]->path);
    }
    if (!(f = calloc(1, sizeof *f)) || !(f->worker = calloc((size_t)workers, sizeof *f->worker))) {
        free(f);
        return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "shared fitness: out of memory");
    }
    pthread_mutex_init(&f->lock, NULL);
    pthread_cond_init(&f->work, NULL);
    f->n = n;
    f->nworker = workers;
    f->ngene = tn_fitness_ngene(sc[0]);
    f->width = tni_lanes_width(sc[0], most);
    for (k = 0; k < n; k++) {
        member *mb = &f->member[k];
        f->sc[k] = sc[k];
        mb->f = f;
        mb->k = k;
        pthread_cond_init(&mb->done, NULL);
        /* a scratch set a worker, one for shared_one; no lanes of its own */
        if ((st = tn_fitness_new(&mb->own, sc[k], workers + 1, err)) != TN_OK ||
            (st = tn_fitness_use_lanes(mb->own, 1, err)) != TN_OK) {
            f->n = k + 1;
            tn_fitness_shared_free(f);
            return st;
        }
    }
    for (w = 0; w < workers; w++) {
        f->worker[w].f = f;
        f->worker[w].index = w;
        if (f->width > 1 && !(f->worker[w].lanes = tni_lanes_new(f->width))) {
            tn_fitness_shared_free(f);
            return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "shared fitness: out of memory");
        }
    }
    for (w = 0; w < workers; w++, f->started++)
        if (pthread_create(&f->worker[w].thread, NULL, worker_main, &f->worker[w]) != 0) {
            tn_fitness_shared_free(f);
            return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0,
                                "shared fitness: could not start worker %d of %d", w + 1,
                                workers);
        }
    *out = f;
    return TN_OK;
}

tn_status tn_fitness_shared_problem(tn_fitness_shared *f, int k, const tn_ga_params *p,
                                    tn_ga_problem *pb, tn_error *err)
{
    if (!f || !pb || k < 0 || k >= f->n)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "shared fitness: no scenario %d",
                            k + 1);
    tn_fitness_problem(f->member[k].own, p, pb);
    pb->fitness = shared_one;
    pb->fitness_many = shared_many;
    pb->user = &f->member[k];
    return TN_OK;
}

const char *tn_fitness_shared_path(const tn_fitness_shared *f)
{
    return f && f->width > 1 ? tni_lanes_set_name(f->worker[0].lanes) : tni_lanes_name(1);
}
