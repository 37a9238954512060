/* The falling fitness (tentou/fitness.h): genome <-> reflex control, per-worker episodes, and
 * the fingerprint that ties a GA checkpoint to its scenario. */
#include "tentou/fitness.h"
#include "sim/lanes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct tn_fitness {
    const tn_scenario *sc;  /* borrowed, read only */
    int workers;
    int ngene;
    tn_state **state;       /* (workers) */
    tn_damage *damage;      /* (workers) */
    tn_control *control;    /* (workers): the scenario's control, kp/target rewritten per call */
    int width;              /* episodes side by side: 8, 4 (the lanes) or 1 (one by one) */
    void **lanes;           /* (workers) lane states when width > 1, else NULL */
    int whole_width;        /* 1: the lanes never hand a batch's last episodes to narrower
                               ones (tn_fitness_narrow_tail) */
    double lo[2 * TN_MAX_DOFS], hi[2 * TN_MAX_DOFS];
    unsigned char logs[2 * TN_MAX_DOFS];
    double center[2 * TN_MAX_DOFS]; /* the stance's genome: the scenario's kp and targets */
};

int tn_fitness_ngene(const tn_scenario *sc)
{
    return 2 * sc->model.ndof;
}

tn_status tn_fitness_bounds(const tn_scenario *sc, double *lo, double *hi,
                            unsigned char *log_scale, tn_error *err)
{
    const tn_model *m = &sc->model;
    double kmin = sc->reflex_kp_range[0], kmax = sc->reflex_kp_range[1];
    int j;
    if (!(kmin > 0.0) || !(kmax >= kmin) || !isfinite(kmax))
        return tn_error_set(err, TN_ERR_ARG, sc->path, 0, 0,
                            "the reflex kp range [%g, %g] is not 0 < min <= max (the GA searches "
                            "kp on a log scale)", kmin, kmax);
    for (j = 0; j < m->ndof; j++) {
        if (!(m->dof_range[j][0] <= m->dof_range[j][1]))
            return tn_error_set(err, TN_ERR_ARG, sc->path, 0, 0,
                                "DOF '%s' has a reversed range", m->dof_name[j]);
        lo[j] = kmin;
        hi[j] = kmax;
        log_scale[j] = 1;
        lo[m->ndof + j] = m->dof_range[j][0];
        hi[m->ndof + j] = m->dof_range[j][1];
        log_scale[m->ndof + j] = 0;
    }
    return TN_OK;
}

void tn_fitness_control(const tn_scenario *sc, const double *genes, tn_control *c)
{
    int j, n = sc->model.ndof;
    *c = sc->control;
    for (j = 0; j < n; j++) {
        c->kp[j] = genes[j];
        c->target[j] = genes[n + j];
        c->target_vel[j] = 0.0;
    }
}

void tn_fitness_genes(const tn_scenario *sc, const tn_control *c, double *genes)
{
    int j, n = sc->model.ndof;
    for (j = 0; j < n; j++) {
        genes[j] = c->kp[j];
        genes[n + j] = c->target[j];
    }
}

static void free_lanes(tn_fitness *f)
{
    int w;
    if (f->lanes)
        for (w = 0; w < f->workers; w++)
            tni_lanes_free(f->lanes[w]);
    free(f->lanes);
    f->lanes = NULL;
    f->width = 1;
}

tn_status tn_fitness_use_lanes(tn_fitness *f, int most, tn_error *err)
{
    int w;
    if (!f)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "fitness: none");
    free_lanes(f);
    f->width = tni_lanes_width(f->sc, most);
    if (f->width == 1)
        return TN_OK;
    if (!(f->lanes = calloc((size_t)f->workers, sizeof *f->lanes))) {
        f->width = 1;
        return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "fitness: out of memory");
    }
    for (w = 0; w < f->workers; w++)
        if (!(f->lanes[w] = tni_lanes_new(f->width))) {
            free_lanes(f);
            return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "fitness: out of memory");
        }
    tn_fitness_narrow_tail(f, !f->whole_width);
    return TN_OK;
}

void tn_fitness_narrow_tail(tn_fitness *f, int on)
{
    int w;
    if (!f)
        return;
    f->whole_width = !on;
    for (w = 0; f->lanes && w < f->workers; w++)
        tni_lanes_narrow(f->lanes[w], on);
}

void tn_fitness_free(tn_fitness *f)
{
    int w;
    if (!f)
        return;
    if (f->state)
        for (w = 0; w < f->workers; w++)
            tn_state_free(f->state[w]);
    free(f->state);
    free_lanes(f);
    free(f->damage);
    free(f->control);
    free(f);
}

tn_status tn_fitness_new(tn_fitness **out, const tn_scenario *sc, int workers, tn_error *err)
{
    tn_fitness *f;
    tn_status st;
    int w;
    if (!out || !sc)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "fitness: no scenario");
    *out = NULL;
    if (workers < 1)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "fitness: %d workers (needs >= 1)",
                            workers);
    if (!(f = calloc(1, sizeof *f)))
        return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "fitness: out of memory");
    f->sc = sc;
    f->workers = workers;
    f->ngene = tn_fitness_ngene(sc);
    if ((st = tn_fitness_bounds(sc, f->lo, f->hi, f->logs, err)) != TN_OK) {
        tn_fitness_free(f);
        return st;
    }
    /* a population "near the stance" starts around the scenario's own reflex: its kp and the
     * stance's angles as targets (tn_ga_params.init_spread) */
    tn_fitness_genes(sc, &sc->control, f->center);
    for (w = 0; w < f->ngene; w++)
        f->center[w] = fmin(fmax(f->center[w], f->lo[w]), f->hi[w]);
    f->state = calloc((size_t)workers, sizeof *f->state);
    f->damage = malloc((size_t)workers * sizeof *f->damage);
    f->control = malloc((size_t)workers * sizeof *f->control);
    if (!f->state || !f->damage || !f->control) {
        tn_fitness_free(f);
        return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "fitness: out of memory");
    }
    for (w = 0; w < workers; w++) {
        if (!(f->state[w] = tn_state_new(&sc->model))) {
            tn_fitness_free(f);
            return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "fitness: out of memory");
        }
        f->control[w] = sc->control;
    }
    f->width = 1;
    if ((st = tn_fitness_use_lanes(f, 8, err)) != TN_OK) {
        tn_fitness_free(f);
        return st;
    }
    *out = f;
    return TN_OK;
}

/* the episode of one genome on the given scratch; c starts as the scenario's control */
static tn_status run_genome(const tn_scenario *sc, const double *genes, tn_control *c,
                            tn_state *s, tn_damage *d, tn_frame_fn frame, void *user,
                            tn_episode_end *end)
{
    int j, n = sc->model.ndof;
    tn_status st;
    for (j = 0; j < n; j++) { /* only the genome's part of the control changes */
        c->kp[j] = genes[j];
        c->target[j] = genes[n + j];
        c->target_vel[j] = 0.0;
    }
    if ((st = tn_scenario_start(sc, s, NULL)) != TN_OK)
        return st;
    tn_damage_init(d, &sc->model, sc->head_link);
    return tn_episode_run(sc, c, s, d, frame, user, end);
}

double tn_fitness_eval(const double *genes, int ngene, void *user, int worker)
{
    tn_fitness *f = user;
    tn_damage *d;
    if (!f || worker < 0 || worker >= f->workers || ngene != f->ngene)
        return INFINITY;
    d = &f->damage[worker];
    if (run_genome(f->sc, genes, &f->control[worker], f->state[worker], d, NULL, NULL, NULL) !=
        TN_OK)
        return INFINITY;
    return d->damage;
}

/* ---- many genomes at once: side by side in the lanes when they can run the scenario ---- */

typedef struct genome_list {
    const double *genes;
    int n, ngene, next;
    double *out;
} genome_list;

static int list_take(void *user, double *genes)
{
    genome_list *g = user;
    if (g->next >= g->n)
        return -1;
    memcpy(genes, g->genes + (size_t)g->next * g->ngene, sizeof(double) * (size_t)g->ngene);
    return g->next++;
}

static void list_put(void *user, int ticket, double damage)
{
    ((genome_list *)user)->out[ticket] = damage;
}

static int queue_take(void *user, double *genes)
{
    return tn_ga_queue_take(user, genes);
}

static void queue_put(void *user, int ticket, double damage)
{
    tn_ga_queue_put(user, ticket, damage);
}

void tn_fitness_eval_many(tn_fitness *f, const double *genes, int n, double *out, int worker)
{
    int i;
    if (!f || worker < 0 || worker >= f->workers) { /* as tn_fitness_eval: the worst */
        for (i = 0; i < n; i++)
            out[i] = INFINITY;
    } else if (f->width > 1) {
        genome_list list = {genes, n, f->ngene, 0, out};
        tnl_source src = {list_take, list_put, &list, NULL, NULL, NULL};
        tni_lanes_run(f->width, f->sc, f->lanes[worker], &src);
    } else {
        for (i = 0; i < n; i++)
            out[i] = tn_fitness_eval(genes + (size_t)i * f->ngene, f->ngene, f, worker);
    }
}

long tn_fitness_narrowed(const tn_fitness *f)
{
    long n = 0;
    int w;
    for (w = 0; f && f->lanes && w < f->workers; w++)
        n += tni_lanes_handed(f->lanes[w]);
    return n;
}

int tn_fitness_lanes(const tn_fitness *f)
{
    return f ? f->width : 1;
}

const char *tn_fitness_path(const tn_fitness *f)
{
    return f && f->lanes ? tni_lanes_set_name(f->lanes[0]) : tni_lanes_name(1);
}

static void fitness_many(tn_ga_queue *q, void *user, int worker)
{
    tn_fitness *f = user;
    double genes[2 * TN_MAX_DOFS];
    int ticket;
    tnl_source src = {queue_take, queue_put, q, NULL, NULL, NULL};
    if (worker >= 0 && worker < f->workers) {
        tni_lanes_run(f->width, f->sc, f->lanes[worker], &src);
        return;
    }
    while ((ticket = tn_ga_queue_take(q, genes)) >= 0) /* a worker f has no scratch for */
        tn_ga_queue_put(q, ticket, INFINITY);
}

tn_status tn_fitness_episode(const tn_scenario *sc, const double *genes, tn_state *s,
                             tn_damage *d, tn_frame_fn frame, void *user, tn_episode_end *end)
{
    tn_control c = sc->control;
    return run_genome(sc, genes, &c, s, d, frame, user, end);
}

void tn_fitness_problem(const tn_fitness *f, const tn_ga_params *p, tn_ga_problem *pb)
{
    memset(pb, 0, sizeof *pb);
    pb->ngene = f->ngene;
    pb->lo = f->lo;
    pb->hi = f->hi;
    pb->log_scale = f->logs;
    pb->init_center = f->center;
    pb->fitness = tn_fitness_eval;
    pb->fitness_many = f->width > 1 ? fitness_many : NULL;
    pb->user = (void *)f;
    pb->fingerprint = tn_fitness_fingerprint(f->sc, p);
}

/* ---- fingerprint: field by field, so that struct padding never enters the hash ---- */

#define H(x) (h = tn_ga_hash(h, &(x), sizeof(x)))
#define HN(p, n) (h = tn_ga_hash(h, (p), (size_t)(n) * sizeof *(p)))

static uint64_t hash_string(uint64_t h, const char *s)
{
    return tn_ga_hash(h, s, strlen(s) + 1);
}

/* The geometry of link l: the link's one unrotated box where it has one (or zeros where it
 * has none), as models were hashed before the geometry table; else every field of each of its
 * geometries. *g1 is then its box, or -1. */
static uint64_t hash_link_geoms(uint64_t h, const tn_model *m, int l, int *g1)
{
    static const double none[3] = {0, 0, 0};
    int g, n = 0;
    *g1 = -1;
    for (g = 0; g < m->ngeom; g++)
        if (m->geom_link[g] == l && n++ == 0)
            *g1 = g;
    if (n <= 1 && (n == 0 || (m->geom_type[*g1] == TN_GEOM_BOX && !m->geom_rotated[*g1]))) {
        HN(n ? m->geom_pos[*g1] : none, 3);
        HN(n ? m->geom_size[*g1] : none, 3);
        return h;
    }
    *g1 = -1;
    H(n);
    for (g = 0; g < m->ngeom; g++)
        if (m->geom_link[g] == l) {
            H(m->geom_type[g]);
            HN(m->geom_pos[g], 3);
            HN(m->geom_rot[g], 9);
            HN(m->geom_size[g], 3);
        }
    return h;
}

/* the model, with the scenario's stance in place of its start angles */
static uint64_t hash_model(uint64_t h, const tn_model *m, const double *stance)
{
    int l, g1;
    H(m->floating);
    H(m->nlink);
    H(m->ndof);
    H(m->opt.timestep);
    H(m->opt.integrator);
    HN(m->opt.gravity, 3);
    H(m->opt.floor_enabled);
    H(m->opt.floor_height);
    H(m->opt.floor_stiffness);
    H(m->opt.floor_damping);
    H(m->opt.floor_friction);
    H(m->opt.floor_slip);
    for (l = 0; l < m->nlink; l++) {
        h = hash_string(h, m->link_name[l]);
        H(m->link_parent[l]);
        HN(m->link_offset[l], 3);
        H(m->link_mass[l]);
        HN(m->link_com[l], 3);
        HN(m->link_inertia[l], 6);
        h = hash_link_geoms(h, m, l, &g1);
        H(m->link_damage_weight[l]);
    }
    for (l = 0; l < m->ndof; l++) {
        h = hash_string(h, m->dof_name[l]);
        H(m->dof_link[l]);
        if (m->dof_type[l] != TN_JOINT_REVOLUTE) /* revolute: the fingerprints of before */
            H(m->dof_type[l]);
        H(m->dof_axis[l]);
        if (m->dof_axis[l] == TN_AXIS_TILTED) /* X, Y, Z: the fingerprints of before */
            HN(m->dof_dir[l], 3);
        H(m->dof_sign[l]);
        HN(m->dof_range[l], 2);
        H(stance[l]);
        H(m->dof_damping[l]);
        H(m->dof_limit_stiffness[l]);
        H(m->dof_limit_damping[l]);
        H(m->dof_torque_limit[l]);
    }
    return h;
}

uint64_t tn_fitness_fingerprint(const tn_scenario *sc, const tn_ga_params *p)
{
    uint64_t h = hash_string(TN_GA_HASH_INIT, "tentou falling fitness 1");
    const tn_control *c = &sc->control;
    int i, nd = sc->model.ndof;
    h = hash_model(h, &sc->model, sc->start_dof);
    H(sc->duration);
    H(sc->npush);
    for (i = 0; i < sc->npush; i++) {
        H(sc->push[i].link);
        HN(sc->push[i].point, 3);
        HN(sc->push[i].force, 3);
        H(sc->push[i].start);
        H(sc->push[i].duration);
    }
    H(c->onset);
    HN(c->stand_kp, nd);
    HN(c->stand_kv, nd);
    HN(c->kv, nd);
    H(sc->rest_speed);
    H(sc->rest_time);
    H(sc->head_link);
    HN(sc->feet, 2);
    H(sc->settled);
    HN(sc->start_q, sc->model.nq);
    for (i = 0; i < sc->model.nlink; i++) { /* per link, as before the geometry table */
        static const double none[2 * TN_BOX_CORNERS];
        static const unsigned char loose[TN_BOX_CORNERS];
        int g, g1, k, box;
        hash_link_geoms(0, &sc->model, i, &g1);
        box = g1 >= 0 && sc->model.geom_link[g1] == i;
        k = box ? sc->model.geom_point_adr[g1] : 0;
        HN(box ? sc->start_anchor[k] : none, 2 * TN_BOX_CORNERS);
        HN(box ? sc->start_stuck + k : loose, TN_BOX_CORNERS);
        if (g1 < 0)
            for (g = 0; g < sc->model.ngeom; g++)
                if (sc->model.geom_link[g] == i) {
                    k = sc->model.geom_point_adr[g];
                    HN(sc->start_anchor[k], 2 * sc->model.geom_point_num[g]);
                    HN(sc->start_stuck + k, sc->model.geom_point_num[g]);
                }
    }
    HN(sc->reflex_kp_range, 2);
    if (p) { /* the search, less what a resumed run may change */
        H(p->population);
        H(p->tournament);
        H(p->crossover);
        H(p->sbx_eta);
        H(p->blx_alpha);
        H(p->crossover_prob);
        H(p->mutation_eta);
        H(p->mutation_prob);
        H(p->elites);
        H(p->seed);
        if (p->init_spread != 0.0) /* hashed only when set: earlier runs keep their print */
            H(p->init_spread);
    }
    return h;
}
