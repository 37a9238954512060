/* Joint passive torques (the paper's 3.4 and 3.5) and PD control toward a keyframe (4.1). */
#include "tentou/dynamics.h"

#include <string.h>

void tn_passive_torques(const tn_model *m, const tn_state *s, double *tau)
{
    int rq = m->floating ? 7 : 0, rv = m->floating ? 6 : 0, j;
    memset(tau, 0, sizeof(double) * (size_t)m->nv);
    for (j = 0; j < m->ndof; j++) {
        double q = s->q[rq + j], qd = s->v[rv + j], t = -m->dof_damping[j] * qd;
        /* past a limit a spring pulls back to it and a damper resists the motion */
        if (q < m->dof_range[j][0])
            t += m->dof_limit_stiffness[j] * (m->dof_range[j][0] - q) - m->dof_limit_damping[j] * qd;
        else if (q > m->dof_range[j][1])
            t += m->dof_limit_stiffness[j] * (m->dof_range[j][1] - q) - m->dof_limit_damping[j] * qd;
        tau[rv + j] = t;
    }
}

void tn_control_torques(const tn_model *m, const tn_state *s, const tn_control *c, double t,
                        double *tau)
{
    int rq = m->floating ? 7 : 0, rv = m->floating ? 6 : 0, j;
    int react = t >= c->onset;
    memset(tau, 0, sizeof(double) * (size_t)m->nv);
    for (j = 0; j < m->ndof; j++) {
        double q = s->q[rq + j], qd = s->v[rv + j], f, lim = m->dof_torque_limit[j];
        if (react)
            f = c->kp[j] * (c->target[j] - q) + c->kv[j] * (c->target_vel[j] - qd);
        else
            f = c->stand_kp[j] * (c->stand_target[j] - q) - c->stand_kv[j] * qd;
        if (lim > 0 && f > lim)
            f = lim;
        else if (lim > 0 && f < -lim)
            f = -lim;
        tau[rv + j] = f;
    }
}

void tn_control_hold(const tn_model *m, tn_control *c, double kp, double kv)
{
    int j;
    memset(c, 0, sizeof *c);
    for (j = 0; j < m->ndof; j++) {
        c->stand_kp[j] = c->kp[j] = kp;
        c->stand_kv[j] = c->kv[j] = kv;
        c->stand_target[j] = c->target[j] = m->dof_start[j];
    }
}
