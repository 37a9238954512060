/* State, Control and Damage objects: the arrays a step changes, the PD control, the report. */
#include "core.h"
#include "fields.h"

#include <stdlib.h>
#include <string.h>

#define STATE_FIELD(name, fmt, rows, c1, c2) {#name, offsetof(tn_state, name), fmt, rows, c1, c2}
static const tnp_field state_fields[] = {
    STATE_FIELD(q, 'd', ROWS_NQ, 0, 0),
    STATE_FIELD(v, 'd', ROWS_NV, 0, 0),
    STATE_FIELD(qacc, 'd', ROWS_NV, 0, 0),
    STATE_FIELD(qfrc, 'd', ROWS_NV, 0, 0),
    STATE_FIELD(qfrc_passive, 'd', ROWS_NV, 0, 0),
    STATE_FIELD(qfrc_control, 'd', ROWS_NV, 0, 0),
    STATE_FIELD(xfrc, 'd', ROWS_LINK, 6, 0),
    STATE_FIELD(link_pos, 'd', ROWS_LINK, 3, 0),
    STATE_FIELD(link_rot, 'd', ROWS_LINK, 3, 3),
    STATE_FIELD(link_vel, 'd', ROWS_LINK, 6, 0),
    STATE_FIELD(link_floor_force, 'd', ROWS_LINK, 3, 0),
    {NULL, 0, 0, 0, 0, 0},
};

#define CONTROL_FIELD(name) {#name, offsetof(tn_control, name), 'd', ROWS_DOF, 0, 0}
static const tnp_field control_fields[] = {
    CONTROL_FIELD(stand_kp), CONTROL_FIELD(stand_kv), CONTROL_FIELD(kp), CONTROL_FIELD(kv),
    CONTROL_FIELD(target), CONTROL_FIELD(target_vel), {NULL, 0, 0, 0, 0, 0},
};

#define DAMAGE_FIELD(name, fmt) {#name, offsetof(tn_damage, name), fmt, ROWS_LINK, 0, 0}
static const tnp_field damage_fields[] = {
    DAMAGE_FIELD(link_peak_force, 'd'), DAMAGE_FIELD(link_peak_time, 'd'),
    DAMAGE_FIELD(link_impulse, 'd'), DAMAGE_FIELD(link_first_impact, 'd'),
    DAMAGE_FIELD(link_impact_speed, 'd'), DAMAGE_FIELD(link_touching, 'i'),
    {NULL, 0, 0, 0, 0, 0},
};

static tnp_model *model_arg(PyObject *o)
{
    if (!PyObject_TypeCheck(o, &tnp_model_type)) {
        PyErr_SetString(PyExc_TypeError, "needs a Model");
        return NULL;
    }
    return (tnp_model *)o;
}

/* ---- State ---- */

static PyObject *state_new(PyTypeObject *type, PyObject *args, PyObject *kw)
{
    static char *names[] = {"model", NULL};
    PyObject *mo;
    tnp_model *model;
    tnp_state *o;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O", names, &mo) || !(model = model_arg(mo)))
        return NULL;
    if (!(o = (tnp_state *)type->tp_alloc(type, 0)))
        return NULL;
    o->model = (tnp_model *)Py_NewRef(mo);
    if (!(o->s = tn_state_new(model->m))) {
        Py_DECREF(o);
        return PyErr_NoMemory();
    }
    return (PyObject *)o;
}

static void state_dealloc(PyObject *self)
{
    tnp_state *o = (tnp_state *)self;
    tn_state_free(o->s);
    Py_XDECREF(o->model);
    Py_TYPE(self)->tp_free(self);
}

static PyObject *state_array(PyObject *self, PyObject *arg)
{
    tnp_state *o = (tnp_state *)self;
    const char *name = PyUnicode_AsUTF8(arg);
    int writable;
    if (!name)
        return NULL;
    writable = !strcmp(name, "q") || !strcmp(name, "v");
    return tnp_field_view(self, o->s, o->model->m, state_fields, name, !writable);
}

static PyObject *state_reset(PyObject *self, PyObject *noarg)
{
    tnp_state *o = (tnp_state *)self;
    (void)noarg;
    tn_state_reset(o->model->m, o->s);
    Py_RETURN_NONE;
}

static PyObject *state_kinematics(PyObject *self, PyObject *noarg)
{
    tnp_state *o = (tnp_state *)self;
    (void)noarg;
    tn_kinematics(o->model->m, o->s);
    Py_RETURN_NONE;
}

static PyObject *state_copy(PyObject *self, PyObject *noarg)
{
    tnp_state *o = (tnp_state *)self, *c;
    (void)noarg;
    if (!(c = (tnp_state *)tnp_state_type.tp_alloc(&tnp_state_type, 0)))
        return NULL;
    c->model = (tnp_model *)Py_NewRef((PyObject *)o->model);
    if (!(c->s = tn_state_new(o->model->m))) {
        Py_DECREF(c);
        return PyErr_NoMemory();
    }
    memcpy(c->s, o->s, sizeof *c->s);
    return (PyObject *)c;
}

/* steps(n, tau, pushes, forces, control, damage): n steps with the same input; returns the
 * steps taken (< n only when a step became non-finite, which then raises) */
static PyObject *state_steps(PyObject *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {"n", "tau", "pushes", "forces", "control", "damage", NULL};
    tnp_state *o = (tnp_state *)self;
    const tn_model *m = o->model->m;
    PyObject *tau = Py_None, *pushes = Py_None, *forces = Py_None, *control = Py_None;
    PyObject *damage = Py_None;
    tn_damage *d = NULL;
    tn_status st = TN_OK;
    tn_input in;
    long n, k;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "l|OOOOO", names, &n, &tau, &pushes, &forces,
                                     &control, &damage) ||
        tnp_input_parse(m, tau, pushes, forces, control, &in))
        return NULL;
    if (n < 0)
        return PyErr_Format(PyExc_ValueError, "n must be >= 0");
    if (damage != Py_None) {
        if (!PyObject_TypeCheck(damage, &tnp_damage_type) ||
            ((tnp_damage *)damage)->model->m->nlink != m->nlink)
            return PyErr_Format(PyExc_TypeError, "damage must be a Damage of this model");
        d = ((tnp_damage *)damage)->d;
    }
    Py_BEGIN_ALLOW_THREADS
    for (k = 0; k < n; k++) {
        if ((st = tn_step(m, &in, o->s)) != TN_OK)
            break;
        if (d)
            tn_damage_record(d, m, o->s);
    }
    Py_END_ALLOW_THREADS
    if (st != TN_OK) {
        tn_error err;
        char msg[128];
        snprintf(msg, sizeof msg, "the simulation became non-finite at t = %.6g s", o->s->time);
        tn_error_clear(&err);
        tn_error_set(&err, st, NULL, 0, 0, "%s", msg);
        return tnp_raise(&err);
    }
    return PyLong_FromLong(k);
}

static PyObject *state_com(PyObject *self, PyObject *noarg)
{
    tnp_state *o = (tnp_state *)self;
    double c[3];
    (void)noarg;
    tn_com(o->model->m, o->s, c);
    return Py_BuildValue("(ddd)", c[0], c[1], c[2]);
}

static PyObject *state_energy(PyObject *self, PyObject *noarg)
{
    tnp_state *o = (tnp_state *)self;
    double kinetic, potential;
    (void)noarg;
    tn_energy(o->model->m, o->s, &kinetic, &potential);
    return Py_BuildValue("(dd)", kinetic, potential);
}

/* the step's contact list as tuples (geom, point, (x, y, z), depth, (fx, fy, fz)) */
static PyObject *state_contacts(PyObject *self, PyObject *unused)
{
    const tn_state *s = ((tnp_state *)self)->s;
    PyObject *list = PyList_New(s->ncontact);
    int i;
    (void)unused;
    if (!list)
        return NULL;
    for (i = 0; i < s->ncontact; i++) {
        const tn_contact *c = &s->contact[i];
        PyObject *t = Py_BuildValue("(ii(ddd)d(ddd))", c->geom, c->point, c->pos[0], c->pos[1],
                                    c->pos[2], c->depth, c->force[0], c->force[1], c->force[2]);
        if (!t) {
            Py_DECREF(list);
            return NULL;
        }
        PyList_SET_ITEM(list, i, t);
    }
    return list;
}

static PyObject *state_get_time(PyObject *self, void *unused)
{
    (void)unused;
    return PyFloat_FromDouble(((tnp_state *)self)->s->time);
}

static int state_set_time(PyObject *self, PyObject *value, void *unused)
{
    double t;
    (void)unused;
    if (!value)
        return PyErr_SetString(PyExc_AttributeError, "time cannot be deleted"), -1;
    t = PyFloat_AsDouble(value);
    if (t == -1.0 && PyErr_Occurred())
        return -1;
    ((tnp_state *)self)->s->time = t;
    return 0;
}

static PyObject *state_get_model(PyObject *self, void *unused)
{
    (void)unused;
    return Py_NewRef((PyObject *)((tnp_state *)self)->model);
}

static PyGetSetDef state_getset[] = {
    {"time", state_get_time, state_set_time, "simulated time (s)", NULL},
    {"model", state_get_model, NULL, "the model of the state", NULL},
    {NULL, NULL, NULL, NULL, NULL},
};

static PyMethodDef state_methods[] = {
    {"array", state_array, METH_O, "array(name): a view (q and v writable, others read-only)"},
    {"reset", state_reset, METH_NOARGS, "start pose, at rest, time 0"},
    {"kinematics", state_kinematics, METH_NOARGS, "link poses and velocities from q and v"},
    {"copy", state_copy, METH_NOARGS, "an independent copy"},
    {"steps", (PyCFunction)(void (*)(void))state_steps, METH_VARARGS | METH_KEYWORDS,
     "steps(n, tau=None, pushes=None, forces=None, control=None, damage=None) -> int"},
    {"com", state_com, METH_NOARGS, "whole-body centre of mass (needs kinematics)"},
    {"energy", state_energy, METH_NOARGS, "(kinetic, potential) energy (J)"},
    {"contacts", state_contacts, METH_NOARGS,
     "the last step's contacts: [(geom, point, (x, y, z), depth, (fx, fy, fz))]"},
    {NULL, NULL, 0, NULL},
};

PyTypeObject tnp_state_type = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "tentou._core.State",
    .tp_basicsize = sizeof(tnp_state),
    .tp_new = state_new,
    .tp_dealloc = state_dealloc,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "State(model): what a step changes (tn_state).",
    .tp_methods = state_methods,
    .tp_getset = state_getset,
};

/* ---- Control ---- */

static PyObject *control_new(PyTypeObject *type, PyObject *args, PyObject *kw)
{
    static char *names[] = {"model", "kp", "kv", NULL};
    PyObject *mo;
    double kp = 0, kv = 0;
    tnp_control *o;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O|dd", names, &mo, &kp, &kv) || !model_arg(mo))
        return NULL;
    if (!(o = (tnp_control *)type->tp_alloc(type, 0)))
        return NULL;
    o->model = (tnp_model *)Py_NewRef(mo);
    tn_control_hold(o->model->m, &o->c, kp, kv);
    return (PyObject *)o;
}

static void control_dealloc(PyObject *self)
{
    Py_XDECREF(((tnp_control *)self)->model);
    Py_TYPE(self)->tp_free(self);
}

static PyObject *control_array(PyObject *self, PyObject *arg)
{
    tnp_control *o = (tnp_control *)self;
    const char *name = PyUnicode_AsUTF8(arg);
    return name ? tnp_field_view(self, &o->c, o->model->m, control_fields, name, 0) : NULL;
}

static PyObject *control_copy(PyObject *self, PyObject *noarg)
{
    tnp_control *o = (tnp_control *)self, *c;
    (void)noarg;
    if (!(c = (tnp_control *)tnp_control_type.tp_alloc(&tnp_control_type, 0)))
        return NULL;
    c->model = (tnp_model *)Py_NewRef((PyObject *)o->model);
    c->c = o->c;
    return (PyObject *)c;
}

static PyObject *control_load_keyframe(PyObject *self, PyObject *arg)
{
    tnp_control *o = (tnp_control *)self;
    const char *path = PyUnicode_AsUTF8(arg);
    tn_control c = o->c;
    tn_error err;
    if (!path)
        return NULL;
    tn_error_clear(&err);
    if (tn_keyframe_load(&c, o->model->m, path, &err) != TN_OK)
        return tnp_raise(&err);
    o->c = c; /* all or nothing */
    Py_RETURN_NONE;
}

static PyObject *control_write_keyframe(PyObject *self, PyObject *args)
{
    tnp_control *o = (tnp_control *)self;
    const char *path, *comment = NULL;
    tn_error err;
    if (!PyArg_ParseTuple(args, "s|z", &path, &comment))
        return NULL;
    tn_error_clear(&err);
    if (tn_keyframe_write(&o->c, o->model->m, path, comment, &err) != TN_OK)
        return tnp_raise(&err);
    Py_RETURN_NONE;
}

static PyObject *control_torques(PyObject *self, PyObject *args)
{
    tnp_control *o = (tnp_control *)self;
    PyObject *so;
    double t, tau[TN_MAX_NV];
    if (!PyArg_ParseTuple(args, "O!d", &tnp_state_type, &so, &t))
        return NULL;
    if (((tnp_state *)so)->model->m->nv != o->model->m->nv)
        return PyErr_Format(PyExc_ValueError, "the state is for another model");
    tn_control_torques(o->model->m, ((tnp_state *)so)->s, &o->c, t, tau);
    return PyBytes_FromStringAndSize((const char *)tau,
                                     (Py_ssize_t)(sizeof(double) * (size_t)o->model->m->nv));
}

static PyObject *control_get_onset(PyObject *self, void *unused)
{
    (void)unused;
    return PyFloat_FromDouble(((tnp_control *)self)->c.onset);
}

static int control_set_onset(PyObject *self, PyObject *value, void *unused)
{
    double t;
    (void)unused;
    if (!value)
        return PyErr_SetString(PyExc_AttributeError, "onset cannot be deleted"), -1;
    t = PyFloat_AsDouble(value);
    if (t == -1.0 && PyErr_Occurred())
        return -1;
    ((tnp_control *)self)->c.onset = t;
    return 0;
}

static PyObject *control_get_model(PyObject *self, void *unused)
{
    (void)unused;
    return Py_NewRef((PyObject *)((tnp_control *)self)->model);
}

static PyGetSetDef control_getset[] = {
    {"onset", control_get_onset, control_set_onset, "reaction time (s)", NULL},
    {"model", control_get_model, NULL, "the model of the control", NULL},
    {NULL, NULL, NULL, NULL, NULL},
};

static PyMethodDef control_methods[] = {
    {"array", control_array, METH_O, "array(name): a writable view of a per-DOF array"},
    {"copy", control_copy, METH_NOARGS, "an independent copy"},
    {"load_keyframe", control_load_keyframe, METH_O, "reads kp and targets from a keyframe file"},
    {"write_keyframe", control_write_keyframe, METH_VARARGS,
     "write_keyframe(path, comment=None): kp and targets as a keyframe file, atomically"},
    {"torques", control_torques, METH_VARARGS, "torques(state, t): the PD torques (bytes)"},
    {NULL, NULL, 0, NULL},
};

PyTypeObject tnp_control_type = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "tentou._core.Control",
    .tp_basicsize = sizeof(tnp_control),
    .tp_new = control_new,
    .tp_dealloc = control_dealloc,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "Control(model, kp=0, kv=0): PD control toward one keyframe (tn_control).",
    .tp_methods = control_methods,
    .tp_getset = control_getset,
};

/* ---- Damage ---- */

static PyObject *damage_new(PyTypeObject *type, PyObject *args, PyObject *kw)
{
    static char *names[] = {"model", "head_link", NULL};
    PyObject *mo;
    int head = -1;
    tnp_damage *o;
    tnp_model *model;
    tn_error err;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "O|i", names, &mo, &head) || !(model = model_arg(mo)))
        return NULL;
    if (head < -1 || head >= model->m->nlink)
        return PyErr_Format(PyExc_ValueError, "head_link %d is not -1 or a link", head);
    if (!(o = (tnp_damage *)type->tp_alloc(type, 0)))
        return NULL;
    o->model = (tnp_model *)Py_NewRef(mo);
    tn_error_clear(&err);
    if (tn_damage_new(&o->d, model->m, head, &err) != TN_OK) {
        Py_DECREF(o);
        return tnp_raise(&err);
    }
    return (PyObject *)o;
}

static void damage_dealloc(PyObject *self)
{
    tnp_damage *o = (tnp_damage *)self;
    tn_damage_free(o->d);
    Py_XDECREF(o->model);
    Py_TYPE(self)->tp_free(self);
}

static PyObject *damage_record(PyObject *self, PyObject *arg)
{
    tnp_damage *o = (tnp_damage *)self;
    if (!PyObject_TypeCheck(arg, &tnp_state_type) ||
        ((tnp_state *)arg)->model->m->nlink != o->model->m->nlink)
        return PyErr_Format(PyExc_TypeError, "record() needs a State of this model");
    tn_damage_record(o->d, o->model->m, ((tnp_state *)arg)->s);
    Py_RETURN_NONE;
}

static PyObject *damage_array(PyObject *self, PyObject *arg)
{
    tnp_damage *o = (tnp_damage *)self;
    const char *name = PyUnicode_AsUTF8(arg);
    return name ? tnp_field_view(self, o->d, o->model->m, damage_fields, name, 1) : NULL;
}

static PyObject *damage_yaml(PyObject *self, PyObject *noarg)
{
    tnp_damage *o = (tnp_damage *)self;
    (void)noarg;
    return tnp_damage_yaml(o->d, o->model->m);
}

static PyObject *damage_get(PyObject *self, void *which)
{
    const tn_damage *d = ((tnp_damage *)self)->d;
    switch ((int)(intptr_t)which) {
    case 0: return PyFloat_FromDouble(d->damage);
    case 1: return PyFloat_FromDouble(d->hic15);
    case 2: return Py_BuildValue("(dd)", d->hic_t1, d->hic_t2);
    case 3: return PyFloat_FromDouble(d->head_peak_accel);
    case 4: return Py_BuildValue("(dd)", d->floor_stiffness, d->floor_damping);
    case 5: return PyFloat_FromDouble(d->time);
    case 6: return PyLong_FromLong(d->steps);
    default: return PyLong_FromLong(d->head_link);
    }
}

#define DGET(name, i, doc) {name, damage_get, NULL, doc, (void *)(intptr_t)(i)}
static PyGetSetDef damage_getset[] = {
    DGET("damage", 0, "D = sum of w_i * peak vertical floor force (N)"),
    DGET("hic15", 1, "head injury criterion, 15 ms window"),
    DGET("hic15_window", 2, "its window (s)"),
    DGET("head_peak_acceleration", 3, "peak head CoM acceleration, gravity removed (m/s^2)"),
    DGET("floor", 4, "(stiffness N/m, damping N s/m) the numbers were measured on"),
    DGET("time", 5, "last recorded time (s)"), DGET("steps", 6, "recorded steps"),
    DGET("head_link", 7, "link of the HIC, -1 for none"),
    {NULL, NULL, NULL, NULL, NULL},
};

static PyMethodDef damage_methods[] = {
    {"record", damage_record, METH_O, "record(state): one completed step"},
    {"array", damage_array, METH_O, "array(name): a read-only view of a per-link array"},
    {"yaml", damage_yaml, METH_NOARGS, "the report as tn_damage_print_yaml writes it"},
    {NULL, NULL, 0, NULL},
};

PyTypeObject tnp_damage_type = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "tentou._core.Damage",
    .tp_basicsize = sizeof(tnp_damage),
    .tp_new = damage_new,
    .tp_dealloc = damage_dealloc,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "Damage(model, head_link=-1): the damage and injury measures of an episode.",
    .tp_methods = damage_methods,
    .tp_getset = damage_getset,
};
