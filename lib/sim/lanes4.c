/* The episode on 4 lanes of AVX2 (lanes_run.h), compiled with -mavx2 (the Makefile) and
 * run only on a processor that has it (tni_lanes_width). */
#include "tentou/dynamics.h"
#include "lanes.h"
#include "sim.h"

#include <math.h>

#if TNI_LANES_X86
#ifndef __AVX2__
#error "lanes4.c is compiled with -mavx2"
#endif
#define TNI_W 4
#include "lanes_run.h"

size_t tni_lanes4_size(void)
{
    return sizeof(tnl_state);
}

void tni_lanes4_run(const tn_scenario *sc, void *s, const tnl_source *src, tnl_handoff *hand)
{
    lanes_run(sc, s, src, hand);
}
#else
typedef int tni_no_lanes4; /* not on this processor family: tni_lanes_width never gives 4 */
#endif
