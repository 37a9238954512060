/* Study files and designs: bad files fail at their file:line:column with the reason; the grid
 * runs the first variable slowest; a Latin hypercube uses every stratum of every variable once;
 * random designs repeat for a seed and change with it; a body mass index pairs the mass with
 * the stature; each kept fall's body.yaml is the model the fall ran, to the bit. About 0.5 s. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

#include <dirent.h>
#include <unistd.h>

#include "tentou.h"

static tn_study *load(const char *path)
{
    tn_study *st = tn_study_new();
    tn_error err;
    assert_non_null(st);
    if (tn_study_load(st, path, &err) != TN_OK) {
        char buf[700];
        tn_error_format(&err, buf, sizeof buf);
        fail_msg("%s", buf);
    }
    return st;
}

static void bad_files_say_where(void **ctx)
{
    static const struct {
        const char *file;
        int line, column;
        const char *says;
    } bad[] = {
        {"bad-unknown-variable.yaml", 5, 5, "unknown variable 'force'"},
        {"bad-grid-distribution.yaml", 4, 3, "a grid needs lists or ranges"},
        {"bad-range.yaml", 5, 14, "leaves [0, 360]"},
        {"bad-link.yaml", 5, 19, "no link 'tail'"},
        {"bad-samples.yaml", 1, 1, "samples"},
        {"bad-imu-rate.yaml", 6, 3, "must lie in [10, 1000]"},
        {"bad-sex.yaml", 5, 17, "male or female"},
        {"bad-step.yaml", 5, 43, "positive"},
        {"bad-reflex.yaml", 0, 0, "nowhere.yaml"},
        {"bad-bmi-mass.yaml", 6, 5, "give body mass or bmi, not both"},
        {"bad-bmi-range.yaml", 6, 5, "gives masses of 56.32 to 345.6 kg"},
    };
    size_t i;
    (void)ctx;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        tn_study *st = tn_study_new();
        tn_error err;
        char path[256], msg[700];
        snprintf(path, sizeof path, "test/data/study/%s", bad[i].file);
        assert_int_not_equal(tn_study_load(st, path, &err), TN_OK);
        tn_error_format(&err, msg, sizeof msg);
        if (!strstr(msg, bad[i].says) ||
            (bad[i].line && (err.line != bad[i].line || err.column != bad[i].column)))
            fail_msg("%s: expected %d:%d '%s', got: %s", bad[i].file, bad[i].line,
                     bad[i].column, bad[i].says, msg);
        tn_study_free(st);
    }
}

/* small.yaml: group x azimuth (0, 120, 240) x magnitude (700, 1000), the first slowest */
static void grid_first_variable_slowest(void **ctx)
{
    tn_study *st = load("test/data/study/small.yaml");
    tn_fall_values *fv;
    long i;
    (void)ctx;
    assert_int_equal(st->samples, 12);
    fv = tn_study_falls(st);
    assert_non_null(fv);
    for (i = 0; i < 12; i++) {
        assert_true(fv[i].v[TN_VAR_PUSH_MAGNITUDE] == (i % 2 ? 1000.0 : 700.0));
        assert_true(fv[i].v[TN_VAR_PUSH_AZIMUTH] == 120.0 * (double)((i / 2) % 3));
        assert_string_equal(st->text_label[(int)fv[i].v[TN_VAR_GROUP]],
                            i < 6 ? "elderly-65-85" : "adult-30-50");
        /* what the study does not vary is the scenario's */
        assert_true(fv[i].v[TN_VAR_PUSH_DURATION] == 0.1);
        assert_true(fv[i].v[TN_VAR_FLOOR_STIFFNESS] == 5e4);
        assert_true(fv[i].v[TN_VAR_STATURE] == 1.7);
    }
    assert_true(st->has_imu && st->imu.nsite == 2 && st->imu.rate == 100);
    free(fv);
    tn_study_free(st);
}

static void lhs_uses_every_stratum_once(void **ctx)
{
    tn_study *st = load("test/data/study/lhs.yaml");
    tn_fall_values *fv;
    int seen[20] = {0}, level[4] = {0}, mseen[20] = {0};
    long i;
    (void)ctx;
    assert_int_equal(st->samples, 20);
    fv = tn_study_falls(st);
    for (i = 0; i < 20; i++) {
        double h = fv[i].v[TN_VAR_STATURE], m = fv[i].v[TN_VAR_MASS];
        double lo = (50 - 70) / 15.0, hi = (90 - 70) / 15.0, z = (m - 70) / 15.0;
        double plo = 0.5 * erfc(-lo / sqrt(2.0)), phi = 0.5 * erfc(-hi / sqrt(2.0));
        double u = (0.5 * erfc(-z / sqrt(2.0)) - plo) / (phi - plo); /* probability in [0, 1) */
        int k = (int)((h - 1.5) / 0.4 * 20);
        assert_true(h >= 1.5 && h < 1.9 && k >= 0 && k < 20);
        seen[k]++;
        assert_true(m >= 50 && m <= 90);
        k = (int)(u * 20 + 1e-9 * 0);
        assert_true(k >= 0 && k < 20);
        mseen[k]++;
        level[(int)(fv[i].v[TN_VAR_PUSH_AZIMUTH] / 90)]++;
        /* what the study does not vary is the scenario's, in every design */
        assert_true(fv[i].v[TN_VAR_ONSET] == 0.0 && fv[i].v[TN_VAR_FLOOR_STIFFNESS] == 5e4);
        assert_string_equal(st->text[(int)fv[i].v[TN_VAR_SEX]], "male");
    }
    for (i = 0; i < 20; i++) {
        assert_int_equal(seen[i], 1);
        assert_int_equal(mseen[i], 1);
    }
    for (i = 0; i < 4; i++) /* 20 samples over 4 levels: 5 each */
        assert_int_equal(level[i], 5);
    free(fv);
    tn_study_free(st);
}

static void random_repeats_for_a_seed(void **ctx)
{
    tn_study *st = load("test/data/study/lhs.yaml");
    tn_fall_values *a, *b, *c;
    long i, same = 0;
    (void)ctx;
    st->design = TN_DESIGN_RANDOM;
    a = tn_study_falls(st);
    b = tn_study_falls(st);
    st->seed = 6;
    c = tn_study_falls(st);
    assert_memory_equal(a, b, sizeof *a * 20);
    for (i = 0; i < 20; i++) {
        same += a[i].v[TN_VAR_STATURE] == c[i].v[TN_VAR_STATURE];
        assert_true(a[i].v[TN_VAR_MASS] >= 50 && a[i].v[TN_VAR_MASS] <= 90);
    }
    assert_int_equal(same, 0);
    free(a);
    free(b);
    free(c);
    tn_study_free(st);
}

/* The labels' risk curve and thresholds as published. */
/* bmi.yaml: statures and body mass indices drawn, each mass bmi x stature^2; without bmi the
 * index column is the mass's */
static void mass_follows_stature(void **ctx)
{
    tn_study *st = load("test/data/study/bmi.yaml");
    tn_fall_values *fv = tn_study_falls(st);
    double lo = 1e9, hi = 0;
    long i;
    (void)ctx;
    assert_non_null(fv);
    assert_true(st->mass_from_bmi);
    for (i = 0; i < st->samples; i++) {
        const double *v = fv[i].v;
        assert_true(v[TN_VAR_MASS] == v[TN_VAR_BMI] * (v[TN_VAR_STATURE] * v[TN_VAR_STATURE]));
        assert_true(v[TN_VAR_BMI] >= 18.5 && v[TN_VAR_BMI] <= 40);
        assert_true(v[TN_VAR_STATURE] >= 1.5 && v[TN_VAR_STATURE] <= 1.85);
        lo = v[TN_VAR_MASS] < lo ? v[TN_VAR_MASS] : lo;
        hi = v[TN_VAR_MASS] > hi ? v[TN_VAR_MASS] : hi;
    }
    assert_true(hi - lo > 20); /* the masses vary with both */
    free(fv);
    tn_study_free(st);
    st = load("test/data/study/small.yaml"); /* 1.7 m, 65 kg: the body file's subject */
    fv = tn_study_falls(st);
    assert_non_null(fv);
    assert_false(st->mass_from_bmi);
    assert_true(fv[0].v[TN_VAR_MASS] == 65.0);
    assert_true(fabs(fv[0].v[TN_VAR_BMI] - 65.0 / (1.7 * 1.7)) < 1e-12);
    free(fv);
    tn_study_free(st);
}

/* a number of falls.csv's first data row after the header row: column `name` of row `row` */
static double table_value(const char *path, long row, const char *name)
{
    FILE *f = fopen(path, "r");
    char line[16384], *tok, *save = NULL;
    int col = -1, k = 0;
    long r = -1;
    assert_non_null(f);
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#')
            continue;
        line[strcspn(line, "\n")] = 0;
        if (col < 0) { /* the header row */
            for (tok = strtok_r(line, ",", &save); tok; tok = strtok_r(NULL, ",", &save), k++)
                if (!strcmp(tok, name))
                    col = k;
            assert_true(col >= 0);
            continue;
        }
        if (++r < row)
            continue;
        /* fields may be empty: walk the commas */
        for (tok = line, k = 0; k < col; k++) {
            tok = strchr(tok, ',');
            assert_non_null(tok);
            tok++;
        }
        fclose(f);
        return strtod(tok, NULL);
    }
    fclose(f);
    fail_msg("%s has no row %ld", path, row);
    return 0;
}

/* the largest distance (m) between the link positions recorded in trajectory path and those
 * of model m's kinematics at the recorded poses (columns: time, q, then x y z per link) */
static double recorded_off(const char *path, const tn_model *m)
{
    FILE *f = fopen(path, "r");
    static char line[65536];
    tn_state *s = tn_state_new(m);
    double worst = 0;
    int header = 1, rows = 0;
    assert_non_null(f);
    assert_non_null(s);
    while (fgets(line, sizeof line, f)) {
        char *p = line;
        int k, l, a;
        if (line[0] == '#')
            continue;
        if (header) {
            header = 0;
            continue;
        }
        strtod(p, &p); /* time */
        for (k = 0; k < m->nq; k++)
            s->q[k] = strtod(p + 1, &p);
        tn_kinematics(m, s);
        for (l = 0; l < m->nlink; l++) {
            double d = 0;
            for (a = 0; a < 3; a++) {
                double e = strtod(p + 1, &p) - s->link_pos[l][a];
                d += e * e;
            }
            worst = sqrt(d) > worst ? sqrt(d) : worst;
        }
        rows++;
    }
    fclose(f);
    tn_state_free(s);
    assert_true(rows >= 10);
    return worst;
}

/* statures.yaml: a 1.45 m and a 1.95 m subject. Each fall's body.yaml loads, bit for bit, as
 * the body file scaled to its subject (what the sweep prepares the fall on), its kinematics
 * give the link positions the fall recorded (to their printed digits; the study's own body
 * file is centimetres off), and its stature and mass are the table's */
static void kept_body_is_the_model_run(void **ctx)
{
    tn_study *st = load("test/data/study/statures.yaml");
    tn_fall_values *fv = tn_study_falls(st);
    char dir[64] = "/tmp/tentou-statures-XXXXXX", path[256], table[128];
    tn_model *kept = malloc(sizeof *kept), *run = malloc(sizeof *run), *plain = malloc(sizeof *plain);
    tn_error err;
    int stopped = 0;
    long i;
    (void)ctx;
    assert_non_null(fv);
    assert_non_null(kept);
    assert_non_null(run);
    assert_non_null(plain);
    assert_non_null(mkdtemp(dir));
    assert_int_equal(tn_sweep_run(st, dir, 1, 0, NULL, NULL, &stopped, &err), TN_OK);
    snprintf(table, sizeof table, "%s/falls.csv", dir);
    for (i = 0; i < 2; i++) {
        const char *ranges = st->text[(int)fv[i].v[TN_VAR_GROUP]];
        tn_body_size size;
        size.stature = fv[i].v[TN_VAR_STATURE];
        size.mass = fv[i].v[TN_VAR_MASS];
        size.sex = 1;
        snprintf(path, sizeof path, "%s/falls/%06ld/body.yaml", dir, i);
        assert_int_equal(tn_model_load(kept, path, ranges[0] ? ranges : NULL, &err), TN_OK);
        assert_int_equal(tn_model_load_sized(run, st->base.body_path, ranges[0] ? ranges : NULL,
                                             &size, &err), TN_OK);
        assert_memory_equal(kept, run, sizeof *kept); /* every length, mass and box */
        assert_true(kept->stature == (i ? 1.95 : 1.45));
        assert_true(fabs(kept->stature - table_value(table, i, "stature")) < 1e-9);
        assert_true(fabs(kept->total_mass - table_value(table, i, "mass")) < 1e-5);
        /* de Leva's segment fractions sum to 1 within their printed digits */
        assert_true(size.mass == 24 * (size.stature * size.stature));
        assert_true(fabs(kept->total_mass / size.mass - 1) < 1e-2);
        snprintf(path, sizeof path, "%s/falls/%06ld/trajectory.csv", dir, i);
        assert_true(recorded_off(path, kept) < 1e-7);
        assert_int_equal(tn_model_load(plain, st->base.body_path, ranges[0] ? ranges : NULL,
                                       &err), TN_OK);
        assert_true(recorded_off(path, plain) > 0.02);
    }
    /* the dataset cleaned away */
    for (i = 0; i < 2; i++) {
        static const char *const files[] = {"body.yaml", "trajectory.csv"};
        int k;
        for (k = 0; k < 2; k++) {
            snprintf(path, sizeof path, "%s/falls/%06ld/%s", dir, i, files[k]);
            unlink(path);
        }
        snprintf(path, sizeof path, "%s/falls/%06ld", dir, i);
        rmdir(path);
        snprintf(path, sizeof path, "%s/rows/%06ld.csv", dir, i);
        unlink(path);
    }
    {
        static const char *const rest[] = {"falls", "rows", "falls.csv", "falls.schema.json",
                                           "study.yaml"};
        int k;
        for (k = 0; k < 5; k++) {
            snprintf(path, sizeof path, "%s/%s", dir, rest[k]);
            if (remove(path) != 0)
                fail_msg("cannot remove %s", path);
        }
    }
    assert_int_equal(rmdir(dir), 0);
    free(kept);
    free(run);
    free(plain);
    free(fv);
    tn_study_free(st);
}

static void risk_curve_values(void **ctx)
{
    (void)ctx;
    assert_true(tn_hic_ais3(0) == 0.0);
    /* Prasad-Mertz at HIC 1000: 1 / (1 + e^(3.39 + 0.2 - 3.72)) = 0.532 */
    assert_true(fabs(tn_hic_ais3(1000) - 0.5325) < 5e-4);
    assert_true(tn_hic_ais3(500) < tn_hic_ais3(700) && tn_hic_ais3(700) < tn_hic_ais3(1500));
    assert_true(TN_FEMUR_FRACTURE_FORCE == 3440.0 && TN_RADIUS_FRACTURE_FORCE == 2142.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(bad_files_say_where),
        cmocka_unit_test(grid_first_variable_slowest),
        cmocka_unit_test(lhs_uses_every_stratum_once),
        cmocka_unit_test(random_repeats_for_a_seed),
        cmocka_unit_test(mass_follows_stature),
        cmocka_unit_test(kept_body_is_the_model_run),
        cmocka_unit_test(risk_curve_values),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
