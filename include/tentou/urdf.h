/* tentou: URDF import of a robot and export of a model, so that other tools (Pinocchio, MuJoCo, ROS) see the same body.
 *
 * Mapping. Every link becomes a URDF link with an inertial (mass, centre of mass, inertia about
 * the centre of mass in link axes) and its contact geometries as visual and collision
 * geometry (a capsule, which URDF lacks, as its cylinder, which tn_urdf_load reads back as
 * the same capsule). Every DOF becomes one revolute joint named after the DOF, about
 * tn_model_dof_axis (dof_sign * dof_dir: a unit X, Y or Z, or a tilted direction), with limits from dof_range. A joint of n > 1 DOFs becomes a chain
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

/* ---- import ---- */

/* What an import merged and approximated, for the caller to tell the user. */
typedef struct tn_urdf_import {
    int merged;      /* fixed joints whose child was merged into its parent */
    int prismatic;   /* prismatic joints (sliding DOFs) */
    int boxes;       /* box collision geometries, kept exactly */
    int spheres;     /* sphere collision geometries, kept exactly */
    int cylinders;   /* cylinders, each approximated by the capsule of its radius and length */
    int meshes;      /* meshes, each approximated by its bounding box */
    int bounded_mass;    /* links whose mass was raised to tn_urdf_bounds.mass */
    int bounded_inertia; /* links with a principal inertia raised to tn_urdf_bounds.inertia */
    unsigned char bounded[TN_MAX_LINKS]; /* per tentou link: 1 its mass raised, 2 its inertia,
                                          * 3 both, 0 neither */
    char note[400];  /* all of it in one sentence, e.g. "3 fixed joints merged into their
                      * parents; 12 meshes approximated by their bounding boxes" */
} tn_urdf_import;

/* Lower bounds on every link's mass properties, as MuJoCo's <compiler boundmass="..."
 * boundinertia="..."> bounds every body's: many robot files have massless moving links (the
 * dummy links between the joints of a wrist or a finger), whose mass matrix is singular, and
 * tn_model_finish refuses them. Each tentou link (its fixed children merged in, the root too)
 * lighter than mass gets mass, at its centre of mass (a massless link's: its origin); each of
 * its principal moments of inertia about the centre of mass below inertia is raised to it,
 * the principal axes kept. 0 bounds nothing; a link at or above both is left exactly as read. */
typedef struct tn_urdf_bounds {
    double mass;    /* kg, >= 0 */
    double inertia; /* kg m^2, >= 0 */
} tn_urdf_bounds;

/* Reads the URDF at path into m (finished, floating root = the URDF's root link) and applies
 * the range table ranges_path (may be NULL). Mapping: every link below a revolute,
 * continuous or prismatic joint becomes a tentou link with one DOF named after the joint (a
 * prismatic one slides: TN_JOINT_PRISMATIC); a fixed joint's child is merged into its parent
 * (masses, centres of mass and inertias combined exactly, its collision geometry carried
 * over). tentou's link frames are the URDF's turned to the root's axes at the zero pose, and so is
 * every joint axis: one within 1e-10 of the root's X, Y or Z axis becomes that axis, any other
 * a TN_AXIS_TILTED DOF about (or along) its unit vector (dof_dir); q is the URDF's joint angle
 * or slide. Joint limits give the range (a continuous joint gets
 * [-pi, pi]; a prismatic one's are metres), the start is 0 clamped into it, effort gives
 * dof_torque_limit (N m, or N for a slide), <dynamics damping> the joint friction; limit
 * springs are 0. Each <collision> becomes a contact geometry of its link: a box (turned as
 * the URDF turns it) and a sphere exactly, a cylinder as the capsule of the same radius and
 * length (the cylinder capped by two half spheres), a mesh (STL, OBJ or Collada, package://
 * names looked up at and above the URDF's folder) as its bounding box in the link's axes; info
 * (may be NULL) counts what was merged and approximated. Errors name the file, line and
 * column of the element at fault; a model tn_model_finish refuses (e.g. a singular mass
 * matrix: massless links, see tn_urdf_load_bounded) names the file. On failure m is left
 * empty. */
TN_API tn_status tn_urdf_load(tn_model *m, const char *path, const char *ranges_path,
                              tn_urdf_import *info, tn_error *err);
/* tn_urdf_load with the links' masses and inertias bounded from below before the model is
 * finished (bounds may be NULL: none); info (may be NULL) says which links were raised.
 * Bounds that are negative or not finite are TN_ERR_ARG. */
TN_API tn_status tn_urdf_load_bounded(tn_model *m, const char *path, const char *ranges_path,
                                      const tn_urdf_bounds *bounds, tn_urdf_import *info,
                                      tn_error *err);

/* ---- export ---- */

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
