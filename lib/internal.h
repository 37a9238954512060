/* Internal interfaces shared between library files (tni_ prefix); not installed. */
#ifndef TENTOU_INTERNAL_H
#define TENTOU_INTERNAL_H

#include "tentou/dynamics.h"

/* ABA on kinematics already computed by tn_kinematics for the same q, v. */
void tni_aba_prepared(const tn_model *m, tn_state *s, const double *tau, const double (*xfrc)[6],
                      double *qacc);
/* Every force of one evaluation into s->qfrc and s->xfrc (needs tn_kinematics); returns 0
 * when no link force was applied (s->xfrc is then all zero). */
int tni_forces(const tn_model *m, const tn_input *in, tn_state *s);

/* Moves the friction anchors after a completed step (needs tn_contact_forces at its end). */
void tni_contact_commit(const tn_model *m, tn_state *s);

#endif
