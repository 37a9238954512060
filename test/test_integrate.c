/* The integrators (lib/engine/integrate.c) against their definitions, step by step, with the
 * dynamics (ABA plus the passive torques) as the right-hand side:
 *   semi-implicit Euler: v1 = v0 + h a(q0, v0), then q1 = q0 (+) h v1 (the new velocity);
 *   RK4: the classical four stages, weights 1 2 2 1, on q' = qdot(q, v), v' = a(q, v);
 * and over many periods of an undamped pendulum: semi-implicit Euler, being symplectic, keeps
 * the energy within a bound set by h omega (explicit Euler would multiply it by
 * (1 + (h omega)^2) every step: 50-fold here), RK4 keeps it to 1e-7. And tn_step's two builds
 * (the baseline and the AVX-512 one, lib/engine/step1.h) step the paper's fall to the same bits.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <cmocka.h>

#include "models.h"
#include "engine/internal.h"
#include "tentou/scenario.h"

/* the right-hand side: qdot and the acceleration at (q, v), on the scratch state w */
static void rhs(const tn_model *m, tn_state *w, const double *q, const double *v, double *qdot,
                double *acc)
{
    double tau[TN_MAX_NV];
    memcpy(w->q, q, sizeof(double) * (size_t)m->nq);
    memcpy(w->v, v, sizeof(double) * (size_t)m->nv);
    tn_kinematics(m, w);
    tn_passive_torques(m, w, tau);
    tn_aba(m, w, tau, NULL, acc);
    tn_q_rate(m, q, v, qdot);
}

static void random_body(tn_model *m, tn_state **s, tn_state **w, uint64_t seed)
{
    tt_rng r = {seed};
    int j;
    tt_random_model(m, 4, 1, seed);
    for (j = 0; j < m->ndof; j++) { /* inside wide ranges, with joint friction */
        m->dof_range[j][0] = -10;
        m->dof_range[j][1] = 10;
        m->dof_damping[j] = 0.3;
    }
    *s = tn_state_new(m);
    *w = tn_state_new(m);
    tt_random_state(m, *s, &r, 2.0);
}

static double max_diff(const double *a, const double *b, int n)
{
    double e = 0;
    int i;
    for (i = 0; i < n; i++)
        if (fabs(a[i] - b[i]) > e)
            e = fabs(a[i] - b[i]);
    return e;
}

static void semi_implicit_step_by_definition(void **ctx)
{
    static tn_model m;
    tn_state *s, *w;
    double q0[TN_MAX_NQ], v0[TN_MAX_NV], v1[TN_MAX_NV], q1[TN_MAX_NQ], qdot[TN_MAX_NQ];
    double acc[TN_MAX_NV], h;
    int step, i;
    (void)ctx;
    random_body(&m, &s, &w, 3);
    m.opt.integrator = TN_SEMI_IMPLICIT;
    h = m.opt.timestep;
    for (step = 0; step < 20; step++) {
        memcpy(q0, s->q, sizeof q0);
        memcpy(v0, s->v, sizeof v0);
        rhs(&m, w, q0, v0, qdot, acc);
        for (i = 0; i < m.nv; i++)
            v1[i] = v0[i] + h * acc[i];
        tn_integrate_q(&m, q0, v1, h, q1); /* the root on its manifold, the joints q0 + h v1 */
        for (i = 7; i < m.nq; i++)
            assert_true(fabs(q1[i] - (q0[i] + h * v1[i - 1])) < 1e-15);
        assert_int_equal(tn_step(&m, NULL, s), TN_OK);
        if (step == 0)
            printf("    step 1: |v - v1| %.2e, |q - q1| %.2e, q1 with the old v would be %.2e off\n",
                   max_diff(s->v, v1, m.nv), max_diff(s->q, q1, m.nq),
                   h * h * max_diff(acc, (double[TN_MAX_NV]){0}, m.nv));
        assert_true(max_diff(s->v, v1, m.nv) < 1e-12);
        assert_true(max_diff(s->q, q1, m.nq) < 1e-14);
    }
    tn_state_free(s);
    tn_state_free(w);
}

static void rk4_step_by_definition(void **ctx)
{
    static tn_model m;
    static const double c[4] = {0, 0.5, 0.5, 1}, b[4] = {1, 2, 2, 1};
    tn_state *s, *w;
    double q0[TN_MAX_NQ], v0[TN_MAX_NV], kq[4][TN_MAX_NQ], kv[4][TN_MAX_NV], q[TN_MAX_NQ];
    double v[TN_MAX_NV], h, n;
    int step, st, i;
    (void)ctx;
    random_body(&m, &s, &w, 5);
    m.opt.integrator = TN_RK4;
    h = m.opt.timestep;
    for (step = 0; step < 20; step++) {
        memcpy(q0, s->q, sizeof q0);
        memcpy(v0, s->v, sizeof v0);
        for (st = 0; st < 4; st++) {
            for (i = 0; i < m.nq; i++)
                q[i] = q0[i] + (st ? c[st] * h * kq[st - 1][i] : 0);
            for (i = 0; i < m.nv; i++)
                v[i] = v0[i] + (st ? c[st] * h * kv[st - 1][i] : 0);
            rhs(&m, w, q, v, kq[st], kv[st]);
        }
        for (i = 0; i < m.nq; i++)
            q[i] = q0[i] + h / 6 * (b[0] * kq[0][i] + b[1] * kq[1][i] + b[2] * kq[2][i] + b[3] * kq[3][i]);
        for (i = 0; i < m.nv; i++)
            v[i] = v0[i] + h / 6 * (b[0] * kv[0][i] + b[1] * kv[1][i] + b[2] * kv[2][i] + b[3] * kv[3][i]);
        n = sqrt(q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6]);
        for (i = 3; i < 7; i++)
            q[i] /= n;
        assert_int_equal(tn_step(&m, NULL, s), TN_OK);
        if (step == 0)
            printf("    step 1: |v - v_rk4| %.2e, |q - q_rk4| %.2e\n", max_diff(s->v, v, m.nv),
                   max_diff(s->q, q, m.nq));
        assert_true(max_diff(s->v, v, m.nv) < 1e-11);
        assert_true(max_diff(s->q, q, m.nq) < 1e-14);
    }
    tn_state_free(s);
    tn_state_free(w);
}

/* A point-mass pendulum of length 0.25 m (period about 1 s) released at 0.5 rad, undamped,
 * 100 periods at 1 ms: the largest relative energy change over the run. */
static double pendulum_energy_drift(int integrator)
{
    static tn_model m;
    double zero[3] = {0, 0, 0}, com[3] = {0, 0, -0.25}, I[6] = {1e-6, 1e-6, 1e-6, 0, 0, 0};
    double e0, e, worst = 0;
    tn_state *s;
    int i;
    tn_model_init(&m, "pendulum", 0);
    tn_model_add_link(&m, "base", -1, NULL, zero, 1.0, zero, I, NULL);
    tn_model_add_link(&m, "bob", 0, "pivot", zero, 1.0, com, I, NULL);
    tn_model_add_dof(&m, "swing", TN_AXIS_Y, 1.0, "flexion", NULL);
    m.opt.integrator = integrator;
    assert_int_equal(tn_model_finish(&m, NULL), TN_OK);
    m.dof_range[0][0] = -3;
    m.dof_range[0][1] = 3;
    m.dof_damping[0] = 0;
    s = tn_state_new(&m);
    s->q[0] = 0.5;
    s->v[0] = 0.0;
    tn_energy(&m, s, &e, NULL);
    tn_energy(&m, s, NULL, &e0);
    e0 += e;
    for (i = 0; i < 100000; i++) {
        double k, p;
        assert_int_equal(tn_step(&m, NULL, s), TN_OK);
        tn_energy(&m, s, &k, &p);
        e = fabs((k + p) - e0) / fabs(e0 - (-9.81 * 0.25)); /* relative to the swing's energy */
        if (e > worst)
            worst = e;
    }
    tn_state_free(s);
    return worst;
}

static void undamped_energy_stays_bounded(void **ctx)
{
    double semi, rk4;
    (void)ctx;
    semi = pendulum_energy_drift(TN_SEMI_IMPLICIT);
    rk4 = pendulum_energy_drift(TN_RK4);
    printf("    100 periods: largest energy change %.3g (semi-implicit), %.3g (RK4) of the swing's\n",
           semi, rk4);
    assert_true(semi < 0.01); /* h omega = 0.0063: bounded, not growing */
    assert_true(rk4 < 1e-7);
}

/* The paper's fall, 1200 steps (standing, pushed, down on the floor) by the baseline build and
 * by the one tn_step runs (the AVX-512 build where the processor has it): the same state and
 * the same contacts after every step, to the bit. About 50 ms. */
static void step_builds_agree(void **ctx)
{
    static tn_scenario sc;
    tn_error err;
    tn_state *a, *b;
    tn_input in;
    int i;
    (void)ctx;
    assert_int_equal(tn_scenario_load(&sc, "models/scenarios/paper-push.yaml", NULL, &err), TN_OK);
    assert_int_equal(tn_scenario_prepare(&sc, &err), TN_OK);
    a = tn_state_new(&sc.model);
    b = tn_state_new(&sc.model);
    tn_input_clear(&in);
    in.npush = sc.npush;
    memcpy(in.push, sc.push, sizeof in.push);
    in.control = &sc.control;
    tn_scenario_start(&sc, a, NULL);
    tn_scenario_start(&sc, b, NULL);
    printf("# tn_step runs the %s build\n", TNI_STEP_AVX512 ? "AVX-512" : "baseline");
    for (i = 0; i < 1200; i++) {
        assert_int_equal(tni_step_base(&sc.model, &in, a), TN_OK);
        assert_int_equal(tn_step(&sc.model, &in, b), TN_OK);
        assert_memory_equal(a->q, b->q, sizeof(double) * (size_t)sc.model.nq);
        assert_memory_equal(a->v, b->v, sizeof(double) * (size_t)sc.model.nv);
        assert_int_equal(a->ncontact, b->ncontact);
        assert_memory_equal(a->contact, b->contact, sizeof(tn_contact) * (size_t)a->ncontact);
        assert_memory_equal(a->link_floor_force, b->link_floor_force, sizeof a->link_floor_force);
    }
    assert_true(a->ncontact > 0); /* the fall reached the floor */
    tn_state_free(a);
    tn_state_free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(semi_implicit_step_by_definition),
        cmocka_unit_test(rk4_step_by_definition),
        cmocka_unit_test(undamped_energy_stays_bounded),
        cmocka_unit_test(step_builds_agree),
    };
    return cmocka_run_group_tests_name("integrate", tests, NULL, NULL);
}
