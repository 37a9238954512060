/* Internal declarations shared by the simulation layer's files (lib/sim). */
#ifndef TENTOU_SIM_H
#define TENTOU_SIM_H

#include "tentou/scenario.h"

/* When an episode's rest test may begin: once every push (npush of push) has ended and the
 * reaction has begun (at onset); episode.c and the lanes share it. */
double tni_quiet_from(const tn_push *push, int npush, double onset);

/* The stance (stance.c), the steps of tn_scenario_prepare: */
/* start_dof and start_pitch from the range table's start angles, the balance DOFs balanced so
 * that the feet are level and the centre of mass is over their middle */
tn_status tni_stance_balance(tn_scenario *sc, tn_error *err);
/* s at the stance, at rest, placed with the feet centred on the origin and on the floor */
void tni_stance_pose(const tn_scenario *sc, tn_state *s);
/* settles the placed stance under the standing gains by dynamic relaxation (velocities bled off
 * at every peak of kinetic energy) and stores it as the start (start_q, settled) */
tn_status tni_stance_settle(tn_scenario *sc, tn_error *err);

#endif
