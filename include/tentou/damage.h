/* tentou: damage and injury measures of one episode.
 *
 * D = sum over links of w_i * f_i (the paper's 5.1), f_i the peak vertical floor force on link
 * i, w_i = link_damage_weight. Per link also the impulse of the vertical floor force, the first
 * impact time and vertical impact speed; for the head the HIC15 from its CoM's linear
 * acceleration at the physics rate. Every force-based number depends on the floor's stiffness
 * and damping, which the report carries. */
#ifndef TENTOU_DAMAGE_H
#define TENTOU_DAMAGE_H

#include <stdio.h>

#include "dynamics.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TN_HIC_WINDOW 0.015   /* HIC15 window (s) */
#define TN_HIC_SAMPLES 2048   /* samples kept for the HIC window: steps down to ~7.4 us */

typedef struct tn_damage {
    double damage;                         /* D (N, weighted) */
    double link_peak_force[TN_MAX_LINKS];  /* peak vertical floor force (N) */
    double link_peak_time[TN_MAX_LINKS];   /* when it peaked (s) */
    double link_impulse[TN_MAX_LINKS];     /* integral of the vertical floor force (N s) */
    double link_first_impact[TN_MAX_LINKS];/* first touch after the start (s); -1 never */
    double link_impact_speed[TN_MAX_LINKS];/* downward CoM speed at that touch (m/s) */
    int link_touching[TN_MAX_LINKS];       /* touching at the last recorded step */
    int head_link;                         /* link the HIC is computed for, -1 none */
    double hic15;                          /* head injury criterion, 15 ms window */
    double hic_t1, hic_t2;                 /* its window (s) */
    double head_peak_accel;                /* peak head CoM acceleration (m/s^2, gravity removed) */
    double floor_stiffness, floor_damping; /* the floor the numbers were measured on */
    double time;                           /* last recorded time (s) */
    long steps;                            /* recorded steps */
    /* private: running state of the HIC and impact detection */
    double hic_time[TN_HIC_SAMPLES], hic_cum[TN_HIC_SAMPLES];
    int hic_count, hic_next;
    double cum_accel;                      /* running integral of |a| in g (s) */
    double head_vel[3];                    /* head CoM velocity at the previous step */
    int started;
} tn_damage;

/* Starts a report for model m; head_link (-1 for none) gets the HIC. */
TN_API void tn_damage_init(tn_damage *d, const tn_model *m, int head_link);
/* The same in memory of its own (a report is tens of KB); on failure *out is NULL and err
 * says why. Free it with tn_damage_free (NULL is fine). */
TN_API tn_status tn_damage_new(tn_damage **out, const tn_model *m, int head_link, tn_error *err);
TN_API void tn_damage_free(tn_damage *d);
/* Records one completed step (call after each tn_step; needs the step's contact forces). */
TN_API void tn_damage_record(tn_damage *d, const tn_model *m, const tn_state *s);

/* Writes the report as YAML to f, every force number beside the floor it was measured on. */
TN_API void tn_damage_print_yaml(const tn_damage *d, const tn_model *m, FILE *f);

#ifdef __cplusplus
}
#endif
#endif
