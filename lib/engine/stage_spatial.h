/* The spatial algebra of the stages, in the numbers of one width (width.h): the small
 * operations shared with spatial.h (spatial_ops.h), and the transforms of a step, written
 * once for every width. Conventions as spatial.h:
 * spatial vectors [angular; linear], inertia blocks {A, B, C} packed in 21 numbers, a revolute
 * body's transform E rotating by -angle about its axis k (cosine c, sine s): a coordinate axis
 * (k = 0, 1, 2), or k = TW_TILTED for the unit direction u (the model's body_dir, ignored for
 * the coordinate axes, which keep their own shorter lines). */
#ifndef TENTOU_STAGE_SPATIAL_H
#define TENTOU_STAGE_SPATIAL_H

#include "spatial.h"
#include "width.h"

#define SPATIAL_T tw
#define SPATIAL_FN(name) tw_##name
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

/* ---- products with numbers known to be +0 left out ----
 * A body's origin r in its parent's frame has coordinates that are 0 by construction: all
 * three for every DOF after a joint's first (it sits at its parent's origin), two for a joint
 * along its segment's axis, (0, 0, z). The model marks the coordinates of r that may not be 0
 * (body_shifted, bit i for coordinate i), and the transforms below are compiled for the
 * common marks (TW_OFFSET_DISPATCH), the products with the others left out. Such a product
 * is +0 or -0, and x + 0 and x - 0 are x: every non-zero number keeps its bits, only a result
 * that is itself zero may change its sign, and a zero's sign never reaches a non-zero number
 * of the step (no division by a result). zr = TW_OFFSET_ANY computes every product. */

#define TW_OFFSET_ANY 7

/* f(zr, ...) compiled for the marks of an origin at its parent's and of an offset along one
 * axis, and for any other (every product made) */
#define TW_OFFSET_DISPATCH(zr, f, ...)                                                          \
    do {                                                                                        \
        switch (zr) {                                                                           \
        case 0: f(0, __VA_ARGS__); break;                                                       \
        case 1: f(1, __VA_ARGS__); break;                                                       \
        case 2: f(2, __VA_ARGS__); break;                                                       \
        case 4: f(4, __VA_ARGS__); break;                                                       \
        default: f(TW_OFFSET_ANY, __VA_ARGS__); break;                                          \
        }                                                                                       \
    } while (0)

/* coordinate i of a x b for a, b whose coordinates outside the masks za, zb are +0: a_j b_k -
 * a_k b_j with the products of a known zero left out; *zo gets bit i where it may not be 0 */
TW_INLINE tw tw_cross_part(int i, int za, const tw a[3], int zb, const tw b[3], int *zo)
{
    int j = (i + 1) % 3, k = (i + 2) % 3;
    int hp = (za >> j & 1) && (zb >> k & 1), hq = (za >> k & 1) && (zb >> j & 1);
    tw p = hp ? a[j] * b[k] : tw_all(0.0), q = hq ? a[k] * b[j] : tw_all(0.0);
    *zo |= (hp || hq) << i;
    return hp ? (hq ? p - q : p) : hq ? -q : tw_all(0.0);
}

/* a x b as tw_cross for a, b whose coordinates outside the masks za, zb are +0; the mask of
 * the result's coordinates that may not be 0 into *zo */
TW_INLINE void tw_cross_known(int za, const tw a[3], int zb, const tw b[3], tw out[3], int *zo)
{
    tw x, y, z;
    *zo = 0;
    x = tw_cross_part(0, za, a, zb, b, zo);
    y = tw_cross_part(1, za, a, zb, b, zo);
    z = tw_cross_part(2, za, a, zb, b, zo);
    out[0] = x; out[1] = y; out[2] = z;
}

/* M v as tw_mat_vec for v whose coordinates outside the mask zv (not 0) are +0 */
TW_INLINE void tw_mat_vec_known(const tw M[9], int zv, const tw v[3], tw out[3])
{
    tw o[3];
    int i, j, have;
    for (i = 0; i < 3; i++)
        for (j = 0, have = 0, o[i] = tw_all(0.0); j < 3; j++)
            if (zv >> j & 1) {
                o[i] = have ? o[i] + M[3 * i + j] * v[j] : M[3 * i + j] * v[j];
                have = 1;
            }
    out[0] = o[0]; out[1] = o[1]; out[2] = o[2];
}

/* e - x in a chain of differences that starts -x, the terms known to be +0 (h 0) left out;
 * *have tells whether the chain has a term yet */
TW_INLINE tw tw_less_known(int h, tw x, tw e, int *have)
{
    if (!h)
        return e;
    e = *have ? e - x : -x;
    *have = 1;
    return e;
}

/* m0 x0 + m1 x1 + m2 x2 of a model's numbers m at I[i0], I[i1], I[i2], the products of those
 * outside the mark mi (known to be 0) left out; *have tells whether any is there */
TW_INLINE tw tw_dot_known(int mi, const double *I, int i0, int i1, int i2, tw x0, tw x1, tw x2,
                          int *have)
{
    int h0 = mi >> i0 & 1, h1 = mi >> i1 & 1, h2 = mi >> i2 & 1;
    tw e = h0 ? I[i0] * x0 : tw_all(0.0);
    if (h1)
        e = h0 ? e + I[i1] * x1 : I[i1] * x1;
    if (h2)
        e = h0 || h1 ? e + I[i2] * x2 : I[i2] * x2;
    *have = h0 || h1 || h2;
    return e;
}

/* a + b, either left out where it is known to be 0 (ha, hb 0) */
TW_INLINE tw tw_sum_known(int ha, tw a, int hb, tw b)
{
    return ha && hb ? a + b : hb ? b : a;
}

/* f(mi, ...) compiled for each mark of a rigid inertia (spatial.h, TNI_INERTIA_*) */
#define TW_INERTIA_DISPATCH(mi, f, ...)                                                         \
    do {                                                                                        \
        switch (mi) {                                                                           \
        case TNI_INERTIA_ALONG_X: f(TNI_INERTIA_ALONG_X, __VA_ARGS__); break;                   \
        case TNI_INERTIA_ALONG_Y: f(TNI_INERTIA_ALONG_Y, __VA_ARGS__); break;                   \
        case TNI_INERTIA_ALONG_Z: f(TNI_INERTIA_ALONG_Z, __VA_ARGS__); break;                   \
        default: f(TNI_INERTIA_ANY, __VA_ARGS__); break;                                        \
        }                                                                                       \
    } while (0)

/* row i of I v: A_i w + B_i v into out[i], (B^T)_i w + C_i v into out[3 + i] */
TW_INLINE void tw_rigid_mul_row(int mi, const double I[21], const tw v[6], int i, tw out[6])
{
    static const int sym[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}}; /* packed (a, b) */
    const int *S = sym[i];
    int ha, hb, hc, hd;
    tw a = tw_dot_known(mi, I, S[0], S[1], S[2], v[0], v[1], v[2], &ha);
    tw b = tw_dot_known(mi, I, 6 + 3 * i, 7 + 3 * i, 8 + 3 * i, v[3], v[4], v[5], &hb);
    tw c = tw_dot_known(mi, I, 6 + i, 9 + i, 12 + i, v[0], v[1], v[2], &hc);
    tw d = tw_dot_known(mi, I, 15 + S[0], 15 + S[1], 15 + S[2], v[3], v[4], v[5], &hd);
    out[i] = tw_sum_known(ha, a, hb, b);
    out[3 + i] = tw_sum_known(hc, c, hd, d);
}

/* out = I v as tw_inertia_mul for a model's rigid inertia I (its numbers read as they are, not
 * first copied into every lane) whose numbers outside the mark mi are 0 */
TW_INLINE void tw_rigid_mul(int mi, const double I[21], const tw v[6], tw out[6])
{
    tw o[6];
    tw_rigid_mul_row(mi, I, v, 0, o);
    tw_rigid_mul_row(mi, I, v, 1, o);
    tw_rigid_mul_row(mi, I, v, 2, o);
    memcpy(out, o, sizeof o);
}

/* t = v - r x w for r of mark zr */
TW_INLINE void tw_offset_less_cross(int zr, const tw r[3], const tw w[3], const tw v[3], tw t[3])
{
    tw x[3];
    int zx = 0, i;
    tw_cross_known(zr, r, TW_OFFSET_ANY, w, x, &zx);
    for (i = 0; i < 3; i++)
        t[i] = zx >> i & 1 ? v[i] - x[i] : v[i];
}

/* n += r x g for r of mark zr */
TW_INLINE void tw_offset_add_cross(int zr, const tw r[3], const tw g[3], tw n[3])
{
    tw x[3];
    int zx = 0, i;
    tw_cross_known(zr, r, TW_OFFSET_ANY, g, x, &zx);
    for (i = 0; i < 3; i++)
        if (zx >> i & 1)
            n[i] = n[i] + x[i];
}

/* p = q + R r for r of mark zr */
TW_INLINE void tw_offset_place(int zr, const tw R[9], const tw r[3], const tw q[3], tw p[3])
{
    tw rw[3];
    int i;
    if (!zr) {
        p[0] = q[0]; p[1] = q[1]; p[2] = q[2];
        return;
    }
    tw_mat_vec_known(R, zr, r, rw);
    for (i = 0; i < 3; i++)
        p[i] = q[i] + rw[i];
}

/* The two transforms of a body's motions and forces, r of mark zr. */

/* motion, parent -> child: [E w; E (v - r x w)] */
TW_INLINE void tw_motion_to_child(int k, int zr, const double u[3], tw c, tw s, const tw *r,
                                  const tw m[6], tw out[6])
{
    tw t[3];
    TW_OFFSET_DISPATCH(zr, tw_offset_less_cross, r, m, m + 3, t);
    tw_rot_axis(k, u, c, -s, m, out);
    tw_rot_axis(k, u, c, -s, t, out + 3);
}

/* force, child -> parent: [E^T n + r x E^T f; E^T f] */
TW_INLINE void tw_force_to_parent(int k, int zr, const double u[3], tw c, tw s, const tw *r,
                                  const tw f[6], tw out[6])
{
    tw g[3];
    tw_rot_axis(k, u, c, s, f, out);
    tw_rot_axis(k, u, c, s, f + 3, g);
    TW_OFFSET_DISPATCH(zr, tw_offset_add_cross, r, g, out);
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

/* inertia blocks {A, B, C} shifted by r of mark zr: A'' = A - B rx + rx B^T - rx C rx,
 * B'' = B + rx C (row a of B rx is B_a x r). The rows zc of rx C and the columns zx of B rx
 * may not be 0. */
TW_INLINE void tw_inertia_shift(int zr, const tw r[3], tw A[6], tw B[9], const tw C[6])
{
    tw Cf[9], rxC[9], BrX[9], Af[9];
    int zc = 0, zx = 0, a, b;
    if (!zr)
        return;
    tw_sym_unpack(C, Cf);
    for (b = 0; b < 3; b++) { /* column b of rx C is r x C[:,b] */
        tw col[3], t[3];
        col[0] = Cf[b]; col[1] = Cf[3 + b]; col[2] = Cf[6 + b];
        tw_cross_known(zr, r, TW_OFFSET_ANY, col, t, &zc);
        rxC[b] = t[0]; rxC[3 + b] = t[1]; rxC[6 + b] = t[2];
    }
    for (a = 0; a < 3; a++)
        tw_cross_known(TW_OFFSET_ANY, B + 3 * a, zr, r, BrX + 3 * a, &zx);
    /* rx C rx: row a of (rxC) rx is rxC_a x r; rx B^T = -(B rx)^T */
    tw_sym_unpack(A, Af);
    for (a = 0; a < 3; a++) {
        tw t[3];
        int zt, have;
        tw_cross_known(zc >> a & 1 ? TW_OFFSET_ANY : 0, rxC + 3 * a, zr, r, t, &zt);
        for (b = 0; b < 3; b++) { /* Af_ab += -BrX_ab - BrX_ba - t_b */
            tw e = tw_all(0.0);
            have = 0;
            e = tw_less_known(zx >> b & 1, BrX[3 * a + b], e, &have);
            e = tw_less_known(zx >> a & 1, BrX[3 * b + a], e, &have);
            e = tw_less_known(zt >> b & 1, t[b], e, &have);
            if (have)
                Af[3 * a + b] += e;
        }
    }
    A[0] = Af[0]; A[1] = Af[4]; A[2] = Af[8]; A[3] = Af[1]; A[4] = Af[2]; A[5] = Af[5];
    for (a = 0; a < 9; a++)
        if (zc >> (a / 3) & 1)
            B[a] += rxC[a];
}

/* out += X^T I X for a revolute body: rotate the blocks, then shift them by r (of mark zr:
 * none when the body sits at its parent's origin, as every DOF after a joint's first does);
 * with base (a model's rigid inertia, ABA's first child) out = base + X^T I X instead, out's
 * old numbers unread. I is turned in place on the way (ABA needs it no more; CRBA passes a
 * copy). */
TW_INLINE void tw_inertia_to_parent_add(int k, int zr, const double u[3], tw c, tw s,
                                        const tw r[3], tw I[21], const double *base, tw out[21])
{
    tw *A = I, *B = I + 6, *C = I + 15;
    int a;
    tw_sandwich_sym(k, u, c, s, A);
    tw_sandwich(k, u, c, s, B);
    tw_sandwich_sym(k, u, c, s, C);
    TW_OFFSET_DISPATCH(zr, tw_inertia_shift, r, A, B, C);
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
