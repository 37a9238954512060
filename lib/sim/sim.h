/* Internal declarations shared by the simulation layer's files (lib/sim). */
#ifndef TENTOU_SIM_H
#define TENTOU_SIM_H

#include <stdint.h>

#include "tentou/damage.h"
#include "tentou/imu.h"
#include "tentou/scenario.h"

/* The links whose link_pos, link_rot and link_vel (a bit per link) the next tn_damage_record
 * of d reads at s (its floor forces current): the head's, and those of links touching for
 * the first time; what tn_imu_record of imu reads: its sites' links. A watcher of the lanes
 * copies only those out of them (lanes.h, tnl_watch.reads). */
uint64_t tni_damage_reads(const tn_damage *d, const tn_model *m, const tn_state *s);
uint64_t tni_imu_reads(const tn_imu *imu);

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
