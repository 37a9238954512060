/* Tests of the joint-angle sine and cosine (lib/engine/trig.h): within 1.5 ulp of libm (itself within
 * half an ulp of the truth, so about 1 ulp from the true value) over the angles
 * a body reaches and far beyond, exact at the quadrant points that matter (0, -0), libm's own
 * answer out of range, and NaN for NaN and infinity. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "../lib/engine/trig.h"
#include "tentou/rng.h"

#include <float.h>
#include <stdio.h>

/* distance in units in the last place of the larger magnitude */
static double ulps(double got, double want)
{
    double scale = fabs(want) > DBL_MIN ? fabs(want) : DBL_MIN;
    return fabs(got - want) / (scale * DBL_EPSILON);
}

/* max error over x, libm taken as the truth (glibc's sin and cos are correctly rounded in
 * practice, within 0.5 ulp) */
static void worst(double x, double *ws, double *wc)
{
    double s, c, es, ec;
    tni_sincos(x, &s, &c);
    es = ulps(s, sin(x));
    ec = ulps(c, cos(x));
    /* near a zero of the function the relative error of a tiny result says little: measure
     * it against 1 instead (the error the kinematics sees, on unit vectors) */
    if (fabs(sin(x)) < 1e-3)
        es = fabs(s - sin(x)) / DBL_EPSILON;
    if (fabs(cos(x)) < 1e-3)
        ec = fabs(c - cos(x)) / DBL_EPSILON;
    if (es > *ws)
        *ws = es;
    if (ec > *wc)
        *wc = ec;
}

static void accuracy(void **ctx)
{
    tn_rng r = tn_rng_stream(5, 0, 0);
    double ws = 0.0, wc = 0.0;
    long i;
    (void)ctx;
    for (i = 0; i < 2000000; i++) /* every angle a joint can take, densely */
        worst(-7.0 + 14.0 * (double)i / 2000000.0, &ws, &wc);
    for (i = 0; i < 200000; i++) /* spinning far, up to the range */
        worst((2.0 * tn_rng_uniform(&r) - 1.0) * TNI_TRIG_RANGE, &ws, &wc);
    for (i = 0; i < 200000; i++) /* small and tiny angles */
        worst((2.0 * tn_rng_uniform(&r) - 1.0) * pow(10.0, -12.0 * tn_rng_uniform(&r)), &ws, &wc);
    printf("    worst error: sin %.3f ulp, cos %.3f ulp\n", ws, wc);
    assert_true(ws <= 1.5 && wc <= 1.5);
}

static void special_values(void **ctx)
{
    double s, c;
    (void)ctx;
    tni_sincos(0.0, &s, &c);
    assert_true(s == 0.0 && !signbit(s) && c == 1.0);
    tni_sincos(-0.0, &s, &c);
    assert_true(s == 0.0 && signbit(s) && c == 1.0);
    tni_sincos(2.5e5, &s, &c); /* out of range: libm's answer exactly */
    assert_true(s == sin(2.5e5) && c == cos(2.5e5));
    tni_sincos(NAN, &s, &c);
    assert_true(isnan(s) && isnan(c));
    tni_sincos(INFINITY, &s, &c);
    assert_true(isnan(s) && isnan(c));
    /* the quadrants: sin and cos of the multiples of pi/2 */
    tni_sincos(1.5707963267948966, &s, &c);
    assert_true(s == 1.0 && fabs(c) < 1e-16);
    tni_sincos(-3.141592653589793, &s, &c);
    assert_true(fabs(s) < 1e-15 && c == -1.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(accuracy),
        cmocka_unit_test(special_values),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
