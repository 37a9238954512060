/* tentou: a scene description -- plain geometry a renderer draws, with no graphics in it.
 *
 * tn_scene_build turns a model and a state (after tn_kinematics) into boxes with world poses,
 * the floor and the centre of mass; the caller may add contact points with forces. A renderer
 * (the viewer's OpenGL module, or anything else) reads the struct and never the model. The
 * camera helpers frame a bounding box gathered over a whole trajectory, so a fall stays in view
 * from its first frame to its last. Nothing here allocates; every struct is caller-owned. */
#ifndef TENTOU_SCENE_H
#define TENTOU_SCENE_H

#include "dynamics.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TN_SCENE_MAX_CONTACTS 256 /* contact points one scene holds (8 corners per link) */

/* One contact geometry in world coordinates, with the box around it. */
typedef struct tn_scene_box {
    int link;          /* link index in the model */
    double center[3];  /* box centre in world (m) */
    double rot[9];     /* box-to-world rotation, row-major (the geometry's axes) */
    double size[3];    /* full edge lengths along the box axes (m): a box's own, or the box
                        * around a sphere (radius size[0] / 2) or a capsule (radius size[0] / 2,
                        * segment size[2] - size[0] along the box's z) */
    float color[3];    /* RGB in [0, 1] */
    int type;          /* tn_geom_type: what to draw in that box (0, a box, when zeroed) */
} tn_scene_box;

/* A contact point with the force acting on the body there. */
typedef struct tn_scene_contact {
    int link;          /* link the force acts on */
    double point[3];   /* world point (m) */
    double force[3];   /* world force on the link (N) */
} tn_scene_contact;

typedef struct tn_scene {
    double time;                                  /* state time (s) */
    int nbox;                                     /* used entries of box */
    tn_scene_box box[TN_MAX_GEOMS];               /* the contact geometries, in order */
    int ncontact;                                 /* used entries of contact */
    tn_scene_contact contact[TN_SCENE_MAX_CONTACTS];
    double floor_height;                          /* floor plane z (m) */
    double floor_center[2];                       /* floor square centre, x y (m) */
    double floor_extent;                          /* half the floor square's edge (m) */
    double com[3];                                /* whole-body centre of mass in world (m) */
    double root_pos[3];                           /* root (pelvis) origin in world (m) */
} tn_scene;

/* An axis-aligned box in world coordinates; empty while lo > hi. */
typedef struct tn_bounds {
    double lo[3];      /* minimum corner (m) */
    double hi[3];      /* maximum corner (m) */
} tn_bounds;

/* A camera orbiting a target point: the eye sits at distance along (azimuth, elevation). */
typedef struct tn_camera {
    double target[3];  /* point looked at, world (m) */
    double distance;   /* eye to target (m), > 0 */
    double azimuth;    /* eye direction about world z from +x, counter-clockwise (rad) */
    double elevation;  /* eye height angle above the horizontal (rad) */
    double fovy;       /* vertical field of view (rad) */
} tn_camera;

/* The default colour of a link: warm for right-side links, cool for left, neutral otherwise,
 * judged from its name ("r_", "right", "l_", "left" prefixes); rgb gets 3 values in [0, 1]. */
TN_API void tn_scene_link_color(const tn_model *m, int link, float rgb[3]);

/* Fills sc from m and s (s must hold tn_kinematics of its q): the geometries with their types
 * and default colours, floor at m->opt.floor_height centred under the root, centre of mass,
 * no contacts. */
TN_API tn_status tn_scene_build(const tn_model *m, const tn_state *s, tn_scene *sc, tn_error *err);

/* Appends a contact point (world point, world force in N); TN_ERR_ARG when sc is full or the
 * link is out of range. */
TN_API tn_status tn_scene_add_contact(tn_scene *sc, int link, const double point[3],
                                      const double force[3], tn_error *err);

/* Recolours boxes by a per-link value (nlink entries, e.g. peak force in N): 0 is a cool grey,
 * vmax and above full red; vmax <= 0 leaves the colours as they are. */
TN_API void tn_scene_color_by_value(tn_scene *sc, const double *value, double vmax);

/* The 8 world corners of a box, corner k at signs (x, y, z) = bits (0, 1, 2) of k. */
TN_API void tn_scene_box_corners(const tn_scene_box *b, double corners[8][3]);

/* Empties b (lo = +inf, hi = -inf). */
TN_API void tn_bounds_reset(tn_bounds *b);
/* Grows b to hold the point p (m). */
TN_API void tn_bounds_add_point(tn_bounds *b, const double p[3]);
/* Grows b to hold every box corner of sc. */
TN_API void tn_bounds_add_scene(tn_bounds *b, const tn_scene *sc);
/* Grows b to hold every link box over nframe poses q (nframe x m->nq, row-major); s is scratch
 * that tn_kinematics overwrites. TN_ERR_ARG when q is NULL with nframe > 0. */
TN_API tn_status tn_bounds_add_trajectory(tn_bounds *b, const tn_model *m, tn_state *s,
                                          const double *q, int nframe, tn_error *err);

/* A camera that looks at the centre of b from (azimuth, elevation) and stands just far enough
 * for every corner of b to fit in a view of vertical field fovy (rad) and aspect width/height,
 * with margin (0.1 = 10 % of the view left free around the box). b must not be empty. */
TN_API tn_status tn_camera_frame(const tn_bounds *b, double fovy, double aspect, double azimuth,
                                 double elevation, double margin, tn_camera *cam, tn_error *err);
/* The eye position of cam in world coordinates (m). */
TN_API void tn_camera_eye(const tn_camera *cam, double eye[3]);

#ifdef __cplusplus
}
#endif
#endif
