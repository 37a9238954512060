/* Mesh files read for their extent only (internal): the URDF reader approximates a mesh by
 * the box that bounds its vertices. */
#ifndef TENTOU_IO_MESH_H
#define TENTOU_IO_MESH_H

#include "tentou/base.h"

/* Grows the box [lo, hi] by every vertex v of the STL (binary or ASCII), OBJ or Collada file
 * at path, mapped to R (scale .* v) + t (R row-major); a Collada vertex is first placed by its
 * file (collada.c). Streams the file: memory stays bounded. Refuses other formats and files
 * without vertices, naming the file, and bad ones at their line and column. */
tn_status tni_mesh_bounds(const char *path, const double scale[3], const double R[9],
                          const double t[3], double lo[3], double hi[3], tn_error *err);
/* The same for a Collada (.dae) file alone: its vertices where its scene places them, in
 * metres, Z up (collada.c). */
tn_status tni_collada_bounds(const char *path, const double scale[3], const double R[9],
                             const double t[3], double lo[3], double hi[3], tn_error *err);

#endif
