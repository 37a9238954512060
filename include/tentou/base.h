/* tentou: status codes, errors and size limits shared by every module. */
#ifndef TENTOU_BASE_H
#define TENTOU_BASE_H

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- the public interface: TN_API marks every function of it. The shared library is built
 * with -fvisibility=hidden, so these are all it exports; the internal tni_ and tnl_ functions
 * stay inside it. ---- */
#if defined(__GNUC__) && __GNUC__ >= 4
#define TN_API __attribute__((visibility("default")))
#else
#define TN_API
#endif

/* ---- size limits (fixed so that a state needs no allocation inside a step) ---- */
#define TN_MAX_LINKS 64                 /* links, the root included (a URDF humanoid has 30-40) */
#define TN_MAX_DOFS 100                 /* joint degrees of freedom, the root excluded */
#define TN_MAX_BODIES (1 + TN_MAX_DOFS) /* internal bodies: root + one per joint DOF */
#define TN_MAX_NQ (7 + TN_MAX_DOFS)     /* position coordinates */
#define TN_MAX_NV (6 + TN_MAX_DOFS)     /* velocity coordinates */
#define TN_MAX_GEOMS 128                /* contact geometries (tn_model: geom_*) */
#define TN_MAX_CONTACT_POINTS 512       /* their points: 8 a box, 1 a sphere, 2 a capsule */
#define TN_NAME_MAX 32                  /* bytes of a name, the terminating NUL included */

/* ---- status codes: TN_OK is zero, everything else is a failure ---- */
typedef enum tn_status {
    TN_OK = 0,
    TN_ERR_ARG,       /* an argument is out of its allowed range */
    TN_ERR_IO,        /* a file could not be read or written */
    TN_ERR_PARSE,     /* the file is not valid YAML (or CSV, BVH, ...) */
    TN_ERR_SCHEMA,    /* the file parses but breaks the schema */
    TN_ERR_MODEL,     /* the model is inconsistent (sizes, tree, masses) */
    TN_ERR_NONFINITE, /* the simulation produced a NaN or an infinity */
    TN_ERR_NOMEM      /* an allocation failed (never inside a step) */
} tn_status;

/* An error report, owned by the caller; line and column are 1-based, 0 when unknown. */
typedef struct tn_error {
    tn_status code;    /* TN_OK when nothing went wrong */
    char file[256];    /* the file involved, "" when none */
    int line;          /* 1-based line, 0 when unknown */
    int column;        /* 1-based column, 0 when unknown */
    char message[256]; /* what went wrong, one sentence, no trailing newline */
} tn_error;

TN_API const char *tn_status_string(tn_status code); /* a static, readable name for a status */
TN_API void tn_error_clear(tn_error *err);           /* resets err to TN_OK; err may be NULL */
/* Records an error in err (which may be NULL) and returns code; fmt is printf-style. */
TN_API tn_status tn_error_set(tn_error *err, tn_status code, const char *file, int line, int column,
                              const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 6, 7)))
#endif
    ;
/* Writes "file:line:col: error: message" (GCC style) into buf; returns the length it needed. */
TN_API int tn_error_format(const tn_error *err, char *buf, size_t size);

/* ---- atomic file output: readers see the old file or the whole new one ---- */
typedef struct tn_atomic_file {
    FILE *fp;        /* write the contents here */
    char path[4096]; /* the target */
    char temp[4096]; /* the temporary beside it, renamed over the target by commit */
    int no_sync;     /* set after open to skip the fsyncs: still whole-or-nothing for readers
                      * and when the process is killed, not across a power cut (for the many
                      * small files of a sweep, which checks them on resume) */
} tn_atomic_file;

/* Opens a temporary file beside path for writing (f->fp). */
TN_API tn_status tn_atomic_open(tn_atomic_file *f, const char *path, tn_error *err);
/* Flushes, fsyncs and closes the temporary, renames it over the target and fsyncs the folder;
 * on any failure removes the temporary, leaves the target untouched and reports why. */
TN_API tn_status tn_atomic_commit(tn_atomic_file *f, tn_error *err);
/* Closes and removes the temporary: nothing reaches the target. Safe after commit. */
TN_API void tn_atomic_abort(tn_atomic_file *f);

#ifdef __cplusplus
}
#endif
#endif
