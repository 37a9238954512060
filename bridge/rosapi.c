/* The rosapi pseudo-services, answered from the server's own tables. Every name is accepted
 * with and without its leading slash (normalized by the caller). */
#include "server.h"

#include <stdio.h>
#include <string.h>

static const char *arg_string(const tn_json *args, const char *key)
{
    return tn_json_string(tn_json_get(args, key));
}

static void topic_list(tn_bridge *b, tn_jw *w, unsigned need, const char *type)
{
    int i;
    tn_jw_array_begin(w);
    for (i = 0; i < b->ntopic; i++)
        if ((!need || (b->topics[i].flags & need)) && (!type || !strcmp(b->topics[i].type, type)))
            tn_jw_string(w, b->topics[i].name);
    tn_jw_array_end(w);
}

static void topics_and_raw_types(tn_bridge *b, tn_jw *w)
{
    int i;
    if (!b->raw_types.len) {
        /* Foxglove asks every 3 s: encode once, until the topic table changes */
        tn_jw c;
        tn_jw_init(&c);
        tn_jw_object_begin(&c);
        tn_jw_key(&c, "topics");
        topic_list(b, &c, 0, NULL);
        tn_jw_key(&c, "types");
        tn_jw_array_begin(&c);
        for (i = 0; i < b->ntopic; i++)
            tn_jw_string(&c, b->topics[i].type);
        tn_jw_array_end(&c);
        tn_jw_key(&c, "typedefs_full_text");
        tn_jw_array_begin(&c);
        for (i = 0; i < b->ntopic; i++)
            tn_jw_string(&c, b->topics[i].typedef_text ? b->topics[i].typedef_text : "");
        tn_jw_array_end(&c);
        tn_jw_object_end(&c);
        if (!c.out.failed)
            tn_bytes_put(&b->raw_types, c.out.data, c.out.len);
        tn_jw_free(&c);
    }
    tn_jw_raw(w, (const char *)b->raw_types.data, b->raw_types.len);
}

static const tni_param *param_find(const tn_bridge *b, const char *name)
{
    char norm[TNI_NAME_MAX];
    int i;
    if (!name || tni_name_normalize(name, norm, sizeof norm))
        return NULL;
    for (i = 0; i < b->nparam; i++)
        if (!strcmp(b->params[i].name, norm))
            return &b->params[i];
    return NULL;
}

/* ---- the services: each writes its reply's members into the open object w and returns 1,
 * or writes error and returns 0 ---- */

typedef struct call {
    tn_bridge *b;
    const char *name;
    const tn_json *args;
    tn_jw *w;
    char *error;
    size_t error_size;
} call;

static int get_topics(const call *c)
{
    int i;
    tn_jw_key(c->w, "topics");
    topic_list(c->b, c->w, 0, NULL);
    tn_jw_key(c->w, "types");
    tn_jw_array_begin(c->w);
    for (i = 0; i < c->b->ntopic; i++)
        tn_jw_string(c->w, c->b->topics[i].type);
    tn_jw_array_end(c->w);
    return 1;
}

/* the table index of the topic (or service) named by argument key, -1 when none */
static int named(const call *c, const char *key, int service)
{
    char norm[TNI_NAME_MAX];
    const char *s = arg_string(c->args, key);
    if (!s || tni_name_normalize(s, norm, sizeof norm))
        return -1;
    return service ? tni_service_find(c->b, norm) : tni_topic_find(c->b, norm);
}

static int get_topic_type(const call *c)
{
    int i = named(c, "topic", 0);
    tn_jw_key(c->w, "type");
    tn_jw_string(c->w, i >= 0 ? c->b->topics[i].type : "");
    return 1;
}

static int get_topics_for_type(const call *c)
{
    const char *s = arg_string(c->args, "type");
    tn_jw_key(c->w, "topics");
    topic_list(c->b, c->w, 0, s ? s : "");
    return 1;
}

static int get_services(const call *c)
{
    int i;
    tn_jw_key(c->w, "services");
    tn_jw_array_begin(c->w);
    for (i = 0; i < c->b->nservice; i++)
        tn_jw_string(c->w, c->b->services[i].name);
    tn_jw_array_end(c->w);
    return 1;
}

static int get_service_type(const call *c)
{
    int i = named(c, "service", 1);
    tn_jw_key(c->w, "type");
    tn_jw_string(c->w, i >= 0 ? c->b->services[i].type : "");
    return 1;
}

static int get_time(const call *c)
{
    tn_msg m;
    tn_msg_init(&m);
    tn_msg_time(&m, NULL, c->b->sim_time);
    tn_jw_key(c->w, "time");
    tn_jw_raw(c->w, (const char *)m.json.out.data, m.json.out.len);
    tn_msg_free(&m);
    return 1;
}

static int get_param(const call *c)
{
    const tni_param *p = param_find(c->b, arg_string(c->args, "name"));
    const char *dflt = arg_string(c->args, "default");
    /* the value travels as JSON text inside a string */
    tn_jw_key(c->w, "value");
    tn_jw_string(c->w, p ? p->json : dflt && dflt[0] ? dflt : "null");
    tn_jw_key(c->w, "successful");
    tn_jw_bool(c->w, p != NULL);
    tn_jw_key(c->w, "reason");
    tn_jw_string(c->w, p ? "" : "parameter not set");
    return 1;
}

static int get_param_names(const call *c)
{
    int i;
    tn_jw_key(c->w, "names");
    tn_jw_array_begin(c->w);
    for (i = 0; i < c->b->nparam; i++)
        tn_jw_string(c->w, c->b->params[i].name);
    tn_jw_array_end(c->w);
    return 1;
}

static int has_param(const call *c)
{
    tn_jw_key(c->w, "exists");
    tn_jw_bool(c->w, param_find(c->b, arg_string(c->args, "name")) != NULL);
    return 1;
}

static int read_only(const call *c)
{
    snprintf(c->error, c->error_size, "parameters are read-only");
    return 0;
}

static int get_nodes(const call *c)
{
    tn_jw_key(c->w, "nodes");
    tn_jw_array_begin(c->w);
    tn_jw_string(c->w, c->b->cfg.node_name);
    tn_jw_array_end(c->w);
    return 1;
}

static int get_node_details(const call *c)
{
    char norm[TNI_NAME_MAX], self[TNI_NAME_MAX];
    const char *s = arg_string(c->args, "node");
    int i, me = s && !tni_name_normalize(s, norm, sizeof norm) &&
                !tni_name_normalize(c->b->cfg.node_name, self, sizeof self) &&
                !strcmp(norm, self);
    tn_jw_key(c->w, "subscribing");
    if (me) topic_list(c->b, c->w, TN_BRIDGE_IN, NULL); else tn_jw_raw(c->w, "[]", 2);
    tn_jw_key(c->w, "publishing");
    if (me) topic_list(c->b, c->w, TN_BRIDGE_OUT, NULL); else tn_jw_raw(c->w, "[]", 2);
    tn_jw_key(c->w, "services");
    tn_jw_array_begin(c->w);
    for (i = me ? 0 : c->b->nservice; i < c->b->nservice; i++)
        tn_jw_string(c->w, c->b->services[i].name);
    tn_jw_array_end(c->w);
    return 1;
}

/* the server's node publishes every output topic and subscribes to every input one */
static int get_publishers(const call *c)
{
    int pub = c->name[8] == 'p', i = named(c, "topic", 0);
    tn_jw_key(c->w, pub ? "publishers" : "subscribers");
    tn_jw_array_begin(c->w);
    if (i >= 0 && (c->b->topics[i].flags & (pub ? TN_BRIDGE_OUT : TN_BRIDGE_IN)))
        tn_jw_string(c->w, c->b->cfg.node_name);
    tn_jw_array_end(c->w);
    return 1;
}

/* a message type's fields, as roslibpy's get_message_details and roslibjs's getMessageDetails
 * ask for them */
static int get_message_details(const call *c)
{
    const char *s = arg_string(c->args, "type");
    if (!s || tni_message_details(c->w, s)) {
        snprintf(c->error, c->error_size, "message_details: unknown type '%.200s'", s ? s : "");
        return 0;
    }
    return 1;
}

static const struct rosapi_service {
    const char *name, *type;
    int (*run)(const call *c);
} rosapi[] = {
    {"/rosapi/topics", "rosapi/Topics", get_topics},
    {"/rosapi/topic_type", "rosapi/TopicType", get_topic_type},
    {"/rosapi/topics_for_type", "rosapi/TopicsForType", get_topics_for_type},
    {"/rosapi/topics_and_raw_types", "rosapi/TopicsAndRawTypes", NULL}, /* a whole reply */
    {"/rosapi/services", "rosapi/Services", get_services},
    {"/rosapi/service_type", "rosapi/ServiceType", get_service_type},
    {"/rosapi/get_time", "rosapi/GetTime", get_time},
    {"/rosapi/get_param", "rosapi/GetParam", get_param},
    {"/rosapi/get_param_names", "rosapi/GetParamNames", get_param_names},
    {"/rosapi/has_param", "rosapi/HasParam", has_param},
    {"/rosapi/set_param", "rosapi/SetParam", read_only},
    {"/rosapi/delete_param", "rosapi/DeleteParam", read_only},
    {"/rosapi/nodes", "rosapi/Nodes", get_nodes},
    {"/rosapi/node_details", "rosapi/NodeDetails", get_node_details},
    {"/rosapi/publishers", "rosapi/Publishers", get_publishers},
    {"/rosapi/subscribers", "rosapi/Subscribers", get_publishers},
    {"/rosapi/message_details", "rosapi/MessageDetails", get_message_details},
};
#define NROSAPI (sizeof rosapi / sizeof rosapi[0])
typedef char tni_rosapi_fits[NROSAPI <= TNI_MAX_SERVICES ? 1 : -1];

void tni_rosapi_register(tn_bridge *b)
{
    size_t i;
    /* into the bridge's empty table, at its start: the names are distinct and normalized, so
     * none needs the lookup tn_bridge_add_service does */
    for (i = 0; i < NROSAPI; i++) {
        snprintf(b->services[i].name, sizeof b->services[i].name, "%s", rosapi[i].name);
        snprintf(b->services[i].type, sizeof b->services[i].type, "%s", rosapi[i].type);
    }
    b->nservice = (int)NROSAPI;
}

int tni_rosapi_call(tn_bridge *b, const char *name, const tn_json *args, tn_jw *w, char *error,
                    size_t error_size, int *ok)
{
    call c;
    size_t i;
    if (strncmp(name, "/rosapi/", 8))
        return 0;
    c.b = b, c.name = name, c.args = args, c.w = w, c.error = error, c.error_size = error_size;
    for (i = 0; i < NROSAPI && strcmp(name, rosapi[i].name); i++)
        ;
    *ok = 1;
    if (i < NROSAPI && !rosapi[i].run) {
        topics_and_raw_types(b, w);
        return 1;
    }
    tn_jw_object_begin(w);
    if (i == NROSAPI) {
        *ok = 0;
        snprintf(error, error_size, "service not found");
    } else {
        *ok = rosapi[i].run(&c);
    }
    tn_jw_object_end(w);
    return 1;
}
