/* Internal declarations of the study layer (lib/study): one fall, the dataset's columns. */
#ifndef TENTOU_SWEEP_H
#define TENTOU_SWEEP_H

#include <stdio.h>

#include "tentou/labels.h"
#include "tentou/study.h"

/* A worker's prepared scenario, kept while consecutive falls share its body, group and floor. */
typedef struct tnl_variant {
    int valid;
    tn_status status; /* TN_OK, or why tn_scenario_prepare refused this variant */
    double key[7];   /* group, sex, stature, mass, floor stiffness, damping, friction */
    tn_scenario sc;  /* prepared: balanced and settled */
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

/* Runs fall i of st with values fv, reusing var when it matches, writing its IMU CSV and
 * extra outputs under dir (its row is the caller's). err says why on a failure other than a
 * non-finite simulation (which is a result, in f->status). */
tn_status tnl_fall_run(const tn_study *st, long i, const tn_fall_values *fv, const char *dir,
                       tnl_variant *var, tn_state *s, tnl_fall *f, tn_error *err);

/* The dataset: header comments and the header row, one row, and the schema (JSON). */
void tnl_dataset_header(FILE *out, const tn_study *st);
void tnl_dataset_row(FILE *out, const tn_study *st, long i, const tn_fall_values *fv,
                     const tnl_fall *f);
void tnl_dataset_schema(FILE *out, const tn_study *st);

/* A shared sweep (sweep_share.c, tn_sweep_share): at the start every process's status e is
 * agreed on (all return the first failure), then the leader's falls left (todo, *n) and its
 * threads reach all; at a window's end this process's files of the falls mine (in folder out)
 * reach the leader, which writes them into dir and learns the first failure and the sum of
 * the non-finite falls (*failed: this process's on entry); then the leader's verdict (its
 * status and whether to stop) reaches all. sizes: share->count entries of room. */
tn_status tnl_share_start(const tn_sweep_share *sh, tn_status e, tn_error *err, size_t *sizes,
                          long *todo, long *n, int *threads);
tn_status tnl_share_window(const tn_sweep_share *sh, const tn_study *st, const char *dir,
                           const char *out, const long *mine, long nmine, tn_status e,
                           tn_error *err, size_t *sizes, long *failed);
tn_status tnl_share_verdict(const tn_sweep_share *sh, tn_status e, int *stop, tn_error *err);

/* "dir/sub/NNNNNN.ext" */
void tnl_fall_path(char *out, size_t size, const char *dir, const char *sub, long i,
                   const char *ext);

#endif
