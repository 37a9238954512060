/* A JSON writer with automatic commas. Floats print in the shortest form that reads back to the
 * same double, always with '.' or an exponent (Python would read "0" as an int), never NaN. */
#include "internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int tn_json_format_double(char *buf, double x)
{
    int prec, n = 0, i, has_mark = 0;
    if (!isfinite(x)) {
        memcpy(buf, "null", 5);
        return 4;
    }
    for (prec = 15; prec <= 17; prec++) {
        n = snprintf(buf, 32, "%.*g", prec, x);
        /* a ',' decimal mark from the locale becomes '.' so strtod and readers agree */
        for (i = 0; i < n; i++)
            if (buf[i] == ',')
                buf[i] = '.';
        if (strtod(buf, NULL) == x)
            break;
    }
    for (i = 0; i < n; i++)
        if (buf[i] == '.' || buf[i] == 'e' || buf[i] == 'n' || buf[i] == 'i')
            has_mark = 1;
    if (!has_mark) {
        memcpy(buf + n, ".0", 3);
        n += 2;
    }
    return n;
}

void tn_jw_init(tn_jw *w) { memset(w, 0, sizeof *w); w->first[0] = 1; }

void tn_jw_reset(tn_jw *w)
{
    tn_bytes keep = w->out;
    memset(w, 0, sizeof *w);
    w->first[0] = 1;
    w->out = keep;
    w->out.len = 0;
    w->out.failed = 0;
    if (w->out.data)
        w->out.data[0] = 0;
}

void tn_jw_free(tn_jw *w)
{
    tn_bytes_free(&w->out);
    tn_jw_init(w);
}

/* the separator before a value: none after a key, else a comma unless first */
static void sep(tn_jw *w)
{
    if (w->after_key) {
        w->after_key = 0;
        return;
    }
    if (!w->first[w->depth])
        tni_bytes_byte(&w->out, ',');
    w->first[w->depth] = 0;
}

static void jw_open(tn_jw *w, char c)
{
    sep(w);
    if (w->depth >= TN_JSON_MAX_DEPTH) {
        w->failed = 1;
        return;
    }
    tni_bytes_byte(&w->out, (unsigned char)c);
    w->first[++w->depth] = 1;
}

static void jw_close(tn_jw *w, char c)
{
    if (w->depth <= 0) {
        w->failed = 1;
        return;
    }
    w->depth--;
    tni_bytes_byte(&w->out, (unsigned char)c);
}

void tn_jw_object_begin(tn_jw *w) { jw_open(w, '{'); }
void tn_jw_object_end(tn_jw *w) { jw_close(w, '}'); }
void tn_jw_array_begin(tn_jw *w) { jw_open(w, '['); }
void tn_jw_array_end(tn_jw *w) { jw_close(w, ']'); }

static void quoted(tn_bytes *b, const char *s, size_t n)
{
    static const char hex[] = "0123456789abcdef";
    size_t i, run = 0;
    tni_bytes_byte(b, '"');
    for (i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        char esc[7];
        if (c >= 0x20 && c != '"' && c != '\\')
            continue;
        tn_bytes_put(b, s + run, i - run);
        run = i + 1;
        if (c == '"' || c == '\\') {
            esc[0] = '\\';
            esc[1] = (char)c;
            tn_bytes_put(b, esc, 2);
        } else {
            memcpy(esc, "\\u00", 4);
            esc[4] = hex[c >> 4];
            esc[5] = hex[c & 15];
            tn_bytes_put(b, esc, 6);
        }
    }
    tn_bytes_put(b, s + run, n - run);
    tni_bytes_byte(b, '"');
}

void tn_jw_key(tn_jw *w, const char *key)
{
    sep(w);
    quoted(&w->out, key, strlen(key));
    tni_bytes_byte(&w->out, ':');
    w->after_key = 1;
}

void tn_jw_string_n(tn_jw *w, const char *s, size_t n)
{
    sep(w);
    quoted(&w->out, s, n);
}

void tn_jw_string(tn_jw *w, const char *s)
{
    if (!s)
        tn_jw_null(w);
    else
        tn_jw_string_n(w, s, strlen(s));
}

void tn_jw_double(tn_jw *w, double x)
{
    char buf[40];
    int n = tn_json_format_double(buf, x);
    if (!isfinite(x))
        w->nonfinite = 1;
    sep(w);
    tn_bytes_put(&w->out, buf, (size_t)n);
}

void tn_jw_int(tn_jw *w, long long x)
{
    char buf[32];
    int n = snprintf(buf, sizeof buf, "%lld", x);
    sep(w);
    tn_bytes_put(&w->out, buf, (size_t)n);
}

void tn_jw_bool(tn_jw *w, int b)
{
    sep(w);
    tni_bytes_puts(&w->out, b ? "true" : "false");
}

void tn_jw_null(tn_jw *w)
{
    sep(w);
    tni_bytes_puts(&w->out, "null");
}

void tn_jw_raw(tn_jw *w, const char *json, size_t n)
{
    sep(w);
    tn_bytes_put(&w->out, json, n);
}

void tn_jw_value(tn_jw *w, const tn_json *v)
{
    const tn_json *c;
    switch (v->type) {
    case TN_JSON_NULL: tn_jw_null(w); break;
    case TN_JSON_BOOL: tn_jw_bool(w, v->num != 0); break;
    case TN_JSON_NUMBER:
        if (v->is_int && fabs(v->num) <= 9007199254740992.0)
            tn_jw_int(w, (long long)v->num);
        else
            tn_jw_double(w, v->num);
        break;
    case TN_JSON_STRING: tn_jw_string_n(w, v->str, v->len); break;
    case TN_JSON_ARRAY:
        tn_jw_array_begin(w);
        for (c = v->child; c; c = c->next)
            tn_jw_value(w, c);
        tn_jw_array_end(w);
        break;
    case TN_JSON_OBJECT:
        tn_jw_object_begin(w);
        for (c = v->child; c; c = c->next) {
            tn_jw_key(w, c->key);
            tn_jw_value(w, c);
        }
        tn_jw_object_end(w);
        break;
    }
}
