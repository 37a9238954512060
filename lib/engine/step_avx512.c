/* The one-by-one step (step1.h) compiled with -mavx512f -mtune=skylake-avx512 (the Makefile),
 * run by tn_step only on a processor that has AVX-512F. Built without the flags (another
 * processor family) it is the same code once more, never chosen. */
#include "step1.h"

tn_status tni_step_avx512(const tn_model *m, const tn_input *in, tn_state *s)
{
    return step1_run(m, in, s);
}
