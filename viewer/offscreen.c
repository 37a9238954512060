/* The offscreen modes: PNG frames, a filmstrip, a video through ffmpeg, a snapshot, a golden
 * image check and the DOF contact sheet. */
#include "viewer.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define PI 3.14159265358979323846

/* The offscreen back end asked for, or by default OSMesa where it was built in and works, else
 * EGL (Mesa 25.1 and later ship no OSMesa); glfw draws into a hidden window. */
static int open_context(tnv_context *c, const char *backend, int w, int h)
{
    const tnv_backend *b = NULL;
    memset(c, 0, sizeof *c);
    if (!backend) {
#ifdef TNV_HAVE_OSMESA
        if (tnv_backend_osmesa.create(c, w, h, "tentou-view") == 0)
            return 0;
        fprintf(stderr, "tentou-view: note: trying EGL instead of OSMesa\n");
        memset(c, 0, sizeof *c);
#endif
        return tnv_backend_egl.create(c, w, h, "tentou-view");
    }
    if (!strcmp(backend, "glfw"))
        b = &tnv_backend_glfw;
    else if (!strcmp(backend, "egl"))
        b = &tnv_backend_egl;
#ifdef TNV_HAVE_OSMESA
    else if (!strcmp(backend, "osmesa"))
        b = &tnv_backend_osmesa;
#endif
    if (!b)
        return tnv_fail("unknown back end '%s' (%segl or glfw)", backend,
#ifdef TNV_HAVE_OSMESA
                        "osmesa, "
#else
                        "this build has no OSMesa; "
#endif
        );
    return b->create(c, w, h, "tentou-view");
}

static int setup(const tnv_options *o, tnv_movie *mv, tnv_view *v, int w, int h)
{
    if (tnv_movie_load(mv, o->trajectory, o->model) || tnv_movie_floor(mv, o))
        return -1;
    tnv_view_init(v, w, h);
    v->forces = o->forces;
    if (o->filmstrip)
        v->text_scale = w >= 300 ? 2 : 1;
    /* the top band: four caption lines, or the colour key beside them (not in snapshots) */
    if (tnv_movie_camera(mv, (double)w / h, o->azimuth, o->elevation,
                         tnv_caption_reserve(v, o->check || o->snapshot ? 4 : TNV_LEGEND_ROWS),
                         &v->cam)) {
        tnv_movie_free(mv);
        return -1;
    }
    return 0;
}

static int dir_writable(const char *dir)
{
    struct stat st;
    if (stat(dir, &st) != 0) {
        if (mkdir(dir, 0777) != 0)
            return tnv_fail_at(dir, 0, "cannot create the output directory: %s", strerror(errno));
    } else if (!S_ISDIR(st.st_mode)) {
        return tnv_fail_at(dir, 0, "not a directory");
    }
    if (access(dir, W_OK) != 0)
        return tnv_fail_at(dir, 0, "not writable: %s", strerror(errno));
    return 0;
}

/* frame times at fps from the first recorded time to the last */
static int frame_count(const tnv_movie *mv, double fps)
{
    double span = mv->time[mv->nframe - 1] - mv->time[0];
    return (int)floor(span * fps + 1e-6) + 1;
}

static int run_frames(const tnv_options *o, tnv_movie *mv, tnv_view *v, tnv_image *img)
{
    int n = frame_count(mv, o->fps), k;
    char path[4096];
    if (dir_writable(o->outdir))
        return -1;
    for (k = 0; k < n; k++) {
        int f = tnv_movie_frame_at(mv, mv->time[0] + k / o->fps);
        tnv_caption_frame(mv, f, v);
        if (tnv_render(mv, f, v, o->peaks, img))
            return -1;
        snprintf(path, sizeof path, "%s/frame_%05d.png", o->outdir, k);
        if (tnv_png_write(path, img))
            return -1;
    }
    printf("wrote %d frames (%dx%d, %.4g fps) to %s\n", n, v->width, v->height, o->fps, o->outdir);
    return 0;
}

/* grows b's z range to the highest and lowest points of sc's geometries: a box's corners, a
 * round geometry's segment ends (the box's z, column 2 of rot) raised and lowered by its
 * radius */
static void geometry_heights(const tn_scene *sc, tn_bounds *b)
{
    int i, k;
    for (i = 0; i < sc->nbox; i++) {
        const tn_scene_box *g = &sc->box[i];
        double c[8][3], r = 0.5 * g->size[0], half = 0;
        if (g->type == TN_GEOM_BOX) {
            tn_scene_box_corners(g, c);
            for (k = 0; k < 8; k++)
                tn_bounds_add_point(b, c[k]);
            continue;
        }
        if (g->type == TN_GEOM_CAPSULE)
            half = 0.5 * (g->size[2] - g->size[0]) * fabs(g->rot[8]);
        memcpy(c[0], g->center, sizeof c[0]);
        memcpy(c[1], g->center, sizeof c[1]);
        c[0][2] += half + r;
        c[1][2] -= half + r;
        tn_bounds_add_point(b, c[0]);
        tn_bounds_add_point(b, c[1]);
    }
}

/* the body and floor as drawn, for the report line: the body's name, stature and mass, how
 * high its geometries stand in the first frame and how low they reach (m); the floor's height,
 * stiffness and damping, and the largest floor force the arrows show (N, summed over a link) */
static const char *drawn_body(tnv_movie *mv, char *out, size_t size)
{
    tn_scene *sc = malloc(sizeof *sc);
    const tn_options *fl = &mv->model.opt;
    tn_bounds b;
    int l, top = 0;
    tn_bounds_reset(&b);
    if (sc && tnv_movie_scene(mv, 0, sc) == 0)
        geometry_heights(sc, &b);
    free(sc);
    for (l = 1; l < mv->model.nlink; l++)
        if (mv->peak[l] > mv->peak[top])
            top = l;
    snprintf(out, size, "body %s of %.4g m, %.4g kg, %.4f m high at %.3f s, lowest at %.4f m; "
             "floor at %.4f m, %.6g N/m, %.6g N s/m; peak floor force %.1f N on %s",
             mv->model.name, mv->model.stature, mv->model.total_mass, b.hi[2] - b.lo[2],
             mv->time[0], b.lo[2], fl->floor_height, fl->floor_stiffness, fl->floor_damping,
             mv->peak_max, mv->model.link_name[top]);
    return out;
}

static int run_filmstrip(const tnv_options *o, tnv_movie *mv, tnv_view *v, tnv_image *tile)
{
    double t0 = mv->time[0], t1 = mv->time[mv->nframe - 1], step = o->every_ms / 1000.0;
    int n = (int)floor((t1 - t0) / step + 1e-6) + 1, k, y, rc;
    char body[TN_NAME_MAX * 2 + 256];
    tnv_image strip;
    if (n > TNV_MAX_SIZE / v->width)
        return tnv_fail("--every %g ms gives %d tiles: too wide an image; take a larger step",
                        o->every_ms, n);
    if (tnv_image_alloc(&strip, n * v->width, v->height))
        return -1;
    for (k = 0; k < n; k++) {
        int f = tnv_movie_frame_at(mv, t0 + k * step);
        v->ncaption = 0;
        tnv_view_caption(v, "t = %.2f s", mv->time[f]);
        if (k == 0) {
            /* the first tile names the scenario, as a figure caption would */
            tnv_caption_frame(mv, f, v);
            memmove(v->caption[0], v->caption[1], sizeof v->caption[0] * 3);
            snprintf(v->caption[3], TNV_CAPTION_LEN, "t = %.2f s", mv->time[f]);
        }
        v->legend = k == n - 1 ? (o->peaks ? 2 : 1) : 0; /* the key, once, in the last pose */
        if (tnv_render(mv, f, v, o->peaks, tile)) {
            tnv_image_free(&strip);
            return -1;
        }
        for (y = 0; y < v->height; y++)
            memcpy(strip.rgb + ((size_t)y * strip.width + (size_t)k * v->width) * 3,
                   tile->rgb + (size_t)y * v->width * 3, (size_t)v->width * 3);
        if (k > 0) /* a thin separator between poses */
            for (y = 0; y < v->height; y++)
                memset(strip.rgb + ((size_t)y * strip.width + (size_t)k * v->width) * 3, 255, 3);
    }
    memcpy(strip.renderer, tile->renderer, sizeof strip.renderer);
    memcpy(strip.version, tile->version, sizeof strip.version);
    rc = tnv_png_write(o->filmstrip, &strip);
    if (!rc)
        printf("wrote %s: %d poses every %g ms (%dx%d); %s\n", o->filmstrip, n, o->every_ms,
               strip.width, strip.height, drawn_body(mv, body, sizeof body));
    tnv_image_free(&strip);
    return rc;
}

/* ffmpeg on PATH, or 0 */
static int have_program(const char *name)
{
    const char *path = getenv("PATH");
    char buf[4096];
    while (path && *path) {
        const char *e = strchr(path, ':');
        size_t n = e ? (size_t)(e - path) : strlen(path);
        snprintf(buf, sizeof buf, "%.*s/%s", (int)n, path, name);
        if (n > 0 && access(buf, X_OK) == 0)
            return 1;
        path += n + (e ? 1 : 0);
    }
    return 0;
}

/* s quoted for /bin/sh: inside single quotes, each ' becomes '\'' */
static int shell_quote(const char *s, char *out, size_t n)
{
    size_t k = 0;
    if (n < 3)
        return -1;
    out[k++] = '\'';
    for (; *s; s++) {
        if (k + 5 >= n)
            return -1;
        if (*s == '\'') {
            memcpy(out + k, "'\\''", 4);
            k += 4;
        } else {
            out[k++] = *s;
        }
    }
    out[k++] = '\'';
    out[k] = 0;
    return 0;
}

static int run_video(const tnv_options *o, tnv_movie *mv, tnv_view *v, tnv_image *img)
{
    const char *ext = strrchr(o->video, '.');
    char qtmp[8300], cmd[9000], body[TN_NAME_MAX * 2 + 256];
    int gif, n = frame_count(mv, o->fps), k, ok = 1;
    tn_atomic_file out;
    tn_error err;
    FILE *p;
    if (!ext || (strcmp(ext, ".mp4") && strcmp(ext, ".gif")))
        return tnv_fail_at(o->video, 0, "--video writes .mp4 or .gif files");
    gif = !strcmp(ext, ".gif");
    if (!have_program("ffmpeg"))
        return tnv_fail("--video needs ffmpeg, which is not installed (on Debian: apt-get "
                        "install ffmpeg); '--offscreen -o DIR' writes the PNG frames instead");
    /* ffmpeg writes the atomic output's temporary (the container named, since the temporary's
     * name has no extension to go by); the commit renames it over the target */
    tn_error_clear(&err);
    if (tn_atomic_open(&out, o->video, &err) != TN_OK)
        return tnv_fail_error(&err);
    if (shell_quote(out.temp, qtmp, sizeof qtmp)) {
        tn_atomic_abort(&out);
        return tnv_fail_at(o->video, 0, "path too long");
    }
    snprintf(cmd, sizeof cmd,
             "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s %dx%d -r %.6g -i - "
             "%s -f %s %s",
             v->width, v->height, o->fps,
             gif ? "-vf 'split[a][b];[a]palettegen[p];[b][p]paletteuse'"
                 : "-pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2'",
             gif ? "gif" : "mp4", qtmp);
    p = popen(cmd, "w");
    if (!p) {
        tn_atomic_abort(&out);
        return tnv_fail("cannot start ffmpeg: %s", strerror(errno));
    }
    for (k = 0; k < n && ok; k++) {
        int f = tnv_movie_frame_at(mv, mv->time[0] + k / o->fps);
        tnv_caption_frame(mv, f, v);
        if (tnv_render(mv, f, v, o->peaks, img) ||
            fwrite(img->rgb, 3, (size_t)v->width * v->height, p) != (size_t)v->width * v->height)
            ok = 0;
    }
    if (pclose(p) != 0 || !ok) {
        tn_atomic_abort(&out);
        return tnv_fail_at(o->video, 0, "ffmpeg failed to write the video");
    }
    if (tn_atomic_commit(&out, &err) != TN_OK)
        return tnv_fail_error(&err);
    printf("wrote %s: %d frames at %.4g fps; %s\n", o->video, n, o->fps,
           drawn_body(mv, body, sizeof body));
    return 0;
}

/* path with its ".png" replaced by suffix */
static void sibling(const char *path, const char *suffix, char *out, size_t n)
{
    size_t len = strlen(path);
    if (len > 4 && !strcmp(path + len - 4, ".png"))
        len -= 4;
    snprintf(out, n, "%.*s%s", (int)len, path, suffix);
}

static int run_check(const tnv_options *o, tnv_image *actual)
{
    tnv_image golden, diff;
    char apath[4096], dpath[4096];
    long ndiff = 0, npix, allowed;
    int same_gl, slack, i, rc = 0;
    if (tnv_png_read(o->check, &golden))
        return -1;
    if (golden.width != actual->width || golden.height != actual->height) {
        tnv_fail_at(o->check, 0, "the golden is %dx%d, the rendering %dx%d: give --size %dx%d",
                    golden.width, golden.height, actual->width, actual->height, golden.width,
                    golden.height);
        tnv_image_free(&golden);
        return -1;
    }
    npix = (long)golden.width * golden.height;
    same_gl = !strcmp(golden.renderer, actual->renderer) && !strcmp(golden.version, actual->version);
    /* The same rasterizer gives the same pixels. Another one (Mesa's softpipe against
     * llvmpipe) rounds shaded colours one step apart almost everywhere and moves a few edge
     * pixels: there a pixel differs when a channel is off by more than one step, and 1% of
     * them (or --tolerance) may. */
    slack = same_gl ? 0 : 1;
    allowed = same_gl ? 0 : o->tolerance >= 0 ? o->tolerance : npix / 100;
    if (tnv_image_alloc(&diff, golden.width, golden.height)) {
        tnv_image_free(&golden);
        return -1;
    }
    for (i = 0; i < npix; i++) {
        const unsigned char *g = golden.rgb + 3 * i, *a = actual->rgb + 3 * i;
        unsigned char *d = diff.rgb + 3 * i;
        if (abs(g[0] - a[0]) > slack || abs(g[1] - a[1]) > slack || abs(g[2] - a[2]) > slack) {
            ndiff++;
            d[0] = 255;
            d[1] = 0;
            d[2] = 255;
        } else {
            /* matching pixels as a faded grey, so the differences stand out in context */
            unsigned char y = (unsigned char)((a[0] * 77 + a[1] * 150 + a[2] * 29) >> 8);
            d[0] = d[1] = d[2] = (unsigned char)(128 + y / 2);
        }
    }
    if (ndiff > allowed) {
        sibling(o->check, ".actual.png", apath, sizeof apath);
        sibling(o->check, ".diff.png", dpath, sizeof dpath);
        fprintf(stderr,
                "tentou-view: %s: error: %ld of %ld pixels differ (%ld allowed%s)\n"
                "  golden drawn by: %s / %s\n  this run:        %s / %s\n"
                "  wrote %s and %s\n",
                o->check, ndiff, npix, allowed, same_gl ? ", same renderer: exact" : "",
                golden.renderer[0] ? golden.renderer : "(unrecorded)",
                golden.version[0] ? golden.version : "(unrecorded)", actual->renderer,
                actual->version, apath, dpath);
        if (tnv_png_write(apath, actual) || tnv_png_write(dpath, &diff))
            fprintf(stderr, "tentou-view: note: could not write the actual and diff images\n");
        rc = 1;
    } else {
        printf("%s: match (%ld of %ld pixels differ, %ld allowed; %s)\n", o->check, ndiff, npix,
               allowed, same_gl ? "same renderer" : "other renderer");
    }
    tnv_image_free(&golden);
    tnv_image_free(&diff);
    return rc;
}

/* ---- the DOF sheet: every DOF at +20 degrees, one captioned tile each ---- */

/* the root height that puts the lowest box corner of the start pose on the floor */
static int stand_height(const tn_model *m, double *z)
{
    tn_state *s = tn_state_new(m);
    double lo = HUGE_VAL;
    int l, k, a;
    if (!s)
        return tnv_fail("out of memory");
    for (l = 0; l < m->nlink; l++) {
        double bc[3], bs[3];
        tn_model_link_bounds(m, l, bc, bs);
        for (k = 0; k < 8 && bs[0] > 0; k++) {
            double c[3], w[3];
            for (a = 0; a < 3; a++)
                c[a] = bc[a] + ((k >> a) & 1 ? 0.5 : -0.5) * bs[a];
            tn_point_world(m, s, l, c, w);
            if (w[2] < lo)
                lo = w[2];
        }
    }
    tn_state_free(s);
    *z = lo < HUGE_VAL ? m->opt.floor_height - lo : 0;
    return 0;
}
static int run_dof_sheet(const tnv_options *o)
{
    tn_model m;
    tnv_movie mv;
    tnv_view v;
    tnv_context ctx;
    tnv_image tile, sheet, ref;
    tn_scene *sc = malloc(sizeof *sc);
    double *q = NULL, t = 0;
    int w = o->width, h = o->height, cols, rows, j, y, b, rc = -1;
    tn_camera cam[2];
    const char *body = o->model ? o->model : TNV_DEMO_MODEL;
    memset(&sheet, 0, sizeof sheet);
    memset(&tile, 0, sizeof tile);
    memset(&ref, 0, sizeof ref);
    if (!sc)
        return tnv_fail("out of memory");
    if (tnv_model_load(&m, body, o->ranges, NULL)) {
        free(sc);
        return -1;
    }
    cols = (int)ceil(sqrt((double)m.ndof * 1.3));
    rows = (m.ndof + cols - 1) / cols;
    if (cols * w > TNV_MAX_SIZE || rows * h > TNV_MAX_SIZE) {
        free(sc);
        return tnv_fail("a %dx%d sheet of %dx%d tiles is too large", cols, rows, w, h);
    }
    /* frame 0: the start pose, frame 1 + j: DOF j at +20 degrees */
    q = malloc(sizeof(double) * (size_t)m.nq * (size_t)(m.ndof + 1));
    if (!q) {
        free(sc);
        return tnv_fail("out of memory");
    }
    if (stand_height(&m, &t))
        goto out_q;
    for (j = 0; j <= m.ndof; j++) {
        int k;
        /* from the zero pose, where every frame is parallel: the sign shows plainly */
        tn_model_start_q(&m, q + (size_t)j * m.nq);
        for (k = 0; k < m.ndof; k++)
            q[(size_t)j * m.nq + 7 * m.floating + k] = 0;
        if (m.floating)
            q[(size_t)j * m.nq + 2] = t; /* the soles of the start pose on the floor */
        if (j > 0)
            q[(size_t)j * m.nq + 7 * m.floating + (j - 1)] += 20.0 * PI / 180.0;
    }
    {
        double *times = calloc((size_t)m.ndof + 1, sizeof(double));
        if (!times || tnv_movie_from_poses(&mv, &m, times, q, m.ndof + 1)) {
            free(times);
            goto out_q;
        }
        free(times);
    }
    if (open_context(&ctx, NULL, w, h))
        goto out_movie;
    if (tnv_image_alloc(&tile, w, h) || tnv_image_alloc(&sheet, cols * w, rows * h))
        goto out;
    memset(sheet.rgb, 255, (size_t)sheet.width * sheet.height * 3);
    tnv_view_init(&v, w, h);
    v.forces = 0;
    v.text_scale = w >= 400 ? 2 : 1;
    /* front-right and front-left views: sagittal and frontal motions both show */
    if (tnv_movie_camera(&mv, (double)w / h, -0.9, 0.25, tnv_caption_reserve(&v, 3), &v.cam))
        goto out;
    /* the zero pose from both views (a DOF hidden behind the body on one side shows on the
     * other), to prove each DOF moves something visible and to pick each tile's view */
    cam[0] = v.cam;
    if (tnv_movie_camera(&mv, (double)w / h, 0.9, 0.25, tnv_caption_reserve(&v, 3), &cam[1]) ||
        tnv_movie_scene(&mv, 0, sc) || tnv_image_alloc(&ref, w, h * 2))
        goto out;
    v.ncaption = 0;
    for (b = 0; b < 2; b++) {
        v.cam = cam[b];
        tnv_draw(sc, &v);
        tnv_read_rgb(w, h, ref.rgb + (size_t)b * w * h * 3);
    }
    v.cam = cam[0];
    for (j = 0; j < m.ndof; j++) {
        int l = m.dof_link[j], col = j % cols, row = j / cols;
        long moved = -1, p;
        int best = 0;
        if (tnv_movie_scene(&mv, j + 1, sc))
            goto out;
        /* drawn plain first: only the motion may differ from the zero pose. The tile takes the
         * view where it changes most, so a left arm is seen from the left, not behind the
         * trunk */
        v.ncaption = 0;
        for (b = 0; b < 2; b++) {
            long n = 0;
            v.cam = cam[b];
            tnv_draw(sc, &v);
            tnv_read_rgb(w, h, tile.rgb);
            for (p = 0; p < (long)w * h * 3; p++)
                n += tile.rgb[p] != ref.rgb[(size_t)b * w * h * 3 + (size_t)p];
            if (n > moved) {
                moved = n;
                best = b;
            }
        }
        v.cam = cam[best];
        if (moved < 6 + (long)w * h / 2000) {
            tnv_fail("DOF '%s' at +20 deg changes %ld pixel values: it moves nothing visible",
                     m.dof_name[j], moved);
            goto out;
        }
        /* then the moved link in yellow, so the eye finds it, and the caption */
        for (b = 0; b < sc->nbox; b++)
            if (sc->box[b].link == l) {
                sc->box[b].color[0] = 1.0f;
                sc->box[b].color[1] = 0.85f;
                sc->box[b].color[2] = 0.1f;
            }
        tnv_view_caption(&v, "%s +20 deg", m.dof_name[j]);
        tnv_view_caption(&v, "%s", m.dof_motion[j][0] ? m.dof_motion[j] : "(no motion name)");
        if (m.dof_axis[j] == TN_AXIS_TILTED)
            tnv_view_caption(&v, "axis (%.3f %.3f %.3f)", m.dof_dir[j][0], m.dof_dir[j][1],
                             m.dof_dir[j][2]);
        else
            tnv_view_caption(&v, "axis %c sign %+d", "XYZ"[m.dof_axis[j]], (int)m.dof_sign[j]);
        tnv_draw(sc, &v);
        tnv_read_rgb(w, h, tile.rgb);
        for (y = 0; y < h; y++)
            memcpy(sheet.rgb + (((size_t)row * h + y) * sheet.width + (size_t)col * w) * 3,
                   tile.rgb + (size_t)y * w * 3, (size_t)w * 3);
    }
    tnv_gl_identity(sheet.renderer, sizeof sheet.renderer, sheet.version, sizeof sheet.version);
    if (tnv_png_write(o->dof_sheet, &sheet))
        goto out;
    printf("wrote %s: %d DOFs of body '%s' at +20 deg, %dx%d tiles\n", o->dof_sheet, m.ndof,
           m.name, cols, rows);
    rc = 0;
out:
    tnv_image_free(&tile);
    tnv_image_free(&sheet);
    tnv_image_free(&ref);
    ctx.ops->destroy(&ctx);
out_movie:
    tnv_movie_free(&mv);
out_q:
    free(q);
    free(sc);
    return rc;
}

int tnv_run_offscreen(const tnv_options *o)
{
    tnv_movie mv;
    tnv_view v;
    tnv_context ctx;
    tnv_image img;
    int w = o->width, h = o->height, rc = -1, f;
    if (o->dof_sheet)
        return run_dof_sheet(o) ? 1 : 0;
    if (!o->trajectory)
        return tnv_fail("no trajectory file given"), 2;
    if (o->check || o->snapshot) {
        tnv_image probe;
        /* with --check, the golden's size is the size */
        if (o->check && tnv_png_read(o->check, &probe) == 0) {
            w = probe.width;
            h = probe.height;
            tnv_image_free(&probe);
        } else if (o->check) {
            return 1;
        }
    }
    if (setup(o, &mv, &v, w, h))
        return 1;
    if (open_context(&ctx, o->backend, w, h)) {
        tnv_movie_free(&mv);
        return 1;
    }
    /* a window manager may have resized the window: the check needs the exact size */
    if (ctx.width != w || ctx.height != h) {
        tnv_fail("the %s context is %dx%d, not the %dx%d asked for", ctx.ops->name, ctx.width,
                 ctx.height, w, h);
        goto out_ctx;
    }
    if (tnv_image_alloc(&img, w, h))
        goto out_ctx;
    /* frames and videos carry the key to the colours; snapshots (the goldens) only the scene */
    v.legend = o->check || o->snapshot ? 0 : o->peaks ? 2 : 1;
    if (o->check || o->snapshot) {
        f = tnv_movie_frame_at(&mv, o->time);
        tnv_caption_frame(&mv, f, &v);
        if (tnv_render(&mv, f, &v, o->peaks, &img) == 0) {
            if (o->snapshot) {
                rc = tnv_png_write(o->snapshot, &img);
                if (!rc)
                    printf("wrote %s (t = %.3f s, floor force %.1f N, %s)\n", o->snapshot,
                           mv.time[f], tnv_contacts_total(&mv, f), img.renderer);
            } else {
                rc = run_check(o, &img);
            }
        }
        ctx.ops->present(&ctx);
    } else if (o->filmstrip) {
        rc = run_filmstrip(o, &mv, &v, &img);
    } else if (o->video) {
        rc = run_video(o, &mv, &v, &img);
    } else if (o->outdir) {
        rc = run_frames(o, &mv, &v, &img);
    } else {
        rc = tnv_fail("--offscreen needs -o DIR, --filmstrip, --video, --snapshot or --check");
    }
    tnv_image_free(&img);
out_ctx:
    ctx.ops->destroy(&ctx);
    tnv_movie_free(&mv);
    return rc == 0 ? 0 : 1;
}
