/* Articulated dynamics: ABA (forward), RNEA (inverse), CRBA (mass matrix), energy, momentum.
 * Names follow Featherstone, "Rigid Body Dynamics Algorithms" (2008): tables 5.1, 6.2, 7.1, 9.6. */
#include "tentou/dynamics.h"
#include "internal.h"
#include "spatial.h"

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
    tni_mat_t_vec(s->work.R[0], m->opt.gravity, g6 + 3);
}

/* external link forces (world force, world torque about the link origin) in body coordinates */
static void external_forces(const tn_model *m, tn_state *s, const double (*xfrc)[6])
{
    int l;
    memset(s->work.fext, 0, sizeof(s->work.fext[0]) * (size_t)m->nbody);
    if (!xfrc)
        return;
    for (l = 0; l < m->nlink; l++) {
        const double *f = xfrc[l];
        int b = m->link_body[l];
        if (f[0] == 0.0 && f[1] == 0.0 && f[2] == 0.0 && f[3] == 0.0 && f[4] == 0.0 && f[5] == 0.0)
            continue; /* most links carry nothing most of the time */
        tni_mat_t_vec(s->work.R[b], f + 3, s->work.fext[b]);
        tni_mat_t_vec(s->work.R[b], f, s->work.fext[b] + 3);
    }
}

/* Solves the 6x6 SPD system A x = b (A packed as inertia blocks) by Cholesky. */
static void solve_root(const double I[21], const double b[6], double x[6])
{
    double M[36], L[36], y[6];
    int i, j, k;
    tni_inertia_full(I, M);
    for (i = 0; i < 6; i++)
        for (j = 0; j <= i; j++) {
            double sum = M[6 * i + j];
            for (k = 0; k < j; k++)
                sum -= L[6 * i + k] * L[6 * j + k];
            L[6 * i + j] = i == j ? sqrt(sum) : sum / L[6 * j + j];
        }
    for (i = 0; i < 6; i++) {
        double sum = b[i];
        for (k = 0; k < i; k++)
            sum -= L[6 * i + k] * y[k];
        y[i] = sum / L[6 * i + i];
    }
    for (i = 5; i >= 0; i--) {
        double sum = y[i];
        for (k = i + 1; k < 6; k++)
            sum -= L[6 * k + i] * x[k];
        x[i] = sum / L[6 * i + i];
    }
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
    int rv = m->floating ? 6 : 0, b;
    double a0[6];

    external_forces(m, s, xfrc);

    /* pass 1: rigid inertias and bias forces pA = v x* I v - f_ext (massless bodies inside a
     * joint start empty) */
    for (b = 0; b < m->nbody; b++) {
        double *IA = s->work.IA[b], *pA = s->work.pA[b];
        int i;
        if (m->body_mass[b] > 0.0) {
            double Iv[6], vf[6];
            memcpy(IA, m->body_inertia[b], sizeof(double) * 21);
            tni_inertia_mul(IA, s->work.vel[b], Iv);
            tni_force_cross(s->work.vel[b], Iv, vf);
            for (i = 0; i < 6; i++)
                pA[i] = vf[i] - s->work.fext[b][i];
        } else {
            memset(IA, 0, sizeof(double) * 21);
            for (i = 0; i < 6; i++)
                pA[i] = -s->work.fext[b][i];
        }
    }

    /* pass 2: articulated inertias, leaves to root */
    for (b = m->nbody - 1; b >= 1; b--) {
        static const int col[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}}; /* packed (a, b) */
        int k = m->body_axis[b], p = m->body_parent[b], i;
        double *IA = s->work.IA[b], *pA = s->work.pA[b], *U = s->work.U[b];
        double *A = TNI_A(IA), *B = TNI_B(IA), *C = TNI_C(IA);
        double pa[6], Ic[6], w[6], D, u, inv;
        /* U = IA S with S = e_k on the angular side: A's column k over B's row k */
        U[0] = A[col[k][0]]; U[1] = A[col[k][1]]; U[2] = A[col[k][2]];
        U[3] = B[3 * k]; U[4] = B[3 * k + 1]; U[5] = B[3 * k + 2];
        D = U[k];
        u = m->body_sign[b] * (tau ? tau[rv + b - 1] : 0.0) - pA[k];
        s->work.D[b] = D;
        s->work.u[b] = u;
        inv = 1.0 / D;
        for (i = 0; i < 6; i++)
            w[i] = U[i] * inv;
        /* Ia = IA - U U^T / D, in place: IA is not needed again */
        A[0] -= U[0] * w[0]; A[1] -= U[1] * w[1]; A[2] -= U[2] * w[2];
        A[3] -= U[0] * w[1]; A[4] -= U[0] * w[2]; A[5] -= U[1] * w[2];
        C[0] -= U[3] * w[3]; C[1] -= U[4] * w[4]; C[2] -= U[5] * w[5];
        C[3] -= U[3] * w[4]; C[4] -= U[3] * w[5]; C[5] -= U[4] * w[5];
        B[0] -= U[0] * w[3]; B[1] -= U[0] * w[4]; B[2] -= U[0] * w[5];
        B[3] -= U[1] * w[3]; B[4] -= U[1] * w[4]; B[5] -= U[1] * w[5];
        B[6] -= U[2] * w[3]; B[7] -= U[2] * w[4]; B[8] -= U[2] * w[5];
        /* pa = pA + Ia c + U u / D */
        tni_inertia_mul(IA, s->work.c[b], Ic);
        for (i = 0; i < 6; i++)
            pa[i] = pA[i] + Ic[i] + w[i] * u;
        tni_inertia_to_parent_add_axis(k, s->work.cs[b][0], s->work.cs[b][1], s->work.r[b],
                                       m->body_shifted[b], IA, s->work.IA[p]);
        {
            double fp[6];
            tni_force_to_parent_axis(k, s->work.cs[b][0], s->work.cs[b][1], s->work.r[b], pa, fp);
            for (i = 0; i < 6; i++)
                s->work.pA[p][i] += fp[i];
        }
    }

    /* the root: free (solve IA a = -pA) or fixed (accelerating against gravity) */
    if (m->floating) {
        double rhs[6];
        int i;
        for (i = 0; i < 6; i++)
            rhs[i] = -s->work.pA[0][i];
        if (tau) {
            double t6[6];
            root_to_spatial(tau, t6);
            for (i = 0; i < 6; i++)
                rhs[i] += t6[i];
        }
        solve_root(s->work.IA[0], rhs, a0);
    } else {
        a0[0] = a0[1] = a0[2] = 0.0;
        a0[3] = -m->opt.gravity[0]; a0[4] = -m->opt.gravity[1]; a0[5] = -m->opt.gravity[2];
    }
    memcpy(s->work.acc[0], a0, sizeof a0);

    /* pass 3: accelerations, root to leaves */
    for (b = 1; b < m->nbody; b++) {
        int k = m->body_axis[b], p = m->body_parent[b], i;
        double *a = s->work.acc[b], qdd;
        tni_motion_to_child_axis(k, s->work.cs[b][0], s->work.cs[b][1], s->work.r[b], s->work.acc[p], a);
        for (i = 0; i < 6; i++)
            a[i] += s->work.c[b][i];
        qdd = (s->work.u[b] - (s->work.U[b][0] * a[0] + s->work.U[b][1] * a[1] +
                               s->work.U[b][2] * a[2] + s->work.U[b][3] * a[3] +
                               s->work.U[b][4] * a[4] + s->work.U[b][5] * a[5])) / s->work.D[b];
        a[k] += qdd;
        qacc[rv + b - 1] = m->body_sign[b] * qdd;
    }
    if (m->floating) {
        double g6[6];
        int i;
        gravity_in_root(m, s, g6);
        for (i = 0; i < 6; i++)
            a0[i] += g6[i];
        root_from_spatial(a0, qacc);
    }
}

void tn_rnea(const tn_model *m, tn_state *s, const double *qacc, const double (*xfrc)[6],
             double *tau)
{
    int rv = m->floating ? 6 : 0, b, i;
    tn_kinematics(m, s);
    external_forces(m, s, xfrc);

    /* forward: accelerations and body forces f = I a + v x* I v - f_ext */
    if (m->floating) {
        double g6[6];
        root_to_spatial(qacc, s->work.acc[0]);
        gravity_in_root(m, s, g6);
        for (i = 0; i < 6; i++)
            s->work.acc[0][i] -= g6[i];
    } else {
        s->work.acc[0][0] = s->work.acc[0][1] = s->work.acc[0][2] = 0.0;
        for (i = 0; i < 3; i++)
            s->work.acc[0][3 + i] = -m->opt.gravity[i];
    }
    for (b = 0; b < m->nbody; b++) {
        double I[21], Ia[6], Iv[6], vf[6], *a = s->work.acc[b];
        if (b > 0) {
            tni_motion_to_child_axis(m->body_axis[b], s->work.cs[b][0], s->work.cs[b][1], s->work.r[b],
                                     s->work.acc[m->body_parent[b]], a);
            for (i = 0; i < 6; i++)
                a[i] += s->work.c[b][i];
            a[m->body_axis[b]] += m->body_sign[b] * qacc[rv + b - 1];
        }
        tni_inertia_rigid(m->body_mass[b], m->body_h[b], m->body_I[b], I);
        tni_inertia_mul(I, a, Ia);
        tni_inertia_mul(I, s->work.vel[b], Iv);
        tni_force_cross(s->work.vel[b], Iv, vf);
        for (i = 0; i < 6; i++)
            s->work.f[b][i] = Ia[i] + vf[i] - s->work.fext[b][i];
    }
    /* backward: joint forces, leaves to root */
    for (b = m->nbody - 1; b >= 1; b--) {
        double fp[6];
        int p = m->body_parent[b];
        tau[rv + b - 1] = m->body_sign[b] * s->work.f[b][m->body_axis[b]];
        tni_force_to_parent_axis(m->body_axis[b], s->work.cs[b][0], s->work.cs[b][1], s->work.r[b],
                                 s->work.f[b], fp);
        for (i = 0; i < 6; i++)
            s->work.f[p][i] += fp[i];
    }
    if (m->floating)
        root_from_spatial(s->work.f[0], tau);
}

void tn_crba(const tn_model *m, tn_state *s, double *M)
{
    int nv = m->nv, rv = m->floating ? 6 : 0, b, i, j;
    double (*Ic)[21] = s->work.IA; /* composite inertias reuse the articulated scratch */
    tn_kinematics(m, s);
    for (b = 0; b < m->nbody; b++)
        tni_inertia_rigid(m->body_mass[b], m->body_h[b], m->body_I[b], Ic[b]);
    for (b = m->nbody - 1; b >= 1; b--)
        tni_inertia_to_parent_add_axis(m->body_axis[b], s->work.cs[b][0], s->work.cs[b][1],
                                       s->work.r[b], m->body_shifted[b], Ic[b],
                                       Ic[m->body_parent[b]]);
    memset(M, 0, sizeof(double) * (size_t)nv * (size_t)nv);

    for (b = 1; b < m->nbody; b++) {
        double F[6], e[6] = {0, 0, 0, 0, 0, 0};
        int col = rv + b - 1, k = b;
        e[m->body_axis[b]] = m->body_sign[b];
        tni_inertia_mul(Ic[b], e, F);
        M[col * nv + col] = m->body_sign[b] * F[m->body_axis[b]];
        while (m->body_parent[k] >= 0) {
            double Fp[6];
            tni_force_to_parent_axis(m->body_axis[k], s->work.cs[k][0], s->work.cs[k][1], s->work.r[k],
                                     F, Fp);
            memcpy(F, Fp, sizeof F);
            k = m->body_parent[k];
            if (k > 0) {
                int row = rv + k - 1;
                M[row * nv + col] = M[col * nv + row] = m->body_sign[k] * F[m->body_axis[k]];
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
        tni_inertia_full(Ic[0], full);
        for (i = 0; i < 6; i++)
            for (j = 0; j < 6; j++)
                M[i * nv + j] = full[6 * perm[i] + perm[j]];
    }
}

void tn_energy(const tn_model *m, tn_state *s, double *kinetic, double *potential)
{
    double ke = 0.0, pe = 0.0;
    int b;
    tn_kinematics(m, s);
    for (b = 0; b < m->nbody; b++) {
        double I[21], Iv[6], c[3], cw[3];
        const double *v = s->work.vel[b];
        if (m->body_mass[b] <= 0.0)
            continue;
        tni_inertia_rigid(m->body_mass[b], m->body_h[b], m->body_I[b], I);
        tni_inertia_mul(I, v, Iv);
        ke += 0.5 * (v[0] * Iv[0] + v[1] * Iv[1] + v[2] * Iv[2] + v[3] * Iv[3] + v[4] * Iv[4] +
                     v[5] * Iv[5]);
        c[0] = m->body_h[b][0] / m->body_mass[b];
        c[1] = m->body_h[b][1] / m->body_mass[b];
        c[2] = m->body_h[b][2] / m->body_mass[b];
        tni_mat_vec(s->work.R[b], c, cw);
        cw[0] += s->work.p[b][0]; cw[1] += s->work.p[b][1]; cw[2] += s->work.p[b][2];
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
        tni_inertia_mul(I, s->work.vel[b], h);
        tni_mat_vec(s->work.R[b], h, nw);
        tni_mat_vec(s->work.R[b], h + 3, fw);
        tni_cross(s->work.p[b], fw, pf);
        for (i = 0; i < 3; i++) {
            linear[i] += fw[i];
            angular[i] += nw[i] + pf[i];
        }
    }
}
