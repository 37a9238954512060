/* The GA's set-up, parameter checks, run loop and accessors; breeding is in ga_ops.c, the
 * checkpoint file in ga_checkpoint.c, the threads in pool.c. */
#include "ga_internal.h"
#include "pool.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

void tn_ga_params_default(tn_ga_params *p)
{
    memset(p, 0, sizeof *p);
    p->population = 30;
    p->generations = 500;
    p->tournament = 2;
    p->crossover = TN_GA_SBX;
    p->sbx_eta = 15.0;
    p->blx_alpha = 0.5;
    p->crossover_prob = 0.9;
    p->mutation_eta = 20.0;
    p->mutation_prob = -1.0; /* 1 / ngene */
    p->elites = 1;
    p->seed = 1;
    p->threads = 1;
}

uint64_t tn_ga_hash(uint64_t h, const void *data, size_t n)
{
    const unsigned char *b = data;
    size_t i;
    for (i = 0; i < n; i++) {
        h ^= b[i];
        h *= 0x100000001b3ULL;
    }
    return h;
}

static tn_status bad(tn_error *err, const char *what)
{
    return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "%s", what);
}

tn_status tn_ga_check(const tn_ga_problem *pb, const tn_ga_params *p, tn_error *err)
{
    int j;
    if (!pb || !p)
        return bad(err, "GA: problem and parameters are required");
    if (pb->ngene < 1 || pb->ngene > TN_GA_MAX_GENES)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "GA: gene count %d is outside 1 .. %d",
                            pb->ngene, TN_GA_MAX_GENES);
    if (!pb->lo || !pb->hi)
        return bad(err, "GA: the problem needs lower and upper bounds");
    if (!pb->fitness)
        return bad(err, "GA: the problem needs a fitness function");
    for (j = 0; j < pb->ngene; j++) {
        double lo = pb->lo[j], hi = pb->hi[j];
        if (!isfinite(lo) || !isfinite(hi))
            return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "GA: gene %d has a non-finite bound",
                                j);
        if (lo > hi)
            return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                                "GA: gene %d has lower bound %g above upper bound %g", j, lo, hi);
        if (pb->log_scale && pb->log_scale[j] && !(lo > 0.0))
            return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                                "GA: gene %d is log-scale but its lower bound %g is not positive",
                                j, lo);
    }
    if (!(p->init_spread >= 0.0 && p->init_spread <= 1.0))
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "GA: init_spread %g is outside [0, 1]",
                            p->init_spread);
    for (j = 0; pb->init_center && j < pb->ngene; j++)
        if (!(pb->init_center[j] >= pb->lo[j] && pb->init_center[j] <= pb->hi[j]))
            return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                                "GA: the initial centre of gene %d (%g) is outside its bounds",
                                j, pb->init_center[j]);
    if (pb->share_count > 1 && (!pb->share || pb->share_index < 0 ||
                                pb->share_index >= pb->share_count))
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "GA: a shared search needs a share function and an index in "
                            "0 .. %d (got %d)", pb->share_count - 1, pb->share_index);
    if (p->population < 2 || p->population > TN_GA_MAX_POPULATION)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "GA: population %d is outside 2 .. %d",
                            p->population, TN_GA_MAX_POPULATION);
    if (p->generations < 0)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "GA: generations %d is negative",
                            p->generations);
    if (p->tournament < 1 || p->tournament > p->population)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "GA: tournament size %d is outside 1 .. population (%d)",
                            p->tournament, p->population);
    if (p->crossover != TN_GA_SBX && p->crossover != TN_GA_BLX)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "GA: unknown crossover %d (0 = SBX, 1 = BLX-alpha)", p->crossover);
    if (!(p->sbx_eta > 0.0) || !isfinite(p->sbx_eta))
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "GA: SBX eta %g must be positive",
                            p->sbx_eta);
    if (!(p->blx_alpha >= 0.0) || !isfinite(p->blx_alpha))
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "GA: BLX alpha %g must be >= 0",
                            p->blx_alpha);
    if (!(p->crossover_prob >= 0.0 && p->crossover_prob <= 1.0))
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "GA: crossover probability %g is outside [0, 1]", p->crossover_prob);
    if (!(p->mutation_eta > 0.0) || !isfinite(p->mutation_eta))
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "GA: mutation eta %g must be positive", p->mutation_eta);
    if (!(p->mutation_prob <= 1.0)) /* negative means 1/ngene; NaN fails here */
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "GA: mutation probability %g is above 1 (negative means 1/genes)",
                            p->mutation_prob);
    if (p->elites < 0 || p->elites >= p->population)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "GA: elites %d is outside 0 .. population-1 (%d)", p->elites,
                            p->population - 1);
    if (p->threads < 0)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "GA: thread count %d is negative (0 means all cores)", p->threads);
    return TN_OK;
}

static int resolve_threads(int asked, int pop)
{
    long n = asked;
    if (n == 0) {
        n = sysconf(_SC_NPROCESSORS_ONLN);
        if (n < 1)
            n = 1;
    }
    return n > pop ? pop : (int)n; /* more workers than individuals would idle */
}

tn_status tn_ga_new(tn_ga **out, const tn_ga_problem *pb, const tn_ga_params *p, tn_error *err)
{
    tn_ga *ga;
    size_t n, pop;
    int j;
    tn_status st;
    if (!out)
        return bad(err, "GA: no place for the result");
    *out = NULL;
    if ((st = tn_ga_check(pb, p, err)) != TN_OK)
        return st;
    ga = calloc(1, sizeof *ga);
    if (!ga)
        return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "GA: out of memory");
    n = (size_t)pb->ngene;
    pop = (size_t)p->population;
    ga->ngene = pb->ngene;
    ga->pop = p->population;
    ga->par = *p;
    if (ga->par.mutation_prob < 0.0)
        ga->par.mutation_prob = 1.0 / (double)pb->ngene;
    ga->threads = resolve_threads(p->threads, p->population);
    ga->par.threads = ga->threads;
    ga->fitness = pb->fitness;
    ga->fitness_many = pb->fitness_many;
    ga->user = pb->user;
    ga->share_count = pb->share_count > 1 ? pb->share_count : 1;
    ga->share_index = ga->share_count > 1 ? pb->share_index : 0;
    ga->share = ga->share_count > 1 ? pb->share : NULL;
    ga->share_user = pb->share_user;
    ga->fingerprint = pb->fingerprint;
    ga->lo = malloc(n * sizeof *ga->lo);
    ga->hi = malloc(n * sizeof *ga->hi);
    ga->lo_real = malloc(n * sizeof *ga->lo_real);
    ga->hi_real = malloc(n * sizeof *ga->hi_real);
    ga->logs = calloc(n, 1);
    ga->center = malloc(n * sizeof *ga->center);
    ga->mine = malloc(pop);
    ga->part = malloc(pop * sizeof *ga->part);
    ga->genes = malloc(pop * n * sizeof *ga->genes);
    ga->fit = malloc(pop * sizeof *ga->fit);
    ga->best_genes = malloc(n * sizeof *ga->best_genes);
    ga->next_genes = malloc(pop * n * sizeof *ga->next_genes);
    ga->next_fit = malloc(pop * sizeof *ga->next_fit);
    ga->spare = malloc(n * sizeof *ga->spare);
    ga->order = malloc(pop * sizeof *ga->order);
    ga->rank = malloc(pop * sizeof *ga->rank);
    ga->decoded = malloc((size_t)ga->threads * n * sizeof *ga->decoded);
    ga->queue = tni_ga_queue_new(ga);
    if (!ga->queue || !ga->lo || !ga->hi || !ga->lo_real || !ga->hi_real || !ga->logs || !ga->center || !ga->mine || !ga->part || !ga->genes ||
        !ga->fit || !ga->best_genes || !ga->next_genes || !ga->next_fit || !ga->spare ||
        !ga->order || !ga->rank || !ga->decoded) {
        tn_ga_free(ga);
        return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "GA: out of memory");
    }
    ga->bounds_hash = tn_ga_hash(TN_GA_HASH_INIT, &ga->ngene, sizeof ga->ngene);
    for (j = 0; j < pb->ngene; j++) {
        int lg = pb->log_scale && pb->log_scale[j];
        ga->logs[j] = (unsigned char)lg;
        ga->lo_real[j] = pb->lo[j];
        ga->hi_real[j] = pb->hi[j];
        ga->lo[j] = lg ? log(pb->lo[j]) : pb->lo[j];
        ga->hi[j] = lg ? log(pb->hi[j]) : pb->hi[j];
        if (pb->init_center)
            ga->center[j] = lg ? log(pb->init_center[j]) : pb->init_center[j];
        else
            ga->center[j] = 0.5 * (ga->lo[j] + ga->hi[j]);
        ga->bounds_hash = tn_ga_hash(ga->bounds_hash, &pb->lo[j], sizeof pb->lo[j]);
        ga->bounds_hash = tn_ga_hash(ga->bounds_hash, &pb->hi[j], sizeof pb->hi[j]);
        ga->bounds_hash = tn_ga_hash(ga->bounds_hash, &ga->logs[j], 1);
    }
    ga->generation = -1;
    ga->best_fit = INFINITY;
    memcpy(ga->best_genes, ga->lo, n * sizeof *ga->lo);
    tni_ga_init_population(ga);
    *out = ga;
    return TN_OK;
}

void tn_ga_free(tn_ga *ga)
{
    if (!ga)
        return;
    free(ga->lo);
    free(ga->hi);
    free(ga->lo_real);
    free(ga->hi_real);
    free(ga->logs);
    free(ga->center);
    free(ga->mine);
    free(ga->part);
    free(ga->genes);
    free(ga->fit);
    free(ga->best_genes);
    free(ga->next_genes);
    free(ga->next_fit);
    free(ga->spare);
    free(ga->order);
    free(ga->rank);
    free(ga->decoded);
    tni_ga_queue_free(ga->queue);
    free(ga);
}

/* ---- evaluation: one pool item per individual still without a fitness ---- */

static void evaluate_one(void *ctx, int i, int worker)
{
    tn_ga *ga = ctx;
    double *real = ga->decoded + (size_t)worker * ga->ngene;
    double f;
    if (!ga->mine[i])
        return; /* an elite (already known), or another process's share */
    tni_ga_decode(ga, ga->genes + (size_t)i * ga->ngene, real);
    f = ga->fitness(real, ga->ngene, ga->user, worker);
    ga->fit[i] = isfinite(f) ? f : INFINITY; /* a failed evaluation is the worst, not a crash */
}

/* one pool item per worker: its share of the queue, many at once */
static void evaluate_many(void *ctx, int i, int worker)
{
    tn_ga *ga = ctx;
    (void)i;
    ga->fitness_many(ga->queue, ga->user, worker);
}

static long evaluate(tn_ga *ga, tni_pool *pool)
{
    long todo = 0;
    int i;
    /* this process's share: every share_count-th individual still without a fitness */
    for (i = 0; i < ga->pop; i++) {
        ga->mine[i] = isnan(ga->fit[i]) && todo % ga->share_count == ga->share_index;
        todo += isnan(ga->fit[i]) != 0;
    }
    if (ga->fitness_many) {
        tni_ga_queue_rewind(ga->queue);
        tni_pool_run(pool, ga->threads, evaluate_many, ga);
        for (i = 0; i < ga->pop; i++)
            if (ga->mine[i] && isnan(ga->fit[i]))
                ga->fit[i] = INFINITY; /* never put back: counts as failed, not as a crash */
    } else {
        tni_pool_run(pool, ga->pop, evaluate_one, ga);
    }
    if (ga->share) { /* the others' shares: -0.0 is the identity of addition (x + -0.0 is x
                      * for every x, -0.0 included), so the sum is exact in any order */
        for (i = 0; i < ga->pop; i++)
            ga->part[i] = ga->mine[i] ? ga->fit[i] : -0.0;
        ga->share(ga->part, ga->pop, ga->share_user);
        for (i = 0; i < ga->pop; i++)
            if (isnan(ga->fit[i]))
                ga->fit[i] = ga->part[i];
    }
    ga->evaluations += todo + ga->inherited;
    return todo;
}

/* statistics of the current generation; also advances the best-ever genome */
static void summarise(tn_ga *ga, tn_ga_progress *pr, long calls)
{
    double sum = 0.0, sq = 0.0, best = INFINITY, worst = -INFINITY;
    int i, ibest = -1, nfin = 0;
    for (i = 0; i < ga->pop; i++) {
        double f = ga->fit[i];
        if (ibest < 0 || f < ga->fit[ibest])
            ibest = i;
        if (!isfinite(f))
            continue;
        nfin++;
        sum += f;
        if (f > worst)
            worst = f;
    }
    best = ga->fit[ibest];
    if (best < ga->best_fit) { /* strictly: ties keep the earlier genome */
        ga->best_fit = best;
        memcpy(ga->best_genes, ga->genes + (size_t)ibest * ga->ngene,
               (size_t)ga->ngene * sizeof *ga->best_genes);
    }
    memset(pr, 0, sizeof *pr);
    pr->generation = ga->generation;
    pr->generations = ga->par.generations;
    pr->best = best;
    pr->best_ever = ga->best_fit;
    pr->invalid = ga->pop - nfin;
    pr->evaluations = ga->evaluations;
    pr->new_evaluations = calls + ga->inherited;
    pr->inherited = ga->inherited;
    pr->seconds = ga->seconds;
    if (nfin == 0) {
        pr->mean = pr->worst = pr->std = NAN;
        return;
    }
    pr->mean = sum / nfin;
    pr->worst = worst;
    for (i = 0; i < ga->pop; i++)
        if (isfinite(ga->fit[i]))
            sq += (ga->fit[i] - pr->mean) * (ga->fit[i] - pr->mean);
    pr->std = sqrt(sq / nfin);
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int tn_ga_run(tn_ga *ga, const tn_ga_run_opts *opts, tn_error *err)
{
    tn_ga_run_opts none;
    tni_pool *pool;
    tn_status st;
    int rc = TN_OK;
    if (!ga)
        return bad(err, "GA: no GA to run");
    if (!opts) {
        memset(&none, 0, sizeof none);
        opts = &none;
    }
    tn_error_clear(err);
    if ((st = tni_pool_new(&pool, ga->threads, err)) != TN_OK)
        return st;
    while (ga->generation < ga->par.generations) {
        tn_ga_progress pr;
        double t0 = now_seconds();
        long calls;
        ga->inherited = 0;
        if (ga->generation >= 0)
            tni_ga_breed(ga);
        calls = evaluate(ga, pool);
        ga->generation++;
        ga->seconds += now_seconds() - t0;
        summarise(ga, &pr, calls);
        if (opts->checkpoint && (st = tn_ga_save(ga, opts->checkpoint, err)) != TN_OK) {
            rc = st;
            break;
        }
        if (opts->callback && opts->callback(&pr, opts->callback_user) != 0) {
            rc = TN_GA_STOPPED;
            break;
        }
        if (opts->stop && *opts->stop) {
            rc = TN_GA_STOPPED;
            break;
        }
    }
    tni_pool_free(pool);
    /* a stop requested during the last generation is not a stop: the run is complete */
    if (rc == TN_GA_STOPPED && ga->generation >= ga->par.generations)
        rc = TN_OK;
    return rc;
}

int tn_ga_generation(const tn_ga *ga) { return ga->generation; }
int tn_ga_threads(const tn_ga *ga) { return ga->threads; }
long tn_ga_evaluations(const tn_ga *ga) { return ga->evaluations; }
int tn_ga_population(const tn_ga *ga) { return ga->pop; }
int tn_ga_ngene(const tn_ga *ga) { return ga->ngene; }

double tn_ga_best(const tn_ga *ga, double *genes)
{
    if (genes)
        tni_ga_decode(ga, ga->best_genes, genes);
    return ga->best_fit;
}

double tn_ga_individual(const tn_ga *ga, int i, double *genes)
{
    if (i < 0 || i >= ga->pop)
        return NAN;
    if (genes)
        tni_ga_decode(ga, ga->genes + (size_t)i * ga->ngene, genes);
    return ga->fit[i];
}
