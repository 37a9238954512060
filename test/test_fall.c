/* Falls of the humanoid: it stands without a push, falls with the paper's, and reports it. */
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

static const char *const groups[] = {"models/ranges/elderly-65-85.yaml",
                                     "models/ranges/adult-30-50.yaml",
                                     "models/ranges/adult-30-50-b.yaml"};

static void load(tn_scenario *sc, const char *ranges)
{
    tn_error err;
    tn_status st = tn_scenario_load(sc, SCENARIO, ranges, &err);
    if (st == TN_OK)
        st = tn_scenario_prepare(sc, &err);
    if (st != TN_OK) {
        char buf[600];
        tn_error_format(&err, buf, sizeof buf);
        fail_msg("%s", buf);
    }
}

/* Without a push the body stands for 3 s: its centre of mass moves less than 1 cm. */
static void stands_without_push(void **ctx)
{
    static tn_scenario sc;
    size_t g;
    (void)ctx;
    for (g = 0; g < sizeof groups / sizeof groups[0]; g++) {
        tn_state *s;
        tn_input in;
        double c0[3], c[3], worst = 0;
        int i, k;
        load(&sc, groups[g]);
        sc.npush = 0;
        s = tn_state_new(&sc.model);
        assert_int_equal(tn_scenario_start(&sc, s, NULL), TN_OK);
        tn_com(&sc.model, s, c0);
        tn_input_clear(&in);
        in.control = &sc.control;
        for (i = 0; i < 3000; i++) {
            double d = 0;
            assert_int_equal(tn_step(&sc.model, &in, s), TN_OK);
            tn_com(&sc.model, s, c);
            for (k = 0; k < 3; k++)
                d += (c[k] - c0[k]) * (c[k] - c0[k]);
            if (sqrt(d) > worst)
                worst = sqrt(d);
        }
        printf("    %s: centre of mass moved at most %.2f mm in 3 s\n", groups[g], worst * 1e3);
        assert_true(worst < 0.01);
        tn_state_free(s);
    }
}

typedef struct lowest { int head; double first_low; } lowest;

static int watch_head(const tn_model *m, const tn_state *s, void *user)
{
    lowest *w = user;
    (void)m;
    if (w->first_low < 0 && s->link_pos[w->head][2] < 0.3)
        w->first_low = s->time;
    return 0;
}

/* With the paper's push the body falls: the head is below 0.3 m within 2 s. */
static void falls_with_push(void **ctx)
{
    static tn_scenario sc;
    static tn_damage d;
    size_t g;
    (void)ctx;
    for (g = 0; g < sizeof groups / sizeof groups[0]; g++) {
        tn_state *s;
        lowest w;
        tn_episode_end end;
        int l, hit = 0;
        load(&sc, groups[g]);
        s = tn_state_new(&sc.model);
        assert_int_equal(tn_scenario_start(&sc, s, NULL), TN_OK);
        w.head = sc.head_link;
        w.first_low = -1;
        tn_damage_init(&d, &sc.model, sc.head_link);
        assert_int_equal(tn_episode_run(&sc, NULL, s, &d, watch_head, &w, &end), TN_OK);
        printf("    %s: head below 0.3 m at %.2f s, D = %.0f, HIC15 = %.0f, ended at %.2f s\n",
               groups[g], w.first_low, d.damage, d.hic15, s->time);
        assert_true(w.first_low > 0 && w.first_low < 2.0);
        assert_true(isfinite(d.damage) && d.damage > 0);
        assert_true(isfinite(d.hic15) && d.hic15 >= 0);
        assert_true(d.floor_stiffness == sc.model.opt.floor_stiffness);
        for (l = 0; l < sc.model.nlink; l++) {
            assert_true(isfinite(d.link_peak_force[l]) && d.link_peak_force[l] >= 0);
            assert_true(d.link_impulse[l] >= 0);
            if (d.link_first_impact[l] > 0)
                hit++;
        }
        assert_true(hit >= 2); /* more than the feet touched the floor */
        assert_true(d.link_first_impact[sc.head_link] != 0); /* the head did not start down */
        tn_state_free(s);
    }
}

/* The report lists every field, with the floor it was measured on. */
static void report_has_every_field(void **ctx)
{
    static tn_scenario sc;
    static tn_damage d;
    static const char *const fields[] = {"damage:", "floor:", "stiffness:", "damping:",
                                         "hic15:", "hic15_window:", "peak_acceleration:",
                                         "peak_force:", "peak_time:", "impulse:",
                                         "first_impact:", "impact_speed:", "weight:", NULL};
    char *buf = NULL;
    size_t len = 0;
    FILE *f;
    tn_state *s;
    int i, l;
    (void)ctx;
    load(&sc, groups[0]);
    s = tn_state_new(&sc.model);
    tn_scenario_start(&sc, s, NULL);
    tn_damage_init(&d, &sc.model, sc.head_link);
    assert_int_equal(tn_episode_run(&sc, NULL, s, &d, NULL, NULL, NULL), TN_OK);
    f = open_memstream(&buf, &len);
    tn_damage_print_yaml(&d, &sc.model, f);
    fclose(f);
    for (i = 0; fields[i]; i++)
        assert_non_null(strstr(buf, fields[i]));
    for (l = 0; l < sc.model.nlink; l++) {
        char key[64];
        snprintf(key, sizeof key, "  %s:\n", sc.model.link_name[l]);
        assert_non_null(strstr(buf, key));
    }
    free(buf);
    tn_state_free(s);
}

/* The same scenario twice gives bit-identical episodes. */
static void episodes_repeat_exactly(void **ctx)
{
    static tn_scenario sc;
    tn_state *a, *b;
    (void)ctx;
    load(&sc, groups[1]);
    a = tn_state_new(&sc.model);
    b = tn_state_new(&sc.model);
    tn_scenario_start(&sc, a, NULL);
    tn_scenario_start(&sc, b, NULL);
    tn_episode_run(&sc, NULL, a, NULL, NULL, NULL, NULL);
    tn_episode_run(&sc, NULL, b, NULL, NULL, NULL, NULL);
    assert_memory_equal(a->q, b->q, sizeof(double) * (size_t)sc.model.nq);
    assert_true(a->time == b->time);
    tn_state_free(a);
    tn_state_free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(stands_without_push),
        cmocka_unit_test(falls_with_push),
        cmocka_unit_test(report_has_every_field),
        cmocka_unit_test(episodes_repeat_exactly),
    };
    return cmocka_run_group_tests_name("fall", tests, NULL, NULL);
}
