/* The episode: the step loop of one fall, with pushes, control, damage and early stop. */
#include "tentou/scenario.h"
#include "engine/internal.h"
#include "sim.h"
#include "engine/stages1.h"

double tni_quiet_from(const tn_push *push, int npush, double onset)
{
    double t = onset > 0.0 ? onset : 0.0;
    int i;
    for (i = 0; i < npush; i++)
        if (push[i].start + push[i].duration > t)
            t = push[i].start + push[i].duration;
    return t;
}

tn_status tn_episode_run(const tn_scenario *sc, const tn_control *c, tn_state *s, tn_damage *d,
                         tn_frame_fn frame, void *user, tn_episode_end *end)
{
    const tn_model *m = &sc->model;
    tn_input in;
    double h = m->opt.timestep, quiet_from, still = 0.0;
    long nstep = (long)(sc->duration / h + 0.5), every, k;
    tn_episode_end why = TN_END_DURATION;
    tn_status st = TN_OK;

    tn_input_clear(&in);
    in.npush = sc->npush;
    memcpy(in.push, sc->push, sizeof in.push);
    in.control = c ? c : &sc->control;
    quiet_from = tni_quiet_from(sc->push, sc->npush, in.control->onset);
    every = sc->record_rate > 0 ? (long)(1.0 / (sc->record_rate * h) + 0.5) : 0;
    if (every < 1)
        every = 1;
    if (frame && frame(m, s, user))
        why = TN_END_CALLER;
    for (k = 1; k <= nstep && why == TN_END_DURATION; k++) {
        if ((st = tn_step(m, &in, s)) != TN_OK)
            break;
        if (d)
            tn_damage_record(d, m, s);
        if (frame && (k % every == 0) && frame(m, s, user)) {
            why = TN_END_CALLER;
            break;
        }
        /* at rest: every link slow for rest_time, once the pushes and the reaction began */
        if (sc->rest_time > 0 && s->time > quiet_from) {
            still = tw_max_link_speed(m, s) < sc->rest_speed ? still + h : 0.0;
            if (still >= sc->rest_time)
                why = TN_END_REST;
        }
    }
    /* the last state is always a frame, so a trajectory ends where the episode did */
    if (frame && st == TN_OK && why != TN_END_CALLER && (k - 1) % every != 0)
        frame(m, s, user);
    if (end)
        *end = why;
    return st;
}
