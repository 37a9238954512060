/* One fall of a study: its scenario variant prepared (or reused), its push, reflex and onset
 * set, the episode run with the damage record, the labels and the IMU, its files written. */
#include "sweep.h"
#include "tentou/bvh.h"
#include "tentou/rng.h"
#include "tentou/trajectory.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define DEG (3.14159265358979323846 / 180.0)

void tnl_fall_path(char *out, size_t size, const char *dir, const char *sub, long i,
                   const char *ext)
{
    snprintf(out, size, "%s/%s/%06ld%s", dir, sub, i, ext);
}

/* the scenario of the fall's group, subject and floor: the base scenario with the body file
 * scaled to the subject, the group's range table and the floor, balanced and settled */
static tn_status prepare_variant(const tn_study *st, const tn_fall_values *fv, tnl_variant *var,
                                 tn_error *err)
{
    const tn_scenario *base = &st->base;
    tn_scenario *sc = &var->sc;
    const char *ranges = st->text[(int)fv->v[TN_VAR_GROUP]];
    double key[7];
    tn_body_size size;
    tn_status e;
    key[0] = fv->v[TN_VAR_GROUP];
    key[1] = fv->v[TN_VAR_SEX];
    key[2] = fv->v[TN_VAR_STATURE];
    key[3] = fv->v[TN_VAR_MASS];
    key[4] = fv->v[TN_VAR_FLOOR_STIFFNESS];
    key[5] = fv->v[TN_VAR_FLOOR_DAMPING];
    key[6] = fv->v[TN_VAR_FLOOR_FRICTION];
    if (var->valid && !memcmp(key, var->key, sizeof key))
        return var->status;
    var->valid = 0;
    *sc = *base;
    size.stature = key[2];
    size.mass = key[3];
    size.sex = strcmp(st->text[(int)key[1]], "female") ? 0 : 1;
    if ((e = tn_model_load_sized(&sc->model, base->body_path, ranges[0] ? ranges : NULL, &size,
                                 err)))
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
    /* a body or floor the scenario cannot stand on is a result of the study, kept as such */
    memcpy(var->key, key, sizeof key);
    var->valid = 1;
    var->status = e;
    return e;
}

/* the push of the fall: the base scenario's first push with the fall's link, force, point
 * and duration. On the base push's link the point is the base point turned about the link's
 * box centre (its vertical axis) by the change of azimuth, so that the base azimuth gives the
 * base push exactly; on another link it is on the box's side the push comes from. Both lie on
 * the force's horizontal line through the box, so the moment does not depend on the choice. */
static void set_push(const tn_study *st, const tn_fall_values *fv, tn_scenario *sc)
{
    const tn_model *m = &sc->model;
    const tn_push *base = &st->base.push[0];
    tn_push *p = &sc->push[0];
    double az = fv->v[TN_VAR_PUSH_AZIMUTH] * DEG, mag = fv->v[TN_VAR_PUSH_MAGNITUDE];
    double dx = cos(az), dy = sin(az);
    int l = tn_model_link_index(m, st->text[(int)fv->v[TN_VAR_PUSH_LINK]]);
    const double *c = m->link_box_center[l];
    if (st->base.npush == 0) {
        sc->npush = 1;
        p->start = 0.0;
    }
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
        double hx = 0.5 * m->link_box_size[l][0], hy = 0.5 * m->link_box_size[l][1], t = 0.0;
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

typedef struct recorder {
    const tn_study *st;
    tnl_fall *f;
    long step, every;
    tn_trajectory_writer *traj;
    double *q;            /* BVH frames (nq each), or NULL */
    long max_frames;
    tn_error err;
    int failed;
} recorder;

/* every physics step: the IMU; every record_rate'th: the trajectory and the BVH frames */
static int on_step(const tn_model *m, const tn_state *s, void *user)
{
    recorder *r = user;
    if (r->st->has_imu)
        tn_imu_record(&r->f->imu, m, s);
    if (r->step++ % r->every == 0) {
        if (r->traj && tn_trajectory_append(r->traj, m, s, &r->err) != TN_OK) {
            r->failed = 1;
            return 1;
        }
        if (r->q && r->f->nframe < r->max_frames)
            memcpy(r->q + (size_t)r->f->nframe * (size_t)m->nq, s->q,
                   sizeof(double) * (size_t)m->nq);
        r->f->nframe++;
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
                   "ranges: %s\nend: %s\n", sc->path, sc->body_path,
            sc->ranges_path[0] ? sc->ranges_path : "null",
            f->end == TN_END_REST ? "rest" : "duration");
    tn_damage_print_yaml(&f->damage, &sc->model, af.fp);
    return tn_atomic_commit(&af, err);
}

/* runs the episode with the recorder; the trajectory, report and BVH into dir/falls/NNNNNN */
static tn_status run_episode(const tn_study *st, long i, const char *dir, tn_scenario *sc,
                             const tn_control *c, tn_state *s, tnl_fall *f, tn_error *err)
{
    char fdir[TN_PATH_MAX + 32], path[TN_PATH_MAX + 64];
    tn_trajectory_writer traj;
    recorder rec;
    double h = sc->model.opt.timestep;
    tn_status e = TN_OK;
    int outputs = tn_study_outputs(st, i);
    memset(&rec, 0, sizeof rec);
    rec.st = st;
    rec.f = f;
    rec.every = sc->record_rate > 0 ? (long)(1.0 / (sc->record_rate * h) + 0.5) : 1;
    if (rec.every < 1)
        rec.every = 1;
    snprintf(fdir, sizeof fdir, "%s/falls/%06ld", dir, i);
    if (outputs && mkdir(fdir, 0777) != 0 && errno != EEXIST)
        return tn_error_set(err, TN_ERR_IO, fdir, 0, 0, "cannot create the folder: %s",
                            strerror(errno));
    if (outputs & TN_OUT_TRAJECTORY) {
        tn_trajectory_info info;
        memset(&info, 0, sizeof info);
        snprintf(info.body, sizeof info.body, "%s", sc->body_path);
        snprintf(info.ranges, sizeof info.ranges, "%s", sc->ranges_path);
        snprintf(info.scenario, sizeof info.scenario, "%s", sc->path);
        snprintf(path, sizeof path, "%s/trajectory.csv", fdir);
        if ((e = tn_trajectory_open(&traj, &sc->model, path, &info, err)))
            return e;
        rec.traj = &traj;
    }
    if (outputs & TN_OUT_BVH) {
        rec.max_frames = (long)(sc->duration / ((double)rec.every * h)) + 2;
        if (!(rec.q = malloc(sizeof(double) * (size_t)rec.max_frames * (size_t)sc->model.nq))) {
            e = tn_error_set(err, TN_ERR_NOMEM, st->path, 0, 0, "out of memory");
            goto out;
        }
    }
    sc->record_rate = 1.0 / h; /* the callback at every step: the IMU needs them all */
    f->status = tn_episode_run(sc, c, s, &f->damage, on_step, &rec, &f->end);
    if (rec.failed) {
        *err = rec.err;
        e = err->code;
        goto out;
    }
    f->time = s->time;
    if (f->status != TN_OK) /* a result (the row says so), not a failure of the sweep */
        goto out;
    if (rec.traj && (e = tn_trajectory_commit(&traj, err)))
        goto out;
    rec.traj = NULL;
    if (outputs & TN_OUT_REPORT) {
        snprintf(path, sizeof path, "%s/report.yaml", fdir);
        if ((e = write_report(path, sc, f, err)))
            goto out;
    }
    if (rec.q) {
        snprintf(path, sizeof path, "%s/trajectory.bvh", fdir);
        e = tn_bvh_write_frames(path, &sc->model, rec.q,
                                f->nframe < rec.max_frames ? f->nframe : rec.max_frames,
                                (double)rec.every * h, err);
    }
out:
    if (rec.traj)
        tn_trajectory_abort(rec.traj);
    free(rec.q);
    return e;
}

tn_status tnl_fall_run(const tn_study *st, long i, const tn_fall_values *fv, const char *dir,
                       tnl_variant *var, tn_state *s, tnl_fall *f, tn_error *err)
{
    tn_scenario *sc = &var->sc;
    tn_control control;
    tn_label_links ll;
    double com0[3], com1[3];
    tn_status e;
    memset(f, 0, sizeof *f);
    f->stature = fv->v[TN_VAR_STATURE];
    f->mass = fv->v[TN_VAR_MASS];
    if ((e = prepare_variant(st, fv, var, err))) {
        if (e != TN_ERR_SCHEMA && e != TN_ERR_NONFINITE && e != TN_ERR_MODEL)
            return e;
        f->status = e; /* its row says so, its labels are empty */
        return TN_OK;
    }
    sc->duration = st->duration;
    sc->record_rate = st->base.record_rate;
    set_push(st, fv, sc);
    if ((e = set_reflex(st, i, fv, sc, &control, err)))
        return e;
    f->push_start = sc->push[0].start;
    f->stature = sc->model.stature;
    f->mass = sc->model.total_mass;
    if ((e = tn_scenario_start(sc, s, err)))
        return e;
    tn_com(&sc->model, s, com0);
    tn_damage_init(&f->damage, &sc->model, sc->head_link);
    if (st->has_imu && (e = tn_imu_init(&f->imu, &sc->model, &st->imu, sc->duration, err)))
        return e;
    if ((e = run_episode(st, i, dir, sc, &control, s, f, err)))
        goto fail;
    if (f->status != TN_OK) {
        tn_imu_free(&f->imu);
        return TN_OK;
    }
    tn_kinematics(&sc->model, s);
    tn_com(&sc->model, s, com1);
    tn_label_links_find(&sc->model, &ll);
    tn_labels_compute(&f->labels, &sc->model, &f->damage, &ll, com0, com1);
    if (st->has_imu) {
        add_noise(st, i, &f->imu);
        if ((e = write_imu(st, i, dir, &f->imu, err)))
            goto fail;
    }
    tn_imu_free(&f->imu);
    return TN_OK;
fail:
    tn_imu_free(&f->imu);
    return e;
}
