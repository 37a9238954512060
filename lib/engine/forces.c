/* The forces of one evaluation: joint passive torques, floor contact, the caller's torques and
 * point forces, pushes (on or off for a whole step, by its start time) and PD control (at the
 * stage's time). */
#include "internal.h"
#include "spatial.h"

static void add_point_force(const tn_model *m, tn_state *s, int link, const double p[3],
                            const double f[3])
{
    double d[3], t[3];
    const double *origin;
    if (link < 0 || link >= m->nlink)
        return;
    origin = s->work.p[m->link_body[link]];
    d[0] = p[0] - origin[0];
    d[1] = p[1] - origin[1];
    d[2] = p[2] - origin[2];
    tni_cross(d, f, t);
    s->xfrc[link][0] += f[0]; s->xfrc[link][1] += f[1]; s->xfrc[link][2] += f[2];
    s->xfrc[link][3] += t[0]; s->xfrc[link][4] += t[1]; s->xfrc[link][5] += t[2];
}

int tni_forces(const tn_model *m, const tn_input *in, tn_state *s)
{
    int i, nv = m->nv, linked = 0;
    memset(s->xfrc, 0, sizeof(s->xfrc[0]) * (size_t)m->nlink);

    tn_passive_torques(m, s, s->qfrc_passive);
    for (i = 0; i < nv; i++)
        s->qfrc[i] = s->qfrc_passive[i];
    linked = tn_contact_forces(m, s) > 0;
    if (!in)
        return linked;
    for (i = 0; i < nv; i++)
        s->qfrc[i] += in->tau[i];
    for (i = 0; i < in->nforce && i < TN_MAX_LINK_FORCES; i++, linked = 1)
        add_point_force(m, s, in->force[i].link, in->force[i].point, in->force[i].force);
    for (i = 0; i < in->npush && i < TN_MAX_PUSHES; i++) {
        const tn_push *p = &in->push[i];
        double t = s->work.step_start, w[3];
        /* half-step tolerance so that float rounding of the clock cannot drop a step */
        if (p->link < 0 || p->link >= m->nlink || t < p->start - 0.5 * m->opt.timestep ||
            t >= p->start + p->duration - 0.5 * m->opt.timestep)
            continue;
        tni_link_point(m, s, p->link, p->point, w);
        add_point_force(m, s, p->link, w, p->force);
        linked = 1;
    }
    if (in->control) {
        tn_control_torques(m, s, in->control, s->time, s->qfrc_control);
        for (i = 0; i < nv; i++)
            s->qfrc[i] += s->qfrc_control[i];
    }
    return linked;
}
