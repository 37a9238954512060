/* The numbers of one SIMD width: what the engine's stages (stage_*.h) are written in, so that
 * the same lines compute one state (TNI_W 1: the one-by-one path, tw = double) or 4 or 8
 * states side by side (TNI_W 4, 8: one lane each, tw = a vector of doubles).
 *
 * A file defines TNI_W before it includes this; the vector widths need the matching
 * instructions (the Makefile compiles lanes4.c with -mavx2, lanes8.c with -mavx512f). In the
 * vector widths a branch becomes a mask: both sides are computed and each lane picks its own
 * (tw_sel), the work skipped only when no lane needs it (tw_any); with one lane the same mask
 * is a 0/1 int and the select a plain choice. Every operation is IEEE double arithmetic lane
 * by lane, so a lane's result is bit-identical to the one-by-one result of its state, given the
 * build's floating-point contract (no contraction into FMA: the Makefile's FP_CFLAGS). */
#ifndef TENTOU_WIDTH_H
#define TENTOU_WIDTH_H

#include <math.h>
#include <string.h>

#include "trig.h"

#ifndef TNI_W
#error "define TNI_W (1, 4 or 8) before including width.h"
#endif

#if defined(__GNUC__)
#define TW_INLINE static inline __attribute__((always_inline))
#else
#define TW_INLINE static inline
#endif

#if TNI_W == 1

typedef double tw;
typedef int tw_mask; /* 0 or 1 */
#define TW_LT(a, b) ((int)((a) < (b)))
#define TW_LE(a, b) ((int)((a) <= (b)))
#define TW_GT(a, b) ((int)((a) > (b)))
#define TW_GE(a, b) ((int)((a) >= (b)))
#define TW_EQ(a, b) ((int)((a) == (b)))
#define TW_NONE 0
TW_INLINE tw tw_all(double x) { return x; }
TW_INLINE tw_mask tw_not(tw_mask m) { return !m; }
TW_INLINE int tw_any(tw_mask m) { return m; }
TW_INLINE tw tw_sel(tw_mask m, tw yes, tw no) { return m ? yes : no; }
TW_INLINE tw tw_sqrt(tw x) { return sqrt(x); }
TW_INLINE tw tw_fabs(tw x) { return fabs(x); }
TW_INLINE void tw_sincos(tw x, tw *s, tw *c) { tni_sincos(x, s, c); }

#elif TNI_W == 4 || TNI_W == 8

#include <immintrin.h>

typedef double tw __attribute__((vector_size(TNI_W * sizeof(double))));
typedef long long tw_mask __attribute__((vector_size(TNI_W * sizeof(long long)))); /* 0 or -1 */
#define TW_LT(a, b) ((tw_mask)((a) < (b)))
#define TW_LE(a, b) ((tw_mask)((a) <= (b)))
#define TW_GT(a, b) ((tw_mask)((a) > (b)))
#define TW_GE(a, b) ((tw_mask)((a) >= (b)))
#define TW_EQ(a, b) ((tw_mask)((a) == (b)))
#define TW_NONE ((tw_mask){0})

#if TNI_W == 4
TW_INLINE tw tw_all(double x) { return (tw)_mm256_set1_pd(x); }
TW_INLINE int tw_any(tw_mask m) { return _mm256_movemask_pd((__m256d)m) != 0; }
#else
TW_INLINE tw tw_all(double x) { return (tw)_mm512_set1_pd(x); }
TW_INLINE int tw_any(tw_mask m) { return _mm512_test_epi64_mask((__m512i)m, (__m512i)m) != 0; }
#endif
TW_INLINE tw_mask tw_not(tw_mask m) { return ~m; }
TW_INLINE tw tw_sel(tw_mask m, tw yes, tw no)
{
    return (tw)(((tw_mask)yes & m) | ((tw_mask)no & ~m));
}
TW_INLINE tw tw_sqrt(tw x) /* correctly rounded, as sqrt() */
{
#if TNI_W == 4
    return (tw)_mm256_sqrt_pd((__m256d)x);
#else
    return (tw)_mm512_sqrt_pd((__m512d)x);
#endif
}
TW_INLINE tw tw_fabs(tw x)
{
    return (tw)((tw_mask)x & ~(tw_mask)tw_all(-0.0));
}

/* tni_sincos of trig.h, lane by lane the same operations; libm for lanes out of its range */
TW_INLINE void tw_sincos(tw x, tw *sine, tw *cosine)
{
    tw t, n, r, z, sr, cr, s, c, ax = tw_fabs(x);
    tw_mask q, tiny, in_range = TW_LE(ax, tw_all(TNI_TRIG_RANGE));
    int i;
    if (!tw_any(tw_not(TW_LT(ax, tw_all(TNI_TRIG_NEAR))))) { /* as trig.h: r = x exactly */
        r = x;
        q = TW_NONE;
    } else {
        t = x * TNI_TWO_OVER_PI + TNI_ROUND_SHIFT;
        n = t - TNI_ROUND_SHIFT;
        q = (tw_mask)t & 3;
        r = TNI_TRIG_REMAINDER(x, n);
    }
    z = r * r;
    sr = TNI_SIN(r, z);
    cr = TNI_COS(z);
    /* quadrant 0: (sr, cr); 1: (cr, -sr); 2: (-sr, -cr); 3: (-cr, sr) */
    s = tw_sel((tw_mask)((q & 1) != 0), cr, sr);
    c = tw_sel((tw_mask)((q & 1) != 0), sr, cr);
    s = tw_sel((tw_mask)((q & 2) != 0), -s, s);
    c = tw_sel((tw_mask)(((q + 1) & 2) != 0), -c, c);
    tiny = TW_LT(ax, tw_all(TNI_TRIG_TINY));
    s = tw_sel(tiny, x, s);
    c = tw_sel(tiny, tw_all(1.0), c);
    if (tw_any(tw_not(in_range)))
        for (i = 0; i < TNI_W; i++)
            if (!in_range[i]) {
                s[i] = sin(x[i]);
                c[i] = cos(x[i]);
            }
    *sine = s;
    *cosine = c;
}

#else
#error "TNI_W must be 1, 4 or 8"
#endif

/* a constant 3-vector (the model's) in every lane */
TW_INLINE void tw_all3(const double x[3], tw out[3])
{
    out[0] = tw_all(x[0]);
    out[1] = tw_all(x[1]);
    out[2] = tw_all(x[2]);
}

/* n constants (the model's) into every lane: a plain copy with one lane */
TW_INLINE void tw_all_n(const double *x, tw *out, int n)
{
#if TNI_W == 1
    memcpy(out, x, sizeof(double) * (size_t)n);
#else
    int i;
    for (i = 0; i < n; i++)
        out[i] = tw_all(x[i]);
#endif
}

/* n numbers set to +0 in every lane: one block with one lane, vector stores otherwise (a
 * memset of many vectors would be a library call) */
TW_INLINE void tw_zero_n(tw *out, int n)
{
#if TNI_W == 1
    memset(out, 0, sizeof(tw) * (size_t)n);
#else
    int i;
    for (i = 0; i < n; i++)
        out[i] = tw_all(0.0);
#endif
}

/* a += x where mask is set; elsewhere a is left exactly as it was */
#define TW_ADD_WHERE(mask, a, x) ((a) = tw_sel((mask), (a) + (x), (a)))

#endif
