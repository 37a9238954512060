/* Fall benchmark: the paper's scenario stepped as an episode runs it (RK4, 1 ms, floor, push,
 * PD control), timed over whole falls.
 *
 *   bench_fall [SCENARIO]
 *   bench_fall --steps N [SCENARIO]
 *
 * With --steps it only steps the scenario N times from its start, untimed, and prints the
 * end state's checksum: a fixed workload for instruction counts (valgrind --tool=callgrind),
 * whose printed sum must not change when the step is made faster.
 *
 * Prints the median over REPS falls of ns per step and of wall time per simulated second, for
 * the whole fall (to rest, as tn_episode_run steps it), and of a bare stepping loop over the
 * fall's first second (standing, pushed, falling: the 1000 steps bench/mujoco_fall.py has
 * MuJoCo step, so that their ratio compares the same work). When TN_BENCH_DIR is set it writes the body's URDF and the medians there
 * for bench/mujoco_fall.py, which steps the same body in MuJoCo. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "tentou.h"
#include "timing.h"

#define REPS 9

/* the --steps workload: n bare steps from the start, then a sum of the end state's bits */
static int fixed_steps(tn_scenario *sc, tn_state *s, long n)
{
    tn_input in;
    unsigned long long sum = 0;
    long i;
    int j;
    tn_input_clear(&in);
    in.npush = sc->npush;
    memcpy(in.push, sc->push, sizeof in.push);
    in.control = &sc->control;
    tn_scenario_start(sc, s, NULL);
    for (i = 0; i < n; i++)
        if (tn_step(&sc->model, &in, s) != TN_OK)
            break;
    for (j = 0; j < sc->model.nq + sc->model.nv; j++) {
        unsigned long long u;
        double x = j < sc->model.nq ? s->q[j] : s->v[j - sc->model.nq];
        memcpy(&u, &x, sizeof u);
        sum = sum * 1000003ULL + u;
    }
    printf("tentou fall: %ld steps, state sum %016llx\n", i, sum);
    tn_state_free(s);
    return 0;
}

int main(int argc, char **argv)
{
    static tn_scenario sc;
    const char *path = "models/scenarios/paper-push.yaml";
    const char *dir = getenv("TN_BENCH_DIR");
    double per_step[REPS], per_second[REPS], t_end = 0, loop_ns = 0;
    tn_error err;
    tn_state *s;
    tn_input in;
    long steps = 0, fixed = 0;
    int r;
    if (argc > 2 && !strcmp(argv[1], "--steps")) {
        fixed = strtol(argv[2], NULL, 10);
        argc -= 2;
        argv += 2;
    }
    if (argc > 1)
        path = argv[1];
    if (tn_scenario_load(&sc, path, NULL, &err) != TN_OK ||
        tn_scenario_prepare(&sc, &err) != TN_OK) {
        char buf[600];
        tn_error_format(&err, buf, sizeof buf);
        fprintf(stderr, "bench_fall: %s\n", buf);
        return 1;
    }
    s = tn_state_new(&sc.model);
    if (fixed > 0)
        return fixed_steps(&sc, s, fixed);
    for (r = 0; r < REPS; r++) {
        double t0;
        tn_scenario_start(&sc, s, NULL);
        t0 = now_ns();
        tn_episode_run(&sc, NULL, s, NULL, NULL, NULL, NULL);
        per_step[r] = (now_ns() - t0) / (s->time / sc.model.opt.timestep);
        per_second[r] = per_step[r] * 1e-9 / sc.model.opt.timestep;
        t_end = s->time;
    }
    qsort(per_step, REPS, sizeof(double), cmp_double);
    qsort(per_second, REPS, sizeof(double), cmp_double);
    steps = (long)(t_end / sc.model.opt.timestep + 0.5);
    printf("tentou fall: %s, %s, %g s step, floor k %g N/m; %ld steps to rest, median of %d falls\n",
           path, sc.model.opt.integrator == TN_RK4 ? "RK4" : "semi-implicit", sc.model.opt.timestep,
           sc.model.opt.floor_stiffness, steps, REPS);
    printf("  RK4 step with contacts     %9.1f ns   (min %.1f, max %.1f)\n", per_step[REPS / 2],
           per_step[0], per_step[REPS - 1]);
    printf("  steps per second           %9.0f\n", 1e9 / per_step[REPS / 2]);
    printf("  wall per simulated second  %9.2f ms\n", per_second[REPS / 2] * 1e3);
    /* a pure stepping loop over the same fall, no episode bookkeeping */
    {
        double t0, loop[REPS];
        int i;
        tn_input_clear(&in);
        in.npush = sc.npush;
        memcpy(in.push, sc.push, sizeof in.push);
        in.control = &sc.control;
        for (r = 0; r < REPS; r++) {
            tn_scenario_start(&sc, s, NULL);
            t0 = now_ns();
            for (i = 0; i < 1000; i++)
                tn_step(&sc.model, &in, s);
            loop[r] = (now_ns() - t0) / 1000;
        }
        qsort(loop, REPS, sizeof(double), cmp_double);
        loop_ns = loop[REPS / 2];
        printf("  first second, bare loop    %9.1f ns per step\n", loop_ns);
    }
    if (dir) {
        char p[600];
        FILE *f;
        snprintf(p, sizeof p, "%s/fall.urdf", dir);
        tn_urdf_write(&sc.model, p, NULL);
        snprintf(p, sizeof p, "%s/fall.txt", dir);
        if ((f = fopen(p, "w"))) {
            int j;
            fprintf(f, "step_ns %.3f\nloop_ns %.3f\n", per_step[REPS / 2], loop_ns);
            fprintf(f, "timestep %.17g\nstiffness %.17g\ndamping %.17g\n",
                    sc.model.opt.timestep, sc.model.opt.floor_stiffness, sc.model.opt.floor_damping);
            fprintf(f, "root");
            for (j = 0; j < 7; j++)
                fprintf(f, " %.17g", sc.start_q[j]);
            fprintf(f, "\n");
            for (j = 0; j < sc.model.ndof; j++)
                fprintf(f, "dof %s %.17g\n", sc.model.dof_name[j], sc.start_q[7 + j]);
            fclose(f);
        }
    }
    tn_state_free(s);
    return 0;
}
