/* Internal interfaces shared between library files (tni_ prefix); not installed. */
#ifndef TENTOU_INTERNAL_H
#define TENTOU_INTERNAL_H

#include "tentou/dynamics.h"

/* Kinematics of the internal bodies only (tn_kinematics without the per-link outputs): what
 * the stages of a step need. A link's pose is then that of its body m->link_body[l]. */
void tni_kinematics_bodies(const tn_model *m, tn_state *s);

/* ABA on kinematics already computed by tn_kinematics for the same q, v. */
void tni_aba_prepared(const tn_model *m, tn_state *s, const double *tau, const double (*xfrc)[6],
                      double *qacc);
/* The height of the lowest point of the contact geometries (from the body scratch); HUGE_VAL
 * when there are none. */
double tni_lowest_point(const tn_model *m, const tn_state *s);
/* Moves the friction anchors after a completed step (needs tn_contact_forces at its end). */
void tni_contact_commit(const tn_model *m, tn_state *s);


/* tn_step's builds (step1.h): the baseline one (integrate.c), and the AVX-512 one
 * (step_avx512.c) that tn_step runs on the processors that have it (TNI_STEP_AVX512) */
tn_status tni_step_base(const tn_model *m, const tn_input *in, tn_state *s);
tn_status tni_step_avx512(const tn_model *m, const tn_input *in, tn_state *s);
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define TNI_STEP_AVX512 __builtin_cpu_supports("avx512f")
#else
#define TNI_STEP_AVX512 0
#endif

#endif
