/* Tests of the falling fitness (tentou/fitness.h): the genome's bounds and log scale, the
 * fitness equal to the damage of the same episode run by hand, bit-identical GA results on 1
 * and 2 threads, the fingerprint, and GA parameter files. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "tentou.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define SCENARIO "models/scenarios/paper-push.yaml"
#define ELDERLY "models/ranges/elderly-65-85.yaml"
#define ADULT "models/ranges/adult-30-50.yaml"
#define DEG (3.14159265358979323846 / 180.0)

static tn_scenario elderly, adult;

static int setup(void **ctx)
{
    tn_error err;
    (void)ctx;
    if (tn_scenario_load(&elderly, SCENARIO, ELDERLY, &err) != TN_OK ||
        tn_scenario_prepare(&elderly, &err) != TN_OK ||
        tn_scenario_load(&adult, SCENARIO, ADULT, &err) != TN_OK ||
        tn_scenario_prepare(&adult, &err) != TN_OK) {
        char buf[600];
        tn_error_format(&err, buf, sizeof buf);
        fprintf(stderr, "%s\n", buf);
        return -1;
    }
    return 0;
}

/* 42 genes: kp of every DOF on [1, 1000] log scale, then its target within the range table's
 * numbers (checked against values read off models/ranges/elderly-65-85.yaml) */
static void bounds(void **ctx)
{
    double lo[128], hi[128];
    unsigned char lg[128];
    int j, n, waist, knee;
    (void)ctx;
    n = elderly.model.ndof;
    assert_int_equal(n, 21);
    assert_int_equal(tn_fitness_ngene(&elderly), 42);
    assert_int_equal(tn_fitness_bounds(&elderly, lo, hi, lg, NULL), TN_OK);
    for (j = 0; j < n; j++) {
        assert_true(lo[j] == 1.0 && hi[j] == 1000.0 && lg[j] == 1);
        assert_true(lo[n + j] == elderly.model.dof_range[j][0]);
        assert_true(hi[n + j] == elderly.model.dof_range[j][1]);
        assert_int_equal(lg[n + j], 0);
    }
    waist = tn_model_dof_index(&elderly.model, "waist_y");
    assert_true(waist >= 0);
    assert_true(fabs(lo[n + waist] - -13 * DEG) < 1e-12 && fabs(hi[n + waist] - -1 * DEG) < 1e-12);
    knee = tn_model_dof_index(&elderly.model, "r_knee_y");
    assert_true(knee >= 0);
    assert_true(fabs(lo[n + knee] - -127 * DEG) < 1e-12 && fabs(hi[n + knee] - -32 * DEG) < 1e-12);
    /* a kp range that is not 0 < min <= max is refused */
    {
        static tn_scenario bad;
        bad = elderly;
        bad.reflex_kp_range[0] = 0.0;
        assert_int_equal(tn_fitness_bounds(&bad, lo, hi, lg, NULL), TN_ERR_ARG);
    }
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* The GA's initial population seen through the fitness problem: every gene inside its bounds;
 * kp log-uniform (median near sqrt(1 * 1000) = 31.6, two thirds below 100; a uniform draw
 * would put the median near 500 and a tenth below 100), targets spread over the whole range. */
static void decoding(void **ctx)
{
    enum { POP = 300 };
    tn_fitness *f;
    tn_ga_problem pb;
    tn_ga_params p;
    tn_ga *ga;
    static double kp[POP * 21];
    double g[42], below100 = 0, lo_part = 0, hi_part = 0;
    int i, j, n = 21, nk = 0;
    (void)ctx;
    assert_int_equal(tn_fitness_new(&f, &elderly, 1, NULL), TN_OK);
    tn_ga_params_default(&p);
    p.population = POP;
    p.generations = 0;
    tn_fitness_problem(f, &p, &pb);
    assert_int_equal(pb.ngene, 42);
    assert_int_equal(tn_ga_new(&ga, &pb, &p, NULL), TN_OK);
    for (i = 0; i < POP; i++) {
        tn_ga_individual(ga, i, g);
        for (j = 0; j < n; j++) {
            double t = g[n + j], a = elderly.model.dof_range[j][0];
            double b = elderly.model.dof_range[j][1];
            assert_true(g[j] >= 1.0 && g[j] <= 1000.0);
            assert_true(t >= a && t <= b);
            kp[nk++] = g[j];
            below100 += g[j] < 100.0;
            if (b > a) {
                lo_part += t < a + 0.1 * (b - a);
                hi_part += t > b - 0.1 * (b - a);
            }
        }
    }
    qsort(kp, (size_t)nk, sizeof kp[0], cmp_double);
    printf("    kp median %.1f, %.0f%% below 100; targets in the outer tenths: %.1f%% / %.1f%%\n",
           kp[nk / 2], 100.0 * below100 / nk, 100.0 * lo_part / nk, 100.0 * hi_part / nk);
    assert_true(kp[nk / 2] > 20.0 && kp[nk / 2] < 50.0);
    assert_true(below100 / nk > 0.6 && below100 / nk < 0.73);
    assert_true(lo_part / nk > 0.07 && hi_part / nk > 0.07); /* uniform: 10% each */
    tn_ga_free(ga);
    tn_fitness_free(f);
}

/* a fixed genome: kp 50 everywhere, targets at 30% of each range */
static void sample_genome(const tn_scenario *sc, double *g)
{
    int j, n = sc->model.ndof;
    for (j = 0; j < n; j++) {
        g[j] = 50.0 + j;
        g[n + j] = sc->model.dof_range[j][0] +
                   0.3 * (sc->model.dof_range[j][1] - sc->model.dof_range[j][0]);
    }
}

/* The genome's control: kp and targets from the genes, rates 0, everything else the scenario's. */
static void control_of_genome(void **ctx)
{
    static tn_control c;
    double g[42], back[42];
    int j, n = 21;
    (void)ctx;
    sample_genome(&elderly, g);
    memset(&c, 0x55, sizeof c);
    tn_fitness_control(&elderly, g, &c);
    for (j = 0; j < n; j++) {
        assert_true(c.kp[j] == g[j]);
        assert_true(c.target[j] == g[n + j]);
        assert_true(c.target_vel[j] == 0.0);
        assert_true(c.kv[j] == elderly.control.kv[j]);
        assert_true(c.stand_kp[j] == elderly.control.stand_kp[j]);
    }
    assert_true(c.onset == elderly.control.onset);
    tn_fitness_genes(&elderly, &c, back);
    assert_memory_equal(back, g, sizeof g);
}

/* The fitness is exactly the D of the same episode run by hand, on every worker, repeatedly
 * (the scratch is reset), and it is not the D of the scenario's own control. */
static void equals_episode(void **ctx)
{
    static tn_damage d;
    static tn_control c;
    tn_fitness *f;
    tn_state *s = tn_state_new(&elderly.model);
    double g[42], f0, f1, f0b, own;
    int j, n = 21;
    (void)ctx;
    sample_genome(&elderly, g);
    /* by hand, from the public pieces only */
    c = elderly.control;
    for (j = 0; j < n; j++) {
        c.kp[j] = g[j];
        c.target[j] = g[n + j];
        c.target_vel[j] = 0.0;
    }
    assert_int_equal(tn_scenario_start(&elderly, s, NULL), TN_OK);
    tn_damage_init(&d, &elderly.model, elderly.head_link);
    assert_int_equal(tn_episode_run(&elderly, &c, s, &d, NULL, NULL, NULL), TN_OK);
    assert_int_equal(tn_fitness_new(&f, &elderly, 2, NULL), TN_OK);
    f0 = tn_fitness_eval(g, 42, f, 0);
    f1 = tn_fitness_eval(g, 42, f, 1);
    f0b = tn_fitness_eval(g, 42, f, 0);
    printf("    by hand D = %.6f, fitness %.6f / %.6f / %.6f\n", d.damage, f0, f1, f0b);
    assert_true(d.damage > 1000.0); /* a real fall, with floor forces */
    assert_true(f0 == d.damage && f1 == d.damage && f0b == d.damage);
    /* the scenario's own control falls differently */
    assert_int_equal(tn_scenario_start(&elderly, s, NULL), TN_OK);
    tn_damage_init(&d, &elderly.model, elderly.head_link);
    assert_int_equal(tn_episode_run(&elderly, NULL, s, &d, NULL, NULL, NULL), TN_OK);
    own = d.damage;
    assert_true(fabs(own - f0) > 1.0);
    /* tn_fitness_episode replays the same fall */
    assert_int_equal(tn_fitness_episode(&elderly, g, s, &d, NULL, NULL, NULL), TN_OK);
    assert_true(d.damage == f0);
    /* wrong worker or gene count: the worst fitness, not a crash */
    assert_true(isinf(tn_fitness_eval(g, 42, f, 2)));
    assert_true(isinf(tn_fitness_eval(g, 42, f, -1)));
    assert_true(isinf(tn_fitness_eval(g, 41, f, 0)));
    tn_fitness_free(f);
    assert_int_equal(tn_fitness_new(&f, &elderly, 0, NULL), TN_ERR_ARG);
    assert_null(f);
    tn_fitness_free(NULL);
    tn_state_free(s);
}

static void run_ga(int threads, double *best, double *fits)
{
    tn_fitness *f;
    tn_ga_problem pb;
    tn_ga_params p;
    tn_ga *ga;
    int i;
    tn_ga_params_default(&p);
    p.population = 4;
    p.generations = 1;
    p.seed = 7;
    p.threads = threads;
    assert_int_equal(tn_fitness_new(&f, &elderly, threads, NULL), TN_OK);
    tn_fitness_problem(f, &p, &pb);
    assert_int_equal(tn_ga_new(&ga, &pb, &p, NULL), TN_OK);
    assert_int_equal(tn_ga_threads(ga), threads);
    assert_int_equal(tn_ga_run(ga, NULL, NULL), TN_OK);
    best[42] = tn_ga_best(ga, best);
    for (i = 0; i < 4; i++)
        fits[i] = tn_ga_individual(ga, i, NULL);
    tn_ga_free(ga);
    tn_fitness_free(f);
}

/* A small evolution is bit-identical on 1 and 2 threads. */
static void threads_identical(void **ctx)
{
    double b1[43], b2[43], f1[4], f2[4];
    (void)ctx;
    run_ga(1, b1, f1);
    run_ga(2, b2, f2);
    printf("    best D %.6f on 1 and %.6f on 2 threads\n", b1[42], b2[42]);
    assert_true(isfinite(b1[42]) && b1[42] > 0.0);
    assert_memory_equal(b1, b2, sizeof b1);
    assert_memory_equal(f1, f2, sizeof f1);
}

/* The fingerprint follows the range table and the search, not the threads or generations. */
static void fingerprint(void **ctx)
{
    static tn_scenario again;
    tn_ga_params p, q;
    uint64_t h;
    (void)ctx;
    tn_ga_params_default(&p);
    h = tn_fitness_fingerprint(&elderly, &p);
    assert_int_equal(tn_scenario_load(&again, SCENARIO, ELDERLY, NULL), TN_OK);
    assert_int_equal(tn_scenario_prepare(&again, NULL), TN_OK);
    assert_true(tn_fitness_fingerprint(&again, &p) == h);
    assert_true(tn_fitness_fingerprint(&adult, &p) != h);
    q = p;
    q.threads = 8;
    q.generations = 3;
    assert_true(tn_fitness_fingerprint(&elderly, &q) == h);
    q.seed = 2;
    assert_true(tn_fitness_fingerprint(&elderly, &q) != h);
    q = p;
    q.population = 31;
    assert_true(tn_fitness_fingerprint(&elderly, &q) != h);
    again.push[0].force[0] = -900.0;
    assert_true(tn_fitness_fingerprint(&again, &p) != h);
}

static const char *write_temp(const char *text, char *path)
{
    FILE *f;
    strcpy(path, "/tmp/tentou-fitness-XXXXXX");
    {
        int fd = mkstemp(path);
        assert_true(fd >= 0);
        close(fd);
    }
    f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
    return path;
}

/* GA parameter files: values read, absent keys kept, bad ones refused at their line. */
static void params_file(void **ctx)
{
    char path[64], msg[600];
    tn_ga_params p;
    tn_error err;
    (void)ctx;
    tn_ga_params_default(&p);
    write_temp("population: 12\ngenerations: 40\ncrossover: blx\nblx_alpha: 0.3\nseed: 99\n"
               "mutation_prob: 0.05\n", path);
    assert_int_equal(tn_ga_params_load(&p, path, &err), TN_OK);
    remove(path);
    assert_int_equal(p.population, 12);
    assert_int_equal(p.generations, 40);
    assert_int_equal(p.crossover, TN_GA_BLX);
    assert_true(p.blx_alpha == 0.3 && p.mutation_prob == 0.05 && p.seed == 99);
    assert_int_equal(p.tournament, 2);   /* kept */
    assert_true(p.sbx_eta == 15.0);      /* kept */
    {
        static const char *const bad[][2] = {
            {"population: 12\npopulaton: 3\n", ":2:1: error: unknown key 'populaton'"},
            {"population: 1\n", ":1:13: error: 'population' must be within 2 .. 100000"},
            {"crossover: uniform\n", ":1:12: error: expected one of"},
            {"seed: -4\n", ":1:7: error: 'seed' must be a non-negative integer"},
            {"crossover_prob: 1.5\n", "'crossover_prob' must be within [0, 1]"},
            {"elites: two\n", "expected an integer"},
        };
        size_t i;
        for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
            tn_ga_params before = p;
            write_temp(bad[i][0], path);
            assert_int_not_equal(tn_ga_params_load(&p, path, &err), TN_OK);
            remove(path);
            tn_error_format(&err, msg, sizeof msg);
            if (!strstr(msg, bad[i][1]))
                fail_msg("'%s' gave '%s', expected '%s'", bad[i][0], msg, bad[i][1]);
            assert_memory_equal(&before, &p, sizeof p); /* untouched on error */
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bounds),
        cmocka_unit_test(decoding),
        cmocka_unit_test(control_of_genome),
        cmocka_unit_test(equals_episode),
        cmocka_unit_test(threads_identical),
        cmocka_unit_test(fingerprint),
        cmocka_unit_test(params_file),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
