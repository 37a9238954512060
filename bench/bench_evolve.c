/* Evolution benchmark: falling-fitness evaluations per second on 1 and 2 threads, the scaling
 * ratio, and the projected wall time of one group's full run (population 30, 500 generations).
 *
 *   bench_evolve [--quick] [SCENARIO [RANGES]]
 *
 * Default: models/scenarios/paper-push.yaml with models/ranges/elderly-65-85.yaml, run from the
 * repository's top folder. Each measurement is a real GA: a population of 30 (--quick: 8) for
 * one generation after the initial one, i.e. the random genomes of generation 0 and their first
 * children; later generations fall differently, so the projection is an estimate. The same
 * genomes are evaluated on both thread counts (the GA is deterministic), so the ratio compares
 * equal work. */
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "tentou.h"
#include "timing.h"

static double now_s(void)
{
    return 1e-9 * now_ns();
}

/* evaluations per second of one short GA run on `threads` workers */
static double rate(const tn_scenario *sc, int pop, int threads, long *evals)
{
    tn_fitness *f;
    tn_ga_problem pb;
    tn_ga_params p;
    tn_ga *ga;
    tn_error err;
    double t0, t;
    tn_ga_params_default(&p);
    p.population = pop;
    p.generations = 1;
    p.seed = 1;
    p.threads = threads;
    if (tn_fitness_new(&f, sc, threads, &err) != TN_OK)
        return 0.0;
    tn_fitness_problem(f, NULL, &pb);
    if (tn_ga_new(&ga, &pb, &p, &err) != TN_OK) {
        tn_fitness_free(f);
        return 0.0;
    }
    t0 = now_s();
    if (tn_ga_run(ga, NULL, &err) != TN_OK) {
        tn_ga_free(ga);
        tn_fitness_free(f);
        return 0.0;
    }
    t = now_s() - t0;
    *evals = tn_ga_evaluations(ga);
    tn_ga_free(ga);
    tn_fitness_free(f);
    return (double)*evals / t;
}

int main(int argc, char **argv)
{
    static tn_scenario sc;
    const char *scenario = "models/scenarios/paper-push.yaml";
    const char *ranges = "models/ranges/elderly-65-85.yaml";
    tn_error err;
    char buf[600];
    int i, quick = 0, pop, npos = 0;
    long e1 = 0, e2 = 0, full;
    double r1, r2, t0, load;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--quick"))
            quick = 1;
        else if (npos++ == 0)
            scenario = argv[i];
        else
            ranges = argv[i];
    }
    pop = quick ? 8 : 30;
    t0 = now_s();
    if (tn_scenario_load(&sc, scenario, ranges, &err) != TN_OK) {
        tn_error_format(&err, buf, sizeof buf);
        fprintf(stderr, "bench_evolve: %s\n", buf);
        return 1;
    }
    load = now_s() - t0;
    r1 = rate(&sc, pop, 1, &e1);
    r2 = rate(&sc, pop, 2, &e2);
    if (!(r1 > 0.0) || !(r2 > 0.0)) {
        fprintf(stderr, "bench_evolve: the GA failed\n");
        return 1;
    }
    /* one elite per generation keeps its fitness: 30 + 500 * 29 evaluations */
    full = 30 + 500L * 29;
    printf("evolve: %s, %s (scenario load and settle %.2f s)\n", scenario, ranges, load);
    printf("evolve: %-38s %8.2f eval/s  (%ld evaluations)\n", "fitness, 1 thread", r1, e1);
    printf("evolve: %-38s %8.2f eval/s  (%ld evaluations)\n", "fitness, 2 threads", r2, e2);
    printf("evolve: %-38s %8.2f x  (%ld online cores)\n", "scaling 2 / 1 threads", r2 / r1,
           sysconf(_SC_NPROCESSORS_ONLN));
    printf("evolve: %-38s %8.1f min on 1 thread, %.1f min on 2 (%ld evaluations)\n",
           "projected full run (30 x 500)", full / r1 / 60.0, full / r2 / 60.0, full);
    return 0;
}
