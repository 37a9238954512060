/* The driver of test/same_bits.sh: what a build of the library computes, printed exactly, so
 * that builds with other compilers and flags can be compared bit for bit.
 *
 * It prints the damage of 9 random genomes of the paper's push on the elderly table evaluated
 * side by side (tn_fitness_eval_many: the SIMD lanes where the processor has them) as hex
 * floats, after checking each against the one-by-one path (tn_fitness_eval); then the rows of
 * a fixed short evolution (population 8, 3 generations, seed 7, 2 threads) in the format of
 * the first six columns of `tentou evolve`'s fitness.csv. Exit 1 when a lane and the
 * one-by-one path disagree, 2 when the scenario does not load. */
#include "tentou.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define NGENOME 9 /* more than 8 lanes: one lane is refilled */

static int on_generation(const tn_ga_progress *g, void *user)
{
    (void)user;
    printf("%d,%.17g,%.17g,%.17g,%.17g,%ld\n", g->generation, g->best, g->mean, g->worst, g->std,
           g->evaluations);
    return 0;
}

int main(int argc, char **argv)
{
    static tn_scenario sc;
    static double genes[NGENOME * 2 * TN_MAX_DOFS];
    double lo[2 * TN_MAX_DOFS], hi[2 * TN_MAX_DOFS], many[NGENOME];
    unsigned char lg[2 * TN_MAX_DOFS];
    const char *dir = argc > 1 ? argv[1] : ".";
    char path[2][1024];
    tn_error err;
    tn_fitness *f;
    tn_ga_params p;
    tn_ga_problem pb;
    tn_ga_run_opts ro;
    tn_ga *ga;
    tn_rng r = tn_rng_stream(5, 0, 0);
    int i, j, ng, bad = 0;

    snprintf(path[0], sizeof path[0], "%s/models/scenarios/paper-push.yaml", dir);
    snprintf(path[1], sizeof path[1], "%s/models/ranges/elderly-65-85.yaml", dir);
    if (tn_scenario_load(&sc, path[0], path[1], &err) != TN_OK ||
        tn_scenario_prepare(&sc, &err) != TN_OK) {
        char buf[600];
        tn_error_format(&err, buf, sizeof buf);
        fprintf(stderr, "same_bits: %s\n", buf);
        return 2;
    }
    ng = tn_fitness_ngene(&sc);
    if (tn_fitness_bounds(&sc, lo, hi, lg, NULL) != TN_OK || tn_fitness_new(&f, &sc, 2, NULL))
        return 2;
    for (i = 0; i < NGENOME; i++)
        for (j = 0; j < ng; j++) {
            double u = tn_rng_uniform(&r);
            genes[i * ng + j] = lg[j] ? exp(log(lo[j]) + u * (log(hi[j]) - log(lo[j])))
                                      : lo[j] + u * (hi[j] - lo[j]);
        }
    tn_fitness_eval_many(f, genes, NGENOME, many, 0);
    for (i = 0; i < NGENOME; i++) {
        double one = tn_fitness_eval(genes + i * ng, ng, f, 1);
        if (memcmp(&one, &many[i], sizeof one) != 0) {
            fprintf(stderr, "same_bits: genome %d: %d lanes give D %a, one by one %a\n", i,
                    tn_fitness_lanes(f), many[i], one);
            bad = 1;
        }
        printf("D %d %a\n", i, many[i]);
    }

    tn_ga_params_default(&p);
    p.population = 8;
    p.generations = 3;
    p.seed = 7;
    p.threads = 2;
    tn_fitness_problem(f, NULL, &pb);
    memset(&ro, 0, sizeof ro);
    ro.callback = on_generation;
    if (tn_ga_new(&ga, &pb, &p, NULL) != TN_OK || tn_ga_run(ga, &ro, NULL) != 0)
        return 2;
    tn_ga_free(ga);
    tn_fitness_free(f);
    return bad;
}
