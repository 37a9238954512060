/* The robot node behind `tentou bridge` (tnt_node): one simulation served over rosbridge.
 *   bridge_sim.c       the simulation: reset, one step, the loop that paces steps and network
 *   bridge_topics.c    topics: the robot description, the state out, /rosout, /joint_command in
 *   bridge_services.c  the /sim services, a table of name -> handler, and the registration
 * The network loop and the 1 kHz physics share one thread: free-running steps follow the wall
 * clock times the real-time factor, lockstep steps happen only inside /sim/step. */
#ifndef TENTOU_TOOLS_BRIDGE_NODE_H
#define TENTOU_TOOLS_BRIDGE_NODE_H

#include <signal.h>

#include "tools.h"
#include "tentou/bridge.h"

#define TNT_MAX_STEPS_PER_CALL 10000 /* about 0.2 s of computing: rosapi callers wait 3 s */

typedef struct tnt_node {
    tn_scenario *sc;              /* NULL for a bare body */
    tn_model model;
    tn_state *s;
    tn_control control;           /* what tn_step applies */
    int commanded;                /* 1 once a joint command replaced the scenario's control */
    double effort[TN_MAX_DOFS];   /* feed-forward torques of the commands (N m) */
    int npush;
    tn_push push[TN_MAX_PUSHES];  /* active pushes (scenario's and requested) */
    int lockstep;
    double rtf;                   /* real-time factor when free-running */
    double rate;                  /* state publish rate when free-running (Hz) */
    long step;                    /* steps since the last reset */
    int diverged;
    double start_height;          /* root height at the start, for the fall flag */
    unsigned seq;
    tn_bridge *b;
    tn_msg msg;                   /* scratch message */
    char *urdf;                   /* the robot description (owned) */
    double wall_ref, sim_ref;     /* free-running anchor */
} tnt_node;

/* the first joint velocity index: the DOFs follow the floating root's six */
static inline int tnt_node_joint0(const tn_model *m) { return m->nv - m->ndof; }

/* ---- bridge_sim.c ---- */
double tnt_node_now(void);                          /* monotonic wall clock (s) */
int tnt_node_fallen(const tnt_node *x);             /* the root below half its start height */
/* The scenario's start (or the body's rest pose, limp), pushes and commands cleared. */
tn_status tnt_node_reset(tnt_node *x, tn_error *err);
/* One step under the commands and active pushes; -1 once the state is non-finite. */
int tnt_node_step(tnt_node *x);
/* Serves and steps until *stop is set; 0 then, -1 (errno set) when poll(2) failed. */
int tnt_node_run(tnt_node *x, volatile sig_atomic_t *stop);

/* ---- bridge_topics.c ---- */
int tnt_node_publish_description(tnt_node *x);       /* /robot_description; -1: out of memory */
void tnt_node_publish_state(tnt_node *x);            /* /joint_states, /tf, /clock */
void tnt_node_rosout(tnt_node *x, int level, const char *text);
/* tn_bridge_publish_fn for /joint_command (user is the node) */
int tnt_node_on_publish(void *user, const char *topic, const tn_json *msg, char *error,
                        size_t size);

/* ---- bridge_services.c ---- */
/* tn_bridge_service_fn for the /sim services (user is the node) */
int tnt_node_on_service(void *user, const char *name, const tn_json *args, tn_jw *v,
                        char *error, size_t size);
/* Declares every topic, service and parameter the node serves; 0 on success. */
int tnt_node_register(tn_bridge *b, tn_error *err);

#endif
