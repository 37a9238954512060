/* Reads a trajectory file (the "tentou trajectory 1" CSV) against a model: columns are found by
 * name, every model coordinate must have one, and the recorded link positions, when present,
 * must agree with the model's kinematics -- a file recorded with another body is refused. */
#include "viewer.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LINE_MAX_LEN 65536
#define MAX_COLS (1 + TN_MAX_NQ + 3 * TN_MAX_LINKS)
/* recorded link positions may differ from the model's by rounding only (m) */
#define LINK_TOLERANCE 1e-3

static const char *const root_cols[7] = {"root_x", "root_y", "root_z", "root_qw",
                                         "root_qx", "root_qy", "root_qz"};

/* copies the value of a "# key: value" comment into out when the key matches */
static void header_value(const char *line, const char *key, char *out, size_t n)
{
    size_t k = strlen(key);
    const char *p = line + 1;
    while (*p == ' ')
        p++;
    if (strncmp(p, key, k) || p[k] != ':')
        return;
    p += k + 1;
    while (*p == ' ')
        p++;
    snprintf(out, n, "%s", p);
    k = strlen(out);
    while (k > 0 && (out[k - 1] == '\n' || out[k - 1] == '\r' || out[k - 1] == ' '))
        out[--k] = 0;
}

int tnv_traj_info(const char *path, char *body, char *ranges, char *scenario, size_t n)
{
    FILE *f = fopen(path, "r");
    char line[4096];
    int lineno = 0;
    body[0] = ranges[0] = scenario[0] = 0;
    if (!f)
        return tnv_fail("%s: cannot open: %s", path, strerror(errno));
    while (fgets(line, sizeof line, f) && line[0] == '#') {
        lineno++;
        if (lineno == 1 && strncmp(line, "# tentou trajectory 1", 21)) {
            fclose(f);
            return tnv_fail("%s:1: not a tentou trajectory (first line must be "
                            "'# tentou trajectory 1')", path);
        }
        header_value(line, "body", body, n);
        header_value(line, "ranges", ranges, n);
        header_value(line, "scenario", scenario, n);
    }
    fclose(f);
    if (lineno == 0)
        return tnv_fail("%s:1: not a tentou trajectory (first line must be "
                        "'# tentou trajectory 1')", path);
    return 0;
}

/* splits line at commas in place; returns the field count or -1 when there are too many */
static int split(char *line, char **field, int max)
{
    int n = 0;
    char *p = line;
    size_t len = strlen(line);
    while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r'))
        line[--len] = 0;
    for (;;) {
        if (n >= max)
            return -1;
        field[n++] = p;
        p = strchr(p, ',');
        if (!p)
            break;
        *p++ = 0;
    }
    return n;
}

int tnv_traj_load(const char *path, const tn_model *m, int *nframe_out, double **time_out,
                  double **q_out)
{
    FILE *f = fopen(path, "r");
    char *line = malloc(LINE_MAX_LEN), *field[MAX_COLS];
    int col_q[TN_MAX_NQ], col_link[TN_MAX_LINKS], col_time = -1, ncol = -1, lineno = 0;
    int nframe = 0, cap = 0, i, j, l, rc = -1;
    double *time = NULL, *q = NULL;
    tn_state *s = tn_state_new(m);
    *nframe_out = 0;
    *time_out = *q_out = NULL;
    if (!f || !line || !s) {
        if (!f)
            tnv_fail("%s: cannot open: %s", path, strerror(errno));
        else
            tnv_fail("out of memory");
        goto done;
    }
    while (fgets(line, LINE_MAX_LEN, f)) {
        int n;
        lineno++;
        if (!strchr(line, '\n') && !feof(f)) {
            tnv_fail("%s:%d: line longer than %d bytes", path, lineno, LINE_MAX_LEN - 1);
            goto done;
        }
        if (line[0] == '#' || line[0] == '\n' || line[0] == '\r')
            continue;
        n = split(line, field, MAX_COLS);
        if (n < 0) {
            tnv_fail("%s:%d: more than %d columns", path, lineno, MAX_COLS);
            goto done;
        }
        if (ncol < 0) {
            /* the header row: find every column the model needs */
            ncol = n;
            for (i = 0; i < m->nq; i++)
                col_q[i] = -1;
            for (l = 0; l < m->nlink; l++)
                col_link[l] = -1;
            for (i = 0; i < n; i++) {
                const char *name = field[i];
                size_t len = strlen(name);
                int found = 0;
                if (!strcmp(name, "time")) {
                    col_time = i;
                    continue;
                }
                for (j = 0; m->floating && j < 7; j++)
                    if (!strcmp(name, root_cols[j]))
                        col_q[j] = i, found = 1;
                for (j = 0; !found && j < m->ndof; j++)
                    if (!strcmp(name, m->dof_name[j]))
                        col_q[7 * m->floating + j] = i, found = 1;
                if (!found && len > 2 && !strcmp(name + len - 2, "_x")) {
                    char link[TN_NAME_MAX];
                    snprintf(link, sizeof link, "%.*s", (int)(len - 2), name);
                    l = tn_model_link_index(m, link);
                    if (l >= 0 && i + 2 < n) {
                        col_link[l] = i;
                        found = 1;
                    }
                }
                if (!found && len > 2 && (!strcmp(name + len - 2, "_y") ||
                                          !strcmp(name + len - 2, "_z"))) {
                    char link[TN_NAME_MAX];
                    snprintf(link, sizeof link, "%.*s", (int)(len - 2), name);
                    found = tn_model_link_index(m, link) >= 0;
                }
                if (!found) {
                    tnv_fail("%s:%d: column '%s' names nothing in body '%s': the trajectory "
                             "does not match the model", path, lineno, name, m->name);
                    goto done;
                }
            }
            if (col_time < 0) {
                tnv_fail("%s:%d: no 'time' column", path, lineno);
                goto done;
            }
            for (i = 0; i < m->nq; i++) {
                if (col_q[i] < 0) {
                    const char *what = m->floating && i < 7 ? root_cols[i]
                                                            : m->dof_name[i - 7 * m->floating];
                    tnv_fail("%s:%d: no column '%s': the trajectory does not match body '%s'",
                             path, lineno, what, m->name);
                    goto done;
                }
            }
            continue;
        }
        if (n != ncol) {
            tnv_fail("%s:%d: %d fields, the header has %d", path, lineno, n, ncol);
            goto done;
        }
        if (nframe == cap) {
            int nc = cap ? 2 * cap : 256;
            double *t2 = realloc(time, sizeof(double) * (size_t)nc);
            double *q2;
            if (t2)
                time = t2;
            q2 = t2 ? realloc(q, sizeof(double) * (size_t)nc * (size_t)m->nq) : NULL;
            if (!q2) {
                tnv_fail("out of memory reading %s", path);
                goto done;
            }
            q = q2;
            cap = nc;
        }
        for (i = 0; i < n; i++) {
            char *end;
            double v;
            errno = 0;
            v = strtod(field[i], &end);
            if (end == field[i] || *end || !isfinite(v)) {
                tnv_fail("%s:%d: field %d ('%s') is not a finite number", path, lineno, i + 1,
                         field[i]);
                goto done;
            }
            if (i == col_time)
                time[nframe] = v;
        }
        if (nframe > 0 && time[nframe] < time[nframe - 1]) {
            tnv_fail("%s:%d: time goes backwards (%g after %g)", path, lineno, time[nframe],
                     time[nframe - 1]);
            goto done;
        }
        for (i = 0; i < m->nq; i++)
            q[(size_t)nframe * m->nq + i] = strtod(field[col_q[i]], NULL);
        if (m->floating) {
            double *qq = q + (size_t)nframe * m->nq + 3;
            double nn = sqrt(qq[0] * qq[0] + qq[1] * qq[1] + qq[2] * qq[2] + qq[3] * qq[3]);
            if (fabs(nn - 1) > 1e-3) {
                tnv_fail("%s:%d: root quaternion has norm %g, not 1", path, lineno, nn);
                goto done;
            }
            for (i = 0; i < 4; i++)
                qq[i] /= nn;
        }
        /* recorded link origins must be where this model puts them */
        memcpy(s->q, q + (size_t)nframe * m->nq, sizeof(double) * (size_t)m->nq);
        tn_kinematics(m, s);
        for (l = 0; l < m->nlink; l++) {
            double d = 0;
            if (col_link[l] < 0)
                continue;
            for (j = 0; j < 3; j++) {
                double e = strtod(field[col_link[l] + j], NULL) - s->link_pos[l][j];
                d += e * e;
            }
            if (sqrt(d) > LINK_TOLERANCE) {
                tnv_fail("%s:%d: link '%s' was recorded %.3f m from where body '%s' puts it: "
                         "the trajectory does not match the model", path, lineno,
                         m->link_name[l], sqrt(d), m->name);
                goto done;
            }
        }
        nframe++;
    }
    if (ncol < 0 || nframe == 0) {
        tnv_fail("%s: no frames", path);
        goto done;
    }
    *nframe_out = nframe;
    *time_out = time;
    *q_out = q;
    time = q = NULL;
    rc = 0;
done:
    if (f)
        fclose(f);
    free(line);
    free(time);
    free(q);
    tn_state_free(s);
    return rc;
}
