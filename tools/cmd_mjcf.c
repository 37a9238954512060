/* tentou mjcf BODY [--ranges FILE] [--scenario FILE] -o OUT.xml
 * Writes a body (and a scenario's floor, stance, reflex and pushes) as MJCF for MuJoCo. */
#include "opts.h"
#include "tools.h"
#include "tentou/mjcf.h"

#include <sys/stat.h>

static const char usage[] =
    "usage: tentou mjcf BODY [--ranges FILE] [--scenario FILE] -o OUT.xml\n"
    "  Writes the body as MJCF for MuJoCo: one body per link, one hinge per DOF, a free joint\n"
    "  on the root, a floor plane, the joint ranges, link-floor contacts only.\n"
    "  BODY is a body file (.yaml) or a robot (.urdf); with --scenario it may be left out.\n"
    "  --ranges FILE    joint-range table (the joint limits and the start pose)\n"
    "  --scenario FILE  add the scenario's options, its settled stance as keyframe 'stance',\n"
    "                   the reflex PD as position actuators and the pushes (docs/mujoco.md)\n"
    "  -o, --output FILE  the MJCF file, written atomically\n";

/* 1 when a and b name the same file */
static int same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    return stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}

int tnt_cmd_mjcf(int argc, char **argv)
{
    static tn_scenario sc;
    static tn_model model;
    const char *body = NULL, *ranges = NULL, *scenario = NULL, *out = NULL, *pos[1];
    const tnt_opt opts[] = {
        {"ranges", 0, TNT_OPT_STRING, &ranges, 0, 0, NULL},
        {"scenario", 0, TNT_OPT_STRING, &scenario, 0, 0, NULL},
        {"output", 'o', TNT_OPT_STRING, &out, 0, 0, NULL},
        {NULL, 0, TNT_OPT_FLAG, NULL, 0, 0, NULL},
    };
    tn_error err;
    int npos, rc = tnt_opts_parse("tentou mjcf", usage, opts, argc, argv, pos, 1, &npos);
    if (rc != TNT_OPTS_OK)
        return rc == TNT_OPTS_HELP ? 0 : 2;
    body = npos ? pos[0] : NULL;
    if (!body && !scenario)
        return tnt_opts_error("tentou mjcf", "needs a BODY file or --scenario");
    if (!out)
        return tnt_opts_error("tentou mjcf", "needs an output file: -o OUT.xml");
    tn_error_clear(&err);
    if (scenario) {
        if (tn_scenario_load(&sc, scenario, ranges, &err) != TN_OK ||
            tn_scenario_prepare(&sc, &err) != TN_OK)
            return tnt_fail("tentou mjcf", &err);
        tnt_body_note(&sc);
        if (body && !same_file(body, sc.body_path))
            return tnt_opts_error("tentou mjcf", "the scenario's body is %s, not %s",
                                  sc.body_path, body);
        if (tn_mjcf_write(&sc.model, &sc, out, &err) != TN_OK)
            return tnt_fail("tentou mjcf", &err);
        return 0;
    }
    if (tnt_load_body(&model, body, ranges, &err) != TN_OK ||
        tn_mjcf_write(&model, NULL, out, &err) != TN_OK)
        return tnt_fail("tentou mjcf", &err);
    return 0;
}
