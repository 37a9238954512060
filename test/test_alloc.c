/* The step never allocates: every allocation of the library goes through these counters
 * (the test is linked with -Wl,--wrap=malloc,calloc,realloc,free). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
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

void *__wrap_malloc(size_t n) { allocations++; return __real_malloc(n); }
void *__wrap_calloc(size_t n, size_t k) { allocations++; return __real_calloc(n, k); }
void *__wrap_realloc(void *p, size_t n) { allocations++; return __real_realloc(p, n); }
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(step_allocates_nothing),
    };
    return cmocka_run_group_tests_name("alloc", tests, NULL, NULL);
}
