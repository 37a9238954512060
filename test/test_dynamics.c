/* Dynamics checked against independent formulations, conservation laws and analytic cases. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <cmocka.h>

#include "models.h"

static double max_abs(const double *x, int n)
{
    double m = 0;
    int i;
    for (i = 0; i < n; i++)
        if (fabs(x[i]) > m)
            m = fabs(x[i]);
    return m;
}

/* ABA against CRBA + RNEA: M qacc + h = tau, with h the RNEA bias at qacc = 0. */
static void aba_matches_crba_rnea(void **ctx)
{
    static tn_model m;
    static double M[TN_MAX_NV * TN_MAX_NV];
    tn_state *s;
    tt_rng r = {12345};
    double worst = 0;
    int trial, floating;
    (void)ctx;
    for (floating = 0; floating <= 1; floating++) {
        tt_random_model(&m, 9, floating, 7 + (uint64_t)floating);
        s = tn_state_new(&m);
        for (trial = 0; trial < 500; trial++) {
            double tau[TN_MAX_NV], qacc[TN_MAX_NV], zero[TN_MAX_NV] = {0}, h[TN_MAX_NV];
            double resid[TN_MAX_NV], xfrc[TN_MAX_LINKS][6];
            int i, j, nv = m.nv;
            tt_random_state(&m, s, &r, 2.0);
            for (i = 0; i < nv; i++)
                tau[i] = tt_uniform(&r, -20, 20);
            for (i = 0; i < m.nlink; i++)
                for (j = 0; j < 6; j++)
                    xfrc[i][j] = trial % 2 ? tt_uniform(&r, -10, 10) : 0.0;
            tn_aba(&m, s, tau, (const double(*)[6])xfrc, qacc);
            tn_crba(&m, s, M);
            tn_rnea(&m, s, zero, (const double(*)[6])xfrc, h);
            for (i = 0; i < nv; i++) {
                double sum = h[i];
                for (j = 0; j < nv; j++) {
                    assert_true(fabs(M[i * nv + j] - M[j * nv + i]) < 1e-12);
                    sum += M[i * nv + j] * qacc[j];
                }
                resid[i] = sum - tau[i];
            }
            {
                double scale = max_abs(tau, nv) + max_abs(h, nv);
                double rel = max_abs(resid, nv) / scale;
                if (rel > worst)
                    worst = rel;
            }
            /* RNEA of the ABA result gives the applied forces back */
            tn_rnea(&m, s, qacc, (const double(*)[6])xfrc, resid);
            for (i = 0; i < nv; i++) {
                if (!(fabs(resid[i] - tau[i]) < 1e-9 * (max_abs(tau, nv) + 1)))
                    printf("floating %d trial %d i %d: %g vs %g\n", floating, trial, i, resid[i], tau[i]);
                assert_true(fabs(resid[i] - tau[i]) < 1e-9 * (max_abs(tau, nv) + 1));
            }
        }
        tn_state_free(s);
    }
    printf("    ABA vs CRBA+RNEA: worst relative residual %.3g over 1000 states\n", worst);
    assert_true(worst < 1e-10);
}

static void total_energy(const tn_model *m, tn_state *s, double *e)
{
    double k, p;
    tn_energy(m, s, &k, &p);
    *e = k + p;
}

/* Energy after one RK4 step of dt from (q0, v0) under in. */
static double energy_after(tn_model *m, tn_state *s, const tn_input *in, const double *q0,
                           const double *v0, double dt)
{
    double e;
    memcpy(s->q, q0, sizeof(double) * (size_t)m->nq);
    memcpy(s->v, v0, sizeof(double) * (size_t)m->nv);
    m->opt.timestep = dt;
    assert_int_equal(tn_step(m, in, s), TN_OK);
    total_energy(m, s, &e);
    return e;
}

/* Power balance: dE/dt = v . tau (gravity is inside E). The derivative is taken by central
 * differences of RK4 steps of +-h and +-h/2, combined by Richardson extrapolation (error h^4). */
static void power_balance(void **ctx)
{
    static tn_model m;
    tn_state *s;
    tn_input in;
    tt_rng r = {99};
    double h = 5e-5, worst = 0;
    int trial;
    (void)ctx;
    tt_random_model(&m, 7, 1, 3);
    s = tn_state_new(&m);
    for (trial = 0; trial < 50; trial++) {
        double q0[TN_MAX_NQ], v0[TN_MAX_NV], power = 0, d1, d2, de;
        int i;
        tn_input_clear(&in);
        tt_random_state(&m, s, &r, 1.0);
        for (i = 0; i < m.nv; i++)
            in.tau[i] = tt_uniform(&r, -5, 5);
        memcpy(q0, s->q, sizeof q0);
        memcpy(v0, s->v, sizeof v0);
        for (i = 0; i < m.nv; i++)
            power += v0[i] * in.tau[i];
        d1 = (energy_after(&m, s, &in, q0, v0, h) - energy_after(&m, s, &in, q0, v0, -h)) / (2 * h);
        d2 = (energy_after(&m, s, &in, q0, v0, h / 2) - energy_after(&m, s, &in, q0, v0, -h / 2)) / h;
        de = (4 * d2 - d1) / 3;
        if (fabs(de - power) / (fabs(power) + 1.0) > worst)
            worst = fabs(de - power) / (fabs(power) + 1.0);
    }
    printf("    power balance: worst |dE/dt - v.tau| / (|v.tau| + 1) = %.3g\n", worst);
    assert_true(worst < 1e-8);
    tn_state_free(s);
}

/* Free tumbling without gravity: energy and momenta conserved by RK4 at 1 ms over 10 s. */
static void free_tumbling_conserves(void **ctx)
{
    static tn_model m;
    tn_state *s;
    tt_rng r = {5};
    double e0, e, l0[3], a0[3], l[3], a[3], worst_e = 0, worst_l = 0, worst_a = 0, pscale, lscale;
    int i, k;
    (void)ctx;
    tt_random_model(&m, 9, 1, 11);
    m.opt.gravity[2] = 0.0;
    s = tn_state_new(&m);
    tt_random_state(&m, s, &r, 1.0);
    total_energy(&m, s, &e0);
    tn_momentum(&m, s, l0, a0);
    pscale = sqrt(l0[0] * l0[0] + l0[1] * l0[1] + l0[2] * l0[2]);
    lscale = sqrt(a0[0] * a0[0] + a0[1] * a0[1] + a0[2] * a0[2]);
    for (i = 0; i < 10000; i++) {
        assert_int_equal(tn_step(&m, NULL, s), TN_OK);
        if (i % 100 == 99) {
            total_energy(&m, s, &e);
            tn_momentum(&m, s, l, a);
            if (fabs(e - e0) / e0 > worst_e)
                worst_e = fabs(e - e0) / e0;
            for (k = 0; k < 3; k++) {
                if (fabs(l[k] - l0[k]) / pscale > worst_l)
                    worst_l = fabs(l[k] - l0[k]) / pscale;
                if (fabs(a[k] - a0[k]) / lscale > worst_a)
                    worst_a = fabs(a[k] - a0[k]) / lscale;
            }
        }
    }
    printf("    10 s tumbling: energy drift %.3g, linear %.3g, angular %.3g (relative)\n",
           worst_e, worst_l, worst_a);
    assert_true(worst_e < 1e-6);
    assert_true(worst_l < 1e-9);
    assert_true(worst_a < 1e-9);
    tn_state_free(s);
}

/* With gravity: total energy drift over 10 s of free fall and tumbling. */
static void gravity_tumbling_conserves_energy(void **ctx)
{
    static tn_model m;
    tn_state *s;
    tt_rng r = {8};
    double e0, e, k0, worst = 0;
    int i;
    (void)ctx;
    tt_random_model(&m, 9, 1, 12);
    s = tn_state_new(&m);
    tt_random_state(&m, s, &r, 1.0);
    tn_energy(&m, s, &k0, NULL);
    total_energy(&m, s, &e0);
    for (i = 0; i < 10000; i++) {
        assert_int_equal(tn_step(&m, NULL, s), TN_OK);
        if (i % 100 == 99) {
            double ke;
            total_energy(&m, s, &e);
            tn_energy(&m, s, &ke, NULL);
            /* relative to the energy in motion, which grows as the body falls */
            if (fabs(e - e0) / ke > worst)
                worst = fabs(e - e0) / ke;
        }
    }
    printf("    10 s falling tumble: energy drift %.3g of kinetic energy\n", worst);
    assert_true(worst < 1e-6);
    tn_state_free(s);
}

/* A point-like bob on a massless-looking rod: small-angle period 2 pi sqrt(I / (m g L)). */
static void pendulum_period(void **ctx)
{
    static tn_model m;
    tn_state *s;
    double L = 0.8, mass = 2.0, rad = 0.01, I[6], com[3] = {0, 0, -0.8}, zero[3] = {0, 0, 0};
    double Ic = 0.4 * mass * rad * rad, period, expected, prev, t_up[3];
    int i, n = 0;
    (void)ctx;
    I[0] = I[1] = I[2] = Ic;
    I[3] = I[4] = I[5] = 0;
    tn_model_init(&m, "pendulum", 0);
    tn_model_add_link(&m, "base", -1, NULL, zero, 1.0, zero, I, NULL);
    tn_model_add_link(&m, "bob", 0, "hinge", zero, mass, com, I, NULL);
    tn_model_add_dof(&m, "swing", TN_AXIS_Y, 1.0, "swing", NULL);
    assert_int_equal(tn_model_finish(&m, NULL), TN_OK);
    s = tn_state_new(&m);
    s->q[0] = 0.01;
    prev = s->v[0];
    /* time the upward zero crossings of the velocity, interpolated */
    for (i = 0; i < 20000 && n < 3; i++) {
        tn_step(&m, NULL, s);
        if (prev < 0 && s->v[0] >= 0)
            t_up[n++] = s->time - m.opt.timestep * s->v[0] / (s->v[0] - prev);
        prev = s->v[0];
    }
    assert_int_equal(n, 3);
    period = (t_up[2] - t_up[0]) / 2;
    expected = 2 * 3.14159265358979323846 * sqrt((Ic + mass * L * L) / (mass * 9.81 * L));
    printf("    pendulum period %.6f s, analytic %.6f s\n", period, expected);
    assert_true(fabs(period - expected) / expected < 1e-4);
    tn_state_free(s);
}

/* A prismatic DOF: a slide tilted by a hinge carries its mass along its own axis. On a slide
 * along Z (sign -1) after a hinge about Y at angle a, a point mass m at rest falls along the
 * slide at qdd = g cos a (the hinge's own acceleration is across the slide), RNEA holds it
 * with tau = -m g cos a, its mass-matrix entry is m and it sits at (-d sin a, 0, -d cos a);
 * an unknown joint type is an error. */
static void prismatic_slide(void **ctx)
{
    static tn_model m;
    tn_state *s;
    tn_error err;
    double mass = 3.0, I[6] = {0.01, 0.01, 0.01, 0, 0, 0}, zero[3] = {0, 0, 0}, a = 0.6;
    double qacc[TN_MAX_NV], tau[TN_MAX_NV], M[4], g = 9.81;
    (void)ctx;
    tn_model_init(&m, "slide", 0);
    tn_model_add_link(&m, "base", -1, NULL, zero, 1.0, zero, I, NULL);
    tn_model_add_link(&m, "carriage", 0, "rail", zero, mass, zero, I, NULL);
    assert_int_equal(tn_model_add_dof(&m, "tilt", TN_AXIS_Y, 1.0, "tilt", NULL), 0);
    assert_int_equal(tn_model_add_joint_dof(&m, "slide", TN_JOINT_PRISMATIC, TN_AXIS_Z, -1.0,
                                            "slide", NULL), 1);
    assert_int_equal(tn_model_add_joint_dof(&m, "bad", (tn_joint_type)7, TN_AXIS_X, 1.0, "x",
                                            &err), -1);
    assert_non_null(strstr(err.message, "unknown joint type 7"));
    assert_int_equal(tn_model_finish(&m, NULL), TN_OK);
    assert_int_equal(m.body_type[2], TN_JOINT_PRISMATIC);
    s = tn_state_new(&m);
    s->q[0] = a;
    s->q[1] = 0.2; /* 0.2 m along -Z of the tilted frame */
    tn_aba(&m, s, NULL, NULL, qacc);
    assert_true(fabs(qacc[1] - g * cos(a)) < 1e-12);
    tn_rnea(&m, s, (double[2]){0, 0}, NULL, tau);
    assert_true(fabs(tau[1] + mass * g * cos(a)) < 1e-12);
    tn_crba(&m, s, M);
    assert_true(fabs(M[3] - mass) < 1e-12); /* the slide's own inertia is its mass */
    assert_true(fabs(M[1]) < 1e-12);        /* along the slide, no coupling to the turn */
    {
        tn_kinematics(&m, s);
        /* the carriage 0.2 m along the tilted -Z axis */
        assert_true(fabs(s->link_pos[1][0] + 0.2 * sin(a)) < 1e-15);
        assert_true(fabs(s->link_pos[1][2] + 0.2 * cos(a)) < 1e-15);
    }
    tn_state_free(s);
}

/* A free body's centre of mass follows the parabola p0 + v0 t + g t^2 / 2, whatever it spins. */
static void free_body_parabola(void **ctx)
{
    static tn_model m;
    tn_state *s;
    tt_rng r = {77};
    double c0[3], cv0[3], lin[3], ang[3], c[3];
    int i, k;
    (void)ctx;
    tt_random_model(&m, 5, 1, 21);
    m.opt.timestep = 2.5e-4;
    s = tn_state_new(&m);
    tt_random_state(&m, s, &r, 2.0);
    tn_kinematics(&m, s);
    tn_com(&m, s, c0);
    tn_momentum(&m, s, lin, ang);
    for (k = 0; k < 3; k++)
        cv0[k] = lin[k] / m.total_mass;
    for (i = 0; i < 8000; i++)
        assert_int_equal(tn_step(&m, NULL, s), TN_OK);
    tn_com(&m, s, c);
    for (k = 0; k < 3; k++) {
        double t = s->time;
        double expect = c0[k] + cv0[k] * t + 0.5 * m.opt.gravity[k] * t * t;
        if (!(fabs(c[k] - expect) < 1e-9))
            printf("    axis %d: com %.12g, parabola %.12g\n", k, c[k], expect);
        assert_true(fabs(c[k] - expect) < 1e-9);
    }
    tn_state_free(s);
}

/* A 3-DOF joint equals three stacked 1-DOF joints through massless links. */
static void ball_equals_three_hinges(void **ctx)
{
    static tn_model a, b;
    tn_state *sa, *sb;
    double I[6] = {0.1, 0.12, 0.05, 0.01, 0, 0.002}, com[3] = {0.05, 0.02, -0.2};
    double off[3] = {0.1, -0.05, -0.3}, zero[3] = {0, 0, 0}, zI[6] = {0};
    tn_axis ax[3] = {TN_AXIS_Z, TN_AXIS_X, TN_AXIS_Y};
    double sg[3] = {1, -1, 1};
    int k, i;
    (void)ctx;
    tn_model_init(&a, "ball", 1);
    tn_model_add_link(&a, "root", -1, NULL, zero, 3.0, zero, I, NULL);
    tn_model_add_link(&a, "arm", 0, "ball", off, 1.5, com, I, NULL);
    for (k = 0; k < 3; k++) {
        char n[8];
        snprintf(n, sizeof n, "d%d", k);
        tn_model_add_dof(&a, n, ax[k], sg[k], "", NULL);
    }
    assert_int_equal(tn_model_finish(&a, NULL), TN_OK);
    tn_model_init(&b, "hinges", 1);
    tn_model_add_link(&b, "root", -1, NULL, zero, 3.0, zero, I, NULL);
    for (k = 0; k < 3; k++) {
        char n[8];
        snprintf(n, sizeof n, "l%d", k);
        tn_model_add_link(&b, k == 2 ? "arm" : n, k, "hinge", k == 0 ? off : zero,
                          k == 2 ? 1.5 : 0.0, k == 2 ? com : zero, k == 2 ? I : zI, NULL);
        snprintf(n, sizeof n, "d%d", k);
        tn_model_add_dof(&b, n, ax[k], sg[k], "", NULL);
    }
    assert_int_equal(tn_model_finish(&b, NULL), TN_OK);
    assert_int_equal(a.nv, b.nv);
    sa = tn_state_new(&a);
    sb = tn_state_new(&b);
    for (i = 0; i < a.nv; i++)
        sa->v[i] = sb->v[i] = 0.3 * (i + 1) * (i % 2 ? -1 : 1);
    for (i = 0; i < 1000; i++) {
        assert_int_equal(tn_step(&a, NULL, sa), TN_OK);
        assert_int_equal(tn_step(&b, NULL, sb), TN_OK);
    }
    for (i = 0; i < a.nq; i++)
        assert_true(fabs(sa->q[i] - sb->q[i]) < 1e-9);
    for (i = 0; i < 3; i++)
        assert_true(fabs(sa->link_pos[1][i] - sb->link_pos[3][i]) < 1e-9);
    tn_state_free(sa);
    tn_state_free(sb);
}

/* Same inputs twice give bit-identical trajectories, for both integrators. */
static void bit_identical_runs(void **ctx)
{
    static tn_model m;
    tn_state *s1, *s2;
    tn_input in;
    tt_rng r = {3};
    int i, integ;
    (void)ctx;
    for (integ = 0; integ < 2; integ++) {
        tt_random_model(&m, 8, 1, 4);
        m.opt.integrator = integ;
        s1 = tn_state_new(&m);
        s2 = tn_state_new(&m);
        tt_random_state(&m, s1, &r, 1.0);
        memcpy(s2->q, s1->q, sizeof s1->q);
        memcpy(s2->v, s1->v, sizeof s1->v);
        tn_input_clear(&in);
        for (i = 0; i < m.nv; i++)
            in.tau[i] = tt_uniform(&r, -1, 1);
        in.nforce = 1;
        in.force[0].link = 2;
        in.force[0].force[0] = 10;
        for (i = 0; i < 1000; i++) {
            tn_step(&m, &in, s1);
            tn_step(&m, &in, s2);
        }
        assert_memory_equal(s1->q, s2->q, sizeof(double) * (size_t)m.nq);
        assert_memory_equal(s1->v, s2->v, sizeof(double) * (size_t)m.nv);
        tn_state_free(s1);
        tn_state_free(s2);
    }
}

/* A non-finite input is reported and the state is left as it was. */
static void nonfinite_is_reported(void **ctx)
{
    static tn_model m;
    tn_state *s;
    tn_input in;
    double q[TN_MAX_NQ];
    (void)ctx;
    tt_random_model(&m, 4, 1, 9);
    s = tn_state_new(&m);
    tn_input_clear(&in);
    in.tau[7] = NAN;
    memcpy(q, s->q, sizeof q);
    assert_int_equal(tn_step(&m, &in, s), TN_ERR_NONFINITE);
    assert_memory_equal(q, s->q, sizeof(double) * (size_t)m.nq);
    assert_true(s->time == 0.0);
    tn_state_free(s);
}

/* The semi-implicit integrator keeps the quaternion unit and agrees with RK4 at small steps. */
static void semi_implicit_converges(void **ctx)
{
    static tn_model m;
    tn_state *a, *b;
    tt_rng r = {17};
    int i;
    double n;
    (void)ctx;
    tt_random_model(&m, 5, 1, 5);
    a = tn_state_new(&m);
    b = tn_state_new(&m);
    tt_random_state(&m, a, &r, 1.0);
    memcpy(b->q, a->q, sizeof a->q);
    memcpy(b->v, a->v, sizeof a->v);
    m.opt.timestep = 1e-5;
    for (i = 0; i < 10000; i++)
        tn_step(&m, NULL, a);
    m.opt.integrator = TN_SEMI_IMPLICIT;
    for (i = 0; i < 10000; i++)
        tn_step(&m, NULL, b);
    n = sqrt(b->q[3] * b->q[3] + b->q[4] * b->q[4] + b->q[5] * b->q[5] + b->q[6] * b->q[6]);
    assert_true(fabs(n - 1) < 1e-14);
    for (i = 0; i < m.nq; i++)
        assert_true(fabs(a->q[i] - b->q[i]) < 1e-3);
    tn_state_free(a);
    tn_state_free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(aba_matches_crba_rnea),
        cmocka_unit_test(power_balance),
        cmocka_unit_test(free_tumbling_conserves),
        cmocka_unit_test(gravity_tumbling_conserves_energy),
        cmocka_unit_test(pendulum_period),
        cmocka_unit_test(free_body_parabola),
        cmocka_unit_test(prismatic_slide),
        cmocka_unit_test(ball_equals_three_hinges),
        cmocka_unit_test(bit_identical_runs),
        cmocka_unit_test(nonfinite_is_reported),
        cmocka_unit_test(semi_implicit_converges),
    };
    return cmocka_run_group_tests_name("dynamics", tests, NULL, NULL);
}
