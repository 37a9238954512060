/* A built-in 15-link, 21-DOF humanoid made with the C builder, and a kinematic forward fall of
 * it written as a trajectory file: something to look at and test against with no body file. */
#include "viewer.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#define PI 3.14159265358979323846

typedef struct demo_link {
    const char *name, *parent, *joint;
    double offset[3];   /* joint centre in the parent frame (m) */
    double mass;        /* kg */
    double center[3];   /* box centre = centre of mass, link frame (m) */
    double size[3];     /* box edges (m) */
    const char *dofs;   /* axis letters in order, e.g. "XYZ" */
    double sign[3];     /* dof_sign per DOF: anatomical +q direction */
    const char *motion[3];
} demo_link;

/* dimensions of a 1.70 m, 65 kg adult; masses follow de Leva's fractions roughly */
static const demo_link links[] = {
    {"pelvis", NULL, "", {0, 0, 0}, 7.3, {0, 0, 0}, {0.20, 0.30, 0.18}, "", {0}, {0}},
    {"torso", "pelvis", "waist", {0, 0, 0.10}, 20.6, {0, 0, 0.23}, {0.20, 0.34, 0.46}, "YZ",
     {1, 1}, {"flexion", "left rotation"}},
    {"head", "torso", "neck", {0, 0, 0.46}, 4.5, {0.01, 0, 0.11}, {0.19, 0.16, 0.22}, "XYZ",
     {1, 1, 1}, {"left bending", "flexion", "left rotation"}},
    {"r_upper_arm", "torso", "r_shoulder", {0, -0.21, 0.40}, 1.8, {0, 0, -0.14},
     {0.09, 0.09, 0.28}, "YZ", {-1, -1}, {"flexion", "internal rotation"}},
    {"r_forearm", "r_upper_arm", "r_elbow", {0, 0, -0.29}, 1.1, {0, 0, -0.13},
     {0.075, 0.075, 0.26}, "Y", {-1}, {"flexion"}},
    {"r_hand", "r_forearm", "r_wrist", {0, 0, -0.27}, 0.4, {0, 0, -0.08}, {0.08, 0.03, 0.16},
     "X", {1}, {"flexion"}},
    {"l_upper_arm", "torso", "l_shoulder", {0, 0.21, 0.40}, 1.8, {0, 0, -0.14},
     {0.09, 0.09, 0.28}, "YZ", {-1, 1}, {"flexion", "internal rotation"}},
    {"l_forearm", "l_upper_arm", "l_elbow", {0, 0, -0.29}, 1.1, {0, 0, -0.13},
     {0.075, 0.075, 0.26}, "Y", {-1}, {"flexion"}},
    {"l_hand", "l_forearm", "l_wrist", {0, 0, -0.27}, 0.4, {0, 0, -0.08}, {0.08, 0.03, 0.16},
     "X", {-1}, {"flexion"}},
    {"r_thigh", "pelvis", "r_hip", {0, -0.09, -0.05}, 9.2, {0, 0, -0.20}, {0.14, 0.14, 0.40},
     "XY", {-1, -1}, {"abduction", "flexion"}},
    {"r_shank", "r_thigh", "r_knee", {0, 0, -0.42}, 2.8, {0, 0, -0.20}, {0.10, 0.10, 0.40},
     "Y", {1}, {"flexion"}},
    {"r_foot", "r_shank", "r_ankle", {0, 0, -0.42}, 0.9, {0.05, 0, -0.035}, {0.25, 0.09, 0.07},
     "Y", {-1}, {"dorsiflexion"}},
    {"l_thigh", "pelvis", "l_hip", {0, 0.09, -0.05}, 9.2, {0, 0, -0.20}, {0.14, 0.14, 0.40},
     "XY", {1, -1}, {"abduction", "flexion"}},
    {"l_shank", "l_thigh", "l_knee", {0, 0, -0.42}, 2.8, {0, 0, -0.20}, {0.10, 0.10, 0.40},
     "Y", {1}, {"flexion"}},
    {"l_foot", "l_shank", "l_ankle", {0, 0, -0.42}, 0.9, {0.05, 0, -0.035}, {0.25, 0.09, 0.07},
     "Y", {-1}, {"dorsiflexion"}},
};

/* pelvis height that puts the soles 1.6 mm into the floor: the feet carry the body weight */
#define DEMO_PELVIS_Z (0.05 + 0.42 + 0.42 + 0.07 - 0.0016)

int tnv_demo_model(tn_model *m)
{
    tn_error err;
    size_t i;
    int k;
    tn_model_init(m, "demo", 1);
    for (i = 0; i < sizeof links / sizeof links[0]; i++) {
        const demo_link *d = &links[i];
        double I[6] = {0, 0, 0, 0, 0, 0}, x = d->size[0], y = d->size[1], z = d->size[2];
        int parent = d->parent ? tn_model_link_index(m, d->parent) : -1, l;
        I[0] = d->mass / 12 * (y * y + z * z);
        I[1] = d->mass / 12 * (x * x + z * z);
        I[2] = d->mass / 12 * (x * x + y * y);
        l = tn_model_add_link(m, d->name, parent, d->joint, d->offset, d->mass, d->center, I, &err);
        if (l < 0)
            return tnv_fail("demo body: %s", err.message);
        for (k = 0; d->dofs[k]; k++) {
            char name[TN_NAME_MAX];
            tn_axis ax = d->dofs[k] == 'X' ? TN_AXIS_X : d->dofs[k] == 'Y' ? TN_AXIS_Y : TN_AXIS_Z;
            snprintf(name, sizeof name, "%s_%c", d->joint, d->dofs[k] - 'A' + 'a');
            if (tn_model_add_dof(m, name, ax, d->sign[k], d->motion[k], &err) < 0)
                return tnv_fail("demo body: %s", err.message);
        }
        if (tn_model_add_geom(m, l, TN_GEOM_BOX, d->center, NULL, d->size, &err) < 0)
            return tnv_fail("demo body: %s", err.message);
    }
    if (tn_model_finish(m, &err) != TN_OK)
        return tnv_fail("demo body: %s", err.message);
    m->stature = 1.70;
    return 0;
}

static double smooth(double t, double t0, double t1)
{
    double u = (t - t0) / (t1 - t0);
    if (u <= 0)
        return 0;
    if (u >= 1)
        return 1;
    return u * u * (3 - 2 * u);
}

static void set_dof(const tn_model *m, double *q, const char *name, double deg)
{
    int j = tn_model_dof_index(m, name);
    if (j >= 0)
        q[7 + j] = deg * PI / 180;
}

/* pose at time t: a forward topple about the ankles, then arms reaching out, knees giving */
static void demo_pose(const tn_model *m, tn_state *s, double t)
{
    double *q = s->q, fall = smooth(t, 0.15, 0.95), react = smooth(t, 0.35, 0.8);
    double brace = smooth(t, 0.8, 1.0);
    double pitch = (84.0 * PI / 180) * fall * fall, a0[3], a1[3], lo = HUGE_VAL, lift;
    const double sole[3] = {0, 0, 0};
    int l, k, foot = tn_model_link_index(m, "r_foot");
    tn_model_start_q(m, q);
    /* arms reach forward, then give at the elbows as the hands land */
    set_dof(m, q, "r_shoulder_y", 80 * react + 70 * brace);
    set_dof(m, q, "l_shoulder_y", 70 * react + 75 * brace);
    set_dof(m, q, "r_elbow_y", 10 * react + 15 * brace);
    set_dof(m, q, "l_elbow_y", 15 * react + 20 * brace);
    set_dof(m, q, "r_hip_y", 8 * react);
    set_dof(m, q, "l_hip_y", 4 * react);
    set_dof(m, q, "r_knee_y", 12 * react);
    set_dof(m, q, "l_knee_y", 6 * react);
    set_dof(m, q, "waist_y", 6 * react);
    set_dof(m, q, "neck_y", -30 * react);
    /* feet stay flat until the body is well over: ankles take up the pitch */
    set_dof(m, q, "r_ankle_y", (pitch * 180 / PI) * (1 - fall) - 20 * brace);
    set_dof(m, q, "l_ankle_y", (pitch * 180 / PI) * (1 - fall) - 25 * brace);
    /* rotate the root about +y (head forward) and keep the right ankle where it stood */
    q[3] = cos(0.5 * pitch);
    q[4] = 0;
    q[5] = sin(0.5 * pitch);
    q[6] = 0;
    q[0] = q[1] = 0;
    q[2] = DEMO_PELVIS_Z;
    memset(s->v, 0, sizeof s->v);
    tn_kinematics(m, s);
    tn_point_world(m, s, foot, sole, a1);
    a0[0] = 0;
    a0[1] = -0.09;
    a0[2] = DEMO_PELVIS_Z - 0.05 - 0.84;
    q[0] += a0[0] - a1[0];
    q[2] += a0[2] - a1[2];
    tn_kinematics(m, s);
    /* no corner deeper than 5 mm: the floor holds the body up */
    for (l = 0; l < m->nlink; l++)
        for (k = 0; k < 8; k++) {
            double c[3], w[3], bc[3], bs[3];
            int a;
            tn_model_link_bounds(m, l, bc, bs);
            for (a = 0; a < 3; a++)
                c[a] = bc[a] + ((k >> a) & 1 ? 0.5 : -0.5) * bs[a];
            tn_point_world(m, s, l, c, w);
            if (w[2] < lo)
                lo = w[2];
        }
    lift = -0.005 - lo;
    if (lift > 0) {
        q[2] += lift;
        tn_kinematics(m, s);
    }
}

int tnv_demo_write(const char *path)
{
    tn_trajectory_writer w;
    tn_trajectory_info info;
    tn_model m;
    tn_state *s;
    tn_error err;
    int i;
    if (tnv_demo_model(&m))
        return -1;
    if (!(s = tn_state_new(&m)))
        return tnv_fail("out of memory");
    /* the library's own writer: the same header, columns and atomic output as a real fall */
    memset(&info, 0, sizeof info);
    snprintf(info.body, sizeof info.body, "%s", TNV_DEMO_MODEL);
    snprintf(info.scenario, sizeof info.scenario, "builtin:demo-fall");
    tn_error_clear(&err);
    if (tn_trajectory_open(&w, &m, path, &info, &err) != TN_OK) {
        tn_state_free(s);
        return tnv_fail_error(&err);
    }
    for (i = 0; i <= 120; i++) {
        demo_pose(&m, s, i * 0.01);
        s->time = i * 0.01;
        if (tn_trajectory_append(&w, &m, s, &err) != TN_OK)
            break;
    }
    tn_state_free(s);
    if (err.code != TN_OK || tn_trajectory_commit(&w, &err) != TN_OK) {
        tn_trajectory_abort(&w);
        return tnv_fail_error(&err);
    }
    return 0;
}
