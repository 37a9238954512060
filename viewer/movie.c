/* A movie: a trajectory with its model, turned frame by frame into scenes. */
#include "viewer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* path as written, else relative to the trajectory's directory (where a recorder may have
 * written it from); out gets the first that exists */
static int resolve(const char *path, const char *traj, char *out, size_t n)
{
    struct stat st;
    const char *slash = strrchr(traj, '/');
    snprintf(out, n, "%s", path);
    if (stat(out, &st) == 0 || path[0] == '/' || !slash)
        return stat(out, &st) == 0 ? 0 : -1;
    snprintf(out, n, "%.*s/%s", (int)(slash - traj), traj, path);
    if (stat(out, &st) == 0)
        return 0;
    snprintf(out, n, "%s", path);
    return -1;
}

int tnv_model_load(tn_model *m, const char *body, const char *ranges, const char *named_by)
{
    char bpath[1024], rpath[1024];
    tn_error err;
    const char *by = named_by ? named_by : "the command line";
    if (!strcmp(body, TNV_DEMO_MODEL))
        return tnv_demo_model(m);
    if (resolve(body, named_by ? named_by : "", bpath, sizeof bpath))
        return tnv_fail_at(body, 0, "body file not found (named by %s)", by);
    if (ranges && ranges[0] && resolve(ranges, named_by ? named_by : "", rpath, sizeof rpath))
        return tnv_fail_at(ranges, 0, "range table not found (named by %s)", by);
    if (tn_model_load(m, bpath, ranges && ranges[0] ? rpath : NULL, &err) != TN_OK)
        return tnv_fail_error(&err);
    return 0;
}

static int finish(tnv_movie *mv)
{
    mv->state = tn_state_new(&mv->model);
    mv->peak = calloc(TN_MAX_LINKS, sizeof(double));
    if (!mv->state || !mv->peak)
        return tnv_fail("out of memory");
    tnv_contacts_peaks(mv);
    return 0;
}

int tnv_movie_load(tnv_movie *mv, const char *path, const char *model_path)
{
    tn_trajectory_info info;
    tn_trajectory t;
    tn_error err;
    memset(mv, 0, sizeof *mv);
    snprintf(mv->path, sizeof mv->path, "%s", path);
    if (tn_trajectory_read_info(path, &info, &err) != TN_OK)
        return tnv_fail_error(&err);
    snprintf(mv->body, sizeof mv->body, "%s", model_path ? model_path : info.body);
    if (!model_path && info.body[0] && !strchr(info.body, '/') && strrchr(path, '/')) {
        /* a bare name (a sweep's "body.yaml") is the file beside the trajectory first */
        char beside[sizeof mv->body];
        struct stat st;
        if (snprintf(beside, sizeof beside, "%.*s/%s", (int)(strrchr(path, '/') - path), path,
                     info.body) < (int)sizeof beside && stat(beside, &st) == 0)
            memcpy(mv->body, beside, sizeof beside);
    }
    snprintf(mv->ranges, sizeof mv->ranges, "%s", info.ranges);
    snprintf(mv->scenario, sizeof mv->scenario, "%s", info.scenario);
    if (!mv->body[0])
        return tnv_fail_at(path, 0, "the header names no body ('# body: PATH'); give --model BODY.yaml");
    if (tnv_model_load(&mv->model, mv->body, mv->ranges, path))
        return -1;
    if (tn_trajectory_load(&t, path, &mv->model, &err) != TN_OK) {
        if (err.code == TN_ERR_SCHEMA) {
            char why[sizeof err.message];
            memcpy(why, err.message, sizeof why);
            snprintf(err.message, sizeof err.message, "%.180s: the trajectory does not match "
                     "body '%s'", why, mv->model.name);
        }
        return tnv_fail_error(&err);
    }
    if (tnv_traj_verify(path, &mv->model, &t)) {
        tn_trajectory_free(&t);
        return -1;
    }
    mv->nframe = t.nframe;
    mv->time = t.time;
    mv->q = t.q;
    return finish(mv);
}

int tnv_movie_from_poses(tnv_movie *mv, const tn_model *m, const double *time, const double *q,
                         int nframe)
{
    memset(mv, 0, sizeof *mv);
    mv->model = *m;
    mv->nframe = nframe;
    mv->time = malloc(sizeof(double) * (size_t)nframe);
    mv->q = malloc(sizeof(double) * (size_t)nframe * (size_t)m->nq);
    if (!mv->time || !mv->q)
        return tnv_fail("out of memory");
    memcpy(mv->time, time, sizeof(double) * (size_t)nframe);
    memcpy(mv->q, q, sizeof(double) * (size_t)nframe * (size_t)m->nq);
    return finish(mv);
}

void tnv_movie_free(tnv_movie *mv)
{
    free(mv->time);
    free(mv->q);
    free(mv->peak);
    tn_state_free(mv->state);
    memset(mv, 0, sizeof *mv);
}

int tnv_movie_frame_at(const tnv_movie *mv, double t)
{
    int lo = 0, hi = mv->nframe - 1;
    if (t <= mv->time[0])
        return 0;
    /* binary search for the last frame with time <= t (a small slack absorbs rounding) */
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (mv->time[mid] <= t + 1e-9)
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

/* poses frame f into the movie's scratch state */
static void pose(tnv_movie *mv, int f)
{
    const tn_model *m = &mv->model;
    memcpy(mv->state->q, mv->q + (size_t)f * (size_t)m->nq, sizeof(double) * (size_t)m->nq);
    memset(mv->state->v, 0, sizeof mv->state->v);
    mv->state->time = mv->time[f];
    tn_kinematics(m, mv->state);
}

int tnv_movie_scene(tnv_movie *mv, int f, tn_scene *sc)
{
    tn_error err;
    if (f < 0 || f >= mv->nframe)
        return tnv_fail("frame %d out of range (0..%d)", f, mv->nframe - 1);
    pose(mv, f);
    if (tn_scene_build(&mv->model, mv->state, sc, &err) != TN_OK)
        return tnv_fail("scene: %s", err.message);
    tnv_contacts_estimate(mv, f, sc);
    return 0;
}

int tnv_movie_camera(tnv_movie *mv, double aspect, double azimuth, double elevation,
                     double reserve, tn_camera *cam)
{
    const double fovy = 0.7;
    tn_bounds b;
    tn_error err;
    double floor_pt[3], shift, u[3];
    int a;
    if (isnan(azimuth)) {
        /* look across the fall: the eye 60 degrees round from the way the pelvis went */
        const double *q0 = mv->q, *q1 = mv->q + (size_t)(mv->nframe - 1) * mv->model.nq;
        double dx = q1[0] - q0[0], dy = q1[1] - q0[1];
        azimuth = (dx * dx + dy * dy > 1e-4 ? atan2(dy, dx) : 0) - 60.0 * 3.14159265358979 / 180;
    }
    tn_bounds_reset(&b);
    if (tn_bounds_add_trajectory(&b, &mv->model, mv->state, mv->q, mv->nframe, &err) != TN_OK)
        return tnv_fail("camera: %s", err.message);
    /* keep the floor under the lowest box in the frame, so contact reads as contact */
    floor_pt[0] = b.lo[0];
    floor_pt[1] = b.lo[1];
    floor_pt[2] = mv->model.opt.floor_height;
    if (b.lo[0] <= b.hi[0])
        tn_bounds_add_point(&b, floor_pt);
    if (reserve < 0 || reserve > 0.5)
        reserve = 0;
    /* frame into the image minus a band at the top (the caption's), then tilt the view up so
     * the band falls above the body */
    if (tn_camera_frame(&b, 2 * atan(tan(0.5 * fovy) * (1 - reserve)), aspect, azimuth,
                        elevation, 0.06, cam, &err) != TN_OK)
        return tnv_fail("camera: %s (does the body have boxes?)", err.message);
    cam->fovy = fovy;
    shift = reserve * cam->distance * tan(0.5 * fovy);
    u[0] = -sin(cam->elevation) * cos(azimuth);
    u[1] = -sin(cam->elevation) * sin(azimuth);
    u[2] = cos(cam->elevation);
    for (a = 0; a < 3; a++)
        cam->target[a] += shift * u[a];
    return 0;
}

/* ---- floor forces reconstructed from the poses ---- */

/* every contact point of every geometry in frame f, world coordinates, indexed as the
 * engine's (geom_point_adr + k): a box's 8 corners, the lowest point of a sphere, the lowest
 * point of each end sphere of a capsule (lib/engine/stage_forces.h places them so) */
static void points(tnv_movie *mv, int f, double (*c)[3])
{
    const tn_model *m = &mv->model;
    int g, k, a;
    pose(mv, f);
    for (g = 0; g < m->ngeom; g++) {
        const double *pos = m->geom_pos[g], *size = m->geom_size[g], *R = m->geom_rot[g];
        int l = m->geom_link[g];
        for (k = 0; k < m->geom_point_num[g]; k++) {
            double local[3], *w = c[m->geom_point_adr[g] + k], u[3];
            if (m->geom_type[g] == TN_GEOM_BOX) { /* corner k: bit a picks the -/+ half edge */
                for (a = 0; a < 3; a++)
                    u[a] = ((k >> a) & 1 ? 0.5 : -0.5) * size[a];
                for (a = 0; a < 3; a++) {
                    double along = m->geom_rotated[g]
                                       ? R[3 * a] * u[0] + R[3 * a + 1] * u[1] + R[3 * a + 2] * u[2]
                                       : u[a];
                    local[a] = pos[a] + along;
                }
                tn_point_world(m, mv->state, l, local, w);
            } else { /* the centre of sphere k, then down by the radius */
                double half = m->geom_type[g] == TN_GEOM_CAPSULE ? (k ? 0.5 : -0.5) * size[1] : 0;
                for (a = 0; a < 3; a++)
                    local[a] = pos[a] + half * R[3 * a + 2];
                tn_point_world(m, mv->state, l, local, w);
                w[2] -= size[0];
            }
        }
    }
}

/* calls out(link, point, normal force) for every geometry point in contact in frame f */
static void floor_forces(tnv_movie *mv, int f, void (*out)(void *, int, const double *, double),
                         void *ctx)
{
    const tn_model *m = &mv->model;
    double (*c)[3] = malloc(sizeof(double) * 3 * TN_MAX_CONTACT_POINTS * 3);
    double (*cp)[3], (*cn)[3], dt;
    int fp = f > 0 ? f - 1 : f, fn = f + 1 < mv->nframe ? f + 1 : f, g, k;
    if (!c)
        return;
    cp = c + TN_MAX_CONTACT_POINTS;
    cn = c + 2 * TN_MAX_CONTACT_POINTS;
    points(mv, fp, cp);
    points(mv, fn, cn);
    points(mv, f, c);
    dt = mv->time[fn] - mv->time[fp];
    for (g = 0; g < m->ngeom; g++) {
        for (k = m->geom_point_adr[g]; k < m->geom_point_adr[g] + m->geom_point_num[g]; k++) {
            double depth = m->opt.floor_height - c[k][2], vz = 0, fz;
            if (depth <= 0)
                continue;
            if (dt > 0)
                vz = (cn[k][2] - cp[k][2]) / dt;
            /* the floor of the paper's (3.6): a one-sided spring and damper per point */
            fz = m->opt.floor_stiffness * depth - m->opt.floor_damping * vz;
            if (fz > 0)
                out(ctx, m->geom_link[g], c[k], fz);
        }
    }
    free(c);
}

static void add_contact(void *ctx, int link, const double *p, double fz)
{
    tn_scene *sc = ctx;
    double at[3], force[3] = {0, 0, 0};
    at[0] = p[0];
    at[1] = p[1];
    at[2] = sc->floor_height;
    force[2] = fz;
    tn_scene_add_contact(sc, link, at, force, NULL);
}

void tnv_contacts_estimate(tnv_movie *mv, int f, tn_scene *sc)
{
    floor_forces(mv, f, add_contact, sc);
    pose(mv, f); /* leave the scratch state at frame f */
}

typedef struct peak_ctx {
    double sum[TN_MAX_LINKS];
} peak_ctx;

static void add_peak(void *ctx, int link, const double *p, double fz)
{
    peak_ctx *pc = ctx;
    (void)p;
    pc->sum[link] += fz;
}

double tnv_contacts_total(tnv_movie *mv, int f)
{
    peak_ctx pc;
    double total = 0;
    int l;
    memset(&pc, 0, sizeof pc);
    floor_forces(mv, f, add_peak, &pc);
    pose(mv, f);
    for (l = 0; l < mv->model.nlink; l++)
        total += pc.sum[l];
    return total;
}

void tnv_contacts_peaks(tnv_movie *mv)
{
    int f, l;
    memset(mv->peak, 0, sizeof(double) * TN_MAX_LINKS);
    mv->peak_max = 0;
    for (f = 0; f < mv->nframe; f++) {
        peak_ctx pc;
        memset(&pc, 0, sizeof pc);
        floor_forces(mv, f, add_peak, &pc);
        for (l = 0; l < mv->model.nlink; l++) {
            if (pc.sum[l] > mv->peak[l])
                mv->peak[l] = pc.sum[l];
            if (pc.sum[l] > mv->peak_max)
                mv->peak_max = pc.sum[l];
        }
    }
}

/* ---- the floor ---- */

int tnv_movie_floor(tnv_movie *mv, const tnv_options *o)
{
    tn_options *opt = &mv->model.opt;
    if (o->scenario) {
        tn_scenario *sc;
        tn_error err;
        if (tn_scenario_new(&sc, &err) != TN_OK)
            return tnv_fail_error(&err);
        if (tn_scenario_load(sc, o->scenario, NULL, &err) != TN_OK) {
            tn_scenario_free(sc);
            return tnv_fail_error(&err);
        }
        opt->floor_height = sc->model.opt.floor_height;
        opt->floor_stiffness = sc->model.opt.floor_stiffness;
        opt->floor_damping = sc->model.opt.floor_damping;
        opt->floor_friction = sc->model.opt.floor_friction;
        tn_scenario_free(sc);
        snprintf(mv->scenario, sizeof mv->scenario, "%s", o->scenario);
    }
    if (o->floor_given & 1)
        opt->floor_height = o->floor_height;
    if (o->floor_given & 2)
        opt->floor_stiffness = o->floor_stiffness;
    if (o->floor_given & 4)
        opt->floor_damping = o->floor_damping;
    if (o->scenario || o->floor_given)
        tnv_contacts_peaks(mv);
    return 0;
}
