/* The growable byte buffer every encoder writes into, and name normalization. */
#include "internal.h"

#include <stdlib.h>
#include <string.h>

int tni_bytes_reserve(tn_bytes *b, size_t extra)
{
    size_t want, cap;
    unsigned char *p;
    if (b->failed)
        return -1;
    if (extra > (size_t)-1 / 2 - b->len) {
        b->failed = 1;
        return -1;
    }
    want = b->len + extra + 1; /* room for the terminating NUL */
    if (want <= b->cap)
        return 0;
    cap = b->cap ? b->cap : 256;
    while (cap < want)
        cap *= 2;
    p = realloc(b->data, cap);
    if (!p) {
        b->failed = 1;
        return -1;
    }
    b->data = p;
    b->cap = cap;
    return 0;
}

void tn_bytes_put(tn_bytes *b, const void *data, size_t n)
{
    if (tni_bytes_reserve(b, n))
        return;
    if (n)
        memcpy(b->data + b->len, data, n);
    b->len += n;
    b->data[b->len] = 0;
}

void tn_bytes_free(tn_bytes *b)
{
    free(b->data);
    memset(b, 0, sizeof *b);
}

void tni_bytes_puts(tn_bytes *b, const char *s) { tn_bytes_put(b, s, strlen(s)); }

void tni_bytes_byte(tn_bytes *b, unsigned char c) { tn_bytes_put(b, &c, 1); }

void tni_bytes_le32(tn_bytes *b, uint32_t x)
{
    unsigned char p[4];
    p[0] = (unsigned char)x;
    p[1] = (unsigned char)(x >> 8);
    p[2] = (unsigned char)(x >> 16);
    p[3] = (unsigned char)(x >> 24);
    tn_bytes_put(b, p, 4);
}

int tni_name_normalize(const char *name, char *out, size_t cap)
{
    size_t n;
    while (*name == '/')
        name++;
    n = strlen(name);
    if (n == 0 || n + 2 > cap)
        return -1;
    out[0] = '/';
    memcpy(out + 1, name, n + 1);
    return 0;
}
