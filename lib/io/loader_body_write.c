/* A body file for another subject: the body file's own text, comments and all, with its
 * top-level stature, mass and sex replaced. Loading it runs the very computation
 * tn_model_load_sized runs on the original with that subject, so the two models are the same
 * bits, and the file stays what a reader of docs/model-format.md expects: segment fractions
 * of the subject's stature and mass. */
#include "tentou/loader.h"
#include "loader_yaml.h"

#include <stdlib.h>
#include <string.h>

/* the byte offset of the 1-based (line, column) mark of libyaml in text: lines end at LF,
 * CR LF or CR, columns count characters (UTF-8 sequences); -1 past the end */
static long mark_offset(const char *text, size_t len, int line, int column)
{
    size_t at = 0;
    int l = 1, c = 1;
    if (len >= 3 && !memcmp(text, "\xEF\xBB\xBF", 3)) /* a byte order mark is no column */
        at = 3;
    while (at < len && (l < line || c < column)) {
        unsigned char ch = (unsigned char)text[at];
        if (l < line) {
            at++;
            if (ch == '\n' || (ch == '\r' && !(at < len && text[at] == '\n')))
                l++;
            continue;
        }
        at++; /* a character of the line: past its continuation bytes */
        while (at < len && ((unsigned char)text[at] & 0xC0) == 0x80)
            at++;
        c++;
    }
    return l == line && c == column ? (long)at : -1;
}

typedef struct edit {
    long at, len;       /* bytes of the original text replaced */
    char value[40];     /* by these */
} edit;

/* the span in text of the top-level scalar n: plain as its text, or in single or double
 * quotes around it (a body's stature, mass and sex need no escapes) */
static tn_status scalar_span(const char *path, const char *text, size_t len, const tni_ynode *n,
                             edit *e, tn_error *err)
{
    long at = mark_offset(text, len, n->line, n->column);
    size_t k = strlen(n->text);
    if (at >= 0 && n->kind == TNI_YSCALAR) {
        const char *p = text + at, *end = text + len;
        if (!n->quoted && (size_t)(end - p) >= k && !memcmp(p, n->text, k)) {
            e->at = at;
            e->len = (long)k;
            return TN_OK;
        }
        if (n->quoted && (*p == '"' || *p == '\'') && (size_t)(end - p) >= k + 2 &&
            !memcmp(p + 1, n->text, k) && p[k + 1] == *p) {
            e->at = at;
            e->len = (long)k + 2;
            return TN_OK;
        }
    }
    return tn_error_set(err, TN_ERR_PARSE, path, n->line, n->column,
                        "'%s' is written in a way this writer cannot replace (give it as a "
                        "plain value on its own line)", n->key);
}

/* x in the fewest significant digits that read back as x */
static void shortest(double x, char *out, size_t size)
{
    int digits;
    for (digits = 1; digits < 17; digits++) {
        snprintf(out, size, "%.*g", digits, x);
        if (strtod(out, NULL) == x)
            return;
    }
    snprintf(out, size, "%.17g", x);
}

/* the replacement of top-level key of f (required by the body schema) */
static tn_status replace(const tni_yfile *f, const char *text, size_t len, const char *key,
                         const char *value, edit *e, tn_error *err)
{
    const tni_ynode *n;
    tn_status st;
    if ((st = tni_yaml_need(f, f->root, key, &n, err)) ||
        (st = scalar_span(f->path, text, len, n, e, err)))
        return st;
    snprintf(e->value, sizeof e->value, "%s", value);
    return TN_OK;
}

/* the first line: what the file is, its control characters shown as '?' */
static void header(FILE *out, const char *body_path, const tn_body_size *size)
{
    char v[40];
    const char *p, *sep = "";
    fputs("# ", out);
    for (p = body_path; *p; p++)
        fputc((unsigned char)*p < 0x20 || *p == 0x7f ? '?' : *p, out);
    if (!size || (size->stature <= 0 && size->mass <= 0 && size->sex < 0)) {
        fputs(" as it is\n", out);
        return;
    }
    fputs(" scaled to a subject of", out);
    if (size->stature > 0) {
        shortest(size->stature, v, sizeof v);
        fprintf(out, " %s m", v);
        sep = ",";
    }
    if (size->mass > 0) {
        shortest(size->mass, v, sizeof v);
        fprintf(out, "%s %s kg", sep, v);
        sep = ",";
    }
    if (size->sex >= 0)
        fprintf(out, "%s %s", sep, size->sex ? "female" : "male");
    fputs(": that file with its stature, mass and sex replaced\n", out);
}

static int by_offset(const void *a, const void *b)
{
    long x = ((const edit *)a)->at, y = ((const edit *)b)->at;
    return (x > y) - (x < y);
}

tn_status tn_body_fwrite_sized(const char *body_path, const tn_body_size *size, FILE *out,
                               tn_error *err)
{
    static const char *const sex_names[] = {"male", "female"};
    tn_model *m = malloc(sizeof *m);
    char *text = NULL, value[40];
    size_t len = 0, n = strlen(body_path);
    tni_yfile f;
    edit e[3];
    int ne = 0, k;
    long at = 0;
    tn_status st;
    memset(&f, 0, sizeof f);
    if (n > 5 && !strcmp(body_path + n - 5, ".urdf")) {
        free(m);
        return tn_error_set(err, TN_ERR_ARG, body_path, 0, 0,
                            "a robot's URDF is not a body file: it has no subject to scale");
    }
    if (!m)
        return tn_error_set(err, TN_ERR_NOMEM, body_path, 0, 0, "out of memory");
    /* the body must load for this subject: then the written file loads as it does */
    st = tn_model_load_sized(m, body_path, NULL, size, err);
    free(m);
    if (st || (st = tni_yaml_read(body_path, &text, &len, err)) ||
        (st = tni_yaml_parse(&f, body_path, text, len, err)))
        goto done;
    if (size && size->stature > 0) {
        shortest(size->stature, value, sizeof value);
        if ((st = replace(&f, text, len, "stature", value, &e[ne++], err)))
            goto done;
    }
    if (size && size->mass > 0) {
        shortest(size->mass, value, sizeof value);
        if ((st = replace(&f, text, len, "mass", value, &e[ne++], err)))
            goto done;
    }
    if (size && size->sex >= 0 &&
        (st = replace(&f, text, len, "sex", sex_names[size->sex], &e[ne++], err)))
        goto done;
    qsort(e, (size_t)ne, sizeof e[0], by_offset);
    header(out, body_path, size);
    if (len >= 3 && !memcmp(text, "\xEF\xBB\xBF", 3))
        at = 3; /* no byte order mark after the comment */
    for (k = 0; k < ne; k++) {
        fwrite(text + at, 1, (size_t)(e[k].at - at), out);
        fputs(e[k].value, out);
        at = e[k].at + e[k].len;
    }
    fwrite(text + at, 1, len - (size_t)at, out);
    if (ferror(out))
        st = tn_error_set(err, TN_ERR_IO, body_path, 0, 0, "cannot write the sized body");
done:
    tni_yaml_free(&f);
    free(text);
    return st;
}

tn_status tn_body_write_sized(const char *body_path, const tn_body_size *size,
                              const char *path, tn_error *err)
{
    tn_atomic_file af;
    tn_status st;
    if ((st = tn_atomic_open(&af, path, err)))
        return st;
    if ((st = tn_body_fwrite_sized(body_path, size, af.fp, err))) {
        tn_atomic_abort(&af);
        return st;
    }
    return tn_atomic_commit(&af, err);
}
