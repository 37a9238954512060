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

int tnt_write_fall(const tn_scenario *sc, const tn_control *c, const char *scenario,
                   const char *keyframe, const char *dir, int bvh, tn_state *s, tn_damage *d,
                   tn_episode_end *end)
{
    char traj_path[1100], report_path[1100], bvh_path[1100], temp[1200];
    tn_trajectory_info info;
    tn_error err;
    recorder rec;
    FILE *f;
    tn_error_clear(&err);
    if (tnt_make_dir(dir, &err) != 0)
        return tnt_fail(&err);
    tnt_join(traj_path, sizeof traj_path, dir, "trajectory.csv");
    tnt_join(report_path, sizeof report_path, dir, "report.yaml");
    tnt_join(bvh_path, sizeof bvh_path, dir, "trajectory.bvh");
    if (tn_scenario_start(sc, s, &err) != TN_OK)
        return tnt_fail(&err);
    memset(&info, 0, sizeof info);
    snprintf(info.body, sizeof info.body, "%s", sc->body_path);
    snprintf(info.ranges, sizeof info.ranges, "%s", sc->ranges_path);
    snprintf(info.scenario, sizeof info.scenario, "%s", scenario);
    memset(&rec, 0, sizeof rec);
    if (tn_trajectory_open(&rec.traj, &sc->model, traj_path, &info, &err) != TN_OK)
        return tnt_fail(&err);
    tn_damage_init(d, &sc->model, sc->head_link);
    if (tn_episode_run(sc, c, s, d, record_frame, &rec, end) != TN_OK) {
        tn_trajectory_abort(&rec.traj);
        fprintf(stderr, "tentou: %s: the simulation became non-finite at t = %.3f s; nothing "
                        "was written (try a smaller timestep or softer gains)\n", scenario, s->time);
        return 1;
    }
    if (rec.failed) {
        tn_trajectory_abort(&rec.traj);
        return tnt_fail(&rec.err);
    }
    if (!(f = tnt_atomic_open(report_path, temp, sizeof temp, &err))) {
        tn_trajectory_abort(&rec.traj);
        return tnt_fail(&err);
    }
    fprintf(f, "# tentou fall report\nscenario: %s\nbody: %s\nranges: %s\nkeyframe: %s\n",
            scenario, sc->body_path, sc->ranges_path[0] ? sc->ranges_path : "null",
            keyframe ? keyframe : "null");
    fprintf(f, "end: %s\n", tnt_end_name(*end));
    tn_damage_print_yaml(d, &sc->model, f);
    if (tnt_atomic_close(f, temp, report_path, &err) != 0 ||
        tn_trajectory_commit(&rec.traj, &err) != TN_OK) {
        tn_trajectory_abort(&rec.traj);
        remove(report_path);
        return tnt_fail(&err);
    }
    if (bvh) {
        tn_trajectory t;
        tn_status st;
        if (tn_trajectory_load(&t, traj_path, &sc->model, &err) != TN_OK)
            return tnt_fail(&err);
        st = tn_bvh_write(bvh_path, &sc->model, &t, sc->record_rate > 0 ? sc->record_rate : 30.0,
                          &err);
        tn_trajectory_free(&t);
        if (st != TN_OK)
            return tnt_fail(&err);
    }
    return 0;
}
