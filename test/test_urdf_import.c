/* URDF import (tn_urdf_load): a small robot whose every number is known by hand -- a fixed
 * joint merged with its inertia combined, an rpy-turned joint frame, each geometry's box --
 * and bad files, each refused with its line and column; massless links refused, then
 * bounded (tn_urdf_load_bounded). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tentou.h"

#define DIR "test/data/urdf/"

static tn_model model;

static void near(double got, double want)
{
    if (fabs(got - want) > 1e-12) {
        print_error("got %.17g, want %.17g\n", got, want);
        fail();
    }
}

static void expect(const char *file, tn_status code, int line, const char *words);

static void test_small_robot(void **state)
{
    tn_model *m = &model;
    tn_urdf_import info;
    tn_error err;
    int base, leg, wheel, hip, spin;
    (void)state;
    assert_int_equal(tn_urdf_load(m, DIR "ok-two.urdf", NULL, &info, &err), TN_OK);
    assert_string_equal(m->name, "two");
    assert_int_equal(m->nlink, 3); /* the sensor is merged into the base */
    assert_int_equal(m->ndof, 2);
    assert_int_equal(m->floating, 1);
    base = tn_model_link_index(m, "base");
    leg = tn_model_link_index(m, "leg");
    wheel = tn_model_link_index(m, "wheel");
    hip = tn_model_dof_index(m, "hip");
    spin = tn_model_dof_index(m, "spin");
    assert_true(base == 0 && leg == 1 && wheel == 2 && hip == 0 && spin == 1);
    assert_int_equal(tn_model_link_index(m, "sensor"), -1);
    assert_string_equal(m->joint_name[leg], "hip");

    /* base + sensor: 4 kg at (0, 0, 0.1) and 1 kg at (0.3, 0, 0.1) */
    near(m->link_mass[base], 5.0);
    near(m->link_com[base][0], 0.06);
    near(m->link_com[base][2], 0.1);
    /* parallel axes: 0.1 + 0.01 about x; about y and z the x-offsets 0.06 and 0.24 add
     * 4 * 0.06^2 + 1 * 0.24^2 = 0.072 */
    near(m->link_inertia[base][0], 0.11);
    near(m->link_inertia[base][1], 0.11 + 0.072);
    near(m->link_inertia[base][2], 0.11 + 0.072);
    near(m->link_inertia[base][3], 0.0);

    /* the leg's frame is turned 90 degrees about z: its x axis is the root's y */
    near(m->link_offset[leg][0], 0.0);
    near(m->link_offset[leg][1], 0.1);
    near(m->link_offset[leg][2], -0.1);
    assert_int_equal(m->dof_axis[hip], TN_AXIS_Y);
    near(m->dof_sign[hip], 1.0);
    near(m->link_com[leg][2], -0.2);
    near(m->link_inertia[leg][0], 0.03); /* R I R^T with R = Rz(90 deg) */
    near(m->link_inertia[leg][1], 0.02);
    near(m->link_inertia[leg][2], 0.01);
    near(m->link_inertia[leg][3], -0.001);
    near(m->dof_range[hip][0], -1.0);
    near(m->dof_range[hip][1], 0.5);
    near(m->dof_torque_limit[hip], 30.0);
    near(m->dof_damping[hip], 0.2);
    near(m->dof_limit_stiffness[hip], 0.0);

    /* the continuous wheel: about z, the whole turn as its range, no torque bound */
    near(m->link_offset[wheel][2], -0.4);
    assert_int_equal(m->dof_axis[spin], TN_AXIS_Z);
    near(m->dof_range[spin][0], -3.141592653589793);
    near(m->dof_range[spin][1], 3.141592653589793);
    near(m->dof_torque_limit[spin], 0.0);

    /* geometry: the base's box and the sensor's sphere (carried over with it) exactly, the
     * leg's cylinder as a capsule along its own z (the root's z), the wheel's mesh (a 0.2 m
     * cube's corners) as its bounding box */
    assert_int_equal(m->ngeom, 4);
    assert_int_equal(m->geom_type[0], TN_GEOM_BOX);
    assert_int_equal(m->geom_link[0], base);
    near(m->geom_size[0][0], 0.4);
    near(m->geom_size[0][1], 0.3);
    near(m->geom_size[0][2], 0.2);
    assert_int_equal(m->geom_rotated[0], 0);
    assert_int_equal(m->geom_type[1], TN_GEOM_SPHERE);
    assert_int_equal(m->geom_link[1], base);
    near(m->geom_pos[1][0], 0.45);
    near(m->geom_pos[1][2], 0.1);
    near(m->geom_size[1][0], 0.05);
    assert_int_equal(m->geom_type[2], TN_GEOM_CAPSULE);
    assert_int_equal(m->geom_link[2], leg);
    near(m->geom_pos[2][2], -0.2);
    near(m->geom_size[2][0], 0.05);
    near(m->geom_size[2][1], 0.4);
    near(m->geom_rot[2][2], 0.0); /* its axis, the third column: the root's z */
    near(m->geom_rot[2][5], 0.0);
    near(m->geom_rot[2][8], 1.0);
    assert_int_equal(m->geom_type[3], TN_GEOM_BOX);
    assert_int_equal(m->geom_link[3], wheel);
    near(m->geom_size[3][0], 0.2);
    near(m->geom_size[3][2], 0.2);
    near(m->geom_pos[3][0], 0.0);
    assert_int_equal(info.merged, 1);
    assert_int_equal(info.boxes, 1);
    assert_int_equal(info.spheres, 1);
    assert_int_equal(info.cylinders, 1);
    assert_int_equal(info.meshes, 1);
    assert_int_equal(info.prismatic, 0);
    printf("    %s\n", info.note);
    assert_non_null(strstr(info.note, "1 fixed joint merged into its parent;"));
    assert_non_null(strstr(info.note, "1 cylinder approximated by the capsule of the same radius "
                                      "and length"));
    assert_non_null(strstr(info.note, "1 mesh approximated by its bounding box"));
}

/* A prismatic joint slides: its axis turned by the joint's rpy onto the root's -y, limits in
 * metres, effort in newtons, damping in N s/m; a slide without limits is refused. */
static void test_prismatic(void **state)
{
    tn_model *m = &model;
    tn_urdf_import info;
    tn_error err;
    int d;
    (void)state;
    assert_int_equal(tn_urdf_load(m, DIR "ok-slide.urdf", NULL, &info, &err), TN_OK);
    assert_int_equal(m->ndof, 2);
    d = tn_model_dof_index(m, "slide");
    assert_true(d >= 0);
    assert_int_equal(m->dof_type[d], TN_JOINT_PRISMATIC);
    assert_int_equal(m->dof_axis[d], TN_AXIS_Y);
    near(m->dof_sign[d], -1.0);
    near(m->dof_range[d][0], -0.1);
    near(m->dof_range[d][1], 0.25);
    near(m->dof_start[d], 0.0);
    near(m->dof_torque_limit[d], 120.0);
    near(m->dof_damping[d], 3.0);
    assert_int_equal(m->dof_type[tn_model_dof_index(m, "turn")], TN_JOINT_REVOLUTE);
    assert_int_equal(info.prismatic, 1);
    assert_non_null(strstr(info.note, "1 prismatic joint"));
    expect(DIR "bad-slide.urdf", TN_ERR_SCHEMA, 9, "prismatic joint 'slide' needs a <limit>");
}

/* Each bad file: the status, the line and a column, and words of the message. */
static void expect(const char *file, tn_status code, int line, const char *words)
{
    tn_error err;
    assert_int_equal(tn_urdf_load(&model, file, NULL, NULL, &err), code);
    assert_int_equal(model.nlink, 0); /* left empty */
    assert_string_equal(err.file, file);
    if (err.line != line || err.column < 1 || !strstr(err.message, words)) {
        print_error("%s: got %d:%d '%s', want line %d and '%s'\n", file, err.line, err.column,
                    err.message, line, words);
        fail();
    }
}

static void test_bad_files(void **state)
{
    tn_error err;
    (void)state;
    expect(DIR "bad-xml.urdf", TN_ERR_PARSE, 4, "not well-formed XML");
    expect(DIR "bad-parent.urdf", TN_ERR_SCHEMA, 6, "no link 'torso'");
    expect(DIR "bad-axis.urdf", TN_ERR_SCHEMA, 7, "has a zero axis");
    expect(DIR "bad-number.urdf", TN_ERR_SCHEMA, 4, "expected 1 number");
    expect(DIR "bad-loop.urdf", TN_ERR_SCHEMA, 2, "loop");
    expect(DIR "bad-mesh.urdf", TN_ERR_SCHEMA, 5, "not found");
    expect(DIR "bad-limit.urdf", TN_ERR_SCHEMA, 5, "needs a <limit>");
    assert_int_equal(tn_urdf_load(&model, DIR "missing.urdf", NULL, NULL, &err), TN_ERR_IO);
}

/* A joint axis off the root's X, Y and Z is kept as it is: a tilted DOF of unit direction. */
static void test_tilted_axis(void **state)
{
    tn_error err;
    int d;
    (void)state;
    assert_int_equal(tn_urdf_load(&model, DIR "tilted.urdf", NULL, NULL, &err), TN_OK);
    d = tn_model_dof_index(&model, "tilted");
    assert_true(d >= 0);
    assert_int_equal(model.dof_axis[d], TN_AXIS_TILTED);
    assert_true(model.dof_sign[d] == 1.0);
    near(model.dof_dir[d][0], 0.0);
    near(model.dof_dir[d][1], sqrt(0.5));
    near(model.dof_dir[d][2], sqrt(0.5));
}

/* A chain longer than TN_MAX_LINKS is refused by name, not truncated. */
static void test_too_many_links(void **state)
{
    char path[] = "/tmp/tn_urdf_chainXXXXXX";
    tn_error err;
    FILE *f;
    int fd = mkstemp(path), i;
    (void)state;
    assert_true(fd >= 0);
    f = fdopen(fd, "w");
    assert_non_null(f);
    fprintf(f, "<robot name=\"chain\">\n");
    for (i = 0; i <= TN_MAX_LINKS; i++)
        fprintf(f, "<link name=\"l%d\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" "
                   "ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n", i);
    for (i = 1; i <= TN_MAX_LINKS; i++)
        fprintf(f, "<joint name=\"j%d\" type=\"continuous\"><parent link=\"l%d\"/>"
                   "<child link=\"l%d\"/><axis xyz=\"0 %d %d\"/></joint>\n", i, i - 1, i, i % 2,
                (i + 1) % 2);
    fprintf(f, "</robot>\n");
    fclose(f);
    assert_int_equal(tn_urdf_load(&model, path, NULL, NULL, &err), TN_ERR_SCHEMA);
    unlink(path);
    assert_non_null(strstr(err.message, "TN_MAX_LINKS"));
    assert_int_equal(err.line, 1);
}

/* A finished model's forward dynamics at a random state are finite. */
static void finite_dynamics(const tn_model *m)
{
    tn_state *s = tn_state_new(m);
    int i;
    assert_non_null(s);
    for (i = 0; i < m->nv; i++)
        s->v[i] = 0.3 * (i % 5) - 0.6;
    for (i = 7; i < m->nq; i++)
        s->q[i] = 0.2 * (i % 3) - 0.2;
    tn_aba(m, s, NULL, NULL, s->qacc);
    for (i = 0; i < m->nv; i++)
        assert_true(isfinite(s->qacc[i]));
    tn_state_free(s);
}

/* A massless leaf link and a link whose only mass lies on its joint's axis make the mass
 * matrix singular: refused, the DOF named, the remedy given; the bounds make them whole,
 * the links raised named, and the dynamics finite. */
static void test_massless_links(void **state)
{
    static const char *const why = ": the mass matrix is singular; give them mass and inertia "
                                   "(tentou urdf --bound-mass KG --bound-inertia KGM2)";
    const tn_urdf_bounds both = {0.01, 1e-6}, mass_only = {0.01, 0.0}, inertia_only = {0, 1e-6};
    tn_urdf_import info;
    tn_error err;
    char want[256];
    int hand, rod, k;
    (void)state;
    snprintf(want, sizeof want, "link 'hand' and every link below it have no mass or no inertia "
             "about the axis of DOF 'wrist'%s", why);
    assert_int_equal(tn_urdf_load(&model, DIR "massless-leaf.urdf", NULL, NULL, &err),
                     TN_ERR_MODEL);
    assert_string_equal(err.message, want);
    assert_string_equal(err.file, DIR "massless-leaf.urdf");
    assert_int_equal(model.nlink, 0);
    snprintf(want, sizeof want, "link 'rod' and every link below it have no mass or no inertia "
             "about the axis of DOF 'spin'%s", why);
    assert_int_equal(tn_urdf_load(&model, DIR "on-axis.urdf", NULL, NULL, &err), TN_ERR_MODEL);
    assert_string_equal(err.message, want);

    /* the hand gets 10 g at its origin and 1e-6 kg m^2 about every axis; the rest is as read */
    assert_int_equal(tn_urdf_load_bounded(&model, DIR "massless-leaf.urdf", NULL, &both, &info,
                                          &err), TN_OK);
    hand = tn_model_link_index(&model, "hand");
    assert_int_equal(info.bounded[hand], 3);
    assert_int_equal(info.bounded[tn_model_link_index(&model, "arm")], 0);
    assert_int_equal(info.bounded_mass, 1);
    assert_int_equal(info.bounded_inertia, 1);
    assert_non_null(strstr(info.note, "; the mass of 1 link raised to 0.01 kg; principal "
                                      "inertias of 1 link raised to 1e-06 kg m^2"));
    near(model.link_mass[hand], 0.01);
    for (k = 0; k < 3; k++) {
        near(model.link_com[hand][k], 0.0);
        near(model.link_inertia[hand][k], 1e-6);
        near(model.link_inertia[hand][3 + k], 0.0);
    }
    near(model.link_mass[tn_model_link_index(&model, "arm")], 1.0);
    near(model.link_inertia[tn_model_link_index(&model, "arm")][2], 0.001);
    finite_dynamics(&model);

    /* the rod keeps its kilogram; its zero moments are raised about its own axes */
    assert_int_equal(tn_urdf_load_bounded(&model, DIR "on-axis.urdf", NULL, &inertia_only,
                                          &info, &err), TN_OK);
    rod = tn_model_link_index(&model, "rod");
    assert_int_equal(info.bounded[rod], 2);
    assert_int_equal(info.bounded_mass, 0);
    near(model.link_mass[rod], 1.0);
    near(model.link_com[rod][2], 0.1);
    near(model.link_inertia[rod][2], 1e-6);
    finite_dynamics(&model);

    /* a mass alone at the hand's joint centre turns about the wrist's axis without energy */
    assert_int_equal(tn_urdf_load_bounded(&model, DIR "massless-leaf.urdf", NULL, &mass_only,
                                          &info, &err), TN_ERR_MODEL);
    assert_non_null(strstr(err.message, "about the axis of DOF 'wrist': the mass matrix is "
                                        "singular; give them mass and inertia"));
    /* a thin rod turned off the axes: only its zero moment, about its length u, is raised,
     * I = k (1 - u u^T) + b u u^T; the moments already above the bound stay */
    {
        const tn_urdf_bounds b = {0.0, 1e-4};
        int l;
        assert_int_equal(tn_urdf_load_bounded(&model, DIR "thin-rod.urdf", NULL, &b, &info,
                                              &err), TN_OK);
        l = tn_model_link_index(&model, "rod");
        assert_int_equal(info.bounded[l], 2);
        near(model.link_inertia[l][0], 0.005 + 0.5e-4);
        near(model.link_inertia[l][1], 0.005 + 0.5e-4);
        near(model.link_inertia[l][2], 0.01);
        near(model.link_inertia[l][3], -0.005 + 0.5e-4);
        near(model.link_inertia[l][4], 0.0);
        near(model.link_inertia[l][5], 0.0);
        near(model.link_mass[l], 1.0);
    }
    /* bounds must be finite and not negative */
    {
        const tn_urdf_bounds bad = {-1.0, 0.0};
        assert_int_equal(tn_urdf_load_bounded(&model, DIR "on-axis.urdf", NULL, &bad, NULL,
                                              &err), TN_ERR_ARG);
        assert_non_null(strstr(err.message, "finite value >= 0"));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_small_robot),
        cmocka_unit_test(test_prismatic),
        cmocka_unit_test(test_bad_files),
        cmocka_unit_test(test_tilted_axis),
        cmocka_unit_test(test_too_many_links),
        cmocka_unit_test(test_massless_links),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
