/* The server's sockets: a non-blocking listener and clients on one poll() loop, the handshake,
 * the frame loop, and per-client output FIFOs with bounds. A slow client loses its oldest state
 * frames first; when only replies are left and it is still over its bounds it is closed (1008). */
#include "server.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#define READ_CHUNK 65536

double tni_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void tni_log(tn_bridge *b, const char *fmt, ...)
{
    char line[512];
    va_list ap;
    if (!b->cfg.on_log)
        return;
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    b->cfg.on_log(b->cfg.user, line);
}

tn_bridge_config tn_bridge_config_default(void)
{
    tn_bridge_config c;
    memset(&c, 0, sizeof c);
    c.bind = "127.0.0.1";
    c.port = 9090;
    c.max_clients = 8;
    c.max_message = 1u << 20;
    c.max_queue_bytes = 4u << 20;
    c.max_queue_frames = 256;
    c.handshake_timeout_ms = 5000;
    c.ping_interval_ms = 20000;
    c.node_name = "/tentou_sim";
    return c;
}

/* ---- frames and queues ---- */

tni_frame *tni_frame_new(int opcode, const void *payload, size_t n, int reliable)
{
    unsigned char h[10];
    size_t hl = opcode >= 0 ? tni_ws_header(h, opcode, n) : 0; /* opcode -1: raw HTTP bytes */
    tni_frame *f = malloc(sizeof *f + hl + n);
    if (!f)
        return NULL;
    f->refs = 1;
    f->reliable = reliable;
    f->len = hl + n;
    memcpy(f->data, h, hl);
    if (n)
        memcpy(f->data + hl, payload, n);
    return f;
}

void tni_frame_unref(tni_frame *f)
{
    if (f && --f->refs == 0)
        free(f);
}

static void q_remove(tni_client *c, int i)
{
    c->qbytes -= c->q[i].f->len;
    tni_frame_unref(c->q[i].f);
    memmove(c->q + i, c->q + i + 1, (size_t)(c->qcount - i - 1) * sizeof *c->q);
    c->qcount--;
}

/* the oldest state frame (of sub if non-zero) that is not being written, or -1 */
static int q_oldest_state(const tni_client *c, unsigned sub)
{
    int i;
    for (i = c->head_off ? 1 : 0; i < c->qcount; i++)
        if (!c->q[i].f->reliable && (!sub || c->q[i].sub == sub))
            return i;
    return -1;
}

static void q_push(tni_client *c, tni_frame *f, unsigned sub)
{
    f->refs++;
    c->q[c->qcount].f = f;
    c->q[c->qcount].sub = sub;
    c->qcount++;
    c->qbytes += f->len;
}

/* room for the frames the server itself must still send (pong, close) past the bound */
#define Q_SPARE 4

void tni_enqueue(tn_bridge *b, tni_client *c, tni_frame *f, const tni_sub *sub)
{
    int maxf = b->cfg.max_queue_frames, i;
    if (c->state != TNI_C_OPEN && !(c->state == TNI_C_HANDSHAKE && f->reliable))
        return;
    b->stats.frames_out++;
    if (sub && sub->queue_length > 0) {
        int n = 0;
        for (i = 0; i < c->qcount; i++)
            n += c->q[i].sub == sub->serial;
        while (n >= sub->queue_length && (i = q_oldest_state(c, sub->serial)) >= 0) {
            q_remove(c, i);
            b->stats.dropped++;
            n--;
        }
    }
    while (c->qcount + 1 > maxf || c->qbytes + f->len > b->cfg.max_queue_bytes) {
        i = q_oldest_state(c, 0);
        if (i < 0)
            break;
        q_remove(c, i);
        b->stats.dropped++;
    }
    if (c->qcount + 1 > maxf || c->qbytes + f->len > b->cfg.max_queue_bytes) {
        if (!f->reliable) {
            b->stats.dropped++;
            return;
        }
        tni_close(b, c, 1008, "client too slow: output queue full");
        return;
    }
    q_push(c, f, sub ? sub->serial : 0);
}

void tni_send_text(tn_bridge *b, tni_client *c, const unsigned char *json, size_t n)
{
    tni_frame *f = tni_frame_new(1, json, n, 1);
    if (!f)
        return;
    tni_enqueue(b, c, f, NULL);
    tni_frame_unref(f);
}

void tni_close(tn_bridge *b, tni_client *c, int code, const char *why)
{
    unsigned char p[125];
    size_t n = 0;
    tni_frame *f;
    if (c->state != TNI_C_OPEN)
        return;
    if (why && code != 1000)
        tni_log(b, "client fd %d: closing with %d: %s", c->fd, code, why);
    if (code) {
        p[0] = (unsigned char)(code >> 8);
        p[1] = (unsigned char)code;
        n = 2;
        if (why) {
            size_t w = strlen(why);
            if (w > 120)
                w = 120; /* our reasons are ASCII, so a cut cannot split a character */
            memcpy(p + 2, why, w);
            n += w;
        }
    }
    /* past the bounds on purpose: pending state frames go, the close frame must be sent */
    while (q_oldest_state(c, 0) >= 0)
        q_remove(c, q_oldest_state(c, 0));
    f = tni_frame_new(8, p, n, 1);
    if (f) {
        if (c->qcount < b->cfg.max_queue_frames + Q_SPARE)
            q_push(c, f, 0);
        tni_frame_unref(f);
    }
    c->state = TNI_C_CLOSING;
    c->t_closing = tni_now();
}

static void client_free(tn_bridge *b, tni_client *c)
{
    int i;
    if (c->state == TNI_C_FREE)
        return;
    if (c->opened)
        b->stats.clients--;
    close(c->fd);
    for (i = 0; i < c->qcount; i++)
        tni_frame_unref(c->q[i].f);
    free(c->q);
    free(c->subs);
    tn_bytes_free(&c->in);
    tn_bytes_free(&c->frag);
    tni_ws_rx_free(&c->rx);
    memset(c, 0, sizeof *c);
    c->fd = -1;
    while (b->nused > 0 && b->clients[b->nused - 1].state == TNI_C_FREE)
        b->nused--;
}

/* ---- creation ---- */

/* addr:port as a socket address (numeric only: a name would need a resolver); the family, or
 * -1 when addr is neither an IPv4 nor an IPv6 address */
static int bind_address(const char *addr, int port, struct sockaddr_storage *a, socklen_t *len)
{
    struct sockaddr_in *v4 = (struct sockaddr_in *)a;
    struct sockaddr_in6 *v6 = (struct sockaddr_in6 *)a;
    memset(a, 0, sizeof *a);
    if (inet_pton(AF_INET, addr, &v4->sin_addr) == 1) {
        v4->sin_family = AF_INET;
        v4->sin_port = htons((unsigned short)port);
        *len = sizeof *v4;
        return AF_INET;
    }
    if (inet_pton(AF_INET6, addr, &v6->sin6_addr) == 1) {
        v6->sin6_family = AF_INET6;
        v6->sin6_port = htons((unsigned short)port);
        *len = sizeof *v6;
        return AF_INET6;
    }
    return -1;
}

tn_bridge *tn_bridge_new(const tn_bridge_config *cfg, tn_error *err)
{
    tn_bridge *b;
    struct sockaddr_storage a;
    socklen_t alen;
    int one = 1, i, family;
    tn_bridge_config d = tn_bridge_config_default();

    b = calloc(1, sizeof *b);
    if (!b) {
        tn_error_set(err, TN_ERR_NOMEM, "", 0, 0, "bridge: out of memory");
        return NULL;
    }
    b->cfg = cfg ? *cfg : d;
    if (!b->cfg.bind) b->cfg.bind = d.bind;
    if (b->cfg.max_clients <= 0) b->cfg.max_clients = d.max_clients;
    if (!b->cfg.max_message) b->cfg.max_message = d.max_message;
    if (!b->cfg.max_queue_bytes) b->cfg.max_queue_bytes = d.max_queue_bytes;
    if (b->cfg.max_queue_frames <= 0) b->cfg.max_queue_frames = d.max_queue_frames;
    if (b->cfg.handshake_timeout_ms <= 0) b->cfg.handshake_timeout_ms = d.handshake_timeout_ms;
    if (b->cfg.ping_interval_ms <= 0) b->cfg.ping_interval_ms = d.ping_interval_ms;
    if (!b->cfg.node_name) b->cfg.node_name = d.node_name;
    if (b->cfg.port < 0 || b->cfg.port > 65535 || b->cfg.max_clients > 1024) {
        tn_error_set(err, TN_ERR_ARG, "", 0, 0, "bridge: port or client count out of range");
        free(b);
        return NULL;
    }
    for (i = 0; i < b->cfg.nallow_origins; i++) {
        const char *o = b->cfg.allow_origins ? b->cfg.allow_origins[i] : NULL;
        if (!o || !tni_origin_allowed(o, strlen(o), &o, 1)) { /* an origin matches itself */
            tn_error_set(err, TN_ERR_ARG, "", 0, 0,
                         "bridge: allowed origin '%.200s' is not scheme://host[:port]", o ? o : "(null)");
            free(b);
            return NULL;
        }
    }
    b->nslot = b->cfg.max_clients + TNI_PENDING;
    b->clients = calloc((size_t)b->nslot, sizeof *b->clients);
    b->pollfds = calloc((size_t)b->nslot + 1, sizeof(struct pollfd));
    b->topics = malloc(TNI_MAX_TOPICS * sizeof *b->topics);
    b->services = malloc(TNI_MAX_SERVICES * sizeof *b->services);
    if (!b->clients || !b->pollfds || !b->topics || !b->services) {
        tn_error_set(err, TN_ERR_NOMEM, "", 0, 0, "bridge: out of memory");
        tn_bridge_free(b);
        return NULL;
    }
    for (i = 0; i < b->nslot; i++)
        b->clients[i].fd = -1;
    tn_jw_init(&b->reply);
    tn_jw_init(&b->values);

    if ((family = bind_address(b->cfg.bind, b->cfg.port, &a, &alen)) < 0) {
        tn_error_set(err, TN_ERR_ARG, "", 0, 0,
                     "bridge: '%s' is not a numeric IPv4 or IPv6 address", b->cfg.bind);
        b->lfd = -1;
        tn_bridge_free(b);
        return NULL;
    }
    b->lfd = socket(family, SOCK_STREAM, 0);
    if (b->lfd < 0 || setsockopt(b->lfd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) ||
        (family == AF_INET6 &&
         setsockopt(b->lfd, IPPROTO_IPV6, IPV6_V6ONLY, &one, sizeof one)) ||
        bind(b->lfd, (struct sockaddr *)&a, alen) || listen(b->lfd, 16) ||
        fcntl(b->lfd, F_SETFL, O_NONBLOCK) ||
        getsockname(b->lfd, (struct sockaddr *)&a, &alen)) {
        tn_error_set(err, TN_ERR_IO, "", 0, 0, "bridge: cannot listen on %s port %d: %s",
                     b->cfg.bind, b->cfg.port, strerror(errno));
        tn_bridge_free(b);
        return NULL;
    }
    b->port = ntohs(family == AF_INET6 ? ((struct sockaddr_in6 *)&a)->sin6_port
                                       : ((struct sockaddr_in *)&a)->sin_port);
    tni_rosapi_register(b);
    return b;
}

void tn_bridge_free(tn_bridge *b)
{
    int i;
    if (!b)
        return;
    for (i = 0; b->clients && i < b->nused; i++) {
        tni_client *c = &b->clients[i];
        if (c->state == TNI_C_OPEN) {
            tni_close(b, c, 1001, "server shutting down");
            /* one best-effort write of what is queued; the peer may be gone */
            while (c->qcount) {
                ssize_t w = send(c->fd, c->q[0].f->data + c->head_off,
                                 c->q[0].f->len - c->head_off, MSG_NOSIGNAL | MSG_DONTWAIT);
                if (w <= 0)
                    break;
                c->head_off += (size_t)w;
                if (c->head_off < c->q[0].f->len)
                    break;
                c->head_off = 0;
                q_remove(c, 0);
            }
        }
        client_free(b, c);
    }
    for (i = 0; i < b->ntopic; i++) {
        tn_bytes_free(&b->topics[i].latched_json);
        tn_bytes_free(&b->topics[i].latched_cbor);
        tn_bytes_free(&b->topics[i].latched_raw);
    }
    for (i = 0; i < b->nparam; i++)
        free(b->params[i].json);
    if (b->lfd >= 0)
        close(b->lfd);
    tn_jw_free(&b->reply);
    tn_jw_free(&b->values);
    tn_bytes_free(&b->raw_types);
    free(b->clients);
    free(b->pollfds);
    free(b->topics);
    free(b->services);
    free(b);
}

int tn_bridge_port(const tn_bridge *b) { return b->port; }

void tn_bridge_stats_get(const tn_bridge *b, tn_bridge_stats *out) { *out = b->stats; }

void tn_bridge_set_time(tn_bridge *b, double t) { b->sim_time = t; }

/* ---- I/O ---- */

/* clients holding an open-client slot: open, or closing after they were open */
static int open_clients(const tn_bridge *b)
{
    int i, n = 0;
    for (i = 0; i < b->nused; i++)
        n += b->clients[i].opened;
    return n;
}

/* 1 if pending client a leaves before b: refused ones (their answer is queued) first, then the
 * older */
static int leaves_first(const tni_client *a, const tni_client *b)
{
    int ra = a->state == TNI_C_CLOSING, rb = b->state == TNI_C_CLOSING;
    return ra != rb ? ra : a->t_open < b->t_open;
}

/* Keeps the handshake pool under TNI_PENDING before a new connection joins it. */
static void make_pending_room(tn_bridge *b)
{
    int i, n = 0, first = -1;
    for (i = 0; i < b->nused; i++) {
        const tni_client *c = &b->clients[i];
        if (c->state == TNI_C_FREE || c->opened)
            continue;
        n++;
        if (first < 0 || leaves_first(c, &b->clients[first]))
            first = i;
    }
    if (n < TNI_PENDING)
        return;
    if (b->clients[first].state == TNI_C_HANDSHAKE) {
        b->stats.rejected++;
        tni_log(b, "handshake dropped: %d pending, it was the oldest", n);
    }
    client_free(b, &b->clients[first]);
}

static void readable(tn_bridge *b, tni_client *c);

/* a connected socket in a free slot, in the handshake state; NULL (fd closed) when none */
static tni_client *client_start(tn_bridge *b, int fd)
{
    int i, one = 1;
    tni_client *c = NULL;
    for (i = 0; i < b->nslot && !c; i++)
        if (b->clients[i].state == TNI_C_FREE)
            c = &b->clients[i];
    if (!c) {
        /* every slot busy: refuse at once, best effort */
        char resp[256];
        size_t n = tni_http_refusal(503, resp, sizeof resp);
        if (send(fd, resp, n, MSG_NOSIGNAL | MSG_DONTWAIT) < 0) {
            /* nothing to do: the peer gets a reset */
        }
        close(fd);
        b->stats.rejected++;
        tni_log(b, "connection refused: no free slot");
        return NULL;
    }
    fcntl(fd, F_SETFL, O_NONBLOCK);
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one); /* fails harmlessly off TCP */
    memset(c, 0, sizeof *c);
    c->fd = fd;
    c->state = TNI_C_HANDSHAKE;
    c->level = TNI_LEVEL_ERROR; /* rosbridge's default: errors are reported unasked */
    c->t_open = c->t_alive = tni_now();
    c->rx.max_message = b->cfg.max_message;
    c->q = calloc((size_t)b->cfg.max_queue_frames + Q_SPARE, sizeof *c->q);
    if (!c->q) {
        close(fd);
        memset(c, 0, sizeof *c);
        c->fd = -1;
        return NULL;
    }
    if (c - b->clients >= b->nused)
        b->nused = (int)(c - b->clients) + 1;
    return c;
}

static void accept_all(tn_bridge *b)
{
    int k;
    for (k = 0; k < 64; k++) {
        int fd = accept(b->lfd, NULL, NULL);
        tni_client *c;
        if (fd < 0)
            return;
        make_pending_room(b);
        /* a real client's request is usually here already: answer it before later accepts
         * in this round can push it out of the handshake pool */
        if ((c = client_start(b, fd)))
            readable(b, c);
    }
}

tni_client *tni_adopt(tn_bridge *b, int fd, int open)
{
    tni_client *c;
    make_pending_room(b);
    if (!(c = client_start(b, fd)) || !open)
        return c;
    b->stats.accepted++;
    b->stats.clients++;
    c->state = TNI_C_OPEN;
    c->opened = 1;
    return c;
}

/* the handshake once the head is complete: 101, or a refusal and a close after it is sent */
static void handshake(tn_bridge *b, tni_client *c)
{
    char resp[1024], why[256];
    /* only what came since the last call is searched, from 3 bytes before it (an end may
     * straddle the two) */
    size_t from = c->head_seen > 3 ? c->head_seen - 3 : 0;
    size_t head = tni_http_head_length((const char *)c->in.data + from, c->in.len - from);
    int status;
    tni_frame *f;
    head = head ? from + head : 0;
    c->head_seen = c->in.len;
    if (!head) {
        if (c->in.len >= TNI_HTTP_MAX_HEADER) {
            tni_http_refusal(400, resp, sizeof resp);
            snprintf(why, sizeof why, "request head over %d bytes", TNI_HTTP_MAX_HEADER);
            status = 400;
        } else {
            return;
        }
    } else {
        status = tni_http_handshake((const char *)c->in.data, head, b->cfg.allow_origins,
                                    b->cfg.nallow_origins, resp, sizeof resp, why, sizeof why);
        if (status == 101 && open_clients(b) >= b->cfg.max_clients) {
            tni_http_refusal(503, resp, sizeof resp);
            snprintf(why, sizeof why, "too many clients (%d)", b->cfg.max_clients);
            status = 503;
        }
    }
    f = tni_frame_new(-1, resp, strlen(resp), 1);
    if (f) {
        q_push(c, f, 0);
        tni_frame_unref(f);
    }
    if (status != 101) {
        b->stats.rejected++;
        tni_log(b, "handshake refused with %d: %s", status, why);
        c->state = TNI_C_CLOSING;
        c->t_closing = tni_now();
        c->in.len = 0;
        return;
    }
    b->stats.accepted++;
    b->stats.clients++;
    c->state = TNI_C_OPEN;
    c->opened = 1;
    memmove(c->in.data, c->in.data + head, c->in.len - head);
    c->in.len -= head;
}

static void frames(tn_bridge *b, tni_client *c)
{
    size_t off = 0;
    while (c->state == TNI_C_OPEN && off < c->in.len) {
        tni_ws_event ev;
        size_t used;
        int kind = tni_ws_parse(&c->rx, c->in.data + off, c->in.len - off, &used, &ev);
        tni_frame *f;
        if (kind == TNI_WS_MORE && used == 0)
            break;
        off += used;
        switch (kind) {
        case TNI_WS_TEXT:
            b->stats.frames_in++;
            tni_rb_message(b, c, (const char *)ev.data, ev.len);
            break;
        case TNI_WS_BINARY:
            b->stats.frames_in++;
            b->stats.bad_messages++;
            tni_rb_status(b, c, TNI_LEVEL_WARNING, "binary messages are not supported; ignored",
                          NULL);
            break;
        case TNI_WS_PING:
            f = tni_frame_new(10, ev.data, ev.len, 1);
            if (f) {
                if (c->qcount < b->cfg.max_queue_frames + Q_SPARE)
                    q_push(c, f, 0);
                tni_frame_unref(f);
            }
            break;
        case TNI_WS_PONG:
            c->t_ping = 0;
            break;
        case TNI_WS_CLOSE:
            tni_close(b, c, ev.code, NULL);
            break;
        case TNI_WS_FAIL:
            tni_close(b, c, ev.code, ev.why);
            break;
        default:
            break;
        }
    }
    if (c->state != TNI_C_OPEN) {
        c->in.len = 0;
        return;
    }
    memmove(c->in.data, c->in.data + off, c->in.len - off);
    c->in.len -= off;
}

static void readable(tn_bridge *b, tni_client *c)
{
    int rounds;
    /* a bounded number of reads per poll so that one client cannot starve the others */
    for (rounds = 0; rounds < 16; rounds++) {
        size_t bound = c->state == TNI_C_HANDSHAKE ? TNI_HTTP_MAX_HEADER
                                                   : b->cfg.max_message + 14 + READ_CHUNK;
        size_t room = bound > c->in.len ? bound - c->in.len : 0;
        ssize_t r;
        if (c->state != TNI_C_HANDSHAKE && c->state != TNI_C_OPEN)
            return;
        if (room > READ_CHUNK)
            room = READ_CHUNK;
        if (room == 0 || tni_bytes_reserve(&c->in, room)) {
            tni_close(b, c, 1011, "input buffer");
            return;
        }
        r = recv(c->fd, c->in.data + c->in.len, room, MSG_DONTWAIT);
        if (r == 0 || (r < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
            /* the peer vanished without a close frame (1006): normal for roslibpy */
            client_free(b, c);
            return;
        }
        if (r < 0)
            return;
        c->in.len += (size_t)r;
        c->t_alive = tni_now();
        c->t_ping = 0;
        if (c->state == TNI_C_HANDSHAKE)
            handshake(b, c);
        if (c->state == TNI_C_OPEN)
            frames(b, c);
        if ((size_t)r < room)
            return;
    }
}

/* writes what the socket takes; closes a client whose closing frames have all gone */
static void flush(tn_bridge *b, tni_client *c)
{
    while (c->qcount) {
        tni_frame *f = c->q[0].f;
        ssize_t w = send(c->fd, f->data + c->head_off, f->len - c->head_off,
                         MSG_NOSIGNAL | MSG_DONTWAIT);
        if (w < 0) {
            if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)
                return;
            client_free(b, c);
            return;
        }
        c->head_off += (size_t)w;
        if (c->head_off < f->len)
            return;
        c->head_off = 0;
        q_remove(c, 0);
    }
    if (c->state == TNI_C_CLOSING)
        client_free(b, c);
}

static void timers(tn_bridge *b, tni_client *c, double now)
{
    double ping = b->cfg.ping_interval_ms * 1e-3;
    if (c->state == TNI_C_HANDSHAKE && now - c->t_open > b->cfg.handshake_timeout_ms * 1e-3) {
        tni_log(b, "handshake timed out");
        b->stats.rejected++;
        client_free(b, c);
    } else if (c->state == TNI_C_CLOSING && now - c->t_closing > 2.0) {
        client_free(b, c);
    } else if (c->state == TNI_C_OPEN) {
        if (c->t_ping && now - c->t_ping > ping) {
            tni_log(b, "client fd %d: no pong for %.0f s, dropped", c->fd, ping);
            client_free(b, c);
        } else if (!c->t_ping && now - c->t_alive > ping) {
            tni_frame *f = tni_frame_new(9, "tn", 2, 1);
            if (f) {
                tni_enqueue(b, c, f, NULL);
                tni_frame_unref(f);
            }
            c->t_ping = now;
        }
    }
}

int tn_bridge_poll(tn_bridge *b, int timeout_ms)
{
    struct pollfd *p = b->pollfds;
    int i, n, rc;
    double now;
    for (i = 0; i < b->nused; i++)
        if (b->clients[i].state != TNI_C_FREE && b->clients[i].qcount)
            flush(b, &b->clients[i]);
    p[0].fd = b->lfd;
    p[0].events = POLLIN;
    p[0].revents = 0;
    for (i = 0, n = 1; i < b->nused; i++) {
        tni_client *c = &b->clients[i];
        p[n].fd = c->state == TNI_C_FREE ? -1 : c->fd;
        p[n].events = (short)(POLLIN | (c->qcount ? POLLOUT : 0));
        p[n].revents = 0;
        n++;
    }
    rc = poll(p, (nfds_t)n, timeout_ms < 0 ? 0 : timeout_ms);
    if (rc < 0)
        return errno == EINTR ? 0 : -1;
    for (i = 0; i < b->nused; i++) {
        tni_client *c = &b->clients[i];
        short re = p[i + 1].revents;
        if (c->state == TNI_C_FREE || p[i + 1].fd != c->fd)
            continue;
        if (re & (POLLIN | POLLHUP | POLLERR))
            readable(b, c);
        if (c->state != TNI_C_FREE && c->qcount)
            flush(b, c);
    }
    /* new connections last: a client that left in this round has freed its slot by now */
    if (p[0].revents & POLLIN)
        accept_all(b);
    now = tni_now();
    for (i = 0; i < b->nused; i++)
        if (b->clients[i].state != TNI_C_FREE)
            timers(b, &b->clients[i], now);
    return 0;
}

/* ---- topics, services, parameters ---- */

int tni_topic_find(const tn_bridge *b, const char *name)
{
    int i;
    for (i = 0; i < b->ntopic; i++)
        if (!strcmp(b->topics[i].name, name))
            return i;
    return -1;
}

int tni_service_find(const tn_bridge *b, const char *name)
{
    int i;
    for (i = 0; i < b->nservice; i++)
        if (!strcmp(b->services[i].name, name))
            return i;
    return -1;
}

int tn_bridge_add_topic(tn_bridge *b, const char *name, const char *type,
                        const char *typedef_text, unsigned flags, tn_error *err)
{
    char norm[TNI_NAME_MAX];
    tni_topic *t;
    int i;
    if (!name || !type || tni_name_normalize(name, norm, sizeof norm) ||
        strlen(type) >= TNI_NAME_MAX)
        return tn_error_set(err, TN_ERR_ARG, "", 0, 0, "bridge: bad topic name or type"), -1;
    i = tni_topic_find(b, norm);
    if (i < 0) {
        if (b->ntopic >= TNI_MAX_TOPICS)
            return tn_error_set(err, TN_ERR_ARG, "", 0, 0, "bridge: too many topics"), -1;
        i = b->ntopic++;
        memset(&b->topics[i], 0, sizeof b->topics[i]);
    }
    t = &b->topics[i];
    snprintf(t->name, sizeof t->name, "%s", norm);
    snprintf(t->type, sizeof t->type, "%s", type);
    t->typedef_text = typedef_text ? typedef_text : tn_bridge_typedef(type);
    t->flags = flags;
    t->relay = 0;
    b->raw_types.len = 0; /* the cached topics_and_raw_types reply is stale */
    return 0;
}

int tn_bridge_add_service(tn_bridge *b, const char *name, const char *type, tn_error *err)
{
    char norm[TNI_NAME_MAX];
    int i;
    if (!name || !type || tni_name_normalize(name, norm, sizeof norm) ||
        strlen(type) >= TNI_NAME_MAX)
        return tn_error_set(err, TN_ERR_ARG, "", 0, 0, "bridge: bad service name or type"), -1;
    i = tni_service_find(b, norm);
    if (i < 0) {
        if (b->nservice >= TNI_MAX_SERVICES)
            return tn_error_set(err, TN_ERR_ARG, "", 0, 0, "bridge: too many services"), -1;
        i = b->nservice++;
    }
    snprintf(b->services[i].name, sizeof b->services[i].name, "%s", norm);
    snprintf(b->services[i].type, sizeof b->services[i].type, "%s", type);
    return 0;
}

int tn_bridge_set_param(tn_bridge *b, const char *name, const char *json)
{
    char norm[TNI_NAME_MAX];
    char *copy;
    int i;
    tn_json_doc doc;
    if (!json || tni_name_normalize(name, norm, sizeof norm) ||
        tn_json_parse(&doc, json, strlen(json), TN_JSON_MAX_DEPTH, NULL) != TN_OK)
        return -1;
    tn_json_doc_free(&doc);
    copy = malloc(strlen(json) + 1);
    if (!copy)
        return -1;
    strcpy(copy, json);
    for (i = 0; i < b->nparam && strcmp(b->params[i].name, norm); i++)
        ;
    if (i == b->nparam) {
        if (b->nparam >= TNI_MAX_PARAMS) {
            free(copy);
            return -1;
        }
        b->nparam++;
        snprintf(b->params[i].name, sizeof b->params[i].name, "%s", norm);
    } else {
        free(b->params[i].json);
    }
    b->params[i].json = copy;
    return 0;
}

/* ---- publishing ---- */

tni_frame *tni_publish_frame(const char *spelling, int comp, const tn_bytes *json,
                             const tn_bytes *cbor, const tn_bytes *raw, double stamp,
                             int reliable)
{
    tn_bytes e = {0};
    tni_frame *f;
    if (comp == TNI_COMP_NONE) {
        tn_jw w;
        tn_jw_init(&w);
        tni_bytes_puts(&w.out, "{\"op\":\"publish\",\"topic\":");
        tn_jw_string(&w, spelling);
        tni_bytes_puts(&w.out, ",\"msg\":");
        tn_bytes_put(&w.out, json->data, json->len);
        tni_bytes_byte(&w.out, '}');
        e = w.out;
    } else {
        tni_cbor_map(&e, 3);
        tni_cbor_text(&e, "op", 2);
        tni_cbor_text(&e, "publish", 7);
        tni_cbor_text(&e, "topic", 5);
        tni_cbor_text(&e, spelling, strlen(spelling));
        tni_cbor_text(&e, "msg", 3);
        if (comp == TNI_COMP_CBOR) {
            tn_bytes_put(&e, cbor->data, cbor->len);
        } else {
            tn_msg m; /* only for its time conversion */
            tn_msg_init(&m);
            tn_msg_time(&m, NULL, stamp);
            tni_cbor_map(&e, 3);
            /* the time struct's CBOR is a 2-entry map; take its entries after the head */
            tn_bytes_put(&e, m.cbor.data + 1, m.cbor.len - 1);
            tni_cbor_text(&e, "bytes", 5);
            tni_cbor_bytes(&e, raw->data, raw->len);
            tn_msg_free(&m);
        }
    }
    f = e.failed ? NULL : tni_frame_new(comp == TNI_COMP_NONE ? 1 : 2, e.data, e.len, reliable);
    tn_bytes_free(&e);
    return f;
}

int tn_bridge_subscribers(const tn_bridge *b, const char *topic)
{
    char norm[TNI_NAME_MAX];
    int i, j, t, n = 0;
    if (tni_name_normalize(topic, norm, sizeof norm) || (t = tni_topic_find(b, norm)) < 0)
        return 0;
    for (i = 0; i < b->nused; i++)
        if (b->clients[i].state == TNI_C_OPEN)
            for (j = 0; j < b->clients[i].nsub; j++)
                n += b->clients[i].subs[j].topic == t;
    return n;
}

#define CACHE 8

int tn_bridge_publish(tn_bridge *b, const char *topic, const tn_msg *m, double stamp)
{
    char norm[TNI_NAME_MAX];
    struct { int comp; const char *spelling; tni_frame *f; } cache[CACHE];
    int ncache = 0, i, j, k, t, reached = 0;
    tni_topic *tp;
    double now = tni_now();
    if (!m || m->failed || m->depth || m->json.failed || m->cbor.failed || m->raw.failed ||
        tni_name_normalize(topic, norm, sizeof norm) || (t = tni_topic_find(b, norm)) < 0 ||
        !(b->topics[t].flags & TN_BRIDGE_OUT))
        return -1;
    tp = &b->topics[t];
    if (tp->flags & TN_BRIDGE_LATCHED) {
        tp->latched_json.len = tp->latched_cbor.len = tp->latched_raw.len = 0;
        tn_bytes_put(&tp->latched_json, m->json.out.data, m->json.out.len);
        tn_bytes_put(&tp->latched_cbor, m->cbor.data, m->cbor.len);
        tn_bytes_put(&tp->latched_raw, m->raw.data, m->raw.len);
        tp->latched_stamp = stamp;
        tp->has_latched = !(tp->latched_json.failed || tp->latched_cbor.failed ||
                            tp->latched_raw.failed);
    }
    for (i = 0; i < b->nused; i++) {
        tni_client *c = &b->clients[i];
        if (c->state != TNI_C_OPEN)
            continue;
        for (j = 0; j < c->nsub && c->state == TNI_C_OPEN; j++) {
            tni_sub *s = &c->subs[j];
            tni_frame *f = NULL;
            if (s->topic != t || (s->throttle > 0 && now - s->last_sent < s->throttle))
                continue;
            /* one encoding per (compression, spelling), shared by every queue */
            for (k = 0; k < ncache; k++)
                if (cache[k].comp == s->compression && !strcmp(cache[k].spelling, s->spelling))
                    f = cache[k].f;
            if (!f) {
                f = tni_publish_frame(s->spelling, s->compression, &m->json.out, &m->cbor,
                                      &m->raw, stamp, (tp->flags & TN_BRIDGE_LATCHED) != 0);
                if (!f)
                    continue;
                if (ncache < CACHE) {
                    cache[ncache].comp = s->compression;
                    cache[ncache].spelling = s->spelling;
                    cache[ncache].f = f;
                    ncache++;
                } else {
                    tni_enqueue(b, c, f, s);
                    tni_frame_unref(f);
                    s->last_sent = now;
                    reached++;
                    continue;
                }
            }
            tni_enqueue(b, c, f, s);
            s->last_sent = now;
            reached++;
        }
    }
    for (k = 0; k < ncache; k++)
        tni_frame_unref(cache[k].f);
    return reached;
}

void tn_bridge_status(tn_bridge *b, const char *level, const char *msg)
{
    int lv = !strcmp(level, "error") ? TNI_LEVEL_ERROR
             : !strcmp(level, "warning") ? TNI_LEVEL_WARNING : TNI_LEVEL_INFO;
    int i;
    for (i = 0; i < b->nused; i++)
        if (b->clients[i].state == TNI_C_OPEN)
            tni_rb_status(b, &b->clients[i], lv, msg, NULL);
}
