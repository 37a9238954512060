/* Lanes: kinematics and ABA, term for term those of kinematics.c and dynamics.c (floating
 * root, tau = qfrc, link forces xfrc) on TNL_W states at once. */
#define TNI_LANES_IMPL
#include "lanes.h"

#if TNI_LANES

/* ---- the transforms of a revolute body, as in spatial.h (E rotates by -angle about k) ---- */

TNL_INLINE void motion_to_child(int k, tnl_v c, tnl_v s, const tnl_v r[3], const tnl_v m[6],
                                tnl_v out[6])
{
    tnl_v t[3];
    tnl_cross(r, m, t);
    t[0] = m[3] - t[0]; t[1] = m[4] - t[1]; t[2] = m[5] - t[2];
    tnl_rot_axis(k, c, -s, m, out);
    tnl_rot_axis(k, c, -s, t, out + 3);
}

TNL_INLINE void force_to_parent(int k, tnl_v c, tnl_v s, const tnl_v r[3], const tnl_v f[6],
                                tnl_v out[6])
{
    tnl_v n[3], g[3], t[3];
    tnl_rot_axis(k, c, s, f, n);
    tnl_rot_axis(k, c, s, f + 3, g);
    tnl_cross(r, g, t);
    out[0] = n[0] + t[0]; out[1] = n[1] + t[1]; out[2] = n[2] + t[2];
    out[3] = g[0]; out[4] = g[1]; out[5] = g[2];
}

TNL_INLINE void sandwich(int k, tnl_v c, tnl_v s, tnl_v M[9])
{
    int i = (k + 1) % 3, j = (k + 2) % 3;
    tnl_v ii = M[3 * i + i], ij = M[3 * i + j], ji = M[3 * j + i], jj = M[3 * j + j];
    tnl_v ik = M[3 * i + k], jk = M[3 * j + k], ki = M[3 * k + i], kj = M[3 * k + j];
    tnl_v cc = c * c, ss = s * s, cs = c * s;
    M[3 * i + i] = cc * ii - cs * (ij + ji) + ss * jj;
    M[3 * i + j] = cs * (ii - jj) + cc * ij - ss * ji;
    M[3 * j + i] = cs * (ii - jj) + cc * ji - ss * ij;
    M[3 * j + j] = ss * ii + cs * (ij + ji) + cc * jj;
    M[3 * i + k] = c * ik - s * jk;
    M[3 * j + k] = s * ik + c * jk;
    M[3 * k + i] = c * ki - s * kj;
    M[3 * k + j] = s * ki + c * kj;
}

TNL_INLINE void sandwich_sym(int k, tnl_v c, tnl_v s, tnl_v S[6])
{
    static const int pair[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
    int i = (k + 1) % 3, j = (k + 2) % 3;
    int ii = pair[i][i], jj = pair[j][j], ij = pair[i][j], ik = pair[i][k], jk = pair[j][k];
    tnl_v Sii = S[ii], Sjj = S[jj], Sij = S[ij], Sik = S[ik], Sjk = S[jk];
    tnl_v cc = c * c, ss = s * s, cs2 = 2.0 * c * s;
    S[ii] = cc * Sii - cs2 * Sij + ss * Sjj;
    S[jj] = ss * Sii + cs2 * Sij + cc * Sjj;
    S[ij] = 0.5 * cs2 * (Sii - Sjj) + (cc - ss) * Sij;
    S[ik] = c * Sik - s * Sjk;
    S[jk] = s * Sik + c * Sjk;
}

TNL_INLINE void sym_unpack(const tnl_v S[6], tnl_v M[9])
{
    M[0] = S[0]; M[1] = S[3]; M[2] = S[4];
    M[3] = S[3]; M[4] = S[1]; M[5] = S[5];
    M[6] = S[4]; M[7] = S[5]; M[8] = S[2];
}

/* the child's blocks I are turned in place (they are not needed again), then added */
TNL_INLINE void inertia_to_parent_add(int k, tnl_v c, tnl_v s, const tnl_v r[3], int shifted,
                                      tnl_v I[21], tnl_v out[21])
{
    tnl_v *A = I, *B = I + 6, *C = I + 15;
    int a, b;
    sandwich_sym(k, c, s, A);
    sandwich(k, c, s, B);
    sandwich_sym(k, c, s, C);
    if (shifted) {
        tnl_v Cf[9], rxC[9], BrX[9], Af[9];
        sym_unpack(C, Cf);
        for (b = 0; b < 3; b++) {
            tnl_v col[3] = {Cf[b], Cf[3 + b], Cf[6 + b]}, t[3];
            tnl_cross(r, col, t);
            rxC[b] = t[0]; rxC[3 + b] = t[1]; rxC[6 + b] = t[2];
        }
        for (a = 0; a < 3; a++)
            tnl_cross(B + 3 * a, r, BrX + 3 * a);
        sym_unpack(A, Af);
        for (a = 0; a < 3; a++) {
            tnl_v t[3];
            tnl_cross(rxC + 3 * a, r, t);
            for (b = 0; b < 3; b++)
                Af[3 * a + b] += -BrX[3 * a + b] - BrX[3 * b + a] - t[b];
        }
        A[0] = Af[0]; A[1] = Af[4]; A[2] = Af[8]; A[3] = Af[1]; A[4] = Af[2]; A[5] = Af[5];
        for (a = 0; a < 9; a++)
            B[a] += rxC[a];
    }
    for (a = 0; a < 6; a++) {
        out[a] += A[a];
        out[15 + a] += C[a];
    }
    for (a = 0; a < 9; a++)
        out[6 + a] += B[a];
}

/* each axis its own copy, so that the index arithmetic folds (spatial.h's dispatch) */
#define AXIS_DISPATCH(k, f, ...)                                                                \
    do {                                                                                        \
        if ((k) == 0) f(0, __VA_ARGS__);                                                        \
        else if ((k) == 1) f(1, __VA_ARGS__);                                                   \
        else f(2, __VA_ARGS__);                                                                 \
    } while (0)

/* I m for lane inertia blocks I (tni_inertia_mul) */
TNL_INLINE void inertia_mul(const tnl_v I[21], const tnl_v m[6], tnl_v out[6])
{
    const tnl_v *A = I, *B = I + 6, *C = I + 15;
    tnl_v a[3], b[3], c[3], d[3];
    a[0] = A[0] * m[0] + A[3] * m[1] + A[4] * m[2];
    a[1] = A[3] * m[0] + A[1] * m[1] + A[5] * m[2];
    a[2] = A[4] * m[0] + A[5] * m[1] + A[2] * m[2];
    tnl_mat_vec(B, m + 3, b);
    tnl_mat_t_vec(B, m, c);
    d[0] = C[0] * m[3] + C[3] * m[4] + C[4] * m[5];
    d[1] = C[3] * m[3] + C[1] * m[4] + C[5] * m[5];
    d[2] = C[4] * m[3] + C[5] * m[4] + C[2] * m[5];
    out[0] = a[0] + b[0]; out[1] = a[1] + b[1]; out[2] = a[2] + b[2];
    out[3] = c[0] + d[0]; out[4] = c[1] + d[1]; out[5] = c[2] + d[2];
}

TNL_INLINE void force_cross(const tnl_v m[6], const tnl_v f[6], tnl_v out[6])
{
    tnl_v a[3], b[3], c[3];
    tnl_cross(m, f, a);
    tnl_cross(m + 3, f + 3, b);
    tnl_cross(m, f + 3, c);
    out[0] = a[0] + b[0]; out[1] = a[1] + b[1]; out[2] = a[2] + b[2];
    out[3] = c[0]; out[4] = c[1]; out[5] = c[2];
}

/* ---- kinematics (tni_kinematics_bodies, floating root) ---- */

TNL_INLINE void body_kinematics(int k, const tn_model *m, tnl_state *s, int b)
{
    int p = m->body_parent[b], i = (k + 1) % 3, j = (k + 2) % 3, a;
    tnl_v th = m->body_sign[b] * s->q[7 + b - 1], qd = m->body_sign[b] * s->v[6 + b - 1];
    tnl_v c, sn, *vel = s->vel[b], *cc = s->c[b], *R = s->R[b];
    const tnl_v *Rp = s->R[p];
    tnl_sincos(th, &sn, &c);
    s->cs[b][0] = c;
    s->cs[b][1] = sn;
    for (a = 0; a < 3; a++) {
        R[3 * a + k] = Rp[3 * a + k];
        R[3 * a + i] = c * Rp[3 * a + i] + sn * Rp[3 * a + j];
        R[3 * a + j] = -sn * Rp[3 * a + i] + c * Rp[3 * a + j];
    }
    if (m->body_shifted[b]) {
        tnl_v r[3], rw[3];
        tnl_all3(m->body_offset[b], r);
        tnl_mat_vec(Rp, r, rw);
        s->p[b][0] = s->p[p][0] + rw[0];
        s->p[b][1] = s->p[p][1] + rw[1];
        s->p[b][2] = s->p[p][2] + rw[2];
        motion_to_child(k, c, sn, r, s->vel[p], vel);
    } else {
        tnl_copy(s->p[b], s->p[p], 3);
        tnl_rot_axis(k, c, -sn, s->vel[p], vel);
        tnl_rot_axis(k, c, -sn, s->vel[p] + 3, vel + 3);
    }
    vel[k] += qd;
    cc[k] = cc[3 + k] = tnl_all(0.0);
    cc[i] = vel[j] * qd;
    cc[j] = -vel[i] * qd;
    cc[3 + i] = vel[3 + j] * qd;
    cc[3 + j] = -vel[3 + i] * qd;
}

void tnl_kinematics(const tn_model *m, tnl_state *s)
{
    const tnl_v *q = s->q, *v = s->v;
    int b;
    tnl_quat_to_mat(q + 3, s->R[0]);
    s->p[0][0] = q[0]; s->p[0][1] = q[1]; s->p[0][2] = q[2];
    s->vel[0][0] = v[3]; s->vel[0][1] = v[4]; s->vel[0][2] = v[5];
    s->vel[0][3] = v[0]; s->vel[0][4] = v[1]; s->vel[0][5] = v[2];
    tnl_zero(s->c[0], 6);
    for (b = 1; b < m->nbody; b++)
        AXIS_DISPATCH(m->body_axis[b], body_kinematics, m, s, b);
}

/* ---- ABA (tni_aba_prepared with tau = qfrc and link forces xfrc) ---- */

/* solve_root of dynamics.c: the 6x6 system by Cholesky */
static void solve_root(const tnl_v I[21], const tnl_v b[6], tnl_v x[6])
{
    tnl_v M[36], L[36], y[6], Au[9], Cu[9];
    const tnl_v *B = I + 6;
    int i, j, k;
    sym_unpack(I, Au);
    sym_unpack(I + 15, Cu);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            M[6 * i + j] = Au[3 * i + j];
            M[6 * i + 3 + j] = B[3 * i + j];
            M[6 * (3 + i) + j] = B[3 * j + i];
            M[6 * (3 + i) + 3 + j] = Cu[3 * i + j];
        }
    for (i = 0; i < 6; i++)
        for (j = 0; j <= i; j++) {
            tnl_v sum = M[6 * i + j];
            for (k = 0; k < j; k++)
                sum -= L[6 * i + k] * L[6 * j + k];
            L[6 * i + j] = i == j ? tnl_sqrt(sum) : sum / L[6 * j + j];
        }
    for (i = 0; i < 6; i++) {
        tnl_v sum = b[i];
        for (k = 0; k < i; k++)
            sum -= L[6 * i + k] * y[k];
        y[i] = sum / L[6 * i + i];
    }
    for (i = 5; i >= 0; i--) {
        tnl_v sum = y[i];
        for (k = i + 1; k < 6; k++)
            sum -= L[6 * k + i] * x[k];
        x[i] = sum / L[6 * i + i];
    }
}

/* link forces (world force, torque about the link origin) in body coordinates; a link whose
 * six numbers are all zero gets +0, as the scalar path's skip leaves it */
static void external_forces(const tn_model *m, tnl_state *s)
{
    int l, i;
    tnl_zero(s->fext[0], 6 * m->nbody);
    for (l = 0; l < m->nlink; l++) {
        const tnl_v *f = s->xfrc[l];
        int b = m->link_body[l];
        tnl_v t[6];
        tnl_m zero = (tnl_m)(f[0] == 0.0) & (tnl_m)(f[1] == 0.0) & (tnl_m)(f[2] == 0.0) &
                     (tnl_m)(f[3] == 0.0) & (tnl_m)(f[4] == 0.0) & (tnl_m)(f[5] == 0.0);
        if (!tnl_any(~zero))
            continue;
        tnl_mat_t_vec(s->R[b], f + 3, t);
        tnl_mat_t_vec(s->R[b], f, t + 3);
        for (i = 0; i < 6; i++)
            s->fext[b][i] = tnl_sel(zero, tnl_all(0.0), t[i]);
    }
}

TNL_INLINE void articulate(int k, const tn_model *m, tnl_state *s, int b)
{
    static const int col[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
    int p = m->body_parent[b], i;
    tnl_v *IA = s->IA[b], *pA = s->pA[b], *U = s->U[b];
    tnl_v *A = IA, *B = IA + 6, *C = IA + 15;
    tnl_v pa[6], Ic[6], w[6], D, u, inv, fp[6], r[3];
    U[0] = A[col[k][0]]; U[1] = A[col[k][1]]; U[2] = A[col[k][2]];
    U[3] = B[3 * k]; U[4] = B[3 * k + 1]; U[5] = B[3 * k + 2];
    D = U[k];
    u = m->body_sign[b] * s->qfrc[6 + b - 1] - pA[k];
    s->D[b] = D;
    s->u[b] = u;
    inv = 1.0 / D;
    for (i = 0; i < 6; i++)
        w[i] = U[i] * inv;
    A[0] -= U[0] * w[0]; A[1] -= U[1] * w[1]; A[2] -= U[2] * w[2];
    A[3] -= U[0] * w[1]; A[4] -= U[0] * w[2]; A[5] -= U[1] * w[2];
    C[0] -= U[3] * w[3]; C[1] -= U[4] * w[4]; C[2] -= U[5] * w[5];
    C[3] -= U[3] * w[4]; C[4] -= U[3] * w[5]; C[5] -= U[4] * w[5];
    B[0] -= U[0] * w[3]; B[1] -= U[0] * w[4]; B[2] -= U[0] * w[5];
    B[3] -= U[1] * w[3]; B[4] -= U[1] * w[4]; B[5] -= U[1] * w[5];
    B[6] -= U[2] * w[3]; B[7] -= U[2] * w[4]; B[8] -= U[2] * w[5];
    inertia_mul(IA, s->c[b], Ic);
    for (i = 0; i < 6; i++)
        pa[i] = pA[i] + Ic[i] + w[i] * u;
    tnl_all3(m->body_offset[b], r);
    inertia_to_parent_add(k, s->cs[b][0], s->cs[b][1], r, m->body_shifted[b], IA, s->IA[p]);
    force_to_parent(k, s->cs[b][0], s->cs[b][1], r, pa, fp);
    for (i = 0; i < 6; i++)
        s->pA[p][i] += fp[i];
}

TNL_INLINE void accelerate(int k, const tn_model *m, tnl_state *s, int b)
{
    int p = m->body_parent[b], i;
    tnl_v *a = s->acc[b], qdd, r[3];
    const tnl_v *U = s->U[b];
    tnl_all3(m->body_offset[b], r);
    motion_to_child(k, s->cs[b][0], s->cs[b][1], r, s->acc[p], a);
    for (i = 0; i < 6; i++)
        a[i] += s->c[b][i];
    qdd = (s->u[b] - (U[0] * a[0] + U[1] * a[1] + U[2] * a[2] + U[3] * a[3] + U[4] * a[4] +
                      U[5] * a[5])) / s->D[b];
    a[k] += qdd;
    s->qacc[6 + b - 1] = m->body_sign[b] * qdd;
}

void tnl_aba(const tn_model *m, tnl_state *s)
{
    tnl_v a0[6], rhs[6], g[3];
    int b, i;
    external_forces(m, s);
    for (b = 0; b < m->nbody; b++) {
        tnl_v *IA = s->IA[b], *pA = s->pA[b];
        if (m->body_mass[b] > 0.0) {
            tnl_v Iv[6], vf[6];
            for (i = 0; i < 21; i++)
                IA[i] = tnl_all(m->body_inertia[b][i]);
            inertia_mul(IA, s->vel[b], Iv);
            force_cross(s->vel[b], Iv, vf);
            for (i = 0; i < 6; i++)
                pA[i] = vf[i] - s->fext[b][i];
        } else {
            tnl_zero(IA, 21);
            for (i = 0; i < 6; i++)
                pA[i] = -s->fext[b][i];
        }
    }
    for (b = m->nbody - 1; b >= 1; b--)
        AXIS_DISPATCH(m->body_axis[b], articulate, m, s, b);
    /* the free root: IA a = -pA + tau (tau's root part as a spatial force) */
    for (i = 0; i < 6; i++)
        rhs[i] = -s->pA[0][i];
    rhs[0] += s->qfrc[3]; rhs[1] += s->qfrc[4]; rhs[2] += s->qfrc[5];
    rhs[3] += s->qfrc[0]; rhs[4] += s->qfrc[1]; rhs[5] += s->qfrc[2];
    solve_root(s->IA[0], rhs, a0);
    tnl_copy(s->acc[0], a0, 6);
    for (b = 1; b < m->nbody; b++)
        AXIS_DISPATCH(m->body_axis[b], accelerate, m, s, b);
    /* gravity as the root's acceleration, in root axes */
    tnl_all3(m->opt.gravity, g);
    tnl_mat_t_vec(s->R[0], g, g);
    a0[0] += 0.0; a0[1] += 0.0; a0[2] += 0.0;
    a0[3] += g[0]; a0[4] += g[1]; a0[5] += g[2];
    s->qacc[0] = a0[3]; s->qacc[1] = a0[4]; s->qacc[2] = a0[5];
    s->qacc[3] = a0[0]; s->qacc[4] = a0[1]; s->qacc[5] = a0[2];
}

#endif
