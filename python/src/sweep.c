/* Sweeps: a study's falls run into a dataset folder, as `tentou sweep` runs them. */
#include "core.h"

#include <unistd.h>

typedef struct sweep_ctx {
    PyObject *callback; /* or NULL */
    PyObject *last;     /* the last progress dict */
    int failed;         /* a Python exception is pending */
} sweep_ctx;

static PyObject *progress_dict(const tn_sweep_progress *p)
{
    return Py_BuildValue("{s:l,s:l,s:l,s:l,s:d}", "done", p->done, "total", p->total, "resumed",
                         p->resumed, "failed", p->failed, "seconds", p->seconds);
}

static int on_batch(const tn_sweep_progress *p, void *user)
{
    sweep_ctx *x = user;
    PyGILState_STATE gil = PyGILState_Ensure();
    PyObject *d = progress_dict(p);
    int stop = 0;
    if (!d) {
        stop = 1;
    } else {
        Py_XSETREF(x->last, Py_NewRef(d));
        if (x->callback) {
            PyObject *r = PyObject_CallFunctionObjArgs(x->callback, d, NULL);
            if (!r)
                stop = 1;
            else if (PyObject_IsTrue(r))
                stop = 2;
            Py_XDECREF(r);
        }
    }
    if (!stop && PyErr_CheckSignals() < 0) /* Ctrl-C: stop after this batch, resumable */
        stop = 1;
    Py_XDECREF(d);
    if (stop == 1)
        x->failed = 1;
    PyGILState_Release(gil);
    return stop;
}

PyObject *tnp_sweep(PyObject *self, PyObject *args, PyObject *kw)
{
    static char *names[] = {"study", "output", "threads", "resume", "callback", NULL};
    const char *path, *dir;
    int threads = 0, resume = 0, stopped = 0;
    PyObject *callback = Py_None, *out = NULL;
    tn_study *st;
    tn_status rc;
    tn_error err;
    sweep_ctx x;
    (void)self;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "ss|ipO", names, &path, &dir, &threads, &resume,
                                     &callback))
        return NULL;
    if (callback != Py_None && !PyCallable_Check(callback))
        return PyErr_Format(PyExc_TypeError, "callback must be callable");
    if (threads == 0) { /* every core, as tentou sweep */
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        threads = n > 0 ? (n > 256 ? 256 : (int)n) : 1;
    }
    if (!(st = tn_study_new()))
        return PyErr_NoMemory();
    tn_error_clear(&err);
    x.callback = callback == Py_None ? NULL : callback;
    x.last = NULL;
    x.failed = 0;
    Py_BEGIN_ALLOW_THREADS
    rc = tn_study_load(st, path, &err);
    if (rc == TN_OK)
        rc = tn_sweep_run(st, dir, threads, resume, on_batch, &x, &stopped, &err);
    Py_END_ALLOW_THREADS
    if (!x.failed) {
        if (rc != TN_OK)
            tnp_raise(&err);
        else
            out = Py_BuildValue("{s:s,s:i,s:O}", "status", stopped ? "stopped" : "complete",
                                "threads", threads, "progress", x.last ? x.last : Py_None);
    }
    Py_XDECREF(x.last);
    tn_study_free(st);
    return out;
}
