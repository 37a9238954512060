/* The message writer: one ROS message written once, encoded as JSON, CBOR and ROS 1 binary.
 * CBOR and ROS 1 need element counts before the elements; a container's head is reserved at
 * its start and written when it ends (the CBOR content then moves back to a minimal head). */
#include "internal.h"

#include <math.h>
#include <string.h>

#define NO_MARK ((size_t)-1)
#define CBOR_RESERVE 5 /* a head with a 32-bit count */

void tn_msg_init(tn_msg *m)
{
    memset(m, 0, sizeof *m);
    tn_jw_init(&m->json);
}

void tn_msg_reset(tn_msg *m)
{
    tn_bytes c = m->cbor, r = m->raw;
    tn_jw j = m->json;
    memset(m, 0, sizeof *m);
    m->json = j;
    tn_jw_reset(&m->json);
    m->cbor = c;
    m->cbor.len = 0;
    m->cbor.failed = 0;
    m->raw = r;
    m->raw.len = 0;
    m->raw.failed = 0;
}

void tn_msg_free(tn_msg *m)
{
    tn_jw_free(&m->json);
    tn_bytes_free(&m->cbor);
    tn_bytes_free(&m->raw);
    memset(m, 0, sizeof *m);
}

/* the key (or nothing inside an array) before an item, counted in its container */
static void item(tn_msg *m, const char *key)
{
    if (m->depth > 0)
        m->count[m->depth - 1]++;
    if (key) {
        tn_jw_key(&m->json, key);
        tni_cbor_text(&m->cbor, key, strlen(key));
    }
}

static void begin(tn_msg *m, const char *key, int array)
{
    static const unsigned char zero[CBOR_RESERVE] = {0};
    item(m, key);
    if (m->depth >= TN_MSG_MAX_DEPTH) {
        m->failed = 1;
        return;
    }
    if (array)
        tn_jw_array_begin(&m->json);
    else
        tn_jw_object_begin(&m->json);
    m->cbor_mark[m->depth] = m->cbor.len;
    tn_bytes_put(&m->cbor, zero, CBOR_RESERVE);
    m->raw_mark[m->depth] = array ? m->raw.len : NO_MARK;
    if (array)
        tni_bytes_le32(&m->raw, 0);
    m->count[m->depth] = 0;
    m->depth++;
}

static void end(tn_msg *m, int array)
{
    tn_bytes head = {0};
    size_t at, content;
    int d;
    if (m->depth <= 0 || (m->raw_mark[m->depth - 1] != NO_MARK) != array) {
        m->failed = 1;
        return;
    }
    d = --m->depth;
    if (array)
        tn_jw_array_end(&m->json);
    else
        tn_jw_object_end(&m->json);
    if (m->cbor.failed || m->raw.failed)
        return;
    /* CBOR: the minimal head, then the content moved up against it */
    tni_cbor_head(&head, array ? 4 : 5, m->count[d]);
    if (head.failed) {
        m->failed = 1;
        return;
    }
    at = m->cbor_mark[d];
    content = m->cbor.len - at - CBOR_RESERVE;
    memcpy(m->cbor.data + at, head.data, head.len);
    memmove(m->cbor.data + at + head.len, m->cbor.data + at + CBOR_RESERVE, content);
    m->cbor.len = at + head.len + content;
    tn_bytes_free(&head);
    if (array) {
        unsigned char *p = m->raw.data + m->raw_mark[d];
        uint32_t n = m->count[d];
        p[0] = (unsigned char)n;
        p[1] = (unsigned char)(n >> 8);
        p[2] = (unsigned char)(n >> 16);
        p[3] = (unsigned char)(n >> 24);
    }
}

void tn_msg_struct_begin(tn_msg *m, const char *key) { begin(m, key, 0); }
void tn_msg_struct_end(tn_msg *m) { end(m, 0); }
void tn_msg_array_begin(tn_msg *m, const char *key) { begin(m, key, 1); }
void tn_msg_array_end(tn_msg *m) { end(m, 1); }

void tn_msg_f64(tn_msg *m, const char *key, double x)
{
    unsigned char p[8];
    uint64_t u;
    int i;
    item(m, key);
    tn_jw_double(&m->json, x);
    if (isfinite(x))
        tni_cbor_f64(&m->cbor, x);
    else
        tni_cbor_null(&m->cbor); /* the same tree as the JSON */
    memcpy(&u, &x, 8);
    for (i = 0; i < 8; i++)
        p[i] = (unsigned char)(u >> (8 * i));
    tn_bytes_put(&m->raw, p, 8);
}

void tn_msg_u32(tn_msg *m, const char *key, uint32_t x)
{
    item(m, key);
    tn_jw_int(&m->json, (long long)x);
    tni_cbor_uint(&m->cbor, x);
    tni_bytes_le32(&m->raw, x);
}

void tn_msg_i8(tn_msg *m, const char *key, int x)
{
    item(m, key);
    tn_jw_int(&m->json, x);
    tni_cbor_int(&m->cbor, x);
    tni_bytes_byte(&m->raw, (unsigned char)(signed char)x);
}

void tn_msg_bool(tn_msg *m, const char *key, int b)
{
    item(m, key);
    tn_jw_bool(&m->json, b);
    tni_cbor_bool(&m->cbor, b);
    tni_bytes_byte(&m->raw, b ? 1 : 0);
}

void tn_msg_string_n(tn_msg *m, const char *key, const char *s, size_t n)
{
    item(m, key);
    tn_jw_string_n(&m->json, s, n);
    tni_cbor_text(&m->cbor, s, n);
    tni_bytes_le32(&m->raw, (uint32_t)n);
    tn_bytes_put(&m->raw, s, n);
}

void tn_msg_string(tn_msg *m, const char *key, const char *s)
{
    tn_msg_string_n(m, key, s ? s : "", s ? strlen(s) : 0);
}

void tn_msg_time(tn_msg *m, const char *key, double t)
{
    double secs;
    uint32_t s, ns;
    if (!(t > 0))
        t = 0;
    if (t > 4294967295.0)
        t = 4294967295.0;
    secs = floor(t);
    s = (uint32_t)secs;
    ns = (uint32_t)floor((t - secs) * 1e9 + 0.5);
    if (ns >= 1000000000u) {
        s++;
        ns -= 1000000000u;
    }
    tn_msg_struct_begin(m, key);
    tn_msg_u32(m, "secs", s);
    tn_msg_u32(m, "nsecs", ns);
    tn_msg_struct_end(m);
}

void tn_msg_header(tn_msg *m, const char *key, uint32_t seq, double stamp, const char *frame)
{
    tn_msg_struct_begin(m, key);
    tn_msg_u32(m, "seq", seq);
    tn_msg_time(m, "stamp", stamp);
    tn_msg_string(m, "frame_id", frame);
    tn_msg_struct_end(m);
}
