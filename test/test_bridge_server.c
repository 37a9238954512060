/* The server end to end over loopback inside one process: handshake, subscribe and publish in
 * JSON, CBOR and cbor-raw, service calls (echoed spelling and id type, values always present),
 * state queued before a reply, latched topics, bad messages that leave the connection open, and
 * a slow client that loses state frames but not replies. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include "tentou/bridge.h"

typedef struct fixture {
    tn_bridge *b;
    int published;   /* commands accepted by on_publish */
    double last_cmd; /* position[0] of the last command */
} fixture;

static int on_publish(void *user, const char *topic, const tn_json *msg, char *error, size_t n)
{
    fixture *fx = user;
    double x;
    if (strcmp(topic, "/joint_command") ||
        !tn_json_number(tn_json_at(tn_json_get(msg, "position"), 0), &x)) {
        snprintf(error, n, "bad command");
        return 1;
    }
    fx->published++;
    fx->last_cmd = x;
    return 0;
}

/* /sim/step publishes a clock first, so its frame must arrive before the reply */
static int on_service(void *user, const char *service, const tn_json *args, tn_jw *values,
                      char *error, size_t n)
{
    fixture *fx = user;
    double steps = 0;
    tn_msg m;
    if (strcmp(service, "/sim/step")) {
        snprintf(error, n, "no such thing");
        return 0;
    }
    tn_json_number(tn_json_get(args, "steps"), &steps);
    tn_msg_init(&m);
    tn_msg_struct_begin(&m, NULL);
    tn_msg_time(&m, "clock", steps * 0.001);
    tn_msg_struct_end(&m);
    tn_bridge_publish(fx->b, "/clock", &m, steps * 0.001);
    tn_msg_free(&m);
    tn_jw_object_begin(values);
    tn_jw_key(values, "step");
    tn_jw_int(values, (long long)steps);
    tn_jw_object_end(values);
    return 1;
}

static int dial(int port)
{
    struct sockaddr_in a;
    int fd = socket(AF_INET, SOCK_STREAM, 0), one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one); /* no Nagle delay in pumps */
    memset(&a, 0, sizeof a);
    a.sin_family = AF_INET;
    a.sin_port = htons((unsigned short)port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    assert_int_equal(connect(fd, (struct sockaddr *)&a, sizeof a), 0);
    return fd;
}

/* reads whatever arrives within ~max_ms while polling the server */
static size_t pump(fixture *fx, int fd, unsigned char *buf, size_t cap, size_t want, int max_ms)
{
    size_t got = 0;
    int t;
    for (t = 0; t < max_ms && got < want; t++) {
        struct pollfd p;
        tn_bridge_poll(fx->b, 1);
        p.fd = fd;
        p.events = POLLIN;
        if (poll(&p, 1, 0) == 1) {
            ssize_t r = recv(fd, buf + got, cap - got, 0);
            if (r <= 0)
                break;
            got += (size_t)r;
        }
    }
    return got;
}

static void send_frame(int fd, int opcode, const char *payload, size_t n)
{
    unsigned char h[14];
    unsigned char *f = malloc(n + 14);
    size_t hl = 0, i;
    h[hl++] = (unsigned char)(0x80 | opcode);
    if (n < 126) {
        h[hl++] = (unsigned char)(0x80 | n);
    } else {
        h[hl++] = 0x80 | 126;
        h[hl++] = (unsigned char)(n >> 8);
        h[hl++] = (unsigned char)n;
    }
    memcpy(h + hl, "\x11\x22\x33\x44", 4);
    hl += 4;
    memcpy(f, h, hl);
    for (i = 0; i < n; i++)
        f[hl + i] = (unsigned char)payload[i] ^ h[hl - 4 + (i & 3)];
    assert_int_equal(send(fd, f, hl + n, 0), (ssize_t)(hl + n));
    free(f);
}

static void send_text(int fd, const char *s) { send_frame(fd, 1, s, strlen(s)); }

/* splits server frames (unmasked) out of buf: returns the count, fills opcode/offset/len */
static int split(const unsigned char *buf, size_t n, int *op, size_t *off, size_t *len, int max)
{
    size_t i = 0;
    int k = 0;
    while (i + 2 <= n && k < max) {
        size_t l = buf[i + 1] & 0x7F, h = 2;
        if (l == 126) {
            l = (size_t)buf[i + 2] << 8 | buf[i + 3];
            h = 4;
        } else if (l == 127) {
            size_t j;
            for (l = 0, j = 0; j < 8; j++)
                l = l << 8 | buf[i + 2 + j];
            h = 10;
        }
        if (i + h + l > n)
            break;
        op[k] = buf[i] & 0x0F;
        off[k] = i + h;
        len[k] = l;
        k++;
        i += h + l;
    }
    return k;
}

static int open_client(fixture *fx)
{
    unsigned char buf[2048];
    int fd = dial(tn_bridge_port(fx->b));
    const char *req = "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\n"
                      "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                      "Sec-WebSocket-Version: 13\r\n\r\n";
    size_t n;
    assert_int_equal(send(fd, req, strlen(req), 0), (ssize_t)strlen(req));
    n = pump(fx, fd, buf, sizeof buf - 1, 129, 500);
    buf[n] = 0;
    assert_non_null(strstr((char *)buf, "101 Switching Protocols"));
    assert_non_null(strstr((char *)buf, "s3pPLMBiTxaQ9kYGzzhZRbK+xOo="));
    return fd;
}

static int setup(void **st)
{
    static fixture fx;
    tn_bridge_config cfg = tn_bridge_config_default();
    tn_error err;
    memset(&fx, 0, sizeof fx);
    cfg.port = 0;
    cfg.user = &fx;
    cfg.on_publish = on_publish;
    cfg.on_service = on_service;
    cfg.max_queue_frames = 16;
    fx.b = tn_bridge_new(&cfg, &err);
    assert_non_null(fx.b);
    assert_int_equal(tn_bridge_add_topic(fx.b, "/clock", "rosgraph_msgs/Clock", NULL,
                                         TN_BRIDGE_OUT, &err), 0);
    assert_int_equal(tn_bridge_add_topic(fx.b, "robot_description", "std_msgs/String", NULL,
                                         TN_BRIDGE_OUT | TN_BRIDGE_LATCHED, &err), 0);
    assert_int_equal(tn_bridge_add_topic(fx.b, "/joint_command", "humanoid_sim/JointCommand",
                                         NULL, TN_BRIDGE_IN, &err), 0);
    assert_int_equal(tn_bridge_add_service(fx.b, "/sim/step", "humanoid_sim/Step", &err), 0);
    assert_int_equal(tn_bridge_set_param(fx.b, "/robot_description", "\"<robot/>\""), 0);
    *st = &fx;
    return 0;
}

static int teardown(void **st)
{
    fixture *fx = *st;
    tn_bridge_free(fx->b);
    return 0;
}

static int contains(const unsigned char *h, size_t n, const char *needle)
{
    size_t k = strlen(needle), i;
    for (i = 0; i + k <= n; i++)
        if (!memcmp(h + i, needle, k))
            return 1;
    return 0;
}

static void test_publish_and_services(void **st)
{
    fixture *fx = *st;
    static unsigned char buf[65536];
    int op[32], k, i, fd = open_client(fx);
    size_t off[32], len[32], n;
    tn_msg m;
    char *text;

    /* subscribe without the slash: the reply topic keeps that spelling */
    send_text(fd, "{\"op\":\"subscribe\",\"id\":\"s1\",\"topic\":\"clock\",\"type\":\"rosgraph_msgs/Clock\"}");
    send_text(fd, "{\"op\":\"subscribe\",\"topic\":\"/clock\",\"compression\":\"cbor-raw\"}");
    pump(fx, fd, buf, sizeof buf, 1, 20);
    assert_int_equal(tn_bridge_subscribers(fx->b, "/clock"), 2);
    tn_msg_init(&m);
    tn_msg_struct_begin(&m, NULL);
    tn_msg_time(&m, "clock", 0.72);
    tn_msg_struct_end(&m);
    assert_int_equal(tn_bridge_publish(fx->b, "/clock", &m, 0.72), 2);
    n = pump(fx, fd, buf, sizeof buf, 64 + 62 + 4, 300);
    k = split(buf, n, op, off, len, 32);
    assert_int_equal(k, 2);
    assert_int_equal(op[0], 1);
    assert_int_equal(len[0], strlen("{\"op\":\"publish\",\"topic\":\"clock\",\"msg\":{\"clock\":{\"secs\":0,\"nsecs\":720000000}}}"));
    assert_memory_equal(buf + off[0], "{\"op\":\"publish\",\"topic\":\"clock\",\"msg\":{\"clock\":{\"secs\":0,\"nsecs\":720000000}}}", len[0]);
    /* the 62-byte cbor-raw frame recorded from Foxglove's side */
    assert_int_equal(op[1], 2);
    assert_int_equal(len[1], 62);
    assert_memory_equal(buf + off[1] + 53, "\x48\x00\x00\x00\x00\x00\x54\xea\x2a", 9);
    tn_msg_free(&m);

    /* rosapi without the slash; an integer id comes back an integer */
    send_text(fd, "{\"op\":\"call_service\",\"id\":7,\"service\":\"rosapi/topics\",\"args\":{}}");
    n = pump(fx, fd, buf, sizeof buf - 1, 50, 300);
    k = split(buf, n, op, off, len, 32);
    assert_int_equal(k, 1);
    text = (char *)buf + off[0];
    text[len[0]] = 0;
    assert_non_null(strstr(text, "\"service\":\"rosapi/topics\",\"result\":true,\"values\":{\"topics\":[\"/clock\",\"/robot_description\",\"/joint_command\"]"));
    assert_non_null(strstr(text, "\"id\":7}"));

    /* get_param: JSON inside a string */
    send_text(fd, "{\"op\":\"call_service\",\"id\":\"g\",\"service\":\"/rosapi/get_param\",\"args\":[{\"name\":\"robot_description\"}]}");
    n = pump(fx, fd, buf, sizeof buf - 1, 50, 300);
    k = split(buf, n, op, off, len, 32);
    assert_int_equal(k, 1);
    text = (char *)buf + off[0];
    text[len[0]] = 0;
    assert_non_null(strstr(text, "\"values\":{\"value\":\"\\\"<robot/>\\\"\",\"successful\":true"));

    /* an unknown service fails with values as a string */
    send_text(fd, "{\"op\":\"call_service\",\"id\":\"x\",\"service\":\"/no/such\"}");
    n = pump(fx, fd, buf, sizeof buf - 1, 50, 300);
    k = split(buf, n, op, off, len, 32);
    text = (char *)buf + off[0];
    text[len[0]] = 0;
    assert_string_equal(text, "{\"op\":\"service_response\",\"service\":\"/no/such\",\"result\":false,\"values\":\"service not found\",\"id\":\"x\"}");

    /* lockstep order: the state published by the service precedes its reply */
    send_text(fd, "{\"op\":\"unsubscribe\",\"topic\":\"/clock\"}");
    send_text(fd, "{\"op\":\"subscribe\",\"topic\":\"/clock\"}");
    send_text(fd, "{\"op\":\"call_service\",\"id\":\"st\",\"service\":\"sim/step\",\"args\":{\"steps\":10}}");
    n = pump(fx, fd, buf, sizeof buf - 1, 150, 300);
    k = split(buf, n, op, off, len, 32);
    assert_int_equal(k, 2);
    assert_memory_equal(buf + off[0], "{\"op\":\"publish\",\"topic\":\"/clock\",\"msg\":{\"clock\":{\"secs\":0,\"nsecs\":10000000}}}", len[0]);
    assert_memory_equal(buf + off[1], "{\"op\":\"service_response\",\"service\":\"sim/step\",\"result\":true,\"values\":{\"step\":10},\"id\":\"st\"}", len[1]);

    /* garbage, an unknown op, and a bad command: an error status each, unasked (as rosbridge
     * does); after set_level none, silence */
    send_text(fd, "{not json");
    send_text(fd, "{\"op\":\"frobnicate\"}");
    send_text(fd, "{\"op\":\"publish\",\"topic\":\"joint_command\",\"msg\":{\"position\":[\"a\"]}}");
    send_text(fd, "{\"op\":\"publish\",\"topic\":\"joint_command\",\"msg\":{\"position\":[0.25]}}");
    n = pump(fx, fd, buf, sizeof buf - 1, 150, 300);
    k = split(buf, n, op, off, len, 32);
    assert_int_equal(k, 3);
    for (i = 0; i < k; i++)
        assert_memory_equal(buf + off[i], "{\"op\":\"status\",\"level\":\"error\",\"msg\":", 36);
    assert_true(contains(buf + off[1], len[1], "unsupported op 'frobnicate'"));
    assert_true(contains(buf + off[2], len[2], "bad command"));
    assert_int_equal(fx->published, 1);
    assert_true(fx->last_cmd == 0.25);
    send_text(fd, "{\"op\":\"set_level\",\"level\":\"none\"}");
    send_text(fd, "{\"op\":\"frobnicate\"}");
    n = pump(fx, fd, buf, sizeof buf, 1, 50);
    assert_int_equal(n, 0);
    send_text(fd, "{\"op\":\"set_level\",\"level\":\"error\"}");
    send_text(fd, "{\"op\":\"subscribe\",\"id\":\"q\",\"topic\":\"/nope\"}");
    n = pump(fx, fd, buf, sizeof buf - 1, 40, 300);
    k = split(buf, n, op, off, len, 32);
    assert_int_equal(k, 1);
    text = (char *)buf + off[0];
    text[len[0]] = 0;
    assert_non_null(strstr(text, "{\"op\":\"status\",\"level\":\"error\",\"msg\":\"subscribe: unknown topic /nope"));
    assert_non_null(strstr(text, "\"id\":\"q\"}"));

    /* latched: published before the subscription, delivered on subscribe */
    tn_msg_init(&m);
    tn_msg_struct_begin(&m, NULL);
    tn_msg_string(&m, "data", "<robot name=\"x\"/>");
    tn_msg_struct_end(&m);
    assert_int_equal(tn_bridge_publish(fx->b, "/robot_description", &m, 0), 0);
    tn_msg_free(&m);
    send_text(fd, "{\"op\":\"subscribe\",\"topic\":\"/robot_description\"}");
    n = pump(fx, fd, buf, sizeof buf - 1, 60, 300);
    k = split(buf, n, op, off, len, 32);
    assert_int_equal(k, 1);
    assert_memory_equal(buf + off[0], "{\"op\":\"publish\",\"topic\":\"/robot_description\",\"msg\":{\"data\":\"<robot name=\\\"x\\\"/>\"}}", len[0]);
    close(fd);
    pump(fx, -1, buf, sizeof buf, 1, 5);
}

/* a client that reads nothing while 40 states are queued: 16 frames at most stay, the newest
 * states survive, and a latched (reliable) frame queued first is never dropped */
static void test_slow_client(void **st)
{
    fixture *fx = *st;
    static unsigned char buf[1 << 20];
    int op[64], k, i, fd = open_client(fx);
    size_t off[64], len[64], n;
    tn_bridge_stats s0, s1;
    tn_msg m;
    send_text(fd, "{\"op\":\"subscribe\",\"topic\":\"/clock\"}");
    send_text(fd, "{\"op\":\"subscribe\",\"topic\":\"/robot_description\"}");
    pump(fx, fd, buf, sizeof buf, (size_t)-1, 30); /* the latched value from the last test */
    tn_bridge_stats_get(fx->b, &s0);
    tn_msg_init(&m);
    tn_msg_struct_begin(&m, NULL);
    tn_msg_string(&m, "data", "<robot name=\"y\"/>");
    tn_msg_struct_end(&m);
    tn_bridge_publish(fx->b, "/robot_description", &m, 0);
    /* queue without polling, so nothing is written in between */
    for (i = 1; i <= 40; i++) {
        tn_msg_reset(&m);
        tn_msg_struct_begin(&m, NULL);
        tn_msg_time(&m, "clock", i);
        tn_msg_struct_end(&m);
        tn_bridge_publish(fx->b, "/clock", &m, i);
    }
    tn_msg_free(&m);
    tn_bridge_stats_get(fx->b, &s1);
    assert_int_equal(s1.dropped - s0.dropped, 40 + 1 - 16);
    n = pump(fx, fd, buf, sizeof buf, (size_t)-1, 200);
    k = split(buf, n, op, off, len, 64);
    assert_int_equal(k, 16);
    assert_true(contains(buf + off[0], len[0], "robot name"));
    assert_true(contains(buf + off[1], len[1], "\"secs\":26,"));
    assert_true(contains(buf + off[k - 1], len[k - 1], "\"secs\":40,"));
    close(fd);
}

/* a slowloris of 64 sockets, each sending a head that never ends and reconnecting whenever the
 * server drops it: a normal client still connects at once, and only 16 handshakes are ever
 * held. Bounded: 64 sockets, 200 rounds of at most 8 reconnections and 1 ms of polling. */
static void test_slowloris(void **st)
{
    fixture *fx = *st;
    static const char part[] = "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ";
    unsigned char buf[4096];
    int slow[64], i, round, fd, reconnects = 0;
    size_t n;
    tn_bridge_stats s0, s1;
    tn_bridge_stats_get(fx->b, &s0);
    for (i = 0; i < 64; i++) {
        slow[i] = dial(tn_bridge_port(fx->b));
        assert_int_equal(send(slow[i], part, sizeof part - 1, 0), (ssize_t)(sizeof part - 1));
        tn_bridge_poll(fx->b, 0); /* accepted at once: the listen backlog never fills */
    }
    fd = open_client(fx); /* while the 64 keep trickling below */
    for (round = 0; round < 200; round++) {
        int back = 0;
        for (i = 0; i < 64; i++) {
            struct pollfd p;
            p.fd = slow[i];
            p.events = POLLIN;
            if (back < 8 && poll(&p, 1, 0) == 1 &&
                recv(slow[i], buf, sizeof buf, MSG_DONTWAIT) <= 0) {
                /* dropped by the server: come back, as an attacker would */
                close(slow[i]);
                slow[i] = dial(tn_bridge_port(fx->b));
                send(slow[i], part, sizeof part - 1, MSG_NOSIGNAL);
                tn_bridge_poll(fx->b, 0);
                reconnects++;
                back++;
            } else {
                send(slow[i], "a", 1, MSG_NOSIGNAL | MSG_DONTWAIT);
            }
        }
        tn_bridge_poll(fx->b, 1);
    }
    assert_true(reconnects >= 48); /* the pool kept 16 of them, dropping the oldest */
    /* the open client works throughout: a service call is answered */
    send_text(fd, "{\"op\":\"call_service\",\"id\":7,\"service\":\"/rosapi/nodes\"}");
    n = pump(fx, fd, buf, sizeof buf - 1, 20, 300);
    buf[n] = 0;
    assert_true(contains(buf, n, "\"nodes\":[\"/tentou_sim\"]"));
    /* and a second normal client connects in the middle of it */
    close(open_client(fx));
    tn_bridge_stats_get(fx->b, &s1);
    assert_int_equal(s1.accepted - s0.accepted, 2);
    assert_int_equal(s1.clients, s0.clients + 1);
    for (i = 0; i < 64; i++)
        close(slow[i]);
    close(fd);
    pump(fx, -1, buf, sizeof buf, 1, 20);
}

/* the fragment op: pieces in order make the message; out of order, one is refused */
static void test_fragments(void **st)
{
    fixture *fx = *st;
    unsigned char buf[8192];
    int op[8], k, fd = open_client(fx);
    size_t off[8], len[8], n;
    send_text(fd, "{\"op\":\"fragment\",\"id\":\"f1\",\"num\":0,\"total\":3,"
                  "\"data\":\"{\\\"op\\\":\\\"call_service\\\",\"}");
    send_text(fd, "{\"op\":\"fragment\",\"id\":\"f1\",\"num\":1,\"total\":3,"
                  "\"data\":\"\\\"service\\\":\\\"/rosapi/nodes\\\",\"}");
    n = pump(fx, fd, buf, sizeof buf, 1, 30);
    assert_int_equal(n, 0); /* nothing until the last piece */
    send_text(fd, "{\"op\":\"fragment\",\"id\":\"f1\",\"num\":2,\"total\":3,"
                  "\"data\":\"\\\"id\\\":\\\"whole\\\"}\"}");
    n = pump(fx, fd, buf, sizeof buf - 1, 200, 300);
    k = split(buf, n, op, off, len, 8);
    assert_int_equal(k, 1);
    assert_memory_equal(buf + off[0], "{\"op\":\"service_response\",\"service\":\"/rosapi/nodes\","
                        "\"result\":true,\"values\":{\"nodes\":[\"/tentou_sim\"]},\"id\":\"whole\"}",
                        len[0]);
    send_text(fd, "{\"op\":\"fragment\",\"id\":\"f2\",\"num\":0,\"total\":2,\"data\":\"{\"}");
    send_text(fd, "{\"op\":\"fragment\",\"id\":\"f3\",\"num\":1,\"total\":2,\"data\":\"}\"}");
    send_text(fd, "{\"op\":\"fragment\",\"id\":\"f4\",\"num\":0,\"total\":2000,\"data\":\"{\"}");
    /* past int's range: refused by the range test before any cast (UBSan watches in SAN=1) */
    send_text(fd, "{\"op\":\"fragment\",\"id\":\"f5\",\"num\":1e300,\"total\":3e11,\"data\":\"{\"}");
    n = pump(fx, fd, buf, sizeof buf - 1, 200, 300);
    k = split(buf, n, op, off, len, 8);
    assert_int_equal(k, 3);
    assert_true(contains(buf + off[0], len[0], "fragment: out of order"));
    assert_true(contains(buf + off[1], len[1], "<= 1024"));
    assert_true(contains(buf + off[2], len[2], "<= 1024"));
    close(fd);
    pump(fx, -1, buf, sizeof buf, 1, 5);
}

/* a request head a byte at a time: the server's search for its end resumes where it stopped,
 * and finds the end whichever poll splits it */
static void test_handshake_byte_at_a_time(void **st)
{
    fixture *fx = *st;
    const char *req = "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\n"
                      "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                      "Sec-WebSocket-Version: 13\r\n\r\n";
    unsigned char buf[2048];
    int fd = dial(tn_bridge_port(fx->b));
    size_t i, n;
    for (i = 0; req[i + 1]; i++) {
        assert_int_equal(send(fd, req + i, 1, 0), 1);
        assert_int_equal(pump(fx, fd, buf, sizeof buf, 1, 2), 0); /* the head is not whole */
    }
    assert_int_equal(send(fd, req + i, 1, 0), 1);
    n = pump(fx, fd, buf, sizeof buf - 1, 129, 500);
    buf[n] = 0;
    assert_non_null(strstr((char *)buf, "101 Switching Protocols"));
    close(fd);
    pump(fx, -1, buf, sizeof buf, 1, 5);
}

/* subscriptions grow on demand up to their bound: 64 on one topic all receive, the 65th is
 * refused, and an unsubscribe without an id ends them all */
static void test_many_subscriptions(void **st)
{
    fixture *fx = *st;
    unsigned char buf[65536];
    char sub[128];
    int fd = open_client(fx), i;
    size_t n;
    tn_msg m;
    for (i = 0; i < 65; i++) {
        snprintf(sub, sizeof sub, "{\"op\":\"subscribe\",\"topic\":\"/clock\",\"id\":\"s%d\"}", i);
        send_text(fd, sub);
    }
    n = pump(fx, fd, buf, sizeof buf, 1, 300);
    assert_true(contains(buf, n, "too many subscriptions on this connection"));
    assert_int_equal(tn_bridge_subscribers(fx->b, "/clock"), 64);
    tn_msg_init(&m);
    tn_msg_struct_begin(&m, NULL);
    tn_msg_time(&m, "clock", 1.0);
    tn_msg_struct_end(&m);
    assert_int_equal(tn_bridge_publish(fx->b, "/clock", &m, 1.0), 64);
    tn_msg_free(&m);
    pump(fx, fd, buf, sizeof buf, sizeof buf, 50);
    send_text(fd, "{\"op\":\"unsubscribe\",\"topic\":\"/clock\"}");
    pump(fx, fd, buf, sizeof buf, 1, 30);
    assert_int_equal(tn_bridge_subscribers(fx->b, "/clock"), 0);
    close(fd);
    pump(fx, -1, buf, sizeof buf, 1, 5);
}

/* rosapi/message_details: the typedefs of a type and of what it contains, as rosapi gives them */
static void test_message_details(void **st)
{
    fixture *fx = *st;
    unsigned char buf[16384];
    int op[8], k, fd = open_client(fx);
    size_t off[8], len[8], n;
    send_text(fd, "{\"op\":\"call_service\",\"service\":\"/rosapi/message_details\","
                  "\"args\":{\"type\":\"rosgraph_msgs/Log\"}}");
    n = pump(fx, fd, buf, sizeof buf - 1, 900, 300);
    k = split(buf, n, op, off, len, 8);
    assert_int_equal(k, 1);
    assert_true(contains(buf + off[0], len[0],
        "{\"type\":\"rosgraph_msgs/Log\",\"fieldnames\":[\"header\",\"level\",\"name\",\"msg\","
        "\"file\",\"function\",\"line\",\"topics\"],\"fieldtypes\":[\"std_msgs/Header\",\"byte\","
        "\"string\",\"string\",\"string\",\"string\",\"uint32\",\"string\"],\"fieldarraylen\":"
        "[-1,-1,-1,-1,-1,-1,-1,0],\"examples\":[\"{}\",\"0\",\"\",\"\",\"\",\"\",\"0\",\"[]\"],"
        "\"constnames\":[\"DEBUG\",\"INFO\",\"WARN\",\"ERROR\",\"FATAL\"],\"constvalues\":[\"1\","
        "\"2\",\"4\",\"8\",\"16\"]}"));
    assert_true(contains(buf + off[0], len[0],
        "{\"type\":\"std_msgs/Header\",\"fieldnames\":[\"seq\",\"stamp\",\"frame_id\"],"
        "\"fieldtypes\":[\"uint32\",\"time\",\"string\"]"));
    assert_true(contains(buf + off[0], len[0],
        "{\"type\":\"time\",\"fieldnames\":[\"secs\",\"nsecs\"],\"fieldtypes\":[\"int32\",\"int32\"]"));
    send_text(fd, "{\"op\":\"call_service\",\"service\":\"rosapi/message_details\","
                  "\"args\":{\"type\":\"no_msgs/Such\"}}");
    n = pump(fx, fd, buf, sizeof buf - 1, 60, 300);
    k = split(buf, n, op, off, len, 8);
    assert_int_equal(k, 1);
    assert_true(contains(buf + off[0], len[0], "\"result\":false"));
    close(fd);
    pump(fx, -1, buf, sizeof buf, 1, 5);
}

/* --bind ::1: an IPv6 loopback server takes a client over IPv6; a name is refused */
static void test_ipv6(void **st)
{
    tn_bridge_config cfg = tn_bridge_config_default();
    tn_error err;
    tn_bridge *b;
    struct sockaddr_in6 a;
    const char *req = "GET / HTTP/1.1\r\nHost: [::1]\r\nUpgrade: websocket\r\n"
                      "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                      "Sec-WebSocket-Version: 13\r\nOrigin: http://[::1]:8080\r\n\r\n";
    char buf[512];
    int fd, t;
    size_t got = 0;
    (void)st;
    cfg.port = 0;
    cfg.bind = "localhost";
    assert_null(tn_bridge_new(&cfg, &err));
    assert_non_null(strstr(err.message, "not a numeric IPv4 or IPv6 address"));
    cfg.bind = "::1";
    b = tn_bridge_new(&cfg, &err);
    if (!b && strstr(err.message, "Cannot assign")) {
        skip(); /* a kernel without IPv6 */
    }
    assert_non_null(b);
    fd = socket(AF_INET6, SOCK_STREAM, 0);
    memset(&a, 0, sizeof a);
    a.sin6_family = AF_INET6;
    a.sin6_port = htons((unsigned short)tn_bridge_port(b));
    a.sin6_addr = in6addr_loopback;
    assert_int_equal(connect(fd, (struct sockaddr *)&a, sizeof a), 0);
    assert_int_equal(send(fd, req, strlen(req), 0), (ssize_t)strlen(req));
    for (t = 0; t < 500 && !strstr(buf, "\r\n\r\n"); t++) {
        ssize_t r;
        tn_bridge_poll(b, 1);
        r = recv(fd, buf + got, sizeof buf - 1 - got, MSG_DONTWAIT);
        if (r > 0)
            got += (size_t)r;
        buf[got] = 0;
    }
    assert_non_null(strstr(buf, "101 Switching Protocols"));
    close(fd);
    tn_bridge_free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_publish_and_services),
        cmocka_unit_test(test_slow_client),
        cmocka_unit_test(test_slowloris),
        cmocka_unit_test(test_fragments),
        cmocka_unit_test(test_handshake_byte_at_a_time),
        cmocka_unit_test(test_many_subscriptions),
        cmocka_unit_test(test_message_details),
        cmocka_unit_test(test_ipv6),
    };
    return cmocka_run_group_tests_name("bridge_server", tests, setup, teardown);
}
