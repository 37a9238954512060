/* The server's private state, shared by server.c (sockets, queues), rosbridge.c (ops) and
 * rosapi.c (the pseudo-services). */
#ifndef TENTOU_BRIDGE_SERVER_H
#define TENTOU_BRIDGE_SERVER_H

#include "internal.h"

#define TNI_NAME_MAX 256       /* bytes of a topic, service, type or id, NUL included */
#define TNI_MAX_TOPICS 64
#define TNI_MAX_SERVICES 64
#define TNI_MAX_PARAMS 16
#define TNI_MAX_SUBS 64        /* subscriptions per client */
#define TNI_PENDING 16         /* handshake slots, apart from the max_clients open ones: when
                                  all are taken the oldest handshake makes room for the new one,
                                  so half-open sockets cannot lock real clients out */

enum { TNI_C_FREE = 0, TNI_C_HANDSHAKE, TNI_C_OPEN, TNI_C_CLOSING };
enum { TNI_COMP_NONE = 0, TNI_COMP_CBOR, TNI_COMP_CBOR_RAW };
enum { TNI_LEVEL_NONE = 0, TNI_LEVEL_ERROR, TNI_LEVEL_WARNING, TNI_LEVEL_INFO };

/* One encoded frame (WebSocket header included), shared by the queues that hold it. */
typedef struct tni_frame {
    int refs;
    int reliable;        /* replies, latched and control frames are never dropped */
    size_t len;
    unsigned char data[1];
} tni_frame;

typedef struct tni_qent {
    tni_frame *f;
    unsigned sub;        /* the subscription serial of a state frame, 0 otherwise */
} tni_qent;

typedef struct tni_sub {
    unsigned serial;
    int topic;                    /* index into tn_bridge.topics */
    char spelling[TNI_NAME_MAX];  /* the topic as the client wrote it */
    char id[TNI_NAME_MAX];        /* the id's JSON text, "" if none */
    int compression;
    double throttle;              /* seconds between frames, 0 for all */
    int queue_length;             /* queued frames of this subscription, 0 for the default */
    double last_sent;             /* monotonic time of the last frame */
} tni_sub;

typedef struct tni_client {
    int state;
    int opened;                   /* 1 once the handshake succeeded: holds an open-client slot */
    int fd;
    double t_open;                /* accept time */
    double t_alive;               /* last input */
    double t_ping;                /* last ping sent, 0 when none is pending */
    double t_closing;             /* when the close frame was queued */
    tn_bytes in;                  /* unparsed input */
    size_t head_seen;             /* handshake: bytes of in searched for the head's end, so
                                     that a head sent a byte at a time costs linear time */
    tni_ws_rx rx;
    tni_qent *q;                  /* output FIFO; q[0] is being written */
    int qcount;
    size_t qbytes;
    size_t head_off;              /* bytes of q[0] already written */
    int level;                    /* set_level; error until the client sets another */
    tn_bytes frag;                /* a message arriving in fragment ops, reassembled in order */
    char frag_id[TNI_NAME_MAX];   /* its id's JSON text */
    int frag_next, frag_total;    /* the fragment expected next, and how many make it */
    int in_fragment;              /* 1 while a reassembled message is being handled */
    tni_sub *subs;                /* grown on demand up to TNI_MAX_SUBS: most clients have a
                                     few, and a slot costs its size at every bridge's start */
    int nsub, subcap;
} tni_client;

typedef struct tni_topic {
    char name[TNI_NAME_MAX];      /* normalized, leading '/' */
    char type[TNI_NAME_MAX];
    const char *typedef_text;     /* full definition text, NULL when unknown */
    unsigned flags;
    int relay;                    /* added by a client (advertise or subscribe with a type) */
    int has_latched;
    tn_bytes latched_json, latched_cbor, latched_raw;
    double latched_stamp;
} tni_topic;

typedef struct tni_service {
    char name[TNI_NAME_MAX];
    char type[TNI_NAME_MAX];
} tni_service;

typedef struct tni_param {
    char name[TNI_NAME_MAX];
    char *json;                   /* owned */
} tni_param;

struct tn_bridge {
    tn_bridge_config cfg;
    int lfd;
    int port;
    tni_client *clients;          /* max_clients + TNI_PENDING slots */
    int nslot;
    int nused;                    /* every client in use is in clients[0..nused): the loops
                                     over clients cost what is connected, not the maximum */
    /* TNI_MAX_TOPICS and TNI_MAX_SERVICES entries, each written whole when added and not
     * cleared before: a bridge touches the memory of what it has, not of its bounds */
    tni_topic *topics;
    int ntopic;
    tni_service *services;
    int nservice;
    tni_param params[TNI_MAX_PARAMS];
    int nparam;
    unsigned sub_serial;
    double sim_time;
    tn_bridge_stats stats;
    tn_jw reply;                  /* scratch for one reply */
    tn_jw values;                 /* scratch for service values */
    tn_bytes raw_types;           /* cached topics_and_raw_types values, empty when stale */
    void *pollfds;
};

double tni_now(void);                                   /* monotonic seconds */
void tni_log(tn_bridge *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
tni_frame *tni_frame_new(int opcode, const void *payload, size_t n, int reliable);
void tni_frame_unref(tni_frame *f);
/* Queues f on c (taking a reference) under the client's bounds; see server.c. */
void tni_enqueue(tn_bridge *b, tni_client *c, tni_frame *f, const tni_sub *sub);
/* Queues a reliable text frame holding json. */
void tni_send_text(tn_bridge *b, tni_client *c, const unsigned char *json, size_t n);
/* Starts the closing handshake with code (and drops pending input handling). */
void tni_close(tn_bridge *b, tni_client *c, int code, const char *why);
int tni_topic_find(const tn_bridge *b, const char *normalized);
int tni_service_find(const tn_bridge *b, const char *normalized);
/* A publish frame of topic t for a subscription's spelling and compression, from the given
 * encodings; NULL on allocation failure. */
tni_frame *tni_publish_frame(const char *spelling, int compression, const tn_bytes *json,
                             const tn_bytes *cbor, const tn_bytes *raw, double stamp,
                             int reliable);

/* Takes a connected socket as a client, as if accepted (its handshake still to come), or already
 * open when open is set (then the slot counts as a client's even past max_clients); NULL (fd
 * closed) when no slot is free. For programs that connect clients themselves, and the fuzz
 * targets (socketpairs). */
tni_client *tni_adopt(tn_bridge *b, int fd, int open);
/* rosbridge.c: one complete text message from c */
void tni_rb_message(tn_bridge *b, tni_client *c, const char *text, size_t n);
/* rosbridge.c: a status frame to c if its level admits it */
void tni_rb_status(tn_bridge *b, tni_client *c, int level, const char *msg, const tn_json *id);
/* rosapi.c: 1 if name is a rosapi service (then values or error are filled), else 0 */
int tni_rosapi_call(tn_bridge *b, const char *name, const tn_json *args, tn_jw *values,
                    char *error, size_t error_size, int *ok);
/* msgdef.c: the "typedefs" member of a message_details reply for type; -1 (nothing written)
 * when the type is unknown */
int tni_message_details(tn_jw *w, const char *type);
/* rosapi.c: registers the rosapi services in b->services */
void tni_rosapi_register(tn_bridge *b);

#endif
