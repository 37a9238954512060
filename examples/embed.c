/* Embedding tentou: load the paper's scenario, step the push and the fall, print the damage. */
#include <stdio.h>
#include <string.h>
#include <tentou.h>

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "models/scenarios/paper-push.yaml";
    tn_scenario *sc = NULL; /* model + push + control */
    tn_damage *damage = NULL;
    tn_state *s = NULL;     /* steps never allocate: these three are all there is */
    tn_input in;
    tn_error err;
    int rc = 1;
    if (tn_scenario_new(&sc, &err) || tn_scenario_load(sc, path, NULL, &err) ||
        tn_scenario_prepare(sc, &err) ||  /* balance and settle the stance */
        tn_damage_new(&damage, &sc->model, sc->head_link, &err)) {
        char msg[700];
        tn_error_format(&err, msg, sizeof msg);
        fprintf(stderr, "%s\n", msg);
    } else if (!(s = tn_state_new(&sc->model))) {
        fprintf(stderr, "out of memory\n");
    } else {
        tn_scenario_start(sc, s, NULL);           /* the settled stance, on the floor */
        tn_input_clear(&in);
        in.npush = sc->npush;                     /* the 1000 N push on the torso */
        memcpy(in.push, sc->push, sizeof in.push);
        in.control = &sc->control;                /* PD toward the reflex keyframe */
        for (int i = 0; i < 2000 && tn_step(&sc->model, &in, s) == TN_OK; i++) /* 2 s at 1 ms */
            tn_damage_record(damage, &sc->model, s);
        printf("head at %.2f m after %.1f s; damage D = %.0f, head HIC15 = %.0f\n",
               s->link_pos[sc->head_link][2], s->time, damage->damage, damage->hic15);
        rc = 0;
    }
    tn_state_free(s);
    tn_damage_free(damage);
    tn_scenario_free(sc);
    return rc;
}
