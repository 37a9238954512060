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

int tnt_cmd_fall(int argc, char **argv)
{
    static tn_scenario sc;
    const char *scenario = NULL, *ranges = NULL, *keyframe = NULL, *dir = NULL;
    tn_error err;
    tn_state *s = NULL;
    tn_damage *d = NULL;
    tn_control control;
    tn_episode_end end;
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
    s = tn_state_new(&sc.model);
    d = malloc(sizeof *d);
    if (!s || !d) {
        fprintf(stderr, "tentou: out of memory\n");
        goto out;
    }
    if (tnt_write_fall(&sc, &control, scenario, keyframe, dir, 0, s, d, &end) != 0)
        goto out;
    printf("fall: D = %.1f  HIC15 = %.1f  t = %.2f s (%s)  floor k = %g N/m, c = %g N s/m  -> %s\n",
           d->damage, d->hic15, s->time, tnt_end_name(end), sc.model.opt.floor_stiffness,
           sc.model.opt.floor_damping, dir);
    rc = 0;
out:
    tn_state_free(s);
    free(d);
    return rc;
}
