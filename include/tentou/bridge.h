/* tentou bridge: a rosbridge v2 server (JSON or CBOR over WebSocket) with no ROS dependency.
 *
 * A separate library (libtentou-bridge.a) beside the core, so the core stays free of sockets.
 * Single-threaded: the owner calls tn_bridge_poll from its own loop; every callback runs inside
 * tn_bridge_poll, and frames of one connection are handled strictly in order. Everything the
 * server reads is bounded (headers, frames, messages, JSON depth, queues, clients).
 *
 * Three parts: a JSON reader (DOM) and writer, a message writer that encodes one ROS message at
 * once as JSON, CBOR and ROS 1 binary, and the server. */
#ifndef TENTOU_BRIDGE_H
#define TENTOU_BRIDGE_H

#include "base.h"

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- bytes */

/* A growable byte buffer; a failed allocation sets failed and drops later writes. */
typedef struct tn_bytes {
    unsigned char *data; /* owned; NUL-terminated when len > 0 */
    size_t len;          /* used bytes */
    size_t cap;          /* allocated bytes */
    int failed;          /* 1 after an allocation failure */
} tn_bytes;

TN_API void tn_bytes_free(tn_bytes *b);                               /* frees and zeroes b */
TN_API void tn_bytes_put(tn_bytes *b, const void *data, size_t n);    /* appends n bytes */

/* ---------------------------------------------------------------- JSON reader */

typedef enum tn_json_type {
    TN_JSON_NULL = 0,
    TN_JSON_BOOL,
    TN_JSON_NUMBER,
    TN_JSON_STRING,
    TN_JSON_ARRAY,
    TN_JSON_OBJECT
} tn_json_type;

/* One value of a parsed document; owned by its tn_json_doc. */
typedef struct tn_json {
    int type;               /* tn_json_type */
    int is_int;             /* number written as an integer (no '.', no exponent) */
    double num;             /* number value; 1 or 0 for a bool */
    const char *str;        /* string value, decoded UTF-8, NUL-terminated */
    size_t len;             /* string bytes, or number of children of an array or object */
    const char *key;        /* member name inside an object, else NULL */
    size_t src_begin;       /* byte offset of the value in the parsed text */
    size_t src_end;         /* one past its last byte */
    struct tn_json *child;  /* first element or member */
    struct tn_json *next;   /* next sibling */
} tn_json;

/* A parsed document; zero-initialize, parse, then free with tn_json_doc_free. */
typedef struct tn_json_doc {
    tn_json *root;          /* the top-level value, NULL before a successful parse */
    void *chunks;           /* node storage (private) */
    char *strings;          /* decoded strings (private) */
} tn_json_doc;

#define TN_JSON_MAX_DEPTH 32

/* Parses len bytes of text (strict RFC 8259, depth <= max_depth) into doc; on failure err holds
 * the column (byte offset + 1) and doc is empty. */
TN_API tn_status tn_json_parse(tn_json_doc *doc, const char *text, size_t len, int max_depth,
                               tn_error *err);
TN_API void tn_json_doc_free(tn_json_doc *doc);                      /* frees and zeroes doc */
TN_API const tn_json *tn_json_get(const tn_json *obj, const char *key); /* member, NULL if absent */
TN_API const tn_json *tn_json_at(const tn_json *arr, size_t i);    /* element i, NULL if absent */
TN_API int tn_json_number(const tn_json *v, double *out);          /* 1 and *out if v is a number */
TN_API const char *tn_json_string(const tn_json *v);               /* the string, NULL if not one */

/* ---------------------------------------------------------------- JSON writer */

/* Writes JSON with commas placed automatically; floats always carry '.' or 'e', NaN and
 * infinities become null (and set nonfinite), output is locale-independent. */
typedef struct tn_jw {
    tn_bytes out;                          /* the text written so far */
    int depth;                             /* open containers */
    unsigned char first[TN_JSON_MAX_DEPTH + 1]; /* 1 while a container has no element yet */
    int after_key;                         /* a key was written, its value comes next */
    int nonfinite;                         /* 1 after a NaN or infinity was written as null */
    int failed;                            /* 1 after misuse (depth) or allocation failure */
} tn_jw;

TN_API void tn_jw_init(tn_jw *w);          /* empty writer */
TN_API void tn_jw_reset(tn_jw *w);         /* empties w, keeping its buffer */
TN_API void tn_jw_free(tn_jw *w);          /* frees its buffer */
TN_API void tn_jw_object_begin(tn_jw *w);
TN_API void tn_jw_object_end(tn_jw *w);
TN_API void tn_jw_array_begin(tn_jw *w);
TN_API void tn_jw_array_end(tn_jw *w);
TN_API void tn_jw_key(tn_jw *w, const char *key);                 /* member name (NUL-terminated) */
TN_API void tn_jw_string(tn_jw *w, const char *s);                /* NULL writes null */
TN_API void tn_jw_string_n(tn_jw *w, const char *s, size_t n);    /* n bytes of UTF-8 */
TN_API void tn_jw_double(tn_jw *w, double x);                     /* shortest round-trip form */
TN_API void tn_jw_int(tn_jw *w, long long x);
TN_API void tn_jw_bool(tn_jw *w, int b);
TN_API void tn_jw_null(tn_jw *w);
TN_API void tn_jw_raw(tn_jw *w, const char *json, size_t n);        /* an already encoded value */
TN_API void tn_jw_value(tn_jw *w, const tn_json *v);                /* a parsed value, re-encoded */
/* Formats x as JSON into buf (>= 32 bytes), "null" when not finite; returns the length. */
TN_API int tn_json_format_double(char *buf, double x);

/* ---------------------------------------------------------------- message writer */

#define TN_MSG_MAX_DEPTH 16

/* One ROS message encoded three ways at once: JSON text, CBOR (the same tree) and the ROS 1
 * binary serialization (for compression "cbor-raw"). Fields must be written in the order of
 * the message definition; key is NULL for array elements. */
typedef struct tn_msg {
    tn_jw json;                    /* the JSON encoding */
    tn_bytes cbor;                 /* the CBOR encoding */
    tn_bytes raw;                  /* the ROS 1 serialization */
    int depth;
    size_t cbor_mark[TN_MSG_MAX_DEPTH]; /* where each open container's header went */
    size_t raw_mark[TN_MSG_MAX_DEPTH];  /* where each open array's count went (or -1) */
    uint32_t count[TN_MSG_MAX_DEPTH];   /* items written into each open container */
    int failed;                    /* 1 after misuse or allocation failure */
} tn_msg;

TN_API void tn_msg_init(tn_msg *m);
TN_API void tn_msg_reset(tn_msg *m);                                  /* empties m, keeps buffers */
TN_API void tn_msg_free(tn_msg *m);
TN_API void tn_msg_struct_begin(tn_msg *m, const char *key);          /* a nested message */
TN_API void tn_msg_struct_end(tn_msg *m);
TN_API void tn_msg_array_begin(tn_msg *m, const char *key);           /* a variable-length array */
TN_API void tn_msg_array_end(tn_msg *m);
TN_API void tn_msg_f64(tn_msg *m, const char *key, double x);         /* float64 */
TN_API void tn_msg_u32(tn_msg *m, const char *key, uint32_t x);       /* uint32 */
TN_API void tn_msg_i8(tn_msg *m, const char *key, int x);             /* int8 / byte */
TN_API void tn_msg_bool(tn_msg *m, const char *key, int b);           /* bool (uint8 in ROS 1) */
TN_API void tn_msg_string(tn_msg *m, const char *key, const char *s); /* string (UTF-8) */
TN_API void tn_msg_string_n(tn_msg *m, const char *key, const char *s, size_t n);
/* A ROS 1 time {secs, nsecs} from seconds t >= 0 (clamped at 0). */
TN_API void tn_msg_time(tn_msg *m, const char *key, double t);
/* A std_msgs/Header {seq, stamp, frame_id}. */
TN_API void tn_msg_header(tn_msg *m, const char *key, uint32_t seq, double stamp,
                          const char *frame);

/* ---------------------------------------------------------------- server */

/* flags of a topic */
#define TN_BRIDGE_OUT 1u     /* the owner publishes it */
#define TN_BRIDGE_IN 2u      /* clients publish it; messages go to on_publish */
#define TN_BRIDGE_LATCHED 4u /* the last message is sent to every new subscriber */

typedef struct tn_bridge tn_bridge;

/* A client published msg on an TN_BRIDGE_IN topic (name normalized with a leading '/').
 * Return 0 to accept, or non-zero after writing a reason into error. */
typedef int (*tn_bridge_publish_fn)(void *user, const char *topic, const tn_json *msg,
                                    char *error, size_t error_size);
/* A client called a registered service (normalized name). Write the response values (an
 * object) into values and return 1, or write a reason into error and return 0. It may call
 * tn_bridge_publish; those frames reach the caller before the response. */
typedef int (*tn_bridge_service_fn)(void *user, const char *service, const tn_json *args,
                                    tn_jw *values, char *error, size_t error_size);
/* A diagnostic line for the operator (a rejected Origin, a dropped client), no newline. */
typedef void (*tn_bridge_log_fn)(void *user, const char *line);

typedef struct tn_bridge_config {
    const char *bind;             /* numeric IPv4 or IPv6 address to bind; default "127.0.0.1" */
    int port;                     /* TCP port; 0 picks a free one (see tn_bridge_port) */
    int max_clients;              /* open WebSocket clients; default 8, more get 503 */
    size_t max_message;           /* bytes of one incoming message; default 1 MiB (1009) */
    size_t max_queue_bytes;       /* bytes queued per client; default 4 MiB */
    int max_queue_frames;         /* frames queued per client; default 256 */
    int handshake_timeout_ms;     /* default 5000 */
    int ping_interval_ms;         /* keepalive ping period and pong timeout; default 20000 */
    const char *const *allow_origins; /* extra accepted origins (same origin), may be NULL */
    int nallow_origins;
    const char *node_name;        /* the node rosapi reports; default "/tentou_sim" */
    void *user;                   /* passed to the callbacks */
    tn_bridge_publish_fn on_publish;
    tn_bridge_service_fn on_service;
    tn_bridge_log_fn on_log;
} tn_bridge_config;

/* Counters for tn_bridge_stats. */
typedef struct tn_bridge_stats {
    int clients;                  /* open WebSocket clients */
    unsigned long accepted;       /* WebSocket upgrades accepted */
    unsigned long rejected;       /* handshakes refused (400, 403, 426, 503) */
    unsigned long frames_in;      /* messages received */
    unsigned long frames_out;     /* frames queued */
    unsigned long dropped;        /* state frames dropped for slow clients */
    unsigned long bad_messages;   /* messages answered with an error or ignored */
} tn_bridge_stats;

TN_API tn_bridge_config tn_bridge_config_default(void); /* the defaults documented above */
/* Creates a server listening on cfg->bind:cfg->port (cfg is copied; strings must outlive it).
 * NULL on failure with err set. */
TN_API tn_bridge *tn_bridge_new(const tn_bridge_config *cfg, tn_error *err);
/* Closes every client (1001) and frees b; b may be NULL. */
TN_API void tn_bridge_free(tn_bridge *b);
TN_API int tn_bridge_port(const tn_bridge *b);          /* the bound TCP port */
/* Registers a topic (name with a leading '/'); typedef_text NULL looks the type up among the
 * built-in definitions. Returns 0, or -1 with err set. */
TN_API int tn_bridge_add_topic(tn_bridge *b, const char *name, const char *type,
                               const char *typedef_text, unsigned flags, tn_error *err);
/* Registers a service answered by on_service. Returns 0, or -1 with err set. */
TN_API int tn_bridge_add_service(tn_bridge *b, const char *name, const char *type, tn_error *err);
/* Sets a parameter for rosapi/get_param to an encoded JSON value. Returns 0 or -1. */
TN_API int tn_bridge_set_param(tn_bridge *b, const char *name, const char *json_value);
/* Publishes m on an TN_BRIDGE_OUT topic to its subscribers; stamp (s) goes into the cbor-raw
 * envelope. A latched topic keeps m for later subscribers. Returns subscribers reached or -1. */
TN_API int tn_bridge_publish(tn_bridge *b, const char *topic, const tn_msg *m, double stamp);
TN_API int tn_bridge_subscribers(const tn_bridge *b, const char *topic); /* current subscriptions */
/* Waits up to timeout_ms (0: do not wait) for network events and handles them. Returns 0, or
 * -1 on a fatal error of the listening socket. */
TN_API int tn_bridge_poll(tn_bridge *b, int timeout_ms);
TN_API void tn_bridge_stats_get(const tn_bridge *b, tn_bridge_stats *out);
/* Sets the simulation time (s) that rosapi/get_time reports. */
TN_API void tn_bridge_set_time(tn_bridge *b, double sim_time);
/* Sends a status frame (level "error", "warning" or "info") to every client whose set_level
 * admits it, and to nobody else (unsolicited status breaks roslibpy). */
TN_API void tn_bridge_status(tn_bridge *b, const char *level, const char *msg);
/* The built-in full definition text (ROS 1 gendeps layout) of a type, NULL if unknown. */
TN_API const char *tn_bridge_typedef(const char *type);

#ifdef __cplusplus
}
#endif
#endif
