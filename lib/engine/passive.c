/* Joint passive torques (the paper's 3.4 and 3.5) and PD control toward a keyframe (4.1): the
 * stages of stage_forces.h for one state. */
#include "tentou/dynamics.h"
#include "stages1.h"

#include <string.h>

void tn_passive_torques(const tn_model *m, const tn_state *s, double *tau)
{
    tw_passive(m, s, tau);
}

void tn_control_torques(const tn_model *m, const tn_state *s, const tn_control *c, double t,
                        double *tau)
{
    tw_control(m, c, s->q, s->v, t, tw_all(c->onset), c->stand_target, c->kp, c->target,
               tau);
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
