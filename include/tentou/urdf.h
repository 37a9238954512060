/* tentou: URDF export of a model, so that other tools (Pinocchio, MuJoCo, ROS) see the same body.
 *
 * Mapping. Every link becomes a URDF link with an inertial (mass, centre of mass, inertia about
 * the centre of mass in link axes) and, when it has a contact box, the same box as visual and
 * collision geometry. Every DOF becomes one revolute joint named after the DOF, about
 * dof_sign * (unit X, Y or Z), with limits from dof_range. A joint of n > 1 DOFs becomes a chain
 * of n revolute joints through n - 1 massless intermediate links named "LINK__DOF" (the link
 * and the DOF that ends at it); only the first joint of the chain carries the offset, exactly
 * as tentou composes DOFs. The root link comes first. The root joint (floating or fixed) is not
 * written: a URDF has none, the reader adds it (e.g. Pinocchio's JointModelFreeFlyer).
 *
 * A <mujoco> element carries MuJoCo's compiler options (see TN_URDF_MUJOCO_BOUNDMASS); other
 * readers ignore it. Numbers are printed with %.17g so they read back to the same doubles
 * (under the C locale). */
#ifndef TENTOU_URDF_H
#define TENTOU_URDF_H

#include <stdio.h>

#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Joint velocity limit written for every DOF (rad/s): tentou itself has no velocity limit. */
#define TN_URDF_VELOCITY_LIMIT 100.0
/* Joint effort limit written for a DOF whose dof_torque_limit is 0, i.e. unbounded (N m). */
#define TN_URDF_EFFORT_UNBOUNDED 1e6

/* Lower bounds on body mass (kg) and principal inertia (kg m^2) written for MuJoCo's compiler,
 * which rejects moving bodies without mass: they lift only the massless intermediate links and
 * change the dynamics by less than 1e-10 relative for a human-sized body. */
#define TN_URDF_MUJOCO_BOUNDMASS 1e-12
#define TN_URDF_MUJOCO_BOUNDINERTIA 1e-14

/* Checks that m can be exported (names usable in URDF, no clash with intermediate links). */
TN_API tn_status tn_urdf_validate(const tn_model *m, tn_error *err);
/* Writes the URDF of m into buf (size bytes, NUL-terminated, truncated like snprintf; buf may
 * be NULL when size is 0) and returns the length it needs without the NUL; 0 when m fails
 * tn_urdf_validate. */
TN_API size_t tn_urdf_string(const tn_model *m, char *buf, size_t size);
/* Writes the URDF of m to the open stream f (owned by the caller). */
TN_API tn_status tn_urdf_fwrite(const tn_model *m, FILE *f, tn_error *err);
/* Writes the URDF of m to path atomically (a temporary file in the same directory, renamed). */
TN_API tn_status tn_urdf_write(const tn_model *m, const char *path, tn_error *err);

#ifdef __cplusplus
}
#endif
#endif
