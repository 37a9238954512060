/* Scenario and keyframe files: the good ones load, every broken one is refused with its exact
 * message and position; keyframes round-trip. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <unistd.h>
#include <cmocka.h>

#include "tentou.h"
#include "writes.h"

#define DIR "test/data/scenario/"

typedef struct broken {
    const char *name;     /* file under DIR, without .yaml */
    tn_status code;
    const char *message;  /* tn_error_format's output */
} broken;

/* refused by tn_scenario_prepare (the file itself is well formed), the others by the loader */
static int refused_at_prepare(const char *name)
{
    return !strcmp(name, "floor-too-stiff") || !strcmp(name, "unstable-damping");
}

static const broken cases[] = {
    {"floor-too-stiff", TN_ERR_SCHEMA, "test/data/scenario/floor-too-stiff.yaml: error: the floor (stiffness 5e+06 N/m, damping 150 N s/m per corner) is too stiff for link 'r_hand' (0.397 kg) at a 0.001 s step: soften it or shorten the step"},
    {"bad-integrator", TN_ERR_SCHEMA, "test/data/scenario/bad-integrator.yaml:11:13: error: expected one of rk4, semi-implicit for 'integrator'"},
    {"duplicate-floor", TN_ERR_PARSE, "test/data/scenario/duplicate-floor.yaml:11:1: error: duplicate key 'floor' (first at line 4)"},
    {"keyframe-negative-kp", TN_ERR_SCHEMA, "test/data/scenario/keyframe-negative-kp.yaml:2:17: error: expected a non-negative number for 'kp'"},
    {"keyframe-unknown-dof", TN_ERR_SCHEMA, "test/data/scenario/keyframe-unknown-dof.yaml:3:3: error: the body has no DOF 'r_tail_y'"},
    {"kp-range-inverted", TN_ERR_SCHEMA, "test/data/scenario/kp-range-inverted.yaml:10:13: error: kp_range must be [min, max] with 0 < min < max"},
    {"kp-unknown-dof", TN_ERR_SCHEMA, "test/data/scenario/kp-unknown-dof.yaml:9:22: error: the body has no DOF 'r_elbow_z'"},
    {"missing-body", TN_ERR_IO, "test/data/scenario/../../../models/nobody.yaml: error: cannot open: No such file or directory"},
    {"missing-reaction", TN_ERR_SCHEMA, "test/data/scenario/missing-reaction.yaml:1:1: error: missing key 'reaction'"},
    {"negative-duration", TN_ERR_SCHEMA, "test/data/scenario/negative-duration.yaml:3:11: error: expected a positive number for 'duration'"},
    {"negative-friction", TN_ERR_SCHEMA, "test/data/scenario/negative-friction.yaml:4:51: error: expected a non-negative number for 'friction'"},
    {"one-foot", TN_ERR_SCHEMA, "test/data/scenario/one-foot.yaml:11:16: error: feet must name two links"},
    {"push-short-point", TN_ERR_SCHEMA, "test/data/scenario/push-short-point.yaml:12:26: error: expected a sequence of 3 numbers for 'point'"},
    {"push-unknown-link", TN_ERR_SCHEMA, "test/data/scenario/push-unknown-link.yaml:12:12: error: the body has no link 'chest'"},
    {"stand-kp-no-default", TN_ERR_SCHEMA, "test/data/scenario/stand-kp-no-default.yaml:7:13: error: no value for DOF 'waist_y' and no 'default'"},
    {"unknown-key", TN_ERR_SCHEMA, "test/data/scenario/unknown-key.yaml:11:1: error: unknown key 'colour'"},
    {"unstable-damping", TN_ERR_SCHEMA, "test/data/scenario/unstable-damping.yaml: error: reaction gains of DOF 'r_shoulder_z' are too stiff for a 0.001 s step (stiffness 1200 N m/rad, damping 38.5 N m s/rad on an inertia of 0.00673 kg m^2): lower them or the step"},
    {"weight-unknown-link", TN_ERR_SCHEMA, "test/data/scenario/weight-unknown-link.yaml:11:32: error: the body has no link 'tail'"},

};

static tn_scenario sc;

static void good_scenario_loads(void **ctx)
{
    tn_error err;
    (void)ctx;
    assert_int_equal(tn_scenario_load(&sc, DIR "good.yaml", NULL, &err), TN_OK);
    assert_int_equal(sc.model.nlink, 15);
    assert_true(sc.duration == 1.0);
    assert_true(sc.model.opt.floor_enabled && sc.model.opt.floor_stiffness == 5e4);
    assert_int_equal(sc.feet[0], tn_model_link_index(&sc.model, "r_foot"));
    assert_true(sc.control.kp[0] == 100 && sc.control.stand_kp[0] == 600);
    assert_false(sc.settled); /* loading only reads the file */
    assert_int_equal(tn_scenario_prepare(&sc, &err), TN_OK);
    assert_true(sc.settled);
}

/* Preparing balances the scenario's stance and settles it; the model stays as loaded, and a
 * second preparation gives the same start. */
static void prepare_leaves_the_model_alone(void **ctx)
{
    static tn_scenario loaded, again;
    tn_error err;
    int j, k, moved = 0;
    (void)ctx;
    assert_int_equal(tn_scenario_load(&sc, DIR "good.yaml", NULL, &err), TN_OK);
    loaded = sc;
    assert_int_equal(tn_scenario_prepare(&sc, &err), TN_OK);
    assert_memory_equal(&loaded.model, &sc.model, sizeof sc.model);
    for (k = 0; k < 2; k++) {
        j = sc.balance_dofs[k];
        assert_true(j >= 0);
        moved |= sc.start_dof[j] != sc.model.dof_start[j];
    }
    assert_true(moved);
    assert_true(sc.start_pitch != 0.0);
    for (j = 0; j < sc.model.ndof; j++) {
        assert_true(sc.control.stand_target[j] == sc.start_dof[j]);
        assert_true(sc.control.target[j] == sc.start_dof[j]);
        if (j != sc.balance_dofs[0] && j != sc.balance_dofs[1])
            assert_true(sc.start_dof[j] == sc.model.dof_start[j]);
    }
    again = sc;
    assert_int_equal(tn_scenario_prepare(&again, &err), TN_OK);
    assert_memory_equal(&again, &sc, sizeof sc);
}

static void broken_files_are_refused(void **ctx)
{
    size_t i;
    (void)ctx;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char path[256], got[800];
        tn_error err;
        tn_status st;
        snprintf(path, sizeof path, DIR "%s.yaml", cases[i].name);
        if (strncmp(cases[i].name, "keyframe", 8) == 0) {
            tn_control before;
            assert_int_equal(tn_scenario_load(&sc, DIR "good.yaml", NULL, NULL), TN_OK);
            before = sc.control;
            st = tn_keyframe_load(&sc.control, &sc.model, path, &err);
            assert_memory_equal(&before, &sc.control, sizeof before); /* unchanged on failure */
        } else if (refused_at_prepare(cases[i].name)) {
            assert_int_equal(tn_scenario_load(&sc, path, NULL, &err), TN_OK);
            st = tn_scenario_prepare(&sc, &err);
        } else {
            st = tn_scenario_load(&sc, path, NULL, &err);
        }
        tn_error_format(&err, got, sizeof got);
        if (st != cases[i].code || strcmp(got, cases[i].message) != 0)
            fail_msg("%s: got status %d '%s', expected %d '%s'", cases[i].name, st, got,
                     cases[i].code, cases[i].message);
    }
}

static void keyframes_round_trip(void **ctx)
{
    tn_control c;
    tn_error err;
    char path[64];
    int j;
    (void)ctx;
    snprintf(path, sizeof path, "/tmp/tentou-keyframe-%ld.yaml", (long)getpid());
    assert_int_equal(tn_scenario_load(&sc, DIR "good.yaml", NULL, &err), TN_OK);
    c = sc.control;
    assert_int_equal(tn_keyframe_load(&c, &sc.model, DIR "keyframe-good.yaml", &err), TN_OK);
    j = tn_model_dof_index(&sc.model, "r_hip_y");
    assert_true(c.kp[j] == 100 && fabs(c.target[j] - 20 * 3.14159265358979323846 / 180) < 1e-15);
    for (j = 0; j < sc.model.ndof; j++)
        c.target[j] = 0.01 * j - 0.1, c.kp[j] = 1.0 / (j + 3);
    assert_int_equal(tn_keyframe_write(&c, &sc.model, path, "test", &err), TN_OK);
    {
        tn_control back = sc.control;
        assert_int_equal(tn_keyframe_load(&back, &sc.model, path, &err), TN_OK);
        for (j = 0; j < sc.model.ndof; j++) {
            assert_true(back.kp[j] == c.kp[j]);
            assert_true(fabs(back.target[j] - c.target[j]) < 1e-15);
        }
    }
    remove(path);
}

static tn_status write_keyframe(const char *path, void *c, tn_error *err)
{
    return tn_keyframe_write(c, &sc.model, path, "test", err);
}

/* tn_keyframe_write is atomic: a write that fails half-way leaves the old file and no
 * temporary; a good one replaces it with a keyframe that loads back (writes.h). */
static void keyframe_write_is_atomic(void **ctx)
{
    tn_control c;
    char *text;
    (void)ctx;
    assert_int_equal(tn_scenario_load(&sc, DIR "good.yaml", NULL, NULL), TN_OK);
    c = sc.control;
    c.kp[3] = 42.5;
    text = tt_check_atomic_writer(write_keyframe, &c);
    assert_non_null(strstr(text, "{kp: 42.5, target: "));
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(good_scenario_loads),
        cmocka_unit_test(prepare_leaves_the_model_alone),
        cmocka_unit_test(broken_files_are_refused),
        cmocka_unit_test(keyframes_round_trip),
        cmocka_unit_test(keyframe_write_is_atomic),
    };
    return cmocka_run_group_tests_name("scenario", tests, NULL, NULL);
}
