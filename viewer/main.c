/* tentou-view: look at a fall -- in a window, or offscreen as PNG frames, a filmstrip, a video,
 * a golden-image check or a sheet of every DOF at +20 degrees. */
#include "viewer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

static void usage(FILE *f)
{
    fprintf(f,
            "usage:\n"
            "  tentou-view TRAJECTORY.csv [--model BODY.yaml]          a window\n"
            "  tentou-view --offscreen TRAJECTORY.csv -o DIR [--size 640x480] [--fps 30]\n"
            "  tentou-view --offscreen TRAJECTORY.csv --filmstrip OUT.png --every MS\n"
            "  tentou-view --offscreen TRAJECTORY.csv --video OUT.mp4|OUT.gif [--fps 30]\n"
            "  tentou-view TRAJECTORY.csv --snapshot OUT.png [--time T] [--backend osmesa|glfw]\n"
            "  tentou-view TRAJECTORY.csv --check GOLDEN.png [--time T] [--tolerance N]\n"
            "  tentou-view --dof-sheet OUT.png [--model BODY.yaml] [--ranges R.yaml] [--size 240x240]\n"
            "  tentou-view --demo-trajectory OUT.csv\n"
            "options:\n"
            "  --model BODY       body file instead of the header's '# body:' (%s: built-in)\n"
            "  --time T           the frame shown by --snapshot and --check (s, default 0)\n"
            "  --tolerance N      pixels --check lets differ when the golden was drawn by\n"
            "                     another renderer (default 1%% of the image; same renderer: 0)\n"
            "  --no-forces        no contact-force arrows     --peaks  colour links by peak force\n"
            "  --azimuth DEG      camera direction about z (default: across the fall)\n"
            "  --elevation DEG    camera height angle (default 18)\n"
            "  --frames N         close the window after N frames (for scripts)\n"
            "window keys: space play/pause, left/right step, up/down speed, drag the bar to\n"
            "  scrub, mouse orbit/pan/zoom, f follow, c arrows, p peak colours, h help, q quit\n",
            TNV_DEMO_MODEL);
}

static int number(const char *opt, const char *s, double lo, double hi, double *out)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end || !isfinite(v) || v < lo || v > hi)
        return tnv_fail("%s: '%s' is not a number in [%g, %g]", opt, s, lo, hi);
    *out = v;
    return 0;
}

static int size_arg(const char *s, int *w, int *h)
{
    char *end;
    long a = strtol(s, &end, 10), b;
    if (end == s || *end != 'x')
        return tnv_fail("--size: '%s' is not WIDTHxHEIGHT", s);
    s = end + 1;
    b = strtol(s, &end, 10);
    if (end == s || *end || a < 16 || b < 16 || a > TNV_MAX_SIZE || b > TNV_MAX_SIZE)
        return tnv_fail("--size: '%s' needs both edges in 16..%d", s, TNV_MAX_SIZE);
    *w = (int)a;
    *h = (int)b;
    return 0;
}

int main(int argc, char **argv)
{
    tnv_options o;
    int i, offscreen = 0, size_given = 0;
    const char *demo = NULL;
    double az = NAN, el = 18, tol = -1;
    memset(&o, 0, sizeof o);
    o.width = 640;
    o.height = 480;
    o.fps = 30;
    o.every_ms = -1;
    o.forces = 1;
    o.tolerance = -1;
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *val = i + 1 < argc ? argv[i + 1] : NULL;
        int takes = 1, bad = 0;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            usage(stdout);
            return 0;
        }
        if (!strcmp(a, "--offscreen")) { offscreen = 1; takes = 0; }
        else if (!strcmp(a, "--no-forces")) { o.forces = 0; takes = 0; }
        else if (!strcmp(a, "--peaks")) { o.peaks = 1; takes = 0; }
        else if (a[0] != '-' || !a[1]) {
            if (o.trajectory)
                return tnv_fail("two trajectory files given: '%s' and '%s'", o.trajectory, a), 2;
            o.trajectory = a;
            takes = 0;
        } else if (!val) {
            return tnv_fail("%s needs a value", a), 2;
        } else if (!strcmp(a, "--model")) o.model = val;
        else if (!strcmp(a, "-o")) o.outdir = val;
        else if (!strcmp(a, "--filmstrip")) o.filmstrip = val;
        else if (!strcmp(a, "--video")) o.video = val;
        else if (!strcmp(a, "--check")) o.check = val;
        else if (!strcmp(a, "--snapshot")) o.snapshot = val;
        else if (!strcmp(a, "--dof-sheet")) o.dof_sheet = val;
        else if (!strcmp(a, "--demo-trajectory")) demo = val;
        else if (!strcmp(a, "--backend")) o.backend = val;
        else if (!strcmp(a, "--size")) { bad = size_arg(val, &o.width, &o.height); size_given = 1; }
        else if (!strcmp(a, "--fps")) bad = number(a, val, 0.1, 1000, &o.fps);
        else if (!strcmp(a, "--every")) bad = number(a, val, 1, 1e6, &o.every_ms);
        else if (!strcmp(a, "--time")) bad = number(a, val, -1e9, 1e9, &o.time);
        else if (!strcmp(a, "--tolerance")) bad = number(a, val, 0, 1e8, &tol);
        else if (!strcmp(a, "--frames")) {
            double n;
            bad = number(a, val, 1, 1e9, &n);
            o.frames = (int)n;
        }
        else if (!strcmp(a, "--azimuth")) bad = number(a, val, -720, 720, &az);
        else if (!strcmp(a, "--elevation")) bad = number(a, val, -10, 89, &el);
        else {
            tnv_fail("unknown option '%s'", a);
            usage(stderr);
            return 2;
        }
        if (bad)
            return 2;
        i += takes;
    }
    o.tolerance = tol < 0 ? -1 : (int)tol;
    o.azimuth = isnan(az) ? az : az * PI / 180;
    o.elevation = el * PI / 180;
    if (demo)
        return tnv_demo_write(demo) ? 1 : (printf("wrote %s\n", demo), 0);
    if (o.dof_sheet) {
        if (!size_given)
            o.width = o.height = 240;
        return tnv_run_offscreen(&o);
    }
    if (!o.trajectory) {
        tnv_fail("no trajectory file given");
        usage(stderr);
        return 2;
    }
    if (o.filmstrip && !(o.every_ms > 0))
        return tnv_fail("--filmstrip needs --every MS"), 2;
    if (o.filmstrip && !size_given) {
        o.width = 320;
        o.height = 400;
    }
    if (o.backend && !o.check && !o.snapshot)
        return tnv_fail("--backend applies to --snapshot and --check"), 2;
    if (offscreen || o.outdir || o.filmstrip || o.video || o.check || o.snapshot)
        return tnv_run_offscreen(&o);
    return tnv_run_window(&o);
}
