/* The bridge's simulation (bridge_node.h): reset, one step under the commands and pushes, and
 * the loop that paces free-running steps by the wall clock between rounds of the network. */
#include "bridge_node.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

double tnt_node_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int tnt_node_fallen(const tnt_node *x)
{
    return x->model.floating && x->s->q[2] < 0.5 * x->start_height;
}

tn_status tnt_node_reset(tnt_node *x, tn_error *err)
{
    tn_status st = TN_OK;
    if (x->sc) {
        st = tn_scenario_start(x->sc, x->s, err);
        x->control = x->sc->control;
        x->npush = x->sc->npush;
        memcpy(x->push, x->sc->push, sizeof x->push);
    } else {
        tn_state_reset(&x->model, x->s);
        memset(&x->control, 0, sizeof x->control); /* limp until commanded */
        x->npush = 0;
    }
    x->commanded = 0;
    memset(x->effort, 0, sizeof x->effort);
    x->step = 0;
    x->diverged = 0;
    x->start_height = x->model.floating ? x->s->q[2] : 0;
    x->wall_ref = tnt_node_now();
    x->sim_ref = x->s->time;
    tn_kinematics(&x->model, x->s);
    return st;
}

int tnt_node_step(tnt_node *x)
{
    tn_input in;
    int i, j0 = tnt_node_joint0(&x->model), k = 0;
    tn_status st;
    if (x->diverged)
        return -1;
    tn_input_clear(&in);
    for (i = 0; i < x->model.ndof; i++)
        in.tau[j0 + i] = x->effort[i];
    /* expired pushes leave the table */
    for (i = 0; i < x->npush; i++)
        if (x->s->time < x->push[i].start + x->push[i].duration)
            x->push[k++] = x->push[i];
    x->npush = k;
    in.npush = x->npush;
    memcpy(in.push, x->push, sizeof in.push);
    in.control = &x->control;
    st = tn_step(&x->model, &in, x->s);
    if (st != TN_OK) {
        x->diverged = 1;
        tnt_node_rosout(x, 8, "the simulation diverged (non-finite state); call /sim/reset");
        tn_bridge_status(x->b, "error", "the simulation diverged; call /sim/reset");
        return -1;
    }
    x->step++;
    return 0;
}

/* Free-running: the steps due by the wall clock times the real-time factor, each state due
 * published. Catches up at most 100 ms per round so the network keeps being served; further
 * behind, the clock is re-anchored rather than racing. */
static void run_due_steps(tnt_node *x, long pub_every)
{
    double target = x->sim_ref + (tnt_node_now() - x->wall_ref) * x->rtf;
    int n = 0;
    while (x->s->time + 0.5 * x->model.opt.timestep < target && n < 100) {
        if (tnt_node_step(x))
            break;
        n++;
        /* every state due is published, so a rate of 1 kHz means 1000 distinct states per
         * simulated second even when a round runs several steps */
        if (x->step % pub_every == 0)
            tnt_node_publish_state(x);
    }
    if (n == 100) {
        x->wall_ref = tnt_node_now();
        x->sim_ref = x->s->time;
    }
}

int tnt_node_run(tnt_node *x, volatile sig_atomic_t *stop)
{
    long pub_every = (long)floor(1.0 / (x->rate * x->model.opt.timestep) + 0.5);
    if (pub_every < 1)
        pub_every = 1;
    while (!*stop) {
        int wait_ms = 20;
        if (!x->lockstep && !x->diverged) {
            run_due_steps(x, pub_every);
            wait_ms = 1; /* poll's millisecond: steps run in small batches at 1 kHz on average */
        }
        if (tn_bridge_poll(x->b, wait_ms))
            return -1;
    }
    return 0;
}
