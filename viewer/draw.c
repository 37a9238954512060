/* Draws a tn_scene with fixed-function OpenGL 1.x: a checkered floor, lit boxes with dark
 * edges, smooth-shaded spheres and capsules (round.c), a planar shadow (stencilled so overlaps
 * darken once), the centre of mass, contact-force arrows and a caption in the built-in font.
 * Geometry is transformed on the CPU, so the only matrices GL sees are the camera's. */
#include "viewer.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include <GL/gl.h>

#define TILE 0.5 /* floor checker edge (m) */

/* the colours of the centre of mass and of the floor-force arrows (the legend names them) */
static const float com_rgb[3] = {0.10f, 0.55f, 0.25f};
static const float arrow_rgb[3] = {0.95f, 0.55f, 0.05f};

/* light direction toward the light, world axes (not normalized) */
static const double light_dir[3] = {0.35, 0.45, 1.0};

void tnv_view_init(tnv_view *v, int w, int h)
{
    memset(v, 0, sizeof *v);
    v->width = w;
    v->height = h;
    v->forces = 1;
    v->force_scale = 1.0 / 1000.0;
    v->shadow = 1;
    v->text_scale = w >= 1000 ? 3 : w >= 480 ? 2 : 1;
    v->timeline = -1;
    v->cam.distance = 4;
    v->cam.fovy = 0.7;
}

void tnv_view_caption(tnv_view *v, const char *fmt, ...)
{
    va_list ap;
    if (v->ncaption >= TNV_MAX_CAPTION)
        return;
    va_start(ap, fmt);
    vsnprintf(v->caption[v->ncaption], TNV_CAPTION_LEN, fmt, ap);
    va_end(ap);
    v->ncaption++;
}

double tnv_caption_reserve(const tnv_view *v, int n)
{
    int s = v->text_scale;
    return (double)(n * (TNV_GLYPH_HEIGHT + 3) * s + 4 * s) / v->height;
}

/* column-major matrices for glLoadMatrixd */
static void perspective(double fovy, double aspect, double znear, double zfar, double M[16])
{
    double f = 1.0 / tan(0.5 * fovy);
    memset(M, 0, 16 * sizeof(double));
    M[0] = f / aspect;
    M[5] = f;
    M[10] = (zfar + znear) / (znear - zfar);
    M[11] = -1;
    M[14] = 2 * zfar * znear / (znear - zfar);
}

static void look_at(const double eye[3], const double at[3], double M[16])
{
    double f[3], s[3], u[3], n;
    int a;
    for (a = 0; a < 3; a++)
        f[a] = at[a] - eye[a];
    n = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (a = 0; a < 3; a++)
        f[a] /= n;
    /* s = f x z_up, u = s x f */
    s[0] = f[1];
    s[1] = -f[0];
    s[2] = 0;
    n = sqrt(s[0] * s[0] + s[1] * s[1]);
    if (n < 1e-9) {
        s[0] = 1;
        s[1] = 0;
        n = 1;
    }
    s[0] /= n;
    s[1] /= n;
    u[0] = s[1] * f[2] - s[2] * f[1];
    u[1] = s[2] * f[0] - s[0] * f[2];
    u[2] = s[0] * f[1] - s[1] * f[0];
    M[0] = s[0]; M[4] = s[1]; M[8] = s[2];
    M[1] = u[0]; M[5] = u[1]; M[9] = u[2];
    M[2] = -f[0]; M[6] = -f[1]; M[10] = -f[2];
    M[3] = M[7] = M[11] = 0;
    M[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
    M[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
    M[14] = f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2];
    M[15] = 1;
}

/* the six faces of a box as corner indices (bits x y z), counter-clockwise from outside,
 * with the axis and sign of their outward normal */
static const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
static const int face_axis[6] = {0, 0, 1, 1, 2, 2};
static const double face_sign[6] = {-1, 1, -1, 1, -1, 1};
static const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                 {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

static void box_faces(const tn_scene_box *b, double c[8][3])
{
    int f, k;
    glColor3f(b->color[0], b->color[1], b->color[2]);
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        int a = face_axis[f];
        /* the face normal is the box axis a (column a of the rotation) */
        glNormal3d(face_sign[f] * b->rot[a], face_sign[f] * b->rot[3 + a],
                   face_sign[f] * b->rot[6 + a]);
        for (k = 0; k < 4; k++)
            glVertex3dv(c[faces[f][k]]);
    }
    glEnd();
}

/* a sphere or capsule as lit quads between neighbouring rings, smooth-shaded by the normals */
static void round_faces(const tn_scene_box *b)
{
    double p[TNV_ROUND_RINGS][TNV_ROUND_SLICES + 1][3];
    double n[TNV_ROUND_RINGS][TNV_ROUND_SLICES + 1][3];
    int i, j;
    if (tnv_round_grid(b, p, n))
        return;
    glColor3f(b->color[0], b->color[1], b->color[2]);
    for (i = 0; i + 1 < TNV_ROUND_RINGS; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= TNV_ROUND_SLICES; j++) {
            glNormal3dv(n[i + 1][j]);
            glVertex3dv(p[i + 1][j]);
            glNormal3dv(n[i][j]);
            glVertex3dv(p[i][j]);
        }
        glEnd();
    }
}

static void box_edges(double c[8][3])
{
    int e;
    glBegin(GL_LINES);
    for (e = 0; e < 12; e++) {
        glVertex3dv(c[edges[e][0]]);
        glVertex3dv(c[edges[e][1]]);
    }
    glEnd();
}

static void draw_floor(const tn_scene *sc)
{
    double h = sc->floor_height, e = sc->floor_extent;
    /* tiles snap to a world grid so the checker does not slide when the floor re-centres */
    double x0 = floor((sc->floor_center[0] - e) / TILE) * TILE;
    double y0 = floor((sc->floor_center[1] - e) / TILE) * TILE;
    int n = (int)ceil(2 * e / TILE) + 1, i, j;
    glNormal3d(0, 0, 1);
    glBegin(GL_QUADS);
    for (i = 0; i < n; i++) {
        for (j = 0; j < n; j++) {
            double x = x0 + i * TILE, y = y0 + j * TILE;
            long parity = lround(floor(x / TILE + 0.5) + floor(y / TILE + 0.5));
            if (parity & 1)
                glColor3f(0.78f, 0.79f, 0.80f);
            else
                glColor3f(0.62f, 0.64f, 0.66f);
            glVertex3d(x, y, h);
            glVertex3d(x + TILE, y, h);
            glVertex3d(x + TILE, y + TILE, h);
            glVertex3d(x, y + TILE, h);
        }
    }
    glEnd();
}

/* p projected along the light onto the floor, lifted a hair to stay above the tiles */
static void shadow_point(const double p[3], double h, double out[3])
{
    double t = (p[2] - h) / light_dir[2];
    if (t < 0)
        t = 0; /* a corner under the floor casts where it is */
    out[0] = p[0] - t * light_dir[0];
    out[1] = p[1] - t * light_dir[1];
    out[2] = h + 0.002;
}

/* a round geometry's surface cast onto the floor: every quad of its grid (the stencil lets
 * each floor pixel darken once however many cover it) */
static void round_shadow(const tn_scene_box *b, double h)
{
    double p[TNV_ROUND_RINGS][TNV_ROUND_SLICES + 1][3];
    double n[TNV_ROUND_RINGS][TNV_ROUND_SLICES + 1][3];
    int i, j;
    if (tnv_round_grid(b, p, n))
        return;
    for (i = 0; i < TNV_ROUND_RINGS; i++)
        for (j = 0; j <= TNV_ROUND_SLICES; j++)
            shadow_point(p[i][j], h, p[i][j]);
    for (i = 0; i + 1 < TNV_ROUND_RINGS; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= TNV_ROUND_SLICES; j++) {
            glVertex3dv(p[i + 1][j]);
            glVertex3dv(p[i][j]);
        }
        glEnd();
    }
}

static void draw_shadow(const tn_scene *sc)
{
    int i, f, k;
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO); /* each floor pixel darkens at most once */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glColor4f(0.05f, 0.06f, 0.08f, 0.45f);
    glBegin(GL_QUADS);
    for (i = 0; i < sc->nbox; i++) {
        double c[8][3], s[8][3];
        if (sc->box[i].type != TN_GEOM_BOX)
            continue;
        tn_scene_box_corners(&sc->box[i], c);
        for (k = 0; k < 8; k++)
            shadow_point(c[k], sc->floor_height, s[k]);
        for (f = 0; f < 6; f++)
            for (k = 0; k < 4; k++)
                glVertex3dv(s[faces[f][k]]);
    }
    glEnd();
    for (i = 0; i < sc->nbox; i++)
        if (sc->box[i].type != TN_GEOM_BOX)
            round_shadow(&sc->box[i], sc->floor_height);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
}

static void draw_com(const tn_scene *sc)
{
    const double *c = sc->com, r = 0.035;
    double h = sc->floor_height + 0.003;
    glColor3fv(com_rgb);
    glBegin(GL_LINES); /* a plumb line and a cross on the floor under the centre of mass */
    glVertex3d(c[0], c[1], c[2]);
    glVertex3d(c[0], c[1], h);
    glVertex3d(c[0] - 2 * r, c[1], h);
    glVertex3d(c[0] + 2 * r, c[1], h);
    glVertex3d(c[0], c[1] - 2 * r, h);
    glVertex3d(c[0], c[1] + 2 * r, h);
    glEnd();
    glBegin(GL_TRIANGLES); /* an octahedron at the centre of mass */
    {
        static const int sx[8] = {1, -1, -1, 1, 1, -1, -1, 1};
        static const int sy[8] = {1, 1, -1, -1, 1, 1, -1, -1};
        static const int sz[8] = {1, 1, 1, 1, -1, -1, -1, -1};
        int k;
        for (k = 0; k < 8; k++) {
            glVertex3d(c[0] + sx[k] * r, c[1], c[2]);
            glVertex3d(c[0], c[1] + sy[k] * r, c[2]);
            glVertex3d(c[0], c[1], c[2] + sz[k] * r);
        }
    }
    glEnd();
}

static void draw_arrows(const tn_scene *sc, double scale)
{
    int i;
    glColor3fv(arrow_rgb);
    glLineWidth(2.0f);
    for (i = 0; i < sc->ncontact; i++) {
        const tn_scene_contact *c = &sc->contact[i];
        double tip[3], d[3], len, side[3], head;
        int a;
        for (a = 0; a < 3; a++)
            d[a] = c->force[a] * scale;
        len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (len < 1e-4)
            continue;
        for (a = 0; a < 3; a++)
            tip[a] = c->point[a] + d[a];
        glBegin(GL_LINES);
        glVertex3dv(c->point);
        glVertex3dv(tip);
        glEnd();
        /* a flat arrow head, turned about the vertical so it faces sideways */
        head = len < 0.1 ? 0.3 * len : 0.03;
        side[0] = -d[1] / len;
        side[1] = d[0] / len;
        side[2] = 0;
        if (fabs(side[0]) + fabs(side[1]) < 1e-6) {
            side[0] = 1;
            side[1] = 0;
        }
        glBegin(GL_TRIANGLES);
        glVertex3dv(tip);
        glVertex3d(tip[0] - d[0] / len * 2 * head + side[0] * head,
                   tip[1] - d[1] / len * 2 * head + side[1] * head, tip[2] - d[2] / len * 2 * head);
        glVertex3d(tip[0] - d[0] / len * 2 * head - side[0] * head,
                   tip[1] - d[1] / len * 2 * head - side[1] * head, tip[2] - d[2] / len * 2 * head);
        glEnd();
    }
    glLineWidth(1.0f);
}

/* a dark translucent panel behind text, for legibility on any background */
static void panel(int x0, int y0, int x1, int y1)
{
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.0f, 0.0f, 0.0f, 0.45f);
    glBegin(GL_QUADS);
    glVertex2i(x0, y0);
    glVertex2i(x1, y0);
    glVertex2i(x1, y1);
    glVertex2i(x0, y1);
    glEnd();
    glDisable(GL_BLEND);
}

/* The colours the library gives links: each side's, and the peak-force ramp's (from the library
 * itself, so that the legend cannot drift from the drawing). */
static void link_colors(float left[3], float right[3], float mid[3], float ramp[3][3])
{
    static tn_model m;
    static tn_scene sc;
    static const double value[3] = {0, 0.5, 1};
    int i;
    snprintf(m.link_name[0], TN_NAME_MAX, "l_");
    snprintf(m.link_name[1], TN_NAME_MAX, "r_");
    snprintf(m.link_name[2], TN_NAME_MAX, "m");
    tn_scene_link_color(&m, 0, left);
    tn_scene_link_color(&m, 1, right);
    tn_scene_link_color(&m, 2, mid);
    sc.nbox = 3;
    for (i = 0; i < 3; i++)
        sc.box[i].link = i;
    tn_scene_color_by_value(&sc, value, 1);
    for (i = 0; i < 3; i++)
        memcpy(ramp[i], sc.box[i].color, sizeof ramp[i]);
}

/* One legend row: a swatch (or an arrow, or a ramp of three) and its words. */
static void legend_row(const float *rgb, int n, int arrow, const char *text, int x, int y, int s)
{
    int sw = (TNV_GLYPH_HEIGHT + 1) * s, k;
    for (k = 0; k < n; k++) {
        glColor3fv(rgb + 3 * k);
        if (arrow) {
            glLineWidth(2.0f);
            glBegin(GL_LINES);
            glVertex2i(x, y + sw / 2);
            glVertex2i(x + sw * 2 - 3 * s, y + sw / 2);
            glEnd();
            glLineWidth(1.0f);
            glBegin(GL_TRIANGLES);
            glVertex2i(x + sw * 2, y + sw / 2);
            glVertex2i(x + sw * 2 - 4 * s, y + sw / 2 + 3 * s);
            glVertex2i(x + sw * 2 - 4 * s, y + sw / 2 - 3 * s);
            glEnd();
        } else {
            glRecti(x + k * sw * 2 / n, y, x + (k + 1) * sw * 2 / n, y + sw);
        }
    }
    glColor3f(1, 1, 1);
    tnv_draw_text(text, x + sw * 2 + 3 * s, y + s, s);
}

/* The key to the colours and arrows, top right: in the band the cameras keep clear of the
 * body. At most TNV_LEGEND_ROWS rows. */
static void draw_legend(const tnv_view *v)
{
    float left[3], right[3], mid[3], ramp[3][3];
    const char *rows[5];
    const float *rgb[5];
    int n = 0, counts[5], arrow[5], s = v->text_scale, lh = (TNV_GLYPH_HEIGHT + 3) * s;
    int pad = 2 * s, base, w = 0, i, x;
    link_colors(left, right, mid, ramp);
#define ROW(c, k, a, t) (rgb[n] = (c), counts[n] = (k), arrow[n] = (a), rows[n++] = (t))
    if (v->legend == 2) {
        ROW(ramp[0], 3, 0, "peak floor force: none .. highest");
    } else {
        ROW(left, 1, 0, "left side");
        ROW(right, 1, 0, "right side");
        ROW(mid, 1, 0, "trunk, head");
    }
    if (v->forces)
        ROW(arrow_rgb, 1, 1, "floor force (1 mm per N)");
    ROW(com_rgb, 1, 0, "centre of mass");
#undef ROW
    for (i = 0; i < n; i++)
        if (tnv_text_width(rows[i], s) > w)
            w = tnv_text_width(rows[i], s);
    w += 2 * (TNV_GLYPH_HEIGHT + 1) * s + 3 * s;
    x = v->width - w - pad;
    base = v->height - n * lh - 2 * pad;
    panel(x - pad, base, v->width, v->height);
    for (i = 0; i < n; i++)
        legend_row(rgb[i], counts[i], arrow[i], rows[i], x, base + pad + (n - 1 - i) * lh, s);
}

static void draw_overlay(const tnv_view *v)
{
    int s = v->text_scale, lh = (TNV_GLYPH_HEIGHT + 3) * s, pad = 2 * s, i, w;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, v->width, 0, v->height, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    if (v->ncaption > 0) {
        w = 0;
        for (i = 0; i < v->ncaption; i++)
            if (tnv_text_width(v->caption[i], s) > w)
                w = tnv_text_width(v->caption[i], s);
        panel(0, v->height - v->ncaption * lh - 2 * pad, w + 2 * pad, v->height);
        glColor3f(1, 1, 1);
        for (i = 0; i < v->ncaption; i++)
            tnv_draw_text(v->caption[i], pad, v->height - pad - (i + 1) * lh + 2 * s, s);
    }
    if (v->nhelp > 0 && v->help) {
        /* top right, beside the caption: the band the camera keeps clear of the body */
        int x;
        w = 0;
        for (i = 0; i < v->nhelp; i++)
            if (tnv_text_width(v->help[i], s) > w)
                w = tnv_text_width(v->help[i], s);
        x = v->width - w - 2 * pad;
        panel(x, v->height - v->nhelp * lh - 2 * pad, v->width, v->height);
        glColor3f(1.0f, 0.95f, 0.7f);
        for (i = 0; i < v->nhelp; i++)
            tnv_draw_text(v->help[i], x + pad, v->height - pad - (i + 1) * lh + 2 * s, s);
    }
    if (v->legend)
        draw_legend(v);
    if (v->timeline >= 0) {
        /* a scrub bar along the bottom edge */
        int h = 6 * s, x1 = v->width - pad, xp;
        double t = v->timeline > 1 ? 1 : v->timeline;
        panel(0, 0, v->width, h + 2 * pad);
        xp = pad + (int)lround(t * (x1 - pad));
        glColor3f(0.35f, 0.35f, 0.38f);
        glRecti(pad, pad, x1, pad + h);
        glColor3f(0.95f, 0.55f, 0.05f);
        glRecti(pad, pad, xp, pad + h);
    }
    glEnable(GL_DEPTH_TEST);
}

void tnv_draw(const tn_scene *sc, const tnv_view *v)
{
    double P[16], V[16], eye[3], aspect = (double)v->width / (double)v->height, zfar, znear;
    float ldir[4], amb[4] = {0.38f, 0.38f, 0.40f, 1}, dif[4] = {0.72f, 0.72f, 0.70f, 1};
    float black[4] = {0, 0, 0, 1};
    double n = sqrt(light_dir[0] * light_dir[0] + light_dir[1] * light_dir[1] +
                    light_dir[2] * light_dir[2]);
    int i;

    glViewport(0, 0, v->width, v->height);
    glClearColor(0.86f, 0.90f, 0.95f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glDisable(GL_DITHER); /* dithering is the one place rasterizers may differ by design */
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);

    /* camera: near and far planes bracket the scene around the target */
    tn_camera_eye(&v->cam, eye);
    znear = v->cam.distance * 0.05;
    zfar = v->cam.distance + 4 * sc->floor_extent + 10;
    perspective(v->cam.fovy, aspect, znear, zfar, P);
    look_at(eye, v->cam.target, V);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(P);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(V);

    /* lighting: one directional light fixed in the world (set after the view matrix) */
    for (i = 0; i < 3; i++)
        ldir[i] = (float)(light_dir[i] / n);
    ldir[3] = 0;
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_POSITION, ldir);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glLightfv(GL_LIGHT0, GL_SPECULAR, black);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);

    /* floor, marking its pixels in the stencil for the shadow */
    glDisable(GL_LIGHTING);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    draw_floor(sc);
    glDisable(GL_STENCIL_TEST);
    if (v->shadow)
        draw_shadow(sc);

    /* boxes: lit faces pushed back a little so their edges draw cleanly on top */
    glEnable(GL_LIGHTING);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    for (i = 0; i < sc->nbox; i++) {
        double c[8][3];
        if (sc->box[i].type != TN_GEOM_BOX) {
            round_faces(&sc->box[i]);
            continue;
        }
        tn_scene_box_corners(&sc->box[i], c);
        box_faces(&sc->box[i], c);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_LIGHTING);
    glColor3f(0.15f, 0.15f, 0.18f);
    for (i = 0; i < sc->nbox; i++) {
        double c[8][3];
        if (sc->box[i].type != TN_GEOM_BOX)
            continue; /* a round surface has no edges: its shading shows its form */
        tn_scene_box_corners(&sc->box[i], c);
        box_edges(c);
    }
    draw_com(sc);
    if (v->forces)
        draw_arrows(sc, v->force_scale);
    draw_overlay(v);
}
