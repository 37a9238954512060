/* One fall of a study: its scenario variant prepared (or reused), its push, reflex and onset
 * set, the episode run with the damage record, the labels and the IMU, its files written. */
#include "sweep.h"
#include "sim/sim.h"
#include "tentou/bvh.h"
#include "tentou/rng.h"
#include "tentou/trajectory.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define DEG (3.14159265358979323846 / 180.0)
#define FALL_BODY "body.yaml" /* the fall's own body, in its folder */

void tnl_fall_path(char *out, size_t size, const char *dir, const char *sub, long i,
                   const char *ext)
{
    snprintf(out, size, "%s/%s/%06ld%s", dir, sub, i, ext);
}

void tnl_variant_key(const tn_fall_values *fv, double key[TNL_KEY])
{
    key[0] = fv->v[TN_VAR_GROUP];
    key[1] = fv->v[TN_VAR_SEX];
    key[2] = fv->v[TN_VAR_STATURE];
    key[3] = fv->v[TN_VAR_MASS];
    key[4] = fv->v[TN_VAR_FLOOR_STIFFNESS];
    key[5] = fv->v[TN_VAR_FLOOR_DAMPING];
    key[6] = fv->v[TN_VAR_FLOOR_FRICTION];
}

/* the scenario of the fall's group, subject and floor: the base scenario with the body file
 * scaled to the subject, the group's range table and the floor, balanced and settled */
tn_status tnl_variant_prepare(const tn_study *st, const tn_fall_values *fv, tnl_variant *var,
                              tn_error *err)
{
    const tn_scenario *base = &st->base;
    tn_scenario *sc = &var->sc;
    const char *ranges = st->text[(int)fv->v[TN_VAR_GROUP]];
    double key[TNL_KEY];
    tn_status e;
    tnl_variant_key(fv, key);
    if (var->valid && !memcmp(key, var->key, sizeof key))
        return TN_OK;
    var->valid = 0;
    *sc = *base;
    if (sc->npush == 0) { /* the study's push is its first: one there is */
        sc->npush = 1;
        memset(&sc->push[0], 0, sizeof sc->push[0]);
    }
    var->size.stature = key[2];
    var->size.mass = key[3];
    var->size.sex = strcmp(st->text[(int)key[1]], "female") ? 0 : 1;
    if ((e = tn_model_load_sized(&sc->model, base->body_path, ranges[0] ? ranges : NULL,
                                 &var->size, err)))
        return e;
    snprintf(sc->ranges_path, sizeof sc->ranges_path, "%s", ranges);
    /* the scenario's options and damage weights, over the body file's */
    sc->model.opt = base->model.opt;
    memcpy(sc->model.link_damage_weight, base->model.link_damage_weight,
           sizeof sc->model.link_damage_weight);
    sc->model.opt.floor_stiffness = key[4];
    sc->model.opt.floor_damping = key[5];
    sc->model.opt.floor_friction = key[6];
    /* the stance is the new range table's, balanced and settled for this body and floor */
    memcpy(sc->start_dof, sc->model.dof_start, sizeof sc->start_dof);
    memcpy(sc->control.stand_target, sc->start_dof, sizeof sc->start_dof);
    memcpy(sc->control.target, sc->start_dof, sizeof sc->start_dof);
    e = tn_scenario_prepare(sc, err);
    if (e && e != TN_ERR_SCHEMA && e != TN_ERR_NONFINITE && e != TN_ERR_MODEL)
        return e;
    sc->duration = st->duration;
    sc->record_rate = st->base.record_rate;
    /* a body or floor the scenario cannot stand on is a result of the study, kept as such */
    memcpy(var->key, key, sizeof key);
    var->valid = 1;
    var->status = e;
    return TN_OK;
}

/* the push of the fall: the base scenario's first push with the fall's link, force, point
 * and duration. On the base push's link the point is the base point turned about the link's
 * box centre (its vertical axis) by the change of azimuth, so that the base azimuth gives the
 * base push exactly; on another link it is on the box's side the push comes from. Both lie on
 * the force's horizontal line through the box, so the moment does not depend on the choice. */
static void set_push(const tn_study *st, const tn_fall_values *fv, const tn_scenario *sc,
                     tn_push *p)
{
    const tn_model *m = &sc->model;
    const tn_push *base = &st->base.push[0];
    double az = fv->v[TN_VAR_PUSH_AZIMUTH] * DEG, mag = fv->v[TN_VAR_PUSH_MAGNITUDE];
    double dx = cos(az), dy = sin(az);
    int l = tn_model_link_index(m, st->text[(int)fv->v[TN_VAR_PUSH_LINK]]);
    double c[3], size[3];
    tn_model_link_bounds(m, l, c, size);
    if (st->base.npush == 0)
        p->start = 0.0;
    p->link = l;
    p->force[0] = mag * dx;
    p->force[1] = mag * dy;
    p->force[2] = 0.0;
    p->duration = fv->v[TN_VAR_PUSH_DURATION];
    if (st->base.npush > 0 && l == base->link) {
        double turn = az - atan2(base->force[1], base->force[0]);
        double ct = cos(turn), sn = sin(turn);
        double rx = base->point[0] - c[0], ry = base->point[1] - c[1];
        p->point[0] = c[0] + ct * rx - sn * ry;
        p->point[1] = c[1] + sn * rx + ct * ry;
    } else { /* from the box centre against the force, out to the box's side */
        double hx = 0.5 * size[0], hy = 0.5 * size[1], t = 0.0;
        if (hx > 0 && hy > 0)
            t = fabs(dx) * hy > fabs(dy) * hx ? hx / fabs(dx) : hy / fabs(dy);
        p->point[0] = c[0] - t * dx;
        p->point[1] = c[1] - t * dy;
    }
    p->point[2] = fv->v[TN_VAR_PUSH_HEIGHT];
}

/* the fall's reflex: none (the scenario's), a keyframe, or random within the ranges */
static tn_status set_reflex(const tn_study *st, long i, const tn_fall_values *fv,
                            const tn_scenario *sc, tn_control *c, tn_error *err)
{
    int k = (int)fv->v[TN_VAR_REFLEX], j;
    *c = sc->control;
    c->onset = fv->v[TN_VAR_ONSET];
    if (st->reflex_kind[k] == TN_REFLEX_KEYFRAME) /* over the prepared stance's targets */
        return tn_keyframe_load(c, &sc->model, st->text[k], err);
    if (st->reflex_kind[k] == TN_REFLEX_RANDOM) {
        /* as the evolution's genome: kp log-uniform in the scenario's kp_range, the target
         * uniform in the DOF's range */
        tn_rng r = tn_rng_stream(st->seed, (uint64_t)i, 0x5ef1e000u);
        double lo = log(sc->reflex_kp_range[0]), hi = log(sc->reflex_kp_range[1]);
        for (j = 0; j < sc->model.ndof; j++) {
            const double *range = sc->model.dof_range[j];
            c->kp[j] = exp(lo + (hi - lo) * tn_rng_uniform(&r));
            c->target[j] = range[0] + (range[1] - range[0]) * tn_rng_uniform(&r);
        }
    }
    return TN_OK;
}

/* a standard normal draw (Box-Muller) */
static double gauss(tn_rng *r)
{
    double u = 1.0 - tn_rng_uniform(r), v = tn_rng_uniform(r);
    return sqrt(-2.0 * log(u)) * cos(2.0 * 3.14159265358979323846 * v);
}

/* the sensor error model: a constant bias per fall and channel, white noise per sample */
static void add_noise(const tn_study *st, long i, tn_imu *imu)
{
    const tn_imu_noise *nz = &st->noise;
    tn_rng r = tn_rng_stream(nz->seed, (uint64_t)i, 0x1b0000u);
    double bias[TN_IMU_MAX_SITES][TN_IMU_CHANNELS];
    long k;
    int s, c;
    if (nz->accel_sd == 0 && nz->gyro_sd == 0 && nz->accel_bias_sd == 0 && nz->gyro_bias_sd == 0)
        return;
    for (s = 0; s < imu->cfg.nsite; s++)
        for (c = 0; c < TN_IMU_CHANNELS; c++)
            bias[s][c] = (c < 3 ? nz->accel_bias_sd : nz->gyro_bias_sd) * gauss(&r);
    for (k = 0; k < imu->nsample; k++)
        for (s = 0; s < imu->cfg.nsite; s++) {
            double *o = tn_imu_at(imu, k, s);
            for (c = 0; c < TN_IMU_CHANNELS; c++)
                o[c] += bias[s][c] + (c < 3 ? nz->accel_sd : nz->gyro_sd) * gauss(&r);
        }
}

uint64_t tnl_fall_reads(const tn_model *m, const tn_state *s, const void *live, int *coords)
{
    const tnl_live *lv = live;
    if (lv->step == 0 || ((lv->traj_open || lv->q) && lv->step % lv->every == 0)) {
        *coords = 1; /* the start's centre of mass; the trajectory's and BVH's frames */
        return ~(uint64_t)0;
    }
    return tni_damage_reads(&lv->f->damage, m, s) |
           (lv->st->has_imu ? tni_imu_reads(&lv->f->imu) : 0);
}

/* every state: the damage record (after a step), the IMU; every `every`th: the trajectory and
 * the BVH frames (tnl_fall_reads says which links' kinematics that reads) */
int tnl_fall_step(const tn_model *m, const tn_state *s, void *live)
{
    tnl_live *lv = live;
    tnl_fall *f = lv->f;
    if (lv->step == 0)
        tn_com(m, s, lv->com0);
    else
        tn_damage_record(&f->damage, m, s);
    if (lv->st->has_imu)
        tn_imu_record(&f->imu, m, s);
    if (lv->step++ % lv->every == 0) {
        if (lv->traj_open && tn_trajectory_append(&lv->traj, m, s, &lv->err) != TN_OK) {
            lv->failed = 1;
            return 1;
        }
        if (lv->q && f->nframe < lv->max_frames)
            memcpy(lv->q + (size_t)f->nframe * (size_t)m->nq, s->q,
                   sizeof(double) * (size_t)m->nq);
        f->nframe++;
    }
    return 0;
}

static tn_status write_imu(const tn_study *st, long i, const char *dir, const tn_imu *imu,
                           tn_error *err)
{
    char path[TN_PATH_MAX + 32];
    tn_atomic_file af;
    tn_status e;
    (void)st;
    tnl_fall_path(path, sizeof path, dir, "imu", i, ".csv");
    if ((e = tn_atomic_open(&af, path, err)))
        return e;
    af.no_sync = 1; /* rewritten on resume unless its row, written after it, is whole */
    tn_imu_print_csv(imu, af.fp);
    return tn_atomic_commit(&af, err);
}

static tn_status write_report(const char *path, const tn_scenario *sc, const tnl_fall *f,
                              tn_error *err)
{
    tn_atomic_file af;
    tn_status e;
    if ((e = tn_atomic_open(&af, path, err)))
        return e;
    fprintf(af.fp, "# tentou fall report (one fall of a study)\nscenario: %s\nbody: %s\n"
                   "ranges: %s\nend: %s\n", sc->path, FALL_BODY,
            sc->ranges_path[0] ? sc->ranges_path : "null",
            f->end == TN_END_REST ? "rest" : "duration");
    tn_damage_print_yaml(&f->damage, &sc->model, af.fp);
    return tn_atomic_commit(&af, err);
}

/* the fall's body file: the study's body file scaled to the fall's subject, which loads as
 * the very model the fall ran (tn_body_fwrite_sized), for the viewer and other programs */
static tn_status write_body(const tnl_variant *var, const char *path, tn_error *err)
{
    tn_atomic_file af;
    tn_status e;
    if ((e = tn_atomic_open(&af, path, err)))
        return e;
    af.no_sync = 1; /* rewritten on resume unless its row, written after it, is whole */
    if ((e = tn_body_fwrite_sized(var->sc.body_path, &var->size, af.fp, err))) {
        tn_atomic_abort(&af);
        return e;
    }
    return tn_atomic_commit(&af, err);
}

/* the fall's folder dir/falls/NNNNNN with its body file, its trajectory opened and its BVH
 * frames allocated */
static tn_status open_outputs(tnl_live *lv, tn_error *err)
{
    const tn_scenario *sc = &lv->var->sc;
    char fdir[TN_PATH_MAX + 32], path[TN_PATH_MAX + 64];
    double h = sc->model.opt.timestep;
    tn_status e;
    snprintf(fdir, sizeof fdir, "%s/falls/%06ld", lv->dir, lv->i);
    if (mkdir(fdir, 0777) != 0 && errno != EEXIST)
        return tn_error_set(err, TN_ERR_IO, fdir, 0, 0, "cannot create the folder: %s",
                            strerror(errno));
    snprintf(path, sizeof path, "%s/" FALL_BODY, fdir);
    if ((e = write_body(lv->var, path, err)))
        return e;
    if (lv->outputs & TN_OUT_TRAJECTORY) {
        tn_trajectory_info info;
        memset(&info, 0, sizeof info);
        /* named beside the trajectory, wherever the dataset goes (tentou-view and tentou bvh
         * look for a bare name there first) */
        snprintf(info.body, sizeof info.body, "%s", FALL_BODY);
        snprintf(info.ranges, sizeof info.ranges, "%s", sc->ranges_path);
        snprintf(info.scenario, sizeof info.scenario, "%s", sc->path);
        snprintf(path, sizeof path, "%s/trajectory.csv", fdir);
        if ((e = tn_trajectory_open(&lv->traj, &sc->model, path, &info, err)))
            return e;
        lv->traj_open = 1;
    }
    if (lv->outputs & TN_OUT_BVH) {
        lv->max_frames = (long)(sc->duration / ((double)lv->every * h)) + 2;
        if (!(lv->q = malloc(sizeof(double) * (size_t)lv->max_frames * (size_t)sc->model.nq)))
            return tn_error_set(err, TN_ERR_NOMEM, lv->st->path, 0, 0, "out of memory");
    }
    return TN_OK;
}

/* the report and the BVH of a fall that ended well, its trajectory committed */
static tn_status close_outputs(tnl_live *lv, tn_error *err)
{
    const tn_scenario *sc = &lv->var->sc;
    char path[TN_PATH_MAX + 64];
    tn_status e;
    if (lv->traj_open) {
        lv->traj_open = 0;
        if ((e = tn_trajectory_commit(&lv->traj, err)))
            return e;
    }
    if (lv->outputs & TN_OUT_REPORT) {
        snprintf(path, sizeof path, "%s/falls/%06ld/report.yaml", lv->dir, lv->i);
        if ((e = write_report(path, sc, lv->f, err)))
            return e;
    }
    if (lv->q) {
        long n = lv->f->nframe < lv->max_frames ? lv->f->nframe : lv->max_frames;
        snprintf(path, sizeof path, "%s/falls/%06ld/trajectory.bvh", lv->dir, lv->i);
        return tn_bvh_write_frames(path, &sc->model, lv->q, n,
                                   (double)lv->every * sc->model.opt.timestep, err);
    }
    return TN_OK;
}

void tnl_fall_abort(tnl_live *lv)
{
    if (lv->traj_open)
        tn_trajectory_abort(&lv->traj);
    lv->traj_open = 0;
    free(lv->q);
    lv->q = NULL;
    tn_imu_free(&lv->f->imu);
}

tn_status tnl_fall_begin(const tn_study *st, long i, const tn_fall_values *fv, const char *dir,
                         const tnl_variant *var, tnl_live *lv, tnl_fall *f, tn_error *err)
{
    const tn_scenario *sc = &var->sc;
    double h = sc->model.opt.timestep;
    tn_status e;
    memset(lv, 0, sizeof *lv);
    memset(f, 0, sizeof *f);
    lv->st = st;
    lv->var = var;
    lv->i = i;
    lv->dir = dir;
    lv->f = f;
    memcpy(lv->push, sc->push, sizeof lv->push);
    set_push(st, fv, sc, &lv->push[0]);
    if ((e = set_reflex(st, i, fv, sc, &lv->control, err)))
        return e;
    f->push_start = lv->push[0].start;
    f->stature = sc->model.stature;
    f->mass = sc->model.total_mass;
    lv->every = sc->record_rate > 0 ? (long)(1.0 / (sc->record_rate * h) + 0.5) : 1;
    if (lv->every < 1)
        lv->every = 1;
    tn_damage_init(&f->damage, &sc->model, sc->head_link);
    if (st->has_imu && (e = tn_imu_init(&f->imu, &sc->model, &st->imu, sc->duration, err)))
        return e;
    lv->outputs = tn_study_outputs(st, i);
    if (lv->outputs && (e = open_outputs(lv, err))) {
        tnl_fall_abort(lv);
        return e;
    }
    return TN_OK;
}

tn_status tnl_fall_end(tnl_live *lv, tn_status status, tn_episode_end why,
                       const tn_state *last, tn_error *err)
{
    const tn_model *m = &lv->var->sc.model;
    tnl_fall *f = lv->f;
    tn_label_links ll;
    double com1[3];
    tn_status e = TN_OK;
    if (lv->failed) {
        *err = lv->err;
        e = err->code;
        goto out;
    }
    f->status = status;
    f->end = why;
    if (status != TN_OK) /* a result (the row says so), not a failure of the sweep */
        goto out;
    f->time = last->time;
    if ((e = close_outputs(lv, err)))
        goto out;
    tn_com(m, last, com1);
    tn_label_links_find(m, &ll);
    tn_labels_compute(&f->labels, m, &f->damage, &ll, lv->com0, com1);
    if (lv->st->has_imu) {
        add_noise(lv->st, lv->i, &f->imu);
        e = write_imu(lv->st, lv->i, lv->dir, &f->imu, err);
    }
out:
    tnl_fall_abort(lv);
    return e;
}

tn_status tnl_fall_run(const tn_study *st, long i, const tn_fall_values *fv, const char *dir,
                       const tnl_variant *var, tn_scenario *sc, tn_state *s, tnl_fall *f,
                       tn_error *err)
{
    tnl_live lv;
    tn_episode_end why;
    tn_status e, status;
    if ((e = tnl_fall_begin(st, i, fv, dir, var, &lv, f, err)))
        return e;
    if ((e = tn_scenario_start(sc, s, err))) {
        tnl_fall_abort(&lv);
        return e;
    }
    memcpy(sc->push, lv.push, sizeof sc->push);
    sc->record_rate = 1.0 / sc->model.opt.timestep; /* every step: the IMU needs them all */
    status = tn_episode_run(sc, &lv.control, s, NULL, tnl_fall_step, &lv, &why);
    return tnl_fall_end(&lv, status, why, s, err);
}
