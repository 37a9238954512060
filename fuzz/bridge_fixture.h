/* A bridge like the one `tentou bridge` runs (its topics, a command topic, a service), made anew
 * for every input so that runs do not depend on each other. */
#ifndef TENTOU_FUZZ_BRIDGE_FIXTURE_H
#define TENTOU_FUZZ_BRIDGE_FIXTURE_H

#include "../bridge/server.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

static int fx_publish(void *user, const char *topic, const tn_json *msg, char *error, size_t n)
{
    double x;
    (void)user;
    if (strcmp(topic, "/joint_command") ||
        !tn_json_number(tn_json_at(tn_json_get(msg, "position"), 0), &x)) {
        snprintf(error, n, "bad command");
        return 1;
    }
    return 0;
}

static int fx_service(void *user, const char *service, const tn_json *args, tn_jw *values,
                      char *error, size_t n)
{
    tn_bridge *b = user;
    tn_msg m;
    double steps = 0;
    if (strcmp(service, "/sim/step")) {
        snprintf(error, n, "no such thing");
        return 0;
    }
    tn_json_number(tn_json_get(args, "steps"), &steps);
    if (!(steps >= 0 && steps <= 1000)) { /* bounded, as `tentou bridge` bounds it */
        snprintf(error, n, "bad steps");
        return 0;
    }
    tn_msg_init(&m);
    tn_msg_struct_begin(&m, NULL);
    tn_msg_time(&m, "clock", steps * 0.001);
    tn_msg_struct_end(&m);
    tn_bridge_publish(b, "/clock", &m, steps * 0.001);
    tn_msg_free(&m);
    tn_jw_object_begin(values);
    tn_jw_key(values, "step");
    tn_jw_int(values, (long long)steps);
    tn_jw_object_end(values);
    return 1;
}

/* the bridge and, in *peer, the client's end of a socketpair whose other end is the client c */
static tn_bridge *fx_bridge(int open, tni_client **c, int *peer)
{
    tn_bridge *b;
    tn_bridge_config cfg = tn_bridge_config_default();
    int sv[2];
    cfg.port = 0;
    cfg.on_publish = fx_publish;
    cfg.on_service = fx_service;
    cfg.max_message = 1u << 16;
    cfg.max_queue_frames = 32;
    if (!(b = tn_bridge_new(&cfg, NULL)))
        abort();
    b->cfg.user = b; /* the service publishes on the bridge it belongs to */
    if (tn_bridge_add_topic(b, "/clock", "rosgraph_msgs/Clock", NULL, TN_BRIDGE_OUT, NULL) ||
        tn_bridge_add_topic(b, "/robot_description", "std_msgs/String", NULL,
                            TN_BRIDGE_OUT | TN_BRIDGE_LATCHED, NULL) ||
        tn_bridge_add_topic(b, "/joint_command", "humanoid_sim/JointCommand", NULL,
                            TN_BRIDGE_IN, NULL) ||
        tn_bridge_add_service(b, "/sim/step", "humanoid_sim/Step", NULL) ||
        tn_bridge_set_param(b, "/robot_description", "\"<robot/>\"") ||
        socketpair(AF_UNIX, SOCK_STREAM, 0, sv) || !(*c = tni_adopt(b, sv[0], open)))
        abort();
    *peer = sv[1];
    return b;
}

/* Polls the server up to rounds times, reading and dropping what it sent so that its queues
 * drain. A round after one in which nothing arrived and nothing is left queued would find the
 * server as the last left it (its input read, no output, no timer due within a run), so the
 * rounds stop there: the syscalls of such rounds were most of a run's time. */
static void fx_drain(tn_bridge *b, int peer, int rounds)
{
    static char buf[65536]; /* not on the stack: ASan would clear its 8 KB shadow at each call */
    int i, k, got;
    for (i = 0; i < rounds; i++) {
        tn_bridge_poll(b, 0);
        for (got = 0; recv(peer, buf, sizeof buf, MSG_DONTWAIT) > 0; got = 1)
            ;
        for (k = 0; k < b->nused && !b->clients[k].qcount; k++)
            ;
        if (!got && k == b->nused)
            return;
    }
}

#endif
