/* A CBOR writer (RFC 8949): definite lengths, minimal heads, float64 for every real. */
#include "internal.h"

#include <string.h>

void tni_cbor_head(tn_bytes *b, int major, uint64_t v)
{
    unsigned char h[9];
    size_t n, i;
    unsigned char m = (unsigned char)(major << 5);
    if (v < 24) { h[0] = m | (unsigned char)v; n = 1; }
    else if (v <= 0xFF) { h[0] = m | 24; n = 2; }
    else if (v <= 0xFFFF) { h[0] = m | 25; n = 3; }
    else if (v <= 0xFFFFFFFFu) { h[0] = m | 26; n = 5; }
    else { h[0] = m | 27; n = 9; }
    for (i = 1; i < n; i++)
        h[i] = (unsigned char)(v >> (8 * (n - 1 - i)));
    tn_bytes_put(b, h, n);
}

void tni_cbor_uint(tn_bytes *b, uint64_t x) { tni_cbor_head(b, 0, x); }

void tni_cbor_int(tn_bytes *b, long long x)
{
    if (x >= 0)
        tni_cbor_head(b, 0, (uint64_t)x);
    else
        tni_cbor_head(b, 1, (uint64_t)(-(x + 1))); /* -1 - n, without overflow at LLONG_MIN */
}

void tni_cbor_text(tn_bytes *b, const char *s, size_t n)
{
    tni_cbor_head(b, 3, n);
    tn_bytes_put(b, s, n);
}

void tni_cbor_bytes(tn_bytes *b, const void *s, size_t n)
{
    tni_cbor_head(b, 2, n);
    tn_bytes_put(b, s, n);
}

void tni_cbor_array(tn_bytes *b, size_t n) { tni_cbor_head(b, 4, n); }
void tni_cbor_map(tn_bytes *b, size_t n) { tni_cbor_head(b, 5, n); }
void tni_cbor_bool(tn_bytes *b, int v) { tni_bytes_byte(b, v ? 0xF5 : 0xF4); }
void tni_cbor_null(tn_bytes *b) { tni_bytes_byte(b, 0xF6); }

void tni_cbor_f64(tn_bytes *b, double x)
{
    unsigned char h[9];
    uint64_t u;
    int i;
    memcpy(&u, &x, 8);
    h[0] = 0xFB;
    for (i = 0; i < 8; i++)
        h[1 + i] = (unsigned char)(u >> (56 - 8 * i));
    tn_bytes_put(b, h, 9);
}

void tni_cbor_value(tn_bytes *b, const tn_json *v)
{
    const tn_json *c;
    switch (v->type) {
    case TN_JSON_NULL: tni_cbor_null(b); break;
    case TN_JSON_BOOL: tni_cbor_bool(b, v->num != 0); break;
    case TN_JSON_NUMBER:
        if (v->is_int && v->num >= -9007199254740992.0 && v->num <= 9007199254740992.0)
            tni_cbor_int(b, (long long)v->num);
        else
            tni_cbor_f64(b, v->num);
        break;
    case TN_JSON_STRING: tni_cbor_text(b, v->str, v->len); break;
    case TN_JSON_ARRAY:
        tni_cbor_array(b, v->len);
        for (c = v->child; c; c = c->next)
            tni_cbor_value(b, c);
        break;
    case TN_JSON_OBJECT:
        tni_cbor_map(b, v->len);
        for (c = v->child; c; c = c->next) {
            tni_cbor_text(b, c->key, strlen(c->key));
            tni_cbor_value(b, c);
        }
        break;
    }
}
