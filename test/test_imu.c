/* The virtual IMU against what an accelerometer and a gyroscope must read: +|g| up at rest,
 * 0 in free flight, the link's angular velocity in the sensor's axes, and a gyroscope that
 * integrates back to the orientation of a tumbling body. About 1 s. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <cmocka.h>

#include "tentou.h"

#define SCENARIO "models/scenarios/paper-push.yaml"
#define DEG (3.14159265358979323846 / 180.0)

static void check(tn_status st, const tn_error *err)
{
    if (st != TN_OK) {
        char buf[600];
        tn_error_format(err, buf, sizeof buf);
        fail_msg("%s", buf);
    }
}

static void site(tn_imu_config *c, const char *name, int link, double x, double y, double z,
                 double roll, double pitch, double yaw)
{
    tn_imu_site *s = &c->site[c->nsite++];
    snprintf(s->name, sizeof s->name, "%s", name);
    s->link = link;
    s->offset[0] = x; s->offset[1] = y; s->offset[2] = z;
    tn_imu_mounting(roll * DEG, pitch * DEG, yaw * DEG, s->rot);
}

/* sensor-to-world rotation of site i at s */
static void sensor_rot(const tn_imu_config *c, int i, const tn_state *s, double R[9])
{
    const double *L = s->link_rot[c->site[i].link], *S = c->site[i].rot;
    int r, k;
    for (r = 0; r < 3; r++)
        for (k = 0; k < 3; k++)
            R[3 * r + k] = L[3 * r] * S[k] + L[3 * r + 1] * S[3 + k] + L[3 * r + 2] * S[6 + k];
}

/* a humanoid's sites: waist, chest (tilted), head, wrist, thigh */
static void humanoid_sites(const tn_model *m, tn_imu_config *c, double rate)
{
    memset(c, 0, sizeof *c);
    c->rate = rate;
    site(c, "waist", tn_model_link_index(m, "pelvis"), -0.1, 0, 0, 0, 0, 180);
    site(c, "chest", tn_model_link_index(m, "torso"), 0.1, 0, 0.3, 30, -20, 90);
    site(c, "head", tn_model_link_index(m, "head"), 0, 0.07, 0.1, 0, 0, 0);
    site(c, "wrist", tn_model_link_index(m, "r_hand"), 0, -0.02, 0, 0, 90, 0);
    site(c, "thigh", tn_model_link_index(m, "l_thigh"), 0, 0.07, -0.2, 90, 0, 0);
}

/* At rest on the floor (no push), every sensor reads +|g| along the world's up axis, and
 * nothing on the gyroscope. */
static void at_rest_reads_g_up(void **ctx)
{
    static tn_scenario sc;
    tn_imu imu;
    tn_imu_config c;
    tn_error err;
    tn_state *s;
    tn_input in;
    int k, i;
    (void)ctx;
    check(tn_scenario_load(&sc, SCENARIO, "models/ranges/adult-30-50.yaml", &err), &err);
    check(tn_scenario_prepare(&sc, &err), &err);
    humanoid_sites(&sc.model, &c, 100);
    check(tn_imu_init(&imu, &sc.model, &c, 0.5, &err), &err);
    s = tn_state_new(&sc.model);
    tn_scenario_start(&sc, s, NULL);
    tn_imu_record(&imu, &sc.model, s);
    tn_input_clear(&in);
    in.control = &sc.control;
    for (k = 0; k < 500; k++) {
        assert_int_equal(tn_step(&sc.model, &in, s), TN_OK);
        tn_imu_record(&imu, &sc.model, s);
    }
    assert_int_equal(imu.nsample, 50);
    for (i = 0; i < c.nsite; i++) {
        const double *a = tn_imu_at(&imu, imu.nsample - 1, i);
        double R[9], w[3];
        sensor_rot(&c, i, s, R);
        for (k = 0; k < 3; k++)
            w[k] = R[3 * k] * a[0] + R[3 * k + 1] * a[1] + R[3 * k + 2] * a[2];
        assert_true(fabs(w[0]) < 0.02 && fabs(w[1]) < 0.02);
        assert_true(fabs(w[2] + sc.model.opt.gravity[2]) < 0.02);
        for (k = 3; k < 6; k++)
            assert_true(fabs(a[k]) < 0.01);
    }
    /* the waist sensor is mounted along the pelvis, which leans by the stance's pitch only:
     * its own z axis is nearly up, and it reads 9.81 times that axis's vertical component */
    {
        double R[9];
        sensor_rot(&c, 0, s, R);
        assert_true(R[8] > 0.95);
        assert_true(fabs(tn_imu_at(&imu, 49, 0)[2] - 9.81 * R[8]) < 0.02);
    }
    tn_imu_free(&imu);
    tn_state_free(s);
}

/* In free flight, the humanoid dropped from rest with its floor off: every sensor reads 0. */
static void free_flight_reads_zero(void **ctx)
{
    static tn_scenario sc;
    tn_imu imu;
    tn_imu_config c;
    tn_error err;
    tn_state *s;
    long k;
    int i, j;
    (void)ctx;
    check(tn_scenario_load(&sc, SCENARIO, NULL, &err), &err);
    sc.model.opt.floor_enabled = 0;
    humanoid_sites(&sc.model, &c, 200);
    check(tn_imu_init(&imu, &sc.model, &c, 0.3, &err), &err);
    s = tn_state_new(&sc.model);
    tn_state_reset(&sc.model, s);
    tn_kinematics(&sc.model, s);
    tn_imu_record(&imu, &sc.model, s);
    for (k = 0; k < 300; k++) {
        assert_int_equal(tn_step(&sc.model, NULL, s), TN_OK);
        tn_imu_record(&imu, &sc.model, s);
    }
    assert_int_equal(imu.nsample, 60);
    for (k = 0; k < imu.nsample; k++)
        for (i = 0; i < c.nsite; i++)
            for (j = 0; j < 3; j++)
                assert_true(fabs(tn_imu_at(&imu, k, i)[j]) < 1e-6);
    tn_imu_free(&imu);
    tn_state_free(s);
}

/* one rigid box, floating, no floor: tumbling about no principal axis */
static void rigid_box(tn_model *m)
{
    static const double zero[3] = {0, 0, 0}, inertia[6] = {0.08, 0.12, 0.15, 0, 0, 0};
    tn_error err;
    tn_model_init(m, "box", 1);
    assert_int_equal(tn_model_add_link(m, "box", -1, NULL, zero, 3.0, zero, inertia, &err), 0);
    check(tn_model_finish(m, &err), &err);
}

static void tumble_start(const tn_model *m, tn_state *s)
{
    tn_state_reset(m, s);
    s->q[2] = 10.0;
    s->v[0] = 1.0;  /* thrown sideways ... */
    s->v[3] = 2.0;  /* ... tumbling about all three axes (body frame) */
    s->v[4] = 0.3;
    s->v[5] = 1.5;
    tn_kinematics(m, s);
}

/* A tumbling body: at the centre of mass the accelerometer reads 0; at every step the
 * gyroscope of a tilted sensor equals the link's angular velocity in the sensor's axes. */
static void tumbling_gyro_is_angular_velocity(void **ctx)
{
    static tn_model m;
    tn_imu imu;
    tn_imu_config c;
    tn_error err;
    tn_state *s;
    long k;
    int j;
    (void)ctx;
    rigid_box(&m);
    memset(&c, 0, sizeof c);
    c.rate = 1000; /* one sample per step, so each sample is one state */
    site(&c, "com", 0, 0, 0, 0, 10, 20, 30);
    check(tn_imu_init(&imu, &m, &c, 0.5, &err), &err);
    s = tn_state_new(&m);
    tumble_start(&m, s);
    tn_imu_record(&imu, &m, s);
    for (k = 0; k < 500; k++) {
        double R[9], w[3];
        const double *g;
        assert_int_equal(tn_step(&m, NULL, s), TN_OK);
        tn_imu_record(&imu, &m, s);
        assert_int_equal(imu.nsample, k + 1);
        g = tn_imu_at(&imu, k, 0);
        sensor_rot(&c, 0, s, R);
        for (j = 0; j < 3; j++) /* world angular velocity into the sensor's axes */
            w[j] = R[j] * s->link_vel[0][3] + R[3 + j] * s->link_vel[0][4] +
                   R[6 + j] * s->link_vel[0][5];
        for (j = 0; j < 3; j++) {
            assert_true(fabs(g[j]) < 1e-8);
            assert_true(fabs(g[3 + j] - w[j]) < 1e-12);
        }
    }
    tn_imu_free(&imu);
    tn_state_free(s);
}

/* R = R * exp(skew(w) dt), by Rodrigues */
static void rotate_by(double R[9], const double w[3], double dt)
{
    double th = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) * dt, E[9], T[9], k[3];
    double c = cos(th), s = sin(th);
    int i, j, n;
    if (th < 1e-15)
        return;
    for (i = 0; i < 3; i++)
        k[i] = w[i] * dt / th;
    E[0] = c + k[0] * k[0] * (1 - c); E[1] = k[0] * k[1] * (1 - c) - k[2] * s;
    E[2] = k[0] * k[2] * (1 - c) + k[1] * s;
    E[3] = k[1] * k[0] * (1 - c) + k[2] * s; E[4] = c + k[1] * k[1] * (1 - c);
    E[5] = k[1] * k[2] * (1 - c) - k[0] * s;
    E[6] = k[2] * k[0] * (1 - c) - k[1] * s; E[7] = k[2] * k[1] * (1 - c) + k[0] * s;
    E[8] = c + k[2] * k[2] * (1 - c);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            for (T[3 * i + j] = 0, n = 0; n < 3; n++)
                T[3 * i + j] += R[3 * i + n] * E[3 * n + j];
    memcpy(R, T, sizeof T);
}

/* Integrating the 200 Hz gyroscope of a tumbling body (no contact) from its known start
 * orientation reproduces its orientation 2 s later to within 0.05 degrees. */
static void gyro_integrates_to_orientation(void **ctx)
{
    static tn_model m;
    tn_imu imu;
    tn_imu_config c;
    tn_error err;
    tn_state *s;
    double R[9], Rt[9], tr, angle, prev[3];
    long k;
    int j;
    (void)ctx;
    rigid_box(&m);
    memset(&c, 0, sizeof c);
    c.rate = 200;
    site(&c, "imu", 0, 0.1, -0.05, 0.02, -15, 40, 70);
    check(tn_imu_init(&imu, &m, &c, 2.0, &err), &err);
    s = tn_state_new(&m);
    tumble_start(&m, s);
    sensor_rot(&c, 0, s, R);
    for (j = 0; j < 3; j++) /* the start's rate, from the state */
        prev[j] = R[j] * s->link_vel[0][3] + R[3 + j] * s->link_vel[0][4] +
                  R[6 + j] * s->link_vel[0][5];
    tn_imu_record(&imu, &m, s);
    for (k = 0; k < 2000; k++) {
        assert_int_equal(tn_step(&m, NULL, s), TN_OK);
        tn_imu_record(&imu, &m, s);
    }
    assert_int_equal(imu.nsample, 400);
    for (k = 0; k < imu.nsample; k++) { /* each interval: the mean of its end rates */
        const double *g = tn_imu_at(&imu, k, 0) + 3;
        double mid[3];
        for (j = 0; j < 3; j++)
            mid[j] = 0.5 * (prev[j] + g[j]);
        rotate_by(R, mid, 1.0 / c.rate);
        memcpy(prev, g, sizeof prev);
    }
    sensor_rot(&c, 0, s, Rt);
    for (tr = 0, j = 0; j < 9; j++) /* trace(R^T Rt) = 1 + 2 cos(angle) */
        tr += R[j] * Rt[j];
    angle = acos(fmin(1.0, (tr - 1) / 2)) / DEG;
    assert_true(angle < 0.05);
    tn_imu_free(&imu);
    tn_state_free(s);
}

/* Bad configurations are refused with a reason. */
static void bad_config_refused(void **ctx)
{
    static tn_model m;
    tn_imu imu;
    tn_imu_config c;
    tn_error err;
    (void)ctx;
    rigid_box(&m);
    memset(&c, 0, sizeof c);
    c.rate = 100;
    assert_int_equal(tn_imu_init(&imu, &m, &c, 1.0, &err), TN_ERR_ARG); /* no site */
    site(&c, "x", 3, 0, 0, 0, 0, 0, 0);
    assert_int_equal(tn_imu_init(&imu, &m, &c, 1.0, &err), TN_ERR_ARG); /* no link 3 */
    c.site[0].link = 0;
    c.rate = 5000;
    assert_int_equal(tn_imu_init(&imu, &m, &c, 1.0, &err), TN_ERR_ARG); /* above 1 kHz */
    assert_non_null(strstr(err.message, "physics rate"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(at_rest_reads_g_up),
        cmocka_unit_test(free_flight_reads_zero),
        cmocka_unit_test(tumbling_gyro_is_angular_velocity),
        cmocka_unit_test(gyro_integrates_to_orientation),
        cmocka_unit_test(bad_config_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
