/* base64 (RFC 4648, standard alphabet, padded) and the handshake's accept key (RFC 6455 4.2.2). */
#include "internal.h"

#include <string.h>

static const char alphabet[] =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

size_t tni_base64_encode(const unsigned char *in, size_t n, char *out)
{
    size_t i, o = 0;
    for (i = 0; i + 2 < n; i += 3) {
        unsigned long v = (unsigned long)in[i] << 16 | (unsigned long)in[i + 1] << 8 | in[i + 2];
        out[o++] = alphabet[v >> 18 & 63];
        out[o++] = alphabet[v >> 12 & 63];
        out[o++] = alphabet[v >> 6 & 63];
        out[o++] = alphabet[v & 63];
    }
    if (n - i == 1) {
        unsigned long v = (unsigned long)in[i] << 16;
        out[o++] = alphabet[v >> 18 & 63];
        out[o++] = alphabet[v >> 12 & 63];
        out[o++] = '=';
        out[o++] = '=';
    } else if (n - i == 2) {
        unsigned long v = (unsigned long)in[i] << 16 | (unsigned long)in[i + 1] << 8;
        out[o++] = alphabet[v >> 18 & 63];
        out[o++] = alphabet[v >> 12 & 63];
        out[o++] = alphabet[v >> 6 & 63];
        out[o++] = '=';
    }
    out[o] = '\0';
    return o;
}

static int sextet(char c)
{
    const char *p = c ? strchr(alphabet, c) : NULL;
    return p ? (int)(p - alphabet) : -1;
}

long tni_base64_decode(const char *in, size_t n, unsigned char *out, size_t cap)
{
    size_t i, o = 0;
    if (n % 4)
        return -1;
    for (i = 0; i < n; i += 4) {
        int s[4], k, pad = 0;
        unsigned long v;
        for (k = 0; k < 4; k++) {
            if (in[i + k] == '=' && i + 4 == n && k >= 2) {
                s[k] = 0;
                pad++;
            } else if (pad || (s[k] = sextet(in[i + k])) < 0) {
                return -1; /* a data character after padding, or outside the alphabet */
            }
        }
        v = (unsigned long)s[0] << 18 | (unsigned long)s[1] << 12 | (unsigned long)s[2] << 6 |
            (unsigned long)s[3];
        if (o + 3 - (size_t)pad > cap)
            return -1;
        out[o++] = (unsigned char)(v >> 16);
        if (pad < 2)
            out[o++] = (unsigned char)(v >> 8);
        if (pad < 1)
            out[o++] = (unsigned char)v;
    }
    return (long)o;
}

void tni_ws_accept_key(const char *key, size_t n, char out[29])
{
    static const char guid[] = "258EAFA5-E914-47DA-95CA-C5AB0DC85B11";
    char buf[128 + sizeof guid];
    unsigned char digest[20];
    if (n > 128)
        n = 128; /* callers pass 24-character keys; the bound only keeps the copy safe */
    memcpy(buf, key, n);
    memcpy(buf + n, guid, sizeof guid - 1);
    tni_sha1(buf, n + sizeof guid - 1, digest);
    tni_base64_encode(digest, 20, out);
}
