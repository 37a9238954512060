/* tentou: studies -- many falls over a design of variables, each labelled, written as a
 * dataset. Schema of a study file: docs/study-format.md.
 *
 * A study names a base scenario and the variables to vary (push magnitude, direction, link,
 * height and duration; the range table; stature, mass and sex; the reflex; reaction onset;
 * floor stiffness, damping and friction), each given as a list, a range with a step, or a
 * distribution, and a design that turns them into falls: the full grid, or N random or Latin
 * hypercube samples from a seed. tn_study_load reads the file (lib/io), tn_study_falls gives
 * every fall's values, tn_sweep_run runs them all into a folder (lib/study). */
#ifndef TENTOU_STUDY_H
#define TENTOU_STUDY_H

#include <stdint.h>

#include "imu.h"
#include "loader.h"
#include "scenario.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The variables a study can vary, in the dataset's column order. */
typedef enum tn_study_var_id {
    TN_VAR_GROUP = 0,      /* range table (age group): text, a file */
    TN_VAR_SEX,            /* text: male or female */
    TN_VAR_STATURE,        /* m */
    TN_VAR_MASS,           /* kg */
    TN_VAR_PUSH_LINK,      /* text: a link name */
    TN_VAR_PUSH_MAGNITUDE, /* N */
    TN_VAR_PUSH_AZIMUTH,   /* deg: the force's direction, counterclockwise from forward, seen
                            * from above (0 pushes forward, 90 to the left, 180 backward) */
    TN_VAR_PUSH_HEIGHT,    /* m: the push point's height in the pushed link's frame */
    TN_VAR_PUSH_DURATION,  /* s */
    TN_VAR_REFLEX,         /* text: none, random, a keyframe file or an evolution folder */
    TN_VAR_ONSET,          /* s: reaction onset */
    TN_VAR_FLOOR_STIFFNESS,/* N/m per box corner */
    TN_VAR_FLOOR_DAMPING,  /* N s/m per box corner */
    TN_VAR_FLOOR_FRICTION, /* Coulomb coefficient */
    TN_VAR_BMI,            /* kg/m^2: body mass index; when given, the mass is BMI x stature^2
                            * (tn_study.mass_from_bmi), else it is the mass's over stature^2 */
    TN_VAR_COUNT
} tn_study_var_id;

typedef enum tn_study_design {
    TN_DESIGN_GRID = 0,
    TN_DESIGN_RANDOM,
    TN_DESIGN_LHS
} tn_study_design;

/* How one variable's values are given. */
typedef enum tn_value_form {
    TN_FORM_BASE = 0, /* not named: the base scenario's value */
    TN_FORM_LEVELS,   /* a constant, a list or a range with a step: the levels */
    TN_FORM_UNIFORM,  /* uniform on [a, b] */
    TN_FORM_NORMAL    /* normal of mean a and standard deviation b, truncated to [lo, hi] */
} tn_value_form;

#define TN_STUDY_MAX_LEVELS 1024  /* levels of one variable */
#define TN_STUDY_MAX_TEXT 64      /* text levels of the whole study */
#define TN_STUDY_MAX_FALLS 1000000L
#define TN_PATH_MAX 512
#define TN_STUDY_MAX_KEEP 256      /* falls named for the extra outputs */

typedef struct tn_study_var {
    tn_value_form form;
    int nlevel;
    double level[TN_STUDY_MAX_LEVELS]; /* numbers, or for a text variable indices into text */
    double a, b, lo, hi;
} tn_study_var;

/* The reflex of a text level: what its string meant. */
typedef enum tn_reflex_kind {
    TN_REFLEX_NONE = 0,
    TN_REFLEX_RANDOM,
    TN_REFLEX_KEYFRAME
} tn_reflex_kind;

/* Per-fall extra outputs (see tn_study_outputs). The filmstrip and video are drawn from the
 * kept trajectory by the tentou sweep command (through tentou-view), not by the library. */
enum {
    TN_OUT_TRAJECTORY = 1,
    TN_OUT_REPORT = 2,
    TN_OUT_BVH = 4,
    TN_OUT_FILMSTRIP = 8,
    TN_OUT_VIDEO = 16
};

typedef struct tn_imu_noise {
    double accel_sd, gyro_sd;           /* white noise per sample (m/s^2, rad/s) */
    double accel_bias_sd, gyro_bias_sd; /* a constant bias per fall and axis (m/s^2, rad/s) */
    uint64_t seed;                      /* the noise's own seed */
} tn_imu_noise;

typedef struct tn_study {
    char path[TN_PATH_MAX];          /* the study file */
    char scenario_path[TN_PATH_MAX]; /* the base scenario, resolved */
    tn_scenario base;                /* the base scenario, loaded */
    tn_body_size base_size;          /* its body file's subject */
    tn_study_design design;
    long samples;                    /* random and lhs: the falls; grid: the product of levels */
    uint64_t seed;
    double duration;                 /* longest fall (s), the base scenario's unless set */
    int outputs;                     /* TN_OUT_* per fall ... */
    int nkeep;                       /* ... for the falls in keep, or every fall when 0 */
    long keep[TN_STUDY_MAX_KEEP];
    tn_study_var var[TN_VAR_COUNT];
    int order[TN_VAR_COUNT];         /* the named variables in file order (the grid's slowest
                                      * first), nvar of them */
    int nvar;
    int ntext;
    char text[TN_STUDY_MAX_TEXT][TN_PATH_MAX]; /* text levels: names, resolved paths */
    char text_label[TN_STUDY_MAX_TEXT][64];    /* their short form in the dataset */
    tn_reflex_kind reflex_kind[TN_STUDY_MAX_TEXT]; /* for reflex levels (a keyframe's text
                                                    * is its file) */
    int has_imu;
    tn_imu_config imu;
    tn_imu_noise noise;
    double hip_threshold;            /* N, default TN_FEMUR_FRACTURE_FORCE */
    double wrist_threshold;          /* N, default TN_RADIUS_FRACTURE_FORCE */
    int mass_from_bmi;               /* 1: the study gives body.bmi, each fall's mass is
                                      * bmi x stature^2 */
    int lanes;                       /* the widest lanes tn_sweep_run runs falls on side by
                                      * side: 8 (set by tn_study_load), 4, or 1 (one by one);
                                      * the processor may allow fewer. Results do not depend
                                      * on it. */
} tn_study;

/* One fall's values: a number per variable (for a text variable the text index). */
typedef struct tn_fall_values {
    double v[TN_VAR_COUNT];
} tn_fall_values;

/* The TN_OUT_* extra outputs of fall i. */
TN_API int tn_study_outputs(const tn_study *st, long i);

/* Loads and checks a study file (file:line:col errors) and its base scenario. st is large;
 * allocate it (tn_study_new). */
TN_API tn_status tn_study_load(tn_study *st, const char *path, tn_error *err);
TN_API tn_study *tn_study_new(void);       /* zeroed, or NULL */
TN_API void tn_study_free(tn_study *st);   /* st may be NULL */

/* The values of every fall, st->samples of them (malloc'ed, free with free()), or NULL when
 * out of memory. Fall i's values depend on the seed and i only. Grid: the first variable in
 * the file varies slowest. Random: each value drawn on its own. Latin hypercube: each
 * variable's range cut into samples strata of equal probability, each stratum used once. */
TN_API tn_fall_values *tn_study_falls(const tn_study *st);
/* A variable's column name in the dataset ("push_azimuth", ...), and whether it is text. */
TN_API const char *tn_study_var_name(tn_study_var_id id);
TN_API int tn_study_var_is_text(tn_study_var_id id);

/* ---- running a study (lib/study) ---- */
typedef struct tn_sweep_progress {
    long done;      /* falls finished, those of an earlier run included */
    long total;
    long resumed;   /* finished by an earlier run */
    long failed;    /* finished with a non-finite simulation (their row says so) */
    double seconds; /* wall time of this run */
} tn_sweep_progress;

/* Called after every chunk of falls (128 per thread) and after a chunk's bodies are prepared;
 * nonzero stops the sweep there (resumable). */
typedef int (*tn_sweep_callback)(const tn_sweep_progress *p, void *user);

/* Runs every fall of st into dir (created if missing) with threads workers: dir/falls.csv
 * and dir/falls.schema.json at the end, dir/imu/NNNNNN.csv per fall when the study has an
 * IMU, dir/falls/NNNNNN/ per fall for the extra outputs, with body.yaml there: the fall's body
 * (tn_body_write_sized), which its trajectory's header names. Each finished fall's row is kept in
 * dir/rows/ as it ends, so that resume (nonzero) continues a stopped or killed sweep of the
 * same study file; the table is the same bytes for any thread count and any interruptions.
 * Returns TN_OK also when cb stopped it (*stopped = 1). */
TN_API tn_status tn_sweep_run(const tn_study *st, const char *dir, int threads, int resume,
                       tn_sweep_callback cb, void *user, int *stopped, tn_error *err);

/* One sweep shared by several processes (MPI ranks, machines), as tn_ga_problem's share is for
 * a search: each calls tn_sweep_run_shared with the same study, folder and resume flag. The
 * leader (index 0) reads dir's finished rows and tells the others which falls are left; they
 * run in windows of count x window falls (the leader's window), the j-th fall of a window on
 * process j % count, each running its part through its own threads and lanes as tn_sweep_run
 * runs a chunk. A process other than the leader writes its
 * falls' files into its own scratch folder (node-local is best) and sends them, and the
 * leader writes them into dir: it alone writes the rows, the table, the schema and the
 * per-fall files, so the bytes are those of one process, for any count and threads. Every
 * process returns the same status and err (a failure on any one, or the leader's cb stopping,
 * ends them all at the same window). */
typedef struct tn_sweep_share {
    int index;           /* this process, 0 .. count-1 */
    int count;           /* processes sharing the sweep; 0 or 1: none */
    const char *scratch; /* index > 0: an empty folder of this process's own */
    /* The leader's n bytes at buf copied into every other process's buf (n the same on all). */
    void (*broadcast)(void *buf, size_t n, void *user);
    /* Every process's n bytes at mine to the leader: there *all (malloc'ed; free() it) holds
     * them in index order, sizes[k] (count entries) being process k's n; elsewhere *all =
     * NULL. Returns nonzero when the bytes cannot be sent (too many for one message). */
    int (*gather)(const void *mine, size_t n, char **all, size_t *sizes, void *user);
    void *user;
    /* Falls each process runs per window (the leader's counts); 0: as many as tn_sweep_run
     * runs in a chunk on the leader's threads (128 a thread). A smaller window stops sooner
     * and holds fewer files in the leader's memory at its end, but gives the lanes shorter
     * runs; results never depend on it. */
    long window;
} tn_sweep_share;

/* tn_sweep_run over the processes of share (NULL or a count of 0 or 1: this one alone). */
TN_API tn_status tn_sweep_run_shared(const tn_study *st, const char *dir, int threads,
                                     int resume, const tn_sweep_share *share,
                                     tn_sweep_callback cb, void *user, int *stopped,
                                     tn_error *err);

#ifdef __cplusplus
}
#endif
#endif
