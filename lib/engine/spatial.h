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

/* ---- 3-vectors and 3x3 matrices ---- */
TNI_HOT void tni_cross(const double a[3], const double b[3], double out[3])
{
    double x = a[1] * b[2] - a[2] * b[1];
    double y = a[2] * b[0] - a[0] * b[2];
    double z = a[0] * b[1] - a[1] * b[0];
    out[0] = x; out[1] = y; out[2] = z;
}

static inline double tni_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

TNI_HOT void tni_mat_vec(const double M[9], const double v[3], double out[3])
{
    double x = M[0] * v[0] + M[1] * v[1] + M[2] * v[2];
    double y = M[3] * v[0] + M[4] * v[1] + M[5] * v[2];
    double z = M[6] * v[0] + M[7] * v[1] + M[8] * v[2];
    out[0] = x; out[1] = y; out[2] = z;
}

TNI_HOT void tni_mat_t_vec(const double M[9], const double v[3], double out[3])
{
    double x = M[0] * v[0] + M[3] * v[1] + M[6] * v[2];
    double y = M[1] * v[0] + M[4] * v[1] + M[7] * v[2];
    double z = M[2] * v[0] + M[5] * v[1] + M[8] * v[2];
    out[0] = x; out[1] = y; out[2] = z;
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

/* Rotation matrix of a unit quaternion (w, x, y, z); q need not be normalized. */
static inline void tni_quat_to_mat(const double q[4], double R[9])
{
    double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
    R[0] = 1 - 2 * (y * y + z * z); R[1] = 2 * (x * y - w * z);     R[2] = 2 * (x * z + w * y);
    R[3] = 2 * (x * y + w * z);     R[4] = 1 - 2 * (x * x + z * z); R[5] = 2 * (y * z - w * x);
    R[6] = 2 * (x * z - w * y);     R[7] = 2 * (y * z + w * x);     R[8] = 1 - 2 * (x * x + y * y);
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

/* ---- packed symmetric 3x3 ---- */
TNI_HOT void tni_sym_vec(const double S[6], const double v[3], double out[3])
{
    double x = S[0] * v[0] + S[3] * v[1] + S[4] * v[2];
    double y = S[3] * v[0] + S[1] * v[1] + S[5] * v[2];
    double z = S[4] * v[0] + S[5] * v[1] + S[2] * v[2];
    out[0] = x; out[1] = y; out[2] = z;
}

static inline void tni_sym_unpack(const double S[6], double M[9])
{
    M[0] = S[0]; M[1] = S[3]; M[2] = S[4];
    M[3] = S[3]; M[4] = S[1]; M[5] = S[5];
    M[6] = S[4]; M[7] = S[5]; M[8] = S[2];
}

/* ---- spatial inertia blocks: IA[0..5] = A, IA[6..14] = B, IA[15..20] = C ---- */
#define TNI_A(I) (I)
#define TNI_B(I) ((I) + 6)
#define TNI_C(I) ((I) + 15)

/* The full 6x6 matrix (row-major) of inertia blocks. */
static inline void tni_inertia_full(const double I[21], double M[36])
{
    double Au[9], Cu[9];
    const double *B = TNI_B(I);
    int i, j;
    tni_sym_unpack(TNI_A(I), Au);
    tni_sym_unpack(TNI_C(I), Cu);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            M[6 * i + j] = Au[3 * i + j];
            M[6 * i + 3 + j] = B[3 * i + j];
            M[6 * (3 + i) + j] = B[3 * j + i];
            M[6 * (3 + i) + 3 + j] = Cu[3 * i + j];
        }
}

/* out = I * [w; v] */
TNI_HOT void tni_inertia_mul(const double I[21], const double m[6], double out[6])
{
    const double *A = TNI_A(I), *B = TNI_B(I), *C = TNI_C(I);
    double a[3], b[3], c[3], d[3];
    tni_sym_vec(A, m, a);
    tni_mat_vec(B, m + 3, b);
    tni_mat_t_vec(B, m, c);
    tni_sym_vec(C, m + 3, d);
    out[0] = a[0] + b[0]; out[1] = a[1] + b[1]; out[2] = a[2] + b[2];
    out[3] = c[0] + d[0]; out[4] = c[1] + d[1]; out[5] = c[2] + d[2];
}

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

/* ---- spatial vectors ---- */
/* force cross product: out = m x* f */
TNI_HOT void tni_force_cross(const double m[6], const double f[6], double out[6])
{
    double a[3], b[3], c[3];
    tni_cross(m, f, a);
    tni_cross(m + 3, f + 3, b);
    tni_cross(m, f + 3, c);
    out[0] = a[0] + b[0]; out[1] = a[1] + b[1]; out[2] = a[2] + b[2];
    out[3] = c[0]; out[4] = c[1]; out[5] = c[2];
}

#endif
