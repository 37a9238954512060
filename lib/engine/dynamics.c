/* Articulated dynamics: ABA (forward), RNEA (inverse), CRBA (mass matrix), energy, momentum.
 * Names follow Featherstone, "Rigid Body Dynamics Algorithms" (2008): tables 5.1, 6.2, 7.1, 9.6. */
#include "tentou/dynamics.h"
#include "internal.h"
#include "spatial.h"
#include "stages1.h"

/* root generalized coordinates are [linear; angular], spatial vectors [angular; linear] */
static void root_from_spatial(const double s6[6], double *g)
{
    g[0] = s6[3]; g[1] = s6[4]; g[2] = s6[5];
    g[3] = s6[0]; g[4] = s6[1]; g[5] = s6[2];
}

static void root_to_spatial(const double *g, double s6[6])
{
    s6[0] = g[3]; s6[1] = g[4]; s6[2] = g[5];
    s6[3] = g[0]; s6[4] = g[1]; s6[5] = g[2];
}

/* Gravity as the acceleration of the root frame: a uniform field moves every body alike, so
 * the dynamics run gravity-free and the root's acceleration is shifted by g (in root axes). */
static void gravity_in_root(const tn_model *m, const tn_state *s, double g6[6])
{
    g6[0] = g6[1] = g6[2] = 0.0;
    tni_mat_t_vec(s->work.body[0].R, m->opt.gravity, g6 + 3);
}

void tn_aba(const tn_model *m, tn_state *s, const double *tau, const double (*xfrc)[6],
            double *qacc)
{
    tn_kinematics(m, s);
    tni_aba_prepared(m, s, tau, xfrc, qacc);
}

void tni_aba_prepared(const tn_model *m, tn_state *s, const double *tau, const double (*xfrc)[6],
                      double *qacc)
{
    tw_aba(m, s, tau, xfrc, qacc);
}

void tn_rnea(const tn_model *m, tn_state *s, const double *qacc, const double (*xfrc)[6],
             double *tau)
{
    int rv = m->floating ? 6 : 0, b, i;
    unsigned char forced[TN_MAX_BODIES];
    tn_kinematics(m, s);
    tw_external_forces(m, s, xfrc, forced);

    /* forward: accelerations and body forces f = I a + v x* I v - f_ext */
    if (m->floating) {
        double g6[6];
        root_to_spatial(qacc, s->work.body[0].acc);
        gravity_in_root(m, s, g6);
        for (i = 0; i < 6; i++)
            s->work.body[0].acc[i] -= g6[i];
    } else {
        s->work.body[0].acc[0] = s->work.body[0].acc[1] = s->work.body[0].acc[2] = 0.0;
        for (i = 0; i < 3; i++)
            s->work.body[0].acc[3 + i] = -m->opt.gravity[i];
    }
    for (b = 0; b < m->nbody; b++) {
        double I[21], Ia[6], Iv[6], vf[6], *a = s->work.body[b].acc;
        if (b > 0) {
            TW_AXIS_DISPATCH(m->body_axis[b], tw_motion_to_child, m->body_shifted[b],
                             m->body_dir[b], s->work.body[b].cs[0], s->work.body[b].cs[1],
                             s->work.body[b].r, s->work.body[m->body_parent[b]].acc, a);
            for (i = 0; i < 6; i++)
                a[i] += s->work.body[b].c[i];
            tw_subspace_add(m, b, a, m->body_sign[b] * qacc[rv + b - 1]);
        }
        tni_inertia_rigid(m->body_mass[b], m->body_h[b], m->body_I[b], I);
        tni_inertia_mul(I, a, Ia);
        tni_inertia_mul(I, s->work.body[b].vel, Iv);
        tni_force_cross(s->work.body[b].vel, Iv, vf);
        for (i = 0; i < 6; i++)
            s->work.body[b].f[i] = forced[b] ? Ia[i] + vf[i] - s->work.body[b].fext[i]
                                             : Ia[i] + vf[i];
    }
    /* backward: joint forces, leaves to root */
    for (b = m->nbody - 1; b >= 1; b--) {
        double fp[6];
        int p = m->body_parent[b];
        tau[rv + b - 1] = m->body_sign[b] * tw_subspace_dot(m, b, s->work.body[b].f);
        TW_AXIS_DISPATCH(m->body_axis[b], tw_force_to_parent, m->body_shifted[b], m->body_dir[b],
                         s->work.body[b].cs[0], s->work.body[b].cs[1], s->work.body[b].r,
                         s->work.body[b].f, fp);
        for (i = 0; i < 6; i++)
            s->work.body[p].f[i] += fp[i];
    }
    if (m->floating)
        root_from_spatial(s->work.body[0].f, tau);
}

void tn_crba(const tn_model *m, tn_state *s, double *M)
{
    int nv = m->nv, rv = m->floating ? 6 : 0, b, i, j;
#define Ic(b) (s->work.body[b].IA) /* composite inertias reuse the articulated scratch */
    tn_kinematics(m, s);
    for (b = 0; b < m->nbody; b++)
        tni_inertia_rigid(m->body_mass[b], m->body_h[b], m->body_I[b], Ic(b));
    for (b = m->nbody - 1; b >= 1; b--) {
        double I[21]; /* turned on the way: Ic(b) is needed again below */
        memcpy(I, Ic(b), sizeof I);
        TW_AXIS_DISPATCH(m->body_axis[b], tw_inertia_to_parent_add, m->body_shifted[b],
                         m->body_dir[b], s->work.body[b].cs[0], s->work.body[b].cs[1],
                         s->work.body[b].r, I, NULL, Ic(m->body_parent[b]));
    }
    memset(M, 0, sizeof(double) * (size_t)nv * (size_t)nv);

    for (b = 1; b < m->nbody; b++) {
        double F[6], e[6] = {0, 0, 0, 0, 0, 0};
        int col = rv + b - 1, k = b;
        tw_subspace_add(m, b, e, m->body_sign[b]);
        tni_inertia_mul(Ic(b), e, F);
        M[col * nv + col] = m->body_sign[b] * tw_subspace_dot(m, b, F);
        while (m->body_parent[k] >= 0) {
            double Fp[6];
            TW_AXIS_DISPATCH(m->body_axis[k], tw_force_to_parent, m->body_shifted[k],
                             m->body_dir[k], s->work.body[k].cs[0], s->work.body[k].cs[1],
                             s->work.body[k].r, F, Fp);
            memcpy(F, Fp, sizeof F);
            k = m->body_parent[k];
            if (k > 0) {
                int row = rv + k - 1;
                M[row * nv + col] = M[col * nv + row] =
                    m->body_sign[k] * tw_subspace_dot(m, k, F);
            } else if (m->floating) {
                double g[6];
                root_from_spatial(F, g);
                for (i = 0; i < 6; i++)
                    M[i * nv + col] = M[col * nv + i] = g[i];
            }
        }
    }
    if (m->floating) {
        /* the root block is the whole body's composite inertia, reordered to [linear; angular] */
        double full[36];
        static const int perm[6] = {3, 4, 5, 0, 1, 2};
        tni_inertia_full(Ic(0), full);
        for (i = 0; i < 6; i++)
            for (j = 0; j < 6; j++)
                M[i * nv + j] = full[6 * perm[i] + perm[j]];
    }
#undef Ic
}

void tn_energy(const tn_model *m, tn_state *s, double *kinetic, double *potential)
{
    double ke = 0.0, pe = 0.0;
    int b;
    tn_kinematics(m, s);
    for (b = 0; b < m->nbody; b++) {
        double I[21], Iv[6], c[3], cw[3];
        const double *v = s->work.body[b].vel;
        if (m->body_mass[b] <= 0.0)
            continue;
        tni_inertia_rigid(m->body_mass[b], m->body_h[b], m->body_I[b], I);
        tni_inertia_mul(I, v, Iv);
        ke += 0.5 * (v[0] * Iv[0] + v[1] * Iv[1] + v[2] * Iv[2] + v[3] * Iv[3] + v[4] * Iv[4] +
                     v[5] * Iv[5]);
        c[0] = m->body_h[b][0] / m->body_mass[b];
        c[1] = m->body_h[b][1] / m->body_mass[b];
        c[2] = m->body_h[b][2] / m->body_mass[b];
        tni_mat_vec(s->work.body[b].R, c, cw);
        cw[0] += s->work.body[b].p[0]; cw[1] += s->work.body[b].p[1]; cw[2] += s->work.body[b].p[2];
        pe -= m->body_mass[b] * tni_dot(m->opt.gravity, cw);
    }
    if (kinetic)
        *kinetic = ke;
    if (potential)
        *potential = pe;
}

void tn_momentum(const tn_model *m, tn_state *s, double linear[3], double angular[3])
{
    int b, i;
    tn_kinematics(m, s);
    for (i = 0; i < 3; i++)
        linear[i] = angular[i] = 0.0;
    for (b = 0; b < m->nbody; b++) {
        double I[21], h[6], nw[3], fw[3], pf[3];
        tni_inertia_rigid(m->body_mass[b], m->body_h[b], m->body_I[b], I);
        tni_inertia_mul(I, s->work.body[b].vel, h);
        tni_mat_vec(s->work.body[b].R, h, nw);
        tni_mat_vec(s->work.body[b].R, h + 3, fw);
        tni_cross(s->work.body[b].p, fw, pf);
        for (i = 0; i < 3; i++) {
            linear[i] += fw[i];
            angular[i] += nw[i] + pf[i];
        }
    }
}
