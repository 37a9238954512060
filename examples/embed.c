/* Embedding tentou: load the paper's scenario, step the push and the fall, print the damage. */
#include <stdio.h>
#include <string.h>
#include <tentou.h>

int main(int argc, char **argv)
{
    static tn_scenario sc; /* model + push + control: large, so not on the stack */
    static tn_damage damage;
    char msg[700];
    tn_error err;
    tn_input in;
    if (tn_scenario_load(&sc, argc > 1 ? argv[1] : "models/scenarios/paper-push.yaml", NULL, &err) ||
        tn_scenario_prepare(&sc, &err)) {       /* balance and settle the stance */
        tn_error_format(&err, msg, sizeof msg);
        return fprintf(stderr, "%s\n", msg), 1;
    }
    tn_state *s = tn_state_new(&sc.model);    /* the only allocation: steps never allocate */
    tn_scenario_start(&sc, s, NULL);          /* the settled stance, on the floor */
    tn_damage_init(&damage, &sc.model, sc.head_link);
    tn_input_clear(&in);
    in.npush = sc.npush;                      /* the 1000 N push on the torso */
    memcpy(in.push, sc.push, sizeof in.push);
    in.control = &sc.control;                 /* PD toward the reflex keyframe */
    for (int i = 0; i < 2000 && tn_step(&sc.model, &in, s) == TN_OK; i++) /* 2 s at 1 ms */
        tn_damage_record(&damage, &sc.model, s);
    printf("head at %.2f m after %.1f s; damage D = %.0f, head HIC15 = %.0f\n",
           s->link_pos[sc.head_link][2], s->time, damage.damage, damage.hic15);
    tn_state_free(s);
    return 0;
}
