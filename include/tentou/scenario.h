/* tentou: scenarios and episodes -- the paper's experiment as data, and the loop that runs it.
 *
 * A scenario names a body (or a robot's URDF) and a range table, sets the floor, the step and the integrator, the
 * push, the reaction (standing gains, onset, reflex damping), the damage weights, the feet the
 * body stands on, how long to run and when to stop early. Schema: docs/scenario-format.md. */
#ifndef TENTOU_SCENARIO_H
#define TENTOU_SCENARIO_H

#include "damage.h"
#include "dynamics.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct tn_scenario {
    char path[512];            /* the scenario file */
    char body_path[512];       /* the body file or robot URDF, resolved against the scenario's
                                * folder */
    char body_note[400];       /* what reading a URDF merged and approximated (tentou/urdf.h:
                                * tn_urdf_import), "" for a body file: for the user's eyes */
    char ranges_path[512];     /* the range table, "" for the body's own */
    tn_model model;            /* body + ranges + the scenario's options and damage weights */
    double duration;           /* longest simulated time (s) */
    int npush;                 /* used entries of push */
    tn_push push[TN_MAX_PUSHES];
    tn_control control;        /* standing gains, onset, reflex gains; stand_target and the
                                * reflex targets = the stance (start_dof) */
    double record_rate;        /* trajectory frames per second */
    double rest_speed;         /* early stop when every link is slower than this (m/s) ... */
    double rest_time;          /* ... for this long (s) after the pushes; 0: never stop early */
    int head_link;             /* link for HIC, -1 none */
    int feet[2];               /* links the body stands on (-1: none, just dropped to the floor) */
    int balance_dofs[2];       /* DOFs adjusted so the centre of mass is over the feet, -1 none */
    double com_ahead;          /* balanced stance: CoM this far in front of the ankles (m) */
    /* the stance: the range table's start angles, the balance DOFs as tn_scenario_prepare
     * balances them, and the root pitch that keeps the feet level */
    double start_dof[TN_MAX_DOFS];
    double start_pitch;
    /* the settled start: the stance at rest on the floor under its standing gains (set by
     * tn_scenario_prepare), so that an episode starts in static equilibrium */
    int settled;
    double start_q[TN_MAX_NQ];
    double start_anchor[TN_MAX_CONTACT_POINTS][2]; /* per geometry point (tn_state) */
    unsigned char start_stuck[TN_MAX_CONTACT_POINTS];
    double reflex_kp_range[2]; /* evolution bounds of the reflex stiffness (N m/rad) */
    double reflex_kv;          /* reflex damping for every DOF (N m s/rad) */
} tn_scenario;

/* Why an episode ended. */
typedef enum tn_episode_end {
    TN_END_DURATION = 0,  /* ran the whole duration */
    TN_END_REST = 1,      /* the body came to rest */
    TN_END_CALLER = 2     /* the frame callback asked to stop */
} tn_episode_end;

/* Called at the record rate (and for the first and last state); nonzero stops the episode. */
typedef int (*tn_frame_fn)(const tn_model *m, const tn_state *s, void *user);

/* An empty scenario in memory of its own (a scenario is tens of KB), to load into; on
 * failure *out is NULL and err says why. Free it with tn_scenario_free (NULL is fine). */
TN_API tn_status tn_scenario_new(tn_scenario **out, tn_error *err);
TN_API void tn_scenario_free(tn_scenario *sc);

/* Reads and validates a scenario file; ranges_path (may be NULL) overrides the scenario's
 * range table. It does not simulate: the stance is the range table's until tn_scenario_prepare. */
TN_API tn_status tn_scenario_load(tn_scenario *sc, const char *path, const char *ranges_path,
                                  tn_error *err);
/* Prepares a loaded scenario for its episodes: balances the stance (start_dof, start_pitch: the
 * feet level, the centre of mass over their middle; control's stand_target and reflex targets
 * follow it), checks that the step can integrate every gain and the floor, and, with the floor
 * on, settles the stance at rest on the floor (start_q). The model is left as it was. Call it
 * after tn_scenario_load and before loading a keyframe into sc->control; again, it gives the
 * same start. */
TN_API tn_status tn_scenario_prepare(tn_scenario *sc, tn_error *err);

/* Loads a keyframe file (per-DOF reflex kp and target angle) into c, over its current values. */
TN_API tn_status tn_keyframe_load(tn_control *c, const tn_model *m, const char *path,
                                  tn_error *err);
/* Writes c's reflex kp and targets as a keyframe file, atomically. */
TN_API tn_status tn_keyframe_write(const tn_control *c, const tn_model *m, const char *path,
                                   const char *comment, tn_error *err);

/* Puts s at the scenario's start: the stance of the range table, balanced over the feet when
 * the scenario names them, resting on the floor, at rest, time 0. */
TN_API tn_status tn_scenario_start(const tn_scenario *sc, tn_state *s, tn_error *err);

/* Runs one episode from s (normally fresh from tn_scenario_start) under control c (NULL: the
 * scenario's), recording damage into d (may be NULL) and frames through frame (may be NULL).
 * Returns TN_ERR_NONFINITE if the simulation blew up; *end (may be NULL) says why it ended. */
TN_API tn_status tn_episode_run(const tn_scenario *sc, const tn_control *c, tn_state *s,
                                tn_damage *d, tn_frame_fn frame, void *user, tn_episode_end *end);

#ifdef __cplusplus
}
#endif
#endif
