/* Scenario and keyframe files (schema: docs/scenario-format.md). */
#include "tentou/loader.h"
#include "tentou/scenario.h"
#include "tentou/urdf.h"
#include "io.h"
#include "loader_yaml.h"
#include "engine/spatial.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* path resolved against the folder of the file that names it */
static void resolve(const char *base, const char *rel, char *out, size_t size)
{
    const char *slash = strrchr(base, '/');
    if (rel[0] == '/' || !slash)
        snprintf(out, size, "%s", rel);
    else
        snprintf(out, size, "%.*s/%s", (int)(slash - base), base, rel);
}

/* A link or DOF named by a scalar: its index, or an error at the node. */
static tn_status index_by_name(const tni_yfile *f, const tni_ynode *n, const tn_model *m, int dof,
                               int *out, tn_error *err)
{
    const char *name;
    tn_status st = tni_yaml_string(f, n, &name, err);
    if (st)
        return st;
    *out = dof ? tn_model_dof_index(m, name) : tn_model_link_index(m, name);
    if (*out < 0)
        return tni_yaml_error(f, n, err, "the body has no %s '%s'", dof ? "DOF" : "link", name);
    return TN_OK;
}

/* A per-DOF value: one number for every DOF, or a mapping of DOF names (and 'default'). */
static tn_status per_dof(const tni_yfile *f, const tni_ynode *n, const tn_model *m, double *out,
                         tn_error *err)
{
    const tni_ynode *c, *def;
    double dv = 0;
    int j, have_def = 0;
    tn_status st;
    if (n->kind == TNI_YSCALAR) {
        if ((st = tni_yaml_nonnegative(f, n, &dv, err)))
            return st;
        for (j = 0; j < m->ndof; j++)
            out[j] = dv;
        return TN_OK;
    }
    if ((st = tni_yaml_map(f, n, NULL, err)))
        return st;
    if ((def = tni_yaml_get(n, "default"))) {
        if ((st = tni_yaml_nonnegative(f, def, &dv, err)))
            return st;
        have_def = 1;
    }
    for (c = n->child; c; c = c->next)
        if (strcmp(c->key, "default") && tn_model_dof_index(m, c->key) < 0)
            return tni_yaml_key_error(f, c, err, "the body has no DOF '%s'", c->key);
    for (j = 0; j < m->ndof; j++) {
        const tni_ynode *v = tni_yaml_get(n, m->dof_name[j]);
        if (v) {
            if ((st = tni_yaml_nonnegative(f, v, &out[j], err)))
                return st;
        } else if (have_def) {
            out[j] = dv;
        } else {
            return tni_yaml_error(f, n, err, "no value for DOF '%s' and no 'default'",
                                  m->dof_name[j]);
        }
    }
    return TN_OK;
}

static tn_status read_floor(const tni_yfile *f, const tni_ynode *n, tn_options *o, tn_error *err)
{
    static const char *const keys[] = {"height", "stiffness", "damping", "friction", "slip", NULL};
    tn_status st;
    o->floor_enabled = 1;
    if ((st = tni_yaml_map(f, n, keys, err)) ||
        (st = tni_yaml_key_number(f, n, "height", 0, &o->floor_height, err)) ||
        (st = tni_yaml_key_positive(f, n, "stiffness", 1, &o->floor_stiffness, err)) ||
        (st = tni_yaml_key_nonnegative(f, n, "damping", 1, &o->floor_damping, err)) ||
        (st = tni_yaml_key_nonnegative(f, n, "friction", 1, &o->floor_friction, err)) ||
        (st = tni_yaml_key_positive(f, n, "slip", 0, &o->floor_slip, err)))
        return st;
    return TN_OK;
}

static tn_status read_pushes(const tni_yfile *f, const tni_ynode *n, tn_scenario *sc,
                             tn_error *err)
{
    static const char *const keys[] = {"link", "point", "force", "start", "duration", NULL};
    const tni_ynode *c;
    tn_status st;
    if ((st = tni_yaml_seq(f, n, err)))
        return st;
    for (c = n->child; c; c = c->next) {
        tn_push *p = &sc->push[sc->npush];
        const tni_ynode *ln;
        if (sc->npush == TN_MAX_PUSHES)
            return tni_yaml_error(f, c, err, "at most %d pushes", TN_MAX_PUSHES);
        if ((st = tni_yaml_map(f, c, keys, err)) || (st = tni_yaml_need(f, c, "link", &ln, err)) ||
            (st = index_by_name(f, ln, &sc->model, 0, &p->link, err)) ||
            (st = tni_yaml_key_vec3(f, c, "point", 1, p->point, err)) ||
            (st = tni_yaml_key_vec3(f, c, "force", 1, p->force, err)) ||
            (st = tni_yaml_key_nonnegative(f, c, "start", 1, &p->start, err)) ||
            (st = tni_yaml_key_positive(f, c, "duration", 1, &p->duration, err)))
            return st;
        sc->npush++;
    }
    return TN_OK;
}

static tn_status read_reaction(const tni_yfile *f, const tni_ynode *n, tn_scenario *sc,
                               tn_error *err)
{
    static const char *const keys[] = {"onset", "stand_kp", "stand_kv", "kp", "kv",
                                       "kp_range", NULL};
    const tn_model *m = &sc->model;
    tn_control *c = &sc->control;
    const tni_ynode *v;
    tn_status st;
    if ((st = tni_yaml_map(f, n, keys, err)) ||
        (st = tni_yaml_key_nonnegative(f, n, "onset", 1, &c->onset, err)) ||
        (st = tni_yaml_need(f, n, "stand_kp", &v, err)) || (st = per_dof(f, v, m, c->stand_kp, err)) ||
        (st = tni_yaml_need(f, n, "stand_kv", &v, err)) || (st = per_dof(f, v, m, c->stand_kv, err)) ||
        (st = tni_yaml_need(f, n, "kp", &v, err)) || (st = per_dof(f, v, m, c->kp, err)) ||
        (st = tni_yaml_need(f, n, "kv", &v, err)) || (st = per_dof(f, v, m, c->kv, err)))
        return st;
    if ((v = tni_yaml_get(n, "kp_range"))) {
        if ((st = tni_yaml_vector(f, v, 2, sc->reflex_kp_range, err)))
            return st;
        if (!(sc->reflex_kp_range[0] > 0 && sc->reflex_kp_range[0] < sc->reflex_kp_range[1]))
            return tni_yaml_error(f, v, err, "kp_range must be [min, max] with 0 < min < max");
    }
    return TN_OK;
}

static tn_status read_stance(const tni_yfile *f, const tni_ynode *n, tn_scenario *sc,
                             tn_error *err)
{
    static const char *const keys[] = {"feet", "balance", "com_ahead", NULL};
    const tni_ynode *v, *c;
    tn_status st;
    int i;
    if ((st = tni_yaml_map(f, n, keys, err)) ||
        (st = tni_yaml_key_number(f, n, "com_ahead", 0, &sc->com_ahead, err)))
        return st;
    if ((v = tni_yaml_get(n, "feet"))) {
        if ((st = tni_yaml_seq(f, v, err)))
            return st;
        if (v->n != 2)
            return tni_yaml_error(f, v, err, "feet must name two links");
        for (i = 0, c = v->child; c; c = c->next, i++)
            if ((st = index_by_name(f, c, &sc->model, 0, &sc->feet[i], err)))
                return st;
    }
    if ((v = tni_yaml_get(n, "balance"))) {
        if ((st = tni_yaml_seq(f, v, err)))
            return st;
        if (v->n != 2)
            return tni_yaml_error(f, v, err, "balance must name two DOFs");
        for (i = 0, c = v->child; c; c = c->next, i++)
            if ((st = index_by_name(f, c, &sc->model, 1, &sc->balance_dofs[i], err)))
                return st;
    }
    return TN_OK;
}

static tn_status read_damage(const tni_yfile *f, const tni_ynode *n, tn_scenario *sc,
                             tn_error *err)
{
    static const char *const keys[] = {"head", "weights", NULL};
    const tni_ynode *v, *c;
    tn_status st;
    if ((st = tni_yaml_map(f, n, keys, err)))
        return st;
    if ((v = tni_yaml_get(n, "head")) &&
        (st = index_by_name(f, v, &sc->model, 0, &sc->head_link, err)))
        return st;
    if ((v = tni_yaml_get(n, "weights"))) {
        if ((st = tni_yaml_map(f, v, NULL, err)))
            return st;
        for (c = v->child; c; c = c->next) {
            int l = tn_model_link_index(&sc->model, c->key);
            if (l < 0)
                return tni_yaml_key_error(f, c, err, "the body has no link '%s'", c->key);
            if ((st = tni_yaml_nonnegative(f, c, &sc->model.link_damage_weight[l], err)))
                return st;
        }
    }
    return TN_OK;
}

/* Another kind of file in a scenario's place (the range table or the body given instead, a
 * common slip) is named by what its top-level keys say it is, not refused key by key. */
static tn_status check_kind(const tni_yfile *f, const tni_ynode *r, tn_error *err)
{
    static const struct { const char *key, *kind, *hint; } kinds[] = {
        {"dofs", "a joint-range table", "give it with --ranges"},
        {"links", "a body file", "a scenario names its body under 'body:'"},
        {"keyframe", "a reflex keyframe", "give it with --keyframe"},
        {"population", "a GA settings file", "give it to 'tentou evolve --ga'"},
        {"generations", "a GA settings file", "give it to 'tentou evolve --ga'"},
    };
    const tni_ynode *k;
    size_t i;
    if (r->kind != TNI_YMAP || tni_yaml_get(r, "body"))
        return TN_OK;
    for (i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
        if ((k = tni_yaml_get(r, kinds[i].key)))
            return tni_yaml_key_error(f, k, err, "this is %s (top-level '%s'), not a scenario; "
                                      "%s", kinds[i].kind, kinds[i].key, kinds[i].hint);
    return TN_OK;
}

/* The body and range table (ranges_path, when given, overrides the scenario's), read into the
 * model, which the rest of the file then completes. */
static tn_status load_model(const tni_yfile *f, const tni_ynode *r, const char *ranges_path,
                            tn_scenario *sc, tn_error *err)
{
    const tni_ynode *v, *urdf = tni_yaml_get(r, "urdf");
    const char *text;
    tn_status st;
    /* the body: a body file, or a robot's URDF */
    if (urdf && tni_yaml_get(r, "body"))
        return tni_yaml_error(f, urdf, err, "a scenario names a 'body' or a 'urdf', not both");
    if ((st = tni_yaml_key_string(f, r, urdf ? "urdf" : "body", 1, &text, err)))
        return st;
    resolve(sc->path, text, sc->body_path, sizeof sc->body_path);
    if (ranges_path)
        snprintf(sc->ranges_path, sizeof sc->ranges_path, "%s", ranges_path);
    else if ((v = tni_yaml_get(r, "ranges"))) {
        if ((st = tni_yaml_string(f, v, &text, err)))
            return st;
        resolve(sc->path, text, sc->ranges_path, sizeof sc->ranges_path);
    }
    if (urdf) {
        tn_urdf_import info;
        if ((st = tn_urdf_load(&sc->model, sc->body_path,
                               sc->ranges_path[0] ? sc->ranges_path : NULL, &info, err)))
            return st;
        snprintf(sc->body_note, sizeof sc->body_note, "%s", info.note);
        return TN_OK;
    }
    return tni_model_read(&sc->model, sc->body_path, sc->ranges_path[0] ? sc->ranges_path : NULL,
                          err);
}

/* How the episode runs: its length, the step, the integrator, gravity, the record rate and
 * the floor. */
static tn_status read_run(const tni_yfile *f, const tni_ynode *r, tn_scenario *sc, tn_error *err)
{
    static const char *const integrators[] = {"rk4", "semi-implicit", NULL};
    tn_options *o = &sc->model.opt;
    const tni_ynode *v;
    int integ = TN_RK4;
    tn_status st;
    if ((st = tni_yaml_key_positive(f, r, "duration", 1, &sc->duration, err)) ||
        (st = tni_yaml_key_positive(f, r, "timestep", 0, &o->timestep, err)) ||
        (st = tni_yaml_key_enum(f, r, "integrator", 0, integrators, &integ, err)) ||
        (st = tni_yaml_key_vec3(f, r, "gravity", 0, o->gravity, err)) ||
        (st = tni_yaml_key_positive(f, r, "record_rate", 0, &sc->record_rate, err)))
        return st;
    o->integrator = integ;
    if ((v = tni_yaml_get(r, "floor")) && (st = read_floor(f, v, o, err)))
        return st;
    return TN_OK;
}

/* The early stop: every link slower than speed for time after the pushes. */
static tn_status read_rest(const tni_yfile *f, const tni_ynode *n, tn_scenario *sc,
                           tn_error *err)
{
    static const char *const keys[] = {"speed", "time", NULL};
    tn_status st;
    if ((st = tni_yaml_map(f, n, keys, err)) ||
        (st = tni_yaml_key_positive(f, n, "speed", 1, &sc->rest_speed, err)) ||
        (st = tni_yaml_key_nonnegative(f, n, "time", 1, &sc->rest_time, err)))
        return st;
    return TN_OK;
}

tn_status tn_scenario_load(tn_scenario *sc, const char *path, const char *ranges_path,
                           tn_error *err)
{
    static const char *const keys[] = {"body", "urdf", "ranges", "duration", "timestep", "integrator",
                                       "gravity", "floor", "push", "reaction", "stance",
                                       "damage", "record_rate", "rest", NULL};
    tni_yfile f;
    const tni_ynode *r, *v;
    tn_status st;

    memset(sc, 0, sizeof *sc);
    sc->head_link = sc->feet[0] = sc->feet[1] = sc->balance_dofs[0] = sc->balance_dofs[1] = -1;
    sc->record_rate = 100.0;
    sc->rest_speed = 0.05;
    sc->com_ahead = 0.03;
    sc->reflex_kp_range[0] = 10.0;
    sc->reflex_kp_range[1] = 1000.0;
    snprintf(sc->path, sizeof sc->path, "%s", path);
    if ((st = tni_yaml_load(&f, path, err)))
        return st;
    r = f.root;
    if ((st = check_kind(&f, r, err)) || (st = tni_yaml_map(&f, r, keys, err)) ||
        (st = load_model(&f, r, ranges_path, sc, err)) || (st = read_run(&f, r, sc, err)) ||
        ((v = tni_yaml_get(r, "push")) && (st = read_pushes(&f, v, sc, err))) ||
        (st = tni_yaml_need(&f, r, "reaction", &v, err)) || (st = read_reaction(&f, v, sc, err)) ||
        ((v = tni_yaml_get(r, "stance")) && (st = read_stance(&f, v, sc, err))) ||
        ((v = tni_yaml_get(r, "damage")) && (st = read_damage(&f, v, sc, err))) ||
        ((v = tni_yaml_get(r, "rest")) && (st = read_rest(&f, v, sc, err))) ||
        (st = tni_model_finish(&sc->model, sc->body_path, err)))
        goto done;
    /* the stance is the range table's until tn_scenario_prepare balances it */
    memcpy(sc->start_dof, sc->model.dof_start, sizeof sc->start_dof);
    memcpy(sc->control.stand_target, sc->start_dof, sizeof sc->start_dof);
    memcpy(sc->control.target, sc->start_dof, sizeof sc->start_dof);
done:
    tni_yaml_free(&f);
    return st;
}

tn_status tn_keyframe_load(tn_control *c, const tn_model *m, const char *path, tn_error *err)
{
    static const char *const keys[] = {"keyframe", "damage", "comment", NULL};
    static const char *const dkeys[] = {"kp", "target", NULL};
    tni_yfile f;
    const tni_ynode *k, *d;
    tn_control out = *c;
    tn_status st;
    if ((st = tni_yaml_load(&f, path, err)))
        return st;
    if ((st = tni_yaml_map(&f, f.root, keys, err)) ||
        (st = tni_yaml_need(&f, f.root, "keyframe", &k, err)) || (st = tni_yaml_map(&f, k, NULL, err)))
        goto done;
    for (d = k->child; d; d = d->next) {
        int j = tn_model_dof_index(m, d->key);
        double target;
        if (j < 0) {
            st = tni_yaml_key_error(&f, d, err, "the body has no DOF '%s'", d->key);
            goto done;
        }
        if ((st = tni_yaml_map(&f, d, dkeys, err)) ||
            (st = tni_yaml_key_nonnegative(&f, d, "kp", 1, &out.kp[j], err)) ||
            (st = tni_yaml_key_number(&f, d, "target", 1, &target, err)))
            goto done;
        out.target[j] = target * tn_model_dof_unit(m, j);
    }
    *c = out;
done:
    tni_yaml_free(&f);
    return st;
}
