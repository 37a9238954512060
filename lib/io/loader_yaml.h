/* A small YAML layer for the loaders (internal, tni_ prefix, never installed).
 *
 * A file is parsed once by libyaml into a tree of nodes -- mappings, sequences and scalars --
 * each keeping the 1-based line and column where it starts (and, for a mapping member, where
 * its key starts). Typed getters then read the tree and report schema errors at the exact node,
 * GCC style: "file:line:col: error: expected a number for 'mass'". Every loader of the library
 * (body, range table, and later scenario, keyframe and GA settings files) reads its file this way.
 *
 * Only lib/loader*.c may include this header (the build's layering check looks for the name).
 *
 * Typical use:
 *
 *     tni_yfile f;
 *     static const char *const keys[] = {"name", "mass", NULL};
 *     double mass;
 *     if (tni_yaml_load(&f, path, err)) return err->code;            // TN_ERR_IO / TN_ERR_PARSE
 *     if (tni_yaml_map(&f, f.root, keys, err) ||                      // unknown keys rejected
 *         tni_yaml_key_number(&f, f.root, "mass", 1, &mass, err)) {   // required, finite
 *         tni_yaml_free(&f);
 *         return err->code;                                           // TN_ERR_SCHEMA
 *     }
 *     tni_yaml_free(&f);
 *
 * Conventions: every function returning tn_status returns TN_OK (0) or the code it wrote into
 * err (err may be NULL). Nodes and their text belong to the tni_yfile and live until
 * tni_yaml_free; getters never allocate. Scalars are kept as text: a number is a plain
 * (unquoted) scalar that strtod reads entirely and that is finite; anything quoted is a string.
 * Anchors and aliases, tags and more than one document per file are rejected. */
#ifndef TENTOU_LOADER_YAML_H
#define TENTOU_LOADER_YAML_H

#include "tentou/base.h"

#define TNI_YAML_MAX_DEPTH 64    /* deepest nesting of collections accepted */
#define TNI_YAML_MAX_KEYS 65536  /* members of one mapping accepted (real files have tens) */

typedef enum tni_ykind { TNI_YSCALAR = 1, TNI_YSEQ = 2, TNI_YMAP = 3 } tni_ykind;

typedef struct tni_ynode tni_ynode;
struct tni_ynode {
    tni_ykind kind;
    int line, column;         /* where the node starts (1-based) */
    const char *text;         /* scalar: its text (NUL-terminated); "" for collections */
    int quoted;               /* scalar: 1 when written quoted or as a block literal */
    const char *key;          /* mapping member: its key; NULL for items and the root */
    int key_line, key_column; /* mapping member: where its key starts (1-based) */
    int n;                    /* collection: number of children (mapping: members) */
    tni_ynode *child;         /* collection: first child, in file order */
    tni_ynode *next;          /* next sibling in the parent collection */
    const tni_ynode *parent;  /* enclosing collection; NULL for the root */
};

struct tni_yblock;

/* A parsed file; owns all of its nodes. */
typedef struct tni_yfile {
    char path[256];           /* the file name used in error reports */
    tni_ynode *root;          /* the document's top node, never NULL after a successful load */
    struct tni_yblock *mem;   /* every allocation of the tree (private) */
} tni_yfile;

/* ---- loading ---- */

/* Reads and parses path into f. Errors: TN_ERR_IO (cannot open or read), TN_ERR_PARSE
 * (not YAML, empty, several documents, aliases, too deep, too many keys in a mapping),
 * TN_ERR_NOMEM. On failure f holds nothing and needs no tni_yaml_free (calling it is harmless). */
tn_status tni_yaml_load(tni_yfile *f, const char *path, tn_error *err);
/* The bytes of the file at path (16 MB at most, as the loaders take) into *text (malloc'ed, not
 * NUL-terminated; free() it) and *size. Errors: TN_ERR_IO, TN_ERR_NOMEM. */
tn_status tni_yaml_read(const char *path, char **text, size_t *size, tn_error *err);
/* The same from a buffer of len bytes; name is the file name used in error reports. */
tn_status tni_yaml_parse(tni_yfile *f, const char *name, const char *text, size_t len,
                         tn_error *err);
/* Frees everything f owns and empties it; f may be empty already. */
void tni_yaml_free(tni_yfile *f);

/* ---- errors ---- */

/* Records a TN_ERR_SCHEMA error at node n (at its start); returns TN_ERR_SCHEMA. */
tn_status tni_yaml_error(const tni_yfile *f, const tni_ynode *n, tn_error *err, const char *fmt,
                         ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
/* The same at the key of mapping member n (at the node itself when n has no key). */
tn_status tni_yaml_key_error(const tni_yfile *f, const tni_ynode *n, tn_error *err,
                             const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* ---- structure ---- */

/* n must be a mapping whose keys are all in keys (NULL-terminated; NULL accepts any key):
 * "expected a mapping", "unknown key 'x'". Duplicate keys were already refused by the parser. */
tn_status tni_yaml_map(const tni_yfile *f, const tni_ynode *n, const char *const *keys,
                       tn_error *err);
/* n must be a sequence: "expected a sequence". */
tn_status tni_yaml_seq(const tni_yfile *f, const tni_ynode *n, tn_error *err);
/* The member of mapping map with this key, NULL when absent (or when map is not a mapping). */
const tni_ynode *tni_yaml_get(const tni_ynode *map, const char *key);
/* The required member key of map into *out: "missing key 'x'" at the mapping's start. */
tn_status tni_yaml_need(const tni_yfile *f, const tni_ynode *map, const char *key,
                        const tni_ynode **out, tn_error *err);

/* ---- scalars (each message names the key, or the enclosing key for a sequence item) ---- */

/* A finite number: "expected a number". */
tn_status tni_yaml_number(const tni_yfile *f, const tni_ynode *n, double *out, tn_error *err);
/* A number > 0: "expected a positive number". */
tn_status tni_yaml_positive(const tni_yfile *f, const tni_ynode *n, double *out, tn_error *err);
/* A number >= 0: "expected a non-negative number". */
tn_status tni_yaml_nonnegative(const tni_yfile *f, const tni_ynode *n, double *out,
                               tn_error *err);
/* A decimal integer that fits a long: "expected an integer". */
tn_status tni_yaml_integer(const tni_yfile *f, const tni_ynode *n, long *out, tn_error *err);
/* true or false (plain): "expected true or false". */
tn_status tni_yaml_bool(const tni_yfile *f, const tni_ynode *n, int *out, tn_error *err);
/* A scalar's text, owned by f: "expected a string". */
tn_status tni_yaml_string(const tni_yfile *f, const tni_ynode *n, const char **out,
                          tn_error *err);
/* A non-empty string of at most size-1 bytes copied into buf: "expected a name",
 * "name longer than N bytes". */
tn_status tni_yaml_name(const tni_yfile *f, const tni_ynode *n, char *buf, size_t size,
                        tn_error *err);
/* One of the NULL-terminated names (exact match); *out gets its index:
 * "expected one of X, Y, Z". */
tn_status tni_yaml_enum(const tni_yfile *f, const tni_ynode *n, const char *const *names,
                        int *out, tn_error *err);
/* A sequence of exactly count finite numbers: "expected a sequence of 3 numbers". */
tn_status tni_yaml_vector(const tni_yfile *f, const tni_ynode *n, int count, double *out,
                          tn_error *err);
/* tni_yaml_vector with count 3. */
tn_status tni_yaml_vec3(const tni_yfile *f, const tni_ynode *n, double out[3], tn_error *err);

/* ---- members by key: required (an absent key is an error) or optional (an absent key leaves
 * *out as it is, so preset the default) ---- */

tn_status tni_yaml_key_number(const tni_yfile *f, const tni_ynode *map, const char *key,
                              int required, double *out, tn_error *err);
tn_status tni_yaml_key_positive(const tni_yfile *f, const tni_ynode *map, const char *key,
                                int required, double *out, tn_error *err);
tn_status tni_yaml_key_nonnegative(const tni_yfile *f, const tni_ynode *map, const char *key,
                                   int required, double *out, tn_error *err);
tn_status tni_yaml_key_integer(const tni_yfile *f, const tni_ynode *map, const char *key,
                               int required, long *out, tn_error *err);
tn_status tni_yaml_key_bool(const tni_yfile *f, const tni_ynode *map, const char *key,
                            int required, int *out, tn_error *err);
tn_status tni_yaml_key_string(const tni_yfile *f, const tni_ynode *map, const char *key,
                              int required, const char **out, tn_error *err);
tn_status tni_yaml_key_name(const tni_yfile *f, const tni_ynode *map, const char *key,
                            int required, char *buf, size_t size, tn_error *err);
tn_status tni_yaml_key_enum(const tni_yfile *f, const tni_ynode *map, const char *key,
                            int required, const char *const *names, int *out, tn_error *err);
tn_status tni_yaml_key_vec3(const tni_yfile *f, const tni_ynode *map, const char *key,
                            int required, double out[3], tn_error *err);

#endif
