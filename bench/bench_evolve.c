/* Evolution benchmark: falling-fitness evaluations per second per core, side by side in 8
 * lanes (AVX-512) handing a generation's last episodes to 4 lanes (what every GA runs), in 8
 * to the end, in 4 (AVX2) and one by one, as far as the processor has them, and the widest on
 * 2 threads; then the paper's whole experiment run for real.
 *
 *   bench_evolve [--quick] [SCENARIO [RANGES RANGES]]
 *
 * Default: models/scenarios/paper-push.yaml with the elderly and adult range tables, run from
 * the repository's top folder.
 *
 * Rates: a real GA, population 30, generation 0 and its first children (59 evaluations), on
 * the elderly table; each configuration evaluates the same genomes (the GA is deterministic),
 * and the configurations take turns over 3 rounds, medians reported, so that the ratios
 * compare equal work on the same machine moment.
 *
 * The whole experiment (skipped with --quick): both groups, population 30, 500 generations,
 * seed 1, twice: as `make paper` runs them -- both groups at once, one GA per core, each on
 * one thread (no barrier between the cores at every generation), on the path tentou evolve
 * takes (printed) -- and with both GAs' evaluations on one set of lanes of 2 workers
 * (tn_fitness_shared), so that neither a group that finishes first nor a generation's end
 * idles a core. Its wall time is the target's number (<= 60 s on 2 cores); both ways must
 * evolve the same best D. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tentou.h"
#include "timing.h"

#define ROUNDS 3
#define CONFIGS 5

static double now_s(void)
{
    return 1e-9 * now_ns();
}

/* sums the children that took a parent's fitness */
static int count_inherited(const tn_ga_progress *p, void *user)
{
    *(long *)user += p->inherited;
    return 0;
}

/* seconds of the GA run of problem pb with p, -1 if it failed; the evaluations, of them the
 * inherited ones (may be NULL), and the best D */
static double evolve(const tn_ga_problem *pb, const tn_ga_params *p, long *evals,
                     long *inherited, double *best)
{
    tn_ga_run_opts o;
    tn_ga *ga;
    double t0, t = -1.0;
    long kept = 0;
    if (tn_ga_new(&ga, pb, p, NULL) != TN_OK)
        return -1.0;
    memset(&o, 0, sizeof o);
    o.callback = count_inherited;
    o.callback_user = &kept;
    t0 = now_s();
    if (tn_ga_run(ga, &o, NULL) == TN_OK) {
        t = now_s() - t0;
        *evals = tn_ga_evaluations(ga);
        if (inherited)
            *inherited = kept;
        if (best)
            *best = tn_ga_best(ga, NULL);
    }
    tn_ga_free(ga);
    return t;
}

static void ga_params(int pop, int gens, int threads, tn_ga_params *p)
{
    tn_ga_params_default(p);
    p->population = pop;
    p->generations = gens;
    p->seed = 1;
    p->threads = threads;
}

/* seconds of a GA run of pop x gens on `threads` workers, at most `lanes` side by side,
 * handing a generation's last episodes to narrower lanes or not (narrow); the evaluations, of
 * them the inherited ones (may be NULL), and the best D */
static double run_ga(const tn_scenario *sc, int pop, int gens, int threads, int lanes,
                     int narrow, long *evals, long *inherited, double *best)
{
    tn_fitness *f;
    tn_ga_problem pb;
    tn_ga_params p;
    double t = -1.0;
    ga_params(pop, gens, threads, &p);
    if (tn_fitness_new(&f, sc, threads, NULL) != TN_OK)
        return -1.0;
    if (tn_fitness_use_lanes(f, lanes, NULL) == TN_OK) {
        tn_fitness_narrow_tail(f, narrow);
        tn_fitness_problem(f, &p, &pb);
        t = evolve(&pb, &p, evals, inherited, best);
    }
    tn_fitness_free(f);
    return t;
}

typedef struct group_run {
    const tn_scenario *sc;
    tn_fitness_shared *shared; /* NULL: a GA of its own on one thread */
    int k;                     /* its scenario in shared */
    double seconds, best;
    long evals, inherited;
} group_run;

static void *full_run(void *arg)
{
    group_run *g = arg;
    tn_ga_problem pb;
    tn_ga_params p;
    if (!g->shared) {
        g->seconds = run_ga(g->sc, 30, 500, 1, 8, 1, &g->evals, &g->inherited, &g->best);
        return NULL;
    }
    ga_params(30, 500, 1, &p);
    if (tn_fitness_shared_problem(g->shared, g->k, &p, &pb, NULL) == TN_OK)
        g->seconds = evolve(&pb, &p, &g->evals, &g->inherited, &g->best);
    return NULL;
}

/* The paper's whole experiment: both groups at once, each GA on a core of its own (shared
 * NULL) or both on shared's workers; its wall time, -1 if a run failed, the runs in g. */
static double experiment(const tn_scenario *sc, tn_fitness_shared *shared, group_run g[2])
{
    pthread_t th[2];
    double t0 = now_s();
    int i;
    for (i = 0; i < 2; i++) {
        g[i].sc = &sc[i];
        g[i].shared = shared;
        g[i].k = i;
        g[i].seconds = -1.0;
        if (pthread_create(&th[i], NULL, full_run, &g[i]) != 0)
            return -1.0;
    }
    for (i = 0; i < 2; i++)
        pthread_join(th[i], NULL);
    t0 = now_s() - t0;
    for (i = 0; i < 2; i++)
        if (!(g[i].seconds > 0.0))
            return -1.0;
    return t0;
}

static double median3(double *x)
{
    qsort(x, ROUNDS, sizeof *x, cmp_double);
    return x[ROUNDS / 2];
}

int main(int argc, char **argv)
{
    static tn_scenario sc[2];
    const char *scenario = "models/scenarios/paper-push.yaml";
    const char *ranges[2] = {"models/ranges/elderly-65-85.yaml", "models/ranges/adult-30-50.yaml"};
    /* the configurations: at most this many side by side, on threads, handing over or not */
    static const int most[CONFIGS] = {8, 8, 4, 1, 8}, threads[CONFIGS] = {1, 1, 1, 1, 2};
    static const int narrow[CONFIGS] = {1, 0, 1, 1, 1};
    double secs[CONFIGS][ROUNDS], rate[CONFIGS];
    tn_error err;
    char buf[600], path[CONFIGS][120];
    int i, r, c, quick = 0, npos = 0, width[CONFIGS];
    long evals = 0;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--quick"))
            quick = 1;
        else if (npos == 0) {
            scenario = argv[i];
            npos++;
        } else if (npos <= 2) {
            ranges[npos++ - 1] = argv[i];
        }
    }
    for (i = 0; i < 2; i++)
        if (tn_scenario_load(&sc[i], scenario, ranges[i], &err) != TN_OK ||
            tn_scenario_prepare(&sc[i], &err) != TN_OK) {
            tn_error_format(&err, buf, sizeof buf);
            fprintf(stderr, "bench_evolve: %s\n", buf);
            return 1;
        }
    for (c = 0; c < CONFIGS; c++) { /* the path each configuration gets on this processor */
        tn_fitness *f;
        if (tn_fitness_new(&f, &sc[0], 1, &err) != TN_OK ||
            tn_fitness_use_lanes(f, most[c], &err) != TN_OK)
            return 1;
        tn_fitness_narrow_tail(f, narrow[c]);
        width[c] = tn_fitness_lanes(f);
        snprintf(path[c], sizeof path[c], "%s", tn_fitness_path(f));
        if (c == 0)
            printf("evolve: %s, %s (GA evaluations: %s)\n", scenario, ranges[0], path[c]);
        tn_fitness_free(f);
    }
    for (r = 0; r < ROUNDS; r++)
        for (c = 0; c < CONFIGS; c++) {
            if (c > 0 && c < 4 && !strcmp(path[c], path[c - 1])) {
                secs[c][r] = secs[c - 1][r]; /* not on this processor: the same path again */
                continue;
            }
            secs[c][r] = run_ga(&sc[0], 30, 1, threads[c], most[c], narrow[c], &evals, NULL,
                                NULL);
            if (!(secs[c][r] > 0.0)) {
                fprintf(stderr, "bench_evolve: the GA failed\n");
                return 1;
            }
        }
    for (c = 0; c < CONFIGS; c++) {
        rate[c] = (double)evals / median3(secs[c]);
        snprintf(buf, sizeof buf, "%d side by side%s, %d thread%s%s", width[c],
                 width[c] == 8 ? (narrow[c] ? ", tail in 4" : " to the end") : "", threads[c],
                 threads[c] > 1 ? "s" : "", c > 0 && c < 4 && !strcmp(path[c], path[c - 1]) ?
                 " (again)" : "");
        printf("evolve: %-38s %8.2f eval/s  (median of %d x %ld evaluations)\n", buf, rate[c],
               ROUNDS, evals);
    }
    printf("evolve: %-38s %8.2f x\n", "tail in 4 / 8 to the end, per core", rate[0] / rate[1]);
    printf("evolve: %-38s %8.2f x\n", "8 lanes / one by one, per core", rate[0] / rate[3]);
    printf("evolve: %-38s %8.2f x\n", "4 lanes / one by one, per core", rate[2] / rate[3]);
    printf("evolve: %-38s %8.2f x  (%ld online cores)\n", "scaling 2 / 1 threads, widest",
           rate[4] / rate[0], sysconf(_SC_NPROCESSORS_ONLN));
    if (quick)
        return 0;
    { /* a GA per core, then both on one set of lanes of 2 workers, in the same command */
        const tn_scenario *both[2] = {&sc[0], &sc[1]};
        tn_fitness_shared *shared;
        group_run g[2][2];
        double wall[2];
        int s;
        if (tn_fitness_shared_new(&shared, both, 2, 2, 8, &err) != TN_OK) {
            tn_error_format(&err, buf, sizeof buf);
            fprintf(stderr, "bench_evolve: %s\n", buf);
            return 1;
        }
        for (s = 0; s < 2; s++)
            if (!((wall[s] = experiment(sc, s ? shared : NULL, g[s])) > 0.0)) {
                fprintf(stderr, "bench_evolve: the full run failed\n");
                return 1;
            }
        for (s = 0; s < 2; s++)
            for (i = 0; i < 2; i++)
                printf("evolve: full run 30 x 500, %-27s %8.1f s  (%s; %ld evaluations, %ld of "
                       "them children that took a parent's D; %.1f eval/s, best D %.1f)\n",
                       ranges[i], g[s][i].seconds, s ? "one set of lanes" : "a core each",
                       g[s][i].evals, g[s][i].inherited,
                       (double)g[s][i].evals / g[s][i].seconds, g[s][i].best);
        printf("evolve: %-38s %8.1f s = %.2f min  (both groups at once, a GA per core, GA "
               "evaluations: %s)\n", "the paper's whole experiment, seed 1", wall[0],
               wall[0] / 60.0, path[0]);
        printf("evolve: %-38s %8.1f s = %.2f min  (both GAs on one set of lanes, 2 workers: "
               "%s; %.3f x the GA per core; target <= 60 s)\n",
               "the paper's whole experiment, seed 1", wall[1], wall[1] / 60.0,
               tn_fitness_shared_path(shared), wall[1] / wall[0]);
        for (i = 0; i < 2; i++)
            if (g[0][i].best != g[1][i].best || g[0][i].evals != g[1][i].evals) {
                fprintf(stderr, "bench_evolve: %s: the shared lanes evolved another best D\n",
                        ranges[i]);
                return 1;
            }
        tn_fitness_shared_free(shared);
    }
    return 0;
}
