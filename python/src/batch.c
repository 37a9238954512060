/* Batch: several bodies of one scenario stepped together, for the reinforcement-learning
 * environments (tentou.gym). Each body runs the episode of tn_episode_run one control period
 * at a time -- the scenario's pushes, PD control toward per-body targets and gains, damage
 * recorded after every step, the same early stop at rest and the same duration -- so a body
 * whose targets and gains are the scenario's own goes through exactly the fall of
 * `tentou fall` (the tests compare them bit for bit). The bodies are independent, so they are
 * split over POSIX threads with the GIL released; results never depend on the thread count. */
#include "core.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

enum { BODY_RUNNING = 0, BODY_REST = 1, BODY_DURATION = 2, BODY_NONFINITE = 3 };

typedef struct body {
    tn_state *s;
    tn_damage d;
    tn_control c;
    tn_input in;
    double still;     /* time every link has been slower than the rest speed (s) */
    long k;           /* steps taken */
} body;

typedef struct tnp_batch {
    PyObject_HEAD
    tnp_scenario *scenario; /* strong reference */
    int n, threads;
    body *bodies;
    double quiet_from;      /* the rest test starts after the pushes and the onset */
    long nstep;             /* steps of the whole duration */
    /* per body, handed out as views */
    double *target, *kp, *kv; /* (n x ndof) written into each body's control at every step */
    double *damage, *time;    /* (n) */
    int *status;              /* (n) BODY_* */
} tnp_batch;

/* the fastest link CoM speed (m/s): the rest test of the episode */
static double max_link_speed(const tn_model *m, const tn_state *s)
{
    double top = 0.0;
    int l;
    for (l = 0; l < m->nlink; l++) {
        double c[3], v[3], sp;
        tn_point_world(m, s, l, m->link_com[l], c);
        tn_point_velocity(m, s, l, c, v);
        sp = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        if (sp > top)
            top = sp;
    }
    return sqrt(top);
}

/* up to nsub steps of body i, as the episode takes them */
static void body_run(tnp_batch *b, int i, long nsub)
{
    const tn_scenario *sc = b->scenario->sc;
    const tn_model *m = &sc->model;
    body *y = &b->bodies[i];
    double h = m->opt.timestep;
    int nd = m->ndof;
    long j;
    if (b->status[i] != BODY_RUNNING)
        return;
    memcpy(y->c.target, b->target + (size_t)i * nd, sizeof(double) * (size_t)nd);
    memcpy(y->c.kp, b->kp + (size_t)i * nd, sizeof(double) * (size_t)nd);
    memcpy(y->c.kv, b->kv + (size_t)i * nd, sizeof(double) * (size_t)nd);
    for (j = 0; j < nsub; j++) {
        if (y->k >= b->nstep) {
            b->status[i] = BODY_DURATION;
            break;
        }
        if (tn_step(m, &y->in, y->s) != TN_OK) {
            b->status[i] = BODY_NONFINITE;
            break;
        }
        y->k++;
        tn_damage_record(&y->d, m, y->s);
        if (sc->rest_time > 0 && y->s->time > b->quiet_from) {
            y->still = max_link_speed(m, y->s) < sc->rest_speed ? y->still + h : 0.0;
            if (y->still >= sc->rest_time) {
                b->status[i] = BODY_REST;
                break;
            }
        }
        if (y->k >= b->nstep) {
            b->status[i] = BODY_DURATION;
            break;
        }
    }
    b->damage[i] = y->d.damage;
    b->time[i] = y->s->time;
}

typedef struct job {
    tnp_batch *b;
    int first, last;          /* bodies [first, last) */
    long nsub;
    const unsigned char *skip; /* bodies to leave as they are, or NULL */
} job;

static void *run_job(void *arg)
{
    job *jb = arg;
    int i;
    for (i = jb->first; i < jb->last; i++)
        if (!jb->skip || !jb->skip[i])
            body_run(jb->b, i, jb->nsub);
    return NULL;
}

/* steps every body but the skipped; threads beyond the first are started for this call */
static void batch_run(tnp_batch *b, long nsub, const unsigned char *skip)
{
    job jobs[64];
    pthread_t tid[64];
    int started[64], t, nt = b->threads < b->n ? b->threads : b->n;
    if (nt > 64)
        nt = 64;
    if (nt < 1)
        nt = 1;
    for (t = 0; t < nt; t++) {
        jobs[t].b = b;
        jobs[t].first = (int)((long)b->n * t / nt);
        jobs[t].last = (int)((long)b->n * (t + 1) / nt);
        jobs[t].nsub = nsub;
        jobs[t].skip = skip;
        started[t] = t > 0 && pthread_create(&tid[t], NULL, run_job, &jobs[t]) == 0;
    }
    run_job(&jobs[0]);
    for (t = 1; t < nt; t++) {
        if (started[t])
            pthread_join(tid[t], NULL);
        else
            run_job(&jobs[t]); /* no thread to be had: this one does it */
    }
}

/* ---- the Python type ---- */

static void batch_dealloc(PyObject *self)
{
    tnp_batch *b = (tnp_batch *)self;
    int i;
    if (b->bodies)
        for (i = 0; i < b->n; i++)
            tn_state_free(b->bodies[i].s);
    free(b->bodies);
    free(b->target);
    free(b->kp);
    free(b->kv);
    free(b->damage);
    free(b->time);
    free(b->status);
    Py_XDECREF(b->scenario);
    Py_TYPE(self)->tp_free(self);
}

static PyObject *batch_new(PyTypeObject *type, PyObject *args, PyObject *kw)
{
    static char *names[] = {"scenario", "n", "threads", NULL};
    PyObject *so;
    int n, threads = 1, i;
    tnp_batch *b;
    const tn_scenario *sc;
    size_t nd;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O!i|i", names, &tnp_scenario_type, &so, &n,
                                     &threads))
        return NULL;
    if (n < 1 || n > 4096)
        return PyErr_Format(PyExc_ValueError, "n: %d is not in [1, 4096]", n);
    if (threads < 1 || threads > 64)
        return PyErr_Format(PyExc_ValueError, "threads: %d is not in [1, 64]", threads);
    if (!(b = (tnp_batch *)type->tp_alloc(type, 0)))
        return NULL;
    b->scenario = (tnp_scenario *)Py_NewRef(so);
    sc = b->scenario->sc;
    nd = (size_t)sc->model.ndof;
    b->n = n;
    b->threads = threads;
    b->bodies = calloc((size_t)n, sizeof *b->bodies);
    b->target = calloc((size_t)n * nd + 1, sizeof(double));
    b->kp = calloc((size_t)n * nd + 1, sizeof(double));
    b->kv = calloc((size_t)n * nd + 1, sizeof(double));
    b->damage = calloc((size_t)n, sizeof(double));
    b->time = calloc((size_t)n, sizeof(double));
    b->status = calloc((size_t)n, sizeof(int));
    if (!b->bodies || !b->target || !b->kp || !b->kv || !b->damage || !b->time || !b->status) {
        Py_DECREF(b);
        return PyErr_NoMemory();
    }
    for (i = 0; i < n; i++)
        if (!(b->bodies[i].s = tn_state_new(&sc->model))) {
            Py_DECREF(b);
            return PyErr_NoMemory();
        }
    b->quiet_from = sc->control.onset > 0.0 ? sc->control.onset : 0.0;
    for (i = 0; i < sc->npush; i++)
        if (sc->push[i].start + sc->push[i].duration > b->quiet_from)
            b->quiet_from = sc->push[i].start + sc->push[i].duration;
    b->nstep = (long)(sc->duration / sc->model.opt.timestep + 0.5);
    for (i = 0; i < n; i++)
        b->status[i] = BODY_DURATION; /* until reset */
    return (PyObject *)b;
}

/* reset(i, push_scale=1.0): body i at the scenario's start, its pushes scaled, targets and
 * gains the scenario's */
static PyObject *batch_reset(PyObject *self, PyObject *args)
{
    tnp_batch *b = (tnp_batch *)self;
    const tn_scenario *sc = b->scenario->sc;
    int i, p, nd = sc->model.ndof;
    double scale = 1.0;
    body *y;
    tn_error err;
    if (!PyArg_ParseTuple(args, "i|d", &i, &scale))
        return NULL;
    if (i < 0 || i >= b->n)
        return PyErr_Format(PyExc_IndexError, "body %d is not in [0, %d)", i, b->n);
    y = &b->bodies[i];
    tn_error_clear(&err);
    if (tn_scenario_start(sc, y->s, &err) != TN_OK)
        return tnp_raise(&err);
    tn_damage_init(&y->d, &sc->model, sc->head_link);
    y->c = sc->control;
    tn_input_clear(&y->in);
    y->in.npush = sc->npush;
    memcpy(y->in.push, sc->push, sizeof y->in.push);
    for (p = 0; p < sc->npush; p++) {
        y->in.push[p].force[0] *= scale;
        y->in.push[p].force[1] *= scale;
        y->in.push[p].force[2] *= scale;
    }
    y->in.control = &y->c;
    y->still = 0.0;
    y->k = 0;
    memcpy(b->target + (size_t)i * nd, sc->control.target, sizeof(double) * (size_t)nd);
    memcpy(b->kp + (size_t)i * nd, sc->control.kp, sizeof(double) * (size_t)nd);
    memcpy(b->kv + (size_t)i * nd, sc->control.kv, sizeof(double) * (size_t)nd);
    b->damage[i] = 0.0;
    b->time[i] = y->s->time;
    b->status[i] = BODY_RUNNING;
    Py_RETURN_NONE;
}

/* step(nsub, skip=None): up to nsub physics steps of every running body not in skip (n bytes,
 * non-zero: leave that body as it is) */
static PyObject *batch_step(PyObject *self, PyObject *args)
{
    tnp_batch *b = (tnp_batch *)self;
    PyObject *skip = Py_None;
    Py_buffer view;
    long nsub;
    if (!PyArg_ParseTuple(args, "l|O", &nsub, &skip))
        return NULL;
    if (nsub < 1)
        return PyErr_Format(PyExc_ValueError, "nsub must be >= 1");
    view.buf = NULL;
    if (skip != Py_None) {
        if (PyObject_GetBuffer(skip, &view, PyBUF_C_CONTIGUOUS) < 0)
            return NULL;
        if (view.len != b->n) {
            PyBuffer_Release(&view);
            return PyErr_Format(PyExc_ValueError, "skip needs %d bytes", b->n);
        }
    }
    Py_BEGIN_ALLOW_THREADS
    batch_run(b, nsub, view.buf);
    Py_END_ALLOW_THREADS
    if (skip != Py_None)
        PyBuffer_Release(&view);
    Py_RETURN_NONE;
}

/* observe(out): per body [joint angles, joint rates, root position, root quaternion, root
 * velocity (linear, angular; root frame)] into out (n x (2 ndof + 13), doubles) */
static PyObject *batch_observe(PyObject *self, PyObject *arg)
{
    tnp_batch *b = (tnp_batch *)self;
    const tn_model *m = &b->scenario->sc->model;
    int nd = m->ndof, rq = m->floating ? 7 : 0, rv = m->floating ? 6 : 0, width = 2 * nd + 13, i;
    Py_buffer view;
    if (PyObject_GetBuffer(arg, &view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | PyBUF_WRITABLE) < 0)
        return NULL;
    if (!view.format || strcmp(view.format, "d") ||
        view.len != (Py_ssize_t)sizeof(double) * b->n * width) {
        PyBuffer_Release(&view);
        return PyErr_Format(PyExc_ValueError, "observe() needs a float64 array of %d x %d",
                            b->n, width);
    }
    for (i = 0; i < b->n; i++) {
        double *o = (double *)view.buf + (size_t)i * width;
        const tn_state *s = b->bodies[i].s;
        memcpy(o, s->q + rq, sizeof(double) * (size_t)nd);
        memcpy(o + nd, s->v + rv, sizeof(double) * (size_t)nd);
        memset(o + 2 * nd, 0, sizeof(double) * 13);
        if (m->floating) {
            memcpy(o + 2 * nd, s->q, sizeof(double) * 7);
            memcpy(o + 2 * nd + 7, s->v, sizeof(double) * 6);
        }
    }
    PyBuffer_Release(&view);
    Py_RETURN_NONE;
}

static PyObject *batch_array(PyObject *self, PyObject *arg)
{
    tnp_batch *b = (tnp_batch *)self;
    const char *name = PyUnicode_AsUTF8(arg);
    Py_ssize_t dims[2];
    dims[0] = b->n;
    dims[1] = b->scenario->sc->model.ndof;
    if (!name)
        return NULL;
    if (!strcmp(name, "target"))
        return tnp_view(self, b->target, 'd', 0, 2, dims);
    if (!strcmp(name, "kp"))
        return tnp_view(self, b->kp, 'd', 0, 2, dims);
    if (!strcmp(name, "kv"))
        return tnp_view(self, b->kv, 'd', 0, 2, dims);
    if (!strcmp(name, "damage"))
        return tnp_view(self, b->damage, 'd', 1, 1, dims);
    if (!strcmp(name, "time"))
        return tnp_view(self, b->time, 'd', 1, 1, dims);
    if (!strcmp(name, "status"))
        return tnp_view(self, b->status, 'i', 1, 1, dims);
    return PyErr_Format(PyExc_KeyError, "no array named '%s'", name);
}

/* state(i): a copy of body i's state */
static PyObject *batch_state(PyObject *self, PyObject *args)
{
    tnp_batch *b = (tnp_batch *)self;
    PyObject *model, *state;
    int i;
    if (!PyArg_ParseTuple(args, "i", &i))
        return NULL;
    if (i < 0 || i >= b->n)
        return PyErr_Format(PyExc_IndexError, "body %d is not in [0, %d)", i, b->n);
    if (!(model = tnp_model_borrow(&b->scenario->sc->model, (PyObject *)b->scenario)))
        return NULL;
    state = PyObject_CallFunctionObjArgs((PyObject *)&tnp_state_type, model, NULL);
    Py_DECREF(model);
    if (state)
        memcpy(((tnp_state *)state)->s, b->bodies[i].s, sizeof(tn_state));
    return state;
}

/* report(i): body i's damage report as YAML */
static PyObject *batch_report(PyObject *self, PyObject *args)
{
    tnp_batch *b = (tnp_batch *)self;
    int i;
    if (!PyArg_ParseTuple(args, "i", &i))
        return NULL;
    if (i < 0 || i >= b->n)
        return PyErr_Format(PyExc_IndexError, "body %d is not in [0, %d)", i, b->n);
    return tnp_damage_yaml(&b->bodies[i].d, &b->scenario->sc->model);
}

static PyObject *batch_get(PyObject *self, void *which)
{
    tnp_batch *b = (tnp_batch *)self;
    return PyLong_FromLong(which ? b->threads : b->n);
}

static PyGetSetDef batch_getset[] = {
    {"n", batch_get, NULL, "bodies", NULL},
    {"threads", batch_get, NULL, "threads stepping them", (void *)1},
    {NULL, NULL, NULL, NULL, NULL},
};

static PyMethodDef batch_methods[] = {
    {"reset", batch_reset, METH_VARARGS, "reset(i, push_scale=1.0): body i at the start"},
    {"step", batch_step, METH_VARARGS,
     "step(nsub, skip=None): up to nsub physics steps of every running body not skipped"},
    {"observe", batch_observe, METH_O, "observe(out): observations into an (n, 2 ndof + 13) array"},
    {"array", batch_array, METH_O, "target, kp, kv (writable), damage, time, status (read-only)"},
    {"state", batch_state, METH_VARARGS, "state(i): a copy of body i's state"},
    {"report", batch_report, METH_VARARGS, "report(i): body i's damage report (YAML)"},
    {NULL, NULL, 0, NULL},
};

PyTypeObject tnp_batch_type = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "tentou._core.Batch",
    .tp_basicsize = sizeof(tnp_batch),
    .tp_new = batch_new,
    .tp_dealloc = batch_dealloc,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "Batch(scenario, n, threads=1): n bodies of one scenario stepped together.",
    .tp_methods = batch_methods,
    .tp_getset = batch_getset,
};
