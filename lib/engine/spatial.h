/* Internal spatial algebra (Featherstone, "Rigid Body Dynamics Algorithms", ch. 2).
 *
 * Spatial vectors are [angular; linear]. A transform X from a parent to a child frame is
 * {E, r}: E rotates parent coordinates into child coordinates, r is the child origin in the
 * parent frame. An inertia is kept as blocks {A (symmetric 3x3, packed), B (3x3), C
 * (symmetric 3x3, packed)} of [A B; B^T C]; for a rigid body A = I_o, B = skew(m c), C = m 1.
 * Packed symmetric order: xx yy zz xy xz yz. Matrices are row-major. */
#ifndef TENTOU_SPATIAL_H
#define TENTOU_SPATIAL_H

#include <math.h>
#include <string.h>

#define TNI_PI 3.14159265358979323846

/* hot helpers are inlined where the compiler allows it, so axis constants fold */
#if defined(__GNUC__)
#define TNI_HOT static inline __attribute__((always_inline))
#else
#define TNI_HOT static inline
#endif

/* ---- the small operations shared with the stages (spatial_ops.h), for double ---- */
#define SPATIAL_T double
#define SPATIAL_FN(name) tni_##name
#define SPATIAL_INLINE TNI_HOT
#define SPATIAL_SQRT(x) sqrt(x)
#include "spatial_ops.h"

/* ---- 3-vectors and 3x3 matrices ---- */
static inline double tni_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline void tni_mat_mul(const double A[9], const double B[9], double out[9])
{
    double t[9];
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            t[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
    memcpy(out, t, sizeof t);
}

/* Rotation by angle (cosine c, sine s) about coordinate axis k, as a matrix. */
static inline void tni_axis_rot(int k, double c, double s, double R[9])
{
    int i = (k + 1) % 3, j = (k + 2) % 3;
    memset(R, 0, 9 * sizeof(double));
    R[4 * k] = 1.0;
    R[3 * i + i] = c; R[3 * i + j] = -s;
    R[3 * j + i] = s; R[3 * j + j] = c;
}

/* ---- spatial inertia blocks: IA[0..5] = A, IA[6..14] = B, IA[15..20] = C ---- */
#define TNI_A(I) (I)
#define TNI_B(I) ((I) + 6)
#define TNI_C(I) ((I) + 15)

/* The rigid-body inertia blocks of mass m, first moment h = m c and I_o about the origin. */
static inline void tni_inertia_rigid(double m, const double h[3], const double Io[6], double I[21])
{
    double *B = TNI_B(I), *C = TNI_C(I);
    memcpy(TNI_A(I), Io, 6 * sizeof(double));
    B[0] = 0;     B[1] = -h[2]; B[2] = h[1];
    B[3] = h[2];  B[4] = 0;     B[5] = -h[0];
    B[6] = -h[1]; B[7] = h[0];  B[8] = 0;
    C[0] = C[1] = C[2] = m;
    C[3] = C[4] = C[5] = 0;
}

/* The marks of a rigid inertia's numbers that may not be 0 (bit i for number i of the blocks):
 * a body whose principal axes are its frame's and whose centre of mass lies on its axis x, y
 * or z (A and C diagonal, B with the two entries of m c's one coordinate), or any. The model
 * marks each body's (tn_model.body_inertia_mark) and ABA's products leave out the others
 * (stage_spatial.h, tw_rigid_mul). */
#define TNI_INERTIA_ANY 0x1fffff
#define TNI_INERTIA_ALONG_X 0x3a807
#define TNI_INERTIA_ALONG_Y 0x39107
#define TNI_INERTIA_ALONG_Z 0x38287

#endif
