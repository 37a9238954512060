/* The one-by-one step (tn_step) and the kinematics it ends on, written once here and compiled
 * twice: by integrate.c for the processor family's baseline, and by step_avx512.c with
 * AVX-512's instruction encoding (three-operand scalar arithmetic, no register copies), which
 * tn_step runs where the processor has AVX-512F. Both compile the same IEEE double operations in the same
 * order under the build's floating-point contract (no contraction into FMA, no vectorizer),
 * so they give the same bits; only the instructions that carry them differ. */
#ifndef TENTOU_STEP1_H
#define TENTOU_STEP1_H

#include "internal.h"
#include "stages1.h"

/* tn_kinematics: the bodies, then the per-link outputs */
static inline void step1_kinematics(const tn_model *m, tn_state *s)
{
    int l;
    tw_kinematics_bodies(m, s);
    for (l = 0; l < m->nlink; l++) {
        int bl = m->link_body[l];
        const double *R = s->work.body[bl].R, *vel = s->work.body[bl].vel;
        memcpy(s->link_rot[l], R, sizeof s->link_rot[l]);
        memcpy(s->link_pos[l], s->work.body[bl].p, sizeof s->link_pos[l]);
        tw_mat_vec(R, vel + 3, s->link_vel[l]);
        tw_mat_vec(R, vel, s->link_vel[l] + 3);
    }
}

/* kinematics, unless the previous step already ended on exactly this model, q and v */
static inline void step1_kinematics_cached(const tn_model *m, tn_state *s)
{
    if (s->work.kin_model == m && !memcmp(s->work.kin_q, s->q, sizeof(double) * (size_t)m->nq) &&
        !memcmp(s->work.kin_v, s->v, sizeof(double) * (size_t)m->nv))
        return;
    step1_kinematics(m, s);
}

static inline int step1_all_finite(const double *x, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}

static inline void step1_semi_implicit(const tn_model *m, const tn_input *in, tn_state *s,
                                       const double *kp, const double *target)
{
    double h = m->opt.timestep;
    int i;
    step1_kinematics_cached(m, s);
    tw_evaluate(m, in, s, kp, target);
    for (i = 0; i < m->nv; i++)
        s->v[i] += h * s->qacc[i];
    tn_integrate_q(m, s->q, s->v, h, s->q);
}

/* tn_step */
static inline tn_status step1_run(const tn_model *m, const tn_input *in, tn_state *s)
{
    double t0 = s->time;
    /* the control's gains and targets, if the input has a control */
    const double *kp = in && in->control ? in->control->kp : NULL;
    const double *target = in && in->control ? in->control->target : NULL;
    s->work.step_start = t0;
    memcpy(s->work.q0, s->q, sizeof(double) * (size_t)m->nq);
    memcpy(s->work.v0, s->v, sizeof(double) * (size_t)m->nv);
    if (m->opt.integrator == TN_SEMI_IMPLICIT)
        step1_semi_implicit(m, in, s, kp, target);
    else {
        step1_kinematics_cached(m, s);
        tw_rk4(m, in, s, kp, target);
    }
    if (!step1_all_finite(s->q, m->nq) || !step1_all_finite(s->v, m->nv)) {
        memcpy(s->q, s->work.q0, sizeof(double) * (size_t)m->nq);
        memcpy(s->v, s->work.v0, sizeof(double) * (size_t)m->nv);
        s->time = t0;
        s->work.kin_model = NULL;
        step1_kinematics(m, s);
        return TN_ERR_NONFINITE;
    }
    s->time = t0 + m->opt.timestep;
    step1_kinematics(m, s);
    memcpy(s->work.kin_q, s->q, sizeof(double) * (size_t)m->nq);
    memcpy(s->work.kin_v, s->v, sizeof(double) * (size_t)m->nv);
    s->work.kin_model = m;
    /* record the floor forces of the end state and move the friction anchors */
    if (m->opt.floor_enabled) {
        tw_contact(m, s, TW_CONTACT_APPLY);
        tw_contact_commit(m, s);
    }
    return TN_OK;
}

#endif
