/* tentou fall SCENARIO [--ranges FILE] [--keyframe FILE] -o DIR
 * Runs one episode and writes DIR/trajectory.csv and DIR/report.yaml. */
#include "tools.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char usage[] =
    "usage: tentou fall SCENARIO [--ranges FILE] [--keyframe FILE] -o DIR\n"
    "  Simulates one fall and writes DIR/trajectory.csv (every recorded frame) and\n"
    "  DIR/report.yaml (the damage report), then prints a one-line summary.\n"
    "  --ranges FILE    joint-range table replacing the scenario's\n"
    "  --keyframe FILE  reflex keyframe (kp and target per DOF), e.g. an evolved best.yaml\n"
    "  -o DIR           output folder (created if missing)\n";

typedef struct recorder {
    tn_trajectory_writer traj;
    tn_error err;
    int failed;
} recorder;

static int record_frame(const tn_model *m, const tn_state *s, void *user)
{
    recorder *r = user;
    if (tn_trajectory_append(&r->traj, m, s, &r->err) != TN_OK) {
        r->failed = 1;
        return 1;
    }
    return 0;
}

static const char *end_name(tn_episode_end e)
{
    return e == TN_END_REST ? "rest" : e == TN_END_CALLER ? "stopped" : "duration";
}

int tnt_cmd_fall(int argc, char **argv)
{
    static tn_scenario sc;
    const char *scenario = NULL, *ranges = NULL, *keyframe = NULL, *dir = NULL;
    char traj_path[1024], report_path[1024], temp[1100];
    tn_error err;
    tn_state *s = NULL;
    tn_damage *d = NULL;
    recorder rec;
    tn_trajectory_info info;
    tn_control control;
    tn_episode_end end;
    FILE *f;
    int i, rc = 1;

    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
            fputs(usage, stdout);
            return 0;
        } else if (!strcmp(argv[i], "--ranges") || !strcmp(argv[i], "--keyframe") ||
                   !strcmp(argv[i], "-o")) {
            if (i + 1 >= argc)
                return tnt_usage_error("fall", "option %s needs a value", argv[i]);
            if (argv[i][1] == 'o')
                dir = argv[++i];
            else if (argv[i][2] == 'r')
                ranges = argv[++i];
            else
                keyframe = argv[++i];
        } else if (argv[i][0] == '-') {
            return tnt_usage_error("fall", "unknown option '%s'", argv[i]);
        } else if (!scenario) {
            scenario = argv[i];
        } else {
            return tnt_usage_error("fall", "unexpected argument '%s'", argv[i]);
        }
    }
    if (!scenario)
        return tnt_usage_error("fall", "%s", "needs a SCENARIO file");
    if (!dir)
        return tnt_usage_error("fall", "%s", "needs an output folder: -o DIR");

    tn_error_clear(&err);
    if (tn_scenario_load(&sc, scenario, ranges, &err) != TN_OK)
        return tnt_fail(&err);
    control = sc.control;
    if (keyframe && tn_keyframe_load(&control, &sc.model, keyframe, &err) != TN_OK)
        return tnt_fail(&err);
    if (tnt_make_dir(dir, &err) != 0)
        return tnt_fail(&err);
    s = tn_state_new(&sc.model);
    d = malloc(sizeof *d);
    if (!s || !d) {
        fprintf(stderr, "tentou: out of memory\n");
        goto out;
    }
    if (tn_scenario_start(&sc, s, &err) != TN_OK) {
        rc = tnt_fail(&err);
        goto out;
    }
    tnt_join(traj_path, sizeof traj_path, dir, "trajectory.csv");
    tnt_join(report_path, sizeof report_path, dir, "report.yaml");
    memset(&info, 0, sizeof info);
    snprintf(info.body, sizeof info.body, "%s", sc.body_path);
    snprintf(info.ranges, sizeof info.ranges, "%s", sc.ranges_path);
    snprintf(info.scenario, sizeof info.scenario, "%s", scenario);
    memset(&rec, 0, sizeof rec);
    if (tn_trajectory_open(&rec.traj, &sc.model, traj_path, &info, &err) != TN_OK) {
        rc = tnt_fail(&err);
        goto out;
    }
    tn_damage_init(d, &sc.model, sc.head_link);
    if (tn_episode_run(&sc, &control, s, d, record_frame, &rec, &end) != TN_OK) {
        tn_trajectory_abort(&rec.traj);
        fprintf(stderr, "tentou: %s: the simulation became non-finite at t = %.3f s; nothing "
                        "was written (try a smaller timestep or softer gains)\n", scenario, s->time);
        goto out;
    }
    if (rec.failed) {
        tn_trajectory_abort(&rec.traj);
        rc = tnt_fail(&rec.err);
        goto out;
    }
    if (!(f = tnt_atomic_open(report_path, temp, sizeof temp, &err))) {
        tn_trajectory_abort(&rec.traj);
        rc = tnt_fail(&err);
        goto out;
    }
    fprintf(f, "# tentou fall report\nscenario: %s\nbody: %s\nranges: %s\nkeyframe: %s\n",
            scenario, sc.body_path, sc.ranges_path[0] ? sc.ranges_path : "null",
            keyframe ? keyframe : "null");
    fprintf(f, "end: %s\n", end_name(end));
    tn_damage_print_yaml(d, &sc.model, f);
    if (tnt_atomic_close(f, temp, report_path, &err) != 0 ||
        tn_trajectory_commit(&rec.traj, &err) != TN_OK) {
        tn_trajectory_abort(&rec.traj);
        remove(report_path);
        rc = tnt_fail(&err);
        goto out;
    }
    printf("fall: D = %.1f  HIC15 = %.1f  t = %.2f s (%s)  floor k = %g N/m, c = %g N s/m  -> %s\n",
           d->damage, d->hic15, s->time, end_name(end), sc.model.opt.floor_stiffness,
           sc.model.opt.floor_damping, dir);
    rc = 0;
out:
    tn_state_free(s);
    free(d);
    return rc;
}
