/* The files of `tentou evolve` (tools/cmd_evolve_out.c): the exact genome of the initial best,
 * fitness.csv kept consistent with the checkpoint, and the results written at the end. */
#ifndef TENTOU_TOOLS_CMD_EVOLVE_H
#define TENTOU_TOOLS_CMD_EVOLVE_H

#include "tools.h"
#include "progress.h"

#include <signal.h>

/* Every path of a run's folder. */
typedef struct tnt_evolve_paths {
    char dir[900];
    char checkpoint[1024];  /* checkpoint.ga: the GA state after the last generation */
    char csv[1024];         /* fitness.csv */
    char init_genes[1024];  /* initial-best.genome: generation 0's best, exact (hex floats) */
    char init_yaml[1024];   /* initial-best.yaml: the same as a keyframe file */
    char best_yaml[1024];   /* best.yaml */
    char summary[1024];     /* summary.yaml */
} tnt_evolve_paths;

#define PROG "tentou evolve" /* the command's name in its messages */

#define TNT_EVOLVE_CSV_HEADER "generation,best,mean,worst,std,evaluations,seconds"

void tnt_evolve_paths_init(tnt_evolve_paths *p, const char *dir);

/* Writes a genome exactly (hex floats) with its fitness and the run's fingerprint; 0 on success. */
int tnt_evolve_write_genome(const char *path, const tn_scenario *sc, const tn_ga_params *params,
                            const double *genes, double fitness, tn_error *err);
/* Reads a genome written by tnt_evolve_write_genome for this scenario and parameters (genes and
 * fitness may be NULL: only checks); 0 on success. */
int tnt_evolve_check_genome(const char *path, const tn_scenario *sc, const tn_ga_params *params,
                            double *genes, double *fitness, tn_error *err);
/* Writes a genome as a keyframe file (tn_keyframe_write) with a comment naming its damage. */
int tnt_evolve_write_keyframe(const char *path, const tn_scenario *sc, const double *genes,
                              double fitness, const char *what, const tn_ga_params *params,
                              tn_error *err);

/* Creates fitness.csv with its header only (atomically). */
int tnt_evolve_new_csv(const char *path, tn_error *err);
/* Keeps the header and the rows of generations 0 .. generation (atomically); fails, leaving the
 * file as it was, when a row of those is missing or out of order. */
int tnt_evolve_rebuild_csv(const char *path, int generation, tn_error *err);

/* After a complete run: best.yaml, the falls of the initial and final best (trajectory.csv,
 * report.yaml, trajectory.bvh in initial-best/ and best/) and summary.yaml (threads: the
 * evaluation threads). Prints a summary line; returns 0 on success, non-zero after printing
 * the error. */
int tnt_evolve_finish(const tnt_evolve_paths *p, const tn_scenario *sc, const char *scenario,
                      const char *ranges, const tn_ga *ga, const tn_ga_params *params,
                      int threads);

/* ---- one run, as `tentou evolve` runs it and `tentou batch --shared` runs several at once
 * (tools/cmd_evolve.c): prepare, new_ga, check, open, a generation's work, end ---- */

typedef struct tnt_evolve_opts { /* the command line, on resume over the stored one */
    const char *scenario, *ranges, *ga_file, *dir;
    long pop, gens, seed, threads;
    int pop_given, gens_given, seed_given, threads_given, resume;
} tnt_evolve_opts;

typedef struct tnt_evolve_run {
    tnt_evolve_opts o;
    char *args_buf;         /* run.args's strings, which o may point into */
    tn_ga_params params;
    tn_scenario *sc;
    tn_ga *ga;
    tnt_evolve_paths paths;
    int resumed;            /* from a checkpoint (set by tnt_evolve_check) */
    int threads;            /* evaluation threads, for summary.yaml */
    FILE *csv;
    tnt_progress progress;  /* its out NULL: no progress lines */
    tn_error err;           /* what failed in a generation's work */
    int failed;
} tnt_evolve_run;

/* Reads the options (on --resume DIR under those of DIR/run.args), the GA parameters and the
 * scenario; refuses a folder holding another run. Writes nothing. Returns -1 to go on, else
 * the exit status (0 after --help) with the error printed. */
int tnt_evolve_prepare(tnt_evolve_run *r, int argc, char **argv);
/* The run's GA over pb; 0 on success, else 1 with the error printed. */
int tnt_evolve_new_ga(tnt_evolve_run *r, const tn_ga_problem *pb);
/* On --resume: loads the checkpoint and checks generation 0's genome, changing nothing in the
 * folder; 0 on success (a folder without a checkpoint too), -1 with the error printed. */
int tnt_evolve_check(tnt_evolve_run *r);
/* Then readies the folder: fitness.csv rebuilt up to the checkpoint, or the folder, run.args
 * and fitness.csv's header made; progress lines go to `progress` (NULL: none). 0 on success,
 * -1 with the error printed. */
int tnt_evolve_open(tnt_evolve_run *r, FILE *progress);
/* A generation's work (tn_ga_callback's): its fitness.csv row, generation 0's best genome and
 * keyframe, the checkpoint, a progress line; 0, or non-zero with r->err set. */
int tnt_evolve_generation(tnt_evolve_run *r, const tn_ga_progress *g);
/* After tn_ga_run returned rc (err its error): prints what failed or the stop and how to
 * resume, or writes the results (tnt_evolve_finish); returns the exit status. */
int tnt_evolve_end(tnt_evolve_run *r, int rc, const tn_error *err);
void tnt_evolve_free(tnt_evolve_run *r);

/* SIGINT and SIGTERM set tnt_evolve_stop (GAs given it stop after the generation being
 * evaluated) from tnt_evolve_signals(1) until tnt_evolve_signals(0). */
extern volatile sig_atomic_t tnt_evolve_stop;
void tnt_evolve_signals(int on);
int tnt_evolve_stop_status(void); /* the exit status of a stopped run: 128 + the signal */

#endif
