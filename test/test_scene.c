/* The scene description: box poses, colours, contacts, bounds and camera framing, checked
 * against poses and distances worked out by hand. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "tentou.h"

#define PI 3.14159265358979323846

/* pelvis (floating) with a box above its origin, and two thighs on a Y hinge each */
static void build(tn_model *m)
{
    tn_error err;
    const double zero[3] = {0, 0, 0}, I[6] = {0.1, 0.1, 0.1, 0, 0, 0};
    const double off_r[3] = {0, -0.1, 0}, off_l[3] = {0, 0.1, 0}, com[3] = {0, 0, -0.2};
    tn_model_init(m, "scene-test", 1);
    assert_int_equal(tn_model_add_link(m, "pelvis", -1, "", zero, 10, zero, I, &err), 0);
    assert_int_equal(tn_model_add_link(m, "r_thigh", 0, "r_hip", off_r, 5, com, I, &err), 1);
    assert_int_equal(tn_model_add_dof(m, "r_hip_y", TN_AXIS_Y, 1, "flexion", &err), 0);
    assert_int_equal(tn_model_add_link(m, "l_thigh", 0, "l_hip", off_l, 5, com, I, &err), 2);
    assert_int_equal(tn_model_add_dof(m, "l_hip_y", TN_AXIS_Y, 1, "flexion", &err), 1);
    {
        const double c0[3] = {0, 0, 0.1}, s0[3] = {0.3, 0.2, 0.2}, c1[3] = {0, 0, -0.2};
        const double s1[3] = {0.1, 0.1, 0.4};
        assert_int_equal(tn_model_add_geom(m, 0, TN_GEOM_BOX, c0, NULL, s0, &err), 0);
        assert_int_equal(tn_model_add_geom(m, 1, TN_GEOM_BOX, c1, NULL, s1, &err), 1);
        assert_int_equal(tn_model_add_geom(m, 2, TN_GEOM_BOX, c1, NULL, s1, &err), 2);
    }
    assert_int_equal(tn_model_finish(m, &err), TN_OK);
    m->opt.floor_height = -0.9;
}

static void test_boxes(void **unused)
{
    tn_model m;
    tn_state *s;
    tn_scene *sc = malloc(sizeof *sc);
    tn_error err;
    (void)unused;
    build(&m);
    s = tn_state_new(&m);
    assert_non_null(s);
    assert_non_null(sc);
    s->q[0] = 1.0;
    s->q[1] = 2.0;
    s->q[2] = 0.9;
    s->q[7] = PI / 2; /* right hip +90 deg about Y: the thigh's -z axis turns to -x */
    s->time = 0.25;
    tn_kinematics(&m, s);
    assert_int_equal(tn_scene_build(&m, s, sc, &err), TN_OK);
    assert_int_equal(sc->nbox, 3);
    assert_int_equal(sc->ncontact, 0);
    assert_true(sc->time == 0.25);
    /* pelvis box: origin + (0, 0, 0.1) */
    assert_true(fabs(sc->box[0].center[0] - 1.0) < 1e-12);
    assert_true(fabs(sc->box[0].center[1] - 2.0) < 1e-12);
    assert_true(fabs(sc->box[0].center[2] - 1.0) < 1e-12);
    /* right thigh: hip at (1, 1.9, 0.9), box centre 0.2 m along world -x */
    assert_int_equal(sc->box[1].link, 1);
    assert_true(fabs(sc->box[1].center[0] - 0.8) < 1e-12);
    assert_true(fabs(sc->box[1].center[1] - 1.9) < 1e-12);
    assert_true(fabs(sc->box[1].center[2] - 0.9) < 1e-12);
    /* its rotation is R_y(90): column z (row-major entries 2, 5, 8) is world +x */
    assert_true(fabs(sc->box[1].rot[2] - 1.0) < 1e-12);
    assert_true(fabs(sc->box[1].rot[8]) < 1e-12);
    /* left thigh hangs straight down */
    assert_true(fabs(sc->box[2].center[2] - 0.7) < 1e-12);
    assert_true(sc->box[2].size[2] == 0.4);
    /* colours: right warm (red > blue), left cool (blue > red), pelvis neutral */
    assert_true(sc->box[1].color[0] > sc->box[1].color[2]);
    assert_true(sc->box[2].color[2] > sc->box[2].color[0]);
    /* floor from the options, centred under the root */
    assert_true(sc->floor_height == -0.9);
    assert_true(sc->floor_center[0] == 1.0 && sc->floor_center[1] == 2.0);
    assert_true(sc->floor_extent >= 2.0);
    /* centre of mass: pelvis at (1, 2, 0.9); thighs' CoMs at (0.8, 1.9, 0.9), (1, 2.1, 0.7) */
    assert_true(fabs(sc->com[0] - (10 * 1.0 + 5 * 0.8 + 5 * 1.0) / 20) < 1e-12);
    assert_true(fabs(sc->com[1] - (10 * 2.0 + 5 * 1.9 + 5 * 2.1) / 20) < 1e-12);
    assert_true(fabs(sc->com[2] - (10 * 0.9 + 5 * 0.9 + 5 * 0.7) / 20) < 1e-12);
    /* a link with no box is skipped */
    m.geom_size[2][1] = 0;
    assert_int_equal(tn_scene_build(&m, s, sc, &err), TN_OK);
    assert_int_equal(sc->nbox, 2);
    assert_int_equal(tn_scene_build(&m, NULL, sc, &err), TN_ERR_ARG);
    tn_state_free(s);
    free(sc);
}

/* spheres and capsules keep their type, in the box around them: a renderer draws the shape
 * from the box's centre, axes and edges (radius size[0] / 2, segment size[2] - size[0]) */
static void test_round_types(void **unused)
{
    tn_model m;
    tn_state *s;
    tn_scene *sc = malloc(sizeof *sc);
    tn_error err;
    const double c[3] = {0, 0, -0.2}, sphere[3] = {0.05, 0, 0}, capsule[3] = {0.04, 0.3, 0};
    const double along_x[9] = {0, 0, 1, 0, 1, 0, -1, 0, 0}; /* the capsule's z along link x */
    (void)unused;
    build(&m);
    m.ngeom = 1; /* the pelvis box, then a sphere and a turned capsule on the thighs */
    assert_int_equal(tn_model_add_geom(&m, 1, TN_GEOM_SPHERE, c, NULL, sphere, &err), 1);
    assert_int_equal(tn_model_add_geom(&m, 2, TN_GEOM_CAPSULE, c, along_x, capsule, &err), 2);
    assert_int_equal(tn_model_finish(&m, &err), TN_OK);
    s = tn_state_new(&m);
    assert_non_null(s);
    assert_non_null(sc);
    tn_kinematics(&m, s);
    assert_int_equal(tn_scene_build(&m, s, sc, &err), TN_OK);
    assert_int_equal(sc->nbox, 3);
    assert_int_equal(sc->box[0].type, TN_GEOM_BOX);
    assert_int_equal(sc->box[1].type, TN_GEOM_SPHERE);
    assert_int_equal(sc->box[2].type, TN_GEOM_CAPSULE);
    assert_true(sc->box[1].size[0] == 0.1 && sc->box[1].size[1] == 0.1 && sc->box[1].size[2] == 0.1);
    assert_true(fabs(0.5 * sc->box[2].size[0] - 0.04) < 1e-15);
    assert_true(fabs(sc->box[2].size[2] - sc->box[2].size[0] - 0.3) < 1e-15);
    /* the capsule's axis (the box's z, column 2 of rot) is world x at the zero pose */
    assert_true(fabs(sc->box[2].rot[2] - 1) < 1e-15 && fabs(sc->box[2].rot[8]) < 1e-15);
    tn_state_free(s);
    free(sc);
}

static void test_contacts_and_colours(void **unused)
{
    tn_model m;
    tn_state *s;
    tn_scene *sc = malloc(sizeof *sc);
    tn_error err;
    const double p[3] = {0.1, 0.2, 0.0}, f[3] = {0, 0, 300};
    double peak[3] = {0, 500, 1000};
    int i;
    (void)unused;
    build(&m);
    s = tn_state_new(&m);
    tn_kinematics(&m, s);
    assert_int_equal(tn_scene_build(&m, s, sc, &err), TN_OK);
    assert_int_equal(tn_scene_add_contact(sc, 1, p, f, &err), TN_OK);
    assert_int_equal(sc->ncontact, 1);
    assert_true(sc->contact[0].force[2] == 300 && sc->contact[0].point[1] == 0.2);
    assert_int_equal(tn_scene_add_contact(sc, -1, p, f, &err), TN_ERR_ARG);
    for (i = 1; i < TN_SCENE_MAX_CONTACTS; i++)
        assert_int_equal(tn_scene_add_contact(sc, 2, p, f, &err), TN_OK);
    assert_int_equal(tn_scene_add_contact(sc, 2, p, f, &err), TN_ERR_ARG);
    assert_int_equal(err.code, TN_ERR_ARG);
    /* peak colouring: 0 -> grey, vmax/2 -> yellow, vmax -> red */
    tn_scene_color_by_value(sc, peak, 1000);
    assert_true(fabsf(sc->box[0].color[0] - 0.62f) < 1e-6f);
    assert_true(fabsf(sc->box[1].color[0] - 0.98f) < 1e-6f);
    assert_true(fabsf(sc->box[1].color[2] - 0.20f) < 1e-6f);
    assert_true(fabsf(sc->box[2].color[0] - 0.90f) < 1e-6f);
    assert_true(fabsf(sc->box[2].color[1] - 0.10f) < 1e-6f);
    tn_state_free(s);
    free(sc);
}

static void test_bounds(void **unused)
{
    tn_model m;
    tn_state *s;
    tn_bounds b;
    tn_error err;
    double q[2][TN_MAX_NQ];
    (void)unused;
    build(&m);
    s = tn_state_new(&m);
    tn_model_start_q(&m, q[0]);
    tn_model_start_q(&m, q[1]);
    q[1][0] = 3.0; /* second frame: moved 3 m along x */
    tn_bounds_reset(&b);
    assert_true(b.lo[0] > b.hi[0]);
    /* copy into a packed nframe x nq array */
    {
        double packed[2 * 9];
        assert_int_equal(m.nq, 9);
        memcpy(packed, q[0], 9 * sizeof(double));
        memcpy(packed + 9, q[1], 9 * sizeof(double));
        assert_int_equal(tn_bounds_add_trajectory(&b, &m, s, packed, 2, &err), TN_OK);
    }
    /* x: pelvis box spans -0.15..0.15 at frame 0 and 2.85..3.15 at frame 1 */
    assert_true(fabs(b.lo[0] + 0.15) < 1e-12);
    assert_true(fabs(b.hi[0] - 3.15) < 1e-12);
    /* y: thighs at -0.1 and 0.1, 0.05 thick: -0.15..0.15 (pelvis box also +-0.1) */
    assert_true(fabs(b.lo[1] + 0.15) < 1e-12);
    assert_true(fabs(b.hi[1] - 0.15) < 1e-12);
    /* z: thighs reach down to -0.4, pelvis box up to 0.2 */
    assert_true(fabs(b.lo[2] + 0.4) < 1e-12);
    assert_true(fabs(b.hi[2] - 0.2) < 1e-12);
    assert_int_equal(tn_bounds_add_trajectory(&b, &m, s, NULL, 1, &err), TN_ERR_ARG);
    tn_state_free(s);
}

static void test_camera(void **unused)
{
    tn_bounds b = {{-1, -1, -1}, {1, 1, 1}}, e;
    tn_camera cam;
    tn_error err;
    double eye[3];
    int i;
    (void)unused;
    /* a 2 m cube seen square-on through 90 degrees: its front face (1 m nearer) just fits at 2 m */
    assert_int_equal(tn_camera_frame(&b, PI / 2, 1.0, 0, 0, 0, &cam, &err), TN_OK);
    assert_true(fabs(cam.distance - 2.0) < 1e-12);
    tn_camera_eye(&cam, eye);
    assert_true(fabs(eye[0] - 2.0) < 1e-12 && fabs(eye[1]) < 1e-12 && fabs(eye[2]) < 1e-12);
    /* a wide view: width is no longer the limit, height still is */
    assert_int_equal(tn_camera_frame(&b, PI / 2, 2.0, 0, 0, 0, &cam, &err), TN_OK);
    assert_true(fabs(cam.distance - 2.0) < 1e-12);
    /* a tall view: width limits, 1 + 1 / 0.5 = 3 */
    assert_int_equal(tn_camera_frame(&b, PI / 2, 0.5, 0, 0, 0, &cam, &err), TN_OK);
    assert_true(fabs(cam.distance - 3.0) < 1e-12);
    /* from any direction every corner projects inside the view, and one touches its edge */
    b.lo[0] = -0.3; b.hi[0] = 1.7; b.lo[2] = 0; b.hi[2] = 0.5;
    for (i = 0; i < 24; i++) {
        double az = 0.4 * i, el = -0.5 + 0.07 * i, fovy = 0.8, aspect = 4.0 / 3.0;
        double t = tan(0.5 * fovy), worst = 0;
        int k, a;
        assert_int_equal(tn_camera_frame(&b, fovy, aspect, az, el, 0, &cam, &err), TN_OK);
        tn_camera_eye(&cam, eye);
        for (k = 0; k < 8; k++) {
            double c[3], f[3], r[3], u[3], depth, x, y;
            for (a = 0; a < 3; a++)
                c[a] = ((k >> a) & 1 ? b.hi[a] : b.lo[a]) - eye[a];
            for (a = 0; a < 3; a++)
                f[a] = (cam.target[a] - eye[a]) / cam.distance;
            r[0] = f[1]; r[1] = -f[0]; r[2] = 0; /* f x z */
            {
                double n = sqrt(r[0] * r[0] + r[1] * r[1]);
                r[0] /= n; r[1] /= n;
            }
            u[0] = r[1] * f[2] - r[2] * f[1];
            u[1] = r[2] * f[0] - r[0] * f[2];
            u[2] = r[0] * f[1] - r[1] * f[0];
            depth = c[0] * f[0] + c[1] * f[1] + c[2] * f[2];
            x = fabs(c[0] * r[0] + c[1] * r[1] + c[2] * r[2]) / depth / (t * aspect);
            y = fabs(c[0] * u[0] + c[1] * u[1] + c[2] * u[2]) / depth / t;
            assert_true(depth > 0);
            assert_true(x <= 1 + 1e-9 && y <= 1 + 1e-9);
            if (x > worst) worst = x;
            if (y > worst) worst = y;
        }
        assert_true(worst > 1 - 1e-9);
    }
    /* a margin pulls the camera back */
    {
        double d0;
        assert_int_equal(tn_camera_frame(&b, 0.8, 1.0, 0.3, 0.3, 0, &cam, &err), TN_OK);
        d0 = cam.distance;
        assert_int_equal(tn_camera_frame(&b, 0.8, 1.0, 0.3, 0.3, 0.2, &cam, &err), TN_OK);
        assert_true(cam.distance > d0 * 1.1);
    }
    tn_bounds_reset(&e);
    assert_int_equal(tn_camera_frame(&e, 0.8, 1.0, 0, 0, 0, &cam, &err), TN_ERR_ARG);
    assert_int_equal(tn_camera_frame(&b, 0, 1.0, 0, 0, 0, &cam, &err), TN_ERR_ARG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_boxes),
        cmocka_unit_test(test_round_types),
        cmocka_unit_test(test_contacts_and_colours),
        cmocka_unit_test(test_bounds),
        cmocka_unit_test(test_camera),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
