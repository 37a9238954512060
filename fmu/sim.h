/* The fall an FMU runs, and its variables -- shared by the FMU itself (fmu/fmu.c) and by
 * `tentou fmu`, which writes the same variables into the modelDescription.xml. One list, so
 * the value references of the description and of the binary cannot disagree. Prefix tnf_.
 *
 * Variables, in value-reference order (each DOF in the model's order):
 *   outputs     root.x root.y root.z root.qw root.qx root.qy root.qz, q.<dof>,
 *               head_height (when the scenario names a head), damage
 *   inputs      tau.<dof>: joint torques added to the PD torques (N m), 0 by default
 *   parameters  push.fx push.fy push.fz push.start push.duration (the scenario's first push,
 *               when it has one; fixed), reflex.onset, reflex.kp.<dof>, reflex.kv.<dof>,
 *               reflex.target.<dof> (tunable: they may change between steps) */
#ifndef TENTOU_FMU_SIM_H
#define TENTOU_FMU_SIM_H

#include <tentou.h>

#define TNF_MAX_VARS (16 + 5 * TN_MAX_DOFS)

typedef enum tnf_causality { TNF_OUTPUT, TNF_INPUT, TNF_PARAMETER } tnf_causality;

typedef struct tnf_var {
    char name[64];
    tnf_causality causality;
    int tunable;             /* parameters: may change after initialization */
    const char *unit;        /* one of tnf_units */
    const char *description;
    double *slot;            /* where the value lives in the tnf_sim */
} tnf_var;

/* the units the variables use, with their SI base-unit exponents (kg, m, s, rad) */
typedef struct tnf_unit {
    const char *name;
    int kg, m, s, rad;
} tnf_unit;
extern const tnf_unit tnf_units[];

typedef struct tnf_sim {
    tn_scenario sc;
    tn_state *s;
    tn_damage d;
    tn_control c;              /* the PD control, its gains and targets the parameters */
    tn_input in;               /* the pushes (parameters) and the torques of the step */
    double tau[TN_MAX_DOFS];   /* the torque inputs */
    double head_height;        /* output, refreshed by tnf_sim_outputs */
    int nvar;
    tnf_var var[TNF_MAX_VARS]; /* value reference = index */
} tnf_sim;

/* Loads and prepares the scenario (ranges may be NULL), sets every variable to its start value
 * and puts the body at the settled start. x is caller-owned; free with tnf_sim_free. */
tn_status tnf_sim_init(tnf_sim *x, const char *scenario, const char *ranges, tn_error *err);
void tnf_sim_free(tnf_sim *x);
/* The body back at the settled start, time 0, damage cleared (parameters kept). */
tn_status tnf_sim_restart(tnf_sim *x, tn_error *err);
/* One step of the model's timestep with the torque inputs; the damage records it. */
tn_status tnf_sim_step(tnf_sim *x);
/* Refreshes the outputs that are not views of the state (head height). */
void tnf_sim_outputs(tnf_sim *x);
/* The identifier of the scenario the FMU was made from: a GUID-shaped string of its
 * fingerprint (tn_fitness_fingerprint), into buf (at least 40 bytes). */
void tnf_sim_guid(const tnf_sim *x, char *buf, size_t size);

#endif
