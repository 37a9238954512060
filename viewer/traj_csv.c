/* Checks a trajectory loaded by tn_trajectory_load beyond its column names: every value finite,
 * time never going back, unit root quaternions, and the recorded link positions where this
 * model's kinematics put them -- so a file recorded with another body (same names, other
 * sizes) is refused instead of drawn wrong. */
#include "viewer.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LINE_MAX_LEN TN_TRAJECTORY_MAX_LINE /* the library reader's bounds */
#define MAX_COLS (1 + TN_MAX_NQ + 3 * TN_MAX_LINKS)
/* recorded link positions may differ from the model's by print rounding only (m) */
#define LINK_TOLERANCE 1e-3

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

/* the frames themselves: finite, ordered, unit quaternions (normalized in place) */
static int check_frames(const char *path, const tn_model *m, tn_trajectory *t)
{
    int i, k;
    if (t->nframe < 1)
        return tnv_fail_at(path, 0, "no frames");
    for (i = 0; i < t->nframe; i++) {
        double *q = t->q + (size_t)i * m->nq;
        if (!isfinite(t->time[i]))
            return tnv_fail_at(path, 0, "frame %d: time is not finite", i + 1);
        if (i > 0 && t->time[i] < t->time[i - 1])
            return tnv_fail_at(path, 0, "frame %d: time goes backwards (%g after %g)", i + 1,
                            t->time[i], t->time[i - 1]);
        for (k = 0; k < m->nq; k++)
            if (!isfinite(q[k]))
                return tnv_fail_at(path, 0, "frame %d: coordinate %d is not finite", i + 1, k + 1);
        if (m->floating) {
            double n = sqrt(q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6]);
            if (fabs(n - 1) > 1e-3)
                return tnv_fail_at(path, 0, "frame %d: root quaternion has norm %g, not 1", i + 1, n);
            for (k = 3; k < 7; k++)
                q[k] /= n;
        }
    }
    return 0;
}

int tnv_traj_verify(const char *path, const tn_model *m, tn_trajectory *t)
{
    FILE *f;
    char *line, *field[MAX_COLS];
    int col_link[TN_MAX_LINKS], ncol = -1, lineno = 0, frame = 0, l, j, rc = -1;
    long bytes = 0;
    tn_state *s;
    if (check_frames(path, m, t))
        return -1;
    f = fopen(path, "r");
    line = malloc(LINE_MAX_LEN);
    s = tn_state_new(m);
    if (!f || !line || !s) {
        if (!f)
            tnv_fail_at(path, 0, "cannot open: %s", strerror(errno));
        else
            tnv_fail("out of memory");
        goto done;
    }
    while (fgets(line, LINE_MAX_LEN, f)) {
        int n;
        lineno++;
        if (!strchr(line, '\n') && !feof(f)) {
            tnv_fail_at(path, lineno, "line longer than %d bytes", LINE_MAX_LEN - 1);
            goto done;
        }
        bytes += (long)strlen(line);
        if (bytes > TN_TRAJECTORY_MAX_FILE) { /* the file grew since it was loaded */
            tnv_fail("%s: larger than %ld bytes", path, TN_TRAJECTORY_MAX_FILE);
            goto done;
        }
        if (line[0] == '#' || line[0] == '\n' || line[0] == '\r')
            continue;
        n = split(line, field, MAX_COLS);
        if (n < 0) {
            tnv_fail_at(path, lineno, "more than %d columns", MAX_COLS);
            goto done;
        }
        if (ncol < 0) {
            /* the header row: where each link's x column is; anything unknown is refused */
            ncol = n;
            for (l = 0; l < m->nlink; l++)
                col_link[l] = -1;
            for (j = 1 + m->nq; j < n; j++) {
                char link[TN_NAME_MAX];
                size_t len = strlen(field[j]);
                int ok = len > 2 && field[j][len - 2] == '_' && len - 2 < TN_NAME_MAX;
                if (ok) {
                    snprintf(link, sizeof link, "%.*s", (int)(len - 2), field[j]);
                    l = tn_model_link_index(m, link);
                    ok = l >= 0 && strchr("xyz", field[j][len - 1]);
                    if (ok && field[j][len - 1] == 'x' && j + 2 < n)
                        col_link[l] = j;
                }
                if (!ok) {
                    tnv_fail_at(path, lineno, "column '%s' names no link of body '%s': the "
                                "trajectory does not match the model", field[j], m->name);
                    goto done;
                }
            }
            continue;
        }
        if (n != ncol) {
            tnv_fail_at(path, lineno, "%d fields, the header has %d", n, ncol);
            goto done;
        }
        if (frame >= t->nframe)
            break;
        memcpy(s->q, t->q + (size_t)frame * m->nq, sizeof(double) * (size_t)m->nq);
        tn_kinematics(m, s);
        for (l = 0; l < m->nlink; l++) {
            double d = 0;
            if (col_link[l] < 0)
                continue;
            for (j = 0; j < 3; j++) {
                char *end;
                double e = strtod(field[col_link[l] + j], &end) - s->link_pos[l][j];
                if (end == field[col_link[l] + j] || *end) {
                    tnv_fail_at(path, lineno, "'%s' is not a number", field[col_link[l] + j]);
                    goto done;
                }
                d += e * e;
            }
            if (!(sqrt(d) <= LINK_TOLERANCE)) {
                tnv_fail_at(path, lineno, "link '%s' was recorded %.3f m from where body '%s' "
                            "puts it: the trajectory does not match the model",
                            m->link_name[l], sqrt(d), m->name);
                goto done;
            }
        }
        frame++;
    }
    rc = 0;
done:
    if (f)
        fclose(f);
    free(line);
    tn_state_free(s);
    return rc;
}
