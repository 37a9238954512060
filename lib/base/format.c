/* "%.6g" without printf (format.h). A double has 15 to 17 significant digits and six are
 * wanted: scaled by a power of ten (one correctly rounded multiplication or division, the
 * powers up to 1e22 being exact) to [1e5, 1e6), its integer part and rounding are exact
 * unless the fraction lies within 1e-6 of a half (the scaled value is off by at most 1.2e-10)
 * -- those, and what the powers cannot scale (zero, subnormals, infinities, NaN, magnitudes
 * past 1e-17 and 1e27), go to snprintf. Then %g's rules (C99 7.19.6.1): the exponent X of the
 * rounded value, style e when X < -4 or X >= 6, else style f; trailing zeros removed, and the
 * point when nothing follows it. */
#include "format.h"

#include <math.h>
#include <stdio.h>

static const double pow10_exact[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* a * 10^s, rounded once; 0 when s is out of the exact powers' reach */
static double scale(double a, int s)
{
    if (s > 22 || s < -22)
        return 0.0;
    return s >= 0 ? a * pow10_exact[s] : a / pow10_exact[-s];
}

int tni_format_g6(double x, char *out)
{
    double a = fabs(x), y = 0.0, f;
    char digit[6];
    long d;
    int e, n = 0, k, last;
    if (!(a >= 1e-17 && a < 1e27))
        return snprintf(out, TNI_G6_MAX, "%.6g", x);
    e = (int)floor(log10(a)); /* the decimal exponent, or one off near a power of ten */
    for (k = 0; k < 3; k++) {
        y = scale(a, 5 - e);
        if (y < 1e5)
            e--;
        else if (y >= 1e6)
            e++;
        else
            break;
    }
    f = y - floor(y);
    if (!(y >= 1e5 && y < 1e6) || fabs(f - 0.5) < 1e-6)
        return snprintf(out, TNI_G6_MAX, "%.6g", x);
    d = (long)floor(y) + (f > 0.5);
    if (d == 1000000) { /* 999999.5 and up round to the next power of ten */
        d = 100000;
        e++;
    }
    for (k = 5; k >= 0; k--, d /= 10)
        digit[k] = (char)('0' + d % 10);
    for (last = 5; last > 0 && digit[last] == '0'; last--) /* the last digit kept */
        ;
    if (x < 0)
        out[n++] = '-';
    if (e < -4 || e >= 6) { /* d.ddddde+XX */
        int ae = e < 0 ? -e : e;
        out[n++] = digit[0];
        if (last > 0)
            out[n++] = '.';
        for (k = 1; k <= last; k++)
            out[n++] = digit[k];
        out[n++] = 'e';
        out[n++] = e < 0 ? '-' : '+';
        if (ae >= 100)
            out[n++] = (char)('0' + ae / 100);
        out[n++] = (char)('0' + ae / 10 % 10);
        out[n++] = (char)('0' + ae % 10);
    } else if (e >= 0) { /* e + 1 digits before the point */
        for (k = 0; k <= e; k++)
            out[n++] = digit[k];
        if (last > e)
            out[n++] = '.';
        for (k = e + 1; k <= last; k++)
            out[n++] = digit[k];
    } else { /* 0.000ddd */
        out[n++] = '0';
        out[n++] = '.';
        for (k = -1; k > e; k--)
            out[n++] = '0';
        for (k = 0; k <= last; k++)
            out[n++] = digit[k];
    }
    out[n] = '\0';
    return n;
}
