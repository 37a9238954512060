/* The files of `tentou evolve` (tools/cmd_evolve_out.c): the exact genome of the initial best,
 * fitness.csv kept consistent with the checkpoint, and the results written at the end. */
#ifndef TENTOU_TOOLS_CMD_EVOLVE_H
#define TENTOU_TOOLS_CMD_EVOLVE_H

#include "tools.h"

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
 * report.yaml, trajectory.bvh in initial-best/ and best/) and summary.yaml. Prints a summary
 * line; returns 0 on success, non-zero after printing the error. */
int tnt_evolve_finish(const tnt_evolve_paths *p, const tn_scenario *sc, const char *scenario,
                      const char *ranges, const tn_ga *ga, const tn_ga_params *params);

#endif
