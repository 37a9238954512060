/* tentou urdf: writes a body's or a robot's URDF (tentou/urdf.h) to a file or to standard
 * output; a robot's massless links can be given mass and inertia on the way. */
#include "opts.h"
#include "tools.h"
#include "tentou/urdf.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

static const char usage[] =
    "usage: tentou urdf BODY.yaml|ROBOT.urdf [--ranges RANGES.yaml] [-o OUT.urdf]\n"
    "                   [--bound-mass KG] [--bound-inertia KGM2]\n"
    "  Writes the body as URDF: one revolute joint per DOF, named after the DOF, with\n"
    "  massless links between the DOFs of a joint; lengths in metres, angles in radians.\n"
    "  A robot's URDF is written as tentou reads it (fixed joints merged, meshes as boxes;\n"
    "  the notes on standard error say what was approximated). Without -o it goes to\n"
    "  standard output.\n"
    "  --ranges FILE         apply an age group's range table (the joint limits)\n"
    "  -o, --output FILE     write FILE atomically instead of standard output\n"
    "  --bound-mass KG       (a robot) every link lighter than KG gets KG, at its centre of\n"
    "                        mass (a massless link's: its origin), as MuJoCo's boundmass\n"
    "  --bound-inertia KGM2  (a robot) every principal moment of inertia of a link about its\n"
    "                        centre of mass below KGM2 is raised to it, its axis kept, as\n"
    "                        MuJoCo's boundinertia. A robot with massless moving links has a\n"
    "                        singular mass matrix and is refused without them; the notes\n"
    "                        name every link they raised.\n";

#define PROG "tentou urdf"

static int is_urdf(const char *path)
{
    size_t n = strlen(path);
    return n >= 5 && strcmp(path + n - 5, ".urdf") == 0;
}

/* Names, on one line, the links whose mass (what 1) or inertia (what 2) a bound raised. */
static void print_raised(const char *path, const tn_model *m, const tn_urdf_import *info,
                         int what, double bound)
{
    int l, n = 0;
    for (l = 0; l < m->nlink; l++) {
        if (!(info->bounded[l] & what))
            continue;
        if (!n++)
            fprintf(stderr, "%s: %s: %s raised to %g %s:", PROG, path,
                    what == 1 ? "mass" : "principal inertia", bound, what == 1 ? "kg" : "kg m^2");
        fprintf(stderr, "%s %s", n > 1 ? "," : "", m->link_name[l]);
    }
    if (n)
        fprintf(stderr, "\n");
}

int tnt_cmd_urdf(int argc, char **argv)
{
    const char *ranges = NULL, *out = NULL, *pos[1];
    tn_urdf_bounds bounds = {0.0, 0.0};
    int bounded = 0, bounded_inertia = 0;
    const tnt_opt opts[] = {
        {"ranges", 0, TNT_OPT_STRING, &ranges, 0, 0, NULL},
        {"output", 'o', TNT_OPT_STRING, &out, 0, 0, NULL},
        {"bound-mass", 0, TNT_OPT_DOUBLE, &bounds.mass, 0, 1e6, &bounded},
        {"bound-inertia", 0, TNT_OPT_DOUBLE, &bounds.inertia, 0, 1e6, &bounded_inertia},
        {NULL, 0, TNT_OPT_FLAG, NULL, 0, 0, NULL},
    };
    static tn_model m;
    static tn_urdf_import info;
    tn_error err;
    int npos, rc;

    rc = tnt_opts_parse(PROG, usage, opts, argc, argv, pos, 1, &npos);
    if (rc != TNT_OPTS_OK)
        return rc == TNT_OPTS_HELP ? 0 : 2;
    if (!npos)
        return tnt_opts_error(PROG, "needs a BODY.yaml or ROBOT.urdf file");
    tn_error_clear(&err);
    if (is_urdf(pos[0])) {
        if (tn_urdf_load_bounded(&m, pos[0], ranges, &bounds, &info, &err) != TN_OK)
            return tnt_fail(PROG, &err);
        fprintf(stderr, "%s: %s: %s\n", PROG, pos[0], info.note);
        print_raised(pos[0], &m, &info, 1, bounds.mass);
        print_raised(pos[0], &m, &info, 2, bounds.inertia);
    } else if (bounded || bounded_inertia) {
        return tnt_opts_error(PROG, "--bound-mass and --bound-inertia apply to a robot's URDF; "
                              "a body file's links have the masses it gives");
    } else if (tn_model_load(&m, pos[0], ranges, &err) != TN_OK) {
        return tnt_fail(PROG, &err);
    }
    if (out)
        return tn_urdf_write(&m, out, &err) == TN_OK ? 0 : tnt_fail(PROG, &err);
    if (tn_urdf_fwrite(&m, stdout, &err) != TN_OK)
        return tnt_fail(PROG, &err);
    if (fflush(stdout) != 0 || ferror(stdout))
        return tnt_failf(PROG, "<stdout>", "cannot write: %s", strerror(errno));
    return 0;
}
