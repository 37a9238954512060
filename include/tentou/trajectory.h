/* tentou: trajectory files -- one CSV row per recorded frame.
 *
 * Layout: comment lines first ("# tentou trajectory 1", "# body: PATH", optionally
 * "# ranges: PATH" and "# scenario: PATH"), then a header row
 *   time,root_x,root_y,root_z,root_qw,root_qx,root_qy,root_qz,<dof names>,<link>_x,<link>_y,<link>_z,...
 * and one row per frame, SI units, angles in radians (a fixed root has no root columns).
 * Link positions are the link origins (joint centres) in world, for plotting without a model. */
#ifndef TENTOU_TRAJECTORY_H
#define TENTOU_TRAJECTORY_H

#include <stdio.h>

#include "dynamics.h"

/* Bounds of a file the reader accepts: a line (its end of line included) and the whole file.
 * The widest row of the largest model is about 6 kB; ten minutes at 1 kHz of the 21-DOF body
 * is about 200 MB. */
#define TN_TRAJECTORY_MAX_LINE 65536
#define TN_TRAJECTORY_MAX_FILE (256L * 1024 * 1024)

#ifdef __cplusplus
extern "C" {
#endif

/* Paths recorded in a trajectory's header ("" when absent). */
typedef struct tn_trajectory_info {
    char body[512];
    char ranges[512];
    char scenario[512];
} tn_trajectory_info;

/* A trajectory being written; the file appears only when committed (tn_atomic_commit). */
typedef struct tn_trajectory_writer {
    tn_atomic_file out;  /* the temporary file beside the target; out.fp NULL when closed */
    long frames;         /* rows written */
} tn_trajectory_writer;

/* A loaded trajectory: nframe rows of time and q (nq each); owned, free with tn_trajectory_free. */
typedef struct tn_trajectory {
    int nframe;
    int nq;
    double *time;        /* (nframe) */
    double *q;           /* (nframe x nq) */
    tn_trajectory_info info;
} tn_trajectory;

/* Opens path for writing (through a temp file) and writes the header. info may be NULL. */
TN_API tn_status tn_trajectory_open(tn_trajectory_writer *w, const tn_model *m, const char *path,
                                    const tn_trajectory_info *info, tn_error *err);
/* Appends the state's time, q and link positions (needs tn_kinematics, as tn_step leaves it). */
TN_API tn_status tn_trajectory_append(tn_trajectory_writer *w, const tn_model *m, const tn_state *s,
                                      tn_error *err);
/* Puts the whole file in place atomically (tn_atomic_commit); on failure the target is left
 * as it was and no temporary file stays behind. */
TN_API tn_status tn_trajectory_commit(tn_trajectory_writer *w, tn_error *err);
/* Discards an unfinished trajectory (the temp file is removed); safe on a closed writer. */
TN_API void tn_trajectory_abort(tn_trajectory_writer *w);

/* Reads the header's recorded paths without a model. A line or a file over the bounds above is
 * refused (TN_ERR_PARSE) before it is read whole. */
TN_API tn_status tn_trajectory_read_info(const char *path, tn_trajectory_info *info,
                                         tn_error *err);
/* Loads a trajectory written for model m: the columns must match m's root and DOF names. */
TN_API tn_status tn_trajectory_load(tn_trajectory *t, const char *path, const tn_model *m,
                                    tn_error *err);
TN_API void tn_trajectory_free(tn_trajectory *t); /* frees the arrays; t may be NULL */

#ifdef __cplusplus
}
#endif
#endif
