/* The rosbridge v2 operations a client may send, one complete JSON text at a time (or in
 * fragment ops). A bad message is answered (a status frame at the client's level, error by
 * default as rosbridge does; a failed service_response for a call) and never closes the
 * connection. */
#include "server.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int level_of(const char *s)
{
    if (!s) return -1;
    if (!strcmp(s, "none")) return TNI_LEVEL_NONE;
    if (!strcmp(s, "error")) return TNI_LEVEL_ERROR;
    if (!strcmp(s, "warning")) return TNI_LEVEL_WARNING;
    if (!strcmp(s, "info")) return TNI_LEVEL_INFO;
    return -1;
}

/* Ends the reply being written in b->reply with the request's id (if it had one) and sends it. */
static void send_reply(tn_bridge *b, tni_client *c, const tn_json *id)
{
    tn_jw *w = &b->reply;
    if (id) {
        tn_jw_key(w, "id");
        tn_jw_value(w, id);
    }
    tn_jw_object_end(w);
    if (!w->out.failed)
        tni_send_text(b, c, w->out.data, w->out.len);
}

void tni_rb_status(tn_bridge *b, tni_client *c, int level, const char *msg, const tn_json *id)
{
    static const char *const names[] = {"none", "error", "warning", "info"};
    tn_jw *w = &b->reply;
    if (level > c->level || level <= TNI_LEVEL_NONE)
        return;
    tn_jw_reset(w);
    tn_jw_object_begin(w);
    tn_jw_key(w, "op");
    tn_jw_string(w, "status");
    tn_jw_key(w, "level");
    tn_jw_string(w, names[level]);
    tn_jw_key(w, "msg");
    tn_jw_string(w, msg);
    send_reply(b, c, id);
}

/* a bad message: counted, and reported at the client's level */
static void bad(tn_bridge *b, tni_client *c, const tn_json *id, const char *fmt, const char *arg)
{
    char msg[1024];
    snprintf(msg, sizeof msg, fmt, arg ? arg : "");
    b->stats.bad_messages++;
    tni_rb_status(b, c, TNI_LEVEL_ERROR, msg, id);
}

/* a string field bounded to TNI_NAME_MAX, or NULL */
static const char *name_field(const tn_json *msg, const char *key)
{
    const tn_json *v = tn_json_get(msg, key);
    return v && v->type == TN_JSON_STRING && v->len < TNI_NAME_MAX && v->len > 0 ? v->str : NULL;
}

static void id_text(const tn_json *id, char *out)
{
    size_t n;
    out[0] = 0;
    if (!id)
        return;
    n = id->src_end - id->src_begin;
    (void)n; /* the id's JSON text is re-encoded; its length was bounded by the caller */
    {
        tn_jw w;
        tn_jw_init(&w);
        tn_jw_value(&w, id);
        if (!w.out.failed && w.out.len < TNI_NAME_MAX)
            memcpy(out, w.out.data, w.out.len + 1);
        tn_jw_free(&w);
    }
}

/* a topic entry for a name a client uses: registered, or created as a relay when the client
 * gives a type */
static int topic_for(tn_bridge *b, const char *norm, const char *type)
{
    int t = tni_topic_find(b, norm);
    if (t >= 0 || !type || b->ntopic >= TNI_MAX_TOPICS)
        return t;
    t = b->ntopic++;
    memset(&b->topics[t], 0, sizeof b->topics[t]);
    snprintf(b->topics[t].name, TNI_NAME_MAX, "%s", norm);
    snprintf(b->topics[t].type, TNI_NAME_MAX, "%s", type);
    b->topics[t].typedef_text = tn_bridge_typedef(type);
    b->topics[t].relay = 1;
    b->raw_types.len = 0;
    return t;
}

static void op_subscribe(tn_bridge *b, tni_client *c, const tn_json *msg, const tn_json *id)
{
    const char *topic = name_field(msg, "topic"), *type = name_field(msg, "type");
    const char *comp = tn_json_string(tn_json_get(msg, "compression"));
    char norm[TNI_NAME_MAX], idt[TNI_NAME_MAX];
    double thr = 0, ql = 0;
    int t, j;
    tni_sub *s;
    if (!topic || tni_name_normalize(topic, norm, sizeof norm)) {
        bad(b, c, id, "subscribe: no valid 'topic'%s", NULL);
        return;
    }
    t = topic_for(b, norm, type);
    if (t < 0) {
        bad(b, c, id, "subscribe: unknown topic %s (give a 'type' to wait for it)", topic);
        return;
    }
    if (type && strcmp(type, b->topics[t].type)) {
        char why[TNI_NAME_MAX * 2 + 64];
        snprintf(why, sizeof why, "subscribe: %s has type %s, not %s", norm, b->topics[t].type,
                 type);
        bad(b, c, id, "%s", why);
        return;
    }
    if (tn_json_get(msg, "throttle_rate") &&
        (!tn_json_number(tn_json_get(msg, "throttle_rate"), &thr) || !(thr >= 0 && thr < 1e9))) {
        bad(b, c, id, "subscribe: bad throttle_rate%s", NULL);
        return;
    }
    if (tn_json_get(msg, "queue_length") &&
        (!tn_json_number(tn_json_get(msg, "queue_length"), &ql) || !(ql >= 0 && ql < 1e6))) {
        bad(b, c, id, "subscribe: bad queue_length%s", NULL);
        return;
    }
    id_text(id, idt);
    /* the same (topic, id) again replaces the old subscription */
    for (j = 0; j < c->nsub; j++)
        if (c->subs[j].topic == t && !strcmp(c->subs[j].id, idt))
            break;
    if (j == c->nsub) {
        if (c->nsub >= TNI_MAX_SUBS) {
            bad(b, c, id, "subscribe: too many subscriptions on this connection%s", NULL);
            return;
        }
        if (c->nsub == c->subcap) {
            int cap = c->subcap ? 2 * c->subcap : 4;
            tni_sub *grown = realloc(c->subs, (size_t)cap * sizeof *grown);
            if (!grown) {
                bad(b, c, id, "subscribe: out of memory%s", NULL);
                return;
            }
            c->subs = grown;
            c->subcap = cap;
        }
        c->nsub++;
    }
    s = &c->subs[j];
    memset(s, 0, sizeof *s);
    s->serial = ++b->sub_serial ? b->sub_serial : ++b->sub_serial;
    s->topic = t;
    snprintf(s->spelling, sizeof s->spelling, "%s", topic);
    memcpy(s->id, idt, sizeof s->id);
    s->throttle = thr * 1e-3;
    s->queue_length = (int)ql;
    if (!comp || !strcmp(comp, "none") || !strcmp(comp, "png"))
        s->compression = TNI_COMP_NONE;
    else if (!strcmp(comp, "cbor"))
        s->compression = TNI_COMP_CBOR;
    else if (!strcmp(comp, "cbor-raw"))
        s->compression = TNI_COMP_CBOR_RAW;
    else {
        c->nsub--;
        bad(b, c, id, "subscribe: unknown compression '%s'", comp);
        return;
    }
    if (b->topics[t].has_latched) {
        tni_topic *tp = &b->topics[t];
        tni_frame *f = tni_publish_frame(s->spelling, s->compression, &tp->latched_json,
                                         &tp->latched_cbor, &tp->latched_raw, tp->latched_stamp,
                                         1);
        if (f) {
            tni_enqueue(b, c, f, s);
            tni_frame_unref(f);
        }
    }
}

static void op_unsubscribe(tn_bridge *b, tni_client *c, const tn_json *msg, const tn_json *id)
{
    const char *topic = name_field(msg, "topic");
    char norm[TNI_NAME_MAX], idt[TNI_NAME_MAX];
    int t, j;
    if (!topic || tni_name_normalize(topic, norm, sizeof norm)) {
        bad(b, c, id, "unsubscribe: no valid 'topic'%s", NULL);
        return;
    }
    t = tni_topic_find(b, norm);
    id_text(id, idt);
    for (j = 0; j < c->nsub;) {
        if (c->subs[j].topic == t && (!id || !strcmp(c->subs[j].id, idt))) {
            memmove(&c->subs[j], &c->subs[j + 1], (size_t)(c->nsub - j - 1) * sizeof c->subs[0]);
            c->nsub--;
        } else {
            j++;
        }
    }
}

static void op_advertise(tn_bridge *b, tni_client *c, const tn_json *msg, const tn_json *id)
{
    const char *topic = name_field(msg, "topic"), *type = name_field(msg, "type");
    char norm[TNI_NAME_MAX];
    int t;
    if (!topic || !type || tni_name_normalize(topic, norm, sizeof norm)) {
        bad(b, c, id, "advertise: needs 'topic' and 'type'%s", NULL);
        return;
    }
    t = topic_for(b, norm, type);
    if (t < 0)
        bad(b, c, id, "advertise: too many topics%s", NULL);
    else if (strcmp(b->topics[t].type, type))
        bad(b, c, id, "advertise: %s has another type", norm);
}

static void op_publish(tn_bridge *b, tni_client *c, const tn_json *msg, const tn_json *id)
{
    const char *topic = name_field(msg, "topic");
    const tn_json *m = tn_json_get(msg, "msg");
    char norm[TNI_NAME_MAX], why[256];
    int t, i, j;
    tni_topic *tp;
    if (!topic || tni_name_normalize(topic, norm, sizeof norm) || !m ||
        m->type != TN_JSON_OBJECT) {
        bad(b, c, id, "publish: needs 'topic' and an object 'msg'%s", NULL);
        return;
    }
    t = tni_topic_find(b, norm);
    if (t < 0) {
        bad(b, c, id, "publish: unknown topic %s (advertise it first)", norm);
        return;
    }
    tp = &b->topics[t];
    if (tp->flags & TN_BRIDGE_IN) {
        why[0] = 0;
        if (!b->cfg.on_publish || b->cfg.on_publish(b->cfg.user, norm, m, why, sizeof why)) {
            b->stats.bad_messages++;
            tni_rb_status(b, c, TNI_LEVEL_ERROR, why[0] ? why : "publish: rejected", id);
        }
        return;
    }
    if (tp->flags & TN_BRIDGE_OUT) {
        bad(b, c, id, "publish: %s is published by the simulation", norm);
        return;
    }
    /* a relay topic: pass the message on to its subscribers (JSON and CBOR only) */
    {
        tn_jw w;
        tn_bytes cb = {0}, none = {0};
        tn_jw_init(&w);
        tn_jw_value(&w, m);
        tni_cbor_value(&cb, m);
        for (i = 0; i < b->nused; i++) {
            tni_client *o = &b->clients[i];
            for (j = 0; o->state == TNI_C_OPEN && j < o->nsub; j++) {
                tni_sub *s = &o->subs[j];
                tni_frame *f;
                if (s->topic != t || s->compression == TNI_COMP_CBOR_RAW)
                    continue;
                f = tni_publish_frame(s->spelling, s->compression, &w.out, &cb, &none, 0, 0);
                if (f) {
                    tni_enqueue(b, o, f, s);
                    tni_frame_unref(f);
                }
            }
        }
        tn_jw_free(&w);
        tn_bytes_free(&cb);
    }
}

static void respond(tn_bridge *b, tni_client *c, const char *spelling, int ok,
                    const tn_jw *values, const char *error, const tn_json *id)
{
    tn_jw *w = &b->reply;
    tn_jw_reset(w);
    tn_jw_object_begin(w);
    tn_jw_key(w, "op");
    tn_jw_string(w, "service_response");
    tn_jw_key(w, "service");
    tn_jw_string(w, spelling);
    tn_jw_key(w, "result");
    tn_jw_bool(w, ok);
    tn_jw_key(w, "values"); /* always present: roslibpy needs it */
    if (!ok)
        tn_jw_string(w, error);
    else if (values && values->out.len && !values->failed && values->depth == 0)
        tn_jw_raw(w, (const char *)values->out.data, values->out.len);
    else
        tn_jw_raw(w, "{}", 2);
    send_reply(b, c, id);
}

static void op_call_service(tn_bridge *b, tni_client *c, const tn_json *msg, const tn_json *id)
{
    const char *svc = name_field(msg, "service");
    const tn_json *args = tn_json_get(msg, "args");
    tn_json empty;
    char norm[TNI_NAME_MAX], error[512];
    int ok = 0;
    if (!svc || tni_name_normalize(svc, norm, sizeof norm)) {
        bad(b, c, id, "call_service: no valid 'service'%s", NULL);
        respond(b, c, svc ? svc : "", 0, NULL, "call_service: no valid 'service'", id);
        return;
    }
    /* args: an object; the spec's list of one object; or nothing */
    if (args && args->type == TN_JSON_ARRAY && args->len == 1 &&
        args->child->type == TN_JSON_OBJECT)
        args = args->child;
    if (!args || (args->type == TN_JSON_ARRAY && args->len == 0) || args->type == TN_JSON_NULL) {
        memset(&empty, 0, sizeof empty);
        empty.type = TN_JSON_OBJECT;
        args = &empty;
    }
    if (args->type != TN_JSON_OBJECT) {
        b->stats.bad_messages++;
        respond(b, c, svc, 0, NULL, "call_service: 'args' must be an object", id);
        return;
    }
    error[0] = 0;
    tn_jw_reset(&b->values);
    if (tni_rosapi_call(b, norm, args, &b->values, error, sizeof error, &ok)) {
        /* answered by rosapi */
    } else if (tni_service_find(b, norm) >= 0 && b->cfg.on_service) {
        ok = b->cfg.on_service(b->cfg.user, norm, args, &b->values, error, sizeof error);
        if (c->state != TNI_C_OPEN)
            return;
    } else {
        snprintf(error, sizeof error, "service not found");
        ok = 0;
    }
    if (!ok) {
        b->stats.bad_messages++;
        if (!error[0])
            snprintf(error, sizeof error, "%s failed", norm);
    }
    respond(b, c, svc, ok, &b->values, error, id);
}

#define MAX_FRAGMENTS 1024 /* fragments of one message */

static void frag_drop(tni_client *c)
{
    c->frag.len = 0;
    c->frag_id[0] = 0;
    c->frag_next = c->frag_total = 0;
}

/* A message sent in pieces: {"op":"fragment","id":ID,"data":TEXT,"num":N,"total":T}. The pieces
 * of one id arrive in order, num 0 first; the last completes the message, which is then handled
 * as if it had come whole (itself no fragment). Bounded: T <= 1024, the text <= max_message. */
static void op_fragment(tn_bridge *b, tni_client *c, const tn_json *msg, const tn_json *id)
{
    const tn_json *data = tn_json_get(msg, "data");
    double num = -1, total = -1;
    char idt[TNI_NAME_MAX];
    if (c->in_fragment) {
        bad(b, c, id, "fragment: a fragment inside a reassembled message%s", NULL);
        return;
    }
    if (!id || !data || data->type != TN_JSON_STRING ||
        !tn_json_number(tn_json_get(msg, "num"), &num) ||
        !tn_json_number(tn_json_get(msg, "total"), &total) ||
        !(total >= 1 && total <= MAX_FRAGMENTS) || !(num >= 0 && num < total) ||
        num != (int)num || total != (int)total) { /* in range before any cast to int */
        bad(b, c, id, "fragment: needs 'id', a string 'data' and whole 'num' < 'total' <= 1024%s",
            NULL);
        return;
    }
    id_text(id, idt);
    if (num == 0) {
        frag_drop(c);
        memcpy(c->frag_id, idt, sizeof idt);
        c->frag_total = (int)total;
    } else if (strcmp(idt, c->frag_id) || (int)num != c->frag_next || (int)total != c->frag_total) {
        frag_drop(c);
        bad(b, c, id, "fragment: out of order or of another message; the message is dropped%s",
            NULL);
        return;
    }
    if (c->frag.len + data->len > b->cfg.max_message) {
        frag_drop(c);
        bad(b, c, id, "fragment: the message is larger than the server's limit%s", NULL);
        return;
    }
    tn_bytes_put(&c->frag, data->str, data->len);
    c->frag_next = (int)num + 1;
    if (c->frag.failed) {
        tn_bytes_free(&c->frag);
        frag_drop(c);
        bad(b, c, id, "fragment: out of memory%s", NULL);
        return;
    }
    if (c->frag_next == c->frag_total) {
        tn_bytes whole = c->frag;
        memset(&c->frag, 0, sizeof c->frag);
        frag_drop(c);
        c->in_fragment = 1;
        tni_rb_message(b, c, (const char *)whole.data, whole.len);
        c->in_fragment = 0;
        tn_bytes_free(&whole);
    }
}

void tni_rb_message(tn_bridge *b, tni_client *c, const char *text, size_t n)
{
    tn_json_doc doc;
    tn_error err;
    const tn_json *id;
    const char *op;
    tn_error_clear(&err);
    if (tn_json_parse(&doc, text, n, TN_JSON_MAX_DEPTH, &err) != TN_OK) {
        b->stats.bad_messages++;
        tni_rb_status(b, c, TNI_LEVEL_ERROR, err.message, NULL);
        return;
    }
    if (doc.root->type != TN_JSON_OBJECT) {
        bad(b, c, NULL, "a message must be a JSON object%s", NULL);
        goto done;
    }
    id = tn_json_get(doc.root, "id");
    if (id && ((id->type != TN_JSON_STRING && id->type != TN_JSON_NUMBER) ||
               id->src_end - id->src_begin >= TNI_NAME_MAX - 2)) {
        bad(b, c, NULL, "'id' must be a string or number of at most 253 bytes%s", NULL);
        goto done;
    }
    op = tn_json_string(tn_json_get(doc.root, "op"));
    if (!op)
        bad(b, c, id, "a message needs an 'op'%s", NULL);
    else if (!strcmp(op, "subscribe"))
        op_subscribe(b, c, doc.root, id);
    else if (!strcmp(op, "unsubscribe"))
        op_unsubscribe(b, c, doc.root, id);
    else if (!strcmp(op, "advertise"))
        op_advertise(b, c, doc.root, id);
    else if (!strcmp(op, "unadvertise"))
        ; /* client topics stay known; nothing is kept per advertiser */
    else if (!strcmp(op, "publish"))
        op_publish(b, c, doc.root, id);
    else if (!strcmp(op, "call_service"))
        op_call_service(b, c, doc.root, id);
    else if (!strcmp(op, "set_level")) {
        int lv = level_of(tn_json_string(tn_json_get(doc.root, "level")));
        if (lv < 0)
            bad(b, c, id, "set_level: level must be none, error, warning or info%s", NULL);
        else
            c->level = lv;
    } else if (!strcmp(op, "fragment"))
        op_fragment(b, c, doc.root, id);
    else if (!strcmp(op, "auth"))
        ; /* loopback needs none; accepted and ignored */
    else
        bad(b, c, id, "unsupported op '%s'", op);
done:
    tn_json_doc_free(&doc);
}
