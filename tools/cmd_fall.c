/* tentou fall SCENARIO [--ranges FILE] [--keyframe FILE] -o DIR [--force]
 * Runs one episode and writes DIR/trajectory.csv and DIR/report.yaml. */
#include "opts.h"
#include "tools.h"

#include <stdio.h>
#include <stdlib.h>

static const char usage[] =
    "usage: tentou fall SCENARIO [--ranges FILE] [--keyframe FILE] -o DIR [--force]\n"
    "  Simulates one fall and writes DIR/trajectory.csv (every recorded frame) and\n"
    "  DIR/report.yaml (the damage report), then prints a one-line summary.\n"
    "  --ranges FILE    joint-range table replacing the scenario's\n"
    "  --keyframe FILE  reflex keyframe (kp and target per DOF), e.g. an evolved best.yaml\n"
    "  -o, --output DIR output folder (created if missing; refused if it holds anything)\n"
    "  --force          write into a folder that holds files (replacing trajectory.csv and\n"
    "                   report.yaml there)\n";

#define PROG "tentou fall"

int tnt_cmd_fall(int argc, char **argv)
{
    tn_scenario *sc = NULL;
    const char *scenario = NULL, *ranges = NULL, *keyframe = NULL, *dir = NULL, *pos[1];
    int npos, force = 0, rc = 1;
    const tnt_opt opts[] = {
        {"ranges", 0, TNT_OPT_STRING, &ranges, 0, 0, NULL},
        {"keyframe", 0, TNT_OPT_STRING, &keyframe, 0, 0, NULL},
        {"output", 'o', TNT_OPT_STRING, &dir, 0, 0, NULL},
        {"force", 0, TNT_OPT_FLAG, &force, 0, 0, NULL},
        {NULL, 0, TNT_OPT_FLAG, NULL, 0, 0, NULL},
    };
    tn_error err;
    tn_state *s = NULL;
    tn_damage *d = NULL;
    tn_control control;
    tn_episode_end end;

    rc = tnt_opts_parse(PROG, usage, opts, argc, argv, pos, 1, &npos);
    if (rc != TNT_OPTS_OK)
        return rc == TNT_OPTS_HELP ? 0 : 2;
    rc = 1;
    scenario = npos ? pos[0] : NULL;
    if (!scenario)
        return tnt_opts_error(PROG, "needs a SCENARIO file");
    if (!dir)
        return tnt_opts_error(PROG, "needs an output folder: -o DIR");
    /* never mix a new fall into a folder of other results by accident */
    if (!force && tnt_dir_has_entries(dir))
        return tnt_failf(PROG, dir, "the folder is not empty; give --force to write into it, "
                         "or choose another folder"), 2;

    tn_error_clear(&err);
    if (tn_scenario_new(&sc, &err) || tn_scenario_load(sc, scenario, ranges, &err) != TN_OK ||
        tn_scenario_prepare(sc, &err) != TN_OK) {
        rc = tnt_fail(PROG, &err);
        goto out;
    }
    tnt_body_note(sc);
    control = sc->control;
    if ((keyframe && tn_keyframe_load(&control, &sc->model, keyframe, &err) != TN_OK) ||
        tn_damage_new(&d, &sc->model, sc->head_link, &err)) {
        rc = tnt_fail(PROG, &err);
        goto out;
    }
    if (!(s = tn_state_new(&sc->model))) {
        tnt_failf(PROG, NULL, "out of memory");
        goto out;
    }
    if (tnt_write_fall(PROG, sc, &control, scenario, keyframe, dir, 0, s, d, &end) != 0)
        goto out;
    printf("fall: D = %.1f  HIC15 = %.1f  t = %.2f s (%s)  floor k = %g N/m, c = %g N s/m  -> %s\n",
           d->damage, d->hic15, s->time, tnt_end_name(end), sc->model.opt.floor_stiffness,
           sc->model.opt.floor_damping, dir);
    rc = 0;
out:
    tn_state_free(s);
    tn_damage_free(d);
    tn_scenario_free(sc);
    return rc;
}
