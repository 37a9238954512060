/* make bench: falls per second of `tentou sweep` on the paper's push (bench/sweep.yaml: 80
 * falls, labels and a 5-site IMU written per fall) on 1 and 2 threads, one by one
 * (--lanes 1) and side by side in the lanes, against the bare episodes of the same falls (one
 * by one, damage only, nothing written) in the same run. The target: 200 falls/s on 2 cores.
 *   bench_sweep [--quick]   (--quick: one round instead of the median of 3) */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <unistd.h>

#include "tentou.h"
#include "timing.h"

#define ROUNDS 3
#define RUNS 5 /* bare; one by one and lanes on 1 thread; the same on 2 */

/* CPU seconds of the whole process (every thread): a rate per CPU-second does not depend on
 * how busy the machine is */
static double cpu_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int fail(const tn_error *err)
{
    char buf[700];
    tn_error_format(err, buf, sizeof buf);
    fprintf(stderr, "bench_sweep: %s\n", buf);
    return 1;
}

/* the bare episodes: each fall's push on the prepared scenario of its group, damage only */
static double bare(const tn_study *st, tn_scenario *sc)
{
    tn_fall_values *fv = tn_study_falls(st);
    tn_state *s = tn_state_new(&sc[0].model);
    tn_damage *d = malloc(sizeof *d);
    double t0 = now_ns();
    long i;
    for (i = 0; i < st->samples; i++) {
        tn_scenario *g = &sc[(int)fv[i].v[TN_VAR_GROUP] == (int)fv[0].v[TN_VAR_GROUP] ? 0 : 1];
        double az = fv[i].v[TN_VAR_PUSH_AZIMUTH] * 3.14159265358979323846 / 180;
        g->push[0].force[0] = 1000 * cos(az);
        g->push[0].force[1] = 1000 * sin(az);
        tn_scenario_start(g, s, NULL);
        tn_damage_init(d, &g->model, g->head_link);
        tn_episode_run(g, NULL, s, d, NULL, NULL, NULL);
    }
    t0 = (now_ns() - t0) * 1e-9;
    tn_state_free(s);
    free(d);
    free(fv);
    return (double)st->samples / t0;
}

int main(int argc, char **argv)
{
    static tn_scenario sc[2];
    static const char *const groups[2] = {"models/ranges/elderly-65-85.yaml",
                                          "models/ranges/adult-30-50.yaml"};
    static const char *const what[RUNS] = {
        "bare episodes, one by one, 1 thread",
        "sweep, labels + IMU, one by one, 1 thread", "sweep, labels + IMU, lanes, 1 thread",
        "sweep, labels + IMU, one by one, 2 threads", "sweep, labels + IMU, lanes, 2 threads"};
    tn_study *st = tn_study_new();
    double rate[RUNS][ROUNDS], cpu[RUNS][ROUNDS], med[RUNS], cmed[RUNS];
    char dir[] = "/tmp/tentou-bench-sweep-XXXXXX", cmd[128];
    tn_error err;
    int r, c, stopped, rounds = argc > 1 && !strcmp(argv[1], "--quick") ? 1 : ROUNDS;
    if (!st || tn_study_load(st, "bench/sweep.yaml", &err) != TN_OK)
        return fail(&err);
    for (c = 0; c < 2; c++)
        if (tn_scenario_load(&sc[c], "models/scenarios/paper-push.yaml", groups[c], &err) ||
            tn_scenario_prepare(&sc[c], &err))
            return fail(&err);
    if (!mkdtemp(dir))
        return perror("bench_sweep"), 1;
    for (r = 0; r < rounds; r++) {
        double c0 = cpu_s();
        rate[0][r] = bare(st, sc);
        cpu[0][r] = (double)st->samples / (cpu_s() - c0);
        for (c = 1; c < RUNS; c++) {
            char out[64];
            double t0;
            snprintf(out, sizeof out, "%s/r%d-%d", dir, r, c);
            st->lanes = c % 2 ? 1 : 8;
            t0 = now_ns();
            c0 = cpu_s();
            if (tn_sweep_run(st, out, c <= 2 ? 1 : 2, 0, NULL, NULL, &stopped, &err) != TN_OK)
                return fail(&err);
            rate[c][r] = (double)st->samples / ((now_ns() - t0) * 1e-9);
            cpu[c][r] = (double)st->samples / (cpu_s() - c0);
        }
    }
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "bench_sweep: could not remove %s\n", dir);
    for (c = 0; c < RUNS; c++) {
        qsort(rate[c], (size_t)rounds, sizeof(double), cmp_double);
        med[c] = rate[c][rounds / 2];
        qsort(cpu[c], (size_t)rounds, sizeof(double), cmp_double);
        cmed[c] = cpu[c][rounds / 2];
    }
    printf("sweep: bench/sweep.yaml, %ld falls of the paper's push (%ld online cores), "
           "medians of %d\n", st->samples, sysconf(_SC_NPROCESSORS_ONLN), rounds);
    for (c = 0; c < RUNS; c++)
        printf("sweep: %-44s %8.1f falls/s  %6.1f per CPU-s%s\n", what[c], med[c], cmed[c],
               c == RUNS - 1 ? "  (target 200 falls/s)" : "");
    printf("sweep: %-44s %8.2f x\n", "lanes / one by one, 1 thread", med[2] / med[1]);
    printf("sweep: %-44s %8.2f x\n", "lanes / one by one, 2 threads", med[4] / med[3]);
    printf("sweep: %-44s %8.2f x\n", "one by one / bare (labels, IMU, files)", med[1] / med[0]);
    printf("sweep: %-44s %8.2f x\n", "lanes scaling, 2 / 1 threads", med[4] / med[2]);
    tn_study_free(st);
    return 0;
}
