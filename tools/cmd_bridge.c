/* tentou bridge BODY_OR_SCENARIO [--ranges FILE] [--port 9090] [--bind 127.0.0.1] [--lockstep]
 *               [--rate HZ] [--rtf X] [--allow-origin ORIGIN]...
 * Serves the simulation over rosbridge v2 (libtentou-bridge): joint states, transforms, clock
 * and the robot description out; joint commands and the /sim services in. The node itself is
 * in bridge_sim.c, bridge_topics.c and bridge_services.c (bridge_node.h). */
#include "bridge_node.h"
#include "opts.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char usage[] =
    "usage: tentou bridge BODY_OR_SCENARIO [options]\n"
    "  Serves the simulation to rosbridge clients (roslibpy, roslibjs, Foxglove) over\n"
    "  WebSocket. A file with a top-level 'body:' key is a scenario (floor, pushes, stance\n"
    "  control); anything else is a body file.\n"
    "  --ranges FILE        joint-range table\n"
    "  --port N             TCP port (default 9090; 0 picks a free one, printed at start)\n"
    "  --bind ADDR          IPv4 or IPv6 address (default 127.0.0.1; ::1 is loopback too;\n"
    "                       anything else is reachable by other machines: there is no\n"
    "                       authentication)\n"
    "  --lockstep           start paused: the simulation advances only in /sim/step\n"
    "  --rate HZ            state publish rate when free-running (default 100, max 1000)\n"
    "  --rtf X              real-time factor when free-running (default 1)\n"
    "  --allow-origin O     accept WebSocket requests from browser origin O (repeatable)\n"
    "  --max-clients N      simultaneous clients, 1 to 64 (default 8)\n";

#define PROG "tentou bridge"
#define MAX_ORIGINS 16

/* set by SIGINT/SIGTERM: a signal can reach the loop only through a static flag */
static volatile sig_atomic_t stop_requested;

static void on_signal(int sig)
{
    (void)sig;
    stop_requested = 1;
}

static void on_log(void *user, const char *line)
{
    (void)user;
    fprintf(stderr, "%s: %s\n", PROG, line);
}

static int is_scenario(const char *path)
{
    char line[512];
    FILE *f = fopen(path, "r");
    int yes = 0;
    if (!f)
        return 0;
    while (!yes && fgets(line, sizeof line, f))
        yes = !strncmp(line, "body:", 5);
    fclose(f);
    return yes;
}

/* the body or scenario with its range table, a state at its start; 0 on success */
static int load(tnt_node *x, const char *file, const char *ranges)
{
    tn_error err;
    tn_error_clear(&err);
    if (is_scenario(file)) {
        x->sc = malloc(sizeof *x->sc);
        if (!x->sc)
            return tnt_failf(PROG, NULL, "out of memory");
        if (tn_scenario_load(x->sc, file, ranges, &err) != TN_OK ||
            tn_scenario_prepare(x->sc, &err) != TN_OK)
            return tnt_fail(PROG, &err);
        x->model = x->sc->model;
    } else if (tn_model_load(&x->model, file, ranges, &err) != TN_OK) {
        return tnt_fail(PROG, &err);
    }
    if (!(x->s = tn_state_new(&x->model)))
        return tnt_failf(PROG, NULL, "out of memory");
    return tnt_node_reset(x, &err) == TN_OK ? 0 : tnt_fail(PROG, &err);
}

/* the server with every topic and service, the latched messages out; 0 on success */
static int serve(tnt_node *x, tn_bridge_config *cfg)
{
    tn_error err;
    tn_error_clear(&err);
    cfg->user = x;
    cfg->on_publish = tnt_node_on_publish;
    cfg->on_service = tnt_node_on_service;
    cfg->on_log = on_log;
    x->b = tn_bridge_new(cfg, &err);
    if (!x->b || tnt_node_register(x->b, &err))
        return tnt_fail(PROG, &err);
    tn_msg_init(&x->msg);
    /* no fixed joints: an empty, latched /tf_static */
    tn_msg_struct_begin(&x->msg, NULL);
    tn_msg_array_begin(&x->msg, "transforms");
    tn_msg_array_end(&x->msg);
    tn_msg_struct_end(&x->msg);
    tn_bridge_publish(x->b, "/tf_static", &x->msg, 0);
    if (tnt_node_publish_description(x))
        return tnt_failf(PROG, NULL, "out of memory");
    return 0;
}

int tnt_cmd_bridge(int argc, char **argv)
{
    static tnt_node x;
    const char *ranges = NULL, *origins[MAX_ORIGINS], *pos[1];
    tn_bridge_config cfg = tn_bridge_config_default();
    long port = cfg.port, max_clients = cfg.max_clients;
    int norigin = 0, npos, rc;
    const tnt_opt opts[] = {
        {"ranges", 0, TNT_OPT_STRING, &ranges, 0, 0, NULL},
        {"port", 0, TNT_OPT_INT, &port, 0, 65535, NULL},
        {"bind", 0, TNT_OPT_STRING, &cfg.bind, 0, 0, NULL},
        {"lockstep", 0, TNT_OPT_FLAG, &x.lockstep, 0, 0, NULL},
        {"rate", 0, TNT_OPT_DOUBLE, &x.rate, 1, 1000, NULL},
        {"rtf", 0, TNT_OPT_DOUBLE, &x.rtf, 1e-3, 100, NULL},
        {"allow-origin", 0, TNT_OPT_LIST, origins, 0, MAX_ORIGINS, &norigin},
        {"max-clients", 0, TNT_OPT_INT, &max_clients, 1, 64, NULL},
        {NULL, 0, TNT_OPT_FLAG, NULL, 0, 0, NULL},
    };

    memset(&x, 0, sizeof x);
    x.rtf = 1;
    x.rate = 100;
    rc = tnt_opts_parse(PROG, usage, opts, argc, argv, pos, 1, &npos);
    if (rc != TNT_OPTS_OK)
        return rc == TNT_OPTS_HELP ? 0 : 2;
    if (!npos)
        return tnt_opts_error(PROG, "needs a BODY or SCENARIO file");
    cfg.port = (int)port;
    cfg.max_clients = (int)max_clients;
    cfg.allow_origins = origins;
    cfg.nallow_origins = norigin;
    rc = 1;
    if (load(&x, pos[0], ranges) || serve(&x, &cfg))
        goto done;
    if (strcmp(cfg.bind, "127.0.0.1") && strcmp(cfg.bind, "::1"))
        fprintf(stderr, "%s: warning: bound to %s, reachable from other machines without "
                        "authentication\n", PROG, cfg.bind);
    printf("%s: listening on ws://%s%s%s:%d (%s, %d DOFs, %s)\n", PROG,
           strchr(cfg.bind, ':') ? "[" : "", cfg.bind, strchr(cfg.bind, ':') ? "]" : "",
           tn_bridge_port(x.b), x.model.name, x.model.ndof, x.lockstep ? "lockstep" : "free");
    fflush(stdout);
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    signal(SIGPIPE, SIG_IGN);
    if (tnt_node_run(&x, &stop_requested)) {
        tnt_failf(PROG, NULL, "waiting on the sockets failed: %s", strerror(errno));
        goto done;
    }
    fprintf(stderr, "%s: stopping\n", PROG);
    rc = 0;
done:
    tn_bridge_free(x.b);
    tn_msg_free(&x.msg);
    tn_state_free(x.s);
    free(x.sc);
    free(x.urdf);
    return rc;
}
