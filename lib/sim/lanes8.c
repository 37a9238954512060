/* The episode on 8 lanes of AVX-512 (lanes_run.h), compiled with -mavx512f (the Makefile) and
 * run only on a processor that has it (tni_lanes_width). */
#include "tentou/dynamics.h"
#include "lanes.h"
#include "sim.h"

#include <math.h>

#if TNI_LANES_X86
#ifndef __AVX512F__
#error "lanes8.c is compiled with -mavx512f"
#endif
#define TNI_W 8
#include "lanes_run.h"

size_t tni_lanes8_size(void)
{
    return sizeof(tnl_state);
}

void tni_lanes8_run(const tn_scenario *sc, void *s, const tnl_source *src, tnl_handoff *hand)
{
    lanes_run(sc, s, src, hand);
}
#else
typedef int tni_no_lanes8; /* not on this processor family: tni_lanes_width never gives 8 */
#endif
