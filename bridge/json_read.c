/* A strict JSON reader (RFC 8259) into a DOM with bounded depth. Nodes live in fixed chunks so
 * their addresses stay put; decoded strings share one buffer no longer than the text. U+0000
 * is refused so every string is a plain C string. */
#include "internal.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#define CHUNK_NODES 256

typedef struct chunk {
    struct chunk *next;
    size_t used;
    tn_json node[CHUNK_NODES];
} chunk;

typedef struct parser {
    const char *s;
    size_t n, i;
    int max_depth;
    chunk *chunks;
    char *str;     /* decoded strings */
    size_t str_len;
    tn_error *err;
    int failed;
} parser;

static int fail(parser *p, const char *what)
{
    if (!p->failed)
        tn_error_set(p->err, TN_ERR_PARSE, "", 1, (int)(p->i + 1), "JSON: %s at byte %lu", what,
                     (unsigned long)p->i);
    p->failed = 1;
    return -1;
}

static tn_json *new_node(parser *p)
{
    tn_json *v;
    if (!p->chunks || p->chunks->used == CHUNK_NODES) {
        chunk *c = malloc(sizeof *c);
        if (!c) {
            if (!p->failed)
                tn_error_set(p->err, TN_ERR_NOMEM, "", 0, 0, "JSON: out of memory");
            p->failed = 1;
            return NULL;
        }
        c->next = p->chunks;
        c->used = 0;
        p->chunks = c;
    }
    v = &p->chunks->node[p->chunks->used++];
    memset(v, 0, sizeof *v);
    return v;
}

static void skip_ws(parser *p)
{
    while (p->i < p->n && (p->s[p->i] == ' ' || p->s[p->i] == '\t' || p->s[p->i] == '\n' ||
                           p->s[p->i] == '\r'))
        p->i++;
}

static int hex4(parser *p, unsigned long *out)
{
    unsigned long v = 0;
    int k;
    if (p->n - p->i < 4)
        return fail(p, "short \\u escape");
    for (k = 0; k < 4; k++) {
        char c = p->s[p->i++];
        v <<= 4;
        if (c >= '0' && c <= '9') v |= (unsigned long)(c - '0');
        else if (c >= 'a' && c <= 'f') v |= (unsigned long)(c - 'a' + 10);
        else if (c >= 'A' && c <= 'F') v |= (unsigned long)(c - 'A' + 10);
        else return fail(p, "bad \\u escape");
    }
    *out = v;
    return 0;
}

static void put_utf8(parser *p, unsigned long cp)
{
    char *o = p->str + p->str_len;
    if (cp < 0x80) { o[0] = (char)cp; p->str_len += 1; }
    else if (cp < 0x800) {
        o[0] = (char)(0xC0 | cp >> 6); o[1] = (char)(0x80 | (cp & 0x3F)); p->str_len += 2;
    } else if (cp < 0x10000) {
        o[0] = (char)(0xE0 | cp >> 12); o[1] = (char)(0x80 | (cp >> 6 & 0x3F));
        o[2] = (char)(0x80 | (cp & 0x3F)); p->str_len += 3;
    } else {
        o[0] = (char)(0xF0 | cp >> 18); o[1] = (char)(0x80 | (cp >> 12 & 0x3F));
        o[2] = (char)(0x80 | (cp >> 6 & 0x3F)); o[3] = (char)(0x80 | (cp & 0x3F));
        p->str_len += 4;
    }
}

/* decodes the string at p->i (at the opening quote) into the pool; *out points at it */
static int string(parser *p, const char **out, size_t *len)
{
    size_t start = p->str_len, run;
    p->i++; /* the quote */
    for (;;) {
        unsigned char c;
        if (p->i >= p->n)
            return fail(p, "unterminated string");
        c = (unsigned char)p->s[p->i];
        if (c == '"') {
            p->i++;
            break;
        }
        if (c < 0x20)
            return fail(p, "control character in string");
        if (c != '\\') {
            /* copy a run of plain bytes; UTF-8 validity is the frame layer's job */
            run = p->i;
            while (run < p->n && p->s[run] != '"' && p->s[run] != '\\' &&
                   (unsigned char)p->s[run] >= 0x20)
                run++;
            memcpy(p->str + p->str_len, p->s + p->i, run - p->i);
            p->str_len += run - p->i;
            p->i = run;
            continue;
        }
        if (++p->i >= p->n)
            return fail(p, "unterminated escape");
        c = (unsigned char)p->s[p->i++];
        switch (c) {
        case '"': p->str[p->str_len++] = '"'; break;
        case '\\': p->str[p->str_len++] = '\\'; break;
        case '/': p->str[p->str_len++] = '/'; break;
        case 'b': p->str[p->str_len++] = '\b'; break;
        case 'f': p->str[p->str_len++] = '\f'; break;
        case 'n': p->str[p->str_len++] = '\n'; break;
        case 'r': p->str[p->str_len++] = '\r'; break;
        case 't': p->str[p->str_len++] = '\t'; break;
        case 'u': {
            unsigned long cp, lo;
            if (hex4(p, &cp))
                return -1;
            if (cp >= 0xDC00 && cp <= 0xDFFF)
                return fail(p, "lone low surrogate");
            if (cp >= 0xD800 && cp <= 0xDBFF) {
                if (p->n - p->i < 6 || p->s[p->i] != '\\' || p->s[p->i + 1] != 'u')
                    return fail(p, "lone high surrogate");
                p->i += 2;
                if (hex4(p, &lo))
                    return -1;
                if (lo < 0xDC00 || lo > 0xDFFF)
                    return fail(p, "bad surrogate pair");
                cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
            }
            if (cp == 0)
                return fail(p, "\\u0000 is not accepted");
            /* an escape of 6 (or 12) source bytes yields at most 3 (or 4) bytes: the pool,
             * sized like the text, cannot overflow */
            put_utf8(p, cp);
            break;
        }
        default:
            return fail(p, "bad escape");
        }
    }
    p->str[p->str_len++] = '\0';
    *out = p->str + start;
    *len = p->str_len - start - 1;
    return 0;
}

static int number(parser *p, tn_json *v)
{
    size_t b = p->i;
    char buf[64];
    char *end;
    int is_int = 1;
    if (p->i < p->n && p->s[p->i] == '-')
        p->i++;
    if (p->i >= p->n)
        return fail(p, "bad number");
    if (p->s[p->i] == '0')
        p->i++;
    else if (p->s[p->i] >= '1' && p->s[p->i] <= '9')
        while (p->i < p->n && p->s[p->i] >= '0' && p->s[p->i] <= '9')
            p->i++;
    else
        return fail(p, "bad number");
    if (p->i < p->n && p->s[p->i] == '.') {
        is_int = 0;
        p->i++;
        if (p->i >= p->n || p->s[p->i] < '0' || p->s[p->i] > '9')
            return fail(p, "bad fraction");
        while (p->i < p->n && p->s[p->i] >= '0' && p->s[p->i] <= '9')
            p->i++;
    }
    if (p->i < p->n && (p->s[p->i] == 'e' || p->s[p->i] == 'E')) {
        is_int = 0;
        p->i++;
        if (p->i < p->n && (p->s[p->i] == '+' || p->s[p->i] == '-'))
            p->i++;
        if (p->i >= p->n || p->s[p->i] < '0' || p->s[p->i] > '9')
            return fail(p, "bad exponent");
        while (p->i < p->n && p->s[p->i] >= '0' && p->s[p->i] <= '9')
            p->i++;
    }
    if (p->i - b >= sizeof buf)
        return fail(p, "number too long");
    /* the grammar above admits only the C locale's syntax, so strtod sees '.' only where the
     * text had one; in a ',' locale a fraction would stop early, caught by the length check */
    memcpy(buf, p->s + b, p->i - b);
    buf[p->i - b] = 0;
    errno = 0;
    v->num = strtod(buf, &end);
    if ((size_t)(end - buf) != p->i - b)
        return fail(p, "number not readable in this locale");
    if (errno == ERANGE && (v->num > 1.0 || v->num < -1.0))
        return fail(p, "number out of range");
    v->type = TN_JSON_NUMBER;
    v->is_int = is_int;
    return 0;
}

static int literal(parser *p, const char *word)
{
    size_t k = strlen(word);
    if (p->n - p->i < k || memcmp(p->s + p->i, word, k))
        return fail(p, "unexpected character");
    p->i += k;
    return 0;
}

static tn_json *value(parser *p, int depth);

static int elements(parser *p, tn_json *v, int depth, int object)
{
    tn_json **tail = &v->child;
    char close = object ? '}' : ']';
    if (depth >= p->max_depth)
        return fail(p, "nesting too deep");
    p->i++;
    skip_ws(p);
    if (p->i < p->n && p->s[p->i] == close) {
        p->i++;
        return 0;
    }
    for (;;) {
        const char *key = NULL;
        size_t klen;
        tn_json *c;
        skip_ws(p);
        if (object) {
            if (p->i >= p->n || p->s[p->i] != '"')
                return fail(p, "expected a member name");
            if (string(p, &key, &klen))
                return -1;
            skip_ws(p);
            if (p->i >= p->n || p->s[p->i] != ':')
                return fail(p, "expected ':'");
            p->i++;
        }
        c = value(p, depth + 1);
        if (!c)
            return -1;
        c->key = key;
        *tail = c;
        tail = &c->next;
        v->len++;
        skip_ws(p);
        if (p->i < p->n && p->s[p->i] == ',') {
            p->i++;
            continue;
        }
        if (p->i < p->n && p->s[p->i] == close) {
            p->i++;
            return 0;
        }
        return fail(p, object ? "expected ',' or '}'" : "expected ',' or ']'");
    }
}

static tn_json *value(parser *p, int depth)
{
    tn_json *v;
    int rc = 0;
    skip_ws(p);
    if (p->i >= p->n) {
        fail(p, "unexpected end");
        return NULL;
    }
    v = new_node(p);
    if (!v)
        return NULL;
    v->src_begin = p->i;
    switch (p->s[p->i]) {
    case '{': v->type = TN_JSON_OBJECT; rc = elements(p, v, depth, 1); break;
    case '[': v->type = TN_JSON_ARRAY; rc = elements(p, v, depth, 0); break;
    case '"': v->type = TN_JSON_STRING; rc = string(p, &v->str, &v->len); break;
    case 't': v->type = TN_JSON_BOOL; v->num = 1; rc = literal(p, "true"); break;
    case 'f': v->type = TN_JSON_BOOL; rc = literal(p, "false"); break;
    case 'n': v->type = TN_JSON_NULL; rc = literal(p, "null"); break;
    default: rc = number(p, v); break;
    }
    v->src_end = p->i;
    return rc ? NULL : v;
}

static void free_chunks(chunk *c)
{
    while (c) {
        chunk *n = c->next;
        free(c);
        c = n;
    }
}

tn_status tn_json_parse(tn_json_doc *doc, const char *text, size_t len, int max_depth,
                        tn_error *err)
{
    parser p;
    tn_json *root;
    memset(doc, 0, sizeof *doc);
    memset(&p, 0, sizeof p);
    p.s = text;
    p.n = len;
    p.max_depth = max_depth > 0 ? max_depth : TN_JSON_MAX_DEPTH;
    p.err = err;
    p.str = malloc(len + 1);
    if (!p.str)
        return tn_error_set(err, TN_ERR_NOMEM, "", 0, 0, "JSON: out of memory");
    root = value(&p, 0);
    if (root) {
        skip_ws(&p);
        if (p.i != p.n) {
            fail(&p, "trailing characters");
            root = NULL;
        }
    }
    if (!root) {
        free_chunks(p.chunks);
        free(p.str);
        return err ? err->code : TN_ERR_PARSE;
    }
    doc->root = root;
    doc->chunks = p.chunks;
    doc->strings = p.str;
    return TN_OK;
}

void tn_json_doc_free(tn_json_doc *doc)
{
    free_chunks(doc->chunks);
    free(doc->strings);
    memset(doc, 0, sizeof *doc);
}

const tn_json *tn_json_get(const tn_json *obj, const char *key)
{
    const tn_json *c;
    if (!obj || obj->type != TN_JSON_OBJECT)
        return NULL;
    for (c = obj->child; c; c = c->next)
        if (!strcmp(c->key, key))
            return c; /* the first of duplicate names wins */
    return NULL;
}

const tn_json *tn_json_at(const tn_json *arr, size_t i)
{
    const tn_json *c;
    if (!arr || arr->type != TN_JSON_ARRAY || i >= arr->len)
        return NULL;
    for (c = arr->child; i; i--)
        c = c->next;
    return c;
}

int tn_json_number(const tn_json *v, double *out)
{
    if (!v || v->type != TN_JSON_NUMBER)
        return 0;
    *out = v->num;
    return 1;
}

const char *tn_json_string(const tn_json *v)
{
    return v && v->type == TN_JSON_STRING ? v->str : NULL;
}
