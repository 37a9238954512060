/* Damage and injury measures (lib/sim/damage.c) against closed forms: scripted head motions and
 * floor force histories, each with a value worked out by hand (HIC of a constant and a half-sine
 * pulse, D = sum w_i * peak_i, impulse = integral of F dt), a scenario's weights as written in
 * its file, and a real drop's first impact against free fall. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <cmocka.h>

#include "models.h"

#define G0 9.80665 /* the g of HIC (SAE J885 / FMVSS 208 use standard gravity) */
#define PI 3.14159265358979323846

/* A free box, the "head", at the given step, floor off; links extra hang below it. */
static void head_model(tn_model *m, double dt, int extra)
{
    double inertia[6] = {0.02, 0.02, 0.02, 0, 0, 0}, zero[3] = {0, 0, 0}, off[3] = {0, 0, -0.3};
    int l;
    tn_model_init(m, "head", 1);
    tn_model_add_link(m, "head", -1, NULL, zero, 4.5, zero, inertia, NULL);
    for (l = 1; l <= extra; l++) {
        char name[16];
        snprintf(name, sizeof name, "link%d", l);
        tn_model_add_link(m, name, l - 1, name, off, 2.0, zero, inertia, NULL);
        tn_model_add_dof(m, name, TN_AXIS_Y, 1.0, "flexion", NULL);
    }
    m->opt.timestep = dt;
    assert_int_equal(tn_model_finish(m, NULL), TN_OK);
}

/* Records one sample at time t with the head moving straight up or down at vz (world, m/s). */
static void record(tn_damage *d, const tn_model *m, tn_state *s, double t, double vz)
{
    s->time = t;
    s->v[2] = vz; /* the root's linear velocity, in its frame: the world's at identity rotation */
    tn_kinematics(m, s);
    tn_damage_record(d, m, s);
}

/* Runs a head pulse given by dv (its velocity change since 0): v' = a + gravity; returns HIC15. */
static double run_pulse(const tn_model *m, tn_damage *d, double (*dv)(double, double),
                        double T, double t_end)
{
    tn_state *s = tn_state_new(m);
    double dt = m->opt.timestep, v = 0.0, t;
    int k, n = (int)(t_end / dt + 0.5);
    tn_damage_init(d, m, 0);
    record(d, m, s, 0.0, 0.0);
    for (k = 1; k <= n; k++) {
        t = k * dt;
        /* the pulse's exact velocity change over the step, plus gravity's */
        v += dv(t, T) - dv(t - dt, T) + m->opt.gravity[2] * dt;
        record(d, m, s, t, v);
    }
    tn_state_free(s);
    return d->hic15;
}

/* the velocity change since 0 (m/s) of a pulse of peak A g that starts at 5 ms and lasts T */
static double A_g;
static double const_prim(double t, double T)
{
    double u = t - 0.005;
    return A_g * G0 * (u < 0 ? 0 : u > T ? T : u);
}
static double half_sine_prim(double t, double T)
{
    double u = t - 0.005;
    return A_g * G0 * T / PI * (u < 0 ? 0 : u > T ? 2 : 1 - cos(PI * u / T));
}

/* A constant A g held T >= 15 ms: the best window is any 15 ms inside it, HIC15 = 0.015 A^2.5. */
static void hic_of_constant_pulse(void **ctx)
{
    static tn_model m;
    static tn_damage d;
    static const double held[] = {0.015, 0.040, 0.100};
    size_t i;
    (void)ctx;
    head_model(&m, 1e-4, 0);
    A_g = 80.0;
    for (i = 0; i < sizeof held / sizeof held[0]; i++) {
        double want = 0.015 * pow(A_g, 2.5), got = run_pulse(&m, &d, const_prim, held[i], held[i] + 0.03);
        printf("    %g g held %g ms: HIC15 %.6g, closed form %.6g\n", A_g, held[i] * 1e3, got, want);
        assert_true(fabs(got - want) < 1e-6 * want);
        assert_true(fabs((d.hic_t2 - d.hic_t1) - 0.015) < 1e-9); /* the window is 15 ms wide */
        assert_true(d.hic_t1 >= 0.005 - 1e-9 && d.hic_t2 <= 0.005 + held[i] + 1e-9);
        assert_true(fabs(d.head_peak_accel - A_g * G0) < 1e-6 * A_g * G0);
    }
    /* shorter than the window: the whole pulse, T A^2.5 */
    {
        double want = 0.010 * pow(A_g, 2.5), got = run_pulse(&m, &d, const_prim, 0.010, 0.04);
        assert_true(fabs(got - want) < 1e-6 * want);
    }
}

/* A half-sine A sin(pi t / T): for a window of width w centred on the peak, with x = pi w / (2T),
 * HIC(w) = (2T/pi) A^2.5 sin(x)^2.5 / x^1.5, largest where tan x = 5x/3 (d/dx = 0), as long as
 * that window fits in 15 ms (T below about 22 ms). */
static void hic_of_half_sine(void **ctx)
{
    static tn_model m;
    static tn_damage d;
    double lo = 0.5, hi = 1.5, x, T = 0.010, want, got, w;
    int i;
    (void)ctx;
    for (i = 0; i < 200; i++) { /* bisection of tan x - 5x/3 on (0.5, 1.5) */
        x = 0.5 * (lo + hi);
        if (tan(x) - 5.0 * x / 3.0 > 0)
            hi = x;
        else
            lo = x;
    }
    x = 0.5 * (lo + hi);
    A_g = 120.0;
    want = 2 * T / PI * pow(A_g, 2.5) * pow(sin(x), 2.5) / pow(x, 1.5);
    w = 2 * T * x / PI;
    head_model(&m, 1e-5, 0);
    got = run_pulse(&m, &d, half_sine_prim, T, 0.025);
    printf("    half-sine %g g over %g ms: HIC15 %.7g, closed form %.7g (window %.4g ms, %.4g ms)\n",
           A_g, T * 1e3, got, want, (d.hic_t2 - d.hic_t1) * 1e3, w * 1e3);
    assert_true(fabs(got - want) < 1e-5 * want);
    assert_true(fabs((d.hic_t2 - d.hic_t1) - w) < 2e-5);
    assert_true(fabs(0.5 * (d.hic_t1 + d.hic_t2) - (0.005 + T / 2)) < 2e-5);
}

/* Force histories with known peaks and integrals on three links of weights 1, 2.5, 0.5. */
static void damage_and_impulse_from_forces(void **ctx)
{
    static tn_model m;
    static tn_damage d;
    tn_state *s;
    double dt = 1e-4, T = 0.05, F0 = 800.0;
    int k, n = 1000;
    (void)ctx;
    head_model(&m, dt, 2);
    m.link_damage_weight[0] = 1.0;
    m.link_damage_weight[1] = 2.5;
    m.link_damage_weight[2] = 0.5;
    s = tn_state_new(&m);
    tn_damage_init(&d, &m, -1);
    for (k = 0; k <= n; k++) {
        double t = k * dt;
        s->time = t;
        tn_kinematics(&m, s);
        /* link 0: a half-sine F0 sin(pi t / T) on [0, T]; link 1: a triangle to 300 N at 20 ms
         * over [10, 30] ms; link 2: 50 N from 60 to 70 ms */
        s->link_floor_force[0][2] = t <= T ? F0 * sin(PI * t / T) : 0.0;
        s->link_floor_force[1][2] = t < 0.01 + 1e-9 || t > 0.03 - 1e-9 ? 0.0 : 300.0 * (1 - fabs(t - 0.02) / 0.01);
        s->link_floor_force[2][2] = t >= 0.06 - 1e-9 && t < 0.07 - 1e-9 ? 50.0 : 0.0;
        s->link_floor_force[0][0] = 1e4; /* tangential forces count for nothing */
        tn_damage_record(&d, &m, s);
    }
    printf("    peaks %.6g %.6g %.6g N, D %.6g, impulses %.6g %.6g %.6g N s\n", d.link_peak_force[0],
           d.link_peak_force[1], d.link_peak_force[2], d.damage, d.link_impulse[0], d.link_impulse[1],
           d.link_impulse[2]);
    assert_true(fabs(d.link_peak_force[0] - F0) < 1e-9 * F0);
    assert_true(fabs(d.link_peak_time[0] - T / 2) < 1e-9);
    assert_true(fabs(d.link_peak_force[1] - 300.0) < 1e-6);
    assert_true(fabs(d.link_peak_time[1] - 0.02) < 1e-9);
    assert_true(fabs(d.link_peak_force[2] - 50.0) < 1e-12);
    assert_true(fabs(d.damage - (1.0 * F0 + 2.5 * 300.0 + 0.5 * 50.0)) < 1e-6);
    /* impulses: 2 F0 T / pi, 300 * 0.02 / 2, 50 * 0.01 (the step's rectangle rule: O(dt^2)) */
    assert_true(fabs(d.link_impulse[0] - 2 * F0 * T / PI) < 1e-5 * (2 * F0 * T / PI));
    assert_true(fabs(d.link_impulse[1] - 3.0) < 1e-6 * 3.0);
    assert_true(fabs(d.link_impulse[2] - 0.5) < 1e-9);
    /* no head: no HIC; the first touches, one step after a force starts from zero */
    assert_true(d.hic15 == 0.0);
    assert_true(fabs(d.link_first_impact[0] - dt) < 1e-12);
    assert_true(fabs(d.link_first_impact[1] - 0.0101) < 1e-9);
    assert_true(fabs(d.link_first_impact[2] - 0.06) < 1e-9);
    tn_state_free(s);
}

/* The paper's scenario: the weights its file gives reach the model, and D sums them. */
static void scenario_weights_reach_damage(void **ctx)
{
    static tn_scenario sc;
    static tn_damage d;
    /* models/scenarios/paper-push.yaml, damage.weights */
    static const struct { const char *link; double w; } file[] = {
        {"head", 3.0},      {"torso", 0.5},     {"pelvis", 0.3},      {"r_thigh", 0.3},
        {"l_thigh", 0.3},   {"r_hand", 0.7},    {"l_hand", 0.7},      {"r_forearm", 0.7},
        {"l_forearm", 0.7}, {"r_upper_arm", 0.5}, {"l_upper_arm", 0.5}, {"r_shank", 0.3},
        {"l_shank", 0.3},   {"r_foot", 0.0},    {"l_foot", 0.0},
    };
    tn_error err;
    tn_state *s;
    double want = 0.0;
    size_t i;
    (void)ctx;
    assert_int_equal(tn_scenario_load(&sc, "models/scenarios/paper-push.yaml", NULL, &err), TN_OK);
    assert_int_equal(sc.model.nlink, 15);
    s = tn_state_new(&sc.model);
    tn_kinematics(&sc.model, s);
    tn_damage_init(&d, &sc.model, -1);
    for (i = 0; i < sizeof file / sizeof file[0]; i++) {
        int l = tn_model_link_index(&sc.model, file[i].link);
        assert_true(l >= 0);
        assert_true(sc.model.link_damage_weight[l] == file[i].w);
        s->link_floor_force[l][2] = 100.0 * (double)(i + 1); /* a distinct peak per link */
        want += file[i].w * 100.0 * (double)(i + 1);
    }
    tn_damage_record(&d, &sc.model, s);
    assert_true(fabs(d.damage - want) < 1e-9 * want);
    tn_state_free(s);
}

/* A box, a sphere and a capsule lying down dropped from rest: the first touch and impact
 * speed are free fall's, t = sqrt(2h/g) and v = g t, to within the step at which the touch is
 * seen. The body is heavy and the floor undamped here, so that within that step the floor (at
 * most 4 k v dt) slows it by < 0.01 m/s. */
static void drop_first_impact_is_free_fall(void **ctx)
{
    static tn_model m;
    static tn_damage d;
    static const double along_x[9] = {0, 0, 1, 1, 0, 0, 0, 1, 0};
    const struct { int type; double size[3], bottom; const char *name; } shapes[] = {
        {TN_GEOM_BOX, {0.2, 0.2, 0.2}, 0.1, "box"}, {TN_GEOM_SPHERE, {0.1, 0, 0}, 0.1, "sphere"},
        {TN_GEOM_CAPSULE, {0.05, 0.3, 0}, 0.05, "capsule"}};
    double inertia[6] = {0.7, 0.7, 0.7, 0, 0, 0}, zero[3] = {0, 0, 0}, h = 0.5;
    double g = 9.81, t_fall = sqrt(2 * h / g), t;
    tn_state *s;
    int i, k;
    (void)ctx;
    for (k = 0; k < 3; k++) {
        tn_model_init(&m, "drop", 1);
        tn_model_add_link(&m, "body", -1, NULL, zero, 100.0, zero, inertia, NULL);
        tn_model_add_geom(&m, 0, (tn_geom_type)shapes[k].type, zero,
                          shapes[k].type == TN_GEOM_CAPSULE ? along_x : NULL, shapes[k].size, NULL);
        m.opt.floor_enabled = 1;
        m.opt.floor_damping = 0.0;
        assert_int_equal(tn_model_finish(&m, NULL), TN_OK);
        s = tn_state_new(&m);
        s->q[2] = shapes[k].bottom + h; /* the lowest point h above the floor */
        tn_kinematics(&m, s);
        tn_damage_init(&d, &m, 0);
        tn_damage_record(&d, &m, s);
        for (i = 0; i < 600; i++) {
            assert_int_equal(tn_step(&m, NULL, s), TN_OK);
            tn_damage_record(&d, &m, s);
        }
        t = d.link_first_impact[0];
        printf("    %s: first impact %.6f s (free fall %.6f s), speed %.5f m/s (g t %.5f m/s)\n",
               shapes[k].name, t, t_fall, d.link_impact_speed[0], g * t_fall);
        assert_true(t >= t_fall && t <= t_fall + m.opt.timestep + 1e-12);
        /* at the first step past the touch the spring has acted for less than a step */
        assert_true(fabs(d.link_impact_speed[0] - g * t_fall) < g * m.opt.timestep + 0.01);
        assert_true(d.link_peak_force[0] > 2 * 100.0 * g); /* the landing is harder than standing */
        tn_state_free(s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(hic_of_constant_pulse),
        cmocka_unit_test(hic_of_half_sine),
        cmocka_unit_test(damage_and_impulse_from_forces),
        cmocka_unit_test(scenario_weights_reach_damage),
        cmocka_unit_test(drop_first_impact_is_free_fall),
    };
    return cmocka_run_group_tests_name("damage", tests, NULL, NULL);
}
