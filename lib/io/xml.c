/* XML files as element trees, parsed by expat (xml.h). */
#include "xml.h"

#include <errno.h>
#include <expat.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* allocations are chained blocks, freed together */
typedef struct block {
    struct block *next;
    size_t used, size;
    char data[];
} block;

typedef struct builder {
    XML_Parser parser;
    block *arena;
    tni_xel *root, *open;  /* the document element, the innermost open element */
    long count;
    int failed;            /* 1: out of memory, 2: too many elements */
} builder;

static void *alloc(builder *b, size_t n)
{
    block *k = b->arena;
    n = (n + 15) & ~(size_t)15;
    if (!k || k->size - k->used < n) {
        size_t size = n > 65536 ? n : 65536;
        k = malloc(sizeof *k + size);
        if (!k)
            return NULL;
        k->next = b->arena;
        k->used = 0;
        k->size = size;
        b->arena = k;
    }
    k->used += n;
    return k->data + k->used - n;
}

static char *copy(builder *b, const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = alloc(b, n);
    if (d)
        memcpy(d, s, n);
    return d;
}

static void XMLCALL on_start(void *user, const XML_Char *name, const XML_Char **attr)
{
    builder *b = user;
    tni_xel *e, **link;
    int n = 0, i;
    if (b->failed)
        return;
    if (++b->count > TNI_XML_MAX_ELEMENTS) {
        b->failed = 2;
        XML_StopParser(b->parser, XML_FALSE);
        return;
    }
    while (attr[n])
        n++;
    e = alloc(b, sizeof *e);
    if (e)
        e->attr = alloc(b, sizeof(char *) * (size_t)(n + 1));
    if (!e || !e->attr || !(e->name = copy(b, name))) {
        b->failed = 1;
        XML_StopParser(b->parser, XML_FALSE);
        return;
    }
    for (i = 0; i < n; i++)
        if (!(e->attr[i] = copy(b, attr[i]))) {
            b->failed = 1;
            XML_StopParser(b->parser, XML_FALSE);
            return;
        }
    e->attr[n] = NULL;
    e->line = (int)XML_GetCurrentLineNumber(b->parser);
    e->column = (int)XML_GetCurrentColumnNumber(b->parser) + 1;
    e->parent = b->open;
    e->child = e->next = NULL;
    if (!b->open) {
        b->root = e;
    } else {
        for (link = &b->open->child; *link; link = &(*link)->next)
            ;
        *link = e;
    }
    b->open = e;
}

static void XMLCALL on_end(void *user, const XML_Char *name)
{
    builder *b = user;
    (void)name;
    if (!b->failed && b->open)
        b->open = b->open->parent;
}

static void free_arena(block *k)
{
    while (k) {
        block *next = k->next;
        free(k);
        k = next;
    }
}

tn_status tni_xml_load(tni_xfile *f, const char *path, tn_error *err)
{
    builder b;
    FILE *fp;
    char buf[65536];
    long total = 0;
    size_t n;
    tn_status st = TN_OK;
    memset(f, 0, sizeof *f);
    memset(&b, 0, sizeof b);
    snprintf(f->path, sizeof f->path, "%s", path);
    fp = fopen(path, "rb");
    if (!fp)
        return tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot open: %s", strerror(errno));
    b.parser = XML_ParserCreate(NULL);
    if (!b.parser) {
        fclose(fp);
        return tn_error_set(err, TN_ERR_NOMEM, path, 0, 0, "out of memory");
    }
    XML_SetUserData(b.parser, &b);
    XML_SetElementHandler(b.parser, on_start, on_end);
    do {
        n = fread(buf, 1, sizeof buf, fp);
        total += (long)n;
        if (ferror(fp)) {
            st = tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot read: %s", strerror(errno));
            break;
        }
        if (total > TNI_XML_MAX_BYTES) {
            st = tn_error_set(err, TN_ERR_PARSE, path, 0, 0, "longer than %ld bytes",
                              TNI_XML_MAX_BYTES);
            break;
        }
        if (XML_Parse(b.parser, buf, (int)n, n == 0) == XML_STATUS_ERROR) {
            if (b.failed == 1)
                st = tn_error_set(err, TN_ERR_NOMEM, path, 0, 0, "out of memory");
            else if (b.failed == 2)
                st = tn_error_set(err, TN_ERR_PARSE, path,
                                  (int)XML_GetCurrentLineNumber(b.parser),
                                  (int)XML_GetCurrentColumnNumber(b.parser) + 1,
                                  "more than %d elements", TNI_XML_MAX_ELEMENTS);
            else
                st = tn_error_set(err, TN_ERR_PARSE, path,
                                  (int)XML_GetCurrentLineNumber(b.parser),
                                  (int)XML_GetCurrentColumnNumber(b.parser) + 1,
                                  "not well-formed XML: %s",
                                  XML_ErrorString(XML_GetErrorCode(b.parser)));
            break;
        }
    } while (n > 0);
    XML_ParserFree(b.parser);
    fclose(fp);
    if (st == TN_OK && !b.root)
        st = tn_error_set(err, TN_ERR_PARSE, path, 1, 1, "no XML element");
    if (st != TN_OK) {
        free_arena(b.arena);
        return st;
    }
    f->root = b.root;
    f->arena = b.arena;
    return TN_OK;
}

void tni_xml_free(tni_xfile *f)
{
    if (f) {
        free_arena(f->arena);
        f->arena = NULL;
        f->root = NULL;
    }
}

const char *tni_xml_attr(const tni_xel *e, const char *name)
{
    int i;
    for (i = 0; e->attr[i]; i += 2)
        if (strcmp(e->attr[i], name) == 0)
            return e->attr[i + 1];
    return NULL;
}

tni_xel *tni_xml_child(const tni_xel *e, const char *name)
{
    tni_xel *c;
    for (c = e->child; c; c = c->next)
        if (strcmp(c->name, name) == 0)
            return c;
    return NULL;
}

tni_xel *tni_xml_next(const tni_xel *e)
{
    tni_xel *c;
    for (c = e->next; c; c = c->next)
        if (strcmp(c->name, e->name) == 0)
            return c;
    return NULL;
}

tn_status tni_xml_error(const tni_xfile *f, const tni_xel *e, tn_error *err, const char *fmt, ...)
{
    char msg[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return tn_error_set(err, TN_ERR_SCHEMA, f->path, e ? e->line : 0, e ? e->column : 0, "%s",
                        msg);
}

/* ---- streaming ---- */

struct tni_xstream {
    XML_Parser parser;
    const tni_xcallbacks *cb;
    void *user;
    const char *path;
    tn_error *err;
    tn_status status; /* the first failure of a callback */
};

static void XMLCALL on_stream_start(void *data, const XML_Char *name, const XML_Char **attr)
{
    tni_xstream *s = data;
    if (s->status == TN_OK && s->cb->start)
        s->cb->start(s, s->user, name, attr);
}

static void XMLCALL on_stream_end(void *data, const XML_Char *name)
{
    tni_xstream *s = data;
    if (s->status == TN_OK && s->cb->end)
        s->cb->end(s, s->user, name);
}

static void XMLCALL on_stream_text(void *data, const XML_Char *text, int len)
{
    tni_xstream *s = data;
    if (s->status == TN_OK && s->cb->text)
        s->cb->text(s, s->user, text, len);
}

void tni_xml_stream_where(const tni_xstream *s, int *line, int *column)
{
    *line = (int)XML_GetCurrentLineNumber(s->parser);
    *column = (int)XML_GetCurrentColumnNumber(s->parser) + 1;
}

void tni_xml_stream_fail(tni_xstream *s, int line, int column, tn_status code, const char *fmt,
                         ...)
{
    char msg[256];
    va_list ap;
    if (s->status != TN_OK)
        return;
    if (line <= 0)
        tni_xml_stream_where(s, &line, &column);
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    s->status = tn_error_set(s->err, code, s->path, line, column, "%s", msg);
    XML_StopParser(s->parser, XML_FALSE);
}

tn_status tni_xml_stream(const char *path, const tni_xcallbacks *cb, void *user, tn_error *err)
{
    tni_xstream s;
    FILE *fp;
    char buf[65536];
    size_t n;
    tn_status st = TN_OK;
    memset(&s, 0, sizeof s);
    s.cb = cb;
    s.user = user;
    s.path = path;
    s.err = err;
    fp = fopen(path, "rb");
    if (!fp)
        return tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot open: %s", strerror(errno));
    s.parser = XML_ParserCreate(NULL);
    if (!s.parser) {
        fclose(fp);
        return tn_error_set(err, TN_ERR_NOMEM, path, 0, 0, "out of memory");
    }
    XML_SetUserData(s.parser, &s);
    XML_SetElementHandler(s.parser, on_stream_start, on_stream_end);
    XML_SetCharacterDataHandler(s.parser, on_stream_text);
    do {
        n = fread(buf, 1, sizeof buf, fp);
        if (ferror(fp)) {
            st = tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot read: %s", strerror(errno));
            break;
        }
        if (XML_Parse(s.parser, buf, (int)n, n == 0) == XML_STATUS_ERROR) {
            st = s.status != TN_OK
                     ? s.status
                     : tn_error_set(err, TN_ERR_PARSE, path,
                                    (int)XML_GetCurrentLineNumber(s.parser),
                                    (int)XML_GetCurrentColumnNumber(s.parser) + 1,
                                    "not well-formed XML: %s",
                                    XML_ErrorString(XML_GetErrorCode(s.parser)));
            break;
        }
    } while (n > 0);
    XML_ParserFree(s.parser);
    fclose(fp);
    return st;
}
