/* Shared declarations of the tentou command-line program (tnt_ prefix). */
#ifndef TENTOU_TOOLS_H
#define TENTOU_TOOLS_H

#include <stdio.h>

#include "tentou.h"

typedef struct tnt_command {
    const char *name;
    int (*run)(int argc, char **argv); /* argv[0] is the command name; returns the exit status */
    const char *help;
} tnt_command;

int tnt_cmd_version(int argc, char **argv);
int tnt_cmd_fall(int argc, char **argv);
int tnt_cmd_urdf(int argc, char **argv);
int tnt_cmd_bvh(int argc, char **argv);
int tnt_cmd_bridge(int argc, char **argv);
int tnt_cmd_evolve(int argc, char **argv);

/* prints "tentou: file:line:col: error: message" to stderr; returns 1 */
int tnt_fail(const tn_error *err);
/* prints a usage error naming the command; returns 2 */
int tnt_usage_error(const char *cmd, const char *fmt, const char *arg);
/* creates dir (one level) if needed and checks that it is a writable folder; 0 on success */
int tnt_make_dir(const char *dir, tn_error *err);
/* opens path's temp file for writing; close with tnt_atomic_close to rename it into place */
FILE *tnt_atomic_open(const char *path, char *temp, size_t size, tn_error *err);
int tnt_atomic_close(FILE *f, const char *temp, const char *path, tn_error *err);
void tnt_join(char *out, size_t size, const char *dir, const char *name);

/* Runs the scenario's episode under control c (from the settled start) into dir:
 * trajectory.csv, report.yaml (naming scenario and keyframe, which may be NULL) and, when bvh,
 * trajectory.bvh. *d and *end get the damage and why it ended. Prints the error and returns
 * nonzero on failure, leaving no partial file. */
int tnt_write_fall(const tn_scenario *sc, const tn_control *c, const char *scenario,
                   const char *keyframe, const char *dir, int bvh, tn_state *s, tn_damage *d,
                   tn_episode_end *end);
const char *tnt_end_name(tn_episode_end e); /* "rest", "stopped" or "duration" */

#endif
