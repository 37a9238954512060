/* Interfaces shared between the bridge's files (tni_ prefix); not installed. Each layer here is
 * free of sockets so the unit tests can drive it with plain buffers. */
#ifndef TENTOU_BRIDGE_INTERNAL_H
#define TENTOU_BRIDGE_INTERNAL_H

#include "tentou/bridge.h"

#include <stddef.h>
#include <stdint.h>

/* ---- SHA-1 (RFC 3174) and base64 (RFC 4648), for the handshake ---- */
void tni_sha1(const void *data, size_t n, unsigned char digest[20]);
/* Writes the base64 of n bytes and a NUL into out (>= 4 * ((n + 2) / 3) + 1); returns length. */
size_t tni_base64_encode(const unsigned char *in, size_t n, char *out);
/* Decodes padded base64 into out (cap bytes); returns the byte count or -1 if malformed. */
long tni_base64_decode(const char *in, size_t n, unsigned char *out, size_t cap);
/* Sec-WebSocket-Accept for a key: base64(SHA1(key + GUID)) into out (>= 29 bytes). */
void tni_ws_accept_key(const char *key, size_t n, char out[29]);

/* ---- UTF-8 (RFC 3629): 1 when valid, no overlongs, surrogates or code points > U+10FFFF ---- */
int tni_utf8_valid(const unsigned char *s, size_t n);

/* ---- HTTP upgrade ---- */
#define TNI_HTTP_MAX_HEADER 8192

/* Looks for the end of the request head ("\r\n\r\n"); returns its length or 0 if incomplete. */
size_t tni_http_head_length(const char *buf, size_t n);
/* Checks one upgrade request head (n bytes). Returns the HTTP status: 101 (then resp holds the
 * switching reply), or 400, 403, 405, 426 (resp holds the refusal). why gets a short reason. */
int tni_http_handshake(const char *req, size_t n, const char *const *origins, int norigins,
                       char *resp, size_t resp_cap, char *why, size_t why_cap);
/* A complete refusal response for status (400, 403, 405, 426, 503) into resp; returns length. */
size_t tni_http_refusal(int status, char *resp, size_t cap);
/* 1 if origin (n bytes) is accepted: an http origin on a loopback host (any port), or the same
 * origin (RFC 6454: scheme and host ignoring case, port, the scheme's default when absent) as
 * one of the configured ones. A malformed origin (userinfo, a path, a port over 65535) never is. */
int tni_origin_allowed(const char *origin, size_t n, const char *const *origins, int norigins);

/* ---- RFC 6455 frames ---- */
enum {
    TNI_WS_MORE = 0,  /* need more input */
    TNI_WS_TEXT,      /* a complete text message (valid UTF-8) */
    TNI_WS_BINARY,    /* a complete binary message */
    TNI_WS_PING,      /* a ping; answer with a pong of the same payload */
    TNI_WS_PONG,      /* a pong */
    TNI_WS_CLOSE,     /* a close; echo code (0: none given) and close */
    TNI_WS_FAIL       /* a protocol violation: close with code */
};

/* Incoming frame parser state for one connection. */
typedef struct tni_ws_rx {
    size_t max_message;   /* bound on one (reassembled) message */
    int frag_opcode;      /* 1 or 2 while a fragmented message is open, else 0 */
    tn_bytes msg;         /* the message being reassembled */
} tni_ws_rx;

typedef struct tni_ws_event {
    const unsigned char *data; /* payload (unmasked), valid until the next parse call */
    size_t len;
    int code;                  /* CLOSE: the peer's code (0 if none); FAIL: the code to send */
    const char *why;           /* FAIL: a short reason */
} tni_ws_event;

/* Parses at most one frame from in[0..n) (unmasking it in place). Sets *used to the bytes
 * consumed and returns a TNI_WS_* kind. A declared length above the bound fails (1009) before
 * its payload is read. */
int tni_ws_parse(tni_ws_rx *rx, unsigned char *in, size_t n, size_t *used, tni_ws_event *ev);
void tni_ws_rx_free(tni_ws_rx *rx);
/* Writes an unmasked FIN frame header for opcode and payload length into hdr; returns 2..10. */
size_t tni_ws_header(unsigned char hdr[10], int opcode, size_t len);

/* ---- CBOR (RFC 8949) writer: the items the bridge sends ---- */
void tni_cbor_head(tn_bytes *b, int major, uint64_t value); /* minimal-length head */
void tni_cbor_uint(tn_bytes *b, uint64_t x);
void tni_cbor_int(tn_bytes *b, long long x);
void tni_cbor_text(tn_bytes *b, const char *s, size_t n);
void tni_cbor_bytes(tn_bytes *b, const void *s, size_t n);
void tni_cbor_array(tn_bytes *b, size_t n);
void tni_cbor_map(tn_bytes *b, size_t n);
void tni_cbor_bool(tn_bytes *b, int v);
void tni_cbor_null(tn_bytes *b);
void tni_cbor_f64(tn_bytes *b, double x);
void tni_cbor_value(tn_bytes *b, const tn_json *v);        /* a parsed JSON value as CBOR */

/* ---- bytes helpers ---- */
int tni_bytes_reserve(tn_bytes *b, size_t extra);          /* 0, or -1 (and failed) */
void tni_bytes_puts(tn_bytes *b, const char *s);
void tni_bytes_byte(tn_bytes *b, unsigned char c);
void tni_bytes_le32(tn_bytes *b, uint32_t x);

/* ---- names: "a/b" and "/a/b" denote the same topic or service ---- */
/* Writes name with exactly one leading '/' into out (cap bytes); -1 if too long or empty. */
int tni_name_normalize(const char *name, char *out, size_t cap);

#endif
