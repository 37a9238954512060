/* Floor contact, friction, joint limits and pushes against analytic expectations. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "models.h"

/* A free box of mass m and edge a, with the floor on. */
static void box_model(tn_model *m, double mass, double a)
{
    double I = mass * a * a / 6, inertia[6] = {I, I, I, 0, 0, 0}, zero[3] = {0, 0, 0};
    tn_model_init(m, "box", 1);
    tn_model_add_link(m, "box", -1, NULL, zero, mass, zero, inertia, NULL);
    m->link_box_size[0][0] = m->link_box_size[0][1] = m->link_box_size[0][2] = a;
    m->opt.floor_enabled = 1;
    assert_int_equal(tn_model_finish(m, NULL), TN_OK);
}

static void settle(const tn_model *m, tn_state *s, double seconds)
{
    int i, n = (int)(seconds / m->opt.timestep + 0.5);
    for (i = 0; i < n; i++)
        assert_int_equal(tn_step(m, NULL, s), TN_OK);
}

/* At rest the four bottom corners carry the weight: depth = m g / (4 k). */
static void box_rests_at_static_penetration(void **ctx)
{
    static tn_model m;
    tn_state *s;
    double expected, depth;
    (void)ctx;
    box_model(&m, 2.0, 0.2);
    s = tn_state_new(&m);
    s->q[2] = 0.15;
    settle(&m, s, 3.0);
    expected = 2.0 * 9.81 / (4 * m.opt.floor_stiffness);
    depth = -(s->q[2] - 0.1);
    printf("    static penetration %.6g m, expected %.6g m\n", depth, expected);
    assert_true(fabs(depth - expected) / expected < 0.01);
    assert_true(fabs(s->link_floor_force[0][2] - 2.0 * 9.81) < 0.01 * 2.0 * 9.81);
    tn_state_free(s);
}

/* With light damping a dropped box bounces, each apex lower than the one before. */
static void damped_box_bounces_lower(void **ctx)
{
    static tn_model m;
    tn_state *s;
    double apex[8], prev_v = 0;
    int n = 0, i;
    (void)ctx;
    box_model(&m, 2.0, 0.2);
    m.opt.floor_damping = 4.0;
    s = tn_state_new(&m);
    s->q[2] = 0.6;
    for (i = 0; i < 6000 && n < 4; i++) {
        assert_int_equal(tn_step(&m, NULL, s), TN_OK);
        if (prev_v > 0 && s->v[2] <= 0 && s->time > 0.1)
            apex[n++] = s->q[2];
        prev_v = s->v[2];
    }
    assert_true(n >= 3);
    for (i = 1; i < n; i++) {
        printf("    apex %d: %.4f m\n", i, apex[i]);
        assert_true(apex[i] < apex[i - 1] - 1e-4);
    }
    assert_true(apex[0] < 0.6);
    tn_state_free(s);
}

/* A block sliding at v stops after v^2 / (2 mu g). */
static void sliding_block_stops(void **ctx)
{
    static tn_model m;
    tn_state *s;
    double v0 = 2.0, mu = 0.5, x0, expected, travelled;
    int i;
    (void)ctx;
    box_model(&m, 2.0, 0.2);
    m.opt.floor_friction = mu;
    s = tn_state_new(&m);
    s->q[2] = 0.1 - 2.0 * 9.81 / (4 * m.opt.floor_stiffness);
    settle(&m, s, 0.5);
    x0 = s->q[0];
    s->v[0] = v0;
    for (i = 0; i < 3000; i++)
        assert_int_equal(tn_step(&m, NULL, s), TN_OK);
    travelled = s->q[0] - x0;
    expected = v0 * v0 / (2 * mu * 9.81);
    printf("    slid %.4f m, expected %.4f m\n", travelled, expected);
    assert_true(fabs(travelled - expected) / expected < 0.02);
    assert_true(fabs(s->v[0]) < 1e-3);
    tn_state_free(s);
}

/* A horizontal force below mu m g does not move a resting block: no creep. */
static void static_friction_holds(void **ctx)
{
    static tn_model m;
    tn_state *s;
    tn_input in;
    double x1, x2;
    int i;
    (void)ctx;
    box_model(&m, 2.0, 0.2);
    m.opt.floor_friction = 0.5;
    s = tn_state_new(&m);
    s->q[2] = 0.1 - 2.0 * 9.81 / (4 * m.opt.floor_stiffness);
    settle(&m, s, 0.5);
    tn_input_clear(&in);
    in.tau[0] = 0.8 * 0.5 * 2.0 * 9.81; /* 80 % of the friction limit, at the centre of mass */
    for (i = 0; i < 1000; i++)
        assert_int_equal(tn_step(&m, &in, s), TN_OK);
    x1 = s->q[0];
    for (i = 0; i < 2000; i++)
        assert_int_equal(tn_step(&m, &in, s), TN_OK);
    x2 = s->q[0];
    printf("    held: moved %.3g m elastically, then %.3g m in 2 s\n", x1, x2 - x1);
    assert_true(fabs(x1) < 1e-3);
    assert_true(fabs(x2 - x1) < 1e-7);
    /* and 120 % of the limit does slide */
    in.tau[0] = 1.2 * 0.5 * 2.0 * 9.81;
    for (i = 0; i < 1000; i++)
        assert_int_equal(tn_step(&m, &in, s), TN_OK);
    assert_true(s->q[0] - x2 > 0.05);
    tn_state_free(s);
}

/* Past a limit the joint is pushed back; inside the range only the viscous torque acts. */
static void joint_limits_push_back(void **ctx)
{
    static tn_model m;
    tn_state *s;
    double tau[TN_MAX_NV];
    (void)ctx;
    tt_random_model(&m, 3, 1, 1);
    m.dof_range[0][0] = -0.5;
    m.dof_range[0][1] = 0.5;
    m.dof_damping[0] = 2.0;
    m.dof_limit_stiffness[0] = 300.0;
    m.dof_limit_damping[0] = 10.0;
    s = tn_state_new(&m);
    s->q[7] = 0.2; s->v[6] = 1.5;
    tn_passive_torques(&m, s, tau);
    assert_true(fabs(tau[6] - (-2.0 * 1.5)) < 1e-12);
    s->q[7] = 0.7; s->v[6] = 0.0;
    tn_passive_torques(&m, s, tau);
    assert_true(fabs(tau[6] - 300.0 * (0.5 - 0.7)) < 1e-12);
    s->q[7] = -0.6; s->v[6] = -1.0;
    tn_passive_torques(&m, s, tau);
    assert_true(fabs(tau[6] - (300.0 * 0.1 + 10.0 + 2.0)) < 1e-12);
    /* past the upper limit and moving: the spring, the limit damper and the viscous torque */
    s->q[7] = 0.7; s->v[6] = 0.8;
    tn_passive_torques(&m, s, tau);
    assert_true(fabs(tau[6] - (300.0 * (0.5 - 0.7) - 10.0 * 0.8 - 2.0 * 0.8)) < 1e-12);
    s->q[7] = 0.7; s->v[6] = -0.8; /* moving back in: the dampers still resist the motion */
    tn_passive_torques(&m, s, tau);
    assert_true(fabs(tau[6] - (300.0 * (0.5 - 0.7) + 10.0 * 0.8 + 2.0 * 0.8)) < 1e-12);
    assert_true(tau[0] == 0 && tau[5] == 0);
    /* and dynamically: released past the limit, it ends inside the range */
    m.opt.gravity[2] = 0;
    s->q[7] = 0.9; s->v[6] = 0;
    settle(&m, s, 2.0);
    assert_true(s->q[7] < 0.5 + 1e-3 && s->q[7] > -0.5);
    tn_state_free(s);
}

/* Before any contact, a push changes the linear momentum by F dt: exactly in the dynamics; the
 * integrator's error in the spinning orientation leaves a relative 1e-8. */
static void push_impulse_is_exact(void **ctx)
{
    static tn_model m;
    tn_state *s;
    tn_input in;
    double p0[3], L0[3], p1[3], L1[3];
    int i, k;
    (void)ctx;
    tt_random_model(&m, 6, 1, 3);
    m.opt.gravity[2] = 0;
    s = tn_state_new(&m);
    tn_input_clear(&in);
    in.npush = 1;
    in.push[0].link = 2;
    memcpy(in.push[0].point, m.link_com[2], sizeof in.push[0].point);
    in.push[0].force[0] = -100;
    in.push[0].force[2] = 20;
    in.push[0].start = 0.05;
    in.push[0].duration = 0.1;
    tn_momentum(&m, s, p0, L0);
    for (i = 0; i < 300; i++)
        assert_int_equal(tn_step(&m, &in, s), TN_OK);
    tn_momentum(&m, s, p1, L1);
    for (k = 0; k < 3; k++) {
        printf("    axis %d: momentum change %.12g, F dt %.12g\n", k, p1[k] - p0[k],
               in.push[0].force[k] * 0.1);
        assert_true(fabs(p1[k] - p0[k] - in.push[0].force[k] * 0.1) < 1e-8 * 10);
    }
    tn_state_free(s);
}

/* With every damper off and no friction, contact creates no energy: a box dropped tumbling. */
static void contact_creates_no_energy(void **ctx)
{
    static tn_model m;
    tn_state *s;
    double e0, k, p, worst = -1, n;
    int i, l;
    (void)ctx;
    box_model(&m, 2.0, 0.2);
    m.link_box_size[0][2] = 0.4; /* a brick, so it tumbles */
    m.opt.floor_damping = 0;
    m.opt.floor_friction = 0;
    assert_int_equal(tn_model_finish(&m, NULL), TN_OK);
    s = tn_state_new(&m);
    s->q[2] = 0.6;
    s->q[3] = 0.9; s->q[4] = 0.3; s->q[5] = -0.2; s->q[6] = 0.1;
    n = sqrt(0.81 + 0.09 + 0.04 + 0.01);
    for (i = 3; i < 7; i++)
        s->q[i] /= n;
    s->v[3] = 3.0; s->v[4] = -2.0; s->v[0] = 0.5;
    tn_energy(&m, s, &k, &p);
    e0 = k + p;
    for (i = 0; i < 4000; i++) {
        double elastic = 0;
        int c;
        assert_int_equal(tn_step(&m, NULL, s), TN_OK);
        tn_energy(&m, s, &k, &p);
        /* the floor's springs store energy too */
        for (l = 0; l < m.nlink; l++)
            for (c = 0; c < TN_BOX_CORNERS; c++) {
                double f = s->contact_force[l][c][2];
                elastic += 0.5 * f * f / m.opt.floor_stiffness;
            }
        if ((k + p + elastic - e0) / fabs(e0) > worst)
            worst = (k + p + elastic - e0) / fabs(e0);
    }
    printf("    largest energy gain %.3g of the start\n", worst);
    assert_true(worst < 0.005);
    tn_state_free(s);
}

/* The floor force on a box of edge 0.2 resting level 2 mm deep (100 N per corner, 400 N in all)
 * and moving at (vx, vy); stuck: the corners' anchors sit (dx, dy) behind them. */
static void floor_force(double vx, double vy, int stuck, double dx, double dy, double f[3])
{
    static tn_model m;
    tn_state *s;
    int k;
    box_model(&m, 2.0, 0.2);
    s = tn_state_new(&m);
    s->q[2] = 0.1 - 0.002;
    s->v[0] = vx;
    s->v[1] = vy;
    tn_kinematics(&m, s);
    for (k = 0; k < TN_BOX_CORNERS; k++) {
        s->contact_stuck[0][k] = (unsigned char)stuck;
        s->contact_anchor[0][k][0] = (k & 1 ? 0.1 : -0.1) - dx;
        s->contact_anchor[0][k][1] = (k & 2 ? 0.1 : -0.1) - dy;
    }
    assert_int_equal(tn_contact_forces(&m, s), 4);
    memcpy(f, s->link_floor_force[0], 3 * sizeof(double));
    tn_state_free(s);
}

static void assert_force(const double f[3], double fx, double fy, double fz)
{
    printf("    floor force (%.9g, %.9g, %.9g), expected (%g, %g, %g)\n", f[0], f[1], f[2], fx, fy, fz);
    assert_true(fabs(f[0] - fx) < 1e-9 && fabs(f[1] - fy) < 1e-9 && fabs(f[2] - fz) < 1e-9);
}

/* Coulomb friction opposes the sliding velocity along x, y and diagonally, mu * N in size past
 * the slip speed (mu 0.8, N 400 N: 320 N); below it, on first touch, it is regularized, mu N v /
 * v_slip (v_slip 0.01 m/s); a stuck corner pulls back toward its anchor with k per metre, up to
 * mu N. */
static void friction_along_y_and_diagonally(void **ctx)
{
    double f[3];
    (void)ctx;
    floor_force(0.0, 0.5, 0, 0, 0, f);
    assert_force(f, 0.0, -320.0, 400.0);
    floor_force(0.0, -0.5, 0, 0, 0, f);
    assert_force(f, 0.0, 320.0, 400.0);
    floor_force(-0.5, 0.0, 0, 0, 0, f);
    assert_force(f, 320.0, 0.0, 400.0);
    floor_force(0.3, 0.4, 0, 0, 0, f); /* |v| = 0.5 along (0.6, 0.8) */
    assert_force(f, -192.0, -256.0, 400.0);
    /* first touch, slower than v_slip: 0.8 * 400 / 0.01 = 32000 N s/m times v */
    floor_force(0.003, -0.004, 0, 0, 0, f);
    assert_force(f, -96.0, 128.0, 400.0);
    floor_force(0.0, 0.002, 0, 0, 0, f);
    assert_force(f, 0.0, -64.0, 400.0);
    /* stuck 0.1 mm along y ahead of the anchors: 4 corners * 5e4 N/m * 1e-4 m, under the cap */
    floor_force(0.0, 0.0, 1, 0.0, 1e-4, f);
    assert_force(f, 0.0, -20.0, 400.0);
    /* stuck and dragged 5 mm diagonally: 4 * 250 N of spring, capped at 320 N along (0.6, 0.8) */
    floor_force(0.0, 0.0, 1, 0.003, 0.004, f);
    assert_force(f, -192.0, -256.0, 400.0);
    /* stuck and moving along y: the tangential damper adds -c v per corner (150 N s/m) */
    floor_force(0.0, 0.1, 1, 0.0, 0.0, f);
    assert_force(f, 0.0, -60.0, 400.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(box_rests_at_static_penetration),
        cmocka_unit_test(damped_box_bounces_lower),
        cmocka_unit_test(sliding_block_stops),
        cmocka_unit_test(static_friction_holds),
        cmocka_unit_test(joint_limits_push_back),
        cmocka_unit_test(push_impulse_is_exact),
        cmocka_unit_test(contact_creates_no_energy),
        cmocka_unit_test(friction_along_y_and_diagonally),
    };
    return cmocka_run_group_tests_name("contact", tests, NULL, NULL);
}
