/* The forces of one evaluation: what the caller applies through tn_input. */
#include "internal.h"
#include "spatial.h"

void tni_forces(const tn_model *m, const tn_input *in, tn_state *s)
{
    int i;
    memset(s->qfrc, 0, sizeof(double) * (size_t)m->nv);
    memset(s->xfrc, 0, sizeof(s->xfrc[0]) * (size_t)m->nlink);
    if (!in)
        return;
    for (i = 0; i < m->nv; i++)
        s->qfrc[i] = in->tau[i];
    for (i = 0; i < in->nforce && i < TN_MAX_LINK_FORCES; i++) {
        const tn_link_force *f = &in->force[i];
        double d[3], t[3];
        if (f->link < 0 || f->link >= m->nlink)
            continue;
        d[0] = f->point[0] - s->link_pos[f->link][0];
        d[1] = f->point[1] - s->link_pos[f->link][1];
        d[2] = f->point[2] - s->link_pos[f->link][2];
        tni_cross(d, f->force, t);
        s->xfrc[f->link][0] += f->force[0];
        s->xfrc[f->link][1] += f->force[1];
        s->xfrc[f->link][2] += f->force[2];
        s->xfrc[f->link][3] += t[0];
        s->xfrc[f->link][4] += t[1];
        s->xfrc[f->link][5] += t[2];
    }
}
