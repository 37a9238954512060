/* tentou: the model -- everything a simulation reads and never changes.
 *
 * A model is a tree of links rooted at link 0. Each other link hangs from its parent by one
 * joint of 1 to 3 DOFs, each turning about (revolute) or sliding along (prismatic) a unit axis
 * of the link's frame -- its X, Y or Z axis, or any other (tilted) direction --, composed in the
 * order they were added (the first is nearest the parent). At q = 0 every link frame is parallel to
 * the root frame; a joint's centre is the child's frame origin. The generalized coordinate of
 * a DOF is its anatomical angle: the joint rotates by dof_sign * q about dof_axis, so a range
 * table written in anatomical signs maps onto q directly.
 *
 * Build one with tn_model_init / tn_model_add_link / tn_model_add_dof / tn_model_finish, or
 * load one from YAML (tentou/loader.h). Arrays are named object_attribute; the comment gives
 * meaning, unit and shape. Only the first nlink / ndof rows are used. */
#ifndef TENTOU_MODEL_H
#define TENTOU_MODEL_H

#include "base.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The axis of a DOF: a coordinate axis, or TN_AXIS_TILTED for any other unit direction (then
 * dof_dir holds it). The coordinate axes take the engine's own shorter path. */
typedef enum tn_axis { TN_AXIS_X = 0, TN_AXIS_Y = 1, TN_AXIS_Z = 2, TN_AXIS_TILTED = 3 } tn_axis;
/* How a DOF moves its link: turning about its axis by dof_sign * q (rad), or sliding along it
 * by dof_sign * q (m). Any other value is an error (tn_model_finish). */
typedef enum tn_joint_type { TN_JOINT_REVOLUTE = 0, TN_JOINT_PRISMATIC = 1 } tn_joint_type;
typedef enum tn_integrator { TN_RK4 = 0, TN_SEMI_IMPLICIT = 1 } tn_integrator;
/* The shape of a contact geometry; any other value is an error (tn_model_finish). Against the
 * floor a geometry touches at its points: a box at its 8 corners, a sphere at its lowest
 * point, a capsule at the lowest points of the spheres that end its segment (2). */
typedef enum tn_geom_type {
    TN_GEOM_BOX = 0,     /* size: full edge lengths along the geometry's x, y, z (m) */
    TN_GEOM_SPHERE = 1,  /* size: radius, -, - (m) */
    TN_GEOM_CAPSULE = 2  /* size: radius, segment length along the geometry's z, - (m) */
} tn_geom_type;

/* Simulation options: how a step advances, and the floor it may hit. */
typedef struct tn_options {
    double timestep;       /* fixed step (s); default 0.001 */
    int integrator;        /* tn_integrator; default TN_RK4 */
    double gravity[3];     /* world gravity (m/s^2); default (0, 0, -9.81) */
    int floor_enabled;     /* 1: geometry points below floor_height are pushed up; default 0 */
    double floor_height;   /* floor plane z (m); default 0 */
    double floor_stiffness;/* per-point normal stiffness (N/m); default 5e4 */
    double floor_damping;  /* per-point normal damping (N s/m); default 150 */
    double floor_friction; /* Coulomb coefficient; default 0.8 */
    double floor_slip;     /* tangential speed at which friction saturates (m/s); default 0.01 */
} tn_options;

typedef struct tn_model {
    char name[TN_NAME_MAX];     /* model name */
    int floating;               /* 1: the root is free (position + unit quaternion); 0: fixed */
    int nlink;                  /* links, root included */
    int ndof;                   /* joint DOFs, root excluded */
    int nq;                     /* position coordinates: 7 * floating + ndof */
    int nv;                     /* velocity coordinates: 6 * floating + ndof */
    int nbody;                  /* internal bodies: 1 + ndof */
    double stature;             /* body height the model was scaled to (m), 0 if not scaled */
    double total_mass;          /* total mass (kg), computed by tn_model_finish */
    tn_options opt;             /* step and floor options */

    /* links (nlink) */
    char link_name[TN_MAX_LINKS][TN_NAME_MAX];  /* unique link names */
    char joint_name[TN_MAX_LINKS][TN_NAME_MAX]; /* the joint to the parent ("" for the root) */
    int link_parent[TN_MAX_LINKS];              /* parent link, -1 for the root; parent < child */
    double link_offset[TN_MAX_LINKS][3];        /* joint centre in the parent frame (m) */
    double link_mass[TN_MAX_LINKS];             /* mass (kg), >= 0 */
    double link_com[TN_MAX_LINKS][3];           /* centre of mass in the link frame (m) */
    double link_inertia[TN_MAX_LINKS][6];       /* about the CoM, link axes: xx yy zz xy xz yz (kg m^2) */
    double link_damage_weight[TN_MAX_LINKS];    /* w_i of the paper's damage sum (5.1); default 1 */
    int link_dof_adr[TN_MAX_LINKS];             /* first DOF of the link's joint */
    int link_dof_num[TN_MAX_LINKS];             /* DOFs of the link's joint: 0 (root) .. 3 */
    int link_body[TN_MAX_LINKS];                /* internal body that carries the link's mass */

    /* joint DOFs (ndof), grouped by link in link order */
    char dof_name[TN_MAX_DOFS][TN_NAME_MAX];    /* unique, e.g. "r_knee_y" */
    char dof_motion[TN_MAX_DOFS][TN_NAME_MAX];  /* anatomical meaning of +q, e.g. "flexion" */
    int dof_link[TN_MAX_DOFS];                  /* link whose joint this DOF belongs to */
    int dof_type[TN_MAX_DOFS];                  /* tn_joint_type: revolute or prismatic */
    int dof_axis[TN_MAX_DOFS];                  /* tn_axis in the link frame */
    double dof_dir[TN_MAX_DOFS][3];             /* its unit vector in the link frame (e_k for
                                                 * axis k, any unit vector when tilted) */
    double dof_sign[TN_MAX_DOFS];               /* +1 or -1: rotation = dof_sign * q about
                                                 * dof_dir (+1 when tilted) */
    double dof_range[TN_MAX_DOFS][2];           /* movable range [min, max] of q (rad) */
    double dof_start[TN_MAX_DOFS];              /* start pose (rad), inside the range */
    double dof_damping[TN_MAX_DOFS];            /* viscous friction inside the range (N m s/rad) */
    double dof_limit_stiffness[TN_MAX_DOFS];    /* restoring spring past a limit (N m/rad) */
    double dof_limit_damping[TN_MAX_DOFS];      /* restoring damper past a limit (N m s/rad) */
    double dof_torque_limit[TN_MAX_DOFS];       /* |actuator torque| bound (N m); 0 = none */

    /* contact geometries (ngeom), in the order added; a link may have none or several */
    int ngeom;
    int geom_type[TN_MAX_GEOMS];                /* tn_geom_type */
    int geom_link[TN_MAX_GEOMS];                /* the link it is fixed to */
    double geom_pos[TN_MAX_GEOMS][3];           /* its centre in the link frame (m) */
    double geom_rot[TN_MAX_GEOMS][9];           /* its axes in the link frame: geometry to link
                                                 * rotation, row-major (identity: the link's) */
    double geom_size[TN_MAX_GEOMS][3];          /* by type, see tn_geom_type (m) */
    /* derived by tn_model_finish */
    int geom_rotated[TN_MAX_GEOMS];             /* 0: geom_rot is exactly the identity */
    int geom_point_adr[TN_MAX_GEOMS];           /* its first contact point */
    int geom_point_num[TN_MAX_GEOMS];           /* its contact points: 8, 1 or 2 */
    int npoint;                                 /* contact points of all geometries */

    /* internal bodies (nbody), derived by tn_model_finish; body 0 is the root */
    int body_parent[TN_MAX_BODIES];             /* parent body, -1 for the root; parent < child */
    int body_link[TN_MAX_BODIES];               /* link the body belongs to */
    int body_type[TN_MAX_BODIES];               /* tn_joint_type of its DOF */
    int body_axis[TN_MAX_BODIES];               /* tn_axis of its DOF (unused for the root) */
    double body_dir[TN_MAX_BODIES][3];          /* its dof_dir */
    double body_sign[TN_MAX_BODIES];            /* its dof_sign */
    double body_offset[TN_MAX_BODIES][3];       /* origin in the parent body frame at q = 0 (m) */
    int body_shifted[TN_MAX_BODIES];            /* bit i set when its origin's coordinate i
                                                 * in the parent frame may not be 0 (its
                                                 * body_offset's, or a slide's); 0 at its
                                                 * parent's origin */
    double body_mass[TN_MAX_BODIES];            /* mass (kg); 0 for bodies inside a joint */
    double body_h[TN_MAX_BODIES][3];            /* first moment m * c (kg m) */
    double body_I[TN_MAX_BODIES][6];            /* rotational inertia about the body origin */
    double body_inertia[TN_MAX_BODIES][21];     /* spatial inertia blocks [A B; B^T C] (internal) */
    int body_inertia_mark[TN_MAX_BODIES];       /* which of body_inertia's numbers may not be
                                                 * 0: a pattern of lib/engine/stage_spatial.h
                                                 * (internal) */
} tn_model;

/* Fills m with an empty model: a floating root is added later by the first tn_model_add_link. */
TN_API void tn_model_init(tn_model *m, const char *name, int floating);
/* The same in memory of its own (a model is tens of KB), to build or load into; on failure
 * *out is NULL and err says why. Free it with tn_model_free (NULL is fine). */
TN_API tn_status tn_model_new(tn_model **out, const char *name, int floating, tn_error *err);
TN_API void tn_model_free(tn_model *m);
/* Default options (documented in tn_options). */
TN_API tn_options tn_options_default(void);
/* Appends a link; parent is -1 for the first link (the root) only. Returns its index or -1. */
TN_API int tn_model_add_link(tn_model *m, const char *name, int parent, const char *joint,
                             const double offset[3], double mass, const double com[3],
                             const double inertia[6], tn_error *err);
/* Appends a revolute DOF to the joint of the most recently added link. Returns its index or
 * -1. */
TN_API int tn_model_add_dof(tn_model *m, const char *name, tn_axis axis, double sign,
                            const char *motion, tn_error *err);
/* The same for a DOF of any type (revolute or prismatic); a prismatic DOF's range defaults
 * to [-1, 1] m. */
TN_API int tn_model_add_joint_dof(tn_model *m, const char *name, tn_joint_type type,
                                  tn_axis axis, double sign, const char *motion, tn_error *err);
/* Appends a contact geometry of the given type to link `link`: centre pos and axes rot (row-
 * major geometry-to-link rotation, NULL for the link's own) in the link frame, size by type
 * (tn_geom_type). Returns its index or -1. */
TN_API int tn_model_add_geom(tn_model *m, int link, tn_geom_type type, const double pos[3],
                             const double rot[9], const double size[3], tn_error *err);

/* The same about or along any direction axis (of the link frame, so of the root frame at the
 * zero pose; normalized here, finite and non-zero): a direction exactly along +-X, Y or Z
 * becomes that coordinate axis with its sign, any other a TN_AXIS_TILTED DOF of sign +1. */
TN_API int tn_model_add_dof_along(tn_model *m, const char *name, tn_joint_type type,
                                  const double axis[3], const char *motion, tn_error *err);
/* Validates m and derives the internal bodies and totals; call it once after building. A
 * model whose mass matrix is singular at the zero pose (a link and those below it without mass
 * or without inertia about a DOF's axis, as a robot file's dummy links often are) is refused
 * (TN_ERR_MODEL), naming the first DOF whose Cholesky pivot, root first, vanishes and why. */
TN_API tn_status tn_model_finish(tn_model *m, tn_error *err);

/* What one unit of DOF dof's value in a file is in the model's units: pi / 180 for a
 * revolute DOF (files give angles in degrees, the model radians), 1 for a prismatic one
 * (metres in both). */
TN_API double tn_model_dof_unit(const tn_model *m, int dof);
/* The box around link l's geometries in its own axes: centre and full edges (all 0 when it has
 * none). A link with one box that is not rotated gets that box exactly. */
TN_API void tn_model_link_bounds(const tn_model *m, int l, double center[3], double size[3]);

/* DOF dof's signed axis dof_sign * dof_dir (a positive q turns right-handed about it, or
 * slides along it), with +0 for its zero components: what the URDF and MJCF writers write. */
TN_API void tn_model_dof_axis(const tn_model *m, int dof, double v[3]);
TN_API int tn_model_link_index(const tn_model *m, const char *name); /* -1 when absent */
TN_API int tn_model_dof_index(const tn_model *m, const char *name);  /* -1 when absent */
/* Writes the start pose (root at rest at the origin, DOFs at dof_start) into q (nq). */
TN_API void tn_model_start_q(const tn_model *m, double *q);

#ifdef __cplusplus
}
#endif
#endif
