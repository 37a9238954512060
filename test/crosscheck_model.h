/* A test body built with the C builder: 13 links, 22 DOFs, joints of 1, 2 and 3 DOFs in
 * several axis orders and signs, offsets on every axis, centres of mass off the joint axes and
 * full (rotated) inertia tensors, so that an exported URDF exercises every part of the mapping.
 * Included by the URDF test, the cross-check dumper and the dynamics benchmark, with the random
 * states they share. */
#ifndef TENTOU_TEST_CROSSCHECK_MODEL_H
#define TENTOU_TEST_CROSSCHECK_MODEL_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "tentou.h"

/* Inertia about the CoM with principal moments p (kg m^2) and principal axes rotated by the
 * angles a (rad) about X, then Y, then Z: I = R diag(p) R^T, packed xx yy zz xy xz yz. */
static void xc_inertia(const double p[3], const double a[3], double I[6])
{
    double cx = cos(a[0]), sx = sin(a[0]), cy = cos(a[1]), sy = sin(a[1]);
    double cz = cos(a[2]), sz = sin(a[2]);
    double R[3][3], F[3][3];
    int i, j, k;
    /* R = Rz Ry Rx */
    R[0][0] = cz * cy; R[0][1] = cz * sy * sx - sz * cx; R[0][2] = cz * sy * cx + sz * sx;
    R[1][0] = sz * cy; R[1][1] = sz * sy * sx + cz * cx; R[1][2] = sz * sy * cx - cz * sx;
    R[2][0] = -sy;     R[2][1] = cy * sx;                R[2][2] = cy * cx;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            F[i][j] = 0;
            for (k = 0; k < 3; k++)
                F[i][j] += R[i][k] * p[k] * R[j][k];
        }
    I[0] = F[0][0]; I[1] = F[1][1]; I[2] = F[2][2];
    I[3] = F[0][1]; I[4] = F[0][2]; I[5] = F[1][2];
}

typedef struct xc_link {
    const char *name, *parent, *joint;
    double offset[3], mass, com[3], principal[3], angles[3], box_center[3], box_size[3];
    int ndof;
    const char *dof[3];
    int axis[3];
    double sign[3];
} xc_link;

static const xc_link xc_links[] = {
    {"pelvis", NULL, NULL, {0, 0, 0}, 11.2, {0.012, -0.004, 0.031}, {0.11, 0.09, 0.10},
     {0.1, -0.2, 0.3}, {0, 0, 0.02}, {0.2, 0.3, 0.15}, 0, {NULL}, {0}, {0}},
    {"torso", "pelvis", "waist", {0.01, 0.002, 0.12}, 24.7, {-0.01, 0.003, 0.21},
     {0.9, 0.75, 0.31}, {-0.05, 0.12, 0.4}, {0, 0, 0.22}, {0.22, 0.34, 0.45}, 2,
     {"waist_y", "waist_z"}, {TN_AXIS_Y, TN_AXIS_Z}, {1, -1}},
    {"head", "torso", "neck", {0.015, -0.001, 0.47}, 5.1, {0.02, 0.001, 0.11},
     {0.032, 0.035, 0.021}, {0.3, 0.1, -0.2}, {0.02, 0, 0.11}, {0.2, 0.16, 0.24}, 3,
     {"neck_x", "neck_y", "neck_z"}, {TN_AXIS_X, TN_AXIS_Y, TN_AXIS_Z}, {1, -1, 1}},
    {"r_upper_arm", "torso", "r_shoulder", {0.005, -0.19, 0.41}, 2.2, {0.004, -0.01, -0.14},
     {0.013, 0.014, 0.004}, {0.2, 0.05, 0.1}, {0, 0, -0.14}, {0.08, 0.08, 0.3}, 3,
     {"r_shoulder_z", "r_shoulder_y", "r_shoulder_x"}, {TN_AXIS_Z, TN_AXIS_Y, TN_AXIS_X},
     {-1, 1, -1}},
    {"r_forearm", "r_upper_arm", "r_elbow", {0.001, 0.002, -0.29}, 1.3, {0.003, 0.002, -0.12},
     {0.007, 0.0072, 0.0013}, {0.1, -0.1, 0.05}, {0, 0, -0.12}, {0.07, 0.07, 0.26}, 1,
     {"r_elbow_y"}, {TN_AXIS_Y}, {-1}},
    {"r_hand", "r_forearm", "r_wrist", {0, 0.003, -0.26}, 0.45, {0.002, 0.001, -0.07},
     {0.0011, 0.0009, 0.0004}, {0.4, 0.2, -0.3}, {0, 0, -0.07}, {0.03, 0.09, 0.16}, 1,
     {"r_wrist_x"}, {TN_AXIS_X}, {1}},
    {"l_upper_arm", "torso", "l_shoulder", {0.005, 0.19, 0.41}, 2.2, {0.004, 0.01, -0.14},
     {0.013, 0.014, 0.004}, {-0.2, 0.05, -0.1}, {0, 0, -0.14}, {0.08, 0.08, 0.3}, 2,
     {"l_shoulder_y", "l_shoulder_z"}, {TN_AXIS_Y, TN_AXIS_Z}, {1, 1}},
    {"l_forearm", "l_upper_arm", "l_elbow", {0.001, -0.002, -0.29}, 1.3, {0.003, -0.002, -0.12},
     {0.007, 0.0072, 0.0013}, {-0.1, -0.1, -0.05}, {0, 0, -0.12}, {0.07, 0.07, 0.26}, 1,
     {"l_elbow_y"}, {TN_AXIS_Y}, {-1}},
    {"r_thigh", "pelvis", "r_hip", {0.003, -0.088, -0.06}, 9.8, {0.006, 0.004, -0.18},
     {0.17, 0.165, 0.035}, {0.05, 0.02, 0.3}, {0, 0, -0.2}, {0.14, 0.14, 0.42}, 3,
     {"r_hip_x", "r_hip_y", "r_hip_z"}, {TN_AXIS_X, TN_AXIS_Y, TN_AXIS_Z}, {-1, -1, -1}},
    {"r_shank", "r_thigh", "r_knee", {0.002, 0.001, -0.42}, 3.6, {-0.004, 0.002, -0.18},
     {0.05, 0.048, 0.006}, {0.02, -0.03, 0.1}, {0, 0, -0.2}, {0.1, 0.1, 0.4}, 1,
     {"r_knee_y"}, {TN_AXIS_Y}, {-1}},
    {"r_foot", "r_shank", "r_ankle", {0.0, -0.004, -0.43}, 1.1, {0.05, 0.003, -0.04},
     {0.001, 0.0045, 0.005}, {0.1, 0.15, -0.05}, {0.05, 0, -0.04}, {0.25, 0.1, 0.07}, 2,
     {"r_ankle_y", "r_ankle_x"}, {TN_AXIS_Y, TN_AXIS_X}, {1, 1}},
    {"l_thigh", "pelvis", "l_hip", {0.003, 0.088, -0.06}, 9.8, {0.006, -0.004, -0.18},
     {0.17, 0.165, 0.035}, {-0.05, 0.02, -0.3}, {0, 0, -0.2}, {0.14, 0.14, 0.42}, 2,
     {"l_hip_x", "l_hip_y"}, {TN_AXIS_X, TN_AXIS_Y}, {1, -1}},
    {"l_shank", "l_thigh", "l_knee", {0.002, -0.001, -0.42}, 3.6, {-0.004, -0.002, -0.18},
     {0.05, 0.048, 0.006}, {-0.02, -0.03, -0.1}, {0, 0, -0.2}, {0.1, 0.1, 0.4}, 1,
     {"l_knee_y"}, {TN_AXIS_Y}, {-1}},
};

/* Builds the test body into m (floating root); returns TN_OK or the builder's error. */
static tn_status xc_build_model(tn_model *m, tn_error *err)
{
    size_t i;
    int k;
    tn_model_init(m, "crosscheck", 1);
    for (i = 0; i < sizeof xc_links / sizeof xc_links[0]; i++) {
        const xc_link *d = &xc_links[i];
        double I[6];
        int l, parent = d->parent ? tn_model_link_index(m, d->parent) : -1;
        xc_inertia(d->principal, d->angles, I);
        l = tn_model_add_link(m, d->name, parent, d->joint, d->offset, d->mass, d->com, I, err);
        if (l < 0)
            return err ? err->code : TN_ERR_MODEL;
        if (tn_model_add_geom(m, l, TN_GEOM_BOX, d->box_center, NULL, d->box_size, err) < 0)
            return err ? err->code : TN_ERR_MODEL;
        for (k = 0; k < d->ndof; k++) {
            int j = tn_model_add_dof(m, d->dof[k], (tn_axis)d->axis[k], d->sign[k], "test", err);
            if (j < 0)
                return err ? err->code : TN_ERR_MODEL;
            /* distinct ranges and torque limits per DOF, some unbounded */
            m->dof_range[j][0] = -0.5 - 0.05 * j;
            m->dof_range[j][1] = 0.7 + 0.03 * j;
            m->dof_torque_limit[j] = j % 3 == 0 ? 0.0 : 40.0 + j;
        }
    }
    return tn_model_finish(m, err);
}

/* splitmix64: a small, portable generator, so the states do not depend on the C library */
static inline double xc_uniform(uint64_t *st)
{
    uint64_t z = (*st += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

static inline double xc_gauss(uint64_t *st) /* Box-Muller, standard normal */
{
    double u = xc_uniform(st), w = xc_uniform(st);
    return sqrt(-2.0 * log(u + 1e-300)) * cos(6.283185307179586 * w);
}

/* A random state: root in the unit cube with a uniformly random unit quaternion, joint angles
 * uniform in [-3, 3] rad (beyond the movable ranges on purpose), velocities N(0, 2^2). */
static inline void xc_random_state(const tn_model *m, tn_state *s, uint64_t *rng)
{
    int i, base = m->floating ? 7 : 0;
    if (m->floating) {
        double nrm = 0;
        for (i = 0; i < 3; i++)
            s->q[i] = 2 * xc_uniform(rng) - 1;
        for (i = 3; i < 7; i++) {
            s->q[i] = xc_gauss(rng);
            nrm += s->q[i] * s->q[i];
        }
        for (i = 3; i < 7; i++)
            s->q[i] /= sqrt(nrm);
    }
    for (i = 0; i < m->ndof; i++)
        s->q[base + i] = 3.0 * (2 * xc_uniform(rng) - 1);
    for (i = 0; i < m->nv; i++)
        s->v[i] = 2.0 * xc_gauss(rng);
}

#endif
