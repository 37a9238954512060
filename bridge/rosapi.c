/* The rosapi pseudo-services, answered from the server's own tables. Every name is accepted
 * with and without its leading slash (normalized by the caller). */
#include "server.h"

#include <stdio.h>
#include <string.h>

static const char *const rosapi[][2] = {
    {"/rosapi/topics", "rosapi/Topics"},
    {"/rosapi/topic_type", "rosapi/TopicType"},
    {"/rosapi/topics_for_type", "rosapi/TopicsForType"},
    {"/rosapi/topics_and_raw_types", "rosapi/TopicsAndRawTypes"},
    {"/rosapi/services", "rosapi/Services"},
    {"/rosapi/service_type", "rosapi/ServiceType"},
    {"/rosapi/get_time", "rosapi/GetTime"},
    {"/rosapi/get_param", "rosapi/GetParam"},
    {"/rosapi/get_param_names", "rosapi/GetParamNames"},
    {"/rosapi/has_param", "rosapi/HasParam"},
    {"/rosapi/set_param", "rosapi/SetParam"},
    {"/rosapi/delete_param", "rosapi/DeleteParam"},
    {"/rosapi/nodes", "rosapi/Nodes"},
    {"/rosapi/node_details", "rosapi/NodeDetails"},
    {"/rosapi/publishers", "rosapi/Publishers"},
    {"/rosapi/subscribers", "rosapi/Subscribers"},
    {"/rosapi/message_details", "rosapi/MessageDetails"},
};

void tni_rosapi_register(tn_bridge *b)
{
    size_t i;
    for (i = 0; i < sizeof rosapi / sizeof rosapi[0]; i++)
        tn_bridge_add_service(b, rosapi[i][0], rosapi[i][1], NULL);
}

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

int tni_rosapi_call(tn_bridge *b, const char *name, const tn_json *args, tn_jw *w, char *error,
                    size_t error_size, int *ok)
{
    char norm[TNI_NAME_MAX];
    const char *s;
    int i;
    if (strncmp(name, "/rosapi/", 8))
        return 0;
    *ok = 1;
    if (!strcmp(name, "/rosapi/topics_and_raw_types")) {
        topics_and_raw_types(b, w);
        return 1;
    }
    tn_jw_object_begin(w);
    if (!strcmp(name, "/rosapi/topics")) {
        tn_jw_key(w, "topics");
        topic_list(b, w, 0, NULL);
        tn_jw_key(w, "types");
        tn_jw_array_begin(w);
        for (i = 0; i < b->ntopic; i++)
            tn_jw_string(w, b->topics[i].type);
        tn_jw_array_end(w);
    } else if (!strcmp(name, "/rosapi/topic_type")) {
        s = arg_string(args, "topic");
        i = s && !tni_name_normalize(s, norm, sizeof norm) ? tni_topic_find(b, norm) : -1;
        tn_jw_key(w, "type");
        tn_jw_string(w, i >= 0 ? b->topics[i].type : "");
    } else if (!strcmp(name, "/rosapi/topics_for_type")) {
        tn_jw_key(w, "topics");
        s = arg_string(args, "type");
        topic_list(b, w, 0, s ? s : "");
    } else if (!strcmp(name, "/rosapi/services")) {
        tn_jw_key(w, "services");
        tn_jw_array_begin(w);
        for (i = 0; i < b->nservice; i++)
            tn_jw_string(w, b->services[i].name);
        tn_jw_array_end(w);
    } else if (!strcmp(name, "/rosapi/service_type")) {
        s = arg_string(args, "service");
        i = s && !tni_name_normalize(s, norm, sizeof norm) ? tni_service_find(b, norm) : -1;
        tn_jw_key(w, "type");
        tn_jw_string(w, i >= 0 ? b->services[i].type : "");
    } else if (!strcmp(name, "/rosapi/get_time")) {
        tn_msg m;
        tn_msg_init(&m);
        tn_msg_time(&m, NULL, b->sim_time);
        tn_jw_key(w, "time");
        tn_jw_raw(w, (const char *)m.json.out.data, m.json.out.len);
        tn_msg_free(&m);
    } else if (!strcmp(name, "/rosapi/get_param")) {
        const tni_param *p = param_find(b, arg_string(args, "name"));
        const char *dflt = arg_string(args, "default");
        /* the value travels as JSON text inside a string */
        tn_jw_key(w, "value");
        tn_jw_string(w, p ? p->json : dflt && dflt[0] ? dflt : "null");
        tn_jw_key(w, "successful");
        tn_jw_bool(w, p != NULL);
        tn_jw_key(w, "reason");
        tn_jw_string(w, p ? "" : "parameter not set");
    } else if (!strcmp(name, "/rosapi/get_param_names")) {
        tn_jw_key(w, "names");
        tn_jw_array_begin(w);
        for (i = 0; i < b->nparam; i++)
            tn_jw_string(w, b->params[i].name);
        tn_jw_array_end(w);
    } else if (!strcmp(name, "/rosapi/has_param")) {
        tn_jw_key(w, "exists");
        tn_jw_bool(w, param_find(b, arg_string(args, "name")) != NULL);
    } else if (!strcmp(name, "/rosapi/set_param") || !strcmp(name, "/rosapi/delete_param")) {
        *ok = 0;
        snprintf(error, error_size, "parameters are read-only");
    } else if (!strcmp(name, "/rosapi/nodes")) {
        tn_jw_key(w, "nodes");
        tn_jw_array_begin(w);
        tn_jw_string(w, b->cfg.node_name);
        tn_jw_array_end(w);
    } else if (!strcmp(name, "/rosapi/node_details")) {
        s = arg_string(args, "node");
        i = s && !tni_name_normalize(s, norm, sizeof norm) &&
            !tni_name_normalize(b->cfg.node_name, norm + 128, 128) && !strcmp(norm, norm + 128);
        tn_jw_key(w, "subscribing");
        if (i) topic_list(b, w, TN_BRIDGE_IN, NULL); else tn_jw_raw(w, "[]", 2);
        tn_jw_key(w, "publishing");
        if (i) topic_list(b, w, TN_BRIDGE_OUT, NULL); else tn_jw_raw(w, "[]", 2);
        tn_jw_key(w, "services");
        tn_jw_array_begin(w);
        for (i = i ? 0 : b->nservice; i < b->nservice; i++)
            tn_jw_string(w, b->services[i].name);
        tn_jw_array_end(w);
    } else if (!strcmp(name, "/rosapi/message_details")) {
        s = arg_string(args, "type");
        if (!s || tni_message_details(w, s)) {
            *ok = 0;
            snprintf(error, error_size, "message_details: unknown type '%.200s'", s ? s : "");
        }
    } else if (!strcmp(name, "/rosapi/publishers") || !strcmp(name, "/rosapi/subscribers")) {
        int pub = name[8] == 'p';
        s = arg_string(args, "topic");
        i = s && !tni_name_normalize(s, norm, sizeof norm) ? tni_topic_find(b, norm) : -1;
        tn_jw_key(w, pub ? "publishers" : "subscribers");
        tn_jw_array_begin(w);
        if (i >= 0 && (b->topics[i].flags & (pub ? TN_BRIDGE_OUT : TN_BRIDGE_IN)))
            tn_jw_string(w, b->cfg.node_name);
        tn_jw_array_end(w);
    } else {
        *ok = 0;
        snprintf(error, error_size, "service not found");
    }
    tn_jw_object_end(w);
    return 1;
}
