/* The bridge's services (bridge_node.h): /sim/reset, /sim/step, /sim/set_mode,
 * /sim/apply_push, /sim/load_model and /sim/get_state, found by name in one table that also
 * declares them to the server. */
#include "bridge_node.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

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

/* The body in a client's text: through a private temporary file to the loader (the server
 * never opens a path a client names). A new model, or NULL after writing the error. */
static tn_model *load_body_text(const char *yaml, char *error, size_t size)
{
    char path[64];
    tn_model *m;
    tn_error err;
    FILE *f = NULL;
    int fd;
    snprintf(path, sizeof path, "/tmp/tentou-bridge-XXXXXX");
    fd = mkstemp(path);
    if (fd < 0 || !(f = fdopen(fd, "w"))) {
        snprintf(error, size, "load_model: cannot write a temporary file: %s", strerror(errno));
        if (fd >= 0)
            close(fd), unlink(path);
        return NULL;
    }
    fputs(yaml, f);
    fclose(f);
    m = malloc(sizeof *m);
    tn_error_clear(&err);
    if (!m || tn_model_load(m, path, NULL, &err) != TN_OK) {
        char buf[600];
        snprintf(err.file, sizeof err.file, "yaml");
        tn_error_format(&err, buf, sizeof buf);
        snprintf(error, size, "load_model: %s", m ? buf : "out of memory");
        free(m);
        m = NULL;
    }
    unlink(path);
    return m;
}

static int srv_load_model(tnt_node *x, const tn_json *args, tn_jw *v, char *error,
                          size_t size)
{
    const char *yaml = tn_json_string(tn_json_get(args, "yaml"));
    tn_model *m;
    tn_state *s;
    if (!yaml) {
        snprintf(error, size, tn_json_get(args, "urdf")
                                  ? "URDF input is not supported yet: send the tentou body YAML "
                                    "text as 'yaml'"
                                  : "load_model needs 'yaml' (the body file's text, not a path)");
        return 0;
    }
    if (!(m = load_body_text(yaml, error, size)))
        return 0;
    if (!(s = tn_state_new(m))) {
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
    tnt_node_reset(x, NULL);
    tnt_node_publish_description(x);
    tnt_node_publish_state(x);
    tnt_node_rosout(x, 2, "model loaded");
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

/* Each handler fills the reply v and returns 1, or writes the error and returns 0. */
typedef int (*service_fn)(tnt_node *x, const tn_json *args, tn_jw *v, char *error, size_t size);

static int srv_reset(tnt_node *x, const tn_json *args, tn_jw *v, char *error, size_t size)
{
    tn_error err;
    (void)args;
    if (tnt_node_reset(x, &err) != TN_OK) {
        snprintf(error, size, "reset: %s", err.message);
        return 0;
    }
    tnt_node_publish_state(x);
    tnt_node_rosout(x, 2, "reset");
    trigger(v, 1, "reset to the start pose");
    return 1;
}

static int srv_step(tnt_node *x, const tn_json *args, tn_jw *v, char *error, size_t size)
{
    long n = 1, i;
    double d;
    if (!x->lockstep) {
        snprintf(error, size, "step: only in lockstep mode (call /sim/set_mode first)");
        return 0;
    }
    if (tn_json_get(args, "steps")) {
        if (!tn_json_number(tn_json_get(args, "steps"), &d) || d != floor(d) || d < 0 ||
            d > TNT_MAX_STEPS_PER_CALL) {
            snprintf(error, size, "step: 'steps' must be an integer in [0, %d]",
                     TNT_MAX_STEPS_PER_CALL);
            return 0;
        }
        n = (long)d;
    }
    for (i = 0; i < n; i++)
        if (tnt_node_step(x))
            break;
    /* the state of the last step goes out before the reply (same connection, in order) */
    tnt_node_publish_state(x);
    tn_jw_object_begin(v);
    tn_jw_key(v, "step");
    tn_jw_int(v, x->step);
    time_value(v, "sim_time", x->s->time);
    tn_jw_key(v, "fallen");
    tn_jw_bool(v, tnt_node_fallen(x));
    tn_jw_key(v, "diverged");
    tn_jw_bool(v, x->diverged);
    tn_jw_object_end(v);
    return 1;
}

static int srv_set_mode(tnt_node *x, const tn_json *args, tn_jw *v, char *error, size_t size)
{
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
    x->wall_ref = tnt_node_now();
    x->sim_ref = x->s->time;
    trigger(v, 1, x->lockstep ? "lockstep" : "free");
    return 1;
}

/* element k of an optional array of 3 finite numbers (absent: 1, *out untouched) */
static int vec3_at(const tn_json *a, int k, double *out)
{
    return !a || (a->type == TN_JSON_ARRAY && a->len == 3 &&
                  tn_json_number(tn_json_at(a, (size_t)k), out) && isfinite(*out));
}

static int srv_apply_push(tnt_node *x, const tn_json *args, tn_jw *v, char *error, size_t size)
{
    const char *link = tn_json_string(tn_json_get(args, "link"));
    const tn_json *force = tn_json_get(args, "force"), *point = tn_json_get(args, "point");
    const tn_json *torque = tn_json_get(args, "torque");
    tn_push p;
    double d;
    int k, li;
    memset(&p, 0, sizeof p);
    if (!link || (li = tn_model_link_index(&x->model, link)) < 0) {
        snprintf(error, size, "apply_push: unknown link '%.64s'", link ? link : "");
        return 0;
    }
    for (k = 0; k < 3; k++) {
        d = 0;
        if (!force || !vec3_at(force, k, &p.force[k])) {
            snprintf(error, size, "apply_push: 'force' must be 3 finite numbers (N)");
            return 0;
        }
        if (!vec3_at(point, k, &p.point[k])) {
            snprintf(error, size, "apply_push: 'point' must be 3 finite numbers (m, link frame)");
            return 0;
        }
        if (!vec3_at(torque, k, &d) || d != 0) {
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

static int srv_get_state(tnt_node *x, const tn_json *args, tn_jw *v, char *error, size_t size)
{
    tn_bridge_stats st;
    (void)args, (void)error, (void)size;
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
    tn_jw_bool(v, tnt_node_fallen(x));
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

/* the services: name, ROS type, handler */
static const struct service {
    const char *name, *type;
    service_fn run;
} services[] = {
    {"/sim/reset", "std_srvs/Trigger", srv_reset},
    {"/sim/step", "humanoid_sim/Step", srv_step},
    {"/sim/set_mode", "humanoid_sim/SetMode", srv_set_mode},
    {"/sim/apply_push", "humanoid_sim/ApplyPush", srv_apply_push},
    {"/sim/load_model", "humanoid_sim/LoadModel", srv_load_model},
    {"/sim/get_state", "humanoid_sim/GetState", srv_get_state},
};
#define NSERVICES (sizeof services / sizeof services[0])

int tnt_node_on_service(void *user, const char *name, const tn_json *args, tn_jw *v,
                        char *error, size_t size)
{
    size_t i;
    for (i = 0; i < NSERVICES; i++)
        if (!strcmp(name, services[i].name))
            return services[i].run(user, args, v, error, size);
    snprintf(error, size, "service not found");
    return 0;
}

int tnt_node_register(tn_bridge *b, tn_error *err)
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
    size_t i;
    for (i = 0; i < sizeof topics / sizeof topics[0]; i++)
        if (tn_bridge_add_topic(b, topics[i].name, topics[i].type, NULL, topics[i].flags, err))
            return -1;
    for (i = 0; i < NSERVICES; i++)
        if (tn_bridge_add_service(b, services[i].name, services[i].type, err))
            return -1;
    tn_bridge_set_param(b, "/use_sim_time", "true");
    return 0;
}
