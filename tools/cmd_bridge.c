/* tentou bridge BODY_OR_SCENARIO [--ranges FILE] [--port 9090] [--bind 127.0.0.1] [--lockstep]
 *               [--rate HZ] [--rtf X] [--allow-origin ORIGIN]...
 * Serves the simulation over rosbridge v2 (libtentou-bridge): joint states, transforms, clock
 * and the robot description out; joint commands and the /sim services in. The network loop and
 * the 1 kHz physics share one thread: free-running steps follow the wall clock times the real-
 * time factor, lockstep steps happen only inside /sim/step. */
#include "tools.h"

#include "tentou/bridge.h"
#include "tentou/urdf.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static const char usage[] =
    "usage: tentou bridge BODY_OR_SCENARIO [options]\n"
    "  Serves the simulation to rosbridge clients (roslibpy, roslibjs, Foxglove) over\n"
    "  WebSocket. A file with a top-level 'body:' key is a scenario (floor, pushes, stance\n"
    "  control); anything else is a body file.\n"
    "  --ranges FILE        joint-range table\n"
    "  --port N             TCP port (default 9090; 0 picks a free one, printed at start)\n"
    "  --bind ADDR          IPv4 address (default 127.0.0.1; anything else is reachable by\n"
    "                       other machines: there is no authentication)\n"
    "  --lockstep           start paused: the simulation advances only in /sim/step\n"
    "  --rate HZ            state publish rate when free-running (default 100, max 1000)\n"
    "  --rtf X              real-time factor when free-running (default 1)\n"
    "  --allow-origin O     accept WebSocket requests from browser origin O (repeatable)\n"
    "  --max-clients N      default 8\n";

#define MAX_ORIGINS 16
#define MAX_STEPS_PER_CALL 10000 /* about 0.2 s of computing: rosapi callers wait 3 s */

/* set by SIGINT/SIGTERM: a signal can reach the loop only through a static flag */
static volatile sig_atomic_t stop_requested;

static void on_signal(int sig)
{
    (void)sig;
    stop_requested = 1;
}

typedef struct sim {
    tn_scenario *sc;              /* NULL for a bare body */
    tn_model model;
    tn_state *s;
    tn_control control;           /* what tn_step applies */
    int commanded;                /* 1 once a joint command replaced the scenario's control */
    double effort[TN_MAX_DOFS];   /* feed-forward torques of the commands (N m) */
    int npush;
    tn_push push[TN_MAX_PUSHES];  /* active pushes (scenario's and requested) */
    int lockstep;
    double rtf;
    double rate;
    long step;                    /* steps since the last reset */
    int diverged;
    double start_height;          /* root height at the start, for the fall flag */
    unsigned seq;
    tn_bridge *b;
    tn_msg msg;                   /* scratch message */
    char *urdf;                   /* the robot description (owned) */
    double wall_ref, sim_ref;     /* free-running anchor */
} sim;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int joint0(const tn_model *m) { return m->nv - m->ndof; }

/* ---- the robot description ---- */

/* The URDF of the model (tentou/urdf.h): one revolute joint per DOF, multi-DOF joints through
 * intermediate links "LINK__DOF"; /tf publishes exactly that tree. */
static char *make_urdf(const tn_model *m)
{
    size_t n = tn_urdf_string(m, NULL, 0);
    char *u = n ? malloc(n + 1) : NULL;
    if (u)
        tn_urdf_string(m, u, n + 1);
    return u;
}

static int publish_description(sim *x)
{
    tn_jw w;
    char *u = make_urdf(&x->model);
    if (!u)
        return -1;
    free(x->urdf);
    x->urdf = u;
    tn_msg_reset(&x->msg);
    tn_msg_struct_begin(&x->msg, NULL);
    tn_msg_string(&x->msg, "data", u);
    tn_msg_struct_end(&x->msg);
    tn_bridge_publish(x->b, "/robot_description", &x->msg, x->s->time);
    tn_jw_init(&w);
    tn_jw_string(&w, u);
    tn_bridge_set_param(x->b, "/robot_description", (const char *)w.out.data);
    tn_jw_free(&w);
    return 0;
}

/* ---- state out ---- */

static void rot_to_quat(const double R[9], double q[4]) /* x y z w */
{
    double t = R[0] + R[4] + R[8], s;
    if (t > 0) {
        s = sqrt(t + 1.0) * 2;
        q[3] = 0.25 * s;
        q[0] = (R[7] - R[5]) / s;
        q[1] = (R[2] - R[6]) / s;
        q[2] = (R[3] - R[1]) / s;
    } else if (R[0] > R[4] && R[0] > R[8]) {
        s = sqrt(1.0 + R[0] - R[4] - R[8]) * 2;
        q[3] = (R[7] - R[5]) / s;
        q[0] = 0.25 * s;
        q[1] = (R[1] + R[3]) / s;
        q[2] = (R[2] + R[6]) / s;
    } else if (R[4] > R[8]) {
        s = sqrt(1.0 + R[4] - R[0] - R[8]) * 2;
        q[3] = (R[2] - R[6]) / s;
        q[0] = (R[1] + R[3]) / s;
        q[1] = 0.25 * s;
        q[2] = (R[5] + R[7]) / s;
    } else {
        s = sqrt(1.0 + R[8] - R[0] - R[4]) * 2;
        q[3] = (R[3] - R[1]) / s;
        q[0] = (R[2] + R[6]) / s;
        q[1] = (R[5] + R[7]) / s;
        q[2] = 0.25 * s;
    }
}

/* one geometry_msgs/TransformStamped: translation p, rotation quaternion q (x y z w) */
static void transform_q(tn_msg *m, unsigned seq, double t, const char *parent, const char *child,
                        const double p[3], const double q[4])
{
    tn_msg_struct_begin(m, NULL);
    tn_msg_header(m, "header", seq, t, parent);
    tn_msg_string(m, "child_frame_id", child);
    tn_msg_struct_begin(m, "transform");
    tn_msg_struct_begin(m, "translation");
    tn_msg_f64(m, "x", p[0]);
    tn_msg_f64(m, "y", p[1]);
    tn_msg_f64(m, "z", p[2]);
    tn_msg_struct_end(m);
    tn_msg_struct_begin(m, "rotation");
    tn_msg_f64(m, "x", q[0]);
    tn_msg_f64(m, "y", q[1]);
    tn_msg_f64(m, "z", q[2]);
    tn_msg_f64(m, "w", q[3]);
    tn_msg_struct_end(m);
    tn_msg_struct_end(m);
    tn_msg_struct_end(m);
}

static void transform(tn_msg *m, unsigned seq, double t, const char *parent, const char *child,
                      const double p[3], const double R[9])
{
    double q[4];
    rot_to_quat(R, q);
    transform_q(m, seq, t, parent, child, p, q);
}

/* one revolute joint: a rotation by angle about a unit axis, after a translation */
static void axis_transform(tn_msg *m, unsigned seq, double t, const char *parent,
                           const char *child, const double p[3], int axis, double angle)
{
    double q[4] = {0, 0, 0, 0};
    q[axis] = sin(0.5 * angle);
    q[3] = cos(0.5 * angle);
    transform_q(m, seq, t, parent, child, p, q);
}

static void publish_state(sim *x)
{
    const tn_model *m = &x->model;
    tn_state *s = x->s;
    tn_msg *g = &x->msg;
    double t = s->time;
    int i, k, j0 = joint0(m), q0 = m->nq - m->ndof;
    x->seq++;
    tn_bridge_set_time(x->b, t);
    if (tn_bridge_subscribers(x->b, "/joint_states")) {
        tn_msg_reset(g);
        tn_msg_struct_begin(g, NULL);
        tn_msg_header(g, "header", x->seq, t, "");
        tn_msg_array_begin(g, "name");
        for (i = 0; i < m->ndof; i++)
            tn_msg_string(g, NULL, m->dof_name[i]);
        tn_msg_array_end(g);
        tn_msg_array_begin(g, "position");
        for (i = 0; i < m->ndof; i++)
            tn_msg_f64(g, NULL, s->q[q0 + i]);
        tn_msg_array_end(g);
        tn_msg_array_begin(g, "velocity");
        for (i = 0; i < m->ndof; i++)
            tn_msg_f64(g, NULL, s->v[j0 + i]);
        tn_msg_array_end(g);
        tn_msg_array_begin(g, "effort");
        for (i = 0; i < m->ndof; i++)
            tn_msg_f64(g, NULL, s->qfrc_control[j0 + i] + x->effort[i]);
        tn_msg_array_end(g);
        tn_msg_struct_end(g);
        tn_bridge_publish(x->b, "/joint_states", g, t);
    }
    if (tn_bridge_subscribers(x->b, "/tf")) {
        tn_kinematics(m, s);
        tn_msg_reset(g);
        tn_msg_struct_begin(g, NULL);
        tn_msg_array_begin(g, "transforms");
        transform(g, x->seq, t, "world", m->link_name[0], s->link_pos[0], s->link_rot[0]);
        for (i = 1; i < m->nlink; i++) {
            /* the URDF's chain: the first DOF carries the joint offset, each DOF rotates by
             * dof_sign * q about its axis, and the last one ends at the link itself */
            static const double zero[3] = {0, 0, 0};
            char parent[2 * TN_NAME_MAX + 2], child[2 * TN_NAME_MAX + 2];
            int nd = m->link_dof_num[i], d0 = m->link_dof_adr[i];
            snprintf(parent, sizeof parent, "%s", m->link_name[m->link_parent[i]]);
            if (nd == 0) {
                static const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
                transform(g, x->seq, t, parent, m->link_name[i], m->link_offset[i], I);
                continue;
            }
            for (k = 0; k < nd; k++) {
                int d = d0 + k;
                if (k < nd - 1)
                    snprintf(child, sizeof child, "%s__%s", m->link_name[i], m->dof_name[d]);
                else
                    snprintf(child, sizeof child, "%s", m->link_name[i]);
                axis_transform(g, x->seq, t, parent, child, k ? zero : m->link_offset[i],
                               m->dof_axis[d], m->dof_sign[d] * s->q[q0 + d]);
                memcpy(parent, child, sizeof parent);
            }
        }
        tn_msg_array_end(g);
        tn_msg_struct_end(g);
        tn_bridge_publish(x->b, "/tf", g, t);
    }
    tn_msg_reset(g);
    tn_msg_struct_begin(g, NULL);
    tn_msg_time(g, "clock", t);
    tn_msg_struct_end(g);
    tn_bridge_publish(x->b, "/clock", g, t);
}

static void rosout(sim *x, int level, const char *text)
{
    tn_msg *g = &x->msg;
    tn_msg_reset(g);
    tn_msg_struct_begin(g, NULL);
    tn_msg_header(g, "header", ++x->seq, x->s->time, "");
    tn_msg_i8(g, "level", level);
    tn_msg_string(g, "name", "/tentou_sim");
    tn_msg_string(g, "msg", text);
    tn_msg_string(g, "file", "");
    tn_msg_string(g, "function", "");
    tn_msg_u32(g, "line", 0);
    tn_msg_array_begin(g, "topics");
    tn_msg_array_end(g);
    tn_msg_struct_end(g);
    tn_bridge_publish(x->b, "/rosout", g, x->s->time);
}

/* ---- the simulation ---- */

static int fallen(const sim *x)
{
    return x->model.floating && x->s->q[2] < 0.5 * x->start_height;
}

static tn_status sim_reset(sim *x, tn_error *err)
{
    tn_status st = TN_OK;
    if (x->sc) {
        st = tn_scenario_start(x->sc, x->s, err);
        x->control = x->sc->control;
        x->npush = x->sc->npush;
        memcpy(x->push, x->sc->push, sizeof x->push);
    } else {
        tn_state_reset(&x->model, x->s);
        memset(&x->control, 0, sizeof x->control); /* limp until commanded */
        x->npush = 0;
    }
    x->commanded = 0;
    memset(x->effort, 0, sizeof x->effort);
    x->step = 0;
    x->diverged = 0;
    x->start_height = x->model.floating ? x->s->q[2] : 0;
    x->wall_ref = now_s();
    x->sim_ref = x->s->time;
    tn_kinematics(&x->model, x->s);
    return st;
}

static int sim_step(sim *x)
{
    tn_input in;
    int i, j0 = joint0(&x->model), k = 0;
    tn_status st;
    if (x->diverged)
        return -1;
    tn_input_clear(&in);
    for (i = 0; i < x->model.ndof; i++)
        in.tau[j0 + i] = x->effort[i];
    /* expired pushes leave the table */
    for (i = 0; i < x->npush; i++)
        if (x->s->time < x->push[i].start + x->push[i].duration)
            x->push[k++] = x->push[i];
    x->npush = k;
    in.npush = x->npush;
    memcpy(in.push, x->push, sizeof in.push);
    in.control = &x->control;
    st = tn_step(&x->model, &in, x->s);
    if (st != TN_OK) {
        x->diverged = 1;
        rosout(x, 8, "the simulation diverged (non-finite state); call /sim/reset");
        tn_bridge_status(x->b, "error", "the simulation diverged; call /sim/reset");
        return -1;
    }
    x->step++;
    return 0;
}

/* ---- commands ---- */

/* reads an optional float array of length n into out (NULL field: *present = 0) */
static int read_array(const tn_json *msg, const char *key, int n, double *out, int *present,
                      char *error, size_t size)
{
    const tn_json *a = tn_json_get(msg, key), *e;
    int i = 0;
    *present = 0;
    if (!a || a->type == TN_JSON_NULL || (a->type == TN_JSON_ARRAY && a->len == 0 && n > 0 &&
                                          strcmp(key, "position")))
        return 0; /* an absent (or empty) field keeps the previous values */
    if (a->type != TN_JSON_ARRAY || (int)a->len != n) {
        snprintf(error, size, "joint_command: '%s' must be an array of %d numbers", key, n);
        return -1;
    }
    for (e = a->child; e; e = e->next, i++)
        if (!tn_json_number(e, &out[i]) || !isfinite(out[i])) {
            snprintf(error, size, "joint_command: %s[%d] is not a finite number", key, i);
            return -1;
        }
    *present = 1;
    return 0;
}

static int on_publish(void *user, const char *topic, const tn_json *msg, char *error,
                      size_t size)
{
    sim *x = user;
    const tn_model *m = &x->model;
    const tn_json *names = tn_json_get(msg, "name"), *e;
    int idx[TN_MAX_DOFS], n, i, has[5];
    double val[5][TN_MAX_DOFS];
    static const char *const keys[5] = {"position", "velocity", "effort", "kp", "kd"};
    if (strcmp(topic, "/joint_command")) {
        snprintf(error, size, "%s is not an input topic", topic);
        return 1;
    }
    if (names && names->type != TN_JSON_NULL && !(names->type == TN_JSON_ARRAY && names->len == 0)) {
        if (names->type != TN_JSON_ARRAY || (int)names->len > m->ndof) {
            snprintf(error, size, "joint_command: 'name' must be an array of at most %d names",
                     m->ndof);
            return 1;
        }
        for (n = 0, e = names->child; e; e = e->next, n++) {
            const char *s = tn_json_string(e);
            if (!s || (idx[n] = tn_model_dof_index(m, s)) < 0) {
                snprintf(error, size, "joint_command: unknown joint '%.64s'", s ? s : "?");
                return 1;
            }
        }
    } else {
        for (n = 0; n < m->ndof; n++)
            idx[n] = n; /* no names: every joint, in the canonical order */
    }
    for (i = 0; i < 5; i++)
        if (read_array(msg, keys[i], n, val[i], &has[i], error, size))
            return 1;
    for (i = 0; i < n && has[3]; i++)
        if (val[3][i] < 0) {
            snprintf(error, size, "joint_command: kp must be >= 0");
            return 1;
        }
    for (i = 0; i < n && has[4]; i++)
        if (val[4][i] < 0) {
            snprintf(error, size, "joint_command: kd must be >= 0");
            return 1;
        }
    /* valid as a whole: apply; the first command replaces the scenario's stance control by
     * one that holds every uncommanded joint with the standing gains */
    if (!x->commanded) {
        tn_control c = x->control;
        for (i = 0; i < m->ndof; i++) {
            int before = x->s->time < c.onset;
            x->control.kp[i] = before ? c.stand_kp[i] : c.kp[i];
            x->control.kv[i] = before ? c.stand_kv[i] : c.kv[i];
            x->control.target[i] = before ? c.stand_target[i] : c.target[i];
            x->control.target_vel[i] = before ? 0 : c.target_vel[i];
        }
        x->control.onset = -1e9;
        x->commanded = 1;
    }
    for (i = 0; i < n; i++) {
        int d = idx[i];
        if (has[0]) x->control.target[d] = val[0][i];
        if (has[1]) x->control.target_vel[d] = val[1][i];
        if (has[2]) {
            double lim = m->dof_torque_limit[d];
            x->effort[d] = lim > 0 ? fmax(-lim, fmin(lim, val[2][i])) : val[2][i];
        }
        if (has[3]) x->control.kp[d] = val[3][i];
        if (has[4]) x->control.kv[d] = val[4][i];
    }
    return 0;
}

/* ---- services ---- */

static void trigger(tn_jw *v, int success, const char *message)
{
    tn_jw_object_begin(v);
    tn_jw_key(v, "success");
    tn_jw_bool(v, success);
    tn_jw_key(v, "message");
    tn_jw_string(v, message);
    tn_jw_object_end(v);
}

static void time_value(tn_jw *v, const char *key, double t)
{
    tn_msg m;
    tn_msg_init(&m);
    tn_msg_time(&m, NULL, t);
    tn_jw_key(v, key);
    tn_jw_raw(v, (const char *)m.json.out.data, m.json.out.len);
    tn_msg_free(&m);
}

static int load_model(sim *x, const tn_json *args, tn_jw *v, char *error, size_t size)
{
    const char *yaml = tn_json_string(tn_json_get(args, "yaml"));
    char path[64];
    tn_model *m;
    tn_state *s;
    tn_error err;
    FILE *f;
    int fd;
    if (!yaml) {
        snprintf(error, size, tn_json_get(args, "urdf")
                                  ? "URDF input is not supported yet: send the tentou body YAML "
                                    "text as 'yaml'"
                                  : "load_model needs 'yaml' (the body file's text, not a path)");
        return 0;
    }
    /* the text goes to a private temp file for the loader; the server never opens a path a
     * client names */
    snprintf(path, sizeof path, "/tmp/tentou-bridge-XXXXXX");
    fd = mkstemp(path);
    if (fd < 0 || !(f = fdopen(fd, "w"))) {
        if (fd >= 0)
            close(fd), unlink(path);
        snprintf(error, size, "load_model: cannot write a temporary file");
        return 0;
    }
    fputs(yaml, f);
    fclose(f);
    m = malloc(sizeof *m);
    tn_error_clear(&err);
    if (!m || tn_model_load(m, path, NULL, &err) != TN_OK) {
        char buf[600];
        unlink(path);
        snprintf(err.file, sizeof err.file, "yaml");
        tn_error_format(&err, buf, sizeof buf);
        snprintf(error, size, "load_model: %s", m ? buf : "out of memory");
        free(m);
        return 0;
    }
    unlink(path);
    s = tn_state_new(m);
    if (!s) {
        free(m);
        snprintf(error, size, "load_model: out of memory");
        return 0;
    }
    tn_state_free(x->s);
    free(x->sc);
    x->sc = NULL;
    x->model = *m;
    free(m);
    x->s = s;
    sim_reset(x, NULL);
    publish_description(x);
    publish_state(x);
    rosout(x, 2, "model loaded");
    tn_jw_object_begin(v);
    tn_jw_key(v, "success");
    tn_jw_bool(v, 1);
    tn_jw_key(v, "message");
    tn_jw_string(v, x->model.name);
    tn_jw_key(v, "dofs");
    tn_jw_int(v, x->model.ndof);
    tn_jw_object_end(v);
    return 1;
}

static int on_service(void *user, const char *name, const tn_json *args, tn_jw *v, char *error,
                      size_t size)
{
    sim *x = user;
    double d;
    if (!strcmp(name, "/sim/reset")) {
        tn_error err;
        if (sim_reset(x, &err) != TN_OK) {
            snprintf(error, size, "reset: %s", err.message);
            return 0;
        }
        publish_state(x);
        rosout(x, 2, "reset");
        trigger(v, 1, "reset to the start pose");
        return 1;
    }
    if (!strcmp(name, "/sim/step")) {
        long n = 1, i;
        if (!x->lockstep) {
            snprintf(error, size, "step: only in lockstep mode (call /sim/set_mode first)");
            return 0;
        }
        if (tn_json_get(args, "steps")) {
            if (!tn_json_number(tn_json_get(args, "steps"), &d) || d != floor(d) || d < 0 ||
                d > MAX_STEPS_PER_CALL) {
                snprintf(error, size, "step: 'steps' must be an integer in [0, %d]",
                         MAX_STEPS_PER_CALL);
                return 0;
            }
            n = (long)d;
        }
        for (i = 0; i < n; i++)
            if (sim_step(x))
                break;
        /* the state of the last step goes out before the reply (same connection, in order) */
        publish_state(x);
        tn_jw_object_begin(v);
        tn_jw_key(v, "step");
        tn_jw_int(v, x->step);
        time_value(v, "sim_time", x->s->time);
        tn_jw_key(v, "fallen");
        tn_jw_bool(v, fallen(x));
        tn_jw_key(v, "diverged");
        tn_jw_bool(v, x->diverged);
        tn_jw_object_end(v);
        return 1;
    }
    if (!strcmp(name, "/sim/set_mode")) {
        const char *mode = tn_json_string(tn_json_get(args, "mode"));
        double rtf = x->rtf;
        if (!mode || (strcmp(mode, "free") && strcmp(mode, "lockstep"))) {
            snprintf(error, size, "set_mode: 'mode' must be \"free\" or \"lockstep\"");
            return 0;
        }
        if (tn_json_get(args, "real_time_factor") &&
            (!tn_json_number(tn_json_get(args, "real_time_factor"), &rtf) || !(rtf > 0) ||
             rtf > 100)) {
            snprintf(error, size, "set_mode: real_time_factor must be in (0, 100]");
            return 0;
        }
        x->lockstep = !strcmp(mode, "lockstep");
        x->rtf = rtf;
        x->wall_ref = now_s();
        x->sim_ref = x->s->time;
        trigger(v, 1, x->lockstep ? "lockstep" : "free");
        return 1;
    }
    if (!strcmp(name, "/sim/apply_push")) {
        const char *link = tn_json_string(tn_json_get(args, "link"));
        const tn_json *force = tn_json_get(args, "force"), *point = tn_json_get(args, "point");
        const tn_json *torque = tn_json_get(args, "torque");
        tn_push p;
        int k, li;
        memset(&p, 0, sizeof p);
        if (!link || (li = tn_model_link_index(&x->model, link)) < 0) {
            snprintf(error, size, "apply_push: unknown link '%.64s'", link ? link : "");
            return 0;
        }
        for (k = 0; k < 3; k++) {
            if (!force || force->type != TN_JSON_ARRAY || force->len != 3 ||
                !tn_json_number(tn_json_at(force, (size_t)k), &p.force[k]) || !isfinite(p.force[k])) {
                snprintf(error, size, "apply_push: 'force' must be 3 finite numbers (N)");
                return 0;
            }
            if (point && (point->type != TN_JSON_ARRAY || point->len != 3 ||
                          !tn_json_number(tn_json_at(point, (size_t)k), &p.point[k]) ||
                          !isfinite(p.point[k]))) {
                snprintf(error, size, "apply_push: 'point' must be 3 finite numbers (m, link frame)");
                return 0;
            }
            if (torque && (torque->type != TN_JSON_ARRAY || torque->len != 3 ||
                           !tn_json_number(tn_json_at(torque, (size_t)k), &d) || d != 0)) {
                snprintf(error, size, "apply_push: a torque is not supported; use a force at a point");
                return 0;
            }
        }
        if (!tn_json_number(tn_json_get(args, "duration"), &p.duration) ||
            !(p.duration > 0 && p.duration <= 10)) {
            snprintf(error, size, "apply_push: 'duration' must be in (0, 10] s");
            return 0;
        }
        if (x->npush >= TN_MAX_PUSHES) {
            snprintf(error, size, "apply_push: %d pushes are already active", TN_MAX_PUSHES);
            return 0;
        }
        p.link = li;
        p.start = x->s->time; /* from the next step on */
        x->push[x->npush++] = p;
        trigger(v, 1, "push queued");
        return 1;
    }
    if (!strcmp(name, "/sim/load_model"))
        return load_model(x, args, v, error, size);
    if (!strcmp(name, "/sim/get_state")) {
        tn_bridge_stats st;
        tn_bridge_stats_get(x->b, &st);
        tn_jw_object_begin(v);
        tn_jw_key(v, "step");
        tn_jw_int(v, x->step);
        time_value(v, "sim_time", x->s->time);
        tn_jw_key(v, "mode");
        tn_jw_string(v, x->lockstep ? "lockstep" : "free");
        tn_jw_key(v, "real_time_factor");
        tn_jw_double(v, x->rtf);
        tn_jw_key(v, "fallen");
        tn_jw_bool(v, fallen(x));
        tn_jw_key(v, "diverged");
        tn_jw_bool(v, x->diverged);
        tn_jw_key(v, "model");
        tn_jw_string(v, x->model.name);
        tn_jw_key(v, "dofs");
        tn_jw_int(v, x->model.ndof);
        tn_jw_key(v, "clients");
        tn_jw_int(v, st.clients);
        tn_jw_key(v, "frames_out");
        tn_jw_int(v, (long long)st.frames_out);
        tn_jw_key(v, "dropped");
        tn_jw_int(v, (long long)st.dropped);
        tn_jw_key(v, "bad_messages");
        tn_jw_int(v, (long long)st.bad_messages);
        tn_jw_object_end(v);
        return 1;
    }
    snprintf(error, size, "service not found");
    return 0;
}

static void on_log(void *user, const char *line)
{
    (void)user;
    fprintf(stderr, "tentou bridge: %s\n", line);
}

/* ---- setup ---- */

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

static int register_all(tn_bridge *b, tn_error *err)
{
    static const struct { const char *name, *type; unsigned flags; } topics[] = {
        {"/joint_states", "sensor_msgs/JointState", TN_BRIDGE_OUT},
        {"/tf", "tf2_msgs/TFMessage", TN_BRIDGE_OUT},
        {"/tf_static", "tf2_msgs/TFMessage", TN_BRIDGE_OUT | TN_BRIDGE_LATCHED},
        {"/clock", "rosgraph_msgs/Clock", TN_BRIDGE_OUT},
        {"/robot_description", "std_msgs/String", TN_BRIDGE_OUT | TN_BRIDGE_LATCHED},
        {"/rosout", "rosgraph_msgs/Log", TN_BRIDGE_OUT},
        {"/joint_command", "humanoid_sim/JointCommand", TN_BRIDGE_IN},
    };
    static const char *const services[][2] = {
        {"/sim/reset", "std_srvs/Trigger"},       {"/sim/step", "humanoid_sim/Step"},
        {"/sim/set_mode", "humanoid_sim/SetMode"}, {"/sim/apply_push", "humanoid_sim/ApplyPush"},
        {"/sim/load_model", "humanoid_sim/LoadModel"}, {"/sim/get_state", "humanoid_sim/GetState"},
    };
    size_t i;
    for (i = 0; i < sizeof topics / sizeof topics[0]; i++)
        if (tn_bridge_add_topic(b, topics[i].name, topics[i].type, NULL, topics[i].flags, err))
            return -1;
    for (i = 0; i < sizeof services / sizeof services[0]; i++)
        if (tn_bridge_add_service(b, services[i][0], services[i][1], err))
            return -1;
    tn_bridge_set_param(b, "/use_sim_time", "true");
    return 0;
}

static int parse_number(const char *s, double lo, double hi, double *out)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end || !(v >= lo && v <= hi))
        return -1;
    *out = v;
    return 0;
}

int tnt_cmd_bridge(int argc, char **argv)
{
    static sim x;
    const char *file = NULL, *ranges = NULL, *origins[MAX_ORIGINS];
    tn_bridge_config cfg = tn_bridge_config_default();
    tn_error err;
    double num;
    int i, norigin = 0, rc = 1;
    long pub_every;

    memset(&x, 0, sizeof x);
    x.rtf = 1;
    x.rate = 100;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            fputs(usage, stdout);
            return 0;
        } else if (!strcmp(a, "--lockstep")) {
            x.lockstep = 1;
        } else if (!strcmp(a, "--ranges") || !strcmp(a, "--port") || !strcmp(a, "--bind") ||
                   !strcmp(a, "--rate") || !strcmp(a, "--rtf") || !strcmp(a, "--allow-origin") ||
                   !strcmp(a, "--max-clients")) {
            const char *v;
            if (i + 1 >= argc)
                return tnt_usage_error("bridge", "option %s needs a value", a);
            v = argv[++i];
            if (!strcmp(a, "--ranges")) {
                ranges = v;
            } else if (!strcmp(a, "--bind")) {
                cfg.bind = v;
            } else if (!strcmp(a, "--allow-origin")) {
                if (norigin >= MAX_ORIGINS)
                    return tnt_usage_error("bridge", "at most 16 origins (%s)", v);
                origins[norigin++] = v;
            } else if (!strcmp(a, "--port")) {
                if (parse_number(v, 0, 65535, &num) || num != floor(num))
                    return tnt_usage_error("bridge", "--port needs 0..65535, not '%s'", v);
                cfg.port = (int)num;
            } else if (!strcmp(a, "--max-clients")) {
                if (parse_number(v, 1, 64, &num) || num != floor(num))
                    return tnt_usage_error("bridge", "--max-clients needs 1..64, not '%s'", v);
                cfg.max_clients = (int)num;
            } else if (!strcmp(a, "--rate")) {
                if (parse_number(v, 1, 1000, &x.rate))
                    return tnt_usage_error("bridge", "--rate needs 1..1000 Hz, not '%s'", v);
            } else if (parse_number(v, 1e-3, 100, &x.rtf)) {
                return tnt_usage_error("bridge", "--rtf needs a factor in [0.001, 100], not '%s'", v);
            }
        } else if (a[0] == '-') {
            return tnt_usage_error("bridge", "unknown option '%s'", a);
        } else if (!file) {
            file = a;
        } else {
            return tnt_usage_error("bridge", "unexpected argument '%s'", a);
        }
    }
    if (!file)
        return tnt_usage_error("bridge", "%s", "needs a BODY or SCENARIO file");

    tn_error_clear(&err);
    if (is_scenario(file)) {
        x.sc = malloc(sizeof *x.sc);
        if (!x.sc || tn_scenario_load(x.sc, file, ranges, &err) != TN_OK ||
            tn_scenario_prepare(x.sc, &err) != TN_OK) {
            free(x.sc);
            return tnt_fail(&err);
        }
        x.model = x.sc->model;
    } else if (tn_model_load(&x.model, file, ranges, &err) != TN_OK) {
        return tnt_fail(&err);
    }
    x.s = tn_state_new(&x.model);
    if (!x.s || sim_reset(&x, &err) != TN_OK) {
        if (x.s)
            tnt_fail(&err);
        goto done;
    }

    cfg.allow_origins = origins;
    cfg.nallow_origins = norigin;
    cfg.user = &x;
    cfg.on_publish = on_publish;
    cfg.on_service = on_service;
    cfg.on_log = on_log;
    x.b = tn_bridge_new(&cfg, &err);
    if (!x.b || register_all(x.b, &err)) {
        tnt_fail(&err);
        goto done;
    }
    tn_msg_init(&x.msg);
    {
        /* no fixed joints: an empty, latched /tf_static */
        tn_msg_struct_begin(&x.msg, NULL);
        tn_msg_array_begin(&x.msg, "transforms");
        tn_msg_array_end(&x.msg);
        tn_msg_struct_end(&x.msg);
        tn_bridge_publish(x.b, "/tf_static", &x.msg, 0);
    }
    if (publish_description(&x)) {
        fprintf(stderr, "tentou bridge: out of memory\n");
        goto done;
    }
    if (strcmp(cfg.bind, "127.0.0.1"))
        fprintf(stderr, "tentou bridge: warning: bound to %s, reachable from other machines "
                        "without authentication\n", cfg.bind);
    printf("tentou bridge: listening on ws://%s:%d (%s, %d DOFs, %s)\n", cfg.bind,
           tn_bridge_port(x.b), x.model.name, x.model.ndof, x.lockstep ? "lockstep" : "free");
    fflush(stdout);

    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    signal(SIGPIPE, SIG_IGN);
    pub_every = (long)floor(1.0 / (x.rate * x.model.opt.timestep) + 0.5);
    if (pub_every < 1)
        pub_every = 1;
    while (!stop_requested) {
        int wait_ms = 1;
        if (!x.lockstep && !x.diverged) {
            double target = x.sim_ref + (now_s() - x.wall_ref) * x.rtf;
            int n = 0;
            /* catch up at most 100 ms per round so the network keeps being served; further
             * behind, the clock is re-anchored rather than racing */
            while (x.s->time + 0.5 * x.model.opt.timestep < target && n < 100) {
                if (sim_step(&x))
                    break;
                n++;
                /* every state due is published, so a rate of 1 kHz means 1000 distinct states
                 * per simulated second even when a round runs several steps */
                if (x.step % pub_every == 0)
                    publish_state(&x);
            }
            if (n == 100) {
                x.wall_ref = now_s();
                x.sim_ref = x.s->time;
            }
            wait_ms = 1; /* poll's millisecond: steps run in small batches at 1 kHz on average */
        } else {
            wait_ms = 20;
        }
        if (tn_bridge_poll(x.b, wait_ms)) {
            fprintf(stderr, "tentou bridge: the listening socket failed\n");
            goto done;
        }
    }
    fprintf(stderr, "tentou bridge: stopping\n");
    rc = 0;
done:
    tn_bridge_free(x.b);
    tn_msg_free(&x.msg);
    tn_state_free(x.s);
    free(x.sc);
    free(x.urdf);
    return rc;
}
