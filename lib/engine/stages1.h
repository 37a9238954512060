/* The stages (stage_*.h) for one state at a time: the one-by-one path, on tn_state. */
#ifndef TENTOU_STAGES1_H
#define TENTOU_STAGES1_H

#include "tentou/dynamics.h"

#define TNI_W 1
#define TW_STATE tn_state
#include "width.h"

/* the step's contacts as a list (tn_state.contact) */
static inline void tw_contact_list_clear(tn_state *s)
{
    s->ncontact = 0;
}

static inline void tw_record_contact(const tn_model *m, tn_state *s, int g, int k,
                                     const double p[3], const double f[3], int pushing)
{
    tn_contact *c = &s->contact[s->ncontact++];
    (void)pushing; /* called only where it is set */
    c->geom = g;
    c->point = k;
    memcpy(c->pos, p, sizeof c->pos);
    c->depth = m->opt.floor_height - p[2];
    memcpy(c->force, f, sizeof c->force);
}

#include "stage_step.h"

#endif
