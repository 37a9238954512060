/* The range table: every DOF's movable range and start angle for one age group. */
#include "tentou/loader.h"
#include "loader_yaml.h"
#include "engine/spatial.h"

#include <string.h>


static const char *const table_keys[] = {"name", "description", "dofs", NULL};
static const char *const entry_keys[] = {"min", "max", "start", NULL};

/* Reads the table into range/start (radians) without touching m. */
static tn_status read_table(const tn_model *m, const tni_yfile *f, double (*range)[2],
                            double *start, tn_error *err)
{
    const tni_ynode *root = f->root, *dofs, *e, *n;
    const char *text;
    char seen[TN_MAX_DOFS];
    tn_status st;
    int j;

    if ((st = tni_yaml_map(f, root, table_keys, err)) ||
        (st = tni_yaml_key_string(f, root, "name", 0, &text, err)) ||
        (st = tni_yaml_key_string(f, root, "description", 0, &text, err)) ||
        (st = tni_yaml_need(f, root, "dofs", &dofs, err)) ||
        (st = tni_yaml_map(f, dofs, NULL, err)))
        return st;
    memset(seen, 0, sizeof seen);
    for (e = dofs->child; e; e = e->next) {
        double lo, hi, s;
        if ((j = tn_model_dof_index(m, e->key)) < 0)
            return tni_yaml_key_error(f, e, err, "the body has no DOF '%.60s'", e->key);
        if ((st = tni_yaml_map(f, e, entry_keys, err)) ||
            (st = tni_yaml_key_number(f, e, "min", 1, &lo, err)) ||
            (st = tni_yaml_key_number(f, e, "max", 1, &hi, err)) ||
            (st = tni_yaml_key_number(f, e, "start", 1, &s, err)))
            return st;
        if (lo > hi)
            return tni_yaml_error(f, tni_yaml_get(e, "min"), err,
                                  "min %g is greater than max %g for '%s'", lo, hi, e->key);
        n = tni_yaml_get(e, "start");
        if (s < lo || s > hi)
            return tni_yaml_error(f, n, err, "start %g is outside the range [%g, %g] of '%s'",
                                  s, lo, hi, e->key);
        range[j][0] = lo * tn_model_dof_unit(m, j);
        range[j][1] = hi * tn_model_dof_unit(m, j);
        start[j] = s * tn_model_dof_unit(m, j);
        seen[j] = 1;
    }
    for (j = 0; j < m->ndof; j++)
        if (!seen[j])
            return tni_yaml_key_error(f, dofs, err, "DOF '%s' of the body is missing from the table",
                                  m->dof_name[j]);
    return TN_OK;
}

tn_status tn_model_apply_ranges(tn_model *m, const char *ranges_path, tn_error *err)
{
    double range[TN_MAX_DOFS][2], start[TN_MAX_DOFS];
    tni_yfile f;
    tn_status st;
    if (!m || m->nlink < 1)
        return tn_error_set(err, TN_ERR_ARG, ranges_path, 0, 0,
                            "no model to apply the range table to");
    if ((st = tni_yaml_load(&f, ranges_path, err)))
        return st;
    st = read_table(m, &f, range, start, err);
    tni_yaml_free(&f);
    if (st)
        return st;
    /* all checked: only now does m change */
    memcpy(m->dof_range, range, sizeof range[0] * (size_t)m->ndof);
    memcpy(m->dof_start, start, sizeof start[0] * (size_t)m->ndof);
    tn_error_clear(err);
    return TN_OK;
}
