/* The YAML layer: libyaml events into a tree of marked nodes, and typed getters over it. */
#include "loader_yaml.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#define TNI_YAML_MAX_FILE (16L * 1024 * 1024) /* larger files are refused, not read */

/* The nodes and strings of a tree are cut from blocks of YBLOCK bytes (a larger one gets a
 * block of its own), all freed together: one malloc for a hundred nodes rather than one each,
 * which is most of a small file's load time under a checking allocator. Under AddressSanitizer
 * each piece is followed by YRED poisoned bytes and a block's unused tail stays poisoned, so a
 * read past a string or a node is caught as it would be with one malloc each. */
#if defined(__SANITIZE_ADDRESS__)
#define TNI_YAML_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TNI_YAML_ASAN 1
#endif
#endif
#ifdef TNI_YAML_ASAN
#include <sanitizer/asan_interface.h>
#define YRED 16
#else
#define ASAN_POISON_MEMORY_REGION(p, n) ((void)(p), (void)(n))
#define ASAN_UNPOISON_MEMORY_REGION(p, n) ((void)(p), (void)(n))
#define YRED 0
#endif
#define YBLOCK 8192

struct tni_yblock {
    struct tni_yblock *next;
    size_t used, cap;                           /* payload bytes taken, and in all */
    union { double d; long l; void *p; } align; /* keeps the payload aligned */
};

static void *yalloc(tni_yfile *f, size_t n)
{
    struct tni_yblock *b = f->mem;
    size_t unit = sizeof b->align, need = (n + YRED + unit - 1) / unit * unit;
    char *p;
    if (!b || b->cap - b->used < need) {
        size_t cap = need > YBLOCK ? need : YBLOCK;
        struct tni_yblock *nb = malloc(sizeof *nb + cap);
        if (!nb)
            return NULL;
        nb->used = 0;
        nb->cap = cap;
        ASAN_POISON_MEMORY_REGION(nb + 1, cap);
        if (b && need > YBLOCK) { /* behind the current block, which keeps its room */
            nb->next = b->next;
            b->next = nb;
        } else {
            nb->next = b;
            f->mem = nb;
        }
        b = nb;
    }
    p = (char *)(b + 1) + b->used;
    b->used += need;
    ASAN_UNPOISON_MEMORY_REGION(p, n);
    memset(p, 0, n);
    return p;
}

static char *ystrdup(tni_yfile *f, const char *s, size_t len)
{
    char *d = yalloc(f, len + 1);
    if (d) {
        memcpy(d, s, len);
        d[len] = '\0';
    }
    return d;
}

void tni_yaml_free(tni_yfile *f)
{
    struct tni_yblock *b, *next;
    if (!f)
        return;
    for (b = f->mem; b; b = next) {
        next = b->next;
        free(b);
    }
    f->mem = NULL;
    f->root = NULL;
}

/* ---- parsing: recursive descent over the event stream ---- */

typedef struct yparse {
    yaml_parser_t parser;
    yaml_event_t ev;   /* the current event */
    int have_ev;       /* 1 while ev must be deleted */
    tni_yfile *f;
    tn_error *err;
    const char *text;  /* the input, to place reader errors */
    size_t len;
} yparse;

static tn_status parse_fail(yparse *y, tn_status code, yaml_mark_t mark, const char *fmt,
                            const char *arg)
{
    char msg[200];
    snprintf(msg, sizeof msg, fmt, arg);
    return tn_error_set(y->err, code, y->f->path, (int)mark.line + 1, (int)mark.column + 1, "%s",
                        msg);
}

/* Deletes the current event and reads the next one. */
static tn_status next_event(yparse *y)
{
    if (y->have_ev) {
        yaml_event_delete(&y->ev);
        y->have_ev = 0;
    }
    if (!yaml_parser_parse(&y->parser, &y->ev)) {
        const char *problem = y->parser.problem ? y->parser.problem : "unknown problem";
        if (y->parser.error == YAML_MEMORY_ERROR)
            return tn_error_set(y->err, TN_ERR_NOMEM, y->f->path, 0, 0, "out of memory");
        if (y->parser.error == YAML_READER_ERROR) {
            /* the reader reports a byte offset: count lines up to it */
            size_t i, off = y->parser.problem_offset;
            int line = 1, col = 1;
            for (i = 0; i < off && i < y->len; i++, col++)
                if (y->text[i] == '\n') {
                    line++;
                    col = 0;
                }
            return tn_error_set(y->err, TN_ERR_PARSE, y->f->path, line, col, "invalid YAML: %s",
                                problem);
        }
        return parse_fail(y, TN_ERR_PARSE, y->parser.problem_mark, "invalid YAML: %s", problem);
    }
    y->have_ev = 1;
    return TN_OK;
}

static tni_ynode *new_node(yparse *y, tni_ykind kind, const tni_ynode *parent)
{
    tni_ynode *n = yalloc(y->f, sizeof *n);
    if (!n) {
        tn_error_set(y->err, TN_ERR_NOMEM, y->f->path, 0, 0, "out of memory");
        return NULL;
    }
    n->kind = kind;
    n->line = (int)y->ev.start_mark.line + 1;
    n->column = (int)y->ev.start_mark.column + 1;
    n->text = "";
    n->parent = parent;
    return n;
}

static void append(tni_ynode *parent, tni_ynode **last, tni_ynode *child)
{
    if (*last)
        (*last)->next = child;
    else
        parent->child = child;
    *last = child;
    parent->n++;
}

static tn_status check_plain(yparse *y, const yaml_char_t *anchor, const yaml_char_t *tag,
                             int implicit)
{
    if (anchor)
        return parse_fail(y, TN_ERR_PARSE, y->ev.start_mark, "%s", "anchors are not supported");
    if (tag && !implicit)
        return parse_fail(y, TN_ERR_PARSE, y->ev.start_mark, "%s", "tags are not supported");
    return TN_OK;
}

static tn_status parse_node(yparse *y, const tni_ynode *parent, int depth, tni_ynode **out);

static tn_status parse_sequence(yparse *y, tni_ynode *seq, int depth)
{
    tni_ynode *last = NULL, *child;
    tn_status st;
    for (;;) {
        if ((st = next_event(y)))
            return st;
        if (y->ev.type == YAML_SEQUENCE_END_EVENT)
            return TN_OK;
        if ((st = parse_node(y, seq, depth + 1, &child)))
            return st;
        append(seq, &last, child);
    }
}

/* The keys of one mapping, as an open-addressing hash set of its members, so that the
 * duplicate check costs O(1) per key instead of a scan of the earlier ones. */
typedef struct keyset {
    const tni_ynode **slot; /* members by hash of their key; NULL is empty */
    size_t cap;             /* a power of two, at least twice the members */
} keyset;

static size_t key_hash(const char *s)
{
    size_t h = 2166136261u; /* FNV-1a */
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 16777619u;
    return h;
}

/* The slot of key: holding the member that has it already, or empty (NULL) for a new one;
 * grows the table first so that it stays at most half full */
static const tni_ynode **keyset_find(keyset *ks, const char *key, int count, int *nomem)
{
    size_t i;
    if ((size_t)count * 2 >= ks->cap) {
        size_t ncap = ks->cap ? 2 * ks->cap : 16, j;
        const tni_ynode **ns = calloc(ncap, sizeof *ns);
        if (!ns) {
            *nomem = 1;
            return NULL;
        }
        for (j = 0; j < ks->cap; j++)
            if (ks->slot[j]) {
                for (i = key_hash(ks->slot[j]->key) & (ncap - 1); ns[i]; i = (i + 1) & (ncap - 1))
                    ;
                ns[i] = ks->slot[j];
            }
        free(ks->slot);
        ks->slot = ns;
        ks->cap = ncap;
    }
    for (i = key_hash(key) & (ks->cap - 1); ks->slot[i]; i = (i + 1) & (ks->cap - 1))
        if (strcmp(ks->slot[i]->key, key) == 0)
            break;
    return &ks->slot[i];
}

static tn_status parse_members(yparse *y, tni_ynode *map, int depth, keyset *ks)
{
    tni_ynode *last = NULL, *child;
    tn_status st;
    for (;;) {
        const char *key;
        const tni_ynode **seen;
        int kline, kcol, nomem = 0;
        if ((st = next_event(y)))
            return st;
        if (y->ev.type == YAML_MAPPING_END_EVENT)
            return TN_OK;
        if (y->ev.type != YAML_SCALAR_EVENT)
            return parse_fail(y, TN_ERR_PARSE, y->ev.start_mark, "%s",
                              "a mapping key must be a plain scalar");
        if ((st = check_plain(y, y->ev.data.scalar.anchor, y->ev.data.scalar.tag,
                              y->ev.data.scalar.plain_implicit ||
                                  y->ev.data.scalar.quoted_implicit)))
            return st;
        kline = (int)y->ev.start_mark.line + 1;
        kcol = (int)y->ev.start_mark.column + 1;
        if (map->n >= TNI_YAML_MAX_KEYS)
            return tn_error_set(y->err, TN_ERR_PARSE, y->f->path, kline, kcol,
                                "more than %d keys in one mapping (it starts at line %d)",
                                TNI_YAML_MAX_KEYS, map->line);
        key = ystrdup(y->f, (const char *)y->ev.data.scalar.value, y->ev.data.scalar.length);
        seen = key ? keyset_find(ks, key, map->n, &nomem) : NULL;
        if (!key || nomem)
            return tn_error_set(y->err, TN_ERR_NOMEM, y->f->path, 0, 0, "out of memory");
        if (*seen)
            return tn_error_set(y->err, TN_ERR_PARSE, y->f->path, kline, kcol,
                                "duplicate key '%.60s' (first at line %d)", key,
                                (*seen)->key_line);
        if ((st = next_event(y)))
            return st;
        if ((st = parse_node(y, map, depth + 1, &child)))
            return st;
        child->key = key;
        child->key_line = kline;
        child->key_column = kcol;
        *seen = child;
        append(map, &last, child);
    }
}

static tn_status parse_mapping(yparse *y, tni_ynode *map, int depth)
{
    keyset ks = {NULL, 0};
    tn_status st = parse_members(y, map, depth, &ks);
    free(ks.slot);
    return st;
}

/* Builds the node whose first event is the current one. */
static tn_status parse_node(yparse *y, const tni_ynode *parent, int depth, tni_ynode **out)
{
    tni_ynode *n;
    tn_status st;
    if (depth > TNI_YAML_MAX_DEPTH)
        return parse_fail(y, TN_ERR_PARSE, y->ev.start_mark, "nesting deeper than %s levels",
                          "64");
    switch (y->ev.type) {
    case YAML_SCALAR_EVENT:
        if ((st = check_plain(y, y->ev.data.scalar.anchor, y->ev.data.scalar.tag,
                              y->ev.data.scalar.plain_implicit ||
                                  y->ev.data.scalar.quoted_implicit)))
            return st;
        if (!(n = new_node(y, TNI_YSCALAR, parent)))
            return TN_ERR_NOMEM;
        n->text = ystrdup(y->f, (const char *)y->ev.data.scalar.value, y->ev.data.scalar.length);
        if (!n->text)
            return tn_error_set(y->err, TN_ERR_NOMEM, y->f->path, 0, 0, "out of memory");
        if (strlen(n->text) != y->ev.data.scalar.length)
            return parse_fail(y, TN_ERR_PARSE, y->ev.start_mark, "%s",
                              "a scalar contains a NUL character");
        n->quoted = y->ev.data.scalar.style != YAML_PLAIN_SCALAR_STYLE;
        break;
    case YAML_SEQUENCE_START_EVENT:
        if ((st = check_plain(y, y->ev.data.sequence_start.anchor, y->ev.data.sequence_start.tag,
                              y->ev.data.sequence_start.implicit)))
            return st;
        if (!(n = new_node(y, TNI_YSEQ, parent)))
            return TN_ERR_NOMEM;
        if ((st = parse_sequence(y, n, depth)))
            return st;
        break;
    case YAML_MAPPING_START_EVENT:
        if ((st = check_plain(y, y->ev.data.mapping_start.anchor, y->ev.data.mapping_start.tag,
                              y->ev.data.mapping_start.implicit)))
            return st;
        if (!(n = new_node(y, TNI_YMAP, parent)))
            return TN_ERR_NOMEM;
        if ((st = parse_mapping(y, n, depth)))
            return st;
        break;
    case YAML_ALIAS_EVENT:
        return parse_fail(y, TN_ERR_PARSE, y->ev.start_mark, "%s", "aliases are not supported");
    default:
        return parse_fail(y, TN_ERR_PARSE, y->ev.start_mark, "%s", "unexpected YAML event");
    }
    *out = n;
    return TN_OK;
}

static tn_status parse_stream(yparse *y)
{
    tn_status st;
    if ((st = next_event(y)))               /* stream start */
        return st;
    if ((st = next_event(y)))
        return st;
    if (y->ev.type == YAML_STREAM_END_EVENT)
        return tn_error_set(y->err, TN_ERR_PARSE, y->f->path, 1, 1,
                            "the file is empty (no YAML document)");
    if ((st = next_event(y)))               /* after the document start: the top node */
        return st;
    if ((st = parse_node(y, NULL, 0, &y->f->root)))
        return st;
    if ((st = next_event(y)))               /* document end */
        return st;
    if ((st = next_event(y)))
        return st;
    if (y->ev.type != YAML_STREAM_END_EVENT)
        return parse_fail(y, TN_ERR_PARSE, y->ev.start_mark, "%s",
                          "more than one YAML document in the file");
    return TN_OK;
}

tn_status tni_yaml_parse(tni_yfile *f, const char *name, const char *text, size_t len,
                         tn_error *err)
{
    yparse y;
    tn_status st;
    memset(f, 0, sizeof *f);
    snprintf(f->path, sizeof f->path, "%s", name ? name : "");
    memset(&y, 0, sizeof y);
    y.f = f;
    y.err = err;
    y.text = text;
    y.len = len;
    if (!yaml_parser_initialize(&y.parser))
        return tn_error_set(err, TN_ERR_NOMEM, f->path, 0, 0, "out of memory");
    yaml_parser_set_input_string(&y.parser, (const unsigned char *)text, len);
    st = parse_stream(&y);
    if (y.have_ev)
        yaml_event_delete(&y.ev);
    yaml_parser_delete(&y.parser);
    if (st) {
        char keep[sizeof f->path];
        memcpy(keep, f->path, sizeof keep);
        tni_yaml_free(f);
        memcpy(f->path, keep, sizeof keep);
        return st;
    }
    tn_error_clear(err);
    return TN_OK;
}

tn_status tni_yaml_read(const char *path, char **text, size_t *size, tn_error *err)
{
    FILE *fp;
    char *buf = NULL;
    size_t len = 0, cap = 0;
    *text = NULL;
    *size = 0;
    if (!path)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "no file name given");
    if (!(fp = fopen(path, "rb")))
        return tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot open: %s", strerror(errno));
    for (;;) {
        size_t got;
        if (len == cap) {
            char *nb;
            if (cap >= (size_t)TNI_YAML_MAX_FILE) {
                free(buf);
                fclose(fp);
                return tn_error_set(err, TN_ERR_IO, path, 0, 0, "file larger than %ld bytes",
                                    TNI_YAML_MAX_FILE);
            }
            cap = cap ? cap * 2 : 4096;
            if (!(nb = realloc(buf, cap))) {
                free(buf);
                fclose(fp);
                return tn_error_set(err, TN_ERR_NOMEM, path, 0, 0, "out of memory");
            }
            buf = nb;
        }
        got = fread(buf + len, 1, cap - len, fp);
        len += got;
        if (got == 0)
            break;
    }
    if (ferror(fp)) {
        free(buf);
        fclose(fp);
        return tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot read: %s", strerror(errno));
    }
    fclose(fp);
    *text = buf;
    *size = len;
    return TN_OK;
}

tn_status tni_yaml_load(tni_yfile *f, const char *path, tn_error *err)
{
    char *buf;
    size_t len;
    tn_status st;
    memset(f, 0, sizeof *f);
    if (path)
        snprintf(f->path, sizeof f->path, "%s", path);
    if ((st = tni_yaml_read(path, &buf, &len, err)))
        return st;
    st = tni_yaml_parse(f, path, buf, len, err);
    free(buf);
    return st;
}

/* ---- errors ---- */

static tn_status verror(const tni_yfile *f, int line, int col, tn_error *err, const char *fmt,
                        va_list ap)
{
    char msg[256];
    vsnprintf(msg, sizeof msg, fmt, ap);
    return tn_error_set(err, TN_ERR_SCHEMA, f->path, line, col, "%s", msg);
}

tn_status tni_yaml_error(const tni_yfile *f, const tni_ynode *n, tn_error *err, const char *fmt,
                         ...)
{
    va_list ap;
    tn_status st;
    va_start(ap, fmt);
    st = verror(f, n ? n->line : 0, n ? n->column : 0, err, fmt, ap);
    va_end(ap);
    return st;
}

tn_status tni_yaml_key_error(const tni_yfile *f, const tni_ynode *n, tn_error *err,
                             const char *fmt, ...)
{
    va_list ap;
    tn_status st;
    int line = n ? (n->key ? n->key_line : n->line) : 0;
    int col = n ? (n->key ? n->key_column : n->column) : 0;
    va_start(ap, fmt);
    st = verror(f, line, col, err, fmt, ap);
    va_end(ap);
    return st;
}

/* " for 'key'" or " in 'key'" (sequence item), so that a message names what was read */
static const char *what(const tni_ynode *n, char *buf, size_t size)
{
    if (n->key)
        snprintf(buf, size, " for '%.60s'", n->key);
    else if (n->parent && n->parent->kind == TNI_YSEQ && n->parent->key)
        snprintf(buf, size, " in '%.60s'", n->parent->key);
    else if (!n->parent)
        snprintf(buf, size, " at the top of the file");
    else
        buf[0] = '\0';
    return buf;
}

static tn_status expected(const tni_yfile *f, const tni_ynode *n, tn_error *err, const char *thing)
{
    char w[80];
    return tni_yaml_error(f, n, err, "expected %s%s", thing, what(n, w, sizeof w));
}

/* ---- structure ---- */

tn_status tni_yaml_map(const tni_yfile *f, const tni_ynode *n, const char *const *keys,
                       tn_error *err)
{
    const tni_ynode *c;
    if (!n || n->kind != TNI_YMAP)
        return expected(f, n, err, "a mapping");
    if (keys)
        for (c = n->child; c; c = c->next) {
            const char *const *k;
            for (k = keys; *k; k++)
                if (strcmp(*k, c->key) == 0)
                    break;
            if (!*k)
                return tni_yaml_key_error(f, c, err, "unknown key '%.60s'", c->key);
        }
    return TN_OK;
}

tn_status tni_yaml_seq(const tni_yfile *f, const tni_ynode *n, tn_error *err)
{
    if (!n || n->kind != TNI_YSEQ)
        return expected(f, n, err, "a sequence");
    return TN_OK;
}

const tni_ynode *tni_yaml_get(const tni_ynode *map, const char *key)
{
    const tni_ynode *c;
    if (!map || map->kind != TNI_YMAP)
        return NULL;
    for (c = map->child; c; c = c->next)
        if (strcmp(c->key, key) == 0)
            return c;
    return NULL;
}

tn_status tni_yaml_need(const tni_yfile *f, const tni_ynode *map, const char *key,
                        const tni_ynode **out, tn_error *err)
{
    const tni_ynode *c = tni_yaml_get(map, key);
    if (!c)
        return tni_yaml_error(f, map, err, "missing key '%s'", key);
    *out = c;
    return TN_OK;
}

/* ---- scalars ---- */

static int is_plain_scalar(const tni_ynode *n)
{
    return n && n->kind == TNI_YSCALAR && !n->quoted && n->text[0];
}

tn_status tni_yaml_number(const tni_yfile *f, const tni_ynode *n, double *out, tn_error *err)
{
    const char *s;
    char *end;
    double d;
    if (!is_plain_scalar(n))
        return expected(f, n, err, "a number");
    /* decimal notation only: strtod alone would also take hex, "inf" and "nan" */
    for (s = n->text; *s; s++)
        if (!strchr("0123456789+-.eE", *s))
            return expected(f, n, err, "a number");
    errno = 0;
    d = strtod(n->text, &end);
    if (*end || end == n->text)
        return expected(f, n, err, "a number");
    if (!isfinite(d))
        return expected(f, n, err, "a finite number");
    *out = d;
    return TN_OK;
}

tn_status tni_yaml_positive(const tni_yfile *f, const tni_ynode *n, double *out, tn_error *err)
{
    double d = 0.0;
    tn_status st = tni_yaml_number(f, n, &d, err);
    if (st)
        return st;
    if (!(d > 0))
        return expected(f, n, err, "a positive number");
    *out = d;
    return TN_OK;
}

tn_status tni_yaml_nonnegative(const tni_yfile *f, const tni_ynode *n, double *out,
                               tn_error *err)
{
    double d = 0.0;
    tn_status st = tni_yaml_number(f, n, &d, err);
    if (st)
        return st;
    if (!(d >= 0))
        return expected(f, n, err, "a non-negative number");
    *out = d;
    return TN_OK;
}

tn_status tni_yaml_integer(const tni_yfile *f, const tni_ynode *n, long *out, tn_error *err)
{
    const char *s;
    char *end;
    long v;
    if (!is_plain_scalar(n))
        return expected(f, n, err, "an integer");
    s = n->text + (n->text[0] == '+' || n->text[0] == '-');
    if (!*s)
        return expected(f, n, err, "an integer");
    for (; *s; s++)
        if (*s < '0' || *s > '9')
            return expected(f, n, err, "an integer");
    errno = 0;
    v = strtol(n->text, &end, 10);
    if (errno == ERANGE || *end)
        return expected(f, n, err, "an integer that fits 64 bits");
    *out = v;
    return TN_OK;
}

tn_status tni_yaml_bool(const tni_yfile *f, const tni_ynode *n, int *out, tn_error *err)
{
    if (is_plain_scalar(n) && strcmp(n->text, "true") == 0)
        *out = 1;
    else if (is_plain_scalar(n) && strcmp(n->text, "false") == 0)
        *out = 0;
    else
        return expected(f, n, err, "true or false");
    return TN_OK;
}

tn_status tni_yaml_string(const tni_yfile *f, const tni_ynode *n, const char **out,
                          tn_error *err)
{
    if (!n || n->kind != TNI_YSCALAR)
        return expected(f, n, err, "a string");
    *out = n->text;
    return TN_OK;
}

tn_status tni_yaml_name(const tni_yfile *f, const tni_ynode *n, char *buf, size_t size,
                        tn_error *err)
{
    char w[80];
    if (!n || n->kind != TNI_YSCALAR || !n->text[0])
        return expected(f, n, err, "a name");
    if (strlen(n->text) >= size)
        return tni_yaml_error(f, n, err, "name longer than %lu bytes%s",
                              (unsigned long)(size - 1), what(n, w, sizeof w));
    memcpy(buf, n->text, strlen(n->text) + 1);
    return TN_OK;
}

tn_status tni_yaml_enum(const tni_yfile *f, const tni_ynode *n, const char *const *names,
                        int *out, tn_error *err)
{
    char list[160] = "", w[80];
    int i;
    if (n && n->kind == TNI_YSCALAR)
        for (i = 0; names[i]; i++)
            if (strcmp(n->text, names[i]) == 0) {
                *out = i;
                return TN_OK;
            }
    for (i = 0; names[i]; i++) {
        size_t l = strlen(list);
        snprintf(list + l, sizeof list - l, "%s%s", i ? ", " : "", names[i]);
    }
    return tni_yaml_error(f, n, err, "expected one of %s%s", list, what(n, w, sizeof w));
}

tn_status tni_yaml_vector(const tni_yfile *f, const tni_ynode *n, int count, double *out,
                          tn_error *err)
{
    const tni_ynode *c;
    char thing[48];
    int i;
    tn_status st;
    snprintf(thing, sizeof thing, "a sequence of %d numbers", count);
    if (!n || n->kind != TNI_YSEQ || n->n != count)
        return expected(f, n, err, thing);
    for (c = n->child, i = 0; c; c = c->next, i++)
        if ((st = tni_yaml_number(f, c, &out[i], err)))
            return st;
    return TN_OK;
}

tn_status tni_yaml_vec3(const tni_yfile *f, const tni_ynode *n, double out[3], tn_error *err)
{
    double v[3];
    tn_status st = tni_yaml_vector(f, n, 3, v, err);
    if (!st)
        memcpy(out, v, sizeof v);
    return st;
}

/* ---- members by key ---- */

/* the member, or NULL with TN_OK when optional and absent; *st says whether to go on */
static const tni_ynode *member(const tni_yfile *f, const tni_ynode *map, const char *key,
                               int required, tn_status *st, tn_error *err)
{
    const tni_ynode *c = NULL;
    *st = TN_OK;
    if (!map || map->kind != TNI_YMAP)
        *st = expected(f, map, err, "a mapping");
    else if (!(c = tni_yaml_get(map, key)) && required)
        *st = tni_yaml_error(f, map, err, "missing key '%s'", key);
    return c;
}

#define KEY_GETTER(fn, getter, type)                                                          \
    tn_status fn(const tni_yfile *f, const tni_ynode *map, const char *key, int required,     \
                 type *out, tn_error *err)                                                    \
    {                                                                                         \
        tn_status st;                                                                         \
        const tni_ynode *c = member(f, map, key, required, &st, err);                         \
        return c ? getter(f, c, out, err) : st;                                               \
    }

KEY_GETTER(tni_yaml_key_number, tni_yaml_number, double)
KEY_GETTER(tni_yaml_key_positive, tni_yaml_positive, double)
KEY_GETTER(tni_yaml_key_nonnegative, tni_yaml_nonnegative, double)
KEY_GETTER(tni_yaml_key_integer, tni_yaml_integer, long)
KEY_GETTER(tni_yaml_key_bool, tni_yaml_bool, int)
KEY_GETTER(tni_yaml_key_string, tni_yaml_string, const char *)

tn_status tni_yaml_key_name(const tni_yfile *f, const tni_ynode *map, const char *key,
                            int required, char *buf, size_t size, tn_error *err)
{
    tn_status st;
    const tni_ynode *c = member(f, map, key, required, &st, err);
    return c ? tni_yaml_name(f, c, buf, size, err) : st;
}

tn_status tni_yaml_key_enum(const tni_yfile *f, const tni_ynode *map, const char *key,
                            int required, const char *const *names, int *out, tn_error *err)
{
    tn_status st;
    const tni_ynode *c = member(f, map, key, required, &st, err);
    return c ? tni_yaml_enum(f, c, names, out, err) : st;
}

tn_status tni_yaml_key_vec3(const tni_yfile *f, const tni_ynode *map, const char *key,
                            int required, double out[3], tn_error *err)
{
    tn_status st;
    const tni_ynode *c = member(f, map, key, required, &st, err);
    return c ? tni_yaml_vec3(f, c, out, err) : st;
}
