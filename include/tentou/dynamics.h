/* tentou: the state of a simulation, its kinematics, dynamics and the fixed step.
 *
 * Coordinates. With a floating root, q = [p(3), quat(4: w x y z), joint angles (ndof)] and
 * v = [linear velocity of the root origin (3), angular velocity (3), joint rates (ndof)], both
 * root velocities expressed in the root frame (Pinocchio's free-flyer convention). The matching
 * generalized force is [force (3), torque (3), joint torques] in the root frame. A fixed root
 * has no root coordinates. World frame: SI units, z up, x forward.
 *
 * Every function takes (const tn_model *, tn_state *): one model drives many states. None of
 * them allocates, prints or exits. */
#ifndef TENTOU_DYNAMICS_H
#define TENTOU_DYNAMICS_H

#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A force on a link: applied at a world point, in world axes, for one step. */
typedef struct tn_link_force {
    int link;          /* link index */
    double point[3];   /* world point the force acts at (m) */
    double force[3];   /* world force (N) */
} tn_link_force;

#define TN_MAX_LINK_FORCES 16
#define TN_MAX_PUSHES 4
#define TN_BOX_CORNERS 8 /* the contact points of a box */

/* One geometry point pressed into the floor (as an entry of MuJoCo's contact array). */
typedef struct tn_contact {
    int geom;          /* the model's contact geometry */
    int point;         /* its point: a box's corner k (bit a set: the + half edge along the
                        * box's axis a), 0 for a sphere, a capsule's end 0 (-z) or 1 (+z) */
    double pos[3];     /* where it is, world (m) */
    double depth;      /* how far below the floor (m), > 0 */
    double force[3];   /* the floor's force on it, world (N); its z is > 0 */
} tn_contact;

/* A push: a world force at a point fixed on a link, during a time window. It acts on every
 * step whose start time lies in [start, start + duration), so its impulse is exactly
 * force * duration when the window is a whole number of steps. */
typedef struct tn_push {
    int link;          /* link pushed */
    double point[3];   /* point of application in the link frame (m) */
    double force[3];   /* world force (N) */
    double start;      /* s */
    double duration;   /* s */
} tn_push;

/* PD control toward one keyframe (the paper's 4.1): tau = kp (target - q) + kv (target_vel - qd)
 * per DOF, bounded by dof_torque_limit. Before onset the body holds its stance (stand_target)
 * with the standing gains. */
typedef struct tn_control {
    double onset;                     /* reaction time (s) */
    double stand_kp[TN_MAX_DOFS];     /* holding stiffness before the onset (N m/rad) */
    double stand_kv[TN_MAX_DOFS];     /* holding damping before the onset (N m s/rad) */
    double stand_target[TN_MAX_DOFS]; /* the stance held before the onset (rad) */
    double kp[TN_MAX_DOFS];           /* reflex stiffness (N m/rad) */
    double kv[TN_MAX_DOFS];           /* reflex damping (N m s/rad) */
    double target[TN_MAX_DOFS];       /* reflex keyframe angles (rad) */
    double target_vel[TN_MAX_DOFS];   /* reflex keyframe rates (rad/s) */
} tn_control;

/* What the caller applies during one step. tau and force are held constant across the RK4
 * stages; the control is evaluated at every stage. */
typedef struct tn_input {
    double tau[TN_MAX_NV];                       /* generalized forces (nv), see above */
    int nforce;                                  /* used entries of force */
    tn_link_force force[TN_MAX_LINK_FORCES];     /* point forces on links */
    int npush;                                   /* used entries of push */
    tn_push push[TN_MAX_PUSHES];                 /* time-windowed pushes */
    const tn_control *control;                   /* PD control, NULL for none (not owned) */
} tn_input;

typedef struct tn_state {
    double time;                    /* simulated time (s) */
    double q[TN_MAX_NQ];            /* positions (nq) */
    double v[TN_MAX_NV];            /* velocities (nv) */
    double qacc[TN_MAX_NV];         /* accelerations of the last dynamics evaluation (nv) */

    /* forces of the current evaluation, rebuilt at every stage */
    double qfrc[TN_MAX_NV];         /* generalized forces (nv) */
    double xfrc[TN_MAX_LINKS][6];   /* world force (3) and torque about the link origin (3) */

    /* floor contact: the contacts of the last completed step (evaluated at its end state), and
     * the friction anchors carried from step to step, one per point of the model's contact
     * geometries (point k of geometry g is entry geom_point_adr[g] + k) */
    int ncontact;                   /* used entries of contact */
    tn_contact contact[TN_MAX_CONTACT_POINTS]; /* in geometry order, then point order */
    double contact_anchor[TN_MAX_CONTACT_POINTS][2]; /* stick point (x, y) on the floor */
    unsigned char contact_stuck[TN_MAX_CONTACT_POINTS]; /* 1: the anchor holds */
    double link_floor_force[TN_MAX_LINKS][3];             /* total floor force per link (N) */
    double qfrc_passive[TN_MAX_NV];  /* joint friction and limit torques of the last evaluation */
    double qfrc_control[TN_MAX_NV];  /* PD torques of the last evaluation */

    /* kinematics, written by tn_kinematics */
    double link_pos[TN_MAX_LINKS][3];   /* link origin (joint centre) in world (m) */
    double link_rot[TN_MAX_LINKS][9];   /* link-to-world rotation, row-major */
    double link_vel[TN_MAX_LINKS][6];   /* world linear velocity of the origin (3), angular (3) */

    /* scratch of the algorithms (private: layout may change) */
    struct {
        struct { /* a body's numbers together (fewer loads and address sums than an array
                    of bodies a number: the same sums, 7 % of a lane step) */
            double IA[21];   /* articulated inertia, packed symmetric 6x6 */
            double pA[6];    /* articulated bias force */
            double U[6], D, u; /* ABA's IA S, S^T U and tau - S^T pA */
            double c[6];     /* velocity-product acceleration */
            double cs[2];    /* cosine and sine of the body's joint angle */
            double r[3];     /* body origin in the parent frame */
            double acc[6];   /* spatial acceleration */
            double vel[6];   /* spatial velocity [w; v], body coordinates */
            double R[9];     /* body-to-world rotation */
            double p[3];     /* body origin in world */
            double f[6];     /* spatial force (RNEA) */
            double fext[6];  /* external spatial force, body coordinates */
        } body[TN_MAX_BODIES];
        double kq[TN_MAX_NQ];           /* RK4: the last stage's q rate (its v rate is qacc) */
        double sq[TN_MAX_NQ], sv[TN_MAX_NV]; /* RK4: their weighted sums */
        double q0[TN_MAX_NQ], v0[TN_MAX_NV];
        double step_start;              /* time at the start of the step being taken */
        double point_pos[TN_MAX_CONTACT_POINTS][3]; /* each geometry point in world, and ... */
        double point_fz[TN_MAX_CONTACT_POINTS];     /* ... its normal force (0: not touching) */
        double kin_q[TN_MAX_NQ], kin_v[TN_MAX_NV]; /* q, v of the kinematics a step ended on */
        const struct tn_model *kin_model; /* ... and its model; NULL: none */
    } work;
} tn_state;

/* ---- state ---- */
/* allocates a state at the start pose; NULL on failure */
TN_API tn_state *tn_state_new(const tn_model *m);
TN_API void tn_state_free(tn_state *s);           /* frees s; s may be NULL */
TN_API void tn_state_reset(const tn_model *m, tn_state *s); /* start pose, at rest, time 0 */
TN_API void tn_input_clear(tn_input *in);         /* zero torques, no forces */

/* ---- kinematics ---- */
/* Link poses and velocities (link_pos, link_rot, link_vel) from s->q and s->v. */
TN_API void tn_kinematics(const tn_model *m, tn_state *s);
/* A point given in link coordinates, in world coordinates (needs tn_kinematics). */
TN_API void tn_point_world(const tn_model *m, const tn_state *s, int link, const double local[3],
                           double world[3]);
/* World velocity of a point fixed on a link, given in world coordinates (needs tn_kinematics). */
TN_API void tn_point_velocity(const tn_model *m, const tn_state *s, int link, const double world[3],
                              double vel[3]);
/* Whole-body centre of mass in world (needs tn_kinematics). */
TN_API void tn_com(const tn_model *m, const tn_state *s, double com[3]);

/* ---- dynamics on s->q, s->v (each runs tn_kinematics itself) ---- */
/* Forward dynamics by the articulated-body algorithm: qacc from tau (nv, may be NULL) and
 * link forces xfrc (nlink x 6 in the layout of tn_state.xfrc, may be NULL). */
TN_API void tn_aba(const tn_model *m, tn_state *s, const double *tau, const double (*xfrc)[6],
                   double *qacc);
/* Inverse dynamics by the recursive Newton-Euler algorithm: tau (nv) for qacc (nv). */
TN_API void tn_rnea(const tn_model *m, tn_state *s, const double *qacc, const double (*xfrc)[6],
                    double *tau);
/* Joint-space mass matrix by the composite-rigid-body algorithm, M (nv x nv, row-major). */
TN_API void tn_crba(const tn_model *m, tn_state *s, double *M);
/* Kinetic and potential energy (J); either pointer may be NULL. */
TN_API void tn_energy(const tn_model *m, tn_state *s, double *kinetic, double *potential);
/* Linear momentum (kg m/s) and angular momentum about the world origin (kg m^2/s), world axes. */
TN_API void tn_momentum(const tn_model *m, tn_state *s, double linear[3], double angular[3]);

/* ---- integration ---- */
/* q_out = q advanced along velocity v for dt (quaternion renormalized); q_out may alias q. */
TN_API void tn_integrate_q(const tn_model *m, const double *q, const double *v, double dt,
                           double *q_out);
/* Time derivative of q (nq) for velocity v: the root's position and quaternion rates. */
TN_API void tn_q_rate(const tn_model *m, const double *q, const double *v, double *qdot);

/* ---- forces (each needs tn_kinematics for the current q, v) ---- */
/* Joint passive torques (nv): viscous friction inside the range (the paper's 3.4), a restoring
 * spring-damper past a limit (3.5). Root entries are zero. */
TN_API void tn_passive_torques(const tn_model *m, const tn_state *s, double *tau);
/* PD torques (nv) at time t, bounded by dof_torque_limit. */
TN_API void tn_control_torques(const tn_model *m, const tn_state *s, const tn_control *c, double t,
                               double *tau);
/* Floor forces at every geometry point below the floor (the paper's 3.6): a one-sided
 * spring-damper normal force plus Coulomb friction (a stick spring at the anchor, sliding past
 * mu * normal). Writes the contact list (ncontact, contact) and link_floor_force of s; returns
 * the number of points touching. A no-op returning 0 (no contacts) unless
 * m->opt.floor_enabled. */
TN_API int tn_contact_forces(const tn_model *m, tn_state *s);
/* Fills a control that holds the model's start pose (standing gains kp, kv on every DOF) and
 * reacts with the same gains toward it: a neutral controller to start from. */
TN_API void tn_control_hold(const tn_model *m, tn_control *c, double kp, double kv);

/* Advances s by m->opt.timestep with m->opt.integrator. in may be NULL (no inputs). On a
 * non-finite result it returns TN_ERR_NONFINITE and leaves s as it was. Never allocates. */
TN_API tn_status tn_step(const tn_model *m, const tn_input *in, tn_state *s);

#ifdef __cplusplus
}
#endif
#endif
