/* Collada (.dae) mesh extents (mesh.h), streamed through expat (xml.h).
 *
 * What is read, from the COLLADA 1.4.1 and 1.5.0 specifications (Khronos Group): a
 * <geometry>'s vertex positions are the <float_array> of the <source> that its
 * <vertices><input semantic="POSITION" source="#..."/> names, read through that source's
 * <accessor> (count, stride, offset: the first three values of each stride are x, y, z); its
 * surface is its primitives (<triangles>, <polylist>, <polygons>, <lines>, strips, fans), whose
 * <p> lists name vertices at their VERTEX input's offset: only the vertices named count. A
 * <visual_scene> places a geometry with <node><instance_geometry url="#..."/>, each node's
 * <matrix>, <translate>, <rotate> and <scale> applied in their order, nested nodes inside their
 * parents. The document's <asset><unit meter="..."/> scales to metres, its <up_axis> (Y_UP by
 * default) turns to the URDF's Z up: Y_UP's (x, y, z) is (x, -z, y), X_UP's is (-y, -z, x).
 *
 * Two passes over the file, so that memory stays bounded whatever its length: the first
 * gathers the geometries, sources, scenes and node transforms (a few numbers each) and a bit
 * per vertex that a primitive names, the second reads the position arrays number by number
 * and folds each named vertex, placed by every instance of its geometry, into the box: no
 * array is held. */
#include "mesh.h"
#include "xml.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define MAX_DEPTH 512     /* elements nested in one another */
#define MAX_RECORDS 65536 /* geometries, sources, instances and scenes, each */
#define MAX_ID 255        /* characters of an id or a url */
#define MAX_TOKEN 63      /* characters of one number */
#define MAX_MARKS (64L << 20) /* bytes of the used-vertex bits of all the geometries */

/* the elements the reader follows; every other one is OTHER */
typedef enum kind {
    OTHER, COLLADA, ASSET, UNIT, UP_AXIS, GEOMETRY, MESH, SOURCE, FLOAT_ARRAY, ACCESSOR,
    VERTICES, INPUT, VISUAL_SCENE, NODE, MATRIX, TRANSLATE, ROTATE, SCALE, INSTANCE_GEOMETRY,
    SCENE, INSTANCE_VISUAL_SCENE, P, H, PH, PRIMITIVE, REFUSED
} kind;

typedef struct where {
    int line, column;
} where;

typedef struct geometry {
    char *id, *positions;  /* the POSITION source's url */
    where at, input_at;
    int is_mesh;           /* 0: a <convex_mesh>, <spline> or <brep> */
    int primitives;        /* its <triangles>, <polylist>, ... */
    unsigned char *used;   /* a bit per vertex that a primitive's <p> names */
    long used_bytes;
    int first, n;          /* its instances' maps in the second pass */
} geometry;

typedef struct source {
    char *id, *array_id, *accessor_url;
    int geometry;
    long array_count, count, stride, offset; /* count < 0: no accessor */
    long span;             /* stride * count, once checked */
    where at, array_at, accessor_at;
    int used;              /* the position source of an instanced geometry */
} source;

typedef struct instance {
    char *url;
    int scene, geometry;
    where at;
    double M[12];          /* the node's map to the document's frame, 3x4 row-major */
} instance;

typedef struct records {
    void *item;
    int n, cap;
} records;

typedef struct reader {
    const char *path;
    int pass;              /* 1: the layout, 2: the vertices */
    kind stack[MAX_DEPTH];
    int depth;
    /* the document */
    double meter;
    int up;                /* 0, 1, 2: X_UP, Y_UP, Z_UP */
    char up_text[16];
    int up_len;
    records geometries, sources, instances, scenes; /* scenes: char * ids */
    char *scene_url;
    int geometry, source, scene; /* the open ones, -1 outside */
    int ngeometry, nsource;      /* met so far in the second pass */
    /* the node stack: each open node's map, and whether a child came before a transform */
    double node[MAX_DEPTH][12];
    int node_placed[MAX_DEPTH];
    int nodes;
    /* the numbers of the open <matrix>, <translate>, <rotate>, <scale> or <float_array> */
    char token[MAX_TOKEN + 1];
    int token_len;
    where token_at, open_at; /* of the number being read, of its element */
    double value[16];
    int nvalue, want;
    long index;            /* of the next number in a position array or a <p> */
    /* the open primitive: its inputs per vertex, the VERTEX input's offset (-1: none), the
     * vertices its <p> may name; 1 while a <p> or <h> is read */
    int prim_inputs, prim_vertex, in_p;
    long prim_limit, marks, max_vertices;
    /* the second pass: the open position source, its maps, the vertex being read */
    const source *reading;
    const unsigned char *used;
    long used_bytes;
    const double *maps;
    int nmaps;
    double v[3];
    /* the result */
    double *maps_all;
    const double *scale, *R, *t;
    double *lo, *hi;
    long vertices;
} reader;

static const char *const kind_names[] = {
    "", "COLLADA", "asset", "unit", "up_axis", "geometry", "mesh", "source", "float_array",
    "accessor", "vertices", "input", "visual_scene", "node", "matrix", "translate", "rotate",
    "scale", "instance_geometry", "scene", "instance_visual_scene", "p", "h", "ph", NULL};

/* the elements whose <p> index the vertices: a mesh's surface */
static const char *const primitives[] = {"triangles", "polylist", "polygons", "lines",
                                         "linestrips", "tristrips", "trifans", NULL};

/* the elements whose meaning would change the geometry and that are not read */
static const char *const refused[] = {"lookat", "skew", "instance_node", "instance_controller",
                                      NULL};

static kind kind_of(const char *name)
{
    int k;
    for (k = 1; kind_names[k]; k++)
        if (strcmp(name, kind_names[k]) == 0)
            return (kind)k;
    for (k = 0; primitives[k]; k++)
        if (strcmp(name, primitives[k]) == 0)
            return PRIMITIVE;
    for (k = 0; refused[k]; k++)
        if (strcmp(name, refused[k]) == 0)
            return REFUSED;
    return OTHER;
}

static const char *attr_of(const char **attr, const char *name)
{
    int i;
    for (i = 0; attr[i]; i += 2)
        if (strcmp(attr[i], name) == 0)
            return attr[i + 1];
    return NULL;
}

static void *add_record(tni_xstream *s, records *r, size_t size)
{
    if (r->n == r->cap) {
        int cap = r->cap ? 2 * r->cap : 16;
        void *p;
        if (r->n >= MAX_RECORDS) {
            tni_xml_stream_fail(s, 0, 0, TN_ERR_PARSE, "more than %d geometries, sources, "
                                "scenes or instances", MAX_RECORDS);
            return NULL;
        }
        p = realloc(r->item, (size_t)cap * size);
        if (!p) {
            tni_xml_stream_fail(s, 0, 0, TN_ERR_NOMEM, "out of memory");
            return NULL;
        }
        r->item = p;
        r->cap = cap;
    }
    memset((char *)r->item + (size_t)r->n * size, 0, size);
    return (char *)r->item + (size_t)r->n++ * size;
}

/* a copy of an id or url (NULL stays NULL); 0 when it failed */
static int copy_id(tni_xstream *s, const char *text, char **out)
{
    size_t n;
    *out = NULL;
    if (!text)
        return 1;
    n = strlen(text);
    if (n > MAX_ID) {
        tni_xml_stream_fail(s, 0, 0, TN_ERR_PARSE, "an id or url longer than %d characters",
                            MAX_ID);
        return 0;
    }
    if (!(*out = malloc(n + 1))) {
        tni_xml_stream_fail(s, 0, 0, TN_ERR_NOMEM, "out of memory");
        return 0;
    }
    memcpy(*out, text, n + 1);
    return 1;
}

/* a whole number attribute, at least min; dflt when absent; 0 when it failed */
static int count_attr(tni_xstream *s, const char *name, const char **attr, long min, long dflt,
                      long *out)
{
    const char *text = attr_of(attr, name);
    char *end;
    if (!text) {
        *out = dflt;
        return 1;
    }
    *out = strtol(text, &end, 10);
    if (end == text || *end || *out < min || *out > 2147483647L) {
        tni_xml_stream_fail(s, 0, 0, TN_ERR_PARSE, "%s=\"%s\": expected a whole number of at "
                            "least %ld", name, text, min);
        return 0;
    }
    return 1;
}

/* ---- 3x4 maps, row-major: p' = A[0..2] . p + A[3], and so on ---- */

static void identity(double A[12])
{
    memset(A, 0, 12 * sizeof *A);
    A[0] = A[5] = A[10] = 1.0;
}

/* C = A B */
static void compose(const double A[12], const double B[12], double C[12])
{
    int i, j;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 4; j++)
            C[4 * i + j] = A[4 * i] * B[j] + A[4 * i + 1] * B[4 + j] + A[4 * i + 2] * B[8 + j];
        C[4 * i + 3] += A[4 * i + 3];
    }
}

/* the map of a finished <matrix>, <translate>, <rotate> or <scale>; 0 when it is not one */
static int transform_map(tni_xstream *s, const reader *r, kind k, double T[12])
{
    const double *v = r->value;
    identity(T);
    if (k == MATRIX) {
        memcpy(T, v, 12 * sizeof *T);
        if (v[12] != 0 || v[13] != 0 || v[14] != 0 || v[15] != 1) {
            tni_xml_stream_fail(s, r->open_at.line, r->open_at.column, TN_ERR_SCHEMA,
                                "a <matrix> whose last row is not 0 0 0 1 (a projection) "
                                "places no mesh");
            return 0;
        }
    } else if (k == TRANSLATE) {
        T[3] = v[0];
        T[7] = v[1];
        T[11] = v[2];
    } else if (k == SCALE) {
        T[0] = v[0];
        T[5] = v[1];
        T[10] = v[2];
    } else {
        /* about the unit axis (x, y, z) by the angle in degrees (Rodrigues' formula) */
        double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), x, y, z, c, sn, C;
        if (!(n > 0)) {
            tni_xml_stream_fail(s, r->open_at.line, r->open_at.column, TN_ERR_SCHEMA,
                                "a <rotate> about a zero axis");
            return 0;
        }
        x = v[0] / n;
        y = v[1] / n;
        z = v[2] / n;
        c = cos(v[3] * (3.14159265358979323846 / 180.0));
        sn = sin(v[3] * (3.14159265358979323846 / 180.0));
        C = 1 - c;
        T[0] = c + x * x * C;     T[1] = x * y * C - z * sn; T[2] = x * z * C + y * sn;
        T[4] = y * x * C + z * sn; T[5] = c + y * y * C;     T[6] = y * z * C - x * sn;
        T[8] = z * x * C - y * sn; T[9] = z * y * C + x * sn; T[10] = c + z * z * C;
    }
    return 1;
}

/* ---- numbers in text, cut anywhere by expat ---- */

static void fold_vertex(reader *r)
{
    int k, i;
    for (k = 0; k < r->nmaps; k++) {
        const double *A = r->maps + 12 * k;
        for (i = 0; i < 3; i++) {
            double p = A[4 * i] * r->v[0] + A[4 * i + 1] * r->v[1] + A[4 * i + 2] * r->v[2] +
                       A[4 * i + 3];
            if (p < r->lo[i])
                r->lo[i] = p;
            if (p > r->hi[i])
                r->hi[i] = p;
        }
    }
    r->vertices++;
}

/* a vertex that a <p> names: its bit in the geometry's set (grown as needed, within bounds) */
static void mark_vertex(tni_xstream *s, reader *r, double x)
{
    geometry *g = (geometry *)r->geometries.item + r->geometry;
    long j, byte;
    if (x != floor(x) || x < 0 || x >= (double)r->prim_limit) {
        tni_xml_stream_fail(s, r->token_at.line, r->token_at.column, TN_ERR_SCHEMA,
                            "vertex index %s: the mesh has %ld vertices", r->token,
                            r->prim_limit);
        return;
    }
    /* a vertex takes at least 6 bytes of the file ("0 0 0 "): the bits stay a small part of
     * the file's length, whatever the counts claim */
    if (x >= (double)r->max_vertices) {
        tni_xml_stream_fail(s, r->token_at.line, r->token_at.column, TN_ERR_SCHEMA,
                            "vertex index %s: the file is too short to hold that many "
                            "vertices", r->token);
        return;
    }
    j = (long)x; /* only now: an index past every long would not convert */
    byte = j >> 3;
    if (byte >= g->used_bytes) {
        long size = byte + 1 > 2 * g->used_bytes ? byte + 1 : 2 * g->used_bytes;
        unsigned char *p;
        if (r->marks + size - g->used_bytes > MAX_MARKS) {
            tni_xml_stream_fail(s, r->token_at.line, r->token_at.column, TN_ERR_PARSE,
                                "more than %ld vertices named by the file's primitives",
                                MAX_MARKS * 8);
            return;
        }
        if (!(p = realloc(g->used, (size_t)size))) {
            tni_xml_stream_fail(s, 0, 0, TN_ERR_NOMEM, "out of memory");
            return;
        }
        memset(p + g->used_bytes, 0, (size_t)(size - g->used_bytes));
        r->marks += size - g->used_bytes;
        g->used = p;
        g->used_bytes = size;
    }
    g->used[byte] |= (unsigned char)(1 << (j & 7));
}

static void take_number(tni_xstream *s, reader *r, double x)
{
    if (r->reading) {
        long i = r->index++ - r->reading->offset;
        if (i >= 0 && i < r->reading->span) {
            long c = i % r->reading->stride, j = i / r->reading->stride;
            if (c < 3)
                r->v[c] = x;
            if (c == 2 && j >> 3 < r->used_bytes && r->used[j >> 3] & 1 << (j & 7))
                fold_vertex(r);
        }
        return;
    }
    if (r->in_p) {
        if (r->index++ % r->prim_inputs == r->prim_vertex)
            mark_vertex(s, r, x);
        return;
    }
    if (r->nvalue == r->want) {
        tni_xml_stream_fail(s, r->token_at.line, r->token_at.column, TN_ERR_SCHEMA,
                            "<%s> holds more than %d numbers", kind_names[r->stack[r->depth - 1]],
                            r->want);
        return;
    }
    r->value[r->nvalue++] = x;
}

static void end_token(tni_xstream *s, reader *r)
{
    char *end;
    double x;
    if (r->token_len == 0)
        return;
    r->token[r->token_len] = '\0';
    r->token_len = 0;
    x = strtod(r->token, &end);
    /* xs:double's digits, signs, point and exponent (strtod alone would take hex and "inf");
     * an index's digits */
    if (end == r->token || *end || !isfinite(x) ||
        strspn(r->token, r->in_p ? "0123456789" : "0123456789+-.eE") != strlen(r->token)) {
        tni_xml_stream_fail(s, r->token_at.line, r->token_at.column, TN_ERR_PARSE,
                            r->in_p ? "'%s' is not a vertex index" : "'%s' is not a finite number",
                            r->token);
        return;
    }
    take_number(s, r, x);
}

static void numbers_text(tni_xstream *s, reader *r, const char *text, int len)
{
    where at;
    int i;
    tni_xml_stream_where(s, &at.line, &at.column);
    for (i = 0; i < len; i++) {
        char c = text[i];
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            end_token(s, r);
        } else {
            if (r->token_len == 0)
                r->token_at = at;
            if (r->token_len == MAX_TOKEN) {
                tni_xml_stream_fail(s, r->token_at.line, r->token_at.column, TN_ERR_PARSE,
                                    "a number longer than %d characters", MAX_TOKEN);
                return;
            }
            r->token[r->token_len++] = c;
        }
        if (c == '\n') {
            at.line++;
            at.column = 1;
        } else {
            at.column++;
        }
    }
}

/* ---- the callbacks ---- */

static int inside(const reader *r, kind parent)
{
    return r->depth >= 1 && r->stack[r->depth - 1] == parent;
}

static int find(const records *rec, size_t size, size_t offset, const char *url);

static void start_layout(tni_xstream *s, reader *r, kind k, const char *name,
                         const char **attr, where at)
{
    if (k == UNIT || k == UP_AXIS) {
        r->open_at = at;
        if (!inside(r, ASSET) || r->depth != 2) {
            if (inside(r, ASSET))
                tni_xml_stream_fail(s, 0, 0, TN_ERR_SCHEMA, "a <%s> below the document's own "
                                    "<asset> is not read (the file is taken in one unit and "
                                    "axis)", name);
            return;
        }
        if (k == UNIT) {
            const char *m = attr_of(attr, "meter");
            char *end;
            if (m) {
                r->meter = strtod(m, &end);
                if (end == m || *end || !isfinite(r->meter) || !(r->meter > 0))
                    tni_xml_stream_fail(s, 0, 0, TN_ERR_SCHEMA, "<unit meter=\"%s\">: expected "
                                        "a positive number of metres", m);
            }
        }
    } else if (k == GEOMETRY && r->depth >= 1) {
        geometry *g = add_record(s, &r->geometries, sizeof *g);
        if (!g || !copy_id(s, attr_of(attr, "id"), &g->id))
            return;
        g->at = at;
        r->geometry = r->geometries.n - 1;
    } else if (k == MESH && inside(r, GEOMETRY) && r->geometry >= 0) {
        ((geometry *)r->geometries.item)[r->geometry].is_mesh = 1;
    } else if (k == SOURCE && inside(r, MESH) && r->geometry >= 0) {
        source *c = add_record(s, &r->sources, sizeof *c);
        if (!c || !copy_id(s, attr_of(attr, "id"), &c->id))
            return;
        c->geometry = r->geometry;
        c->count = -1;
        c->at = at;
        r->source = r->sources.n - 1;
    } else if (k == FLOAT_ARRAY && inside(r, SOURCE) && r->source >= 0) {
        source *c = (source *)r->sources.item + r->source;
        if (c->array_at.line) {
            tni_xml_stream_fail(s, 0, 0, TN_ERR_SCHEMA, "a <source> with two "
                                "<float_array>s");
            return;
        }
        c->array_at = at;
        if (copy_id(s, attr_of(attr, "id"), &c->array_id))
            count_attr(s, "count", attr, 0, -1, &c->array_count);
        if (c->array_count < 0)
            tni_xml_stream_fail(s, 0, 0, TN_ERR_SCHEMA, "<float_array> needs a count");
    } else if (k == ACCESSOR && r->source >= 0 && r->depth >= 2 &&
               r->stack[r->depth - 2] == SOURCE) {
        source *c = (source *)r->sources.item + r->source;
        if (c->accessor_at.line) {
            tni_xml_stream_fail(s, 0, 0, TN_ERR_SCHEMA, "a <source> with two <accessor>s");
            return;
        }
        c->accessor_at = at;
        if (copy_id(s, attr_of(attr, "source"), &c->accessor_url) &&
            count_attr(s, "count", attr, 0, -1, &c->count) &&
            count_attr(s, "stride", attr, 1, 1, &c->stride) &&
            count_attr(s, "offset", attr, 0, 0, &c->offset) && c->count < 0)
            tni_xml_stream_fail(s, 0, 0, TN_ERR_SCHEMA, "<accessor> needs a count");
    } else if (k == INPUT && inside(r, VERTICES) && r->geometry >= 0) {
        geometry *g = (geometry *)r->geometries.item + r->geometry;
        const char *sem = attr_of(attr, "semantic");
        if (!sem || strcmp(sem, "POSITION") != 0)
            return;
        if (g->positions) {
            tni_xml_stream_fail(s, 0, 0, TN_ERR_SCHEMA, "<vertices> with two POSITION "
                                "inputs");
            return;
        }
        if (!copy_id(s, attr_of(attr, "source"), &g->positions))
            return;
        if (!g->positions)
            tni_xml_stream_fail(s, 0, 0, TN_ERR_SCHEMA, "<input semantic=\"POSITION\"> needs "
                                "a source");
        g->input_at = at;
    } else if (k == PRIMITIVE && inside(r, MESH) && r->geometry >= 0) {
        ((geometry *)r->geometries.item)[r->geometry].primitives++;
        r->prim_inputs = 0;
        r->prim_vertex = -1;
    } else if (k == INPUT && inside(r, PRIMITIVE) && r->geometry >= 0) {
        const char *sem = attr_of(attr, "semantic");
        long offset;
        if (!count_attr(s, "offset", attr, 0, 0, &offset))
            return;
        if (offset >= 1024) {
            tni_xml_stream_fail(s, 0, 0, TN_ERR_SCHEMA, "an input offset above 1023");
            return;
        }
        if (offset + 1 > r->prim_inputs)
            r->prim_inputs = (int)offset + 1;
        if (sem && strcmp(sem, "VERTEX") == 0)
            r->prim_vertex = (int)offset;
    } else if ((k == P || k == H) && r->geometry >= 0 &&
               (inside(r, PRIMITIVE) || (inside(r, PH) && r->stack[r->depth - 2] == PRIMITIVE))) {
        const geometry *g = (const geometry *)r->geometries.item + r->geometry;
        int c = find(&r->sources, sizeof(source), offsetof(source, id), g->positions);
        const source *src = c >= 0 ? (const source *)r->sources.item + c : NULL;
        if (r->prim_vertex < 0 || r->prim_vertex >= r->prim_inputs)
            return; /* no VERTEX input of this primitive's own (one outside a <mesh>) */
        if (!src || src->geometry != r->geometry) {
            tni_xml_stream_fail(s, 0, 0, TN_ERR_SCHEMA, "the <vertices> of this <mesh> name "
                                "no POSITION <source> before its primitives");
            return;
        }
        r->prim_limit = src->count >= 0 ? src->count : src->array_count / 3;
        r->in_p = 1;
        r->index = 0;
    } else if (k == VISUAL_SCENE) {
        char **id = add_record(s, &r->scenes, sizeof *id);
        if (id && copy_id(s, attr_of(attr, "id"), id))
            r->scene = r->scenes.n - 1;
    } else if (k == NODE && r->scene >= 0) {
        if (r->nodes > 0)
            r->node_placed[r->nodes - 1] = 1;
        if (r->nodes > 0)
            memcpy(r->node[r->nodes], r->node[r->nodes - 1], sizeof r->node[0]);
        else
            identity(r->node[0]);
        r->node_placed[r->nodes++] = 0;
    } else if ((k == MATRIX || k == TRANSLATE || k == ROTATE || k == SCALE) && inside(r, NODE) &&
               r->nodes > 0) {
        static const int counts[] = {16, 3, 4, 3};
        if (r->node_placed[r->nodes - 1]) {
            tni_xml_stream_fail(s, 0, 0, TN_ERR_SCHEMA, "a <%s> after the node's "
                                "instances or nodes (COLLADA puts transforms first)",
                                name);
            return;
        }
        r->want = counts[k - MATRIX];
        r->nvalue = 0;
        r->open_at = at;
    } else if (k == INSTANCE_GEOMETRY && inside(r, NODE) && r->nodes > 0) {
        instance *in = add_record(s, &r->instances, sizeof *in);
        r->node_placed[r->nodes - 1] = 1;
        if (!in || !copy_id(s, attr_of(attr, "url"), &in->url))
            return;
        if (!in->url) {
            tni_xml_stream_fail(s, 0, 0, TN_ERR_SCHEMA, "<instance_geometry> needs a "
                                "url");
            return;
        }
        in->scene = r->scene;
        in->at = at;
        memcpy(in->M, r->node[r->nodes - 1], sizeof in->M);
    } else if (k == REFUSED && r->scene >= 0) {
        tni_xml_stream_fail(s, 0, 0, TN_ERR_SCHEMA, "<%s> is not read (tentou places meshes "
                            "with <matrix>, <translate>, <rotate>, <scale> and nested <node>s)",
                            name);
    } else if (k == INSTANCE_VISUAL_SCENE && inside(r, SCENE)) {
        free(r->scene_url);
        copy_id(s, attr_of(attr, "url"), &r->scene_url);
    }
}

static void on_start(tni_xstream *s, void *user, const char *name, const char **attr)
{
    reader *r = user;
    kind k = kind_of(name);
    where at;
    tni_xml_stream_where(s, &at.line, &at.column);
    if (r->depth == 0 && k != COLLADA) {
        tni_xml_stream_fail(s, 0, 0, TN_ERR_SCHEMA, "expected <COLLADA>, found <%s>",
                            name);
        return;
    }
    if (r->depth == MAX_DEPTH) {
        tni_xml_stream_fail(s, 0, 0, TN_ERR_PARSE, "elements nested more than %d deep",
                            MAX_DEPTH);
        return;
    }
    if (r->pass == 1) {
        start_layout(s, r, k, name, attr, at);
    } else if (k == SOURCE && inside(r, MESH) && r->geometry >= 0) {
        r->source = r->nsource++; /* the same count as the first pass's records */
    } else if (k == GEOMETRY) {
        r->geometry = r->ngeometry++;
    } else if (k == FLOAT_ARRAY && inside(r, SOURCE) && r->source >= 0 &&
               r->source < r->sources.n) { /* the file may have changed between the passes */
        const source *c = (const source *)r->sources.item + r->source;
        const geometry *g = (const geometry *)r->geometries.item + c->geometry;
        if (c->used) {
            r->reading = c;
            r->used = g->used;
            r->used_bytes = g->used_bytes;
            r->maps = r->maps_all + 12 * g->first;
            r->nmaps = g->n;
            r->index = 0;
        }
    }
    r->stack[r->depth++] = k;
}

static void on_end(tni_xstream *s, void *user, const char *name)
{
    reader *r = user;
    kind k = r->stack[--r->depth];
    (void)name;
    if (r->want > 0 || r->reading || r->in_p)
        end_token(s, r);
    r->in_p = 0;
    if (k == FLOAT_ARRAY && r->reading) {
        if (r->index != r->reading->array_count)
            tni_xml_stream_fail(s, r->reading->array_at.line, r->reading->array_at.column,
                                TN_ERR_SCHEMA, "<float_array count=\"%ld\"> holds %ld numbers",
                                r->reading->array_count, r->index);
        r->reading = NULL;
    } else if (k == UP_AXIS && r->pass == 1 && r->depth == 2 && r->stack[1] == ASSET) {
        static const char *const axes[] = {"X_UP", "Y_UP", "Z_UP"};
        int a;
        r->up_text[r->up_len] = '\0';
        for (a = 0; a < 3 && strcmp(r->up_text, axes[a]) != 0; a++)
            ;
        if (a == 3) {
            tni_xml_stream_fail(s, r->open_at.line, r->open_at.column, TN_ERR_SCHEMA,
                                "<up_axis>%s</up_axis>: "
                                "expected X_UP, Y_UP or Z_UP", r->up_text);
            return;
        }
        r->up = a;
    } else if (r->want > 0 && (k == MATRIX || k == TRANSLATE || k == ROTATE || k == SCALE)) {
        double T[12], M[12];
        if (r->nvalue != r->want) {
            tni_xml_stream_fail(s, r->open_at.line, r->open_at.column, TN_ERR_SCHEMA,
                                "<%s> holds %d numbers, not %d",
                                kind_names[k], r->nvalue, r->want);
            return;
        }
        r->want = 0;
        if (!transform_map(s, r, k, T))
            return;
        compose(r->node[r->nodes - 1], T, M);
        memcpy(r->node[r->nodes - 1], M, sizeof M);
    } else if (k == NODE && r->nodes > 0 && r->scene >= 0) {
        r->nodes--;
    } else if (k == SOURCE && inside(r, MESH)) {
        r->source = -1;
    } else if (k == GEOMETRY) {
        r->geometry = -1;
    } else if (k == VISUAL_SCENE) {
        r->scene = -1;
    }
}

static void on_text(tni_xstream *s, void *user, const char *text, int len)
{
    reader *r = user;
    if (r->reading || r->want > 0 || r->in_p) {
        numbers_text(s, r, text, len);
    } else if (r->pass == 1 && r->depth == 3 && r->stack[1] == ASSET && r->stack[2] == UP_AXIS) {
        int i;
        for (i = 0; i < len; i++)
            if (text[i] != ' ' && text[i] != '\t' && text[i] != '\n' && text[i] != '\r') {
                if (r->up_len == (int)sizeof r->up_text - 1) {
                    tni_xml_stream_fail(s, r->open_at.line, r->open_at.column, TN_ERR_SCHEMA,
                                        "<up_axis>: expected X_UP, Y_UP or Z_UP");
                    return;
                }
                r->up_text[r->up_len++] = text[i];
            }
    }
}

/* ---- between the passes: which arrays to read, and their maps ---- */

static int find(const records *rec, size_t size, size_t offset, const char *url)
{
    int i;
    if (!url || url[0] != '#')
        return -1;
    for (i = 0; i < rec->n; i++) {
        const char *id = *(char *const *)((const char *)rec->item + (size_t)i * size + offset);
        if (id && strcmp(id, url + 1) == 0)
            return i;
    }
    return -1;
}

static tn_status at_error(const reader *r, where at, tn_error *err, const char *fmt,
                          const char *what)
{
    return tn_error_set(err, TN_ERR_SCHEMA, r->path, at.line, at.column, fmt, what);
}

static tn_status plan(reader *r, tn_error *err)
{
    geometry *gs = r->geometries.item;
    source *cs = r->sources.item;
    instance *is = r->instances.item;
    double F[12], U[12] = {0};
    int scene = 0, i, g, placed = 0;
    /* the scene shown: <scene>'s, else the only one */
    if (r->scene_url) {
        scene = find(&r->scenes, sizeof(char *), 0, r->scene_url);
        if (scene < 0)
            return tn_error_set(err, TN_ERR_SCHEMA, r->path, 0, 0, "<instance_visual_scene "
                                "url=\"%s\">: no such <visual_scene>", r->scene_url);
    } else if (r->scenes.n > 1) {
        return tn_error_set(err, TN_ERR_SCHEMA, r->path, 0, 0, "%d <visual_scene>s and no "
                            "<scene> to say which is shown", r->scenes.n);
    }
    /* F: the document's frame to the caller's, R diag(scale) meter U and t */
    if (r->up == 0) {
        U[1] = -1; U[6] = -1; U[8] = 1;
    } else if (r->up == 1) {
        U[0] = 1; U[6] = -1; U[9] = 1;
    } else {
        U[0] = 1; U[5] = 1; U[10] = 1;
    }
    for (i = 0; i < 3; i++) {
        int j;
        for (j = 0; j < 3; j++)
            F[4 * i + j] = r->meter * (r->R[3 * i] * r->scale[0] * U[j] +
                                       r->R[3 * i + 1] * r->scale[1] * U[4 + j] +
                                       r->R[3 * i + 2] * r->scale[2] * U[8 + j]);
        F[4 * i + 3] = r->t[i];
    }
    /* each instance's geometry; the maps in geometry order */
    for (i = 0; i < r->instances.n; i++) {
        if (is[i].scene != scene)
            continue;
        is[i].geometry = g = find(&r->geometries, sizeof *gs, offsetof(geometry, id), is[i].url);
        if (g < 0)
            return at_error(r, is[i].at, err, "<instance_geometry url=\"%s\">: no such "
                            "<geometry> in the file", is[i].url);
        gs[g].n++;
        placed++;
    }
    if (placed == 0)
        return tn_error_set(err, TN_ERR_SCHEMA, r->path, 0, 0, "no <instance_geometry> in the "
                            "<visual_scene>: the file places no mesh");
    if (!(r->maps_all = malloc(sizeof(double) * 12 * (size_t)placed)))
        return tn_error_set(err, TN_ERR_NOMEM, r->path, 0, 0, "out of memory");
    for (g = 0, placed = 0; g < r->geometries.n; g++) {
        gs[g].first = placed;
        placed += gs[g].n;
        gs[g].n = 0;
    }
    for (i = 0; i < r->instances.n; i++)
        if (is[i].scene == scene) {
            geometry *gi = &gs[is[i].geometry];
            compose(F, is[i].M, r->maps_all + 12 * (gi->first + gi->n++));
        }
    /* each placed geometry's position array */
    for (g = 0; g < r->geometries.n; g++) {
        source *c;
        int k;
        if (gs[g].n == 0 || (gs[g].is_mesh && gs[g].primitives == 0))
            continue; /* unplaced, or an empty mesh (exporters write them): no surface */
        if (!gs[g].is_mesh)
            return at_error(r, gs[g].at, err, "geometry '%s' is not a <mesh> (a <convex_mesh>, "
                            "<spline> or <brep> is not read)", gs[g].id);
        if (!gs[g].positions)
            return at_error(r, gs[g].at, err, "geometry '%s' has no <vertices> with a "
                            "POSITION input", gs[g].id);
        k = find(&r->sources, sizeof *cs, offsetof(source, id), gs[g].positions);
        if (k < 0 || cs[k].geometry != g)
            return at_error(r, gs[g].input_at, err, "POSITION source '%s': no such <source> in "
                            "its <mesh>", gs[g].positions);
        c = &cs[k];
        if (!c->array_at.line)
            return at_error(r, c->at, err, "source '%s' has no <float_array>", c->id);
        if (c->count < 0) { /* no accessor: x, y, z triples */
            c->count = c->array_count / 3;
            c->stride = 3;
            c->offset = 0;
        } else if (!c->accessor_url || !c->array_id || c->accessor_url[0] != '#' ||
                   strcmp(c->accessor_url + 1, c->array_id) != 0) {
            return at_error(r, c->accessor_at, err, "the <accessor> of source '%s' reads an "
                            "array other than its own <float_array>", c->id);
        }
        if (c->stride < 3 || c->stride > 1024 ||
            (double)c->offset + (double)c->stride * (double)c->count > (double)c->array_count)
            return at_error(r, c->accessor_at, err, "the <accessor> of source '%s' needs a "
                            "stride from 3 to 1024 and its count's values in the array", c->id);
        c->span = c->stride * c->count;
        c->used = 1;
    }
    return TN_OK;
}

static void free_records(reader *r)
{
    int i;
    for (i = 0; i < r->geometries.n; i++) {
        free(((geometry *)r->geometries.item)[i].id);
        free(((geometry *)r->geometries.item)[i].positions);
        free(((geometry *)r->geometries.item)[i].used);
    }
    for (i = 0; i < r->sources.n; i++) {
        source *c = (source *)r->sources.item + i;
        free(c->id);
        free(c->array_id);
        free(c->accessor_url);
    }
    for (i = 0; i < r->instances.n; i++)
        free(((instance *)r->instances.item)[i].url);
    for (i = 0; i < r->scenes.n; i++)
        free(((char **)r->scenes.item)[i]);
    free(r->geometries.item);
    free(r->sources.item);
    free(r->instances.item);
    free(r->scenes.item);
    free(r->scene_url);
    free(r->maps_all);
}

static void start_pass(reader *r, int pass)
{
    r->pass = pass;
    r->depth = 0;
    r->geometry = r->source = r->scene = -1;
    r->ngeometry = r->nsource = 0;
    r->in_p = 0;
    r->nodes = 0;
    r->want = 0;
    r->token_len = 0;
    r->reading = NULL;
}

tn_status tni_collada_bounds(const char *path, const double scale[3], const double R[9],
                             const double t[3], double lo[3], double hi[3], tn_error *err)
{
    static const tni_xcallbacks cb = {on_start, on_end, on_text};
    reader *r = calloc(1, sizeof *r);
    struct stat st_file;
    tn_status st;
    if (!r)
        return tn_error_set(err, TN_ERR_NOMEM, path, 0, 0, "out of memory");
    r->path = path;
    r->max_vertices = stat(path, &st_file) == 0 ? (long)(st_file.st_size / 6) : 0;
    r->meter = 1.0;
    r->up = 1; /* Y_UP, COLLADA's default */
    r->scale = scale;
    r->R = R;
    r->t = t;
    r->lo = lo;
    r->hi = hi;
    start_pass(r, 1);
    st = tni_xml_stream(path, &cb, r, err);
    if (st == TN_OK)
        st = plan(r, err);
    if (st == TN_OK) {
        start_pass(r, 2);
        st = tni_xml_stream(path, &cb, r, err);
    }
    if (st == TN_OK && r->vertices == 0)
        st = tn_error_set(err, TN_ERR_PARSE, path, 0, 0, "the mesh has no vertices");
    free_records(r);
    free(r);
    return st;
}
