/* Tests of the lanes (lib/sim/lanes*.c on lib/engine/stage_*.h): several falls stepped side
 * by side in SIMD lanes give, genome by genome, the bit-identical damage of the one-by-one
 * path (tn_fitness_eval), whatever their neighbours, the number of genomes, a lane that blows
 * up, or the GA that asks -- at every width the processor has (8 with AVX-512, 4 with AVX2),
 * on the humanoid, on the humanoid with prismatic DOFs and on one with tilted axes. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "tentou.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define SCENARIO "models/scenarios/paper-push.yaml"
#define MAXG 40

static tn_scenario elderly, adult, coarse, round_body;

/* The elderly scenario's body with round limbs: the head a sphere, each arm and leg segment
 * the capsule along its box's longest edge (the feet stay boxes, to stand on), settled anew. */
static tn_status make_round(tn_error *err)
{
    static const double along[3][9] = {{0, 0, 1, 1, 0, 0, 0, 1, 0},
                                       {0, 1, 0, 0, 0, 1, 1, 0, 0},
                                       {1, 0, 0, 0, 1, 0, 0, 0, 1}};
    tn_model *m = &round_body.model;
    tn_status st;
    int g;
    round_body = elderly;
    for (g = 0; g < m->ngeom; g++) {
        const char *name = m->link_name[m->geom_link[g]];
        double *s = m->geom_size[g];
        int a = s[0] > s[1] ? (s[0] > s[2] ? 0 : 2) : (s[1] > s[2] ? 1 : 2);
        double r = 0.5 * (s[(a + 1) % 3] > s[(a + 2) % 3] ? s[(a + 1) % 3] : s[(a + 2) % 3]);
        if (strstr(name, "foot") || !strcmp(name, "pelvis") || !strcmp(name, "torso"))
            continue;
        if (!strcmp(name, "head")) {
            m->geom_type[g] = TN_GEOM_SPHERE;
            s[0] = 0.5 * s[a];
            s[1] = s[2] = 0;
            continue;
        }
        m->geom_type[g] = TN_GEOM_CAPSULE;
        memcpy(m->geom_rot[g], along[a], sizeof along[a]);
        s[1] = s[a] > 2 * r ? s[a] - 2 * r : 0;
        s[0] = r;
        s[2] = 0;
    }
    if ((st = tn_model_finish(m, err)))
        return st;
    return tn_scenario_prepare(&round_body, err);
}

static int setup(void **ctx)
{
    tn_error err;
    (void)ctx;
    if (tn_scenario_load(&elderly, SCENARIO, "models/ranges/elderly-65-85.yaml", &err) != TN_OK ||
        tn_scenario_prepare(&elderly, &err) != TN_OK ||
        tn_scenario_load(&adult, SCENARIO, "models/ranges/adult-30-50.yaml", &err) != TN_OK ||
        tn_scenario_prepare(&adult, &err) != TN_OK || make_round(&err) != TN_OK) {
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

/* the same with spheres and capsules, whose friction anchors roll: 13 genomes, every one
 * falling onto round limbs */
static void match_scalar_round(void **ctx)
{
    static double g[13 * 2 * TN_MAX_DOFS];
    double d[13];
    tn_fitness *f;
    int i, w[3], round = 0;
    (void)ctx;
    for (i = 0; i < round_body.model.ngeom; i++)
        round += round_body.model.geom_type[i] != TN_GEOM_BOX;
    assert_int_equal(round, 11); /* the head and ten limb segments */
    assert_int_equal(compare(&round_body, 13, 13), 0);
    widths(w);
    f = evaluator(&round_body, w[0]);
    random_genomes(&round_body, 13, 13, g);
    tn_fitness_eval_many(f, g, 13, d, 0);
    for (i = 0; i < 13; i++)
        assert_true(d[i] > 1000.0 && isfinite(d[i]));
    printf("    13 falls on round limbs, D from %.1f to %.1f, identical to the one-by-one path "
           "(%s)\n", d[0], d[12], tn_fitness_path(f));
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

/* The 8 lanes hand a batch's last episodes to 4 lanes: genome by genome the same bits as the
 * 8 lanes to the end (and as one by one: compare() runs with the hand-over, the default), the
 * hand-over seen to happen (13 genomes: the last 4 of the batch end in the 4); on a processor
 * without both widths, nothing to hand over. */
static void tail_hand_over(void **ctx)
{
    static double g[13 * 2 * TN_MAX_DOFS];
    const tn_scenario *group[2] = {&elderly, &adult};
    double d[2][13];
    int k, on, i, w[3];
    (void)ctx;
    widths(w);
    for (k = 0; k < 2; k++) {
        tn_fitness *f = evaluator(group[k], w[0]);
        random_genomes(group[k], 41 + k, 13, g);
        for (on = 0; on < 2; on++) {
            long before = tn_fitness_narrowed(f);
            tn_fitness_narrow_tail(f, on);
            tn_fitness_eval_many(f, g, 13, d[on], 0);
            if (!on || w[0] != 8)
                assert_int_equal(tn_fitness_narrowed(f), before);
            else
                assert_true(tn_fitness_narrowed(f) > before);
        }
        assert_memory_equal(d[0], d[1], sizeof d[0]);
        for (i = 0; i < 13; i++)
            assert_true(isfinite(d[1][i]) && d[1][i] > 1000.0);
        printf("    %s: 13 falls, %ld of them ended in 4 lanes, identical (%s)\n",
               k ? "adult" : "elderly", tn_fitness_narrowed(f), tn_fitness_path(f));
        tn_fitness_free(f);
    }
}

/* what fitness.csv writes of a generation, and every individual's fitness (GA callback) */
typedef struct ga_rows {
    tn_ga *ga;
    int n;
    double row[4][6], fit[4][10];
} ga_rows;

static int keep_row(const tn_ga_progress *p, void *user)
{
    ga_rows *r = user;
    int i;
    assert_true(r->n < 4);
    r->row[r->n][0] = p->best;
    r->row[r->n][1] = p->best_ever;
    r->row[r->n][2] = p->mean;
    r->row[r->n][3] = p->worst;
    r->row[r->n][4] = p->std;
    r->row[r->n][5] = (double)p->evaluations;
    for (i = 0; i < 10; i++)
        r->fit[r->n][i] = tn_ga_individual(r->ga, i, NULL);
    r->n++;
    return 0;
}

/* the short fixed evolution of these tests: 10 x 2, seed 5, one thread */
static void short_evolution(tn_ga_params *p)
{
    tn_ga_params_default(p);
    p->population = 10;
    p->generations = 2;
    p->seed = 5;
    p->threads = 1;
}

/* A short fixed evolution of sc (short_evolution) on an evaluator of its own,
 * handing a generation's last episodes to 4 lanes or not (narrow): its rows into rows; returns
 * the episodes handed over. */
static long alone_evolution(const tn_scenario *sc, int narrow, ga_rows *rows)
{
    tn_fitness *f;
    tn_ga_problem pb;
    tn_ga_params p;
    tn_ga_run_opts o;
    long narrowed;
    short_evolution(&p);
    assert_int_equal(tn_fitness_new(&f, sc, 1, NULL), TN_OK);
    tn_fitness_narrow_tail(f, narrow);
    tn_fitness_problem(f, &p, &pb);
    memset(rows, 0, sizeof *rows);
    assert_int_equal(tn_ga_new(&rows->ga, &pb, &p, NULL), TN_OK);
    memset(&o, 0, sizeof o);
    o.callback = keep_row;
    o.callback_user = rows;
    assert_int_equal(tn_ga_run(rows->ga, &o, NULL), TN_OK);
    assert_int_equal(rows->n, 3);
    narrowed = tn_fitness_narrowed(f);
    tn_ga_free(rows->ga);
    tn_fitness_free(f);
    return narrowed;
}

/* Each group's evolution with and without the hand-over: every generation's row and every
 * individual's fitness the same bits. */
static void tail_same_evolution(void **ctx)
{
    const tn_scenario *group[2] = {&elderly, &adult};
    static ga_rows rows[2];
    long narrowed = 0;
    int k;
    (void)ctx;
    for (k = 0; k < 2; k++) {
        assert_int_equal(alone_evolution(group[k], 0, &rows[0]), 0);
        narrowed += alone_evolution(group[k], 1, &rows[1]);
        assert_true(isfinite(rows[0].row[2][1]));
        assert_memory_equal(rows[0].row, rows[1].row, sizeof rows[0].row);
        assert_memory_equal(rows[0].fit, rows[1].fit, sizeof rows[0].fit);
    }
    if (widths((int[3]){0}) == 3) /* 8 and 4 lanes: the hand-over ran */
        assert_true(narrowed > 0);
    printf("    both groups, 10 x 2: the same generations with %ld episodes ended in 4 lanes\n",
           narrowed);
}

/* ---- several GAs on one set of lanes (tn_fitness_shared) ---- */

typedef struct shared_run {
    tn_fitness_shared *f;
    int k;
    ga_rows rows;
    tn_status st;
} shared_run;

/* keep_row for a GA in a thread of its own, where cmocka cannot fail: a fifth row stops it */
static int keep_row_quietly(const tn_ga_progress *p, void *user)
{
    ga_rows *r = user;
    return r->n >= 4 || keep_row(p, user);
}

/* alone_evolution's evolution of group k, its evaluations on f's workers */
static void *shared_evolution(void *arg)
{
    shared_run *r = arg;
    tn_ga_problem pb;
    tn_ga_params p;
    tn_ga_run_opts o;
    short_evolution(&p);
    memset(&r->rows, 0, sizeof r->rows);
    memset(&o, 0, sizeof o);
    o.callback = keep_row_quietly;
    o.callback_user = &r->rows;
    if ((r->st = tn_fitness_shared_problem(r->f, r->k, &p, &pb, NULL)) == TN_OK &&
        (r->st = tn_ga_new(&r->rows.ga, &pb, &p, NULL)) == TN_OK) {
        r->st = tn_ga_run(r->rows.ga, &o, NULL);
        tn_ga_free(r->rows.ga);
    }
    return NULL;
}

/* Both groups' evolutions at once on one set of lanes (2 workers, every width the processor
 * has), the reflex 50 ms after the push so that the stance held before it counts too: each
 * generation's row and every fitness the bits of the group's evolution alone, so each lane
 * ran with its own group's ranges, stance and start (the groups' rows differ). */
static void shared_same_evolution(void **ctx)
{
    static tn_scenario group[2];
    const tn_scenario *both[2] = {&group[0], &group[1]};
    static ga_rows alone[2];
    int w[3], nw = widths(w), i, k;
    (void)ctx;
    group[0] = elderly;
    group[1] = adult;
    for (k = 0; k < 2; k++) {
        group[k].control.onset = 0.05;
        alone_evolution(&group[k], 1, &alone[k]);
    }
    assert_true(memcmp(group[0].control.stand_target, group[1].control.stand_target,
                       sizeof group[0].control.stand_target) != 0);
    assert_true(memcmp(alone[0].fit, alone[1].fit, sizeof alone[0].fit) != 0);
    for (i = 0; i < nw; i++) {
        static shared_run run[2];
        pthread_t th[2];
        tn_fitness_shared *f;
        assert_int_equal(tn_fitness_shared_new(&f, both, 2, 2, w[i], NULL), TN_OK);
        for (k = 0; k < 2; k++) {
            run[k].f = f;
            run[k].k = k;
            assert_int_equal(pthread_create(&th[k], NULL, shared_evolution, &run[k]), 0);
        }
        for (k = 0; k < 2; k++)
            assert_int_equal(pthread_join(th[k], NULL), 0);
        printf("    both groups on one set of %s: the generations of each alone\n",
               tn_fitness_shared_path(f));
        tn_fitness_shared_free(f);
        for (k = 0; k < 2; k++) {
            assert_int_equal(run[k].st, TN_OK);
            assert_int_equal(run[k].rows.n, 3);
            assert_memory_equal(run[k].rows.row, alone[k].row, sizeof alone[k].row);
            assert_memory_equal(run[k].rows.fit, alone[k].fit, sizeof alone[k].fit);
        }
    }
}

/* Scenarios that differ in more than ranges and start do not share lanes: a longer step, a
 * round body. */
static void shared_refuses_other_scenarios(void **ctx)
{
    const tn_scenario *step[2] = {&elderly, &coarse}, *body[2] = {&elderly, &round_body};
    tn_fitness_shared *f = NULL;
    tn_error err;
    char buf[600];
    (void)ctx;
    assert_int_equal(tn_fitness_shared_new(&f, step, 2, 1, 8, &err), TN_ERR_ARG);
    assert_null(f);
    tn_error_format(&err, buf, sizeof buf);
    assert_non_null(strstr(buf, "scenario 2 differs from scenario 1"));
    assert_int_equal(tn_fitness_shared_new(&f, body, 2, 1, 8, &err), TN_ERR_ARG);
    assert_int_equal(tn_fitness_shared_new(&f, step, 2, 0, 8, &err), TN_ERR_ARG);
    assert_int_equal(tn_fitness_shared_new(&f, step, 0, 1, 8, &err), TN_ERR_ARG);
}

/* ---- prismatic DOFs: the humanoid with a slide at each elbow ---- */

/* Edits of a file copied line by line: a line equal to edit[0] becomes edit[1]. The slides
 * go in before the elbow's hinge: the right one along Y, the left one along X, each stopped at
 * +-3 cm by a limit spring of 20 kN/m. */
typedef const char *const edit[2];
static edit body_edits[] = {
    {"      - name: r_elbow_y\n",
     "      - name: r_elbow_slide\n        type: prismatic\n        axis: Y\n        sign: +1\n"
     "        motion: lateral\n        range: [-0.03, 0.03]\n        limit_stiffness: 20000\n"
     "        limit_damping: 100\n      - name: r_elbow_y\n"},
    {"      - name: l_elbow_y\n",
     "      - name: l_elbow_slide\n        type: prismatic\n        axis: X\n        sign: -1\n"
     "        motion: forward\n        range: [-0.03, 0.03]\n        limit_stiffness: 20000\n"
     "        limit_damping: 100\n      - name: l_elbow_y\n"},
};
static edit scenario_edits[] = {
    {"body: ../humanoid.yaml\n", "body: body.yaml\n"},
    {"ranges: ../ranges/elderly-65-85.yaml", "ranges: ranges.yaml\n"},
};

/* copies file `from` to `to` with n edits (a line equal to, or for a line without its
 * newline starting with, edit[0] becomes edit[1]) and `append` at the end; returns the number
 * of lines edited */
static int copy_edited(const char *from, const char *to, edit *e, int n, const char *append)
{
    FILE *in = fopen(from, "r"), *out = fopen(to, "w");
    char line[1024];
    int done = 0, i;
    assert_non_null(in);
    assert_non_null(out);
    while (fgets(line, sizeof line, in)) {
        const char *put = line;
        for (i = 0; i < n; i++)
            if (strncmp(line, e[i][0], strlen(e[i][0])) == 0) {
                put = e[i][1];
                done++;
                break;
            }
        fputs(put, out);
    }
    if (append)
        fputs(append, out);
    fclose(in);
    assert_int_equal(fclose(out), 0);
    return done;
}

/* the largest distance a slide moved from the stance over a fall */
typedef struct slide_travel {
    int dof[2];
    double start[2], most;
} slide_travel;

static int track_slides(const tn_model *m, const tn_state *s, void *user)
{
    slide_travel *t = user;
    int i;
    (void)m;
    for (i = 0; i < 2; i++)
        t->most = fmax(t->most, fabs(s->q[7 + t->dof[i]] - t->start[i]));
    return 0;
}

/* The humanoid with n body edits and `ranges` appended to the elderly range table, as a
 * prepared scenario in a fresh folder (dir; files body.yaml, ranges.yaml, scenario.yaml). */
static void load_edited(edit *e, int n, const char *ranges_append, char dir[256], tn_scenario *sc)
{
    char body[300], ranges[300], scenario[300];
    const char *base = getenv("TMPDIR");
    tn_error err;
    snprintf(dir, 256, "%s/tentou-lanes-XXXXXX", base && *base ? base : "/tmp");
    assert_non_null(mkdtemp(dir));
    snprintf(body, sizeof body, "%s/body.yaml", dir);
    snprintf(ranges, sizeof ranges, "%s/ranges.yaml", dir);
    snprintf(scenario, sizeof scenario, "%s/scenario.yaml", dir);
    assert_int_equal(copy_edited("models/humanoid.yaml", body, e, n, NULL), n);
    assert_int_equal(copy_edited("models/ranges/elderly-65-85.yaml", ranges, NULL, 0,
                                 ranges_append), 0);
    assert_int_equal(copy_edited(SCENARIO, scenario, scenario_edits, 2, NULL), 2);
    if (tn_scenario_load(sc, scenario, NULL, &err) != TN_OK ||
        tn_scenario_prepare(sc, &err) != TN_OK) {
        char buf[600];
        tn_error_format(&err, buf, sizeof buf);
        fail_msg("%s", buf);
    }
}

static void remove_edited(const char *dir)
{
    char body[300], ranges[300], scenario[300];
    snprintf(body, sizeof body, "%s/body.yaml", dir);
    snprintf(ranges, sizeof ranges, "%s/ranges.yaml", dir);
    snprintf(scenario, sizeof scenario, "%s/scenario.yaml", dir);
    assert_int_equal(unlink(body) | unlink(ranges) | unlink(scenario) | rmdir(dir), 0);
}

/* 9 genomes (more than the widest lanes, so lanes are refilled) on the body with slides */
static void prismatic(void **ctx)
{
    static tn_scenario sc;
    static double g[2 * TN_MAX_DOFS];
    static tn_damage d;
    char dir[256];
    slide_travel travel = {{-1, -1}, {0, 0}, 0.0};
    tn_state *s;
    int j;
    (void)ctx;
    load_edited(body_edits, 2, "  r_elbow_slide: {min: -0.02, max: 0.02, start: 0}\n"
                               "  l_elbow_slide: {min: -0.02, max: 0.02, start: 0}\n", dir, &sc);
    for (j = 0; j < sc.model.ndof; j++)
        if (sc.model.dof_type[j] == TN_JOINT_PRISMATIC) {
            assert_true(travel.dof[1] < 0);
            travel.dof[travel.dof[0] < 0 ? 0 : 1] = j;
        }
    assert_true(travel.dof[1] >= 0 && sc.model.ndof == 23);
    assert_int_equal(compare(&sc, 41, 9), 0);
    /* the slides do move in these falls: a lane test of prismatic joints that never slid would
     * test nothing */
    random_genomes(&sc, 41, 1, g);
    for (j = 0; j < 2; j++)
        travel.start[j] = sc.start_q[7 + travel.dof[j]];
    assert_non_null(s = tn_state_new(&sc.model));
    sc.record_rate = 1.0 / sc.model.opt.timestep; /* every step */
    assert_int_equal(tn_fitness_episode(&sc, g, s, &d, track_slides, &travel, NULL), TN_OK);
    printf("    9 falls on slides, identical to the one-by-one path; a slide moved %.1f mm\n",
           1e3 * travel.most);
    assert_true(travel.most > 1e-3);
    tn_state_free(s);
    remove_edited(dir);
}

/* ---- tilted axes: a hinge at the right hip and one at the right elbow, a slide at the left
 * elbow, each about or along a direction off the link's X, Y and Z ---- */
static edit tilted_edits[] = {
    {"      - name: r_hip_x\n",
     "      - name: r_hip_tilt\n        axis: [0.2, -0.1, 1]\n        motion: rotation\n"
     "        range: [-30, 30]\n        limit_stiffness: 500\n        limit_damping: 30\n"
     "      - name: r_hip_x\n"},
    {"      - name: r_elbow_y\n",
     "      - name: r_elbow_tilt\n        axis: [0.6, 0, 0.8]\n        sign: -1\n"
     "        motion: twist\n        range: [-40, 40]\n        limit_stiffness: 100\n"
     "        limit_damping: 2\n      - name: r_elbow_y\n"},
    {"      - name: l_elbow_y\n",
     "      - name: l_elbow_slide\n        type: prismatic\n        axis: [0.6, 0.8, 0]\n"
     "        motion: forward\n        range: [-0.03, 0.03]\n        limit_stiffness: 20000\n"
     "        limit_damping: 100\n      - name: l_elbow_y\n"},
};

/* 9 genomes on the body with tilted axes: the lanes take the tilted path of the same lines */
static void tilted(void **ctx)
{
    static tn_scenario sc;
    char dir[256];
    int j, ntilted = 0;
    (void)ctx;
    load_edited(tilted_edits, 3, "  r_hip_tilt: {min: -20, max: 20, start: 0}\n"
                                 "  r_elbow_tilt: {min: -30, max: 30, start: 0}\n"
                                 "  l_elbow_slide: {min: -0.02, max: 0.02, start: 0}\n", dir, &sc);
    for (j = 0; j < sc.model.ndof; j++)
        ntilted += sc.model.dof_axis[j] == TN_AXIS_TILTED;
    assert_int_equal(ntilted, 3);
    assert_int_equal(sc.model.ndof, 24);
    assert_int_equal(compare(&sc, 43, 9), 0);
    printf("    9 falls on tilted axes, identical to the one-by-one path\n");
    remove_edited(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(match_scalar),
        cmocka_unit_test(match_scalar_round),
        cmocka_unit_test(any_count),
        cmocka_unit_test(blown_lane),
        cmocka_unit_test(ga_paths_identical),
        cmocka_unit_test(tail_hand_over),
        cmocka_unit_test(tail_same_evolution),
        cmocka_unit_test(shared_same_evolution),
        cmocka_unit_test(shared_refuses_other_scenarios),
        cmocka_unit_test(prismatic),
        cmocka_unit_test(tilted),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
