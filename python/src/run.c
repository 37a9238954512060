/* Whole runs: one fall with its trajectory, an evolution, and the genome helpers. */
#include "core.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static tnp_scenario *scenario_arg(PyObject *o)
{
    if (!PyObject_TypeCheck(o, &tnp_scenario_type)) {
        PyErr_SetString(PyExc_TypeError, "needs a Scenario");
        return NULL;
    }
    return (tnp_scenario *)o;
}

/* ---- fall: the episode of tentou fall, its frames kept in memory ---- */

typedef struct frames {
    double *time, *q, *pos; /* (n), (n x nq), (n x nlink x 3) */
    long n, cap;
    int nq, nlink, nomem;
} frames;

static int grow(double **a, long cap, long width)
{
    double *p = realloc(*a, sizeof(double) * (size_t)cap * (size_t)width);
    if (!p)
        return -1;
    *a = p;
    return 0;
}

static int keep_frame(const tn_model *m, const tn_state *s, void *user)
{
    frames *f = user;
    int l;
    if (f->n == f->cap) {
        long cap = f->cap ? 2 * f->cap : 256;
        if (grow(&f->time, cap, 1) || grow(&f->q, cap, f->nq) || grow(&f->pos, cap, 3L * f->nlink)) {
            f->nomem = 1;
            return 1;
        }
        f->cap = cap;
    }
    f->time[f->n] = s->time;
    memcpy(f->q + f->n * f->nq, s->q, sizeof(double) * (size_t)m->nq);
    for (l = 0; l < m->nlink; l++)
        memcpy(f->pos + (f->n * f->nlink + l) * 3, s->link_pos[l], sizeof(double) * 3);
    f->n++;
    return 0;
}

static PyObject *doubles_bytes(const double *a, long n)
{
    return PyBytes_FromStringAndSize((const char *)a, (Py_ssize_t)(sizeof(double) * (size_t)n));
}

PyObject *tnp_fall(PyObject *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {"scenario", "control", NULL};
    PyObject *so, *co = Py_None, *state = NULL, *damage = NULL, *model = NULL, *out = NULL;
    tnp_scenario *sco;
    const tn_control *c = NULL;
    tn_episode_end end = TN_END_DURATION;
    tn_status st = TN_OK;
    tn_error err;
    frames f;
    (void)self;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O|O", names, &so, &co) || !(sco = scenario_arg(so)))
        return NULL;
    if (co != Py_None) {
        if (!PyObject_TypeCheck(co, &tnp_control_type) ||
            ((tnp_control *)co)->model->m->ndof != sco->sc->model.ndof)
            return PyErr_Format(PyExc_TypeError, "control must be a Control of this scenario");
        c = &((tnp_control *)co)->c;
    }
    memset(&f, 0, sizeof f);
    f.nq = sco->sc->model.nq;
    f.nlink = sco->sc->model.nlink;
    if (!(model = tnp_model_borrow(&sco->sc->model, so)) ||
        !(state = PyObject_CallFunctionObjArgs((PyObject *)&tnp_state_type, model, NULL)) ||
        !(damage = PyObject_CallFunction((PyObject *)&tnp_damage_type, "Oi", model,
                                         sco->sc->head_link)))
        goto out;
    tn_error_clear(&err);
    Py_BEGIN_ALLOW_THREADS
    st = tn_scenario_start(sco->sc, ((tnp_state *)state)->s, &err);
    if (st == TN_OK)
        st = tn_episode_run(sco->sc, c, ((tnp_state *)state)->s, ((tnp_damage *)damage)->d,
                            keep_frame, &f, &end);
    Py_END_ALLOW_THREADS
    if (f.nomem) {
        PyErr_NoMemory();
        goto out;
    }
    if (st == TN_ERR_NONFINITE) {
        tn_error_set(&err, st, sco->sc->path, 0, 0, "the simulation became non-finite at t = "
                     "%.6g s (try a smaller timestep or softer gains)", ((tnp_state *)state)->s->time);
        tnp_raise(&err);
        goto out;
    }
    if (st != TN_OK) {
        tnp_raise(&err);
        goto out;
    }
    out = Py_BuildValue("(iOOlNNN)", (int)end, state, damage, f.n, doubles_bytes(f.time, f.n),
                        doubles_bytes(f.q, f.n * f.nq), doubles_bytes(f.pos, f.n * f.nlink * 3));
out:
    free(f.time);
    free(f.q);
    free(f.pos);
    Py_XDECREF(model);
    Py_XDECREF(state);
    Py_XDECREF(damage);
    return out;
}

/* ---- evolve: the GA of tentou evolve, progress reported to Python ---- */

typedef struct evolve_ctx {
    tn_ga *ga;
    PyObject *rows;     /* list of progress tuples */
    PyObject *callback; /* or NULL */
    PyObject *initial;  /* generation 0's best: (fitness, genes bytes), or NULL */
    int ngene, failed;  /* failed: a Python exception is pending */
} evolve_ctx;

static int on_generation(const tn_ga_progress *g, void *user)
{
    evolve_ctx *x = user;
    PyGILState_STATE gil = PyGILState_Ensure();
    PyObject *row = Py_BuildValue("(iddddlddi)", g->generation, g->best, g->mean, g->worst, g->std,
                                  g->evaluations, g->seconds, g->best_ever, g->invalid);
    int stop = 0;
    if (!row || PyList_Append(x->rows, row) < 0)
        stop = 1;
    if (!stop && g->generation == 0 && !x->initial) {
        double genes[TN_GA_MAX_GENES];
        double fit = tn_ga_best(x->ga, genes);
        if (!(x->initial = Py_BuildValue("(dN)", fit, doubles_bytes(genes, x->ngene))))
            stop = 1;
    }
    if (!stop && x->callback) {
        PyObject *r = PyObject_CallFunctionObjArgs(x->callback, row, NULL);
        if (!r)
            stop = 1;
        else if (PyObject_IsTrue(r))
            stop = 2;
        Py_XDECREF(r);
    }
    if (!stop && PyErr_CheckSignals() < 0) /* Ctrl-C: stop at this generation, resumable */
        stop = 1;
    Py_XDECREF(row);
    if (stop == 1)
        x->failed = 1;
    PyGILState_Release(gil);
    return stop;
}

static int param_int(PyObject *params, const char *key, int *out)
{
    PyObject *v = PyDict_GetItemString(params, key);
    long n;
    if (!v || v == Py_None)
        return 0;
    n = PyLong_AsLong(v);
    if (n == -1 && PyErr_Occurred())
        return -1;
    if (n < INT_MIN || n > INT_MAX)
        return PyErr_Format(PyExc_ValueError, "%s: %ld is out of range", key, n), -1;
    *out = (int)n;
    return 0;
}

static int param_double(PyObject *params, const char *key, double *out)
{
    PyObject *v = PyDict_GetItemString(params, key);
    double d;
    if (!v || v == Py_None)
        return 0;
    d = PyFloat_AsDouble(v);
    if (d == -1.0 && PyErr_Occurred())
        return -1;
    *out = d;
    return 0;
}

/* GA parameters: the defaults (threads 0: every core, as tentou evolve), the file, the dict */
static int read_params(PyObject *params, const char *ga_file, tn_ga_params *p)
{
    PyObject *v;
    tn_error err;
    tn_ga_params_default(p);
    p->threads = 0;
    tn_error_clear(&err);
    if (ga_file && tn_ga_params_load(p, ga_file, &err) != TN_OK)
        return tnp_raise(&err), -1;
    if (param_int(params, "population", &p->population) ||
        param_int(params, "generations", &p->generations) ||
        param_int(params, "tournament", &p->tournament) ||
        param_double(params, "sbx_eta", &p->sbx_eta) ||
        param_double(params, "blx_alpha", &p->blx_alpha) ||
        param_double(params, "crossover_prob", &p->crossover_prob) ||
        param_double(params, "mutation_eta", &p->mutation_eta) ||
        param_double(params, "mutation_prob", &p->mutation_prob) ||
        param_int(params, "elites", &p->elites) || param_int(params, "threads", &p->threads))
        return -1;
    if ((v = PyDict_GetItemString(params, "crossover")) && v != Py_None) {
        const char *s = PyUnicode_AsUTF8(v);
        if (!s)
            return -1;
        if (strcmp(s, "sbx") && strcmp(s, "blx"))
            return PyErr_Format(PyExc_ValueError, "crossover: '%s' is not sbx or blx", s), -1;
        p->crossover = strcmp(s, "sbx") ? TN_GA_BLX : TN_GA_SBX;
    }
    if ((v = PyDict_GetItemString(params, "seed")) && v != Py_None) {
        unsigned long long s = PyLong_AsUnsignedLongLong(v);
        if (s == (unsigned long long)-1 && PyErr_Occurred())
            return -1;
        p->seed = (uint64_t)s;
    }
    if (p->threads < 0)
        return PyErr_Format(PyExc_ValueError, "threads: %d is negative", p->threads), -1;
    return 0;
}

PyObject *tnp_evolve(PyObject *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {"scenario", "params", "ga_file", "checkpoint", "resume", "callback",
                            NULL};
    PyObject *so, *params, *callback = Py_None, *out = NULL;
    const char *ga_file = NULL, *checkpoint = NULL;
    int resume = 0, workers, rc = TN_OK;
    tnp_scenario *sco;
    tn_ga_params p;
    tn_ga_problem pb;
    tn_ga_run_opts ro;
    tn_fitness *fit = NULL;
    tn_error err;
    evolve_ctx x;
    double best[TN_GA_MAX_GENES], best_fit;
    (void)self;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "OO!|zzpO", names, &so, &PyDict_Type, &params,
                                     &ga_file, &checkpoint, &resume, &callback) ||
        !(sco = scenario_arg(so)) || read_params(params, ga_file, &p))
        return NULL;
    memset(&x, 0, sizeof x);
    if (callback != Py_None) {
        if (!PyCallable_Check(callback))
            return PyErr_Format(PyExc_TypeError, "callback must be callable");
        x.callback = callback;
    }
    workers = p.threads;
    if (workers == 0) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        workers = n < 1 ? 1 : (int)n;
    }
    if (workers > p.population)
        workers = p.population;
    tn_error_clear(&err);
    if (tn_fitness_new(&fit, sco->sc, workers, &err) != TN_OK)
        return tnp_raise(&err);
    tn_fitness_problem(fit, NULL, &pb); /* as tentou evolve: checkpoints are interchangeable */
    if (tn_ga_new(&x.ga, &pb, &p, &err) != TN_OK) {
        tnp_raise(&err);
        goto out;
    }
    if (resume && checkpoint && access(checkpoint, F_OK) == 0 &&
        tn_ga_load(x.ga, checkpoint, &err) != TN_OK) {
        tnp_raise(&err);
        goto out;
    }
    if (!(x.rows = PyList_New(0)))
        goto out;
    x.ngene = pb.ngene;
    if (tn_ga_generation(x.ga) >= 0)
        x.initial = Py_NewRef(Py_None); /* resumed: generation 0 was before */
    memset(&ro, 0, sizeof ro);
    ro.checkpoint = checkpoint;
    ro.callback = on_generation;
    ro.callback_user = &x;
    Py_BEGIN_ALLOW_THREADS
    rc = tn_ga_run(x.ga, &ro, &err);
    Py_END_ALLOW_THREADS
    if (x.failed)
        goto out;
    if (rc != TN_OK && rc != TN_GA_STOPPED) {
        tnp_raise(&err);
        goto out;
    }
    best_fit = tn_ga_best(x.ga, best);
    out = Py_BuildValue("{s:s,s:d,s:N,s:O,s:O,s:i,s:l,s:i,s:i}",
                        "status", rc == TN_OK ? "complete" : "stopped", "best_fitness", best_fit,
                        "best_genes", doubles_bytes(best, pb.ngene), "initial",
                        x.initial ? x.initial : Py_None, "progress", x.rows, "generation",
                        tn_ga_generation(x.ga), "evaluations", tn_ga_evaluations(x.ga),
                        "threads", tn_ga_threads(x.ga), "ngene", pb.ngene);
out:
    Py_XDECREF(x.rows);
    Py_XDECREF(x.initial);
    tn_ga_free(x.ga);
    tn_fitness_free(fit);
    return out;
}

/* ---- genomes <-> controls ---- */

PyObject *tnp_fitness_control(PyObject *self, PyObject *args)
{
    PyObject *so, *genes, *model;
    tnp_scenario *sco;
    tnp_control *c;
    double g[2 * TN_MAX_DOFS];
    (void)self;
    if (!PyArg_ParseTuple(args, "OO", &so, &genes) || !(sco = scenario_arg(so)) ||
        tnp_doubles(genes, g, tn_fitness_ngene(sco->sc), "genes"))
        return NULL;
    if (!(model = tnp_model_borrow(&sco->sc->model, so)))
        return NULL;
    if (!(c = PyObject_New(tnp_control, &tnp_control_type))) {
        Py_DECREF(model);
        return NULL;
    }
    c->model = (tnp_model *)model;
    tn_fitness_control(sco->sc, g, &c->c);
    return (PyObject *)c;
}

PyObject *tnp_fitness_genes(PyObject *self, PyObject *args)
{
    PyObject *so, *co;
    tnp_scenario *sco;
    double g[2 * TN_MAX_DOFS];
    (void)self;
    if (!PyArg_ParseTuple(args, "OO!", &so, &tnp_control_type, &co) || !(sco = scenario_arg(so)))
        return NULL;
    if (((tnp_control *)co)->model->m->ndof != sco->sc->model.ndof)
        return PyErr_Format(PyExc_ValueError, "the control is for another model");
    tn_fitness_genes(sco->sc, &((tnp_control *)co)->c, g);
    return doubles_bytes(g, tn_fitness_ngene(sco->sc));
}

PyObject *tnp_fitness_bounds(PyObject *self, PyObject *args)
{
    PyObject *so;
    tnp_scenario *sco;
    double lo[2 * TN_MAX_DOFS], hi[2 * TN_MAX_DOFS];
    unsigned char logs[2 * TN_MAX_DOFS];
    tn_error err;
    int n;
    (void)self;
    if (!PyArg_ParseTuple(args, "O", &so) || !(sco = scenario_arg(so)))
        return NULL;
    n = tn_fitness_ngene(sco->sc);
    tn_error_clear(&err);
    if (tn_fitness_bounds(sco->sc, lo, hi, logs, &err) != TN_OK)
        return tnp_raise(&err);
    return Py_BuildValue("(NNy#)", doubles_bytes(lo, n), doubles_bytes(hi, n), (const char *)logs,
                         (Py_ssize_t)n);
}
