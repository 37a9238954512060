/* Dynamics benchmark: median nanoseconds per ABA, CRBA, RNEA, RK4 step and semi-implicit step.
 *
 *   bench_dynamics [--quick | --serve-aba] [BODY.yaml]
 *
 * The body is BODY.yaml, else models/humanoid.yaml when it is readable from the working
 * directory, else the builder's test body (test/crosscheck_model.h).
 * Each quantity is timed over REPS repetitions of CALLS calls that cycle through NSTATE random
 * states (test/crosscheck_model.h); the median over the repetitions is printed. Steps run
 * STRIDE consecutive steps from each random state, as a simulation does, from states inside the
 * joint ranges and without applied torques (a passive tumble). Steps are timed
 * with the model's own options and again with the floor on (z = 0; the random states put the
 * root 0 to 2 m high, so some boxes touch it). When the environment names TN_BENCH_DIR, the
 * model's URDF and the medians (key value lines) are written there for bench/pinocchio_aba.py,
 * which times Pinocchio on the same body. With --serve-aba it reads call counts N from stdin and
 * answers each with the ns per call of N ABAs, so that a Python script can interleave tentou's
 * and Pinocchio's timings (the machine's load then touches both alike). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "tentou.h"
#include "timing.h"
#include "tentou/urdf.h"
#include "../test/crosscheck_model.h"

#define NSTATE 64
#define REPS 41
#define STRIDE 20 /* consecutive steps from each random state */

enum what { ABA, CRBA, RNEA, ABA_STEP, RK4, SEMI, RK4_FLOOR, SEMI_FLOOR, NWHAT };
static const char *const what_name[NWHAT] = {"ABA", "CRBA", "RNEA", "ABA, step states", "RK4 step",
                                             "semi-implicit step", "RK4 step, floor",
                                             "semi-implicit, floor"};
static const char *const what_key[NWHAT] = {"aba_ns", "crba_ns", "rnea_ns", "aba_step_states_ns",
                                            "rk4_step_ns",
                                            "semi_implicit_step_ns", "rk4_step_floor_ns",
                                            "semi_implicit_step_floor_ns"};

typedef struct bench {
    tn_model m, m_semi;               /* the same body, RK4 and semi-implicit */
    tn_model m_floor, m_semi_floor;   /* the same with the floor on (box corners vs z = 0) */
    double q[NSTATE][TN_MAX_NQ], v[NSTATE][TN_MAX_NV];
    tn_input in[NSTATE];              /* random generalized forces */
    double sq[NSTATE][TN_MAX_NQ], sv[NSTATE][TN_MAX_NV]; /* starts of the timed steps */
    double out[TN_MAX_NV * TN_MAX_NV];
    tn_state *s;
} bench;

/* One repetition of calls evaluations of w; returns ns per call. */
static double run(bench *b, enum what w, int calls)
{
    tn_state *s = b->s;
    double t0, t1, sink = 0;
    int i;
    t0 = now_ns();
    for (i = 0; i < calls; i++) {
        int k = i % NSTATE;
        /* algorithms start from a random state every call; steps run on from it for STRIDE
         * steps, as a simulation does (a step then reuses the kinematics it ended on) */
        if (w < ABA_STEP) {
            memcpy(s->q, b->q[k], sizeof(double) * (size_t)b->m.nq);
            memcpy(s->v, b->v[k], sizeof(double) * (size_t)b->m.nv);
        } else if (w == ABA_STEP) {
            memcpy(s->q, b->sq[k], sizeof(double) * (size_t)b->m.nq);
            memcpy(s->v, b->sv[k], sizeof(double) * (size_t)b->m.nv);
        } else if (i % STRIDE == 0) {
            k = (i / STRIDE) % NSTATE;
            memcpy(s->q, b->sq[k], sizeof(double) * (size_t)b->m.nq);
            memcpy(s->v, b->sv[k], sizeof(double) * (size_t)b->m.nv);
        }
        switch (w) {
        case ABA: tn_aba(&b->m, s, b->in[k].tau, NULL, b->out); break;
        case CRBA: tn_crba(&b->m, s, b->out); break;
        case RNEA: tn_rnea(&b->m, s, b->in[k].tau, NULL, b->out); break;
        case ABA_STEP: tn_aba(&b->m, s, NULL, NULL, b->out); break;
        case RK4: tn_step(&b->m, NULL, s); break;
        case SEMI: tn_step(&b->m_semi, NULL, s); break;
        case RK4_FLOOR: tn_step(&b->m_floor, NULL, s); break;
        case SEMI_FLOOR: tn_step(&b->m_semi_floor, NULL, s); break;
        default: break;
        }
        sink += b->out[0] + s->q[0];
    }
    t1 = now_ns();
    if (sink != sink) /* keeps the results observable */
        fprintf(stderr, "non-finite result\n");
    return (t1 - t0) / calls;
}

int main(int argc, char **argv)
{
    static bench b;
    static double t[NWHAT][REPS];
    double median[NWHAT];
    const char *dir = getenv("TN_BENCH_DIR");
    const char *body = NULL;
    int quick = 0, serve = 0, calls, reps, w, k, i;
    uint64_t rng = 12345;
    tn_error err;
    tn_status st;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--quick") == 0)
            quick = 1;
        else if (strcmp(argv[i], "--serve-aba") == 0)
            serve = 1;
        else
            body = argv[i];
    }
    calls = quick ? 100 : 1000;
    reps = quick ? 3 : REPS;
    if (!body && access("models/humanoid.yaml", R_OK) == 0)
        body = "models/humanoid.yaml";
    st = body ? tn_model_load(&b.m, body, NULL, &err) : xc_build_model(&b.m, &err);
    if (st != TN_OK) {
        char msg[600];
        tn_error_format(&err, msg, sizeof msg);
        fprintf(stderr, "bench_dynamics: %s\n", msg);
        return 1;
    }
    /* the model's own options (floor off unless the body file enables it), then floor on */
    b.m.opt.integrator = TN_RK4;
    b.m_semi = b.m;
    b.m_semi.opt.integrator = TN_SEMI_IMPLICIT;
    b.m_floor = b.m;
    b.m_floor.opt.floor_enabled = 1;
    b.m_floor.opt.floor_height = 0.0;
    b.m_semi_floor = b.m_floor;
    b.m_semi_floor.opt.integrator = TN_SEMI_IMPLICIT;
    b.s = tn_state_new(&b.m);
    if (!b.s)
        return 1;
    for (k = 0; k < NSTATE; k++) {
        xc_random_state(&b.m, b.s, &rng);
        if (b.m.floating)
            b.s->q[2] += 1.0; /* root height in [0, 2] m: some boxes touch the floor, some not */
        memcpy(b.q[k], b.s->q, sizeof b.q[k]);
        memcpy(b.v[k], b.s->v, sizeof b.v[k]);
        tn_input_clear(&b.in[k]);
        for (i = 0; i < b.m.nv; i++)
            b.in[k].tau[i] = 20.0 * xc_gauss(&rng);
        /* steps start as a simulation's states are: joints inside their ranges, moving at
         * about 1 rad/s, no applied torque (a passive tumble under gravity) */
        memcpy(b.sq[k], b.q[k], sizeof b.sq[k]);
        memcpy(b.sv[k], b.v[k], sizeof b.sv[k]);
        for (i = 0; i < b.m.ndof; i++) {
            const double *r = b.m.dof_range[i];
            double u = 0.5 + 0.5 * xc_gauss(&rng) / 3.0;
            u = u < 0 ? 0 : u > 1 ? 1 : u;
            b.sq[k][7 * b.m.floating + i] = r[0] + u * (r[1] - r[0]);
            b.sv[k][6 * b.m.floating + i] = 0.5 * b.sv[k][6 * b.m.floating + i];
        }
    }

    if (serve) {
        while (scanf("%d", &k) == 1 && k > 0) {
            printf("%.1f\n", run(&b, ABA, k));
            fflush(stdout);
        }
        tn_state_free(b.s);
        return 0;
    }
    printf("tentou dynamics: model '%s' from %s (%d links, %d DOFs, nv %d), median of %d x %d "
           "calls over %d random states\n",
           b.m.name, body ? body : "the builder", b.m.nlink, b.m.ndof, b.m.nv, reps, calls,
           NSTATE);
    /* round robin: a load on the machine during the run touches every quantity alike */
    for (w = 0; w < NWHAT; w++)
        run(&b, (enum what)w, calls / 4); /* warm-up */
    for (k = 0; k < reps; k++)
        for (w = 0; w < NWHAT; w++)
            t[w][k] = run(&b, (enum what)w, calls);
    for (w = 0; w < NWHAT; w++) {
        qsort(t[w], (size_t)reps, sizeof t[w][0], cmp_double);
        median[w] = t[w][reps / 2];
        printf("  %-24s %9.1f ns   (min %.1f, max %.1f)\n", what_name[w], median[w], t[w][0],
               t[w][reps - 1]);
    }
    /* the step ratios compare like with like: ABA at the states the steps start from */
    printf("  %-24s %9.2f      (target <= 4.2)\n", "RK4 step / ABA", median[RK4] / median[ABA_STEP]);
    printf("  %-24s %9.2f\n", "RK4 step, floor / ABA", median[RK4_FLOOR] / median[ABA_STEP]);
    printf("  %-24s %9.2f\n", "semi-implicit / ABA", median[SEMI] / median[ABA_STEP]);

    if (dir && dir[0]) {
        char path[1024];
        FILE *f;
        snprintf(path, sizeof path, "%s/dynamics.urdf", dir);
        if (tn_urdf_write(&b.m, path, &err) != TN_OK) {
            fprintf(stderr, "bench_dynamics: %s: %s\n", path, err.message);
            return 1;
        }
        snprintf(path, sizeof path, "%s/dynamics.txt", dir);
        f = fopen(path, "w");
        if (!f) {
            fprintf(stderr, "bench_dynamics: cannot write %s\n", path);
            return 1;
        }
        fprintf(f, "model %s\n", b.m.name);
        for (w = 0; w < NWHAT; w++)
            fprintf(f, "%s %.1f\n%s_min %.1f\n", what_key[w], median[w], what_key[w], t[w][0]);
        fclose(f);
    }
    tn_state_free(b.s);
    return 0;
}
