/* Tests of the transforms compiled for an origin's or a rigid inertia's known zeros
 * (lib/engine/stage_spatial.h: TW_OFFSET_DISPATCH, TW_INERTIA_DISPATCH): for every mark, on
 * random numbers that are 0 outside it, each result has the bits of the general computation
 * (every product made), or is a zero where that one is a zero of either sign; and the model
 * marks every body so that its numbers outside the marks are 0. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#define TNI_W 1
#include "../lib/engine/stage_spatial.h"
#include "models.h"

#define ROUNDS 200

/* got is want to the bit, or both are zeros (of any sign) */
static int same(double got, double want)
{
    uint64_t a, b;
    memcpy(&a, &got, sizeof a);
    memcpy(&b, &want, sizeof b);
    return a == b || (got == 0.0 && want == 0.0);
}

static void expect_same(const double *got, const double *want, int n, int mark, const char *what)
{
    int i;
    for (i = 0; i < n; i++)
        if (!same(got[i], want[i]))
            fail_msg("%s, mark %d, number %d: %.17g, the general computation %.17g", what, mark,
                     i, got[i], want[i]);
}

/* random numbers in [-1, 1], those outside mark (bit i for number i) +0 */
static void random_marked(tt_rng *r, int mark, double *x, int n)
{
    int i;
    for (i = 0; i < n; i++)
        x[i] = mark >> i & 1 ? tt_uniform(r, -1.0, 1.0) : 0.0;
}

static void origin_transforms(void **ctx)
{
    tt_rng rng = {12345};
    const double u[3] = {0.48, -0.6, 0.64}; /* a unit direction for the tilted axis */
    int round, zr, k;
    (void)ctx;
    for (round = 0; round < ROUNDS; round++)
        for (zr = 0; zr <= TW_OFFSET_ANY; zr++)
            for (k = 0; k <= TW_TILTED; k++) {
                double r[3], m[6], f[6], R[9], q[3], I[21], J[21], out0[21], out1[21];
                double a[6], b[6], c, s, angle = tt_uniform(&rng, -3.0, 3.0);
                random_marked(&rng, zr, r, 3);
                random_marked(&rng, 0x3f, m, 6);
                random_marked(&rng, 0x3f, f, 6);
                random_marked(&rng, 0x1ff, R, 9);
                random_marked(&rng, 7, q, 3);
                random_marked(&rng, TNI_INERTIA_ANY, I, 21);
                c = cos(angle);
                s = sin(angle);
                tw_motion_to_child(k, zr, u, c, s, r, m, a);
                tw_motion_to_child(k, TW_OFFSET_ANY, u, c, s, r, m, b);
                expect_same(a, b, 6, zr, "motion to the child");
                tw_force_to_parent(k, zr, u, c, s, r, f, a);
                tw_force_to_parent(k, TW_OFFSET_ANY, u, c, s, r, f, b);
                expect_same(a, b, 6, zr, "force to the parent");
                TW_OFFSET_DISPATCH(zr, tw_offset_place, R, r, q, a);
                tw_offset_place(TW_OFFSET_ANY, R, r, q, b);
                expect_same(a, b, 3, zr, "origin in world");
                memcpy(J, I, sizeof J);
                random_marked(&rng, TNI_INERTIA_ANY, out0, 21);
                memcpy(out1, out0, sizeof out1);
                tw_inertia_to_parent_add(k, zr, u, c, s, r, I, NULL, out0);
                tw_inertia_to_parent_add(k, TW_OFFSET_ANY, u, c, s, r, J, NULL, out1);
                expect_same(out0, out1, 21, zr, "inertia to the parent");
            }
}

static void rigid_products(void **ctx)
{
    static const int marks[] = {TNI_INERTIA_ALONG_X, TNI_INERTIA_ALONG_Y, TNI_INERTIA_ALONG_Z};
    tt_rng rng = {777};
    int round, i, axis;
    (void)ctx;
    for (round = 0; round < ROUNDS; round++)
        for (axis = 0; axis < 3; axis++) {
            double h[3] = {0, 0, 0}, Io[6] = {0, 0, 0, 0, 0, 0}, I[21], v[6], a[6], b[6];
            double mass = tt_uniform(&rng, 0.1, 30.0);
            h[axis] = mass * tt_uniform(&rng, -0.3, 0.3);
            for (i = 0; i < 3; i++)
                Io[i] = tt_uniform(&rng, 1e-4, 2.0);
            tni_inertia_rigid(mass, h, Io, I);
            for (i = 0; i < 21; i++) /* the premise: I is 0 outside the mark */
                assert_true(marks[axis] >> i & 1 || I[i] == 0.0);
            random_marked(&rng, 0x3f, v, 6);
            TW_INERTIA_DISPATCH(marks[axis], tw_rigid_mul, I, v, a);
            tni_inertia_mul(I, v, b);
            expect_same(a, b, 6, marks[axis], "rigid inertia times motion");
            tw_rigid_mul(TNI_INERTIA_ANY, I, v, a);
            expect_same(a, b, 6, TNI_INERTIA_ANY, "rigid inertia times motion");
        }
}

/* every body's numbers outside its marks are 0: the offsets and slides (body_shifted), the
 * rigid inertias (body_inertia_mark) */
static void check_marks(const tn_model *m)
{
    int b, i;
    for (b = 0; b < m->nbody; b++) {
        for (i = 0; i < 3; i++)
            if (!(m->body_shifted[b] >> i & 1)) {
                assert_true(m->body_offset[b][i] == 0.0);
                assert_false(m->body_type[b] == TN_JOINT_PRISMATIC &&
                             (m->body_axis[b] == i || m->body_axis[b] == TN_AXIS_TILTED));
            }
        for (i = 0; i < 21; i++)
            assert_true(m->body_inertia_mark[b] >> i & 1 || m->body_inertia[b][i] == 0.0);
    }
}

static void model_marks(void **ctx)
{
    static const double xs[][3] = {{0.2, 0, 0}, {0, -0.1, 0}, {0, 0, 0.3}, {0.1, 0.2, 0}};
    tn_model m;
    int l, seed;
    (void)ctx;
    for (seed = 1; seed <= 5; seed++) { /* random offsets and inertias: every mark general */
        tt_random_model(&m, 6, 1, (uint64_t)seed);
        check_marks(&m);
    }
    /* offsets along one or two axes, centres of mass on an axis, a slide along z and one along
     * a tilted direction */
    tn_model_init(&m, "marks", 1);
    for (l = 0; l < 4; l++) {
        double I[6] = {0.1, 0.2, 0.3, 0, 0, 0};
        char name[16];
        snprintf(name, sizeof name, "link%d", l);
        assert_true(tn_model_add_link(&m, name, l - 1, l ? "joint" : NULL, xs[l], 1.0 + l,
                                      xs[3 - l], I, NULL) >= 0);
        if (l > 0) {
            snprintf(name, sizeof name, "dof%d", l);
            assert_true(tn_model_add_joint_dof(&m, name,
                                               l == 2 ? TN_JOINT_PRISMATIC : TN_JOINT_REVOLUTE,
                                               (tn_axis)(l - 1), 1.0, "test", NULL) >= 0);
        }
    }
    {
        const double tilted[3] = {0.6, 0.0, 0.8};
        assert_true(tn_model_add_dof_along(&m, "rail", TN_JOINT_PRISMATIC, tilted, "slide",
                                           NULL) >= 0);
    }
    assert_int_equal(tn_model_finish(&m, NULL), TN_OK);
    check_marks(&m);
    assert_int_equal(m.body_shifted[1], 2);                /* (0, -0.1, 0), turning */
    assert_int_equal(m.body_shifted[2], 4 | 2);            /* (0, 0, 0.3), sliding along y */
    assert_int_equal(m.body_inertia_mark[0], TNI_INERTIA_ANY); /* c = (0.1, 0.2, 0) */
    assert_int_equal(m.body_inertia_mark[1], TNI_INERTIA_ALONG_Z);
    assert_int_equal(m.body_inertia_mark[2], TNI_INERTIA_ALONG_Y);
    assert_int_equal(m.body_shifted[3], 1 | 2);            /* (0.1, 0.2, 0) */
    assert_int_equal(m.body_shifted[4], TW_OFFSET_ANY);    /* at its parent's, sliding tilted */
    assert_int_equal(m.body_inertia_mark[4], TNI_INERTIA_ALONG_X);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(origin_transforms),
        cmocka_unit_test(rigid_products),
        cmocka_unit_test(model_marks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
