/* The step never allocates, and the large objects' allocations fail cleanly: every allocation
 * of the library goes through these counters (the test is linked with
 * -Wl,--wrap=malloc,calloc,realloc,free), which can also refuse it. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "models.h"

void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t k);
void *__real_realloc(void *p, size_t n);
void __real_free(void *p);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t k);
void *__wrap_realloc(void *p, size_t n);
void __wrap_free(void *p);

static long allocations;
static int refuse; /* 1: every allocation fails */

void *__wrap_malloc(size_t n) { allocations++; return refuse ? NULL : __real_malloc(n); }
void *__wrap_calloc(size_t n, size_t k) { allocations++; return refuse ? NULL : __real_calloc(n, k); }
void *__wrap_realloc(void *p, size_t n) { allocations++; return refuse ? NULL : __real_realloc(p, n); }
void __wrap_free(void *p) { __real_free(p); }

static void step_allocates_nothing(void **ctx)
{
    static tn_model m;
    tn_state *s;
    tn_input in;
    tt_rng r = {1};
    long before;
    int i, integ;
    (void)ctx;
    tt_random_model(&m, 12, 1, 2);
    before = allocations;
    s = tn_state_new(&m);
    assert_true(allocations > before); /* the counter does see the library's allocations */
    tn_input_clear(&in);
    in.nforce = 1;
    in.force[0].link = 3;
    in.force[0].force[0] = 5;
    for (integ = 0; integ < 2; integ++) {
        m.opt.integrator = integ;
        tt_random_state(&m, s, &r, 0.5);
        for (i = 7; i < m.nq; i++)
            s->q[i] *= 0.3; /* away from the Euler-angle singularities of 3-DOF joints */
        before = allocations;
        for (i = 0; i < 1000; i++)
            assert_int_equal(tn_step(&m, &in, s), TN_OK);
        assert_int_equal(allocations - before, 0);
    }
    tn_state_free(s);
}

/* The paper's fall: floor on (the feet stand on it, the body lands), the 1000 N push, PD control,
 * the damage record; from the settled start to the landing, no allocation. */
static void fall_allocates_nothing(void **ctx)
{
    static tn_scenario sc;
    static tn_damage d;
    tn_error err;
    tn_input in;
    tn_state *s;
    long before;
    int i, integ, touched = 0, pushed = 0;
    (void)ctx;
    assert_int_equal(tn_scenario_load(&sc, "models/scenarios/paper-push.yaml", NULL, &err), TN_OK);
    assert_int_equal(tn_scenario_prepare(&sc, &err), TN_OK); /* the settled stance */
    assert_true(sc.model.opt.floor_enabled && sc.npush > 0);
    s = tn_state_new(&sc.model);
    for (integ = 0; integ < 2; integ++) {
        sc.model.opt.integrator = integ;
        assert_int_equal(tn_scenario_start(&sc, s, &err), TN_OK);
        tn_damage_init(&d, &sc.model, sc.head_link);
        tn_input_clear(&in);
        in.npush = sc.npush;
        memcpy(in.push, sc.push, sizeof in.push);
        in.control = &sc.control;
        before = allocations;
        for (i = 0; i < 1200; i++) { /* past the landing (about 0.7 s) */
            assert_int_equal(tn_step(&sc.model, &in, s), TN_OK);
            tn_damage_record(&d, &sc.model, s);
            pushed |= s->time < sc.push[0].start + sc.push[0].duration;
        }
        assert_int_equal(allocations - before, 0);
        for (i = 0; i < sc.model.nlink; i++)
            touched += d.link_peak_force[i] > 0 && d.link_first_impact[i] > 0; /* landed, not stood */
    }
    assert_true(pushed && touched >= 2);
    tn_state_free(s);
}

/* tn_model_new, tn_scenario_new, tn_damage_new: initialised objects, or TN_ERR_NOMEM and NULL */
static void large_objects_allocate_or_fail_cleanly(void **ctx)
{
    tn_model *m, *m2 = &(tn_model){0};
    tn_scenario *sc, *sc2 = &(tn_scenario){0};
    tn_damage *d, *d2 = &(tn_damage){0};
    tn_error err;
    (void)ctx;
    assert_int_equal(tn_model_new(&m, "body", 0, &err), TN_OK);
    assert_string_equal(m->name, "body");
    assert_true(m->floating == 0 && m->opt.timestep == 0.001); /* tn_model_init's */
    assert_int_equal(tn_scenario_new(&sc, &err), TN_OK);
    assert_int_equal(sc->npush, 0);
    assert_int_equal(tn_damage_new(&d, m, 1, &err), TN_OK);
    assert_true(d->head_link == 1 && d->link_first_impact[0] == -1.0); /* tn_damage_init's */

    refuse = 1;
    assert_int_equal(tn_model_new(&m2, "body", 0, &err), TN_ERR_NOMEM);
    assert_string_equal(err.message, "model: out of memory");
    assert_int_equal(tn_scenario_new(&sc2, &err), TN_ERR_NOMEM);
    assert_string_equal(err.message, "scenario: out of memory");
    assert_int_equal(tn_damage_new(&d2, m, 1, NULL), TN_ERR_NOMEM); /* err may be NULL */
    refuse = 0;
    assert_true(m2 == NULL && sc2 == NULL && d2 == NULL);

    tn_damage_free(d);
    tn_scenario_free(sc);
    tn_model_free(m);
    tn_model_free(m2); /* NULL is fine */
    tn_scenario_free(sc2);
    tn_damage_free(d2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(step_allocates_nothing),
        cmocka_unit_test(fall_allocates_nothing),
        cmocka_unit_test(large_objects_allocate_or_fail_cleanly),
    };
    return cmocka_run_group_tests_name("alloc", tests, NULL, NULL);
}
