/* Small inline models for the tests: a random tree and helpers (header-only, test use). */
#ifndef TENTOU_TEST_MODELS_H
#define TENTOU_TEST_MODELS_H

#include "tentou.h"

#include <math.h>
#include <stdio.h>
#include <stdint.h>
#include <string.h>

/* A tiny deterministic generator (xorshift64*) so tests do not depend on the C library's rand. */
typedef struct { uint64_t s; } tt_rng;
/* the first contact geometry of link l (-1: none) */
static inline int tt_link_geom(const tn_model *m, int l)
{
    int g;
    for (g = 0; g < m->ngeom; g++)
        if (m->geom_link[g] == l)
            return g;
    return -1;
}

static inline double tt_uniform(tt_rng *r, double lo, double hi)
{
    r->s ^= r->s >> 12; r->s ^= r->s << 25; r->s ^= r->s >> 27;
    return lo + (hi - lo) * (double)((r->s * 2685821657736338717ULL) >> 11) / 9007199254740992.0;
}

/* A random physical inertia about the CoM: principal moments rotated by a random rotation. */
static inline void tt_random_inertia(tt_rng *r, double mass, double I[6])
{
    double a = tt_uniform(r, 0.02, 0.3), b = tt_uniform(r, 0.02, 0.3), c = tt_uniform(r, 0.02, 0.3);
    double p[3] = {mass * (b * b + c * c) / 12, mass * (a * a + c * c) / 12, mass * (a * a + b * b) / 12};
    double q[4] = {tt_uniform(r, -1, 1), tt_uniform(r, -1, 1), tt_uniform(r, -1, 1), tt_uniform(r, -1, 1)};
    double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), R[9], w, x, y, z;
    int i, j, k;
    double full[9];
    w = q[0] / n; x = q[1] / n; y = q[2] / n; z = q[3] / n;
    R[0] = 1 - 2 * (y * y + z * z); R[1] = 2 * (x * y - w * z); R[2] = 2 * (x * z + w * y);
    R[3] = 2 * (x * y + w * z); R[4] = 1 - 2 * (x * x + z * z); R[5] = 2 * (y * z - w * x);
    R[6] = 2 * (x * z - w * y); R[7] = 2 * (y * z + w * x); R[8] = 1 - 2 * (x * x + y * y);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            full[3 * i + j] = 0;
            for (k = 0; k < 3; k++)
                full[3 * i + j] += R[3 * i + k] * p[k] * R[3 * j + k];
        }
    I[0] = full[0]; I[1] = full[4]; I[2] = full[8];
    I[3] = full[1]; I[4] = full[2]; I[5] = full[5];
}

/* A random tree of nlink links, each joint 1..3 DOFs about random axes and signs. */
static inline void tt_random_model(tn_model *m, int nlink, int floating, uint64_t seed)
{
    tt_rng r = {seed * 0x9E3779B97F4A7C15ULL + 1};
    int l, k;
    char name[32];
    tn_model_init(m, "random", floating);
    for (l = 0; l < nlink; l++) {
        double off[3], com[3], I[6], mass = tt_uniform(&r, 0.5, 5.0);
        int parent = l == 0 ? -1 : (int)tt_uniform(&r, 0, l - 0.001);
        for (k = 0; k < 3; k++) {
            off[k] = tt_uniform(&r, -0.3, 0.3);
            com[k] = tt_uniform(&r, -0.15, 0.15);
        }
        tt_random_inertia(&r, mass, I);
        snprintf(name, sizeof name, "link%d", l);
        tn_model_add_link(m, name, parent, l ? "joint" : NULL, off, mass, com, I, NULL);
        snprintf(m->joint_name[l], TN_NAME_MAX, "joint%d", l);
        if (l > 0) {
            int nd = 1 + (int)tt_uniform(&r, 0, 2.999), first = (int)tt_uniform(&r, 0, 2.999);
            int step = tt_uniform(&r, 0, 1) < 0.5 ? 1 : 2; /* distinct axes within a joint */
            for (k = 0; k < nd; k++) {
                snprintf(name, sizeof name, "j%d_%d", l, k);
                tn_model_add_dof(m, name, (tn_axis)((first + k * step) % 3),
                                 tt_uniform(&r, 0, 1) < 0.5 ? -1.0 : 1.0, "test", NULL);
            }
        }
    }
    tn_model_finish(m, NULL);
}

/* A random state: position, unit quaternion, joint angles and velocities. */
static inline void tt_random_state(const tn_model *m, tn_state *s, tt_rng *r, double vscale)
{
    int i;
    for (i = 0; i < m->nq; i++)
        s->q[i] = tt_uniform(r, -1.5, 1.5);
    if (m->floating) {
        double n = 0;
        for (i = 3; i < 7; i++)
            n += s->q[i] * s->q[i];
        n = sqrt(n);
        for (i = 3; i < 7; i++)
            s->q[i] /= n;
    }
    for (i = 0; i < m->nv; i++)
        s->v[i] = tt_uniform(r, -vscale, vscale);
}

#endif
