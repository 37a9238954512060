/* tentou: MJCF export of a model (and of a scenario's floor, stance and reflex), so that MuJoCo
 * steps the same falling body.
 *
 * Mapping. Every link becomes one MuJoCo body nested under its parent at link_offset, with the
 * link's inertial (mass, centre of mass, full inertia about it) and its contact geometries
 * (box, sphere, capsule: MuJoCo's own shapes); every DOF
 * becomes one hinge joint of that body, named after the DOF, about tn_model_dof_axis
 * (dof_sign * dof_dir).
 * MuJoCo composes the joints of one body in the order they are listed, each about the frame the
 * ones before it turned, exactly as tentou composes DOFs, so a joint of several DOFs needs no
 * in-between bodies. The root gets a free joint named "root" when the model is floating.
 * Coordinates: MuJoCo's qpos equals tentou's q (position, quaternion w x y z, DOFs in order);
 * its free-joint qvel has the linear velocity in world axes where tentou has it in the root
 * frame (tentou/dynamics.h).
 *
 * Contacts: the links' boxes touch the floor plane only (contype 2, conaffinity 1 on links;
 * contype 1, conaffinity 2 on the floor), never each other, as in tentou. MuJoCo's contact is
 * its own soft-constraint model, not tentou's corner springs: falls agree in shape, not in
 * numbers. Joint ranges become MuJoCo limit constraints (not tentou's restoring springs);
 * dof_damping becomes joint damping.
 *
 * With a scenario: the options (timestep, RK4 or Euler, gravity), the floor's height and
 * friction, a keyframe "stance" holding the settled start (qpos, and ctrl = the reflex
 * targets), one position actuator per DOF with the reflex gains kp, kv and dof_torque_limit
 * as its force range (the reflex from its onset; the standing gains before an onset > 0 are not
 * expressible in a fixed actuator, and the file says so), and each push as a site "pushN" on
 * its link with a custom numeric "pushN" = [fx fy fz start duration] (world force, s). */
#ifndef TENTOU_MJCF_H
#define TENTOU_MJCF_H

#include <stdio.h>

#include "scenario.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Writes the MJCF of m to the open stream f; sc (may be NULL) adds its floor, options, stance
 * keyframe, reflex actuators and pushes, and must then hold m as sc->model. */
TN_API tn_status tn_mjcf_fwrite(const tn_model *m, const tn_scenario *sc, FILE *f,
                                tn_error *err);
/* The same, written to path atomically. */
TN_API tn_status tn_mjcf_write(const tn_model *m, const tn_scenario *sc, const char *path,
                               tn_error *err);

#ifdef __cplusplus
}
#endif
#endif
