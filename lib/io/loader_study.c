/* Study files (schema: docs/study-format.md): the base scenario, the design, the variables
 * and their values, the IMU, the per-fall outputs. */
#include "tentou/loader.h"
#include "tentou/labels.h"
#include "tentou/study.h"
#include "loader_yaml.h"
#include "study_vars.h"
#include "engine/spatial.h"

#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define DEG (TNI_PI / 180.0)

const tni_study_var_info tni_study_vars[TN_VAR_COUNT] = {
    {"", "group", "group", "", "range table (age group) of the joints: its file's name", 1, 0, 0},
    {"body", "sex", "sex", "", "sex of the segment fractions: male or female", 1, 0, 0},
    {"body", "stature", "stature", "m", "body height the segments are scaled to", 0, 0.5, 2.5},
    {"body", "mass", "mass", "kg", "body mass the segments are scaled to", 0, 10, 300},
    {"push", "link", "push_link", "", "link pushed", 1, 0, 0},
    {"push", "magnitude", "push_magnitude", "N", "push force", 0, 0, 10000},
    {"push", "azimuth", "push_azimuth", "deg",
     "direction of the push force, counterclockwise from forward seen from above (0 forward, "
     "90 left, 180 backward, 270 right)", 0, 0, 360},
    {"push", "height", "push_height", "m", "height of the push point in the pushed link's frame",
     0, -2, 2},
    {"push", "duration", "push_duration", "s", "push duration", 0, 0.001, 2},
    {"", "reflex", "reflex", "",
     "reflex keyframe: none, random (within the ranges), a keyframe file or an evolution folder",
     1, 0, 0},
    {"", "onset", "onset", "s", "reaction onset after the start", 0, 0, 5},
    {"floor", "stiffness", "floor_stiffness", "N/m", "floor stiffness per box corner", 0, 1, 1e7},
    {"floor", "damping", "floor_damping", "N s/m", "floor damping per box corner", 0, 0, 1e5},
    {"floor", "friction", "floor_friction", "", "floor Coulomb friction coefficient", 0, 0, 5},
    {"body", "bmi", "bmi", "kg/m^2",
     "body mass index, mass / stature^2: given (the mass then follows the stature), or that of "
     "the stature and mass", 0, 10, 60},
};

const char *tn_study_var_name(tn_study_var_id id)
{
    return id >= 0 && id < TN_VAR_COUNT ? tni_study_vars[id].column : "?";
}

int tn_study_var_is_text(tn_study_var_id id)
{
    return id >= 0 && id < TN_VAR_COUNT && tni_study_vars[id].text;
}

int tn_study_outputs(const tn_study *st, long i)
{
    int k;
    if (st->nkeep == 0)
        return st->outputs;
    for (k = 0; k < st->nkeep; k++)
        if (st->keep[k] == i)
            return st->outputs;
    return 0;
}

tn_study *tn_study_new(void)
{
    return calloc(1, sizeof(tn_study));
}

void tn_study_free(tn_study *st)
{
    free(st);
}

/* path resolved against the folder of the file that names it */
static void resolve(const char *base, const char *rel, char *out, size_t size)
{
    const char *slash = strrchr(base, '/');
    if (rel[0] == '/' || !slash)
        snprintf(out, size, "%s", rel);
    else
        snprintf(out, size, "%.*s/%s", (int)(slash - base), base, rel);
}

/* the first n bytes of s into out (size > 0), cut to fit */
static void copy_cut(char *out, size_t size, const char *s, size_t n)
{
    if (n >= size)
        n = size - 1;
    memmove(out, s, n);
    out[n] = '\0';
}

/* a file's name without its folder and its .yaml */
static void short_name(const char *path, char *out, size_t size)
{
    const char *b = strrchr(path, '/');
    size_t n;
    b = b && b[1] ? b + 1 : path; /* a folder given with a trailing slash keeps it */
    n = strlen(b);
    if (n > 5 && !strcmp(b + n - 5, ".yaml"))
        n -= 5;
    copy_cut(out, size, b, n);
}

typedef struct loader {
    tn_study *st;
    const tni_yfile *f;
    tn_error *err;
} loader;

/* a text level: the string (resolved when a path), its label; its index into *out */
static tn_status add_text(loader *L, const tni_ynode *n, tn_study_var_id id, const char *s,
                          double *out)
{
    tn_study *st = L->st;
    int k = st->ntext;
    char *t;
    if (k == TN_STUDY_MAX_TEXT)
        return tni_yaml_error(L->f, n, L->err, "a study holds at most %d text values",
                              TN_STUDY_MAX_TEXT);
    t = st->text[k];
    copy_cut(st->text_label[k], sizeof st->text_label[k], s, strlen(s));
    if (id == TN_VAR_GROUP) {
        resolve(L->f->path, s, t, TN_PATH_MAX);
        short_name(t, st->text_label[k], sizeof st->text_label[k]);
    } else if (id == TN_VAR_REFLEX && strcmp(s, "none") && strcmp(s, "random")) {
        struct stat sb;
        char file[TN_PATH_MAX + 16];
        tn_status e;
        resolve(L->f->path, s, t, TN_PATH_MAX);
        short_name(t, st->text_label[k], sizeof st->text_label[k]);
        if (stat(t, &sb) == 0 && S_ISDIR(sb.st_mode)) { /* an evolution folder: its best */
            snprintf(file, sizeof file, "%s/best.yaml", t);
            copy_cut(t, TN_PATH_MAX, file, strlen(file));
        }
        { /* loaded once here to check it; each fall loads it over its own stance */
            tn_control scratch = st->base.control;
            if ((e = tn_keyframe_load(&scratch, &st->base.model, t, L->err)))
                return e;
        }
        st->reflex_kind[k] = TN_REFLEX_KEYFRAME;
    } else {
        copy_cut(t, TN_PATH_MAX, s, strlen(s));
        if (id == TN_VAR_REFLEX)
            st->reflex_kind[k] = strcmp(s, "none") ? TN_REFLEX_RANDOM : TN_REFLEX_NONE;
    }
    if (id == TN_VAR_SEX && strcmp(s, "male") && strcmp(s, "female"))
        return tni_yaml_error(L->f, n, L->err, "sex must be male or female, not '%s'", s);
    if (id == TN_VAR_PUSH_LINK && tn_model_link_index(&st->base.model, s) < 0)
        return tni_yaml_error(L->f, n, L->err, "the body has no link '%s'", s);
    if (id == TN_VAR_GROUP) { /* the table must fit the body */
        tn_model *m = malloc(sizeof *m);
        tn_status e;
        if (!m)
            return tn_error_set(L->err, TN_ERR_NOMEM, L->f->path, 0, 0, "out of memory");
        e = tn_model_load(m, L->st->base.body_path, t, L->err);
        free(m);
        if (e)
            return e;
    }
    st->ntext++;
    *out = k;
    return TN_OK;
}

/* one level of variable id from a scalar node */
static tn_status one_level(loader *L, const tni_ynode *n, tn_study_var_id id, double *out)
{
    const tni_study_var_info *info = &tni_study_vars[id];
    tn_status e;
    if (info->text) {
        const char *s;
        if ((e = tni_yaml_string(L->f, n, &s, L->err)))
            return e;
        return add_text(L, n, id, s, out);
    }
    if ((e = tni_yaml_number(L->f, n, out, L->err)))
        return e;
    if (*out < info->min || *out > info->max)
        return tni_yaml_error(L->f, n, L->err, "%s %g %s is outside [%g, %g]", info->column, *out,
                              info->unit, info->min, info->max);
    return TN_OK;
}

static tn_status add_level(loader *L, const tni_ynode *n, tn_study_var *v, double x)
{
    if (v->nlevel == TN_STUDY_MAX_LEVELS)
        return tni_yaml_error(L->f, n, L->err, "at most %d values per variable",
                              TN_STUDY_MAX_LEVELS);
    v->level[v->nlevel++] = x;
    return TN_OK;
}

/* {from, to, step}: the levels from + k step up to to */
static tn_status read_range(loader *L, const tni_ynode *n, tn_study_var_id id, tn_study_var *v)
{
    const tni_study_var_info *info = &tni_study_vars[id];
    double from, to, step;
    long k, count;
    tn_status e;
    if ((e = tni_yaml_key_number(L->f, n, "from", 1, &from, L->err)) ||
        (e = tni_yaml_key_number(L->f, n, "to", 1, &to, L->err)) ||
        (e = tni_yaml_key_positive(L->f, n, "step", 1, &step, L->err)))
        return e;
    if (to < from)
        return tni_yaml_error(L->f, n, L->err, "a range needs from <= to");
    if (from < info->min || to > info->max)
        return tni_yaml_error(L->f, n, L->err, "%s range [%g, %g] %s leaves [%g, %g]",
                              info->column, from, to, info->unit, info->min, info->max);
    count = (long)((to - from) / step + 1e-9) + 1;
    if (count > TN_STUDY_MAX_LEVELS)
        return tni_yaml_error(L->f, n, L->err, "a range of %ld values (at most %d)", count,
                              TN_STUDY_MAX_LEVELS);
    for (k = 0; k < count; k++)
        v->level[k] = from + (double)k * step;
    v->nlevel = (int)count;
    return TN_OK;
}

/* {uniform: [a, b]} or {normal: [mean, sd], within: [lo, hi]} */
static tn_status read_distribution(loader *L, const tni_ynode *n, tn_study_var_id id,
                                   tn_study_var *v)
{
    const tni_study_var_info *info = &tni_study_vars[id];
    const tni_ynode *u = tni_yaml_get(n, "uniform"), *g = tni_yaml_get(n, "normal"), *w;
    double p[2];
    tn_status e;
    if (info->text)
        return tni_yaml_error(L->f, n, L->err, "%s is a text variable: give a list of values",
                              info->column);
    if (u) {
        static const char *const keys[] = {"uniform", NULL};
        if ((e = tni_yaml_map(L->f, n, keys, L->err)) ||
            (e = tni_yaml_vector(L->f, u, 2, p, L->err)))
            return e;
        if (!(p[0] < p[1]) || p[0] < info->min || p[1] > info->max)
            return tni_yaml_error(L->f, u, L->err, "uniform [a, b] needs a < b inside [%g, %g] %s",
                                  info->min, info->max, info->unit);
        v->form = TN_FORM_UNIFORM;
        v->a = v->lo = p[0];
        v->b = v->hi = p[1];
        return TN_OK;
    }
    {
        static const char *const keys[] = {"normal", "within", NULL};
        if ((e = tni_yaml_map(L->f, n, keys, L->err)) ||
            (e = tni_yaml_need(L->f, n, "normal", &g, L->err)) ||
            (e = tni_yaml_vector(L->f, g, 2, p, L->err)))
            return e;
    }
    if (!(p[1] > 0))
        return tni_yaml_error(L->f, g, L->err, "normal [mean, sd] needs sd > 0");
    v->form = TN_FORM_NORMAL;
    v->a = p[0];
    v->b = p[1];
    v->lo = info->min;
    v->hi = info->max;
    if ((w = tni_yaml_get(n, "within"))) {
        double r[2];
        if ((e = tni_yaml_vector(L->f, w, 2, r, L->err)))
            return e;
        if (!(r[0] < r[1]) || r[0] < info->min || r[1] > info->max)
            return tni_yaml_error(L->f, w, L->err,
                                  "within [lo, hi] needs lo < hi inside [%g, %g] %s", info->min,
                                  info->max, info->unit);
        v->lo = r[0];
        v->hi = r[1];
    }
    if (!(v->a >= v->lo && v->a <= v->hi))
        return tni_yaml_error(L->f, g, L->err, "the mean %g lies outside [%g, %g]", v->a, v->lo,
                              v->hi);
    return TN_OK;
}

/* a variable's value: a scalar, a list, a range or a distribution */
static tn_status read_var(loader *L, const tni_ynode *n, tn_study_var_id id)
{
    tn_study *st = L->st;
    tn_study_var *v = &st->var[id];
    tn_status e;
    if (v->form != TN_FORM_BASE)
        return tni_yaml_key_error(L->f, n, L->err, "%s is given twice", tni_study_vars[id].column);
    memset(v, 0, sizeof *v);
    v->form = TN_FORM_LEVELS;
    if (n->kind == TNI_YSCALAR) {
        double x;
        if ((e = one_level(L, n, id, &x)))
            return e;
        return add_level(L, n, v, x);
    }
    if (n->kind == TNI_YSEQ) {
        const tni_ynode *c;
        if (n->n == 0)
            return tni_yaml_error(L->f, n, L->err, "an empty list of values");
        for (c = n->child; c; c = c->next) {
            double x;
            if ((e = one_level(L, c, id, &x)) || (e = add_level(L, c, v, x)))
                return e;
        }
        return TN_OK;
    }
    if (tni_yaml_get(n, "from") || tni_yaml_get(n, "to") || tni_yaml_get(n, "step")) {
        static const char *const keys[] = {"from", "to", "step", NULL};
        if (tni_study_vars[id].text)
            return tni_yaml_error(L->f, n, L->err, "%s is a text variable: give a list of values",
                                  tni_study_vars[id].column);
        if ((e = tni_yaml_map(L->f, n, keys, L->err)))
            return e;
        return read_range(L, n, id, v);
    }
    return read_distribution(L, n, id, v);
}

static tn_status read_variables(loader *L, const tni_ynode *vars)
{
    static const char *const top[] = {"group", "body", "push", "reflex", "onset", "floor", NULL};
    const tni_ynode *c, *k;
    tn_status e;
    int id;
    if ((e = tni_yaml_map(L->f, vars, top, L->err)))
        return e;
    for (c = vars->child; c; c = c->next) {
        int section = !strcmp(c->key, "body") || !strcmp(c->key, "push") ||
                      !strcmp(c->key, "floor");
        if (section && (e = tni_yaml_map(L->f, c, NULL, L->err)))
            return e;
        for (k = section ? c->child : c; k; k = section ? k->next : NULL) {
            for (id = 0; id < TN_VAR_COUNT; id++)
                if (!strcmp(tni_study_vars[id].section, section ? c->key : "") &&
                    !strcmp(tni_study_vars[id].key, k->key))
                    break;
            if (id == TN_VAR_COUNT)
                return tni_yaml_key_error(L->f, k, L->err, "unknown variable '%s' in %s", k->key,
                                          c->key);
            if ((e = read_var(L, k, (tn_study_var_id)id)))
                return e;
            L->st->order[L->st->nvar++] = id;
        }
    }
    return TN_OK;
}

static tn_status read_imu(loader *L, const tni_ynode *n)
{
    static const char *const keys[] = {"rate", "sites", "noise", NULL};
    static const char *const skeys[] = {"name", "link", "offset", "rotation", NULL};
    static const char *const nkeys[] = {"accel", "gyro", "accel_bias", "gyro_bias", "seed", NULL};
    tn_study *st = L->st;
    tn_imu_config *c = &st->imu;
    const tni_ynode *sites, *s, *v;
    tn_status e;
    if ((e = tni_yaml_map(L->f, n, keys, L->err)) ||
        (e = tni_yaml_key_positive(L->f, n, "rate", 1, &c->rate, L->err)) ||
        (e = tni_yaml_need(L->f, n, "sites", &sites, L->err)) ||
        (e = tni_yaml_seq(L->f, sites, L->err)))
        return e;
    if (c->rate < 10 || c->rate * st->base.model.opt.timestep > 1.0 + 1e-9)
        return tni_yaml_key_error(L->f, tni_yaml_get(n, "rate"), L->err,
                                  "rate %g Hz must lie in [10, %g] (the physics rate)", c->rate,
                                  1.0 / st->base.model.opt.timestep);
    if (sites->n < 1 || sites->n > TN_IMU_MAX_SITES)
        return tni_yaml_error(L->f, sites, L->err, "an IMU has 1 to %d sites", TN_IMU_MAX_SITES);
    for (s = sites->child; s; s = s->next) {
        tn_imu_site *site = &c->site[c->nsite];
        const char *link;
        double rot[3] = {0, 0, 0};
        int i;
        if ((e = tni_yaml_map(L->f, s, skeys, L->err)) ||
            (e = tni_yaml_key_name(L->f, s, "name", 1, site->name, sizeof site->name, L->err)) ||
            (e = tni_yaml_key_string(L->f, s, "link", 1, &link, L->err)) ||
            (e = tni_yaml_key_vec3(L->f, s, "offset", 0, site->offset, L->err)) ||
            (e = tni_yaml_key_vec3(L->f, s, "rotation", 0, rot, L->err)))
            return e;
        for (i = 0; i < c->nsite; i++)
            if (!strcmp(c->site[i].name, site->name))
                return tni_yaml_error(L->f, s, L->err, "two sites are named '%s'", site->name);
        if ((site->link = tn_model_link_index(&st->base.model, link)) < 0)
            return tni_yaml_key_error(L->f, tni_yaml_get(s, "link"), L->err,
                                      "the body has no link '%s'", link);
        tn_imu_mounting(rot[0] * DEG, rot[1] * DEG, rot[2] * DEG, site->rot);
        c->nsite++;
    }
    st->noise.seed = st->seed;
    if ((v = tni_yaml_get(n, "noise"))) {
        long seed = (long)st->seed;
        if ((e = tni_yaml_map(L->f, v, nkeys, L->err)) ||
            (e = tni_yaml_key_nonnegative(L->f, v, "accel", 0, &st->noise.accel_sd, L->err)) ||
            (e = tni_yaml_key_nonnegative(L->f, v, "gyro", 0, &st->noise.gyro_sd, L->err)) ||
            (e = tni_yaml_key_nonnegative(L->f, v, "accel_bias", 0, &st->noise.accel_bias_sd,
                                          L->err)) ||
            (e = tni_yaml_key_nonnegative(L->f, v, "gyro_bias", 0, &st->noise.gyro_bias_sd,
                                          L->err)) ||
            (e = tni_yaml_key_integer(L->f, v, "seed", 0, &seed, L->err)))
            return e;
        st->noise.seed = (uint64_t)seed;
    }
    st->has_imu = 1;
    return TN_OK;
}

/* outputs: a list of files for every fall, or {files: [...], falls: [indices]} */
static tn_status read_outputs(loader *L, const tni_ynode *n)
{
    static const char *const names[] = {"trajectory", "report", "bvh", "filmstrip", "video",
                                        NULL};
    static const char *const keys[] = {"files", "falls", NULL};
    const tni_ynode *c;
    tn_status e;
    if (n->kind == TNI_YMAP) {
        const tni_ynode *falls;
        if ((e = tni_yaml_map(L->f, n, keys, L->err)) ||
            (e = tni_yaml_need(L->f, n, "files", &c, L->err)) || (e = read_outputs(L, c)))
            return e;
        if ((falls = tni_yaml_get(n, "falls"))) {
            if ((e = tni_yaml_seq(L->f, falls, L->err)))
                return e;
            if (falls->n > TN_STUDY_MAX_KEEP)
                return tni_yaml_error(L->f, falls, L->err, "at most %d falls", TN_STUDY_MAX_KEEP);
            for (c = falls->child; c; c = c->next) {
                long i;
                if ((e = tni_yaml_integer(L->f, c, &i, L->err)))
                    return e;
                if (i < 0 || i >= L->st->samples)
                    return tni_yaml_error(L->f, c, L->err, "fall %ld is not in [0, %ld]", i,
                                          L->st->samples - 1);
                L->st->keep[L->st->nkeep++] = i;
            }
        }
        return TN_OK;
    }
    if ((e = tni_yaml_seq(L->f, n, L->err)))
        return e;
    for (c = n->child; c; c = c->next) {
        int k;
        if ((e = tni_yaml_enum(L->f, c, names, &k, L->err)))
            return e;
        L->st->outputs |= 1 << k;
    }
    /* the BVH, the filmstrip and the video are made from the trajectory */
    if (L->st->outputs & (TN_OUT_BVH | TN_OUT_FILMSTRIP | TN_OUT_VIDEO))
        L->st->outputs |= TN_OUT_TRAJECTORY;
    return TN_OK;
}

/* the subject of the base scenario's body file (stature, mass, sex) */
static tn_status base_subject(loader *L)
{
    static const char *const sexes[] = {"male", "female", NULL};
    tn_study *st = L->st;
    tni_yfile b;
    tn_status e;
    if ((e = tni_yaml_load(&b, st->base.body_path, L->err)))
        return e;
    if (!(e = tni_yaml_key_positive(&b, b.root, "stature", 1, &st->base_size.stature, L->err)) &&
        !(e = tni_yaml_key_positive(&b, b.root, "mass", 1, &st->base_size.mass, L->err)))
        e = tni_yaml_key_enum(&b, b.root, "sex", 1, sexes, &st->base_size.sex, L->err);
    tni_yaml_free(&b);
    return e;
}

/* the base scenario's value of every variable the study does not name: one level */
static tn_status base_values(loader *L, const tni_ynode *at)
{
    static const char *const sexes[] = {"male", "female"};
    tn_study *st = L->st;
    const tn_scenario *sc = &st->base;
    const tn_push *p = &sc->push[0];
    double base[TN_VAR_COUNT];
    tn_status e;
    int id;
    memset(base, 0, sizeof base);
    base[TN_VAR_STATURE] = st->base_size.stature;
    base[TN_VAR_MASS] = st->base_size.mass;
    base[TN_VAR_BMI] = st->base_size.mass / (st->base_size.stature * st->base_size.stature);
    if (sc->npush > 0) {
        base[TN_VAR_PUSH_MAGNITUDE] = sqrt(p->force[0] * p->force[0] + p->force[1] * p->force[1]);
        base[TN_VAR_PUSH_AZIMUTH] = atan2(p->force[1], p->force[0]) / DEG;
        if (base[TN_VAR_PUSH_AZIMUTH] < 0)
            base[TN_VAR_PUSH_AZIMUTH] += 360.0;
        base[TN_VAR_PUSH_HEIGHT] = p->point[2];
        base[TN_VAR_PUSH_DURATION] = p->duration;
    } else if (st->var[TN_VAR_PUSH_MAGNITUDE].form != TN_FORM_BASE) {
        return tni_yaml_error(L->f, at, L->err,
                              "the base scenario has no push for the push variables to vary");
    }
    base[TN_VAR_ONSET] = sc->control.onset;
    base[TN_VAR_FLOOR_STIFFNESS] = sc->model.opt.floor_stiffness;
    base[TN_VAR_FLOOR_DAMPING] = sc->model.opt.floor_damping;
    base[TN_VAR_FLOOR_FRICTION] = sc->model.opt.floor_friction;
    for (id = 0; id < TN_VAR_COUNT; id++) {
        tn_study_var *v = &st->var[id];
        if (v->form != TN_FORM_BASE)
            continue;
        if (tni_study_vars[id].text) {
            const char *s = id == TN_VAR_GROUP ? sc->ranges_path
                          : id == TN_VAR_SEX ? sexes[st->base_size.sex]
                          : id == TN_VAR_PUSH_LINK ? sc->model.link_name[sc->npush ? p->link : 0]
                          : "none";
            int k = st->ntext;
            if (k == TN_STUDY_MAX_TEXT)
                return tni_yaml_error(L->f, at, L->err, "too many text values");
            copy_cut(st->text[k], TN_PATH_MAX, s, strlen(s));
            short_name(s, st->text_label[k], sizeof st->text_label[k]);
            if (id == TN_VAR_GROUP && !s[0])
                copy_cut(st->text_label[k], sizeof st->text_label[k], "body", 4);
            st->ntext++;
            base[id] = k;
        }
        v->form = TN_FORM_LEVELS;
        v->nlevel = 1;
        v->level[0] = base[id];
    }
    (void)e;
    return TN_OK;
}

/* the smallest and largest value variable v can take (its base value a single level) */
static void var_bounds(const tn_study_var *v, double *lo, double *hi)
{
    int k;
    if (v->form == TN_FORM_UNIFORM) {
        *lo = v->a;
        *hi = v->b;
    } else if (v->form == TN_FORM_NORMAL) {
        *lo = v->lo;
        *hi = v->hi;
    } else {
        *lo = *hi = v->level[0];
        for (k = 1; k < v->nlevel; k++) {
            *lo = v->level[k] < *lo ? v->level[k] : *lo;
            *hi = v->level[k] > *hi ? v->level[k] : *hi;
        }
    }
}

/* body.bmi given: not with body.mass, and every mass it gives for the statures in range */
static tn_status mass_from_bmi(loader *L, const tni_ynode *vars)
{
    tn_study *st = L->st;
    const tni_ynode *body = tni_yaml_get(vars, "body");
    const tni_ynode *bmi = body ? tni_yaml_get(body, "bmi") : NULL;
    const tni_study_var_info *mass = &tni_study_vars[TN_VAR_MASS];
    double s_lo, s_hi, b_lo, b_hi;
    if (!bmi)
        return TN_OK;
    if (tni_yaml_get(body, "mass"))
        return tni_yaml_key_error(L->f, bmi, L->err,
                                  "give body mass or bmi, not both (with bmi the mass is bmi x "
                                  "stature^2)");
    var_bounds(&st->var[TN_VAR_STATURE], &s_lo, &s_hi);
    var_bounds(&st->var[TN_VAR_BMI], &b_lo, &b_hi);
    if (b_lo * s_lo * s_lo < mass->min || b_hi * s_hi * s_hi > mass->max)
        return tni_yaml_key_error(L->f, bmi, L->err,
                                  "bmi x stature^2 gives masses of %g to %g kg; the mass must "
                                  "lie in [%g, %g] kg", b_lo * s_lo * s_lo, b_hi * s_hi * s_hi,
                                  mass->min, mass->max);
    st->mass_from_bmi = 1;
    return TN_OK;
}

static tn_status read_study(loader *L, const tni_ynode *r)
{
    static const char *const keys[] = {"scenario", "design", "samples", "seed", "duration",
                                       "variables", "imu", "outputs", "thresholds", NULL};
    static const char *const designs[] = {"grid", "random", "lhs", NULL};
    tn_study *st = L->st;
    const tni_ynode *v;
    const char *text;
    long seed = 1, samples = 0;
    int design = 0, id;
    tn_status e;
    if ((e = tni_yaml_map(L->f, r, keys, L->err)) ||
        (e = tni_yaml_key_string(L->f, r, "scenario", 1, &text, L->err)))
        return e;
    resolve(L->f->path, text, st->scenario_path, sizeof st->scenario_path);
    if ((e = tn_scenario_load(&st->base, st->scenario_path, NULL, L->err)) || (e = base_subject(L)))
        return e;
    if ((e = tni_yaml_key_enum(L->f, r, "design", 1, designs, &design, L->err)) ||
        (e = tni_yaml_key_integer(L->f, r, "seed", 0, &seed, L->err)) ||
        (e = tni_yaml_key_integer(L->f, r, "samples", design != TN_DESIGN_GRID, &samples, L->err)))
        return e;
    st->design = (tn_study_design)design;
    st->seed = (uint64_t)seed;
    st->duration = st->base.duration;
    if ((e = tni_yaml_key_positive(L->f, r, "duration", 0, &st->duration, L->err)))
        return e;
    if (design == TN_DESIGN_GRID && tni_yaml_get(r, "samples"))
        return tni_yaml_key_error(L->f, tni_yaml_get(r, "samples"), L->err,
                                  "a grid has as many falls as its levels' product: no 'samples'");
    if (design != TN_DESIGN_GRID && (samples < 1 || samples > TN_STUDY_MAX_FALLS))
        return tni_yaml_key_error(L->f, tni_yaml_get(r, "samples"), L->err,
                                  "samples must lie in [1, %ld]", TN_STUDY_MAX_FALLS);
    if ((e = tni_yaml_need(L->f, r, "variables", &v, L->err)) || (e = read_variables(L, v)))
        return e;
    if ((e = base_values(L, v)) || (e = mass_from_bmi(L, v)))
        return e;
    if (design == TN_DESIGN_GRID) {
        double n = 1;
        for (id = 0; id < TN_VAR_COUNT; id++) {
            if (st->var[id].form == TN_FORM_UNIFORM || st->var[id].form == TN_FORM_NORMAL)
                return tni_yaml_error(L->f, v, L->err,
                                      "%s has a distribution: a grid needs lists or ranges "
                                      "(use design random or lhs)", tni_study_vars[id].column);
            n *= st->var[id].nlevel;
        }
        if (n > TN_STUDY_MAX_FALLS)
            return tni_yaml_error(L->f, v, L->err, "the grid has %.0f falls (at most %ld)", n,
                                  TN_STUDY_MAX_FALLS);
        samples = (long)n;
    }
    st->samples = samples;
    if ((v = tni_yaml_get(r, "imu")) && (e = read_imu(L, v)))
        return e;
    if ((v = tni_yaml_get(r, "outputs")) && (e = read_outputs(L, v)))
        return e;
    st->lanes = 8;
    st->hip_threshold = TN_FEMUR_FRACTURE_FORCE;
    st->wrist_threshold = TN_RADIUS_FRACTURE_FORCE;
    if ((v = tni_yaml_get(r, "thresholds"))) {
        static const char *const tkeys[] = {"hip", "wrist", NULL};
        if ((e = tni_yaml_map(L->f, v, tkeys, L->err)) ||
            (e = tni_yaml_key_positive(L->f, v, "hip", 0, &st->hip_threshold, L->err)) ||
            (e = tni_yaml_key_positive(L->f, v, "wrist", 0, &st->wrist_threshold, L->err)))
            return e;
    }
    return TN_OK;
}

tn_status tn_study_load(tn_study *st, const char *path, tn_error *err)
{
    tni_yfile f;
    loader L;
    tn_status e;
    memset(st, 0, sizeof *st);
    snprintf(st->path, sizeof st->path, "%s", path);
    if ((e = tni_yaml_load(&f, path, err)))
        return e;
    L.st = st;
    L.f = &f;
    L.err = err;
    e = read_study(&L, f.root);
    tni_yaml_free(&f);
    if (!e)
        tn_error_clear(err);
    return e;
}
