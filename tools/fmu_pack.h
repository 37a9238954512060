/* `tentou fmu`: a fall as an FMI 2.0 co-simulation FMU (tools/cmd_fmu.c packs it). */
#ifndef TENTOU_FMU_PACK_H
#define TENTOU_FMU_PACK_H

#include <stdio.h>

#include "../fmu/sim.h"

/* Writes the modelDescription.xml of x's FMU, model identifier id, made from scenario. */
int tnt_fmu_description(const tnf_sim *x, const char *id, const char *scenario, FILE *f);

#endif
