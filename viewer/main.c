/* tentou-view: look at a fall -- in a window, or offscreen as PNG frames, a filmstrip, a video,
 * a golden-image check or a sheet of every DOF at +20 degrees. */
#include "viewer.h"
#include "../tools/opts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

static const char usage[] =
    "usage:\n"
    "  tentou-view TRAJECTORY.csv [--model BODY.yaml]          a window\n"
    "  tentou-view --offscreen TRAJECTORY.csv -o DIR [--size 640x480] [--fps 30]\n"
    "  tentou-view --offscreen TRAJECTORY.csv --filmstrip OUT.png --every MS\n"
    "  tentou-view --offscreen TRAJECTORY.csv --video OUT.mp4|OUT.gif [--fps 30]\n"
    "  tentou-view TRAJECTORY.csv --snapshot OUT.png [--time T] [--backend B]\n"
    "  tentou-view TRAJECTORY.csv --check GOLDEN.png [--time T] [--tolerance N]\n"
    "  tentou-view --dof-sheet OUT.png [--model BODY.yaml] [--ranges R.yaml] [--size 240x240]\n"
    "  tentou-view --demo-trajectory OUT.csv\n"
    "  tentou-view --version\n"
    "options:\n"
    "  --model BODY       body file instead of the header's '# body:' (" TNV_DEMO_MODEL
    ": built-in)\n"
    "  --time T           the frame shown by --snapshot and --check (s, default 0)\n"
    "  --backend B        osmesa, egl (offscreen) or glfw (a hidden window); default\n"
    "                     OSMesa where built in, else EGL\n"
    "  --tolerance N      pixels --check lets differ when the golden was drawn by\n"
    "                     another renderer (default 1% of the image; same renderer: 0)\n"
    "  --no-forces        no contact-force arrows     --peaks  colour links by peak force\n"
    "  --azimuth DEG      camera direction about z (default: across the fall)\n"
    "  --elevation DEG    camera height angle (default 18)\n"
    "  --frames N         close the window after N frames (for scripts)\n"
    "  --scenario FILE    draw the floor of this scenario (its height, and its stiffness\n"
    "                     and damping for the floor-force arrows and peak colours)\n"
    "  --floor-height Z   --floor-stiffness K   --floor-damping C\n"
    "                     the floor's numbers (m, N/m, N s/m), over the scenario's or\n"
    "                     the default floor\n"
    "window keys: space play/pause, left/right step, up/down speed, drag the bar to\n"
    "  scrub, mouse orbit/pan/zoom, f follow, c arrows, p peak colours, h help, q quit\n";

#define PROG "tentou-view"

static int size_arg(const char *s, int *w, int *h)
{
    char *end;
    long a = strtol(s, &end, 10), b;
    const char *second = end + 1;
    if (end == s || *end != 'x')
        return tnt_opts_error(PROG, "--size: '%s' is not WIDTHxHEIGHT", s);
    b = strtol(second, &end, 10);
    if (end == second || *end || a < 16 || b < 16 || a > TNV_MAX_SIZE || b > TNV_MAX_SIZE)
        return tnt_opts_error(PROG, "--size: '%s' needs both edges in 16..%d", s, TNV_MAX_SIZE);
    *w = (int)a;
    *h = (int)b;
    return 0;
}

/* the command line into o; -1 to go on, else the exit status */
static int parse(int argc, char **argv, tnv_options *o, const char **demo, int *size_given)
{
    const char *size = NULL, *pos[1];
    int no_forces = 0, version = 0, npos, rc, given[3] = {0, 0, 0};
    long tolerance = -1, frames = 0;
    double az = NAN, el = 18;
    const tnt_opt opts[] = {
        {"offscreen", 0, TNT_OPT_FLAG, &o->offscreen, 0, 0, NULL},
        {"model", 0, TNT_OPT_STRING, &o->model, 0, 0, NULL},
        {"ranges", 0, TNT_OPT_STRING, &o->ranges, 0, 0, NULL},
        {"output", 'o', TNT_OPT_STRING, &o->outdir, 0, 0, NULL},
        {"filmstrip", 0, TNT_OPT_STRING, &o->filmstrip, 0, 0, NULL},
        {"video", 0, TNT_OPT_STRING, &o->video, 0, 0, NULL},
        {"check", 0, TNT_OPT_STRING, &o->check, 0, 0, NULL},
        {"snapshot", 0, TNT_OPT_STRING, &o->snapshot, 0, 0, NULL},
        {"dof-sheet", 0, TNT_OPT_STRING, &o->dof_sheet, 0, 0, NULL},
        {"demo-trajectory", 0, TNT_OPT_STRING, demo, 0, 0, NULL},
        {"backend", 0, TNT_OPT_STRING, &o->backend, 0, 0, NULL},
        {"size", 0, TNT_OPT_STRING, &size, 0, 0, size_given},
        {"fps", 0, TNT_OPT_DOUBLE, &o->fps, 0.1, 1000, NULL},
        {"every", 0, TNT_OPT_DOUBLE, &o->every_ms, 1, 1e6, NULL},
        {"time", 0, TNT_OPT_DOUBLE, &o->time, -1e9, 1e9, NULL},
        {"tolerance", 0, TNT_OPT_INT, &tolerance, 0, 1e8, NULL},
        {"frames", 0, TNT_OPT_INT, &frames, 1, 1e9, NULL},
        {"azimuth", 0, TNT_OPT_DOUBLE, &az, -720, 720, NULL},
        {"elevation", 0, TNT_OPT_DOUBLE, &el, -10, 89, NULL},
        {"no-forces", 0, TNT_OPT_FLAG, &no_forces, 0, 0, NULL},
        {"peaks", 0, TNT_OPT_FLAG, &o->peaks, 0, 0, NULL},
        {"scenario", 0, TNT_OPT_STRING, &o->scenario, 0, 0, NULL},
        {"floor-height", 0, TNT_OPT_DOUBLE, &o->floor_height, -1e3, 1e3, &given[0]},
        {"floor-stiffness", 0, TNT_OPT_DOUBLE, &o->floor_stiffness, 1, 1e7, &given[1]},
        {"floor-damping", 0, TNT_OPT_DOUBLE, &o->floor_damping, 0, 1e5, &given[2]},
        {"version", 0, TNT_OPT_FLAG, &version, 0, 0, NULL},
        {NULL, 0, TNT_OPT_FLAG, NULL, 0, 0, NULL},
    };
    rc = tnt_opts_parse(PROG, usage, opts, argc, argv, pos, 1, &npos);
    if (rc != TNT_OPTS_OK)
        return rc == TNT_OPTS_HELP ? 0 : 2;
    if (version) {
        printf("tentou-view %s\n", TN_VERSION_STRING);
        return 0;
    }
    if (size && size_arg(size, &o->width, &o->height))
        return 2;
    o->floor_given = given[0] | given[1] << 1 | given[2] << 2;
    o->trajectory = npos ? pos[0] : NULL;
    o->forces = !no_forces;
    o->tolerance = (int)tolerance;
    o->frames = (int)frames;
    o->azimuth = isnan(az) ? az : az * PI / 180;
    o->elevation = el * PI / 180;
    return -1;
}

int main(int argc, char **argv)
{
    tnv_options o;
    int rc, size_given = 0;
    const char *demo = NULL;
    memset(&o, 0, sizeof o);
    o.width = 640;
    o.height = 480;
    o.fps = 30;
    o.every_ms = -1;
    if (argc < 2) {
        fputs(usage, stderr);
        return 2;
    }
    if ((rc = parse(argc, argv, &o, &demo, &size_given)) >= 0)
        return rc;
    if (demo)
        return tnv_demo_write(demo) ? 1 : (printf("wrote %s\n", demo), 0);
    if (o.dof_sheet) {
        if (!size_given)
            o.width = o.height = 240;
        return tnv_run_offscreen(&o);
    }
    if (!o.trajectory)
        return tnt_opts_error(PROG, "no trajectory file given");
    if (o.filmstrip && !(o.every_ms > 0))
        return tnt_opts_error(PROG, "--filmstrip needs --every MS");
    if (o.filmstrip && !size_given) {
        o.width = 320;
        o.height = 400;
    }
    if (o.backend && !o.check && !o.snapshot)
        return tnt_opts_error(PROG, "--backend applies to --snapshot and --check");
    if (o.offscreen || o.outdir || o.filmstrip || o.video || o.check || o.snapshot)
        return tnv_run_offscreen(&o);
    return tnv_run_window(&o);
}
