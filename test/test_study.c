/* Study files and designs: bad files fail at their file:line:column with the reason; the grid
 * runs the first variable slowest; a Latin hypercube uses every stratum of every variable once;
 * random designs repeat for a seed and change with it; a body mass index pairs the mass with
 * the stature. About 0.2 s. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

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
        cmocka_unit_test(risk_curve_values),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
