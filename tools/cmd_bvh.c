/* tentou bvh TRAJECTORY.csv [--model BODY.yaml] [--ranges FILE] -o OUT.bvh [--fps N]
 * Writes a recorded motion as BVH (tentou/bvh.h) for animation tools. */
#include "tools.h"
#include "tentou/bvh.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char usage[] =
    "usage: tentou bvh TRAJECTORY.csv [--model BODY.yaml] [--ranges FILE] -o OUT.bvh [--fps N]\n"
    "  Writes the trajectory as BVH: y-up (BVH X = tentou y, Y = z, Z = x; the body faces +Z),\n"
    "  metres, degrees, one joint per link with 3 rotation channels, resampled to N frames\n"
    "  per second (default 30; give the recording rate to keep every frame as recorded).\n"
    "  --model FILE   the body the trajectory was recorded with (default: its header's body)\n"
    "  --ranges FILE  the range table to load the body with (default: the header's)\n"
    "  -o FILE        output file, written atomically\n"
    "  --fps N        frames per second, above 0 and at most 10000\n";

static int report(const tn_error *err)
{
    char msg[1100];
    tn_error_format(err, msg, sizeof msg);
    fprintf(stderr, "tentou bvh: %s\n", msg);
    return 1;
}

static int readable(const char *path)
{
    FILE *f = fopen(path, "r");
    if (f)
        fclose(f);
    return f != NULL;
}

/* A path from the trajectory's header: as written (relative to where the run started), else
 * relative to the trajectory's own folder. */
static void header_path(const char *traj, const char *p, char *out, size_t size)
{
    const char *slash = strrchr(traj, '/');
    snprintf(out, size, "%s", p);
    if (readable(out) || p[0] == '/' || !slash)
        return;
    snprintf(out, size, "%.*s/%s", (int)(slash - traj), traj, p);
    if (!readable(out))
        snprintf(out, size, "%s", p); /* report the path as recorded */
}

int tnt_cmd_bvh(int argc, char **argv)
{
    static tn_model m;
    const char *traj = NULL, *body = NULL, *ranges = NULL, *out = NULL, *fps_arg = NULL;
    char body_buf[1100], ranges_buf[1100];
    tn_trajectory_info info;
    tn_trajectory t;
    tn_error err;
    double fps = TN_BVH_DEFAULT_FPS;
    int i, rc;

    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
            fputs(usage, stdout);
            return 0;
        } else if (!strcmp(argv[i], "--model") || !strcmp(argv[i], "--ranges") ||
                   !strcmp(argv[i], "-o") || !strcmp(argv[i], "--fps")) {
            if (i + 1 >= argc)
                return tnt_usage_error("bvh", "option %s needs a value", argv[i]);
            if (!strcmp(argv[i], "--model"))
                body = argv[++i];
            else if (!strcmp(argv[i], "--ranges"))
                ranges = argv[++i];
            else if (!strcmp(argv[i], "-o"))
                out = argv[++i];
            else
                fps_arg = argv[++i];
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            return tnt_usage_error("bvh", "unknown option '%s'", argv[i]);
        } else if (!traj) {
            traj = argv[i];
        } else {
            return tnt_usage_error("bvh", "unexpected argument '%s'", argv[i]);
        }
    }
    if (!traj)
        return tnt_usage_error("bvh", "%s", "needs a TRAJECTORY.csv file");
    if (!out)
        return tnt_usage_error("bvh", "%s", "needs an output file: -o OUT.bvh");
    if (fps_arg) {
        char *end;
        fps = strtod(fps_arg, &end);
        if (end == fps_arg || *end != '\0' || !isfinite(fps) || !(fps > 0) ||
            fps > TN_BVH_MAX_FPS)
            return tnt_usage_error("bvh",
                                   "--fps '%s' is not a frame rate above 0 and at most 10000",
                                   fps_arg);
    }

    tn_error_clear(&err);
    if (tn_trajectory_read_info(traj, &info, &err) != TN_OK)
        return report(&err);
    if (!body) {
        if (!info.body[0]) {
            fprintf(stderr, "tentou bvh: %s names no body; give --model BODY.yaml\n", traj);
            return 2;
        }
        header_path(traj, info.body, body_buf, sizeof body_buf);
        body = body_buf;
        if (!ranges && info.ranges[0]) {
            header_path(traj, info.ranges, ranges_buf, sizeof ranges_buf);
            ranges = ranges_buf;
        }
    }
    if (tn_model_load(&m, body, ranges, &err) != TN_OK) {
        report(&err);
        if (body == body_buf)
            fprintf(stderr, "tentou bvh: (the body named in %s's header; give --model BODY.yaml)\n",
                    traj);
        return 1;
    }
    if (tn_trajectory_load(&t, traj, &m, &err) != TN_OK)
        return report(&err);
    rc = tn_bvh_write(out, &m, &t, fps, &err) == TN_OK ? 0 : report(&err);
    if (rc == 0)
        printf("bvh: %ld frames at %g fps, %d joints -> %s\n", tn_bvh_frame_count(&t, fps), fps,
               m.nlink, out);
    tn_trajectory_free(&t);
    return rc;
}
