/* tentou urdf: writes a body's URDF (tentou/urdf.h) to a file or to standard output. */
#include "opts.h"
#include "tools.h"
#include "tentou/urdf.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

static const char usage[] =
    "usage: tentou urdf BODY.yaml [--ranges RANGES.yaml] [-o OUT.urdf]\n"
    "  Writes the body as URDF: one revolute joint per DOF, named after the DOF, with\n"
    "  massless links between the DOFs of a joint; lengths in metres, angles in radians.\n"
    "  Without -o it goes to standard output.\n"
    "  --ranges FILE      apply an age group's range table (the joint limits)\n"
    "  -o, --output FILE  write FILE atomically instead of standard output\n";

#define PROG "tentou urdf"

int tnt_cmd_urdf(int argc, char **argv)
{
    const char *ranges = NULL, *out = NULL, *pos[1];
    const tnt_opt opts[] = {
        {"ranges", 0, TNT_OPT_STRING, &ranges, 0, 0, NULL},
        {"output", 'o', TNT_OPT_STRING, &out, 0, 0, NULL},
        {NULL, 0, TNT_OPT_FLAG, NULL, 0, 0, NULL},
    };
    static tn_model m;
    tn_error err;
    int npos, rc;

    rc = tnt_opts_parse(PROG, usage, opts, argc, argv, pos, 1, &npos);
    if (rc != TNT_OPTS_OK)
        return rc == TNT_OPTS_HELP ? 0 : 2;
    if (!npos)
        return tnt_opts_error(PROG, "needs a BODY.yaml file");
    tn_error_clear(&err);
    if (tn_model_load(&m, pos[0], ranges, &err) != TN_OK)
        return tnt_fail(PROG, &err);
    if (out)
        return tn_urdf_write(&m, out, &err) == TN_OK ? 0 : tnt_fail(PROG, &err);
    if (tn_urdf_fwrite(&m, stdout, &err) != TN_OK)
        return tnt_fail(PROG, &err);
    if (fflush(stdout) != 0 || ferror(stdout))
        return tnt_failf(PROG, "<stdout>", "cannot write: %s", strerror(errno));
    return 0;
}
