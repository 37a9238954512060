/* tentou: injury and fall labels of one simulated fall, for datasets.
 *
 * Computed from a fall's damage record (tentou/damage.h) and its centre-of-mass travel. Each
 * label's source (docs/study-format.md, "Labels"):
 *   first body part  the link with the earliest floor contact after the start (links touching
 *                    from the start, the feet, excluded)
 *   fall direction   the horizontal travel of the whole-body centre of mass from the start to
 *                    the end, in the start stance's heading frame (x forward, y left)
 *   P(AIS >= 3)      the head's HIC15 through the logistic risk curve of Prasad and Mertz
 *                    (1985, SAE 851246), as adopted by NHTSA: p = 1 / (1 + e^(3.39 + 200/HIC
 *                    - 0.00372 HIC)); it was fitted to HIC over windows up to 36 ms, and is
 *                    applied here to HIC15 as is customary
 *   hip              the largest peak vertical floor force on the pelvis and thigh links (the
 *                    model has no separate greater-trochanter contact), against the femoral
 *                    fracture load of elderly femora tested in a sideways-fall configuration,
 *                    3440 N (Courtney, Wachtel, Myers, Hayes 1995, J Bone Joint Surg Am
 *                    77:387-395)
 *   wrist            the largest peak vertical floor force on a hand, against the mean
 *                    dynamic fracture force of the distal radius, 2142 N (Burkhart, Andrews,
 *                    Dunning 2012, J Orthop Res 30:885-892) */
#ifndef TENTOU_LABELS_H
#define TENTOU_LABELS_H

#include "damage.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TN_FEMUR_FRACTURE_FORCE 3440.0  /* N, elderly femur, sideways fall (Courtney 1995) */
#define TN_RADIUS_FRACTURE_FORCE 2142.0 /* N, distal radius, dynamic (Burkhart 2012) */

typedef enum tn_fall_direction {
    TN_FALL_NONE = 0,     /* the centre of mass travelled less than 5 cm */
    TN_FALL_FORWARD = 1,  /* within 45 deg of +x */
    TN_FALL_LEFT = 2,     /* within 45 deg of +y */
    TN_FALL_BACKWARD = 3, /* within 45 deg of -x */
    TN_FALL_RIGHT = 4     /* within 45 deg of -y */
} tn_fall_direction;

/* The links the hip and wrist labels read (by name; -1 where the body has none). */
typedef struct tn_label_links {
    int hip[3];   /* pelvis, r_thigh, l_thigh */
    int wrist[2]; /* r_hand, l_hand */
} tn_label_links;

typedef struct tn_labels {
    int first_link;        /* first link to hit the floor, -1 when none did */
    double first_time;     /* its first-impact time (s), -1 when none */
    double first_speed;    /* its downward impact speed (m/s) */
    tn_fall_direction direction;
    double direction_deg;  /* azimuth of the centre of mass's travel, [0, 360) deg from +x */
    double com_travel;     /* horizontal travel of the centre of mass (m) */
    double hic15;          /* head HIC15 (the damage record's) */
    double p_ais3;         /* probability of an AIS >= 3 head injury, Prasad-Mertz curve */
    int head_touched;      /* 1 when the head link touched the floor */
    double hip_force;      /* N */
    int hip_link;          /* link it was on, -1 none */
    double hip_ratio;      /* hip_force / TN_FEMUR_FRACTURE_FORCE (factor of risk) */
    double wrist_force;    /* N */
    int wrist_link;
    double wrist_ratio;    /* wrist_force / TN_RADIUS_FRACTURE_FORCE */
} tn_labels;

/* The label links of m, looked up by name. */
TN_API void tn_label_links_find(const tn_model *m, tn_label_links *ll);
/* P(AIS >= 3) for a HIC (Prasad and Mertz 1985): 0 for hic <= 0. */
TN_API double tn_hic_ais3(double hic);
/* The labels of one fall: d its damage record, com_start and com_end the whole-body centre
 * of mass (world) at the start and at the end. */
TN_API void tn_labels_compute(tn_labels *lab, const tn_model *m, const tn_damage *d,
                       const tn_label_links *ll, const double com_start[3],
                       const double com_end[3]);
TN_API const char *tn_fall_direction_name(tn_fall_direction d); /* "forward", ..., "none" */

#ifdef __cplusplus
}
#endif
#endif
