/* Trajectory CSV files: a writer (through tn_atomic_*) and a validating reader. */
#include "tentou/trajectory.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static const char *const root_cols[7] = {"root_x", "root_y", "root_z", "root_qw",
                                         "root_qx", "root_qy", "root_qz"};

/* What every column is and its unit, as header comments (readers skip '#' lines). */
static void put_column_notes(FILE *f, const tn_model *m)
{
    const char *first_link = m->link_name[0], *last_link = m->link_name[m->nlink - 1];
    fprintf(f, "# column time: simulated time (s)\n");
    if (m->floating) {
        fprintf(f, "# column root_x,root_y,root_z: the root link's (%s) origin in the world "
                   "frame (m; z up)\n", first_link);
        fprintf(f, "# column root_qw,root_qx,root_qy,root_qz: the root link's orientation, a "
                   "unit quaternion, w first\n");
    }
    if (m->ndof > 0)
        fprintf(f, "# column %s .. %s: the %d joint angles, in the body's DOF order (rad)\n",
                m->dof_name[0], m->dof_name[m->ndof - 1], m->ndof);
    fprintf(f, "# column %s_x,%s_y,%s_z .. %s_z: each link's origin in the world frame (m)\n",
            first_link, first_link, first_link, last_link);
}

tn_status tn_trajectory_open(tn_trajectory_writer *w, const tn_model *m, const char *path,
                             const tn_trajectory_info *info, tn_error *err)
{
    FILE *f;
    tn_status st;
    int i;
    memset(w, 0, sizeof *w);
    if ((st = tn_atomic_open(&w->out, path, err)))
        return st;
    f = w->out.fp;
    fprintf(f, "# tentou trajectory 1\n");
    if (info && info->body[0])
        fprintf(f, "# body: %s\n", info->body);
    if (info && info->ranges[0])
        fprintf(f, "# ranges: %s\n", info->ranges);
    if (info && info->scenario[0])
        fprintf(f, "# scenario: %s\n", info->scenario);
    put_column_notes(f, m);
    fprintf(f, "time");
    if (m->floating)
        for (i = 0; i < 7; i++)
            fprintf(f, ",%s", root_cols[i]);
    for (i = 0; i < m->ndof; i++)
        fprintf(f, ",%s", m->dof_name[i]);
    for (i = 0; i < m->nlink; i++)
        fprintf(f, ",%s_x,%s_y,%s_z", m->link_name[i], m->link_name[i], m->link_name[i]);
    fprintf(f, "\n");
    return TN_OK;
}

tn_status tn_trajectory_append(tn_trajectory_writer *w, const tn_model *m, const tn_state *s,
                               tn_error *err)
{
    FILE *f = w->out.fp;
    int i;
    if (!f)
        return tn_error_set(err, TN_ERR_ARG, w->out.path, 0, 0, "the trajectory is not open");
    fprintf(f, "%.9g", s->time);
    for (i = 0; i < m->nq; i++)
        fprintf(f, ",%.17g", s->q[i]);
    for (i = 0; i < m->nlink; i++)
        fprintf(f, ",%.9g,%.9g,%.9g", s->link_pos[i][0], s->link_pos[i][1], s->link_pos[i][2]);
    fputc('\n', f);
    w->frames++;
    return TN_OK;
}

tn_status tn_trajectory_commit(tn_trajectory_writer *w, tn_error *err)
{
    return tn_atomic_commit(&w->out, err);
}

void tn_trajectory_abort(tn_trajectory_writer *w)
{
    tn_atomic_abort(&w->out);
}

/* A trajectory being read: lines and the whole file are bounded, so that a file that is no
 * trajectory (`/dev/zero`, a binary, a runaway writer) is refused instead of read into memory. */
typedef struct reader {
    FILE *f;
    const char *path;
    char *line;          /* the current line, NUL-terminated, without its end of line */
    size_t cap;
    long bytes;          /* read so far */
    int lineno;
} reader;

static tn_status reader_open(reader *r, const char *path, tn_error *err)
{
    struct stat sb;
    memset(r, 0, sizeof *r);
    r->path = path;
    if (!(r->f = fopen(path, "r")))
        return tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot open the trajectory: %s",
                            strerror(errno));
    if (fstat(fileno(r->f), &sb) == 0 && S_ISREG(sb.st_mode) &&
        sb.st_size > TN_TRAJECTORY_MAX_FILE) {
        fclose(r->f);
        r->f = NULL;
        return tn_error_set(err, TN_ERR_PARSE, path, 0, 0,
                            "the trajectory is larger than %ld bytes", TN_TRAJECTORY_MAX_FILE);
    }
    return TN_OK;
}

static void reader_close(reader *r)
{
    if (r->f)
        fclose(r->f);
    free(r->line);
    r->f = NULL;
    r->line = NULL;
}

/* Reads the next line into r->line: TN_OK, TN_ERR_PARSE with *eof set at the end of the file,
 * or an error (a line or the file over its bound, out of memory). */
static tn_status read_line(reader *r, int *eof, tn_error *err)
{
    size_t n = 0;
    int c = 0;
    *eof = 0;
    if (!r->line && !(r->line = malloc(r->cap = 4096)))
        return tn_error_set(err, TN_ERR_NOMEM, r->path, 0, 0, "out of memory");
    r->lineno++;
    /* getc_unlocked: the reader's FILE is its own, and a lock per character was a tenth of a
     * trajectory's read time */
    while ((c = getc_unlocked(r->f)) != EOF) {
        if (++r->bytes > TN_TRAJECTORY_MAX_FILE)
            return tn_error_set(err, TN_ERR_PARSE, r->path, r->lineno, 0,
                                "the trajectory is larger than %ld bytes",
                                TN_TRAJECTORY_MAX_FILE);
        if (c == '\n')
            break;
        if (n + 2 > r->cap) {
            char *nb;
            if (r->cap >= TN_TRAJECTORY_MAX_LINE)
                return tn_error_set(err, TN_ERR_PARSE, r->path, r->lineno, 0,
                                    "line longer than %d bytes: not a trajectory",
                                    TN_TRAJECTORY_MAX_LINE - 1);
            if (!(nb = realloc(r->line, 2 * r->cap)))
                return tn_error_set(err, TN_ERR_NOMEM, r->path, r->lineno, 0, "out of memory");
            r->line = nb;
            r->cap *= 2;
        }
        r->line[n++] = (char)c;
    }
    if (c == EOF && n == 0) {
        *eof = 1;
        return TN_ERR_PARSE;
    }
    if (n > 0 && r->line[n - 1] == '\r')
        n--;
    r->line[n] = '\0';
    return TN_OK;
}

static void header_path(const char *line, const char *key, char *out, size_t size)
{
    size_t k = strlen(key);
    if (strncmp(line, key, k) == 0)
        snprintf(out, size, "%s", line + k);
}

tn_status tn_trajectory_read_info(const char *path, tn_trajectory_info *info, tn_error *err)
{
    reader r;
    int ok = 0, eof;
    tn_status st;
    memset(info, 0, sizeof *info);
    if ((st = reader_open(&r, path, err)) != TN_OK)
        return st;
    while ((st = read_line(&r, &eof, err)) == TN_OK) {
        if (r.line[0] != '#')
            break;
        if (strcmp(r.line, "# tentou trajectory 1") == 0)
            ok = 1;
        header_path(r.line, "# body: ", info->body, sizeof info->body);
        header_path(r.line, "# ranges: ", info->ranges, sizeof info->ranges);
        header_path(r.line, "# scenario: ", info->scenario, sizeof info->scenario);
    }
    reader_close(&r);
    if (st != TN_OK && !eof)
        return st;
    if (!ok)
        return tn_error_set(err, TN_ERR_PARSE, path, 1, 1,
                            "not a tentou trajectory (expected '# tentou trajectory 1')");
    return TN_OK;
}

void tn_trajectory_free(tn_trajectory *t)
{
    if (!t)
        return;
    free(t->time);
    free(t->q);
    t->time = t->q = NULL;
    t->nframe = 0;
}

/* Checks the header row names time, the root columns and the DOFs, in the model's order. */
static tn_status check_columns(char *line, const tn_model *m, const char *path, int lineno,
                               tn_error *err)
{
    char *tok = strtok(line, ",");
    int col = 0, i;
    if (!tok || strcmp(tok, "time") != 0)
        return tn_error_set(err, TN_ERR_SCHEMA, path, lineno, 1, "the first column must be 'time'");
    for (i = 0; i < m->nq; i++) {
        const char *want = m->floating && i < 7 ? root_cols[i] : m->dof_name[i - 7 * m->floating];
        tok = strtok(NULL, ",");
        col++;
        if (!tok || strcmp(tok, want) != 0)
            return tn_error_set(err, TN_ERR_SCHEMA, path, lineno, 0,
                                "column %d is '%s' but the model '%s' expects '%s'", col + 1,
                                tok ? tok : "(missing)", m->name, want);
    }
    return TN_OK;
}

tn_status tn_trajectory_load(tn_trajectory *t, const char *path, const tn_model *m, tn_error *err)
{
    reader r;
    char *line;
    size_t rows_cap = 0;
    int lineno, header_done = 0, eof;
    tn_status st;
    memset(t, 0, sizeof *t);
    t->nq = m->nq;
    if ((st = tn_trajectory_read_info(path, &t->info, err)) != TN_OK)
        return st;
    if ((st = reader_open(&r, path, err)) != TN_OK)
        return st;
    while ((st = read_line(&r, &eof, err)) == TN_OK) {
        char *p, *end;
        int i;
        line = r.line;
        lineno = r.lineno;
        if (line[0] == '#' || line[0] == '\0')
            continue;
        if (!header_done) {
            if ((st = check_columns(line, m, path, lineno, err)) != TN_OK)
                goto fail;
            header_done = 1;
            continue;
        }
        if ((size_t)t->nframe == rows_cap) {
            size_t nc = rows_cap ? 2 * rows_cap : 1024;
            double *nt = realloc(t->time, nc * sizeof *nt), *nq;
            if (nt)
                t->time = nt;
            nq = nt ? realloc(t->q, nc * (size_t)m->nq * sizeof *nq) : NULL;
            if (!nt || !nq) {
                st = tn_error_set(err, TN_ERR_NOMEM, path, lineno, 0, "out of memory");
                goto fail;
            }
            t->q = nq;
            rows_cap = nc;
        }
        p = line;
        for (i = -1; i < m->nq; i++) {
            double x = strtod(p, &end);
            if (end == p || (*end != ',' && *end != '\0')) {
                st = tn_error_set(err, TN_ERR_PARSE, path, lineno, (int)(p - line) + 1,
                                  "expected a number");
                goto fail;
            }
            if (i < 0)
                t->time[t->nframe] = x;
            else
                t->q[(size_t)t->nframe * (size_t)m->nq + (size_t)i] = x;
            p = *end ? end + 1 : end;
            if (!*end && i + 1 < m->nq) {
                st = tn_error_set(err, TN_ERR_PARSE, path, lineno, 0,
                                  "row has %d values, the model needs %d", i + 2, m->nq + 1);
                goto fail;
            }
        }
        t->nframe++;
    }
    if (!eof)
        goto fail;
    if (!header_done) {
        st = tn_error_set(err, TN_ERR_PARSE, path, r.lineno - 1, 0, "no header row");
        goto fail;
    }
    reader_close(&r);
    return TN_OK;
fail:
    reader_close(&r);
    tn_trajectory_free(t);
    return st;
}
