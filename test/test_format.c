/* tni_format_g6 writes what snprintf's "%.6g" writes: for the numbers an IMU file holds
 * (magnitudes 1e-12 to 1e6, both signs), every magnitude a double has, the halfway cases of
 * the sixth digit, powers of ten and their neighbours, zero, subnormals, infinities and NaN.
 * About 0.3 s (a few seconds under the sanitizers). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

#include "base/format.h"

static long checked;

static void same(double x)
{
    char want[64], got[TNI_G6_MAX];
    int n = tni_format_g6(x, got);
    snprintf(want, sizeof want, "%.6g", x);
    if (strcmp(want, got) || n != (int)strlen(want))
        fail_msg("%.17g: printf writes '%s', tni_format_g6 '%s' (length %d)", x, want, got, n);
    checked++;
}

/* xorshift64*: a fixed stream of bits */
static uint64_t next(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return *s * 2685821657736338717ull;
}

static void random_doubles(void **ctx)
{
    uint64_t s = 88172645463325252ull;
    long i;
    (void)ctx;
    for (i = 0; i < 200000; i++) { /* the IMU's range: a mantissa times 10^[-12, 6] */
        double u = (double)(next(&s) >> 11) / 9007199254740992.0;
        int p = (int)(next(&s) % 19) - 12;
        double x = u * pow(10.0, p);
        same(next(&s) & 1 ? -x : x);
    }
    for (i = 0; i < 100000; i++) { /* any bits: every magnitude, NaN and infinities too */
        uint64_t b = next(&s);
        double x;
        memcpy(&x, &b, sizeof x);
        same(x);
    }
}

static void edges(void **ctx)
{
    static const double fixed[] = {0.0, -0.0, 1.0, -1.0, 0.5, 9.81, 100000, 999999, 1e6,
                                   999999.5, 999999.4999, 9999995, 0.0001, 0.00001, 1e-5,
                                   9.999995e-5, 1.5e-300, 5e-324, 1e300, 1e27, 1e-17, 123456.5,
                                   0.1234565, 2.5, 1234565, 12345650};
    long d;
    int p;
    (void)ctx;
    for (d = 0; d < (long)(sizeof fixed / sizeof fixed[0]); d++) {
        same(fixed[d]);
        same(-fixed[d]);
    }
    same(INFINITY);
    same(-INFINITY);
    same(NAN);
    for (p = -20; p <= 28; p++) { /* around each power of ten, and the sixth digit's halves */
        double t = pow(10.0, p);
        same(t);
        same(nextafter(t, 0));
        same(nextafter(t, INFINITY));
        for (d = 100000; d < 1000000; d += 7919) {
            double h = ((double)d + 0.5) * pow(10.0, p - 5);
            same(h);
            same(nextafter(h, 0));
            same(nextafter(h, INFINITY));
        }
    }
    print_message("%ld numbers written as printf writes them\n", checked);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(random_doubles),
        cmocka_unit_test(edges),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
