/* rosapi/message_details: the field tables of a message type and of every type it contains,
 * read from the full definition text (tn_bridge_typedef) as rosapi's objectutils lays them out:
 * per type its field names, field types (full names, array brackets dropped), array lengths
 * (-1 a single value, 0 a variable-length array, N a fixed one), example values, and constants.
 * roslibjs's getMessageDetails and roslibpy's get_message_details read this. */
#include "server.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_SECTIONS 16
#define SEPARATOR "================================================================================"

typedef struct section {
    char type[TNI_NAME_MAX]; /* pkg/Type */
    const char *text;        /* its field lines */
    size_t len;
} section;

static const char *const primitives[] = {
    "bool", "byte", "char", "int8", "uint8", "int16", "uint16", "int32", "uint32", "int64",
    "uint64", "float32", "float64", "string", "time", "duration", NULL};

static int is_primitive(const char *t)
{
    int i;
    for (i = 0; primitives[i]; i++)
        if (!strcmp(t, primitives[i]))
            return 1;
    return 0;
}

/* the full name of a field's type written inside package pkg (ROS 1 resolution rules) */
static void full_type(const char *t, size_t n, const char *owner, char *out, size_t size)
{
    const char *slash = strchr(owner, '/');
    snprintf(out, size, "%.*s", (int)n, t);
    if (is_primitive(out) || memchr(t, '/', n))
        return;
    if (!strcmp(out, "Header"))
        snprintf(out, size, "std_msgs/Header");
    else if (slash)
        snprintf(out, size, "%.*s/%.*s", (int)(slash - owner), owner, (int)n, t);
}

/* splits a definition into its main type and the "MSG: pkg/Type" sections after it */
static int split_sections(const char *type, const char *text, section *s)
{
    int n = 0;
    const char *p = text;
    snprintf(s[0].type, sizeof s[0].type, "%s", type);
    s[0].text = p;
    for (;;) {
        const char *sep = strstr(p, "\n" SEPARATOR "\n"), *name, *eol;
        s[n].len = (size_t)((sep ? sep + 1 : p + strlen(p)) - s[n].text);
        if (!sep || n + 1 >= MAX_SECTIONS)
            return n + 1;
        name = sep + 2 + strlen(SEPARATOR);
        eol = strchr(name, '\n');
        if (strncmp(name, "MSG: ", 5) || !eol)
            return n + 1;
        n++;
        snprintf(s[n].type, sizeof s[n].type, "%.*s", (int)(eol - name - 5), name + 5);
        s[n].text = p = eol + 1;
    }
}

static const char *example(const char *type, int arraylen)
{
    if (arraylen >= 0)
        return "[]";
    if (!strcmp(type, "float32") || !strcmp(type, "float64"))
        return "0.0";
    if (!strcmp(type, "bool"))
        return "False";
    if (!strcmp(type, "string"))
        return "";
    return is_primitive(type) && strcmp(type, "time") && strcmp(type, "duration") ? "0" : "{}";
}

typedef struct field {
    char type[TNI_NAME_MAX];
    char name[TNI_NAME_MAX];
    char value[TNI_NAME_MAX]; /* constants only */
    int arraylen;
    int constant;
} field;

/* one line "type name", "type[] name", "type[N] name" or "type NAME=value"; 0 if blank */
static int parse_line(const char *line, size_t n, const char *owner, field *f)
{
    const char *sp, *br, *name, *eq, *end = line + n;
    while (n && (line[n - 1] == ' ' || line[n - 1] == '\r'))
        end = line + --n;
    if (!n || line[0] == '#' || !(sp = memchr(line, ' ', n)))
        return 0;
    memset(f, 0, sizeof *f);
    br = memchr(line, '[', (size_t)(sp - line));
    f->arraylen = br ? (br[1] == ']' ? 0 : (int)strtol(br + 1, NULL, 10)) : -1;
    full_type(line, (size_t)((br ? br : sp) - line), owner, f->type, sizeof f->type);
    for (name = sp; name < end && *name == ' '; name++)
        ;
    eq = memchr(name, '=', (size_t)(end - name));
    f->constant = eq != NULL;
    snprintf(f->name, sizeof f->name, "%.*s", (int)((eq ? eq : end) - name), name);
    if (eq)
        snprintf(f->value, sizeof f->value, "%.*s", (int)(end - eq - 1), eq + 1);
    return 1;
}

/* the lines of a section as fields (constants apart) in the order written */
static int fields_of(const section *s, field *f, int max)
{
    const char *p = s->text, *end = s->text + s->len;
    int n = 0;
    while (p < end && n < max) {
        const char *eol = memchr(p, '\n', (size_t)(end - p));
        if (!eol)
            eol = end;
        n += parse_line(p, (size_t)(eol - p), s->type, &f[n]);
        p = eol + 1;
    }
    return n;
}

static void write_typedef(tn_jw *w, const char *type, const field *f, int n)
{
    static const char *const keys[] = {"fieldnames", "fieldtypes", "fieldarraylen", "examples",
                                       "constnames", "constvalues"};
    int k, i;
    tn_jw_object_begin(w);
    tn_jw_key(w, "type");
    tn_jw_string(w, type);
    for (k = 0; k < 6; k++) {
        tn_jw_key(w, keys[k]);
        tn_jw_array_begin(w);
        for (i = 0; i < n; i++) {
            if (f[i].constant != (k >= 4))
                continue;
            if (k == 0 || k == 4)
                tn_jw_string(w, f[i].name);
            else if (k == 1)
                tn_jw_string(w, f[i].type);
            else if (k == 2)
                tn_jw_int(w, f[i].arraylen);
            else if (k == 3)
                tn_jw_string(w, example(f[i].type, f[i].arraylen));
            else
                tn_jw_string(w, f[i].value);
        }
        tn_jw_array_end(w);
    }
    tn_jw_object_end(w);
}

int tni_message_details(tn_jw *w, const char *type)
{
    static const field secs[2] = {{"int32", "secs", "", -1, 0}, {"int32", "nsecs", "", -1, 0}};
    const char *text = tn_bridge_typedef(type);
    section s[MAX_SECTIONS];
    field f[64];
    int ns, i, j, uses_time = 0, uses_duration = 0;
    if (!text)
        return -1;
    ns = split_sections(type, text, s);
    tn_jw_key(w, "typedefs");
    tn_jw_array_begin(w);
    for (i = 0; i < ns; i++) {
        int n = fields_of(&s[i], f, 64);
        for (j = 0; j < n; j++) {
            uses_time |= !f[j].constant && !strcmp(f[j].type, "time");
            uses_duration |= !f[j].constant && !strcmp(f[j].type, "duration");
        }
        write_typedef(w, s[i].type, f, n);
    }
    /* rosapi lists the built-in time types too, as two int32 fields */
    if (uses_time)
        write_typedef(w, "time", secs, 2);
    if (uses_duration)
        write_typedef(w, "duration", secs, 2);
    tn_jw_array_end(w);
    return 0;
}
