/* Internal declarations shared by the simulation layer's files (lib/sim). */
#ifndef TENTOU_SIM_H
#define TENTOU_SIM_H

#include "tentou/scenario.h"

/* When an episode's rest test may begin: once every push has ended and the reaction has
 * begun (at onset); episode.c and the lanes share it. */
double tni_quiet_from(const tn_scenario *sc, double onset);

#endif
