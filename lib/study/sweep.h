/* Internal declarations of the study layer (lib/study): one fall, the dataset's columns. */
#ifndef TENTOU_SWEEP_H
#define TENTOU_SWEEP_H

#include <stdint.h>
#include <stdio.h>

#include "tentou/labels.h"
#include "tentou/study.h"
#include "tentou/trajectory.h"

#define TNL_KEY 7 /* a variant: group, sex, stature, mass, floor stiffness, damping, friction */

/* A prepared scenario, shared by the falls whose body, group and floor are its key. */
typedef struct tnl_variant {
    int valid;
    tn_status status; /* TN_OK, or why tn_scenario_prepare refused this variant */
    double key[TNL_KEY];
    tn_body_size size; /* the subject the body file is scaled to (its falls' body.yaml) */
    tn_scenario sc;  /* prepared: balanced and settled; the study's duration and record rate */
} tnl_variant;

/* What one fall gave. */
typedef struct tnl_fall {
    tn_status status;     /* TN_OK; TN_ERR_NONFINITE: the simulation blew up; TN_ERR_SCHEMA:
                           * the step cannot integrate the gains or floor for this body;
                           * TN_ERR_MODEL: no balanced stance for this body */
    tn_episode_end end;
    double time;          /* simulated (s) */
    double push_start;    /* s */
    double stature, mass; /* the subject simulated */
    tn_damage damage;
    tn_labels labels;
    tn_imu imu;           /* the samples, noise included (st->has_imu) */
    long nframe;          /* trajectory frames kept (TN_OUT_TRAJECTORY | TN_OUT_BVH) */
} tnl_fall;

/* A fall being run: its own push and control on its variant's scenario, what it records at
 * every step (the damage record, the IMU, the trajectory), its outputs under dir. */
typedef struct tnl_live {
    const tn_study *st;
    const tnl_variant *var;
    long i;
    const char *dir;
    tnl_fall *f;
    tn_push push[TN_MAX_PUSHES];
    tn_control control;
    double com0[3];
    long step, every;     /* states seen; trajectory and BVH frames every `every` */
    int outputs;          /* TN_OUT_* */
    tn_trajectory_writer traj;
    int traj_open;
    double *q;            /* BVH frames (nq each), or NULL */
    long max_frames;
    tn_error err;         /* why step stopped the episode */
    int failed;
} tnl_live;

/* The variant key of fall values fv: its body, group and floor. */
void tnl_variant_key(const tn_fall_values *fv, double key[TNL_KEY]);
/* var prepared for key (fall values fv), unless it holds that key already. A body or floor
 * the scenario cannot stand on is a result (var->status), not a failure. */
tn_status tnl_variant_prepare(const tn_study *st, const tn_fall_values *fv, tnl_variant *var,
                              tn_error *err);

/* Fall i (values fv) on its prepared variant (status TN_OK): lv ready for its episode, f
 * zeroed and filled as it goes. */
tn_status tnl_fall_begin(const tn_study *st, long i, const tn_fall_values *fv, const char *dir,
                         const tnl_variant *var, tnl_live *lv, tnl_fall *f, tn_error *err);
/* The fall's state at its start and after every step (tn_frame_fn): non-zero stops it. */
int tnl_fall_step(const tn_model *m, const tn_state *s, void *live);
/* What the coming tnl_fall_step reads of s, which holds its time and vertical floor forces:
 * the links whose link_pos, link_rot and link_vel it reads (a bit per link), *coords set
 * when it reads q, v or the horizontal floor forces (tnl_watch.reads: the lanes copy only
 * that). */
uint64_t tnl_fall_reads(const tn_model *m, const tn_state *s, const void *live, int *coords);
/* Its end: status (TN_OK or TN_ERR_NONFINITE), why, and its last state (with the link
 * kinematics; unused, and may be NULL, after a blow-up); the labels, the IMU file and the
 * outputs. Frees what begin took. */
tn_status tnl_fall_end(tnl_live *lv, tn_status status, tn_episode_end why,
                       const tn_state *last, tn_error *err);
/* Aborts a begun fall (its outputs dropped). */
void tnl_fall_abort(tnl_live *lv);

/* Fall i one by one: begun, its episode run on s from the start of sc (a copy of var's
 * scenario: its push and record rate set here), ended. */
tn_status tnl_fall_run(const tn_study *st, long i, const tn_fall_values *fv, const char *dir,
                       const tnl_variant *var, tn_scenario *sc, tn_state *s, tnl_fall *f,
                       tn_error *err);

/* Fall i's row into dir/rows/NNNNNN.csv (dataset.c). */
tn_status tnl_row_write(const tn_study *st, const char *dir, long i, const tn_fall_values *fv,
                        const tnl_fall *f, tn_error *err);

/* A piece of a sweep (piece.c): falls fall[0..n) of one variant, pushed on one link. */
typedef struct tnl_piece {
    const tn_study *st;
    const tn_fall_values *fv; /* every fall's values */
    const char *dir;
    const tnl_variant *var;
    int link;
    const long *fall;
    int n;
} tnl_piece;

/* A worker's scratch for pieces. */
typedef struct tnl_runner tnl_runner;
tnl_runner *tnl_runner_new(const tn_study *st); /* NULL: out of memory */
void tnl_runner_free(tnl_runner *r);
/* Runs the piece's falls (through the lanes up to st->lanes wide, else one by one), each
 * one's row written as it ends; adds the non-finite falls to *failed. */
tn_status tnl_piece_run(const tnl_piece *p, tnl_runner *r, long *failed, tn_error *err);

/* The dataset: header comments and the header row, one row, and the schema (JSON). */
void tnl_dataset_header(FILE *out, const tn_study *st);
void tnl_dataset_row(FILE *out, const tn_study *st, long i, const tn_fall_values *fv,
                     const tnl_fall *f);
void tnl_dataset_schema(FILE *out, const tn_study *st);

/* A shared sweep (sweep_share.c, tn_sweep_share): at the start every process's status e is
 * agreed on (all return the first failure), then the leader's falls left (todo, *n) and its
 * window (falls per process) reach all; at a window's end this process's files of the falls mine (in folder out)
 * reach the leader, which writes them into dir and learns the first failure and the sum of
 * the non-finite falls (*failed: this process's on entry); then the leader's verdict (its
 * status and whether to stop) reaches all. sizes: share->count entries of room. */
tn_status tnl_share_start(const tn_sweep_share *sh, tn_status e, tn_error *err, size_t *sizes,
                          long *todo, long *n, long *window);
tn_status tnl_share_window(const tn_sweep_share *sh, const tn_study *st, const char *dir,
                           const char *out, const long *mine, long nmine, tn_status e,
                           tn_error *err, size_t *sizes, long *failed);
tn_status tnl_share_verdict(const tn_sweep_share *sh, tn_status e, int *stop, tn_error *err);

/* "dir/sub/NNNNNN.ext" */
void tnl_fall_path(char *out, size_t size, const char *dir, const char *sub, long i,
                   const char *ext);

#endif
