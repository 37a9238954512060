/* tn_model_finish refuses a model whose mass matrix is singular at the zero pose (where the
 * articulated-body algorithm would divide by zero), naming the first DOF whose pivot vanishes
 * and why: a massless joint centre inside a multi-DOF joint, a massless slide, two DOFs that
 * move a point mass along one line, a floating root with no inertia, an inertia without mass;
 * a near miss is kept. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tentou.h"

static tn_model model;

static const double zero[3] = {0, 0, 0}, no_inertia[6] = {0, 0, 0, 0, 0, 0};
static const double ball[6] = {0.01, 0.01, 0.01, 0, 0, 0};

static void refused(const char *words)
{
    tn_error err;
    assert_int_equal(tn_model_finish(&model, &err), TN_ERR_MODEL);
    if (!strstr(err.message, words)) {
        print_error("got '%s', want '%s'\n", err.message, words);
        fail();
    }
}

/* A body-file wrist: two DOFs at one centre and a hand whose mass sits on that centre. */
static void test_multi_dof_joint(void **state)
{
    const double com[3] = {0, 0, -0.05};
    (void)state;
    tn_model_init(&model, "wrist", 1);
    tn_model_add_link(&model, "forearm", -1, NULL, zero, 1.5, zero, ball, NULL);
    tn_model_add_link(&model, "hand", 0, "wrist", com, 0.4, zero, no_inertia, NULL);
    tn_model_add_dof(&model, "wrist_x", TN_AXIS_X, 1.0, "flexion", NULL);
    tn_model_add_dof(&model, "wrist_y", TN_AXIS_Y, 1.0, "deviation", NULL);
    refused("link 'hand' and every link below it have no mass or no inertia about the axis of "
            "DOF 'wrist_x': the mass matrix is singular; give them mass and inertia");
    /* the same hand with its mass off the centre and a little inertia: accepted */
    memcpy(model.link_com[1], com, sizeof com);
    memcpy(model.link_inertia[1], ball, sizeof ball);
    assert_int_equal(tn_model_finish(&model, NULL), TN_OK);
}

static void test_massless_slide(void **state)
{
    const double x[3] = {1, 0, 0};
    (void)state;
    tn_model_init(&model, "slide", 0);
    tn_model_add_link(&model, "base", -1, NULL, zero, 1.0, zero, ball, NULL);
    tn_model_add_link(&model, "carriage", 0, "rail", zero, 0.0, zero, no_inertia, NULL);
    tn_model_add_dof_along(&model, "rail", TN_JOINT_PRISMATIC, x, "slide", NULL);
    refused("link 'carriage' and every link below it have no mass to slide along DOF 'rail'");
}

/* A massless upper arm and a point-mass forearm, both turning about z, stretched out: the
 * shoulder and the elbow move the point along the same line, so at the zero pose one
 * combination of them (the elbow twice as fast, backward) has no kinetic energy. */
static void test_dofs_together(void **state)
{
    const double reach[3] = {1, 0, 0};
    (void)state;
    tn_model_init(&model, "arm", 0);
    tn_model_add_link(&model, "base", -1, NULL, zero, 1.0, zero, ball, NULL);
    tn_model_add_link(&model, "upper", 0, "shoulder", zero, 0.0, zero, no_inertia, NULL);
    tn_model_add_dof(&model, "shoulder_z", TN_AXIS_Z, 1.0, "flexion", NULL);
    tn_model_add_link(&model, "fore", 1, "elbow", reach, 1.0, reach, no_inertia, NULL);
    tn_model_add_dof(&model, "elbow_z", TN_AXIS_Z, 1.0, "flexion", NULL);
    refused("at the zero pose DOF 'elbow_z' with the DOFs before it moves link 'fore' and the "
            "links below it without kinetic energy: the mass matrix is singular");
    /* a forearm of 1e-4 kg m^2 about its CoM: a pivot of 2.5e-5 against its scale of 2, kept */
    model.link_inertia[2][2] = 1e-4;
    model.link_inertia[2][0] = model.link_inertia[2][1] = 1e-4;
    assert_int_equal(tn_model_finish(&model, NULL), TN_OK);
}

static void test_floating_point_mass(void **state)
{
    (void)state;
    tn_model_init(&model, "point", 1);
    tn_model_add_link(&model, "base", -1, NULL, zero, 1.0, zero, no_inertia, NULL);
    refused("the links have no inertia about the x axis of the floating root 'base' at the zero "
            "pose: the mass matrix is singular");
}

/* An inertia without mass (a URDF may say so): refused, as no rigid body has one and the
 * dynamics take a massless link as empty (the fuzzer found it accepted, with infinite qacc). */
static void test_inertia_without_mass(void **state)
{
    const double y[3] = {0, 1, 0};
    (void)state;
    tn_model_init(&model, "arm", 1);
    tn_model_add_link(&model, "base", -1, NULL, zero, 1.0, zero, ball, NULL);
    tn_model_add_link(&model, "arm", 0, "hinge", zero, 0.0, zero, ball, NULL);
    tn_model_add_dof_along(&model, "hinge", TN_JOINT_REVOLUTE, y, "flexion", NULL);
    refused("link 'arm' has an inertia but no mass: give it mass or no inertia");
    model.link_mass[1] = 0.5;
    assert_int_equal(tn_model_finish(&model, NULL), TN_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_multi_dof_joint),
        cmocka_unit_test(test_massless_slide),
        cmocka_unit_test(test_dofs_together),
        cmocka_unit_test(test_floating_point_mass),
        cmocka_unit_test(test_inertia_without_mass),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
