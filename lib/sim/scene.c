/* The scene description: link boxes, floor, contacts and centre of mass as plain geometry, and
 * a camera that frames a bounding box. No graphics library is involved. */
#include "tentou/scene.h"

#include <math.h>
#include <string.h>

#include "engine/spatial.h"

/* a floor square at least this large (half edge, m), so a standing body has ground around it */
#define TNI_FLOOR_MIN_EXTENT 2.0

static int has_prefix(const char *s, const char *p)
{
    return strncmp(s, p, strlen(p)) == 0;
}

void tn_scene_link_color(const tn_model *m, int link, float rgb[3])
{
    /* sides in distinct hues so a mirrored DOF sign error shows at a glance */
    static const float right[3] = {0.86f, 0.42f, 0.30f};
    static const float left[3] = {0.30f, 0.52f, 0.86f};
    static const float mid[3] = {0.82f, 0.78f, 0.68f};
    const char *n = m->link_name[link];
    const float *c = mid;
    if (has_prefix(n, "r_") || has_prefix(n, "right") || has_prefix(n, "R_"))
        c = right;
    else if (has_prefix(n, "l_") || has_prefix(n, "left") || has_prefix(n, "L_"))
        c = left;
    rgb[0] = c[0];
    rgb[1] = c[1];
    rgb[2] = c[2];
}

/* the full edges of geometry g's box along its own axes: a box's, or the box around a sphere
 * or a capsule */
static void geom_box(const tn_model *m, int g, double size[3])
{
    const double *s = m->geom_size[g];
    if (m->geom_type[g] == TN_GEOM_BOX) {
        memcpy(size, s, 3 * sizeof(double));
        return;
    }
    size[0] = size[1] = 2 * s[0];
    size[2] = 2 * s[0] + (m->geom_type[g] == TN_GEOM_CAPSULE ? s[1] : 0.0);
}

tn_status tn_scene_build(const tn_model *m, const tn_state *s, tn_scene *sc, tn_error *err)
{
    int g;
    double ext;
    if (!m || !s || !sc)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "scene: model, state and scene are required");
    tn_error_clear(err);
    sc->time = s->time;
    sc->nbox = 0;
    sc->ncontact = 0;
    for (g = 0; g < m->ngeom; g++) {
        tn_scene_box *b;
        double sz[3];
        int l = m->geom_link[g];
        geom_box(m, g, sz);
        if (!(sz[0] > 0 && sz[1] > 0 && sz[2] > 0))
            continue; /* a flat box is not drawn */
        b = &sc->box[sc->nbox++];
        b->link = l;
        tn_point_world(m, s, l, m->geom_pos[g], b->center);
        if (m->geom_rotated[g])
            tni_mat_mul(s->link_rot[l], m->geom_rot[g], b->rot);
        else
            memcpy(b->rot, s->link_rot[l], sizeof b->rot);
        memcpy(b->size, sz, sizeof b->size);
        b->type = m->geom_type[g];
        tn_scene_link_color(m, l, b->color);
    }
    tn_com(m, s, sc->com);
    memcpy(sc->root_pos, s->link_pos[0], sizeof sc->root_pos);
    sc->floor_height = m->opt.floor_height;
    sc->floor_center[0] = s->link_pos[0][0];
    sc->floor_center[1] = s->link_pos[0][1];
    /* large enough for a body of this stature to lie down in any direction */
    ext = m->stature > 0 ? 1.5 * m->stature : 0;
    sc->floor_extent = ext > TNI_FLOOR_MIN_EXTENT ? ext : TNI_FLOOR_MIN_EXTENT;
    return TN_OK;
}

tn_status tn_scene_add_contact(tn_scene *sc, int link, const double point[3],
                               const double force[3], tn_error *err)
{
    tn_scene_contact *c;
    if (!sc || !point || !force)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "scene: contact needs a point and a force");
    if (sc->ncontact >= TN_SCENE_MAX_CONTACTS)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "scene: more than %d contacts",
                            TN_SCENE_MAX_CONTACTS);
    if (link < 0 || link >= TN_MAX_LINKS)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "scene: contact link %d out of range", link);
    c = &sc->contact[sc->ncontact++];
    c->link = link;
    memcpy(c->point, point, sizeof c->point);
    memcpy(c->force, force, sizeof c->force);
    return TN_OK;
}

void tn_scene_color_by_value(tn_scene *sc, const double *value, double vmax)
{
    /* a grey-to-yellow-to-red ramp: low values recede, high values stand out */
    static const float ramp[3][3] = {{0.62f, 0.64f, 0.68f}, {0.98f, 0.80f, 0.20f},
                                     {0.90f, 0.10f, 0.08f}};
    int i;
    if (!sc || !value || !(vmax > 0))
        return;
    for (i = 0; i < sc->nbox; i++) {
        double t = value[sc->box[i].link] / vmax, u;
        int k, seg;
        if (!(t > 0))
            t = 0;
        if (t > 1)
            t = 1;
        seg = t < 0.5 ? 0 : 1;
        u = t < 0.5 ? 2 * t : 2 * t - 1;
        for (k = 0; k < 3; k++)
            sc->box[i].color[k] = (float)((1 - u) * ramp[seg][k] + u * ramp[seg + 1][k]);
    }
}

void tn_scene_box_corners(const tn_scene_box *b, double corners[8][3])
{
    int k, a;
    for (k = 0; k < 8; k++) {
        double local[3], w[3];
        for (a = 0; a < 3; a++)
            local[a] = ((k >> a) & 1 ? 0.5 : -0.5) * b->size[a];
        tni_mat_vec(b->rot, local, w);
        for (a = 0; a < 3; a++)
            corners[k][a] = b->center[a] + w[a];
    }
}

void tn_bounds_reset(tn_bounds *b)
{
    int a;
    for (a = 0; a < 3; a++) {
        b->lo[a] = HUGE_VAL;
        b->hi[a] = -HUGE_VAL;
    }
}

void tn_bounds_add_point(tn_bounds *b, const double p[3])
{
    int a;
    for (a = 0; a < 3; a++) {
        if (p[a] < b->lo[a])
            b->lo[a] = p[a];
        if (p[a] > b->hi[a])
            b->hi[a] = p[a];
    }
}

void tn_bounds_add_scene(tn_bounds *b, const tn_scene *sc)
{
    int i, k;
    for (i = 0; i < sc->nbox; i++) {
        double c[8][3];
        tn_scene_box_corners(&sc->box[i], c);
        for (k = 0; k < 8; k++)
            tn_bounds_add_point(b, c[k]);
    }
}

tn_status tn_bounds_add_trajectory(tn_bounds *b, const tn_model *m, tn_state *s,
                                   const double *q, int nframe, tn_error *err)
{
    int f, l, k;
    if (!b || !m || !s || (nframe > 0 && !q) || nframe < 0)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "bounds: bad trajectory arguments");
    for (f = 0; f < nframe; f++) {
        memcpy(s->q, q + (size_t)f * (size_t)m->nq, sizeof(double) * (size_t)m->nq);
        memset(s->v, 0, sizeof(double) * (size_t)m->nv);
        tn_kinematics(m, s);
        for (l = 0; l < m->nlink; l++) {
            double c[3], sz[3];
            tn_model_link_bounds(m, l, c, sz);
            if (!(sz[0] > 0 && sz[1] > 0 && sz[2] > 0))
                continue;
            for (k = 0; k < 8; k++) {
                double local[3], w[3];
                int a;
                for (a = 0; a < 3; a++)
                    local[a] = c[a] + ((k >> a) & 1 ? 0.5 : -0.5) * sz[a];
                tn_point_world(m, s, l, local, w);
                tn_bounds_add_point(b, w);
            }
        }
    }
    tn_error_clear(err);
    return TN_OK;
}

/* the camera's unit axes: dir from target to eye, right, up */
static void camera_axes(double az, double el, double dir[3], double right[3], double up[3])
{
    dir[0] = cos(el) * cos(az);
    dir[1] = cos(el) * sin(az);
    dir[2] = sin(el);
    right[0] = -sin(az);
    right[1] = cos(az);
    right[2] = 0;
    tni_cross(dir, right, up);
}

void tn_camera_eye(const tn_camera *cam, double eye[3])
{
    double dir[3], r[3], u[3];
    int a;
    camera_axes(cam->azimuth, cam->elevation, dir, r, u);
    for (a = 0; a < 3; a++)
        eye[a] = cam->target[a] + cam->distance * dir[a];
}

tn_status tn_camera_frame(const tn_bounds *b, double fovy, double aspect, double azimuth,
                          double elevation, double margin, tn_camera *cam, tn_error *err)
{
    const double lim = 89.0 * TNI_PI / 180.0;
    double dir[3], r[3], u[3], ty, tx, d = 0;
    int k, a;
    if (!b || !cam || !(b->lo[0] <= b->hi[0] && b->lo[1] <= b->hi[1] && b->lo[2] <= b->hi[2]))
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "camera: empty bounding box");
    if (!(fovy > 0 && fovy < TNI_PI) || !(aspect > 0) || !(margin >= 0 && margin < 1))
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "camera: need 0 < fovy < pi, aspect > 0, 0 <= margin < 1");
    /* straight above or below the horizon has no defined "right" */
    if (elevation > lim)
        elevation = lim;
    if (elevation < -lim)
        elevation = -lim;
    camera_axes(azimuth, elevation, dir, r, u);
    for (a = 0; a < 3; a++)
        cam->target[a] = 0.5 * (b->lo[a] + b->hi[a]);
    ty = tan(0.5 * fovy) * (1 - margin);
    tx = ty * aspect;
    /* a corner at (x, y, z) in camera axes projects inside the view when |x| <= tx (d - z) and
     * |y| <= ty (d - z): the least d for which every corner does */
    for (k = 0; k < 8; k++) {
        double c[3], x, y, z, need;
        for (a = 0; a < 3; a++)
            c[a] = ((k >> a) & 1 ? b->hi[a] : b->lo[a]) - cam->target[a];
        x = tni_dot(c, r);
        y = tni_dot(c, u);
        z = tni_dot(c, dir);
        need = z + fabs(x) / tx;
        if (z + fabs(y) / ty > need)
            need = z + fabs(y) / ty;
        if (z + 0.05 > need)
            need = z + 0.05; /* keep every corner in front of the eye */
        if (need > d)
            d = need;
    }
    cam->distance = d > 0.1 ? d : 0.1;
    cam->azimuth = azimuth;
    cam->elevation = elevation;
    cam->fovy = fovy;
    tn_error_clear(err);
    return TN_OK;
}
