/* tentou: loading a model from YAML -- a body file and an optional range table.
 *
 * A body file describes links, joints and DOFs, scaled from stature, body mass and sex by
 * segment fractions (de Leva 1996 in models/humanoid.yaml); a range table gives every DOF its
 * movable range and start angle for one age group (models/ranges/). Both schemas are in
 * docs/model-format.md. Angles are degrees in the files and radians in the model. Errors carry
 * the file, 1-based line and column, and one sentence; print them with tn_error_format. */
#ifndef TENTOU_LOADER_H
#define TENTOU_LOADER_H

#include <stdio.h>

#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Loads the body file body_path into m (a path ending in ".urdf" is a robot, read by
 * tn_urdf_load in tentou/urdf.h), applies the range table ranges_path (NULL: the
 * body's own ranges and start angles) and finishes the model (tn_model_finish). m is
 * caller-owned; on failure it is left empty (tn_model_init with name "", no links) and err
 * (may be NULL) says why: TN_ERR_IO, TN_ERR_PARSE, TN_ERR_SCHEMA or TN_ERR_MODEL. */
TN_API tn_status tn_model_load(tn_model *m, const char *body_path, const char *ranges_path,
                               tn_error *err);

/* A subject to scale a body file to: stature (m) and body mass (kg) replace the file's when
 * positive (0 keeps the file's); sex is 0 male, 1 female, -1 the file's. The segment fractions
 * (de Leva 1996 in models/humanoid.yaml) stay those of the file. */
typedef struct tn_body_size {
    double stature;
    double mass;
    int sex;
} tn_body_size;

/* tn_model_load for another subject: size (NULL: the file's) scales the same body file. */
TN_API tn_status tn_model_load_sized(tn_model *m, const char *body_path,
                                     const char *ranges_path, const tn_body_size *size,
                                     tn_error *err);

/* Writes to the open stream f the body file body_path for the subject size (NULL: the
 * file's): its text as it is, comments included, but for the top-level stature, mass and sex
 * that size replaces (as tn_model_load_sized replaces them), under a first comment line naming
 * the file and the subject. Numbers are written in the fewest digits that read back to the
 * same doubles, so tn_model_load of the written file builds, bit for bit, the model that
 * tn_model_load_sized(body_path, ranges, size) builds: the file of a scaled body that other
 * programs (tentou-view, tentou bvh, Python) load as any body file. body_path must load for
 * size (the errors are tn_model_load_sized's; a URDF cannot be scaled), and each replaced value
 * must be a plain or quoted scalar (TN_ERR_PARSE at its line otherwise). */
TN_API tn_status tn_body_fwrite_sized(const char *body_path, const tn_body_size *size, FILE *f,
                                      tn_error *err);
/* The same into path, atomically (tn_atomic_open / tn_atomic_commit). */
TN_API tn_status tn_body_write_sized(const char *body_path, const tn_body_size *size,
                                     const char *path, tn_error *err);

/* Applies the range table ranges_path to the finished model m: every DOF's [min, max] and
 * start angle (degrees in the file). The table must name exactly the DOFs of m, each start
 * inside its range. On failure m is unchanged and err (may be NULL) says why. */
TN_API tn_status tn_model_apply_ranges(tn_model *m, const char *ranges_path, tn_error *err);

#ifdef __cplusplus
}
#endif
#endif
