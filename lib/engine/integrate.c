/* Fixed-step integrators: RK4 (the paper's) and semi-implicit Euler. */
#include "internal.h"
#include "spatial.h"
#include "stages1.h"

void tn_q_rate(const tn_model *m, const double *q, const double *v, double *qdot)
{
    double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    if (m->floating)
        tni_quat_to_mat(q + 3, R);
    tw_q_rate(m, q, v, R, qdot);
}

void tn_integrate_q(const tn_model *m, const double *q, const double *v, double dt,
                    double *q_out)
{
    int j, rq = 0, rv = 0;
    if (m->floating) {
        /* position along the body-frame velocity; rotation by the exact exponential */
        double R[9], dp[3], u[4], w[3] = {v[3] * dt, v[4] * dt, v[5] * dt}, e[4];
        double ang = sqrt(tni_dot(w, w)), sh;
        tni_quat_to_mat(q + 3, R);
        tni_mat_vec(R, v, dp);
        memcpy(u, q + 3, sizeof u);
        e[0] = cos(0.5 * ang);
        sh = ang > 1e-12 ? sin(0.5 * ang) / ang : 0.5;
        e[1] = w[0] * sh; e[2] = w[1] * sh; e[3] = w[2] * sh;
        q_out[0] = q[0] + dp[0] * dt;
        q_out[1] = q[1] + dp[1] * dt;
        q_out[2] = q[2] + dp[2] * dt;
        q_out[3] = u[0] * e[0] - u[1] * e[1] - u[2] * e[2] - u[3] * e[3];
        q_out[4] = u[0] * e[1] + u[1] * e[0] + u[2] * e[3] - u[3] * e[2];
        q_out[5] = u[0] * e[2] - u[1] * e[3] + u[2] * e[0] + u[3] * e[1];
        q_out[6] = u[0] * e[3] + u[1] * e[2] - u[2] * e[1] + u[3] * e[0];
        tw_normalize_quat(m, q_out);
        rq = 7;
        rv = 6;
    }
    for (j = 0; j < m->ndof; j++)
        q_out[rq + j] = q[rq + j] + v[rv + j] * dt;
}

/* kinematics, unless the previous step already ended on exactly this model, q and v */
static void kinematics_cached(const tn_model *m, tn_state *s)
{
    if (s->work.kin_model == m && !memcmp(s->work.kin_q, s->q, sizeof(double) * (size_t)m->nq) &&
        !memcmp(s->work.kin_v, s->v, sizeof(double) * (size_t)m->nv))
        return;
    tn_kinematics(m, s);
}

/* the control's gains and targets of input in, if it has a control */
static const double *gains(const tn_input *in)
{
    return in && in->control ? in->control->kp : NULL;
}

static const double *targets(const tn_input *in)
{
    return in && in->control ? in->control->target : NULL;
}

static int all_finite(const double *x, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}

static void step_semi_implicit(const tn_model *m, const tn_input *in, tn_state *s)
{
    double h = m->opt.timestep;
    int i;
    kinematics_cached(m, s);
    tw_evaluate(m, in, s, gains(in), targets(in));
    for (i = 0; i < m->nv; i++)
        s->v[i] += h * s->qacc[i];
    tn_integrate_q(m, s->q, s->v, h, s->q);
}

tn_status tn_step(const tn_model *m, const tn_input *in, tn_state *s)
{
    double t0 = s->time;
    s->work.step_start = t0;
    memcpy(s->work.q0, s->q, sizeof(double) * (size_t)m->nq);
    memcpy(s->work.v0, s->v, sizeof(double) * (size_t)m->nv);
    if (m->opt.integrator == TN_SEMI_IMPLICIT)
        step_semi_implicit(m, in, s);
    else {
        kinematics_cached(m, s);
        tw_rk4(m, in, s, gains(in), targets(in));
    }
    if (!all_finite(s->q, m->nq) || !all_finite(s->v, m->nv)) {
        memcpy(s->q, s->work.q0, sizeof(double) * (size_t)m->nq);
        memcpy(s->v, s->work.v0, sizeof(double) * (size_t)m->nv);
        s->time = t0;
        s->work.kin_model = NULL;
        tn_kinematics(m, s);
        return TN_ERR_NONFINITE;
    }
    s->time = t0 + m->opt.timestep;
    tn_kinematics(m, s);
    memcpy(s->work.kin_q, s->q, sizeof(double) * (size_t)m->nq);
    memcpy(s->work.kin_v, s->v, sizeof(double) * (size_t)m->nv);
    s->work.kin_model = m;
    /* record the floor forces of the end state and move the friction anchors */
    if (m->opt.floor_enabled) {
        tn_contact_forces(m, s);
        tni_contact_commit(m, s);
    }
    return TN_OK;
}
