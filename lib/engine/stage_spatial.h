/* The spatial algebra of the stages, in the numbers of one width (width.h): the small
 * operations shared with spatial.h (spatial_ops.h), and the transforms of a step, written
 * once for every width. Conventions as spatial.h:
 * spatial vectors [angular; linear], inertia blocks {A, B, C} packed in 21 numbers, a revolute
 * body's transform E rotating by -angle about its axis k (cosine c, sine s): a coordinate axis
 * (k = 0, 1, 2), or k = TW_TILTED for the unit direction u (the model's body_dir, ignored for
 * the coordinate axes, which keep their own shorter lines). */
#ifndef TENTOU_STAGE_SPATIAL_H
#define TENTOU_STAGE_SPATIAL_H

#include "width.h"

#define SPATIAL_T tw
#define SPATIAL_FN(name) tw_##name
#define SPATIAL_INLINE TW_INLINE
#define SPATIAL_SQRT(x) tw_sqrt(x)
#include "spatial_ops.h"
/* the same with the matrix a model's constant (tw_c_inertia_mul...): its numbers read as they
 * are, not first copied into every lane */
#define SPATIAL_T tw
#define SPATIAL_M double
#define SPATIAL_FN(name) tw_c_##name
#define SPATIAL_INLINE TW_INLINE
#define SPATIAL_SQRT(x) tw_sqrt(x)
#include "spatial_ops.h"

/* ---- the transforms of a revolute body about axis k (k a constant where they are used) ---- */

#define TW_TILTED 3 /* TN_AXIS_TILTED: a unit direction u other than X, Y, Z */

/* Rodrigues' rotation matrix by +angle about the unit direction u: c 1 + s [u]x + (1-c) u u^T */
TW_INLINE void tw_tilted_rot(const double u[3], tw c, tw s, tw Q[9])
{
    tw t = 1.0 - c;
    Q[0] = c + t * (u[0] * u[0]);         Q[1] = t * (u[0] * u[1]) - s * u[2];
    Q[2] = t * (u[0] * u[2]) + s * u[1];  Q[3] = t * (u[0] * u[1]) + s * u[2];
    Q[4] = c + t * (u[1] * u[1]);         Q[5] = t * (u[1] * u[2]) - s * u[0];
    Q[6] = t * (u[0] * u[2]) - s * u[1];  Q[7] = t * (u[1] * u[2]) + s * u[0];
    Q[8] = c + t * (u[2] * u[2]);
}

/* rotation of v by +angle about axis k */
TW_INLINE void tw_rot_axis(int k, const double u[3], tw c, tw s, const tw v[3], tw out[3])
{
    int i = (k + 1) % 3, j = (k + 2) % 3;
    tw vi, vj;
    if (k == TW_TILTED) {
        tw Q[9];
        tw_tilted_rot(u, c, s, Q);
        tw_mat_vec(Q, v, out);
        return;
    }
    vi = v[i];
    vj = v[j];
    out[k] = v[k];
    out[i] = c * vi - s * vj;
    out[j] = s * vi + c * vj;
}

/* The two transforms of a body's motions and forces. r NULL: the body sits at its parent's
 * origin (every DOF after a joint's first), and the products with r = 0, each +0 or -0, are
 * left out -- x - 0 and x + 0 are x, so only a result that is itself zero may change sign,
 * and a zero's sign never reaches a non-zero number of the step (no division by a result). */

/* motion, parent -> child: [E w; E (v - r x w)] */
TW_INLINE void tw_motion_to_child(int k, const double u[3], tw c, tw s, const tw *r,
                                  const tw m[6], tw out[6])
{
    tw t[3];
    if (r) {
        tw_cross(r, m, t);
        t[0] = m[3] - t[0]; t[1] = m[4] - t[1]; t[2] = m[5] - t[2];
    } else {
        t[0] = m[3]; t[1] = m[4]; t[2] = m[5];
    }
    tw_rot_axis(k, u, c, -s, m, out);
    tw_rot_axis(k, u, c, -s, t, out + 3);
}

/* force, child -> parent: [E^T n + r x E^T f; E^T f] */
TW_INLINE void tw_force_to_parent(int k, const double u[3], tw c, tw s, const tw *r,
                                  const tw f[6], tw out[6])
{
    tw n[3], g[3], t[3];
    tw_rot_axis(k, u, c, s, f, n);
    tw_rot_axis(k, u, c, s, f + 3, g);
    if (r) {
        tw_cross(r, g, t);
        out[0] = n[0] + t[0]; out[1] = n[1] + t[1]; out[2] = n[2] + t[2];
    } else {
        out[0] = n[0]; out[1] = n[1]; out[2] = n[2];
    }
    out[3] = g[0]; out[4] = g[1]; out[5] = g[2];
}

/* M <- R M R^T for R the rotation by +angle about axis k (M full 3x3, in place) */
TW_INLINE void tw_sandwich(int k, const double u[3], tw c, tw s, tw M[9])
{
    int i = (k + 1) % 3, j = (k + 2) % 3;
    tw ii, ij, ji, jj, ik, jk, ki, kj, cc, ss, cs;
    if (k == TW_TILTED) { /* M <- Q M Q^T, the full products */
        tw Q[9], T[9];
        int a, b;
        tw_tilted_rot(u, c, s, Q);
        for (a = 0; a < 3; a++)
            for (b = 0; b < 3; b++)
                T[3 * a + b] = Q[3 * a] * M[b] + Q[3 * a + 1] * M[3 + b] + Q[3 * a + 2] * M[6 + b];
        for (a = 0; a < 3; a++)
            for (b = 0; b < 3; b++)
                M[3 * a + b] = T[3 * a] * Q[3 * b] + T[3 * a + 1] * Q[3 * b + 1] +
                               T[3 * a + 2] * Q[3 * b + 2];
        return;
    }
    ii = M[3 * i + i]; ij = M[3 * i + j]; ji = M[3 * j + i]; jj = M[3 * j + j];
    ik = M[3 * i + k]; jk = M[3 * j + k]; ki = M[3 * k + i]; kj = M[3 * k + j];
    cc = c * c; ss = s * s; cs = c * s;
    M[3 * i + i] = cc * ii - cs * (ij + ji) + ss * jj;
    M[3 * i + j] = cs * (ii - jj) + cc * ij - ss * ji;
    M[3 * j + i] = cs * (ii - jj) + cc * ji - ss * ij;
    M[3 * j + j] = ss * ii + cs * (ij + ji) + cc * jj;
    M[3 * i + k] = c * ik - s * jk;
    M[3 * j + k] = s * ik + c * jk;
    M[3 * k + i] = c * ki - s * kj;
    M[3 * k + j] = s * ki + c * kj;
}

/* the same for a packed symmetric matrix, directly on its six entries */
TW_INLINE void tw_sandwich_sym(int k, const double u[3], tw c, tw s, tw S[6])
{
    static const int pair[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}}; /* packed index of (a, b) */
    int i, j, ii, jj, ij, ik, jk;
    tw Sii, Sjj, Sij, Sik, Sjk, cc, ss, cs2;
    if (k == TW_TILTED) {
        tw M[9];
        tw_sym_unpack(S, M);
        tw_sandwich(k, u, c, s, M);
        S[0] = M[0]; S[1] = M[4]; S[2] = M[8]; S[3] = M[1]; S[4] = M[2]; S[5] = M[5];
        return;
    }
    i = (k + 1) % 3; j = (k + 2) % 3;
    ii = pair[i][i]; jj = pair[j][j]; ij = pair[i][j]; ik = pair[i][k]; jk = pair[j][k];
    Sii = S[ii]; Sjj = S[jj]; Sij = S[ij]; Sik = S[ik]; Sjk = S[jk];
    cc = c * c; ss = s * s; cs2 = 2.0 * c * s;
    S[ii] = cc * Sii - cs2 * Sij + ss * Sjj;
    S[jj] = ss * Sii + cs2 * Sij + cc * Sjj;
    S[ij] = 0.5 * cs2 * (Sii - Sjj) + (cc - ss) * Sij;
    S[ik] = c * Sik - s * Sjk;
    S[jk] = s * Sik + c * Sjk;
}

/* out += X^T I X for a revolute body: rotate the blocks, then shift them by r (skipped when
 * the body sits at its parent's origin, as every DOF after a joint's first does); with base
 * (a model's rigid inertia, ABA's first child) out = base + X^T I X instead, out's old numbers
 * unread. I is turned in place on the way (ABA needs it no more; CRBA passes a copy). */
TW_INLINE void tw_inertia_to_parent_add(int k, const double u[3], tw c, tw s, const tw r[3],
                                        int shifted, tw I[21], const double *base, tw out[21])
{
    tw *A = I, *B = I + 6, *C = I + 15;
    int a, b;
    tw_sandwich_sym(k, u, c, s, A);
    tw_sandwich(k, u, c, s, B);
    tw_sandwich_sym(k, u, c, s, C);
    if (shifted) {
        /* A'' = A - B rx + rx B^T - rx C rx, B'' = B + rx C; row a of (B rx) is B_a x r */
        tw Cf[9], rxC[9], BrX[9], Af[9];
        tw_sym_unpack(C, Cf);
        for (b = 0; b < 3; b++) { /* column b of rx C is r x C[:,b] */
            tw col[3], t[3];
            col[0] = Cf[b]; col[1] = Cf[3 + b]; col[2] = Cf[6 + b];
            tw_cross(r, col, t);
            rxC[b] = t[0]; rxC[3 + b] = t[1]; rxC[6 + b] = t[2];
        }
        for (a = 0; a < 3; a++)
            tw_cross(B + 3 * a, r, BrX + 3 * a);
        /* rx C rx: row a of (rxC) rx is rxC_a x r; rx B^T = -(B rx)^T */
        tw_sym_unpack(A, Af);
        for (a = 0; a < 3; a++) {
            tw t[3];
            tw_cross(rxC + 3 * a, r, t);
            for (b = 0; b < 3; b++)
                Af[3 * a + b] += -BrX[3 * a + b] - BrX[3 * b + a] - t[b];
        }
        A[0] = Af[0]; A[1] = Af[4]; A[2] = Af[8]; A[3] = Af[1]; A[4] = Af[2]; A[5] = Af[5];
        for (a = 0; a < 9; a++)
            B[a] += rxC[a];
    }
    if (base) {
        for (a = 0; a < 6; a++) {
            out[a] = base[a] + A[a];
            out[15 + a] = base[15 + a] + C[a];
        }
        for (a = 0; a < 9; a++)
            out[6 + a] = base[6 + a] + B[a];
        return;
    }
    for (a = 0; a < 6; a++) {
        out[a] += A[a];
        out[15 + a] += C[a];
    }
    for (a = 0; a < 9; a++)
        out[6 + a] += B[a];
}

/* each axis its own copy of f, so that the index arithmetic folds away */
#define TW_AXIS_DISPATCH(k, f, ...)                                                             \
    do {                                                                                        \
        if ((k) == 0) f(0, __VA_ARGS__);                                                        \
        else if ((k) == 1) f(1, __VA_ARGS__);                                                   \
        else if ((k) == 2) f(2, __VA_ARGS__);                                                   \
        else f(TW_TILTED, __VA_ARGS__);                                                         \
    } while (0)

#endif
