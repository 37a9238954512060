/* Sine and cosine of a joint angle, computed by our own short formula rather than libm's, so
 * that the SIMD lanes (width.h, tw_sincos) can evaluate exactly the same operations 4 or 8 at a
 * time: the scalar and lane paths then agree bit for bit, and neither pays for a libm call per
 * joint per stage.
 *
 * The classic reduction and kernels (as in fdlibm, Sun Microsystems 1993): x = n pi/2 + r with
 * pi/2 split in three 33-bit parts (Cody-Waite), |r| <= pi/4, then minimax polynomials for sin
 * and cos on r, and the quadrant n mod 4 picking signs and order. About 1 ulp from the true
 * values for |x| <= TNI_TRIG_RANGE (test/test_trig.c measures it against libm); beyond that
 * range, and for inf and NaN, libm answers. */
#ifndef TENTOU_TRIG_H
#define TENTOU_TRIG_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#define TNI_TRIG_RANGE 1e5                       /* |x| the reduction is exact enough for */
#define TNI_TRIG_TINY 7.450580596923828125e-09   /* 2^-27 */
#define TNI_TRIG_NEAR 0.78                       /* below pi/4, where the nearest n is 0 */
#define TNI_TWO_OVER_PI 6.36619772367581382433e-01
#define TNI_ROUND_SHIFT 6755399441055744.0       /* 1.5 * 2^52: x + it - it rounds x */
#define TNI_PIO2_1 1.57079632673412561417e+00    /* first 33 bits of pi/2 */
#define TNI_PIO2_2 6.07710050630396597660e-11    /* next 33 bits */
#define TNI_PIO2_3 2.02226624871116645580e-21    /* next 33 bits */
#define TNI_S1 -1.66666666666666324348e-01       /* sin(r) = r + r^3 (S1 + r^2 (S2 + ...)) */
#define TNI_S2 8.33333333332248946124e-03
#define TNI_S3 -1.98412698298579493134e-04
#define TNI_S4 2.75573137070700676789e-06
#define TNI_S5 -2.50507602534068634195e-08
#define TNI_S6 1.58969099521155010221e-10
#define TNI_C1 4.16666666666666019037e-02        /* cos(r) = 1 - r^2/2 + r^4 (C1 + ...) */
#define TNI_C2 -1.38888888888741095749e-03
#define TNI_C3 2.48015872894767294178e-05
#define TNI_C4 -2.75573143513906633035e-07
#define TNI_C5 2.08757232129817482790e-09
#define TNI_C6 -1.13596475577881948265e-11

/* The steps shared with the lanes, as expressions of a double or of a lane vector (x the
 * angle, n its nearest multiple of pi/2, r the remainder, z = r * r), so that both evaluate the
 * same operations in the same order. */
#define TNI_TRIG_REMAINDER(x, n) ((((x) - (n) * TNI_PIO2_1) - (n) * TNI_PIO2_2) - (n) * TNI_PIO2_3)
#define TNI_SIN_POLY(z) (TNI_S2 + (z) * (TNI_S3 + (z) * (TNI_S4 + (z) * (TNI_S5 + (z) * TNI_S6))))
#define TNI_COS_POLY(z)                                                                         \
    ((z) * (TNI_C1 + (z) * (TNI_C2 + (z) * (TNI_C3 + (z) * (TNI_C4 + (z) * (TNI_C5 +           \
                                                                        (z) * TNI_C6))))))
/* sin r and cos r from r and z = r * r; cos r = w + (((1 - w) - z/2) + z poly) with
 * w = 1 - z/2 recovers the rounding of w (the repeated subexpressions are computed once) */
#define TNI_SIN(r, z) ((r) + (z) * (r) * (TNI_S1 + (z) * TNI_SIN_POLY(z)))
#define TNI_COS(z)                                                                              \
    ((1.0 - 0.5 * (z)) + (((1.0 - (1.0 - 0.5 * (z))) - 0.5 * (z)) + (z) * TNI_COS_POLY(z)))

static inline void tni_sincos(double x, double *sine, double *cosine)
{
    double t, n, r, z, sr, cr, s, c;
    uint64_t bits;
    if (!(fabs(x) <= TNI_TRIG_RANGE)) {
        *sine = sin(x);
        *cosine = cos(x);
        return;
    }
    if (fabs(x) < TNI_TRIG_TINY) { /* sin x = x and cos x = 1 to the last bit; keeps -0 */
        *sine = x;
        *cosine = 1.0;
        return;
    }
    if (fabs(x) < TNI_TRIG_NEAR) { /* n = 0, so the reduction would give r = x exactly */
        r = x;
        bits = 0;
    } else {
        t = x * TNI_TWO_OVER_PI + TNI_ROUND_SHIFT;
        n = t - TNI_ROUND_SHIFT;
        memcpy(&bits, &t, sizeof bits); /* its low bits are n mod 4 */
        r = TNI_TRIG_REMAINDER(x, n);
    }
    z = r * r;
    sr = TNI_SIN(r, z);
    cr = TNI_COS(z);
    /* quadrant 0: (sr, cr); 1: (cr, -sr); 2: (-sr, -cr); 3: (-cr, sr), chosen without jumps */
    s = bits & 1 ? cr : sr;
    c = bits & 1 ? sr : cr;
    *sine = bits & 2 ? -s : s;
    *cosine = (bits + 1) & 2 ? -c : c;
}

#endif
