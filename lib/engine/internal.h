/* Internal interfaces shared between library files (tni_ prefix); not installed. */
#ifndef TENTOU_INTERNAL_H
#define TENTOU_INTERNAL_H

#include "tentou/dynamics.h"

/* Kinematics of the internal bodies only (tn_kinematics without the per-link outputs): what
 * the stages of a step need. A link's pose is then that of its body m->link_body[l]. */
void tni_kinematics_bodies(const tn_model *m, tn_state *s);

/* A point given in link l's frame, in world, from the body scratch of tni_kinematics_bodies. */
void tni_link_point(const tn_model *m, const tn_state *s, int l, const double local[3],
                    double world[3]);
/* The world velocity of that point. */
void tni_link_point_velocity(const tn_model *m, const tn_state *s, int l, const double local[3],
                             double v[3]);

/* ABA on kinematics already computed by tn_kinematics for the same q, v. */
void tni_aba_prepared(const tn_model *m, tn_state *s, const double *tau, const double (*xfrc)[6],
                      double *qacc);
/* Every force of one evaluation into s->qfrc and s->xfrc (needs tn_kinematics); returns 0
 * when no link force was applied (s->xfrc is then all zero). */
int tni_forces(const tn_model *m, const tn_input *in, tn_state *s);

/* The height of the lowest box corner of the whole body (from the body scratch). */
double tni_lowest_corner(const tn_model *m, const tn_state *s);
/* Moves the friction anchors after a completed step (needs tn_contact_forces at its end). */
void tni_contact_commit(const tn_model *m, tn_state *s);

#endif
