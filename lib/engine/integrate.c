/* Fixed-step integrators: RK4 (the paper's) and semi-implicit Euler. */
#include "internal.h"
#include "spatial.h"
#include "step1.h"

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

tn_status tni_step_base(const tn_model *m, const tn_input *in, tn_state *s)
{
    return step1_run(m, in, s);
}

tn_status tn_step(const tn_model *m, const tn_input *in, tn_state *s)
{
    if (TNI_STEP_AVX512)
        return tni_step_avx512(m, in, s);
    return tni_step_base(m, in, s);
}
