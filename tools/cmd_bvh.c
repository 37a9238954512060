/* tentou bvh TRAJECTORY.csv [--model BODY.yaml] [--ranges FILE] -o OUT.bvh [--fps N]
 * Writes a recorded motion as BVH (tentou/bvh.h) for animation tools. */
#include "opts.h"
#include "tools.h"
#include "tentou/bvh.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char usage[] =
    "usage: tentou bvh TRAJECTORY.csv [--model BODY.yaml] [--ranges FILE] -o OUT.bvh [--fps N]\n"
    "  Writes the trajectory as BVH: y-up (BVH X = tentou y, Y = z, Z = x; the body faces +Z),\n"
    "  metres, degrees, one joint per link with 3 rotation channels, resampled to N frames\n"
    "  per second (default 30; give the recording rate to keep every frame as recorded).\n"
    "  --model FILE       the body the trajectory was recorded with (default: its header's)\n"
    "  --ranges FILE      the range table to load the body with (default: the header's)\n"
    "  -o, --output FILE  output file, written atomically\n"
    "  --fps N            frames per second, above 0 and at most 10000\n";

#define PROG "tentou bvh"

static int readable(const char *path)
{
    FILE *f = fopen(path, "r");
    if (f)
        fclose(f);
    return f != NULL;
}

/* A path from the trajectory's header: as written (relative to where the run started), else
 * relative to the trajectory's own folder; a bare name (a sweep's "body.yaml") there first. */
static void header_path(const char *traj, const char *p, char *out, size_t size)
{
    const char *slash = strrchr(traj, '/');
    if (slash && !strchr(p, '/')) {
        snprintf(out, size, "%.*s/%s", (int)(slash - traj), traj, p);
        if (readable(out))
            return;
    }
    snprintf(out, size, "%s", p);
    if (readable(out) || p[0] == '/' || !slash)
        return;
    snprintf(out, size, "%.*s/%s", (int)(slash - traj), traj, p);
    if (!readable(out))
        snprintf(out, size, "%s", p); /* report the path as recorded */
}

/* the body (and its range table) to load: --model, else the trajectory's header */
static int find_body(const char *traj, const tn_trajectory_info *info, const char **body,
                     const char **ranges, char *body_buf, char *ranges_buf, size_t size)
{
    if (*body)
        return 0;
    if (!info->body[0])
        return tnt_failf(PROG, traj, "names no body; give --model BODY.yaml"), 2;
    header_path(traj, info->body, body_buf, size);
    *body = body_buf;
    if (!*ranges && info->ranges[0]) {
        header_path(traj, info->ranges, ranges_buf, size);
        *ranges = ranges_buf;
    }
    return 0;
}

int tnt_cmd_bvh(int argc, char **argv)
{
    static tn_model m;
    const char *traj, *body = NULL, *ranges = NULL, *out = NULL, *pos[1];
    char body_buf[1100], ranges_buf[1100];
    double fps = TN_BVH_DEFAULT_FPS;
    const tnt_opt opts[] = {
        {"model", 0, TNT_OPT_STRING, &body, 0, 0, NULL},
        {"ranges", 0, TNT_OPT_STRING, &ranges, 0, 0, NULL},
        {"output", 'o', TNT_OPT_STRING, &out, 0, 0, NULL},
        {"fps", 0, TNT_OPT_DOUBLE, &fps, 0, TN_BVH_MAX_FPS, NULL},
        {NULL, 0, TNT_OPT_FLAG, NULL, 0, 0, NULL},
    };
    tn_trajectory_info info;
    tn_trajectory t;
    tn_error err;
    int npos, rc;

    rc = tnt_opts_parse(PROG, usage, opts, argc, argv, pos, 1, &npos);
    if (rc != TNT_OPTS_OK)
        return rc == TNT_OPTS_HELP ? 0 : 2;
    if (!npos)
        return tnt_opts_error(PROG, "needs a TRAJECTORY.csv file");
    traj = pos[0];
    if (!out)
        return tnt_opts_error(PROG, "needs an output file: -o OUT.bvh");
    if (!(fps > 0))
        return tnt_opts_error(PROG, "--fps: a frame rate must be above 0");

    tn_error_clear(&err);
    if (tn_trajectory_read_info(traj, &info, &err) != TN_OK)
        return tnt_fail(PROG, &err);
    if ((rc = find_body(traj, &info, &body, &ranges, body_buf, ranges_buf, sizeof body_buf)))
        return rc;
    if (tn_model_load(&m, body, ranges, &err) != TN_OK) {
        tnt_fail(PROG, &err);
        if (body == body_buf)
            fprintf(stderr, "%s: note: the body is named in %s's header; give --model "
                            "BODY.yaml\n", PROG, traj);
        return 1;
    }
    if (tn_trajectory_load(&t, traj, &m, &err) != TN_OK)
        return tnt_fail(PROG, &err);
    rc = tn_bvh_write(out, &m, &t, fps, &err) == TN_OK ? 0 : tnt_fail(PROG, &err);
    if (rc == 0)
        printf("bvh: %ld frames at %g fps, %d joints -> %s\n", tn_bvh_frame_count(&t, fps), fps,
               m.nlink, out);
    tn_trajectory_free(&t);
    return rc;
}
