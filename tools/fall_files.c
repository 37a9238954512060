/* One fall into a folder: trajectory.csv, report.yaml and, when asked, trajectory.bvh, every
 * file written atomically and nothing left behind on failure. Used by `fall` and `evolve`. */
#include "tools.h"

#include <stdio.h>
#include <string.h>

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

const char *tnt_end_name(tn_episode_end e)
{
    return e == TN_END_REST ? "rest" : e == TN_END_CALLER ? "stopped" : "duration";
}

/* the report: what was run, how it ended, the damage (paths as the loader resolved them,
 * written without "dir/.." detours so a reader sees where the files are) */
static int write_report(const char *path, const tn_scenario *sc, const char *scenario,
                        const char *keyframe, tn_episode_end end, const tn_damage *d,
                        tn_error *err)
{
    char scen[1100], body[1100], ranges[1100], key[1100];
    tn_atomic_file f;
    if (tn_atomic_open(&f, path, err) != TN_OK)
        return -1;
    tnt_clean_path(scenario, scen, sizeof scen);
    tnt_clean_path(sc->body_path, body, sizeof body);
    tnt_clean_path(sc->ranges_path, ranges, sizeof ranges);
    tnt_clean_path(keyframe ? keyframe : "", key, sizeof key);
    fprintf(f.fp, "# tentou fall report\nscenario: %s\nbody: %s\nranges: %s\nkeyframe: %s\n",
            scen, body, ranges[0] ? ranges : "null", key[0] ? key : "null");
    fprintf(f.fp, "end: %s\n", tnt_end_name(end));
    tn_damage_print_yaml(d, &sc->model, f.fp);
    return tn_atomic_commit(&f, err) == TN_OK ? 0 : -1;
}

static int write_bvh(const char *prog, const tn_scenario *sc, const char *traj_path,
                     const char *bvh_path)
{
    tn_trajectory t;
    tn_error err;
    tn_status st;
    tn_error_clear(&err);
    if (tn_trajectory_load(&t, traj_path, &sc->model, &err) != TN_OK)
        return tnt_fail(prog, &err);
    st = tn_bvh_write(bvh_path, &sc->model, &t, sc->record_rate > 0 ? sc->record_rate : 30.0,
                      &err);
    tn_trajectory_free(&t);
    return st == TN_OK ? 0 : tnt_fail(prog, &err);
}

int tnt_write_fall(const char *prog, const tn_scenario *sc, const tn_control *c,
                   const char *scenario, const char *keyframe, const char *dir, int bvh,
                   tn_state *s, tn_damage *d, tn_episode_end *end)
{
    char traj_path[1100], report_path[1100], bvh_path[1100];
    tn_trajectory_info info;
    tn_error err;
    recorder rec;
    tn_error_clear(&err);
    if (tnt_make_dir(dir, &err) != 0)
        return tnt_fail(prog, &err);
    tnt_join(traj_path, sizeof traj_path, dir, "trajectory.csv");
    tnt_join(report_path, sizeof report_path, dir, "report.yaml");
    tnt_join(bvh_path, sizeof bvh_path, dir, "trajectory.bvh");
    if (tn_scenario_start(sc, s, &err) != TN_OK)
        return tnt_fail(prog, &err);
    memset(&info, 0, sizeof info);
    tnt_clean_path(sc->body_path, info.body, sizeof info.body);
    tnt_clean_path(sc->ranges_path, info.ranges, sizeof info.ranges);
    tnt_clean_path(scenario, info.scenario, sizeof info.scenario);
    memset(&rec, 0, sizeof rec);
    if (tn_trajectory_open(&rec.traj, &sc->model, traj_path, &info, &err) != TN_OK)
        return tnt_fail(prog, &err);
    tn_damage_init(d, &sc->model, sc->head_link);
    if (tn_episode_run(sc, c, s, d, record_frame, &rec, end) != TN_OK) {
        tn_trajectory_abort(&rec.traj);
        return tnt_failf(prog, scenario, "the simulation became non-finite at t = %.3f s; "
                         "nothing was written (try a smaller timestep or softer gains)", s->time);
    }
    if (rec.failed) {
        tn_trajectory_abort(&rec.traj);
        return tnt_fail(prog, &rec.err);
    }
    /* the report first, then the trajectory: a failure of either leaves neither new */
    if (write_report(report_path, sc, scenario, keyframe, *end, d, &err) != 0) {
        tn_trajectory_abort(&rec.traj);
        return tnt_fail(prog, &err);
    }
    if (tn_trajectory_commit(&rec.traj, &err) != TN_OK) {
        remove(report_path);
        return tnt_fail(prog, &err);
    }
    return bvh ? write_bvh(prog, sc, traj_path, bvh_path) : 0;
}
