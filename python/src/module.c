/* tentou._core: the module, its exceptions, array views and argument helpers. */
#include "core.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- exceptions: tentou.Error and one subclass per status ---- */

static PyObject *error_base;
static PyObject *error_types[TN_ERR_NOMEM + 1];

static const struct {
    tn_status code;
    const char *name, *doc;
} error_names[] = {
    {TN_ERR_ARG, "ArgumentError", "An argument is out of its allowed range."},
    {TN_ERR_IO, "FileError", "A file could not be read or written."},
    {TN_ERR_PARSE, "ParseError", "A file is not valid YAML (or CSV, BVH, ...)."},
    {TN_ERR_SCHEMA, "SchemaError", "A file parses but breaks its schema."},
    {TN_ERR_MODEL, "ModelError", "The model is inconsistent (sizes, tree, masses)."},
    {TN_ERR_NONFINITE, "NonFiniteError", "The simulation produced a NaN or an infinity."},
    {TN_ERR_NOMEM, "OutOfMemoryError", "An allocation failed."},
};

static int set_attr(PyObject *o, const char *name, PyObject *value)
{
    int rc = value ? PyObject_SetAttrString(o, name, value) : -1;
    Py_XDECREF(value);
    return rc;
}

PyObject *tnp_raise(const tn_error *err)
{
    char text[1200];
    tn_status code = err->code > TN_OK && err->code <= TN_ERR_NOMEM ? err->code : TN_ERR_ARG;
    PyObject *type = error_types[code], *exc;
    tn_error_format(err, text, sizeof text);
    exc = PyObject_CallFunction(type, "s", text);
    if (!exc)
        return NULL;
    if (set_attr(exc, "code", PyUnicode_FromString(tn_status_string(code))) ||
        set_attr(exc, "file", err->file[0] ? PyUnicode_FromString(err->file) : Py_NewRef(Py_None)) ||
        set_attr(exc, "line", PyLong_FromLong(err->line)) ||
        set_attr(exc, "column", PyLong_FromLong(err->column)) ||
        set_attr(exc, "message", PyUnicode_FromString(err->message))) {
        Py_DECREF(exc);
        return NULL;
    }
    PyErr_SetObject(type, exc);
    Py_DECREF(exc);
    return NULL;
}

PyObject *tnp_raise_msg(tn_status code, const char *message)
{
    tn_error err;
    tn_error_clear(&err);
    tn_error_set(&err, code, NULL, 0, 0, "%s", message);
    return tnp_raise(&err);
}

/* ---- View: a buffer-protocol window onto library memory, keeping its owner alive ---- */

typedef struct tnp_view_obj {
    PyObject_HEAD
    PyObject *owner;
    void *buf;
    int ndim, readonly;
    Py_ssize_t itemsize, shape[3], strides[3];
    char format[2];
} tnp_view_obj;

static int view_getbuffer(PyObject *self, Py_buffer *b, int flags)
{
    tnp_view_obj *v = (tnp_view_obj *)self;
    Py_ssize_t len = v->itemsize;
    int i;
    if ((flags & PyBUF_WRITABLE) && v->readonly) {
        PyErr_SetString(PyExc_BufferError, "this array is read-only");
        return -1;
    }
    for (i = 0; i < v->ndim; i++)
        len *= v->shape[i];
    b->buf = v->buf;
    b->obj = Py_NewRef(self);
    b->len = len;
    b->readonly = v->readonly;
    b->itemsize = v->itemsize;
    b->format = (flags & PyBUF_FORMAT) ? v->format : NULL;
    /* without PyBUF_ND the consumer sees plain bytes; the memory is C-contiguous either way */
    b->ndim = (flags & PyBUF_ND) ? v->ndim : 1;
    b->shape = (flags & PyBUF_ND) ? v->shape : NULL;
    b->strides = (flags & PyBUF_STRIDES) == PyBUF_STRIDES ? v->strides : NULL;
    b->suboffsets = NULL;
    b->internal = NULL;
    if (!(flags & PyBUF_ND))
        b->itemsize = 1;
    return 0;
}

static void view_dealloc(PyObject *self)
{
    Py_XDECREF(((tnp_view_obj *)self)->owner);
    Py_TYPE(self)->tp_free(self);
}

static PyBufferProcs view_buffer = {view_getbuffer, NULL};

PyTypeObject tnp_view_type = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "tentou._core.View",
    .tp_basicsize = sizeof(tnp_view_obj),
    .tp_dealloc = view_dealloc,
    .tp_as_buffer = &view_buffer,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "A window onto memory of the library (numpy.asarray gives the array).",
};

PyObject *tnp_view(PyObject *owner, void *buf, char fmt, int readonly, int ndim,
                   const Py_ssize_t *dims)
{
    tnp_view_obj *v = PyObject_New(tnp_view_obj, &tnp_view_type);
    int i;
    if (!v)
        return NULL;
    v->owner = Py_NewRef(owner);
    v->buf = buf;
    v->ndim = ndim;
    v->readonly = readonly;
    v->itemsize = fmt == 'd' ? (Py_ssize_t)sizeof(double) : fmt == 'i' ? (Py_ssize_t)sizeof(int) : 1;
    v->format[0] = fmt;
    v->format[1] = '\0';
    for (i = ndim - 1; i >= 0; i--) {
        v->shape[i] = dims[i];
        v->strides[i] = i == ndim - 1 ? v->itemsize : v->strides[i + 1] * v->shape[i + 1];
    }
    return (PyObject *)v;
}

/* ---- argument helpers ---- */

int tnp_doubles(PyObject *obj, double *out, Py_ssize_t n, const char *what)
{
    PyObject *seq;
    Py_ssize_t i;
    if (PyObject_CheckBuffer(obj)) {
        Py_buffer b;
        if (PyObject_GetBuffer(obj, &b, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) == 0) {
            int ok = b.format && !strcmp(b.format, "d") && b.len == n * (Py_ssize_t)sizeof(double);
            if (ok)
                memcpy(out, b.buf, (size_t)b.len);
            PyBuffer_Release(&b);
            if (ok)
                return 0;
        } else {
            PyErr_Clear();
        }
    }
    seq = PySequence_Fast(obj, "");
    if (!seq || PySequence_Fast_GET_SIZE(seq) != n) {
        Py_XDECREF(seq);
        PyErr_Format(PyExc_ValueError, "%s: needs %zd numbers", what, n);
        return -1;
    }
    for (i = 0; i < n; i++) {
        out[i] = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(seq, i));
        if (out[i] == -1.0 && PyErr_Occurred()) {
            Py_DECREF(seq);
            PyErr_Format(PyExc_ValueError, "%s: needs %zd numbers", what, n);
            return -1;
        }
    }
    Py_DECREF(seq);
    return 0;
}

static int link_arg(const tn_model *m, PyObject *o, const char *what)
{
    long l = PyLong_AsLong(o);
    if (l == -1 && PyErr_Occurred())
        return -1;
    if (l < 0 || l >= m->nlink) {
        PyErr_Format(PyExc_ValueError, "%s: link %ld is not in [0, %d)", what, l, m->nlink);
        return -1;
    }
    return (int)l;
}

/* (link, point, force, start, duration) */
static int push_parse(const tn_model *m, PyObject *t, tn_push *p)
{
    if (!PyTuple_Check(t) || PyTuple_GET_SIZE(t) != 5) {
        PyErr_SetString(PyExc_TypeError, "a push is (link, point, force, start, duration)");
        return -1;
    }
    if ((p->link = link_arg(m, PyTuple_GET_ITEM(t, 0), "push")) < 0 ||
        tnp_doubles(PyTuple_GET_ITEM(t, 1), p->point, 3, "push point") ||
        tnp_doubles(PyTuple_GET_ITEM(t, 2), p->force, 3, "push force"))
        return -1;
    p->start = PyFloat_AsDouble(PyTuple_GET_ITEM(t, 3));
    p->duration = PyFloat_AsDouble(PyTuple_GET_ITEM(t, 4));
    return PyErr_Occurred() ? -1 : 0;
}

/* (link, world point, world force) */
static int force_parse(const tn_model *m, PyObject *t, tn_link_force *f)
{
    if (!PyTuple_Check(t) || PyTuple_GET_SIZE(t) != 3) {
        PyErr_SetString(PyExc_TypeError, "a point force is (link, point, force)");
        return -1;
    }
    if ((f->link = link_arg(m, PyTuple_GET_ITEM(t, 0), "force")) < 0 ||
        tnp_doubles(PyTuple_GET_ITEM(t, 1), f->point, 3, "force point") ||
        tnp_doubles(PyTuple_GET_ITEM(t, 2), f->force, 3, "force"))
        return -1;
    return 0;
}

int tnp_input_parse(const tn_model *m, PyObject *tau, PyObject *pushes, PyObject *forces,
                    PyObject *control, tn_input *in)
{
    Py_ssize_t i, n;
    tn_input_clear(in);
    if (tau && tau != Py_None && tnp_doubles(tau, in->tau, m->nv, "tau (one per velocity)"))
        return -1;
    if (pushes && pushes != Py_None) {
        if ((n = PySequence_Length(pushes)) < 0)
            return -1;
        if (n > TN_MAX_PUSHES)
            return PyErr_Format(PyExc_ValueError, "at most %d pushes", TN_MAX_PUSHES), -1;
        for (i = 0; i < n; i++) {
            PyObject *t = PySequence_GetItem(pushes, i);
            int rc = t ? push_parse(m, t, &in->push[i]) : -1;
            Py_XDECREF(t);
            if (rc)
                return -1;
        }
        in->npush = (int)n;
    }
    if (forces && forces != Py_None) {
        if ((n = PySequence_Length(forces)) < 0)
            return -1;
        if (n > TN_MAX_LINK_FORCES)
            return PyErr_Format(PyExc_ValueError, "at most %d point forces", TN_MAX_LINK_FORCES), -1;
        for (i = 0; i < n; i++) {
            PyObject *t = PySequence_GetItem(forces, i);
            int rc = t ? force_parse(m, t, &in->force[i]) : -1;
            Py_XDECREF(t);
            if (rc)
                return -1;
        }
        in->nforce = (int)n;
    }
    if (control && control != Py_None) {
        if (!PyObject_TypeCheck(control, &tnp_control_type))
            return PyErr_SetString(PyExc_TypeError, "control must be a Control or None"), -1;
        if (((tnp_control *)control)->model->m->ndof != m->ndof)
            return PyErr_SetString(PyExc_ValueError, "the control is for another model"), -1;
        in->control = &((tnp_control *)control)->c;
    }
    return 0;
}

PyObject *tnp_damage_yaml(const tn_damage *d, const tn_model *m)
{
    char *text = NULL;
    size_t size = 0;
    PyObject *out;
    FILE *f = open_memstream(&text, &size);
    if (!f)
        return PyErr_NoMemory();
    tn_damage_print_yaml(d, m, f);
    if (fclose(f) != 0) {
        free(text);
        return PyErr_NoMemory();
    }
    out = PyUnicode_DecodeUTF8(text, (Py_ssize_t)size, "strict");
    free(text);
    return out;
}

/* ---- the module ---- */

static PyMethodDef methods[] = {
    {"fall", (PyCFunction)(void (*)(void))tnp_fall, METH_VARARGS | METH_KEYWORDS,
     "fall(scenario, control=None) -> (end, state, damage, nframe, time, q, link_pos)"},
    {"evolve", (PyCFunction)(void (*)(void))tnp_evolve, METH_VARARGS | METH_KEYWORDS,
     "evolve(scenario, params, checkpoint=None, resume=False, callback=None) -> dict"},
    {"sweep", (PyCFunction)(void (*)(void))tnp_sweep, METH_VARARGS | METH_KEYWORDS,
     "sweep(study, output, threads=0, resume=False, callback=None) -> dict"},
    {"fitness_control", tnp_fitness_control, METH_VARARGS,
     "fitness_control(scenario, genes) -> Control"},
    {"fitness_genes", tnp_fitness_genes, METH_VARARGS, "fitness_genes(scenario, control) -> bytes"},
    {"fitness_bounds", tnp_fitness_bounds, METH_VARARGS,
     "fitness_bounds(scenario) -> (lo bytes, hi bytes, log_scale bytes)"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "tentou._core", "The C core of the tentou package.", -1, methods,
    NULL, NULL, NULL, NULL,
};

static int add_type(PyObject *mod, PyTypeObject *type, const char *name)
{
    if (PyType_Ready(type) < 0)
        return -1;
    Py_INCREF(type);
    if (PyModule_AddObject(mod, name, (PyObject *)type) < 0) {
        Py_DECREF(type);
        return -1;
    }
    return 0;
}

static int add_errors(PyObject *mod)
{
    size_t i;
    error_base = PyErr_NewExceptionWithDoc(
        "tentou.Error", "An error of the tentou library: str() is 'file:line:col: error: "
        "message'; the attributes code, file, line, column and message hold its parts.",
        NULL, NULL);
    if (!error_base || PyModule_AddObject(mod, "Error", Py_NewRef(error_base)) < 0)
        return -1;
    for (i = 0; i < sizeof error_names / sizeof error_names[0]; i++) {
        char qualified[64];
        PyObject *t;
        snprintf(qualified, sizeof qualified, "tentou.%s", error_names[i].name);
        t = PyErr_NewExceptionWithDoc(qualified, error_names[i].doc, error_base, NULL);
        if (!t || PyModule_AddObject(mod, error_names[i].name, Py_NewRef(t)) < 0)
            return -1;
        error_types[error_names[i].code] = t;
    }
    error_types[TN_OK] = error_base;
    return 0;
}

PyMODINIT_FUNC PyInit__core(void)
{
    PyObject *mod = PyModule_Create(&module);
    if (!mod)
        return NULL;
    if (add_errors(mod) || add_type(mod, &tnp_view_type, "View") ||
        add_type(mod, &tnp_model_type, "Model") || add_type(mod, &tnp_scenario_type, "Scenario") ||
        add_type(mod, &tnp_state_type, "State") || add_type(mod, &tnp_control_type, "Control") ||
        add_type(mod, &tnp_damage_type, "Damage") || add_type(mod, &tnp_batch_type, "Batch") ||
        PyModule_AddStringConstant(mod, "version", TN_VERSION_STRING) ||
        PyModule_AddIntConstant(mod, "MAX_PUSHES", TN_MAX_PUSHES)) {
        Py_DECREF(mod);
        return NULL;
    }
    return mod;
}
