/* tentou: BVH motion export, for animation tools (Blender's importer is the reference).
 *
 * Axes. BVH is y-up and the character faces +Z; tentou's world is z-up, x-forward, y-left.
 * The export maps every vector once:  BVH X = tentou y,  BVH Y = tentou z,  BVH Z = tentou x
 * (a proper rotation, so handedness is kept). Lengths are metres, angles degrees.
 *
 * Hierarchy. One node per link, named after the link, in depth-first order: the root link is
 * the ROOT with channels "Xposition Yposition Zposition Zrotation Xrotation Yrotation" and
 * OFFSET 0 0 0 (the position channels are absolute); every other link is a JOINT with the
 * three channels "Zrotation Xrotation Yrotation" whatever its DOF count (importers break on 1
 * or 2), OFFSET = the link's joint centre in the parent frame. A link without children ends in
 * an End Site at the centre of the far face of its contact box along the segment.
 *
 * Rotations. A node's channels are the Euler angles of the link's rotation relative to its
 * parent, R = Rz(a) Rx(b) Ry(c) in BVH axes (rotate about Z, then the new X, then the new Y),
 * so a node's world transform is M = M_parent T(OFFSET) Rz Rx Ry. Of the two Euler solutions,
 * a joint whose DOF axes come in Z, X, Y order in BVH axes (tentou X, Y, Z; every joint of
 * models/humanoid.yaml but the shoulders) gets its own DOF angles, past 90 and 180 degrees;
 * any other joint and the root get the solution nearest the previous frame, unwrapped across
 * +-180, so curves stay continuous (at the singularity, X = +-90, Y keeps its last value). */
#ifndef TENTOU_BVH_H
#define TENTOU_BVH_H

#include "dynamics.h"
#include "trajectory.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TN_BVH_DEFAULT_FPS 30.0 /* frames per second when the caller has no preference */
#define TN_BVH_MAX_FPS 10000.0  /* highest accepted frame rate */

/* Maps a tentou world vector (z-up, x-forward) to BVH axes (y-up, facing +Z); out may alias v. */
TN_API void tn_bvh_from_world(const double v[3], double out[3]);

/* The End Site of a leaf link in link coordinates (tentou axes, m): the centre of the box face
 * farthest from the joint; without a box, twice the centre of mass. Returns 1 when the link has
 * an End Site (it has no children), 0 otherwise (local is then left untouched). */
TN_API int tn_bvh_end_site(const tn_model *m, int link, double local[3]);

/* World positions of every link's BVH node (nlink x 3, BVH axes, m) for the pose q (nq), from
 * tentou's own kinematics: runs tn_kinematics on s (caller-owned scratch, its q is replaced). */
TN_API void tn_bvh_joint_positions(const tn_model *m, tn_state *s, const double *q,
                                   double (*pos)[3]);

/* The pose at time t interpolated from a trajectory: joint angles and root position linearly,
 * the root quaternion by slerp along the shorter arc; t is clamped to the recorded span. */
TN_API void tn_bvh_sample(const tn_model *m, const tn_trajectory *t, double time, double *q);

/* Frames a trajectory spanning [time[0], time[n-1]] gives at fps: 1 + floor(span * fps),
 * allowing 1e-9 s of rounding at the end. */
TN_API long tn_bvh_frame_count(const tn_trajectory *t, double fps);

/* Writes nframe poses (q: nframe x nq) with frame_time seconds apart as a BVH file at path,
 * atomically (a temp file beside it, then rename): on failure path is left as it was. */
TN_API tn_status tn_bvh_write_frames(const char *path, const tn_model *m, const double *q,
                                     long nframe, double frame_time, tn_error *err);

/* Writes the trajectory t (loaded for m) resampled at fps frames per second as a BVH file at
 * path, atomically. Checks that t matches m and that time increases; fps in (0, TN_BVH_MAX_FPS]. */
TN_API tn_status tn_bvh_write(const char *path, const tn_model *m, const tn_trajectory *t,
                              double fps, tn_error *err);

#ifdef __cplusplus
}
#endif
#endif
