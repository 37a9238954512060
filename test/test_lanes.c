/* Tests of the lanes (lib/sim/lanes*.c on lib/engine/stage_*.h): several falls stepped side
 * by side in SIMD lanes give, genome by genome, the bit-identical damage of the one-by-one
 * path (tn_fitness_eval), whatever their neighbours, the number of genomes, a lane that blows
 * up, or the GA that asks -- at every width the processor has (8 with AVX-512, 4 with AVX2). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "tentou.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define SCENARIO "models/scenarios/paper-push.yaml"
#define MAXG 40

static tn_scenario elderly, adult, coarse;

static int setup(void **ctx)
{
    tn_error err;
    (void)ctx;
    if (tn_scenario_load(&elderly, SCENARIO, "models/ranges/elderly-65-85.yaml", &err) != TN_OK ||
        tn_scenario_prepare(&elderly, &err) != TN_OK ||
        tn_scenario_load(&adult, SCENARIO, "models/ranges/adult-30-50.yaml", &err) != TN_OK ||
        tn_scenario_prepare(&adult, &err) != TN_OK) {
        char buf[600];
        tn_error_format(&err, buf, sizeof buf);
        fprintf(stderr, "%s\n", buf);
        return -1;
    }
    /* a step too long for the stiff floor: some falls blow up, some do not */
    coarse = elderly;
    coarse.model.opt.timestep = 0.0025;
    return 0;
}

/* n random genomes within the scenario's bounds (kp log-uniform) */
static void random_genomes(const tn_scenario *sc, uint64_t seed, int n, double *g)
{
    double lo[2 * TN_MAX_DOFS], hi[2 * TN_MAX_DOFS];
    unsigned char lg[2 * TN_MAX_DOFS];
    int i, j, ng = tn_fitness_ngene(sc);
    tn_rng r = tn_rng_stream(seed, 0, 0);
    assert_int_equal(tn_fitness_bounds(sc, lo, hi, lg, NULL), TN_OK);
    for (i = 0; i < n; i++)
        for (j = 0; j < ng; j++) {
            double u = tn_rng_uniform(&r);
            g[i * ng + j] = lg[j] ? exp(log(lo[j]) + u * (log(hi[j]) - log(lo[j])))
                                  : lo[j] + u * (hi[j] - lo[j]);
        }
}

/* the widths this processor has: the lanes must be there where it has the instructions */
static int widths(int *w)
{
    int n = 0;
#if (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__)
    if (__builtin_cpu_supports("avx512f"))
        w[n++] = 8;
    if (__builtin_cpu_supports("avx2"))
        w[n++] = 4;
#endif
    w[n++] = 1;
    return n;
}

static tn_fitness *evaluator(const tn_scenario *sc, int width)
{
    tn_fitness *f;
    assert_int_equal(tn_fitness_new(&f, sc, 1, NULL), TN_OK);
    assert_int_equal(tn_fitness_use_lanes(f, width, NULL), TN_OK);
    assert_int_equal(tn_fitness_lanes(f), width);
    return f;
}

/* lanes against the one-by-one path, genome by genome, bit for bit, at every width; returns
 * the infinite ones */
static int compare(const tn_scenario *sc, uint64_t seed, int n)
{
    static double g[MAXG * 2 * TN_MAX_DOFS];
    double many[MAXG], one[MAXG];
    int i, ng = tn_fitness_ngene(sc), blown = 0, w[3], nw = widths(w), k;
    assert_true(n <= MAXG);
    random_genomes(sc, seed, n, g);
    for (k = 0; k < nw; k++) {
        tn_fitness *f = evaluator(sc, w[k]);
        tn_fitness_eval_many(f, g, n, many, 0);
        for (i = 0, blown = 0; i < n; i++) {
            one[i] = tn_fitness_eval(g + i * ng, ng, f, 0);
            if (memcmp(&one[i], &many[i], sizeof one[i]) != 0)
                fail_msg("genome %d of %d, %d lanes: D %.17g, one by one %.17g", i, n, w[k],
                         many[i], one[i]);
            blown += isinf(one[i]) != 0;
        }
        tn_fitness_free(f);
    }
    return blown;
}

/* 13 genomes of each group: refills, and idle lanes at the end (13 = 3 * 4 + 1 = 8 + 5) */
static void match_scalar(void **ctx)
{
    static double g[13 * 2 * TN_MAX_DOFS];
    double d[13];
    tn_fitness *f;
    int i, distinct = 0, w[3];
    (void)ctx;
    assert_int_equal(compare(&elderly, 11, 13), 0);
    assert_int_equal(compare(&adult, 12, 13), 0);
    /* real, different falls: every D is a sum of floor force peaks of over 1 kN */
    widths(w);
    f = evaluator(&elderly, w[0]); /* the widest */
    random_genomes(&elderly, 11, 13, g);
    tn_fitness_eval_many(f, g, 13, d, 0);
    for (i = 0; i < 13; i++) {
        assert_true(d[i] > 1000.0 && isfinite(d[i]));
        distinct += i > 0 && d[i] != d[i - 1];
    }
    printf("    13 falls, D from %.1f to %.1f, identical to the one-by-one path (%s)\n", d[0],
           d[12], tn_fitness_path(f));
    assert_int_equal(distinct, 12);
    tn_fitness_free(f);
}

/* none, one and five genomes (fewer and more than the lanes) */
static void any_count(void **ctx)
{
    double none = -1.0;
    int w[3];
    tn_fitness *f;
    (void)ctx;
    widths(w);
    f = evaluator(&elderly, w[0]);
    tn_fitness_eval_many(f, NULL, 0, &none, 0);
    assert_true(none == -1.0);
    tn_fitness_eval_many(f, NULL, 1, &none, 1); /* no such worker: the worst, not a crash */
    assert_true(isinf(none));
    tn_fitness_free(f);
    assert_int_equal(compare(&elderly, 21, 1), 0);
    assert_int_equal(compare(&elderly, 22, 5), 0);
}

/* a lane whose fall blows up gives +inf, as the scalar path does, and spoils no neighbour */
static void blown_lane(void **ctx)
{
    int blown;
    (void)ctx;
    blown = compare(&coarse, 31, 12);
    printf("    %d of 12 falls blew up at a 2.5 ms step\n", blown);
    assert_true(blown > 0 && blown < 12);
}

/* a GA run through fitness_many equals one through the plain fitness, on 2 threads */
static void ga_paths_identical(void **ctx)
{
    double best[2][2 * TN_MAX_DOFS + 1], fit[2][10];
    int path, i;
    (void)ctx;
    for (path = 0; path < 2; path++) {
        tn_fitness *f;
        tn_ga_problem pb;
        tn_ga_params p;
        tn_ga *ga;
        tn_ga_params_default(&p);
        p.population = 10;
        p.generations = 2;
        p.seed = 3;
        p.threads = 2;
        assert_int_equal(tn_fitness_new(&f, &elderly, 2, NULL), TN_OK);
        tn_fitness_problem(f, &p, &pb);
        if (path == 1)
            pb.fitness_many = NULL;
        else if (tn_fitness_lanes(f) > 1)
            assert_non_null(pb.fitness_many);
        assert_int_equal(tn_ga_new(&ga, &pb, &p, NULL), TN_OK);
        assert_int_equal(tn_ga_run(ga, NULL, NULL), TN_OK);
        assert_int_equal(tn_ga_evaluations(ga), 10 + 2 * 9);
        best[path][42] = tn_ga_best(ga, best[path]);
        for (i = 0; i < 10; i++)
            fit[path][i] = tn_ga_individual(ga, i, NULL);
        tn_ga_free(ga);
        tn_fitness_free(f);
    }
    printf("    best D %.6f through the lanes and %.6f one by one\n", best[0][42], best[1][42]);
    assert_true(isfinite(best[0][42]));
    assert_memory_equal(best[0], best[1], 43 * sizeof(double));
    assert_memory_equal(fit[0], fit[1], sizeof fit[0]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(match_scalar),
        cmocka_unit_test(any_count),
        cmocka_unit_test(blown_lane),
        cmocka_unit_test(ga_paths_identical),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
