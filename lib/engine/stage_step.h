/* Stage: the classic fourth-order Runge-Kutta step (the paper's integrator), written once for
 * every width (width.h) on the other stages. TW_STATE as in stage_kinematics.h. */
#ifndef TENTOU_STAGE_STEP_H
#define TENTOU_STAGE_STEP_H

#include "stage_aba.h"
#include "stage_forces.h"

/* q's rate for velocity v, the root's rotation R (root to world) given */
TW_INLINE void tw_q_rate(const tn_model *m, const tw *q, const tw *v, const tw R[9], tw *qdot)
{
    int j, rq = 0, rv = 0;
    if (m->floating) {
        const tw *u = q + 3, *w = v + 3;
        tw_mat_vec(R, v, qdot);
        /* quat' = 1/2 quat (x) (0, w), w in the body frame */
        qdot[3] = 0.5 * (-u[1] * w[0] - u[2] * w[1] - u[3] * w[2]);
        qdot[4] = 0.5 * (u[0] * w[0] + u[2] * w[2] - u[3] * w[1]);
        qdot[5] = 0.5 * (u[0] * w[1] + u[3] * w[0] - u[1] * w[2]);
        qdot[6] = 0.5 * (u[0] * w[2] + u[1] * w[1] - u[2] * w[0]);
        rq = 7;
        rv = 6;
    }
    for (j = 0; j < m->ndof; j++)
        qdot[rq + j] = v[rv + j];
}

/* One evaluation of the dynamics at s->q, s->v: forces, then ABA into s->qacc. The body
 * scratch must be current. */
TW_INLINE void tw_evaluate(const tn_model *m, const tn_input *in, TW_STATE *s, const tw *kp,
                           const tw *target)
{
    if (tw_forces(m, in, s, kp, target))
        tw_aba(m, s, s->qfrc, (const tw(*)[6])s->xfrc, s->qacc);
    else
        tw_aba(m, s, s->qfrc, NULL, s->qacc);
}

/* The quaternion of a floating root back to unit length. */
TW_INLINE void tw_normalize_quat(const tn_model *m, tw *q)
{
    if (m->floating) {
        tw n = tw_sqrt(q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6]);
        q[3] /= n; q[4] /= n; q[5] /= n; q[6] /= n;
    }
}

/* One RK4 step from work.q0, work.v0 (= q, v) at s->time, whose body scratch is current;
 * leaves q, v advanced and s->time as it was. */
static inline void tw_rk4(const tn_model *m, const tn_input *in, TW_STATE *s, const tw *kp,
                          const tw *target)
{
    static const double stage_dt[4] = {0.0, 0.5, 0.5, 1.0}, weight[4] = {1, 2, 2, 1};
    double h = m->opt.timestep;
    tw *q0 = s->work.q0, *v0 = s->work.v0, t0 = s->time;
    /* the stage's v rate is s->qacc itself, which stays until the next stage's evaluation */
    tw *kq = s->work.kq, *kv = s->qacc, *sq = s->work.sq, *sv = s->work.sv;
    int nq = m->nq, nv = m->nv, st, i;
    for (st = 0; st < 4; st++) {
        double a = stage_dt[st] * h, w = weight[st];
        if (st > 0) {
            for (i = 0; i < nq; i++)
                s->q[i] = q0[i] + a * kq[i];
            for (i = 0; i < nv; i++)
                s->v[i] = v0[i] + a * kv[i];
            tw_kinematics_bodies(m, s);
        }
        s->time = t0 + a; /* forces that depend on time see the stage's time */
        tw_evaluate(m, in, s, kp, target);
        tw_q_rate(m, s->q, s->v, s->work.body[0].R, kq); /* the stage's kinematics has R */
        for (i = 0; i < nq; i++)
            sq[i] = st ? sq[i] + w * kq[i] : kq[i];
        for (i = 0; i < nv; i++)
            sv[i] = st ? sv[i] + w * kv[i] : kv[i];
    }
    for (i = 0; i < nq; i++)
        s->q[i] = q0[i] + h / 6.0 * sq[i];
    for (i = 0; i < nv; i++)
        s->v[i] = v0[i] + h / 6.0 * sv[i];
    tw_normalize_quat(m, s->q);
    s->time = t0;
}

#endif
