/* The HTTP/1.1 upgrade request of RFC 6455 section 4, checked strictly but leniently where real
 * clients differ (roslibpy writes "Upgrade: WebSocket"; Firefox "Connection: keep-alive, Upgrade").
 * Extensions and subprotocols offered by clients are never selected. */
#include "internal.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>

size_t tni_http_head_length(const char *buf, size_t n)
{
    size_t i;
    for (i = 3; i < n; i++)
        if (buf[i] == '\n' && buf[i - 1] == '\r' && buf[i - 2] == '\n' && buf[i - 3] == '\r')
            return i + 1;
    return 0;
}

/* 1 if a[0..an) and b[0..bn) are equal ignoring ASCII case */
static int span_ieq(const char *a, size_t an, const char *b, size_t bn)
{
    size_t i;
    if (an != bn)
        return 0;
    for (i = 0; i < an; i++)
        if (tolower((unsigned char)a[i]) != tolower((unsigned char)b[i]))
            return 0;
    return 1;
}

static int ieq(const char *a, size_t an, const char *b)
{
    return span_ieq(a, an, b, strlen(b));
}

/* 1 if the comma-separated list value[0..n) holds token (case-insensitive) */
static int has_token(const char *v, size_t n, const char *token)
{
    size_t i = 0;
    while (i < n) {
        size_t b, e;
        while (i < n && (v[i] == ' ' || v[i] == '\t' || v[i] == ','))
            i++;
        b = i;
        while (i < n && v[i] != ',')
            i++;
        e = i;
        while (e > b && (v[e - 1] == ' ' || v[e - 1] == '\t'))
            e--;
        if (e > b && ieq(v + b, e - b, token))
            return 1;
    }
    return 0;
}

/* An origin as RFC 6454 serialises it: scheme "://" host [":" port], nothing else (no userinfo,
 * path, query or trailing dot games). Scheme and host compare case-insensitively (RFC 6454
 * section 4 lowercases them; RFC 3986 section 6.2.2.1), the port as a number, an absent port
 * being the scheme's default (RFC 6454 section 4: https://h and https://h:443 are one origin). */
typedef struct {
    const char *scheme, *host;
    size_t scheme_n, host_n;
    long port; /* -1: none given and the scheme has no default */
} origin_parts;

static int parse_origin(const char *o, size_t n, origin_parts *p)
{
    size_t i = 0, h;
    if (n == 0 || !isalpha((unsigned char)o[0]))
        return 0;
    while (i < n && (isalnum((unsigned char)o[i]) || o[i] == '+' || o[i] == '-' || o[i] == '.'))
        i++;
    if (n - i < 3 || memcmp(o + i, "://", 3))
        return 0;
    p->scheme = o;
    p->scheme_n = i;
    h = i += 3;
    if (i < n && o[i] == '[') { /* an IPv6 literal */
        for (i++; i < n && (isxdigit((unsigned char)o[i]) || o[i] == ':' || o[i] == '.'); i++)
            ;
        if (i == n || o[i] != ']')
            return 0;
        i++;
    } else {
        while (i < n && (isalnum((unsigned char)o[i]) || o[i] == '-' || o[i] == '.'))
            i++;
    }
    p->host = o + h;
    p->host_n = i - h;
    if (p->host_n == 0)
        return 0;
    p->port = ieq(o, p->scheme_n, "http") ? 80 : ieq(o, p->scheme_n, "https") ? 443 : -1;
    if (i < n && o[i] == ':') {
        long port = 0;
        size_t d = ++i;
        while (i < n && isdigit((unsigned char)o[i]) && i - d < 5)
            port = port * 10 + (o[i++] - '0');
        if (i == d || port < 1 || port > 65535)
            return 0;
        p->port = port;
    }
    return i == n; /* anything left over ('@', '/', a sixth digit) is not an origin */
}

static int same_origin(const origin_parts *a, const origin_parts *b)
{
    return span_ieq(a->scheme, a->scheme_n, b->scheme, b->scheme_n) &&
           span_ieq(a->host, a->host_n, b->host, b->host_n) && a->port == b->port;
}

int tni_origin_allowed(const char *o, size_t n, const char *const *origins, int norigins)
{
    static const char *const loopback[] = {"localhost", "127.0.0.1", "[::1]"};
    origin_parts got, allowed;
    size_t i;
    int j;
    if (!parse_origin(o, n, &got))
        return 0; /* "null", a path, userinfo, a bad port */
    if (ieq(got.scheme, got.scheme_n, "http"))
        for (i = 0; i < sizeof loopback / sizeof loopback[0]; i++)
            if (ieq(got.host, got.host_n, loopback[i]))
                return 1; /* a page served from this machine, on any port */
    for (j = 0; j < norigins; j++)
        if (origins[j] && parse_origin(origins[j], strlen(origins[j]), &allowed) &&
            same_origin(&got, &allowed))
            return 1;
    return 0;
}

size_t tni_http_refusal(int status, char *resp, size_t cap)
{
    const char *reason, *extra = "";
    int n;
    switch (status) {
    case 403: reason = "Forbidden"; break;
    case 405: reason = "Method Not Allowed"; extra = "Allow: GET\r\n"; break;
    case 426: reason = "Upgrade Required"; extra = "Sec-WebSocket-Version: 13\r\nUpgrade: websocket\r\n"; break;
    case 503: reason = "Service Unavailable"; extra = "Retry-After: 1\r\n"; break;
    default: status = 400; reason = "Bad Request"; break;
    }
    n = snprintf(resp, cap,
                 "HTTP/1.1 %d %s\r\n%sContent-Type: text/plain\r\nContent-Length: %lu\r\n"
                 "Connection: close\r\n\r\n%d %s\n",
                 status, reason, extra, (unsigned long)(strlen(reason) + 5), status, reason);
    return n < 0 ? 0 : (size_t)n >= cap ? cap - 1 : (size_t)n;
}

static int refuse(int status, char *resp, size_t cap, char *why, size_t wcap, const char *msg)
{
    snprintf(why, wcap, "%s", msg);
    tni_http_refusal(status, resp, cap);
    return status;
}

/* what the handshake needs from the header fields */
typedef struct head {
    const char *key, *origin;
    size_t key_n, origin_n;
    int upgrade, connection, version, version_seen, host;
} head;

/* One field, its name from p to colon and its trimmed value from v to ve, into h; the reason
 * to refuse the request (400), or NULL. */
static const char *take_field(head *h, const char *p, const char *colon, const char *v,
                              const char *ve)
{
#define NAME(s) ieq(p, (size_t)(colon - p), s)
    if (NAME("Upgrade"))
        h->upgrade |= has_token(v, (size_t)(ve - v), "websocket");
    else if (NAME("Connection"))
        h->connection |= has_token(v, (size_t)(ve - v), "upgrade");
    else if (NAME("Host"))
        h->host = 1;
    else if (NAME("Sec-WebSocket-Version")) {
        h->version_seen = 1;
        h->version = (ve - v == 2 && v[0] == '1' && v[1] == '3');
    } else if (NAME("Sec-WebSocket-Key")) {
        if (h->key)
            return "repeated Sec-WebSocket-Key";
        h->key = v;
        h->key_n = (size_t)(ve - v);
    } else if (NAME("Origin")) {
        /* RFC 6454 section 7.3: at most one; with two, which one the check saw is unclear */
        if (h->origin)
            return "repeated Origin";
        h->origin = v;
        h->origin_n = (size_t)(ve - v);
    }
#undef NAME
    return NULL;
}

/* The header fields from p up to the empty line ending the head, into h; names compare
 * case-insensitively, values are trimmed. The reason to refuse the request (400), or NULL. */
static const char *read_fields(const char *p, const char *end, head *h)
{
    while (p < end) {
        const char *colon, *v, *ve, *eol = p, *bad;
        while (eol + 1 < end && !(eol[0] == '\r' && eol[1] == '\n'))
            eol++;
        if (eol + 1 >= end)
            return "header line without CRLF";
        if (eol == p)
            break; /* the empty line ending the head */
        colon = memchr(p, ':', (size_t)(eol - p));
        if (!colon || colon == p || *p == ' ' || *p == '\t')
            return "malformed header line";
        v = colon + 1;
        while (v < eol && (*v == ' ' || *v == '\t'))
            v++;
        ve = eol;
        while (ve > v && (ve[-1] == ' ' || ve[-1] == '\t'))
            ve--;
        if ((bad = take_field(h, p, colon, v, ve)))
            return bad;
        p = eol + 2;
    }
    return NULL;
}

int tni_http_handshake(const char *req, size_t n, const char *const *origins, int norigins,
                       char *resp, size_t cap, char *why, size_t wcap)
{
    const char *p = req, *end = req + n, *eol, *bad;
    unsigned char raw[32];
    char accept[29];
    head h;

    /* request line: GET <target> HTTP/1.1 */
    eol = memchr(p, '\r', n);
    if (!eol || eol + 1 >= end || eol[1] != '\n')
        return refuse(400, resp, cap, why, wcap, "malformed request line");
    if ((size_t)(eol - p) < 14 || memcmp(p, "GET ", 4))
        return refuse(memchr(p, ' ', (size_t)(eol - p)) ? 405 : 400, resp, cap, why, wcap,
                      "not a GET request");
    if (memcmp(eol - 9, " HTTP/1.1", 9))
        return refuse(400, resp, cap, why, wcap, "not HTTP/1.1");
    memset(&h, 0, sizeof h);
    if ((bad = read_fields(eol + 2, end, &h)))
        return refuse(400, resp, cap, why, wcap, bad);
    if (!h.upgrade || !h.connection)
        return refuse(426, resp, cap, why, wcap, "not a WebSocket upgrade request");
    if (!h.version_seen || !h.version)
        return refuse(426, resp, cap, why, wcap, "Sec-WebSocket-Version is not 13");
    if (!h.host)
        return refuse(400, resp, cap, why, wcap, "no Host header");
    if (!h.key || h.key_n != 24 || tni_base64_decode(h.key, h.key_n, raw, sizeof raw) != 16)
        return refuse(400, resp, cap, why, wcap, "Sec-WebSocket-Key is not base64 of 16 bytes");
    if (h.origin && !tni_origin_allowed(h.origin, h.origin_n, origins, norigins)) {
        char msg[200];
        snprintf(msg, sizeof msg, "Origin '%.*s' is not allowed (see --allow-origin)",
                 (int)(h.origin_n > 120 ? 120 : h.origin_n), h.origin);
        return refuse(403, resp, cap, why, wcap, msg);
    }
    tni_ws_accept_key(h.key, h.key_n, accept);
    snprintf(resp, cap,
             "HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
             "Sec-WebSocket-Accept: %s\r\n\r\n",
             accept);
    snprintf(why, wcap, "ok");
    return 101;
}
