/* Internal: numbers written as printf writes them, without its cost per call (the IMU files
 * hold thousands of samples per fall). Not installed. */
#ifndef TENTOU_FORMAT_H
#define TENTOU_FORMAT_H

#define TNI_G6_MAX 32 /* bytes tni_format_g6 may write, its terminating NUL included */

/* x as printf's "%.6g" writes it, into out (TNI_G6_MAX bytes); returns its length. The same
 * bytes for every double (test/test_format.c compares them with snprintf's). */
int tni_format_g6(double x, char *out);

#endif
