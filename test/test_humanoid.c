/* The humanoid: its size, its mass, the anatomical direction of every DOF at +20 degrees, and
 * the start stances of the range tables. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tentou.h"
#include "models.h"

#define BODY "models/humanoid.yaml"
#define DEG (3.14159265358979323846 / 180.0)

static const char *const tables[] = {"models/ranges/elderly-65-85.yaml",
                                     "models/ranges/adult-30-50.yaml",
                                     "models/ranges/adult-30-50-b.yaml"};

static void near_(double a, double b, double tol, const char *what, const char *file, int line)
{
    if (!(fabs(a - b) <= tol)) {
        print_error("%s:%d: %s = %.17g, expected %.17g (tolerance %g)\n", file, line, what, a, b,
                    tol);
        fail();
    }
}
#define assert_near(a, b, tol) near_((a), (b), (tol), #a, __FILE__, __LINE__)

static tn_model *load(const char *body, const char *ranges)
{
    tn_model *m = test_malloc(sizeof *m);
    tn_error err;
    char buf[512];
    if (tn_model_load(m, body, ranges, &err)) {
        tn_error_format(&err, buf, sizeof buf);
        print_error("%s\n", buf);
        fail();
    }
    return m;
}

static void test_sizes(void **unused)
{
    tn_model *m = load(BODY, NULL);
    (void)unused;
    assert_int_equal(m->nlink, 15);
    assert_int_equal(m->ndof, 21);
    assert_int_equal(m->nq, 28);
    assert_int_equal(m->nv, 27);
    assert_int_equal(m->floating, 1);
    assert_string_equal(m->link_name[0], "pelvis");
    /* the joints of the paper, with their DOF counts */
    {
        static const struct { const char *link, *parent, *joint; int ndof; } j[] = {
            {"torso", "pelvis", "waist", 2},         {"head", "torso", "neck", 3},
            {"r_upper_arm", "torso", "r_shoulder", 2}, {"l_upper_arm", "torso", "l_shoulder", 2},
            {"r_forearm", "r_upper_arm", "r_elbow", 1}, {"l_forearm", "l_upper_arm", "l_elbow", 1},
            {"r_hand", "r_forearm", "r_wrist", 1},   {"l_hand", "l_forearm", "l_wrist", 1},
            {"r_thigh", "pelvis", "r_hip", 2},       {"l_thigh", "pelvis", "l_hip", 2},
            {"r_shank", "r_thigh", "r_knee", 1},     {"l_shank", "l_thigh", "l_knee", 1},
            {"r_foot", "r_shank", "r_ankle", 1},     {"l_foot", "l_shank", "l_ankle", 1}};
        size_t i;
        for (i = 0; i < sizeof j / sizeof j[0]; i++) {
            int l = tn_model_link_index(m, j[i].link);
            assert_true(l > 0);
            assert_int_equal(m->link_parent[l], tn_model_link_index(m, j[i].parent));
            assert_string_equal(m->joint_name[l], j[i].joint);
            assert_int_equal(m->link_dof_num[l], j[i].ndof);
        }
    }
    test_free(m);
}

/* Writes the humanoid with another sex into a temporary file next to the build outputs. */
static void write_variant(const char *path, const char *sex)
{
    FILE *in = fopen(BODY, "rb"), *out = fopen(path, "wb");
    char line[1024];
    assert_non_null(in);
    assert_non_null(out);
    while (fgets(line, sizeof line, in)) {
        if (strncmp(line, "sex: male", 9) == 0)
            fprintf(out, "sex: %s\n", sex);
        else
            fputs(line, out);
    }
    fclose(in);
    fclose(out);
}

static void test_masses(void **unused)
{
    static const char *const sexes[] = {"male", "female"};
    char path[256];
    int s, l;
    (void)unused;
    for (s = 0; s < 2; s++) {
        tn_model *m;
        double sum = 0;
        snprintf(path, sizeof path, "%s/humanoid-%s.yaml", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp",
                 sexes[s]);
        write_variant(path, sexes[s]);
        m = load(path, NULL);
        remove(path);
        for (l = 0; l < m->nlink; l++) {
            assert_true(m->link_mass[l] > 0);
            sum += m->link_mass[l];
        }
        assert_near(sum, m->total_mass, 1e-9);
        assert_near(sum, 65.0, 65.0 * 0.001);
        test_free(m);
    }
}

/* Values worked out by hand from de Leva (1996, J. Biomech. 29(9):1223-1230: mass fractions,
 * lengths, radii of gyration) for a 1.70 m, 65 kg male, and the uniform boxes with the same
 * moments: check a few against them */
static void test_segment_values(void **unused)
{
    tn_model *m = load(BODY, NULL);
    int pelvis = 0, torso = tn_model_link_index(m, "torso"), thigh = tn_model_link_index(m, "r_thigh");
    int foot = tn_model_link_index(m, "r_foot");
    const double *torso_box = m->geom_size[tt_link_geom(m, torso)];
    const double *foot_box = m->geom_size[tt_link_geom(m, foot)];
    const double *foot_c = m->geom_pos[tt_link_geom(m, foot)];
    (void)unused;
    assert_near(m->link_mass[pelvis], 7.26, 0.01);
    assert_near(m->link_mass[torso], 20.99, 0.01);
    assert_near(m->link_mass[thigh], 9.20, 0.01);
    /* I about the CoM (sag/trans/long = x/y/z), kg m^2 */
    assert_near(m->link_inertia[pelvis][0], 0.056, 0.001);
    assert_near(m->link_inertia[pelvis][1], 0.045, 0.001);
    assert_near(m->link_inertia[pelvis][2], 0.051, 0.001);
    assert_near(m->link_inertia[torso][0], 0.490, 0.002);
    assert_near(m->link_inertia[torso][2], 0.227, 0.002);
    assert_near(m->link_inertia[thigh][0], 0.169, 0.001);
    assert_near(m->link_inertia[thigh][2], 0.035, 0.001);
    /* torso box 326 x 173 mm (w x d) at 1.741 m, scaled to 1.70 m */
    assert_near(torso_box[1], 0.326 * 1.70 / 1.741, 0.003);
    assert_near(torso_box[0], 0.173 * 1.70 / 1.741, 0.003);
    /* foot box: length 0.1482 H, width 0.055 H, height 0.039 H, sole at the ankle height */
    assert_near(foot_box[0], 0.1482 * 1.70, 1e-9);
    assert_near(foot_box[1], 0.055 * 1.70, 1e-9);
    assert_near(foot_c[2] - foot_box[2] / 2, -0.039 * 1.70, 1e-9);
    /* joints: hips 0.093 H apart, shoulders 0.2401 H apart */
    assert_near(m->link_offset[thigh][1] - m->link_offset[tn_model_link_index(m, "l_thigh")][1],
                -0.093 * 1.70, 1e-9);
    assert_near(m->link_offset[tn_model_link_index(m, "l_upper_arm")][1] -
                    m->link_offset[tn_model_link_index(m, "r_upper_arm")][1],
                0.2401 * 1.70, 1e-9);
    /* every DOF got its passive gains and torque limit */
    {
        int j;
        for (j = 0; j < m->ndof; j++) {
            assert_true(m->dof_damping[j] > 0);
            assert_true(m->dof_limit_stiffness[j] > 0);
            assert_true(m->dof_limit_damping[j] > 0);
            assert_true(m->dof_torque_limit[j] > 0);
        }
    }
    test_free(m);
}

/* One DOF at +20 degrees: a point (link coordinates) must move along the expected world
 * direction, along the chord 2 r sin(10 degrees) of its circle about the DOF's axis. For the left
 * side, names take l_ and the expected y flips. */
typedef struct dir_case {
    const char *dof;       /* without the side prefix for sided DOFs */
    int sided;
    const char *motion;    /* the anatomical meaning of +q */
    const char *link;      /* link carrying the point (side prefix added when sided) */
    double point[3];       /* link coordinates, perpendicular to the DOF axis from the joint */
    double dir[3];         /* expected world direction on the right side (or midline) */
    const char *pre_dof;   /* optional DOF set first (side prefix added), e.g. to elevate */
    double pre_deg;
} dir_case;

static const dir_case dir_cases[] = {
    /* hip flexion moves the knee forward; abduction moves it away from the midline */
    {"hip_y", 1, "flexion", "shank", {0, 0, 0}, {1, 0, 0}, NULL, 0},
    {"hip_x", 1, "abduction", "shank", {0, 0, 0}, {0, -1, 0}, NULL, 0},
    /* + = extension at the knee (the table's flexion is negative): the ankle moves forward */
    {"knee_y", 1, "extension", "foot", {0, 0, 0}, {1, 0, 0}, NULL, 0},
    /* dorsiflexion: the toes go up */
    {"ankle_y", 1, "dorsiflexion", "foot", {0.2, 0, 0}, {0, 0, 1}, NULL, 0},
    /* shoulder + = extension: the elbow moves backward */
    {"shoulder_y", 1, "extension", "forearm", {0, 0, 0}, {-1, 0, 0}, NULL, 0},
    /* shoulder Z, the plane of elevation: with the arm raised forward, + swings it laterally */
    {"shoulder_z", 1, "horizontal_abduction", "forearm", {0, 0, 0}, {0, -1, 0}, "shoulder_y", -90},
    /* ... and with the arm hanging, it turns the front of the arm outward */
    {"shoulder_z", 1, "horizontal_abduction", "upper_arm", {0.1, 0, 0}, {0, -1, 0}, NULL, 0},
    /* elbow flexion: the wrist moves forward */
    {"elbow_y", 1, "flexion", "hand", {0, 0, 0}, {1, 0, 0}, NULL, 0},
    /* wrist flexion, palm facing the thigh: the fingertips move toward the midline */
    {"wrist_x", 1, "flexion", "hand", {0, 0, -0.18}, {0, 1, 0}, NULL, 0},
    /* waist + = extension: C7 moves backward; + Z turns the trunk to the left */
    {"waist_y", 0, "extension", "head", {0, 0, 0}, {-1, 0, 0}, NULL, 0},
    {"waist_z", 0, "left_rotation", "torso", {0.1, 0, 0}, {0, 1, 0}, NULL, 0},
    {"waist_z", 0, "left_rotation", "r_upper_arm", {0, 0, 0}, {1, 0, 0}, NULL, 0},
    /* neck: + X bends the head to the left, + Y flexes it forward, + Z turns it left */
    {"neck_x", 0, "left_lateral_flexion", "head", {0, 0, 0.237}, {0, 1, 0}, NULL, 0},
    {"neck_y", 0, "flexion", "head", {0, 0, 0.237}, {1, 0, 0}, NULL, 0},
    {"neck_z", 0, "left_rotation", "head", {0.1, 0, 0}, {0, 1, 0}, NULL, 0},
};

static void check_direction(const tn_model *m, tn_state *s, const dir_case *c, int left)
{
    char dof[TN_NAME_MAX], link[TN_NAME_MAX], pre[TN_NAME_MAX];
    double p0[3], p1[3], joint[3], d[3], e[3], r = 0, len = 0, along = 0;
    int j, l, k, base = m->floating ? 7 : 0;
    snprintf(dof, sizeof dof, "%s%s", c->sided ? (left ? "l_" : "r_") : "", c->dof);
    snprintf(link, sizeof link, "%s%s", c->sided ? (left ? "l_" : "r_") : "", c->link);
    j = tn_model_dof_index(m, dof);
    l = tn_model_link_index(m, link);
    assert_true(j >= 0);
    assert_true(l >= 0);
    assert_string_equal(m->dof_motion[j], c->motion);

    memset(s->q, 0, sizeof s->q);
    s->q[3] = 1.0;
    if (c->pre_dof) {
        snprintf(pre, sizeof pre, "%s%s", c->sided ? (left ? "l_" : "r_") : "", c->pre_dof);
        assert_true(tn_model_dof_index(m, pre) >= 0);
        s->q[base + tn_model_dof_index(m, pre)] = c->pre_deg * DEG;
    }
    tn_kinematics(m, s);
    tn_point_world(m, s, l, c->point, p0);
    memcpy(joint, s->link_pos[m->dof_link[j]], sizeof joint);
    s->q[base + j] = 20 * DEG;
    tn_kinematics(m, s);
    tn_point_world(m, s, l, c->point, p1);
    /* every frame above the DOF is parallel to the world here (the pre-pose DOF comes after
     * it in its joint), so its axis in world is the unit vector of dof_axis */
    for (k = 0; k < 3; k++) {
        double v = p0[k] - joint[k];
        e[k] = c->dir[k] * (k == 1 && left ? -1 : 1);
        d[k] = p1[k] - p0[k];
        len += d[k] * d[k];
        if (k != m->dof_axis[j])
            r += v * v; /* distance from the axis */
        along += d[k] * e[k];
    }
    len = sqrt(len);
    r = sqrt(r);
    if (!(along >= 0.98 * len && len > 0.01))
        print_error("%s +20 deg: %s moved (%.4f %.4f %.4f), expected along (%g %g %g)\n", dof,
                    link, d[0], d[1], d[2], e[0], e[1], e[2]);
    assert_true(len > 0.01);
    /* the chord of a 20 degree turn points 10 degrees off the tangent: cos 10 = 0.985 */
    assert_true(along >= 0.98 * len);
    assert_near(len, 2 * r * sin(10 * DEG), 1e-9);
}

static void test_directions(void **unused)
{
    tn_model *m = load(BODY, NULL);
    tn_state *s = tn_state_new(m);
    size_t i;
    int covered[TN_MAX_DOFS] = {0}, j;
    (void)unused;
    assert_non_null(s);
    for (i = 0; i < sizeof dir_cases / sizeof dir_cases[0]; i++) {
        int side;
        for (side = 0; side <= dir_cases[i].sided; side++) {
            char dof[TN_NAME_MAX];
            check_direction(m, s, &dir_cases[i], side);
            snprintf(dof, sizeof dof, "%s%s", dir_cases[i].sided ? (side ? "l_" : "r_") : "",
                     dir_cases[i].dof);
            covered[tn_model_dof_index(m, dof)] = 1;
        }
    }
    /* every one of the 21 DOFs was checked */
    for (j = 0; j < m->ndof; j++) {
        if (!covered[j])
            print_error("DOF %s has no direction check\n", m->dof_name[j]);
        assert_true(covered[j]);
    }
    tn_state_free(s);
    test_free(m);
}

/* the same checks on each range table's model: the signs do not depend on the table */
static void test_directions_with_tables(void **unused)
{
    size_t t, i;
    (void)unused;
    for (t = 0; t < sizeof tables / sizeof tables[0]; t++) {
        tn_model *m = load(BODY, tables[t]);
        tn_state *s = tn_state_new(m);
        for (i = 0; i < sizeof dir_cases / sizeof dir_cases[0]; i++) {
            check_direction(m, s, &dir_cases[i], 0);
            if (dir_cases[i].sided)
                check_direction(m, s, &dir_cases[i], 1);
        }
        tn_state_free(s);
        test_free(m);
    }
}

static double start_deg(const tn_model *m, const char *dof)
{
    int j = tn_model_dof_index(m, dof);
    assert_true(j >= 0);
    return m->dof_start[j] / DEG;
}

/* Puts the feet flat (pitching the whole body about y), then returns the CoM x and the
 * heel and toe x of the right foot. */
static void flat_feet(const tn_model *m, tn_state *s, double *com_x, double *heel_x,
                      double *toe_x)
{
    int f = tn_model_link_index(m, "r_foot");
    double phi, com[3], heel[3], toe[3], h[3] = {0, 0, 0}, t[3] = {0, 0, 0};
    tn_model_start_q(m, s->q);
    tn_kinematics(m, s);
    phi = atan2(s->link_rot[f][6], s->link_rot[f][0]);
    s->q[3] = cos(phi / 2);
    s->q[5] = sin(phi / 2);
    tn_kinematics(m, s);
    assert_near(s->link_rot[f][6], 0.0, 1e-9);
    tn_com(m, s, com);
    h[0] = m->geom_pos[tt_link_geom(m, f)][0] - m->geom_size[tt_link_geom(m, f)][0] / 2;
    t[0] = m->geom_pos[tt_link_geom(m, f)][0] + m->geom_size[tt_link_geom(m, f)][0] / 2;
    tn_point_world(m, s, f, h, heel);
    tn_point_world(m, s, f, t, toe);
    *com_x = com[0];
    *heel_x = heel[0];
    *toe_x = toe[0];
}

static void test_start_stances(void **unused)
{
    size_t t;
    (void)unused;
    for (t = 0; t < sizeof tables / sizeof tables[0]; t++) {
        tn_model *m = load(BODY, tables[t]);
        tn_state *s = tn_state_new(m);
        double com_x, heel_x, toe_x;
        int j;
        for (j = 0; j < m->ndof; j++) {
            assert_true(m->dof_range[j][0] <= m->dof_start[j]);
            assert_true(m->dof_start[j] <= m->dof_range[j][1]);
        }
        /* left and right stances mirror each other */
        for (j = 0; j < m->ndof; j++)
            if (strncmp(m->dof_name[j], "r_", 2) == 0) {
                char other[TN_NAME_MAX];
                snprintf(other, sizeof other, "l_%s", m->dof_name[j] + 2);
                assert_near(start_deg(m, other), m->dof_start[j] / DEG, 1e-12);
                assert_near(m->dof_range[tn_model_dof_index(m, other)][0], m->dof_range[j][0],
                            1e-12);
                assert_near(m->dof_range[tn_model_dof_index(m, other)][1], m->dof_range[j][1],
                            1e-12);
            }
        /* standing is plausible: with the feet flat, the CoM lies over the foot */
        flat_feet(m, s, &com_x, &heel_x, &toe_x);
        if (!(com_x > heel_x && com_x < toe_x))
            print_error("%s: CoM x %.3f outside the foot [%.3f, %.3f]\n", tables[t], com_x,
                        heel_x, toe_x);
        assert_true(com_x > heel_x && com_x < toe_x);
        tn_state_free(s);
        test_free(m);
    }
}

static void test_elderly_stance(void **unused)
{
    tn_model *m = load(BODY, tables[0]);
    (void)unused;
    /* the table's knee never straightens past 32 degrees of flexion (q = -32) */
    assert_near(m->dof_range[tn_model_dof_index(m, "r_knee_y")][1] / DEG, -32.0, 1e-9);
    assert_true(start_deg(m, "r_knee_y") <= -32.0);
    assert_true(start_deg(m, "l_knee_y") <= -32.0);
    /* stooped: hips and trunk flexed, elbows bent at least 28 */
    assert_true(start_deg(m, "r_hip_y") >= 4.0);
    assert_true(start_deg(m, "waist_y") <= -1.0);
    assert_true(start_deg(m, "r_elbow_y") >= 28.0);
    /* the table's values, right side as printed */
    assert_near(m->dof_range[tn_model_dof_index(m, "r_shoulder_y")][0] / DEG, -109.0, 1e-9);
    assert_near(m->dof_range[tn_model_dof_index(m, "r_shoulder_z")][1] / DEG, 109.0, 1e-9);
    assert_near(m->dof_range[tn_model_dof_index(m, "r_hip_x")][1] / DEG, 19.0, 1e-9);
    assert_near(m->dof_range[tn_model_dof_index(m, "r_ankle_y")][1] / DEG, 28.0, 1e-9);
    test_free(m);
}

static void test_adult_stance(void **unused)
{
    tn_model *m = load(BODY, tables[1]);
    (void)unused;
    /* near upright, knees and hips slightly flexed */
    assert_true(start_deg(m, "r_knee_y") < 0.0 && start_deg(m, "r_knee_y") > -15.0);
    assert_true(start_deg(m, "r_hip_y") > 0.0 && start_deg(m, "r_hip_y") < 15.0);
    assert_near(m->dof_range[tn_model_dof_index(m, "r_knee_y")][0] / DEG, -130.0, 1e-9);
    assert_near(m->dof_range[tn_model_dof_index(m, "r_hip_y")][1] / DEG, 125.0, 1e-9);
    test_free(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sizes),
        cmocka_unit_test(test_masses),
        cmocka_unit_test(test_segment_values),
        cmocka_unit_test(test_directions),
        cmocka_unit_test(test_directions_with_tables),
        cmocka_unit_test(test_start_stances),
        cmocka_unit_test(test_elderly_stance),
        cmocka_unit_test(test_adult_stance),
    };
    return cmocka_run_group_tests_name("humanoid", tests, NULL, NULL);
}
