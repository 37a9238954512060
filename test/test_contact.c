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
    {
        const double size[3] = {a, a, a};
        assert_int_equal(tn_model_add_geom(m, 0, TN_GEOM_BOX, zero, NULL, size, NULL), 0);
    }
    m->opt.floor_enabled = 1;
    assert_int_equal(tn_model_finish(m, NULL), TN_OK);
}

/* A free sphere of mass m and radius r (solid: I = 2/5 m r^2), or a capsule of radius r and
 * segment length len lying along x (axis 0), y (1) or standing along z (2), with inertia I
 * about each axis given (iso) -- its rolling speed depends only on I about its axis. */
static void round_model(tn_model *m, int type, double mass, double r, double len, int axis,
                        double iso)
{
    /* the capsule's z along the link's x, y or z (rotation columns: its x, y, z) */
    static const double along[3][9] = {{0, 0, 1, 1, 0, 0, 0, 1, 0},
                                       {0, 1, 0, 0, 0, 1, 1, 0, 0},
                                       {1, 0, 0, 0, 1, 0, 0, 0, 1}};
    double I = iso > 0 ? iso : 0.4 * mass * r * r, inertia[6] = {I, I, I, 0, 0, 0};
    double zero[3] = {0, 0, 0}, size[3] = {r, len, 0};
    tn_model_init(m, type == TN_GEOM_SPHERE ? "ball" : "capsule", 1);
    tn_model_add_link(m, "body", -1, NULL, zero, mass, zero, inertia, NULL);
    assert_int_equal(tn_model_add_geom(m, 0, (tn_geom_type)type, zero, along[axis], size, NULL), 0);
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

static void bounces_lower(tn_model *m);
static void round_model(tn_model *m, int type, double mass, double r, double len, int axis,
                        double iso);

/* With light damping a dropped box bounces, each apex lower than the one before; so does a
 * ball. */
static void damped_box_bounces_lower(void **ctx)
{
    static tn_model m;
    (void)ctx;
    box_model(&m, 2.0, 0.2);
    bounces_lower(&m);
    round_model(&m, TN_GEOM_SPHERE, 2.0, 0.1, 0, 2, 0);
    bounces_lower(&m);
}

static void bounces_lower(tn_model *m)
{
    tn_state *s;
    double apex[8], prev_v = 0;
    int n = 0, i;
    m->opt.floor_damping = 4.0;
    s = tn_state_new(m);
    s->q[2] = 0.6;
    for (i = 0; i < 6000 && n < 4; i++) {
        assert_int_equal(tn_step(m, NULL, s), TN_OK);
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

/* A 2 kg body at rest on a floor of friction 0.5, settled from the depth its weight gives:
 * 80 % of the friction limit at its centre of mass moves it only elastically (no creep over
 * 2 s), 120 % slides it. */
static void holds_then_slides(const char *what, tn_model *m, double depth)
{
    tn_state *s;
    tn_input in;
    double x1, x2;
    int i;
    m->opt.floor_friction = 0.5;
    s = tn_state_new(m);
    s->q[2] = 0.1 - depth;
    settle(m, s, 0.5);
    tn_input_clear(&in);
    in.tau[0] = 0.8 * 0.5 * 2.0 * 9.81; /* 80 % of the friction limit, at the centre of mass */
    for (i = 0; i < 1000; i++)
        assert_int_equal(tn_step(m, &in, s), TN_OK);
    x1 = s->q[0];
    for (i = 0; i < 2000; i++)
        assert_int_equal(tn_step(m, &in, s), TN_OK);
    x2 = s->q[0];
    printf("    %s held: moved %.3g m elastically, then %.3g m in 2 s\n", what, x1, x2 - x1);
    assert_true(fabs(x1) < 1e-3);
    assert_true(fabs(x2 - x1) < 1e-7);
    /* and 120 % of the limit does slide */
    in.tau[0] = 1.2 * 0.5 * 2.0 * 9.81;
    for (i = 0; i < 1000; i++)
        assert_int_equal(tn_step(m, &in, s), TN_OK);
    assert_true(s->q[0] - x2 > 0.05);
    tn_state_free(s);
}

/* A horizontal force below mu m g does not move a resting block: no creep. */
static void static_friction_holds(void **ctx)
{
    static tn_model m;
    (void)ctx;
    box_model(&m, 2.0, 0.2);
    holds_then_slides("box", &m, 2.0 * 9.81 / (4 * m.opt.floor_stiffness));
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

/* Dropped tumbling from 0.6 m with every damper and friction off: kinetic + potential + the
 * floor springs' energy never grows by more than 0.5 % of the start. */
static void tumbles_without_energy_gain(const tn_model *m)
{
    tn_state *s;
    double e0, k, p, worst = -1, n;
    int i, c;
    s = tn_state_new(m);
    s->q[2] = 0.6;
    s->q[3] = 0.9; s->q[4] = 0.3; s->q[5] = -0.2; s->q[6] = 0.1;
    n = sqrt(0.81 + 0.09 + 0.04 + 0.01);
    for (i = 3; i < 7; i++)
        s->q[i] /= n;
    s->v[3] = 3.0; s->v[4] = -2.0; s->v[0] = 0.5;
    tn_energy(m, s, &k, &p);
    e0 = k + p;
    for (i = 0; i < 4000; i++) {
        double elastic = 0;
        assert_int_equal(tn_step(m, NULL, s), TN_OK);
        tn_energy(m, s, &k, &p);
        /* the floor's springs store energy too */
        for (c = 0; c < s->ncontact; c++) {
            double f = s->contact[c].force[2];
            elastic += 0.5 * f * f / m->opt.floor_stiffness;
        }
        if ((k + p + elastic - e0) / fabs(e0) > worst)
            worst = (k + p + elastic - e0) / fabs(e0);
    }
    printf(" largest energy gain %.3g of the start\n", worst);
    assert_true(worst < 0.005);
    tn_state_free(s);
}

/* With every damper off and no friction, contact creates no energy: a brick and a capsule
 * dropped tumbling. The capsule's ends are light (about 0.6 kg of effective mass on 5e4 N/m
 * each), so it takes a 0.5 ms step for the same bound (at 1 ms RK4 gains 1.3 %, at 0.2 ms
 * 0.02 %: the integrator's error, not the contact's). */
static void contact_creates_no_energy(void **ctx)
{
    static tn_model m;
    (void)ctx;
    box_model(&m, 2.0, 0.2);
    m.geom_size[0][2] = 0.4; /* a brick, so it tumbles */
    m.opt.floor_damping = 0;
    m.opt.floor_friction = 0;
    assert_int_equal(tn_model_finish(&m, NULL), TN_OK);
    printf("    brick:");
    tumbles_without_energy_gain(&m);
    round_model(&m, TN_GEOM_CAPSULE, 2.0, 0.05, 0.3, 0, 0.02);
    m.opt.floor_damping = 0;
    m.opt.floor_friction = 0;
    m.opt.timestep = 0.0005;
    printf("    capsule:");
    tumbles_without_energy_gain(&m);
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
    for (k = 0; k < TN_BOX_CORNERS; k++) { /* the box's corners are points 0 to 7 */
        s->contact_stuck[k] = (unsigned char)stuck;
        s->contact_anchor[k][0] = (k & 1 ? 0.1 : -0.1) - dx;
        s->contact_anchor[k][1] = (k & 2 ? 0.1 : -0.1) - dy;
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

/* A sphere rests on one point, depth m g / k; a capsule lying down on its two ends, m g / (2 k)
 * each; standing up, on its lower end, m g / k. The step's contact list says which geometry
 * and point touch, how deep and with what force. */
static void round_rests_at_static_penetration(void **ctx)
{
    static tn_model m;
    const struct { int type, axis, points; double height; } cases[] = {
        {TN_GEOM_SPHERE, 2, 1, 0.1}, {TN_GEOM_CAPSULE, 0, 2, 0.1}, {TN_GEOM_CAPSULE, 1, 2, 0.1},
        {TN_GEOM_CAPSULE, 2, 1, 0.1 + 0.15}};
    int c, i;
    (void)ctx;
    for (c = 0; c < 4; c++) {
        tn_state *s;
        double expected, depth, k;
        round_model(&m, cases[c].type, 2.0, 0.1, 0.3, cases[c].axis, 0.05);
        k = m.opt.floor_stiffness;
        s = tn_state_new(&m);
        s->q[2] = cases[c].height + 0.02;
        settle(&m, s, 3.0);
        expected = 2.0 * 9.81 / (cases[c].points * k);
        depth = -(s->q[2] - cases[c].height);
        printf("    %s along %c: penetration %.6g m, expected %.6g m, %d contacts\n",
               cases[c].type == TN_GEOM_SPHERE ? "sphere" : "capsule", "xyz"[cases[c].axis],
               depth, expected, s->ncontact);
        assert_true(fabs(depth - expected) / expected < 0.01);
        assert_true(fabs(s->link_floor_force[0][2] - 2.0 * 9.81) < 0.01 * 2.0 * 9.81);
        assert_int_equal(s->ncontact, cases[c].points);
        for (i = 0; i < s->ncontact; i++) {
            const tn_contact *t = &s->contact[i];
            assert_int_equal(t->geom, 0);
            /* standing, the lower end (along -z) touches */
            assert_int_equal(t->point, cases[c].points == 2 ? i : cases[c].axis == 2 ? 0 : 0);
            assert_true(fabs(t->depth - expected) / expected < 0.01);
            assert_true(fabs(t->pos[2] + t->depth) < 1e-12); /* the floor is at 0 */
            assert_true(fabs(t->force[2] - k * t->depth) < 1e-6 * k * t->depth + 1e-9);
        }
        tn_state_free(s);
    }
}

/* The floor force on a ball of radius 0.1 resting 2 mm deep (one point: 100 N) and moving at
 * (vx, vy), its anchor (dx, dy) behind when stuck: as a box corner's. */
static void ball_force(double vx, double vy, int stuck, double dx, double dy, double f[3])
{
    static tn_model m;
    tn_state *s;
    round_model(&m, TN_GEOM_SPHERE, 2.0, 0.1, 0, 2, 0);
    s = tn_state_new(&m);
    s->q[2] = 0.1 - 0.002;
    s->v[0] = vx;
    s->v[1] = vy;
    tn_kinematics(&m, s);
    s->contact_stuck[0] = (unsigned char)stuck;
    s->contact_anchor[0][0] = -dx;
    s->contact_anchor[0][1] = -dy;
    assert_int_equal(tn_contact_forces(&m, s), 1);
    memcpy(f, s->link_floor_force[0], 3 * sizeof(double));
    assert_int_equal(s->ncontact, 1);
    assert_true(s->contact[0].force[0] == f[0] && s->contact[0].force[2] == f[2]);
    assert_true(fabs(s->contact[0].depth - 0.002) < 1e-15);
    tn_state_free(s);
}

/* mu N against the sliding velocity (mu 0.8, N 100 N), regularized below v_slip on first touch,
 * the stick spring k per metre up to mu N, the tangential damper */
static void ball_friction(void **ctx)
{
    double f[3];
    (void)ctx;
    ball_force(0.3, 0.4, 0, 0, 0, f);
    assert_force(f, -48.0, -64.0, 100.0);
    ball_force(0.003, -0.004, 0, 0, 0, f); /* 0.8 * 100 / 0.01 = 8000 N s/m times v */
    assert_force(f, -24.0, 32.0, 100.0);
    ball_force(0.0, 0.0, 1, 0.0, 1e-4, f); /* 5e4 N/m * 1e-4 m */
    assert_force(f, 0.0, -5.0, 100.0);
    ball_force(0.0, 0.0, 1, 0.003, 0.004, f); /* 250 N of spring capped at 80 N */
    assert_force(f, -48.0, -64.0, 100.0);
    ball_force(0.0, 0.1, 1, 0.0, 0.0, f); /* -c v = -150 * 0.1 */
    assert_force(f, 0.0, -15.0, 100.0);
}

/* A ball sliding without spin at v0: friction mu m g slows it and spins it up until it rolls,
 * at v0 / (1 + I / (m r^2)) (5/7 v0 for a solid ball), after sliding
 * v0^2 (1 - (v/v0)^2) / (2 mu g); then it rolls on: a rolling ball does not stop. The same
 * for a capsule rolling across its axis; along its axis it cannot roll and stops after
 * v0^2 / (2 mu g), as the box does. */
static void round_slides_then_rolls(void **ctx)
{
    static tn_model m;
    const double v0 = 2.0, mu = 0.5, g = 9.81, mass = 2.0, r = 0.1;
    const struct { int type, axis; double I; } cases[] = {
        {TN_GEOM_SPHERE, 2, 0.4 * 2.0 * 0.1 * 0.1}, {TN_GEOM_SPHERE, 2, 2.0 * 0.1 * 0.1},
        {TN_GEOM_CAPSULE, 1, 0.5 * 2.0 * 0.1 * 0.1}, {TN_GEOM_CAPSULE, 0, 0.02}};
    int c, i;
    (void)ctx;
    for (c = 0; c < 4; c++) {
        tn_state *s;
        int rolls = cases[c].axis != 0;
        double v1 = rolls ? v0 / (1 + cases[c].I / (mass * r * r)) : 0.0, x0, x1, vmid;
        double slid = (v0 * v0 - v1 * v1) / (2 * mu * g), travelled, spin, speed;
        round_model(&m, cases[c].type, mass, r, 0.3, cases[c].axis, cases[c].I);
        m.opt.floor_friction = mu;
        s = tn_state_new(&m);
        s->q[2] = r - mass * g / ((rolls && cases[c].type == TN_GEOM_SPHERE ? 1 : 2) *
                                  m.opt.floor_stiffness);
        settle(&m, s, 0.5);
        x0 = s->q[0];
        s->v[0] = v0;
        /* the slide lasts (v0 - v1) / (mu g): at most 0.41 s here */
        for (i = 0; i < 1000; i++)
            assert_int_equal(tn_step(&m, NULL, s), TN_OK);
        vmid = s->link_vel[0][0]; /* world axes (v is in the turning body's) */
        x1 = s->q[0];
        for (i = 0; i < 1000; i++)
            assert_int_equal(tn_step(&m, NULL, s), TN_OK);
        /* distance slid: where the ball would be had it rolled at v1 since, less that */
        travelled = x1 - x0 - v1 * (1.0 - (v0 - v1) / (mu * g));
        speed = s->link_vel[0][0];
        spin = s->link_vel[0][4] * r; /* rolling: the world spin about y times r is the speed */
        printf("    %s I %.3g: speed %.4f m/s after 1 s, %.4f after 2 s, expected %.4f; "
               "slid %.4f m, expected %.4f\n", cases[c].type == TN_GEOM_SPHERE ? "ball" :
               rolls ? "capsule across" : "capsule along", cases[c].I, vmid, speed, v1,
               travelled, slid);
        assert_true(fabs(travelled - slid) < 0.02 * slid);
        if (rolls) {
            assert_true(fabs(vmid - v1) < 0.01 * v1);
            assert_true(fabs(speed - v1) < 0.01 * v1); /* still rolling, as fast */
            assert_true(fabs(spin - speed) < 0.01 * v1);
            assert_true(fabs(s->link_vel[0][1]) < 1e-6 * v1);
        } else
            assert_true(fabs(speed) < 1e-3);
        tn_state_free(s);
    }
}

/* A horizontal force below mu m g does not move a capsule lying along it (it cannot roll
 * that way); 120 % of the limit slides it. */
static void round_static_friction_holds(void **ctx)
{
    static tn_model m;
    (void)ctx;
    round_model(&m, TN_GEOM_CAPSULE, 2.0, 0.1, 0.3, 0, 0.05);
    holds_then_slides("capsule", &m, 2.0 * 9.81 / (2 * m.opt.floor_stiffness));
}

/* A box given turned a quarter about z (edges 0.4 x 0.2 x 0.2 along its own axes) is the box
 * 0.2 x 0.4 x 0.2 of the link: the same corners, at rest the same depth m g / (4 k). */
static void rotated_box_is_the_turned_box(void **ctx)
{
    static tn_model a, b;
    static const double quarter[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
    const double zero[3] = {0, 0, 0}, sa[3] = {0.2, 0.4, 0.2}, sb[3] = {0.4, 0.2, 0.2};
    double inertia[6] = {0.02, 0.01, 0.02, 0, 0, 0}, ca[TN_BOX_CORNERS][3];
    tn_state *s;
    int k, j, found;
    (void)ctx;
    tn_model_init(&a, "a", 1);
    tn_model_add_link(&a, "box", -1, NULL, zero, 2.0, zero, inertia, NULL);
    b = a;
    assert_int_equal(tn_model_add_geom(&a, 0, TN_GEOM_BOX, zero, NULL, sa, NULL), 0);
    assert_int_equal(tn_model_add_geom(&b, 0, TN_GEOM_BOX, zero, quarter, sb, NULL), 0);
    a.opt.floor_enabled = b.opt.floor_enabled = 1;
    assert_int_equal(tn_model_finish(&a, NULL), TN_OK);
    assert_int_equal(tn_model_finish(&b, NULL), TN_OK);
    assert_int_equal(b.geom_rotated[0], 1);
    s = tn_state_new(&a);
    s->q[2] = 0.1 - 0.002; /* level, 2 mm deep: four corners touch */
    tn_kinematics(&a, s);
    assert_int_equal(tn_contact_forces(&a, s), 4);
    for (k = 0; k < 4; k++)
        memcpy(ca[k], s->contact[k].pos, sizeof ca[k]);
    tn_kinematics(&b, s);
    assert_int_equal(tn_contact_forces(&b, s), 4);
    for (k = 0; k < 4; k++) {
        for (j = 0, found = 0; j < 4; j++)
            found += fabs(ca[j][0] - s->contact[k].pos[0]) < 1e-12 &&
                     fabs(ca[j][1] - s->contact[k].pos[1]) < 1e-12 &&
                     fabs(ca[j][2] - s->contact[k].pos[2]) < 1e-12;
        assert_int_equal(found, 1);
    }
    tn_state_reset(&b, s);
    s->q[2] = 0.12;
    settle(&b, s, 2.0);
    printf("    turned box at rest %.6g m deep, expected %.6g m\n", 0.1 - s->q[2],
           2.0 * 9.81 / (4 * b.opt.floor_stiffness));
    assert_true(fabs((0.1 - s->q[2]) / (2.0 * 9.81 / (4 * b.opt.floor_stiffness)) - 1) < 0.01);
    tn_state_free(s);
}

/* Geometry the model cannot use is refused when it is finished. */
static void bad_geometry_is_refused(void **ctx)
{
    static tn_model m;
    static const double mirror[9] = {-1, 0, 0, 0, 1, 0, 0, 0, 1}, skew[9] = {1, 0.1, 0, 0, 1, 0,
                                                                             0, 0, 1};
    const double zero[3] = {0, 0, 0}, neg[3] = {-0.1, 0.1, 0};
    tn_error err;
    (void)ctx;
    round_model(&m, TN_GEOM_SPHERE, 1.0, 0.1, 0, 2, 0);
    m.geom_type[0] = 7;
    assert_int_equal(tn_model_finish(&m, &err), TN_ERR_MODEL);
    printf("    %s\n", err.message);
    assert_non_null(strstr(err.message, "unknown type 7"));
    m.geom_type[0] = TN_GEOM_SPHERE;
    m.geom_size[0][0] = 0;
    assert_int_equal(tn_model_finish(&m, &err), TN_ERR_MODEL);
    assert_non_null(strstr(err.message, "radius > 0"));
    m.geom_size[0][0] = 0.1;
    memcpy(m.geom_rot[0], mirror, sizeof mirror);
    assert_int_equal(tn_model_finish(&m, &err), TN_ERR_MODEL);
    assert_non_null(strstr(err.message, "mirrored"));
    memcpy(m.geom_rot[0], skew, sizeof skew);
    assert_int_equal(tn_model_finish(&m, &err), TN_ERR_MODEL);
    assert_non_null(strstr(err.message, "not a rotation"));
    assert_int_equal(tn_model_add_geom(&m, 3, TN_GEOM_BOX, zero, NULL, neg, &err), -1);
    m.ngeom = 1;
    memcpy(m.geom_rot[0], (double[9]){1, 0, 0, 0, 1, 0, 0, 0, 1}, sizeof mirror);
    m.geom_type[0] = TN_GEOM_BOX;
    memcpy(m.geom_size[0], neg, sizeof neg);
    assert_int_equal(tn_model_finish(&m, &err), TN_ERR_MODEL);
    assert_non_null(strstr(err.message, "edges >= 0"));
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
        cmocka_unit_test(round_rests_at_static_penetration),
        cmocka_unit_test(ball_friction),
        cmocka_unit_test(round_slides_then_rolls),
        cmocka_unit_test(round_static_friction_holds),
        cmocka_unit_test(rotated_box_is_the_turned_box),
        cmocka_unit_test(bad_geometry_is_refused),
    };
    return cmocka_run_group_tests_name("contact", tests, NULL, NULL);
}
