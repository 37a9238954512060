/* Field tables: a library array by name, as a view shaped by the model's sizes. */
#include "fields.h"

#include <string.h>

PyObject *tnp_field_view(PyObject *owner, void *base, const tn_model *m, const tnp_field *table,
                         const char *name, int readonly)
{
    const tnp_field *f;
    for (f = table; f->name; f++) {
        Py_ssize_t dims[3];
        int ndim = 1;
        if (strcmp(f->name, name))
            continue;
        dims[0] = f->rows == ROWS_LINK ? m->nlink : f->rows == ROWS_DOF ? m->ndof
                : f->rows == ROWS_NQ ? m->nq : f->rows == ROWS_GEOM ? m->ngeom : m->nv;
        if (f->cols)
            dims[ndim++] = f->cols;
        if (f->cols2)
            dims[ndim++] = f->cols2;
        return tnp_view(owner, (char *)base + f->offset, f->fmt, readonly, ndim, dims);
    }
    return PyErr_Format(PyExc_KeyError, "no array named '%s'", name);
}

PyObject *tnp_field_names(const tnp_field *table)
{
    const tnp_field *f;
    Py_ssize_t n = 0, i;
    PyObject *t;
    for (f = table; f->name; f++)
        n++;
    if (!(t = PyTuple_New(n)))
        return NULL;
    for (i = 0; i < n; i++) {
        PyObject *s = PyUnicode_FromString(table[i].name);
        if (!s) {
            Py_DECREF(t);
            return NULL;
        }
        PyTuple_SET_ITEM(t, i, s);
    }
    return t;
}
