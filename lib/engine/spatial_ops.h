/* The small spatial operations (conventions of spatial.h), written once for any number type:
 * spatial.h includes this for double (the tni_ names), stage_spatial.h for the numbers of a
 * SIMD width (width.h, the tw_ names), so that the one-by-one helpers and the stages' compute
 * the same operations from the same lines. The includer defines
 *   SPATIAL_T        the number type
 *   SPATIAL_FN(name) the function's name
 *   SPATIAL_INLINE   the functions' storage and inlining
 *   SPATIAL_SQRT(x)  the correctly rounded square root of a SPATIAL_T
 * and this undefines them again, so that both may be included in one file (no include guard). */
SPATIAL_INLINE void SPATIAL_FN(cross)(const SPATIAL_T a[3], const SPATIAL_T b[3],
                                      SPATIAL_T out[3])
{
    SPATIAL_T x = a[1] * b[2] - a[2] * b[1];
    SPATIAL_T y = a[2] * b[0] - a[0] * b[2];
    SPATIAL_T z = a[0] * b[1] - a[1] * b[0];
    out[0] = x; out[1] = y; out[2] = z;
}

SPATIAL_INLINE void SPATIAL_FN(mat_vec)(const SPATIAL_T M[9], const SPATIAL_T v[3],
                                        SPATIAL_T out[3])
{
    SPATIAL_T x = M[0] * v[0] + M[1] * v[1] + M[2] * v[2];
    SPATIAL_T y = M[3] * v[0] + M[4] * v[1] + M[5] * v[2];
    SPATIAL_T z = M[6] * v[0] + M[7] * v[1] + M[8] * v[2];
    out[0] = x; out[1] = y; out[2] = z;
}

SPATIAL_INLINE void SPATIAL_FN(mat_t_vec)(const SPATIAL_T M[9], const SPATIAL_T v[3],
                                          SPATIAL_T out[3])
{
    SPATIAL_T x = M[0] * v[0] + M[3] * v[1] + M[6] * v[2];
    SPATIAL_T y = M[1] * v[0] + M[4] * v[1] + M[7] * v[2];
    SPATIAL_T z = M[2] * v[0] + M[5] * v[1] + M[8] * v[2];
    out[0] = x; out[1] = y; out[2] = z;
}

/* Rotation matrix of a quaternion (w, x, y, z), normalized first. */
SPATIAL_INLINE void SPATIAL_FN(quat_to_mat)(const SPATIAL_T q[4], SPATIAL_T R[9])
{
    SPATIAL_T n = SPATIAL_SQRT(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    SPATIAL_T w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
    R[0] = 1 - 2 * (y * y + z * z); R[1] = 2 * (x * y - w * z);     R[2] = 2 * (x * z + w * y);
    R[3] = 2 * (x * y + w * z);     R[4] = 1 - 2 * (x * x + z * z); R[5] = 2 * (y * z - w * x);
    R[6] = 2 * (x * z - w * y);     R[7] = 2 * (y * z + w * x);     R[8] = 1 - 2 * (x * x + y * y);
}

/* packed symmetric S times v */
SPATIAL_INLINE void SPATIAL_FN(sym_vec)(const SPATIAL_T S[6], const SPATIAL_T v[3],
                                        SPATIAL_T out[3])
{
    SPATIAL_T x = S[0] * v[0] + S[3] * v[1] + S[4] * v[2];
    SPATIAL_T y = S[3] * v[0] + S[1] * v[1] + S[5] * v[2];
    SPATIAL_T z = S[4] * v[0] + S[5] * v[1] + S[2] * v[2];
    out[0] = x; out[1] = y; out[2] = z;
}

SPATIAL_INLINE void SPATIAL_FN(sym_unpack)(const SPATIAL_T S[6], SPATIAL_T M[9])
{
    M[0] = S[0]; M[1] = S[3]; M[2] = S[4];
    M[3] = S[3]; M[4] = S[1]; M[5] = S[5];
    M[6] = S[4]; M[7] = S[5]; M[8] = S[2];
}

/* The full 6x6 matrix (row-major) of inertia blocks I. */
SPATIAL_INLINE void SPATIAL_FN(inertia_full)(const SPATIAL_T I[21], SPATIAL_T M[36])
{
    SPATIAL_T Au[9], Cu[9];
    const SPATIAL_T *B = I + 6;
    int i, j;
    SPATIAL_FN(sym_unpack)(I, Au);
    SPATIAL_FN(sym_unpack)(I + 15, Cu);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            M[6 * i + j] = Au[3 * i + j];
            M[6 * i + 3 + j] = B[3 * i + j];
            M[6 * (3 + i) + j] = B[3 * j + i];
            M[6 * (3 + i) + 3 + j] = Cu[3 * i + j];
        }
}

/* out = I [w; v] for inertia blocks I */
SPATIAL_INLINE void SPATIAL_FN(inertia_mul)(const SPATIAL_T I[21], const SPATIAL_T m[6],
                                            SPATIAL_T out[6])
{
    const SPATIAL_T *A = I, *B = I + 6, *C = I + 15;
    SPATIAL_T a[3], b[3], c[3], d[3];
    SPATIAL_FN(sym_vec)(A, m, a);
    SPATIAL_FN(mat_vec)(B, m + 3, b);
    SPATIAL_FN(mat_t_vec)(B, m, c);
    SPATIAL_FN(sym_vec)(C, m + 3, d);
    out[0] = a[0] + b[0]; out[1] = a[1] + b[1]; out[2] = a[2] + b[2];
    out[3] = c[0] + d[0]; out[4] = c[1] + d[1]; out[5] = c[2] + d[2];
}

/* force cross product: out = m x* f */
SPATIAL_INLINE void SPATIAL_FN(force_cross)(const SPATIAL_T m[6], const SPATIAL_T f[6],
                                            SPATIAL_T out[6])
{
    SPATIAL_T a[3], b[3], c[3];
    SPATIAL_FN(cross)(m, f, a);
    SPATIAL_FN(cross)(m + 3, f + 3, b);
    SPATIAL_FN(cross)(m, f + 3, c);
    out[0] = a[0] + b[0]; out[1] = a[1] + b[1]; out[2] = a[2] + b[2];
    out[3] = c[0]; out[4] = c[1]; out[5] = c[2];
}

#undef SPATIAL_T
#undef SPATIAL_FN
#undef SPATIAL_INLINE
#undef SPATIAL_SQRT
