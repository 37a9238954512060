/* Model and Scenario objects: loading, sizes, names and read-only arrays. */
#include "core.h"
#include "fields.h"

#include <stdlib.h>
#include <string.h>

#define MODEL_FIELD(name, fmt, rows, c1, c2) {#name, offsetof(tn_model, name), fmt, rows, c1, c2}
static const tnp_field model_fields[] = {
    MODEL_FIELD(link_parent, 'i', ROWS_LINK, 0, 0),
    MODEL_FIELD(link_offset, 'd', ROWS_LINK, 3, 0),
    MODEL_FIELD(link_mass, 'd', ROWS_LINK, 0, 0),
    MODEL_FIELD(link_com, 'd', ROWS_LINK, 3, 0),
    MODEL_FIELD(link_inertia, 'd', ROWS_LINK, 6, 0),
    MODEL_FIELD(link_damage_weight, 'd', ROWS_LINK, 0, 0),
    MODEL_FIELD(link_dof_adr, 'i', ROWS_LINK, 0, 0),
    MODEL_FIELD(link_dof_num, 'i', ROWS_LINK, 0, 0),
    MODEL_FIELD(dof_link, 'i', ROWS_DOF, 0, 0),
    MODEL_FIELD(dof_axis, 'i', ROWS_DOF, 0, 0),
    MODEL_FIELD(dof_sign, 'd', ROWS_DOF, 0, 0),
    MODEL_FIELD(dof_range, 'd', ROWS_DOF, 2, 0),
    MODEL_FIELD(dof_start, 'd', ROWS_DOF, 0, 0),
    MODEL_FIELD(dof_damping, 'd', ROWS_DOF, 0, 0),
    MODEL_FIELD(dof_limit_stiffness, 'd', ROWS_DOF, 0, 0),
    MODEL_FIELD(dof_limit_damping, 'd', ROWS_DOF, 0, 0),
    MODEL_FIELD(dof_torque_limit, 'd', ROWS_DOF, 0, 0),
    MODEL_FIELD(geom_type, 'i', ROWS_GEOM, 0, 0),
    MODEL_FIELD(geom_link, 'i', ROWS_GEOM, 0, 0),
    MODEL_FIELD(geom_pos, 'd', ROWS_GEOM, 3, 0),
    MODEL_FIELD(geom_rot, 'd', ROWS_GEOM, 3, 3),
    MODEL_FIELD(geom_size, 'd', ROWS_GEOM, 3, 0),
    {NULL, 0, 0, 0, 0, 0},
};

/* ---- Model ---- */

static void model_dealloc(PyObject *self)
{
    tnp_model *o = (tnp_model *)self;
    if (o->owner)
        Py_DECREF(o->owner);
    else
        tn_model_free(o->m);
    Py_TYPE(self)->tp_free(self);
}

PyObject *tnp_model_borrow(tn_model *m, PyObject *owner)
{
    tnp_model *o = PyObject_New(tnp_model, &tnp_model_type);
    if (!o)
        return NULL;
    o->m = m;
    o->owner = Py_NewRef(owner);
    return (PyObject *)o;
}

static PyObject *model_own(tn_model *m)
{
    tnp_model *o = PyObject_New(tnp_model, &tnp_model_type);
    if (!o) {
        tn_model_free(m);
        return NULL;
    }
    o->m = m;
    o->owner = NULL;
    return (PyObject *)o;
}

static PyObject *model_load(PyObject *cls, PyObject *args, PyObject *kw)
{
    static char *names[] = {"body", "ranges", NULL};
    const char *body, *ranges = NULL;
    tn_model *m;
    tn_error err;
    tn_status st;
    (void)cls;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "s|z", names, &body, &ranges))
        return NULL;
    tn_error_clear(&err);
    if (tn_model_new(&m, "", 1, &err) != TN_OK)
        return tnp_raise(&err);
    Py_BEGIN_ALLOW_THREADS
    st = tn_model_load(m, body, ranges, &err);
    Py_END_ALLOW_THREADS
    if (st != TN_OK) {
        tn_model_free(m);
        return tnp_raise(&err);
    }
    return model_own(m);
}

static PyObject *model_with_ranges(PyObject *self, PyObject *arg)
{
    const char *path = PyUnicode_AsUTF8(arg);
    tn_model *m;
    tn_error err;
    if (!path)
        return NULL;
    tn_error_clear(&err);
    if (tn_model_new(&m, "", 1, &err) != TN_OK)
        return tnp_raise(&err);
    *m = *((tnp_model *)self)->m;
    if (tn_model_apply_ranges(m, path, &err) != TN_OK) {
        tn_model_free(m);
        return tnp_raise(&err);
    }
    return model_own(m);
}

static PyObject *model_array(PyObject *self, PyObject *arg)
{
    tnp_model *o = (tnp_model *)self;
    const char *name = PyUnicode_AsUTF8(arg);
    return name ? tnp_field_view(self, o->m, o->m, model_fields, name, 1) : NULL;
}

static PyObject *model_arrays(PyObject *self, PyObject *noarg)
{
    (void)self, (void)noarg;
    return tnp_field_names(model_fields);
}

static PyObject *model_start_q(PyObject *self, PyObject *noarg)
{
    const tn_model *m = ((tnp_model *)self)->m;
    double q[TN_MAX_NQ];
    (void)noarg;
    tn_model_start_q(m, q);
    return PyBytes_FromStringAndSize((const char *)q, (Py_ssize_t)(sizeof(double) * (size_t)m->nq));
}

/* names of links (which = 0), joints (1), DOFs (2) or DOF motions (3) */
static PyObject *names_tuple(const tn_model *m, int which)
{
    int n = which < 2 ? m->nlink : m->ndof, i;
    PyObject *t = PyTuple_New(n);
    for (i = 0; t && i < n; i++) {
        const char *s = which == 0 ? m->link_name[i] : which == 1 ? m->joint_name[i]
                      : which == 2 ? m->dof_name[i] : m->dof_motion[i];
        PyObject *u = PyUnicode_FromString(s);
        if (!u) {
            Py_CLEAR(t);
            break;
        }
        PyTuple_SET_ITEM(t, i, u);
    }
    return t;
}

static PyObject *model_get(PyObject *self, void *which)
{
    const tn_model *m = ((tnp_model *)self)->m;
    switch ((int)(intptr_t)which) {
    case 0: return PyUnicode_FromString(m->name);
    case 1: return PyBool_FromLong(m->floating);
    case 2: return PyLong_FromLong(m->nlink);
    case 3: return PyLong_FromLong(m->ndof);
    case 4: return PyLong_FromLong(m->nq);
    case 5: return PyLong_FromLong(m->nv);
    case 6: return PyFloat_FromDouble(m->stature);
    case 7: return PyFloat_FromDouble(m->total_mass);
    case 8: return PyFloat_FromDouble(m->opt.timestep);
    case 9: return names_tuple(m, 0);
    case 10: return names_tuple(m, 1);
    case 11: return names_tuple(m, 2);
    case 12: return names_tuple(m, 3);
    case 13: return PyUnicode_FromString(m->opt.integrator == TN_RK4 ? "rk4" : "semi-implicit");
    default: return Py_BuildValue("(ddd)", m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
    }
}

#define GET(name, i, doc) {name, model_get, NULL, doc, (void *)(intptr_t)(i)}
static PyGetSetDef model_getset[] = {
    GET("name", 0, "model name"), GET("floating", 1, "the root is free"),
    GET("nlink", 2, "links, root included"), GET("ndof", 3, "joint DOFs, root excluded"),
    GET("nq", 4, "position coordinates"), GET("nv", 5, "velocity coordinates"),
    GET("stature", 6, "body height the model was scaled to (m)"),
    GET("total_mass", 7, "total mass (kg)"), GET("timestep", 8, "fixed step (s)"),
    GET("link_names", 9, "link names"), GET("joint_names", 10, "joint of each link"),
    GET("dof_names", 11, "DOF names"), GET("dof_motions", 12, "anatomical meaning of +q"),
    GET("integrator", 13, "'rk4' or 'semi-implicit'"), GET("gravity", 14, "world gravity (m/s^2)"),
    {NULL, NULL, NULL, NULL, NULL},
};

static PyMethodDef model_methods[] = {
    {"load", (PyCFunction)(void (*)(void))model_load, METH_VARARGS | METH_KEYWORDS | METH_CLASS,
     "load(body, ranges=None): a body file with an optional range table"},
    {"with_ranges", model_with_ranges, METH_O, "a copy with the range table at path applied"},
    {"array", model_array, METH_O, "array(name): a read-only view of a model array"},
    {"arrays", model_arrays, METH_NOARGS, "names accepted by array()"},
    {"start_q", model_start_q, METH_NOARGS, "the start pose q as bytes of doubles"},
    {NULL, NULL, 0, NULL},
};

PyTypeObject tnp_model_type = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "tentou._core.Model",
    .tp_basicsize = sizeof(tnp_model),
    .tp_dealloc = model_dealloc,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "An immutable body model (tn_model).",
    .tp_methods = model_methods,
    .tp_getset = model_getset,
};

/* ---- Scenario ---- */

static void scenario_dealloc(PyObject *self)
{
    tn_scenario_free(((tnp_scenario *)self)->sc);
    Py_TYPE(self)->tp_free(self);
}

static PyObject *scenario_load(PyObject *cls, PyObject *args, PyObject *kw)
{
    static char *names[] = {"path", "ranges", "prepare", NULL};
    const char *path, *ranges = NULL;
    int prepare = 1;
    tnp_scenario *o;
    tn_error err;
    tn_status st;
    (void)cls;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "s|zp", names, &path, &ranges, &prepare))
        return NULL;
    if (!(o = PyObject_New(tnp_scenario, &tnp_scenario_type)))
        return NULL;
    tn_error_clear(&err);
    if (tn_scenario_new(&o->sc, &err) != TN_OK) {
        Py_DECREF(o);
        return tnp_raise(&err);
    }
    Py_BEGIN_ALLOW_THREADS
    st = tn_scenario_load(o->sc, path, ranges, &err);
    if (st == TN_OK && prepare)
        st = tn_scenario_prepare(o->sc, &err);
    Py_END_ALLOW_THREADS
    if (st != TN_OK) {
        Py_DECREF(o);
        return tnp_raise(&err);
    }
    return (PyObject *)o;
}

static PyObject *scenario_model(PyObject *self, void *unused)
{
    (void)unused;
    return tnp_model_borrow(&((tnp_scenario *)self)->sc->model, self);
}

static PyObject *scenario_control(PyObject *self, void *unused)
{
    tnp_control *c;
    PyObject *model = scenario_model(self, unused);
    if (!model)
        return NULL;
    if (!(c = PyObject_New(tnp_control, &tnp_control_type))) {
        Py_DECREF(model);
        return NULL;
    }
    c->c = ((tnp_scenario *)self)->sc->control;
    c->model = (tnp_model *)model;
    return (PyObject *)c;
}

static PyObject *scenario_pushes(PyObject *self, void *unused)
{
    const tn_scenario *sc = ((tnp_scenario *)self)->sc;
    PyObject *list = PyList_New(sc->npush);
    int i;
    (void)unused;
    for (i = 0; list && i < sc->npush; i++) {
        const tn_push *p = &sc->push[i];
        PyObject *t = Py_BuildValue("(i(ddd)(ddd)dd)", p->link, p->point[0], p->point[1],
                                    p->point[2], p->force[0], p->force[1], p->force[2], p->start,
                                    p->duration);
        if (!t) {
            Py_CLEAR(list);
            break;
        }
        PyList_SET_ITEM(list, i, t);
    }
    return list;
}

static PyObject *scenario_get(PyObject *self, void *which)
{
    const tn_scenario *sc = ((tnp_scenario *)self)->sc;
    switch ((int)(intptr_t)which) {
    case 0: return PyUnicode_FromString(sc->path);
    case 1: return PyUnicode_FromString(sc->body_path);
    case 2: return sc->ranges_path[0] ? PyUnicode_FromString(sc->ranges_path) : Py_NewRef(Py_None);
    case 3: return PyFloat_FromDouble(sc->duration);
    case 4: return PyFloat_FromDouble(sc->record_rate);
    case 5: return PyFloat_FromDouble(sc->rest_speed);
    case 6: return PyFloat_FromDouble(sc->rest_time);
    case 7: return PyLong_FromLong(sc->head_link);
    case 8: return Py_BuildValue("(ii)", sc->feet[0], sc->feet[1]);
    case 9: return Py_BuildValue("(dd)", sc->reflex_kp_range[0], sc->reflex_kp_range[1]);
    case 10: return PyFloat_FromDouble(sc->reflex_kv);
    case 11: return PyBool_FromLong(sc->settled);
    default: return PyLong_FromUnsignedLongLong(tn_fitness_fingerprint(sc, NULL));
    }
}

#define SGET(name, i, doc) {name, scenario_get, NULL, doc, (void *)(intptr_t)(i)}
static PyGetSetDef scenario_getset[] = {
    SGET("path", 0, "the scenario file"), SGET("body_path", 1, "the body file, resolved"),
    SGET("ranges_path", 2, "the range table, None for the body's own"),
    SGET("duration", 3, "longest simulated time (s)"),
    SGET("record_rate", 4, "trajectory frames per second"),
    SGET("rest_speed", 5, "rest: every link slower than this (m/s) ..."),
    SGET("rest_time", 6, "... for this long (s); 0: never stop early"),
    SGET("head_link", 7, "link of the HIC, -1 for none"),
    SGET("feet", 8, "links the body stands on (-1: none)"),
    SGET("reflex_kp_range", 9, "evolution bounds of the reflex stiffness (N m/rad)"),
    SGET("reflex_kv", 10, "reflex damping of every DOF (N m s/rad)"),
    SGET("settled", 11, "the start is the settled stance"),
    SGET("fingerprint", 12, "hash of everything that defines the fall (tn_fitness_fingerprint)"),
    {"model", scenario_model, NULL, "the scenario's model (body + ranges + options)", NULL},
    {"control", scenario_control, NULL, "a copy of the scenario's control", NULL},
    {"pushes", scenario_pushes, NULL, "the pushes as (link, point, force, start, duration)", NULL},
    {NULL, NULL, NULL, NULL, NULL},
};

static PyObject *scenario_start(PyObject *self, PyObject *arg)
{
    tnp_scenario *o = (tnp_scenario *)self;
    tnp_state *s = (tnp_state *)arg;
    tn_error err;
    if (!PyObject_TypeCheck(arg, &tnp_state_type))
        return PyErr_Format(PyExc_TypeError, "start() needs a State");
    if (s->model->m->nq != o->sc->model.nq || s->model->m->ndof != o->sc->model.ndof)
        return PyErr_Format(PyExc_ValueError, "the state is for another model");
    tn_error_clear(&err);
    if (tn_scenario_start(o->sc, s->s, &err) != TN_OK)
        return tnp_raise(&err);
    Py_RETURN_NONE;
}

static PyObject *scenario_prepare(PyObject *self, PyObject *noarg)
{
    tnp_scenario *o = (tnp_scenario *)self;
    tn_error err;
    tn_status st;
    (void)noarg;
    tn_error_clear(&err);
    Py_BEGIN_ALLOW_THREADS
    st = tn_scenario_prepare(o->sc, &err);
    Py_END_ALLOW_THREADS
    if (st != TN_OK)
        return tnp_raise(&err);
    Py_RETURN_NONE;
}

static PyMethodDef scenario_methods[] = {
    {"load", (PyCFunction)(void (*)(void))scenario_load, METH_VARARGS | METH_KEYWORDS | METH_CLASS,
     "load(path, ranges=None, prepare=True): a scenario, its range table optionally replaced"},
    {"prepare", scenario_prepare, METH_NOARGS, "balances, checks and settles the stance"},
    {"start", scenario_start, METH_O, "start(state): the scenario's settled start, time 0"},
    {NULL, NULL, 0, NULL},
};

PyTypeObject tnp_scenario_type = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "tentou._core.Scenario",
    .tp_basicsize = sizeof(tnp_scenario),
    .tp_dealloc = scenario_dealloc,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "A loaded scenario (tn_scenario), prepared unless asked not to be.",
    .tp_methods = scenario_methods,
    .tp_getset = scenario_getset,
};
