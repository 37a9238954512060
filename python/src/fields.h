/* Tables of the library's arrays that the binding hands out as views: name, offset in the
 * struct, element type, and shape in terms of the model's sizes. */
#ifndef TENTOU_PY_FIELDS_H
#define TENTOU_PY_FIELDS_H

#include <stddef.h>

#include "core.h"

/* rows of a field: by the model's counts */
enum { ROWS_LINK, ROWS_DOF, ROWS_NQ, ROWS_NV, ROWS_GEOM };

typedef struct tnp_field {
    const char *name;
    size_t offset;   /* of the array in its struct */
    char fmt;        /* 'd', 'i' or 'B' */
    int rows;        /* ROWS_* */
    int cols, cols2; /* trailing extents, 0 when absent */
} tnp_field;

/* The view of the field called name of the struct at base (owned by owner), or NULL with
 * KeyError set. */
PyObject *tnp_field_view(PyObject *owner, void *base, const tn_model *m, const tnp_field *table,
                         const char *name, int readonly);
/* The names of a table as a tuple of str. */
PyObject *tnp_field_names(const tnp_field *table);

#endif
