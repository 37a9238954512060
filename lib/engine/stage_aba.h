/* Stage: forward dynamics by the articulated-body algorithm (Featherstone, "Rigid Body
 * Dynamics Algorithms" 2008, table 7.1), written once for every width (width.h) on the
 * kinematics of stage_kinematics.h. TW_STATE as there. Root generalized coordinates are
 * [linear; angular], spatial vectors [angular; linear]. */
#ifndef TENTOU_STAGE_ABA_H
#define TENTOU_STAGE_ABA_H

#include "tentou/model.h"
#include "stage_kinematics.h"

/* Link forces (world force, world torque about the link origin) in body coordinates, into
 * work.fext of the bodies that have one (forced[b] set); a link whose six numbers are all zero
 * -- most links, most of the time -- is skipped, and its body's fext, not written, counts as
 * +0 (x - (+0) is x to the bit, so the users skip the subtraction). */
TW_INLINE void tw_external_forces(const tn_model *m, TW_STATE *s, const tw (*xfrc)[6],
                                  unsigned char forced[TN_MAX_BODIES])
{
    int l, i, b;
    memset(forced, 0, (size_t)m->nbody);
    if (!xfrc)
        return;
    for (l = 0; l < m->nlink; l++) {
        const tw *f = xfrc[l];
        tw t[6], zero = tw_all(0.0);
        tw_mask none = TW_EQ(f[0], zero) & TW_EQ(f[1], zero) & TW_EQ(f[2], zero) &
                       TW_EQ(f[3], zero) & TW_EQ(f[4], zero) & TW_EQ(f[5], zero);
        if (!tw_any(tw_not(none)))
            continue;
        b = m->link_body[l];
        forced[b] = 1;
        tw_mat_t_vec(s->work.body[b].R, f + 3, t);
        tw_mat_t_vec(s->work.body[b].R, f, t + 3);
        for (i = 0; i < 6; i++)
            s->work.body[b].fext[i] = tw_sel(none, zero, t[i]);
    }
}

/* Solves the 6x6 SPD system I x = b (I as inertia blocks) by Cholesky. */
TW_INLINE void tw_solve_root(const tw I[21], const tw b[6], tw x[6])
{
    tw M[36], L[36], y[6];
    int i, j, k;
    tw_inertia_full(I, M);
    for (i = 0; i < 6; i++)
        for (j = 0; j <= i; j++) {
            tw sum = M[6 * i + j];
            for (k = 0; k < j; k++)
                sum -= L[6 * i + k] * L[6 * j + k];
            L[6 * i + j] = i == j ? tw_sqrt(sum) : sum / L[6 * j + j];
        }
    for (i = 0; i < 6; i++) {
        tw sum = b[i];
        for (k = 0; k < i; k++)
            sum -= L[6 * i + k] * y[k];
        y[i] = sum / L[6 * i + i];
    }
    for (i = 5; i >= 0; i--) {
        tw sum = y[i];
        for (k = i + 1; k < 6; k++)
            sum -= L[6 * k + i] * x[k];
        x[i] = sum / L[6 * i + i];
    }
}

/* x . m without term k (k < 3; a constant where it is used) */
TW_INLINE tw tw_dot3_but(int k, tw x0, tw x1, tw x2, const tw m[3])
{
    if (k == 0)
        return x1 * m[1] + x2 * m[2];
    if (k == 1)
        return x0 * m[0] + x2 * m[2];
    return x0 * m[0] + x1 * m[1];
}

/* out = I c for a body's velocity-product acceleration c about coordinate axis k, whose
 * entries k and 3 + k are +0 by construction (tw_body_kinematics, turning or sliding): the
 * products with them left out, the others summed in tw_inertia_mul's order (the same bits
 * but for the sign of a zero sum, as stage_spatial.h's transforms at r = 0) */
TW_INLINE void tw_inertia_mul_c(int k, const tw I[21], const tw c[6], tw out[6])
{
    static const int sym[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}}; /* packed (a, b) */
    const tw *A = I, *B = I + 6, *C = I + 15;
    int a;
    if (k == TW_TILTED) {
        tw_inertia_mul(I, c, out);
        return;
    }
    for (a = 0; a < 3; a++) {
        out[a] = tw_dot3_but(k, A[sym[a][0]], A[sym[a][1]], A[sym[a][2]], c) +
                 tw_dot3_but(k, B[3 * a], B[3 * a + 1], B[3 * a + 2], c + 3);
        out[3 + a] = tw_dot3_but(k, B[a], B[3 + a], B[6 + a], c) +
                     tw_dot3_but(k, C[sym[a][0]], C[sym[a][1]], C[sym[a][2]], c + 3);
    }
}

/* body b's rigid inertia as inertia blocks: none for a massless body inside a joint */
TW_INLINE const double *tw_rigid_inertia(const tn_model *m, int b)
{
    static const double none[21];
    return m->body_mass[b] > 0.0 ? m->body_inertia[b] : none;
}

/* pass 2 for body b about axis k: its articulated inertia and bias force into its parent's */
TW_INLINE void tw_articulate(int k, const tn_model *m, TW_STATE *s, int b, tw tau,
                             unsigned char started[TN_MAX_BODIES])
{
    static const int col[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}}; /* packed (a, b) */
    int p = m->body_parent[b], i;
    tw *IA = s->work.body[b].IA, *pA = s->work.body[b].pA, *U = s->work.body[b].U;
    tw *A = IA, *B = IA + 6, *C = IA + 15;
    const tw *r = s->work.body[b].r;
    tw pa[6], Ic[6], w[6], fp[6], D, u, inv;
    const double *dir = m->body_dir[b];
    int sd = tw_subspace(m, b);
    if (!started[b]) /* no child: the body's own rigid inertia */
        tw_all_n(tw_rigid_inertia(m, b), IA, 21);
    if (k == TW_TILTED) { /* U = IA S, the whole product */
        tw S[6];
        tw_subspace_vec(m, b, S);
        tw_inertia_mul(IA, S, U);
        D = tw_subspace_dot(m, b, U);
        u = m->body_sign[b] * tau - tw_subspace_dot(m, b, pA);
    } else if (sd == k) { /* U = IA S, S = e_k angular: A's column k over B's row k */
        U[0] = A[col[k][0]]; U[1] = A[col[k][1]]; U[2] = A[col[k][2]];
        U[3] = B[3 * k]; U[4] = B[3 * k + 1]; U[5] = B[3 * k + 2];
    } else { /* S = e_k linear: B's column k over C's column k */
        U[0] = B[k]; U[1] = B[3 + k]; U[2] = B[6 + k];
        U[3] = C[col[k][0]]; U[4] = C[col[k][1]]; U[5] = C[col[k][2]];
    }
    if (k != TW_TILTED) {
        D = U[sd];
        u = m->body_sign[b] * tau - pA[sd];
    }
    s->work.body[b].D = D;
    s->work.body[b].u = u;
    inv = 1.0 / D;
    for (i = 0; i < 6; i++)
        w[i] = U[i] * inv;
    /* Ia = IA - U U^T / D, in place */
    A[0] -= U[0] * w[0]; A[1] -= U[1] * w[1]; A[2] -= U[2] * w[2];
    A[3] -= U[0] * w[1]; A[4] -= U[0] * w[2]; A[5] -= U[1] * w[2];
    C[0] -= U[3] * w[3]; C[1] -= U[4] * w[4]; C[2] -= U[5] * w[5];
    C[3] -= U[3] * w[4]; C[4] -= U[3] * w[5]; C[5] -= U[4] * w[5];
    B[0] -= U[0] * w[3]; B[1] -= U[0] * w[4]; B[2] -= U[0] * w[5];
    B[3] -= U[1] * w[3]; B[4] -= U[1] * w[4]; B[5] -= U[1] * w[5];
    B[6] -= U[2] * w[3]; B[7] -= U[2] * w[4]; B[8] -= U[2] * w[5];
    /* pa = pA + Ia c + U u / D */
    tw_inertia_mul_c(k, IA, s->work.body[b].c, Ic);
    for (i = 0; i < 6; i++)
        pa[i] = pA[i] + Ic[i] + w[i] * u;
    tw_inertia_to_parent_add(k, m->body_shifted[b], dir, s->work.body[b].cs[0],
                             s->work.body[b].cs[1], r, IA,
                             started[p] ? NULL : tw_rigid_inertia(m, p), s->work.body[p].IA);
    started[p] = 1;
    tw_force_to_parent(k, m->body_shifted[b], dir, s->work.body[b].cs[0], s->work.body[b].cs[1],
                       r, pa, fp);
    for (i = 0; i < 6; i++)
        s->work.body[p].pA[i] += fp[i];
}

/* pass 3 for body b about axis k: its acceleration and its DOF's qdd */
TW_INLINE void tw_accelerate(int k, const tn_model *m, TW_STATE *s, int b, tw *qacc)
{
    int p = m->body_parent[b], i;
    tw *a = s->work.body[b].acc, qdd;
    const tw *U = s->work.body[b].U, *r = s->work.body[b].r;
    tw_motion_to_child(k, m->body_shifted[b], m->body_dir[b], s->work.body[b].cs[0],
                       s->work.body[b].cs[1], r, s->work.body[p].acc, a);
    for (i = 0; i < 6; i++)
        if (k == TW_TILTED || i % 3 != k) /* c's entries k and 3 + k are 0: tw_inertia_mul_c */
            a[i] += s->work.body[b].c[i];
    qdd = (s->work.body[b].u - (U[0] * a[0] + U[1] * a[1] + U[2] * a[2] + U[3] * a[3] +
                           U[4] * a[4] + U[5] * a[5])) / s->work.body[b].D;
    tw_subspace_add(m, b, a, qdd);
    *qacc = m->body_sign[b] * qdd;
}

/* qacc from the generalized forces tau (nv, may be NULL) and link forces xfrc (may be NULL),
 * on the kinematics already computed for the same q, v. Gravity is the root frame's
 * acceleration: a uniform field moves every body alike, so the passes run gravity-free and
 * the root's acceleration is shifted by g (in root axes). */
static inline void tw_aba(const tn_model *m, TW_STATE *s, const tw *tau, const tw (*xfrc)[6],
                          tw *qacc)
{
    int rv = m->floating ? 6 : 0, b, i;
    tw a0[6];
    unsigned char forced[TN_MAX_BODIES]; /* the bodies with an external force */
    unsigned char started[TN_MAX_BODIES]; /* the bodies whose IA holds a child's term */

    tw_external_forces(m, s, xfrc, forced);
    /* pass 1: bias forces pA = v x* I v - f_ext (massless bodies inside a joint start
     * empty); the articulated inertias start in pass 2, each from its first child's term */
    memset(started, 0, (size_t)m->nbody);
    for (b = 0; b < m->nbody; b++) {
        tw *pA = s->work.body[b].pA;
        const tw *fext = s->work.body[b].fext;
        if (m->body_mass[b] > 0.0) {
            tw Iv[6];
            TW_INERTIA_DISPATCH(m->body_inertia_mark[b], tw_rigid_mul, m->body_inertia[b],
                                s->work.body[b].vel, Iv);
            tw_force_cross(s->work.body[b].vel, Iv, pA);
            if (forced[b])
                for (i = 0; i < 6; i++)
                    pA[i] = pA[i] - fext[i];
        } else {
            for (i = 0; i < 6; i++)
                pA[i] = forced[b] ? -fext[i] : tw_all(-0.0);
        }
    }
    /* pass 2: articulated inertias, leaves to root */
    for (b = m->nbody - 1; b >= 1; b--)
        TW_AXIS_DISPATCH(m->body_axis[b], tw_articulate, m, s, b,
                         tau ? tau[rv + b - 1] : tw_all(0.0), started);
    if (!started[0])
        tw_all_n(tw_rigid_inertia(m, 0), s->work.body[0].IA, 21);
    /* the root: free (solve IA a = -pA + tau's root part as a spatial force) or fixed
     * (accelerating against gravity) */
    if (m->floating) {
        tw rhs[6];
        for (i = 0; i < 6; i++)
            rhs[i] = -s->work.body[0].pA[i];
        if (tau) {
            rhs[0] += tau[3]; rhs[1] += tau[4]; rhs[2] += tau[5];
            rhs[3] += tau[0]; rhs[4] += tau[1]; rhs[5] += tau[2];
        }
        tw_solve_root(s->work.body[0].IA, rhs, a0);
    } else {
        a0[0] = a0[1] = a0[2] = tw_all(0.0);
        a0[3] = tw_all(-m->opt.gravity[0]);
        a0[4] = tw_all(-m->opt.gravity[1]);
        a0[5] = tw_all(-m->opt.gravity[2]);
    }
    for (i = 0; i < 6; i++)
        s->work.body[0].acc[i] = a0[i];
    /* pass 3: accelerations, root to leaves */
    for (b = 1; b < m->nbody; b++)
        TW_AXIS_DISPATCH(m->body_axis[b], tw_accelerate, m, s, b, &qacc[rv + b - 1]);
    if (m->floating) {
        /* the root's acceleration plus gravity [0; R0^T g], reordered to [linear; angular] */
        tw g[6];
        g[0] = g[1] = g[2] = tw_all(0.0);
        tw_all3(m->opt.gravity, g + 3);
        tw_mat_t_vec(s->work.body[0].R, g + 3, g + 3);
        for (i = 0; i < 6; i++)
            a0[i] += g[i];
        qacc[0] = a0[3]; qacc[1] = a0[4]; qacc[2] = a0[5];
        qacc[3] = a0[0]; qacc[4] = a0[1]; qacc[5] = a0[2];
    }
}

#endif
