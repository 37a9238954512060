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
int tnt_cmd_sweep(int argc, char **argv);
int tnt_cmd_fmu(int argc, char **argv);
int tnt_cmd_mjcf(int argc, char **argv);
int tnt_cmd_batch(int argc, char **argv);
/* the command of that name, or NULL */
const tnt_command *tnt_command_find(const char *name);

/* One error format for every command, GCC's with the command in front:
 * "tentou fall: file:line:col: error: message" (prog is "tentou fall"). Both return 1. */
int tnt_fail(const char *prog, const tn_error *err);
int tnt_failf(const char *prog, const char *file, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* creates dir (one level) if needed and checks that it is a writable folder; 0 on success */
int tnt_make_dir(const char *dir, tn_error *err);
/* 1 when dir is a folder holding anything */
int tnt_dir_has_entries(const char *dir);
/* loads a body file (.yaml) or a robot (.urdf, tentou/urdf.h) with an optional range table */
tn_status tnt_load_body(tn_model *m, const char *path, const char *ranges, tn_error *err);
/* prints what reading the scenario's robot URDF approximated (nothing for a body file) */
void tnt_body_note(const tn_scenario *sc);
void tnt_join(char *out, size_t size, const char *dir, const char *name);
/* path without "./" and "dir/.." detours (lexically), into out */
void tnt_clean_path(const char *path, char *out, size_t size);
/* worker threads: as asked, 0 meaning every online core; never more than most (>= 1) */
int tnt_workers(long asked, long most);

/* Runs the scenario's episode under control c (from the settled start) into dir:
 * trajectory.csv, report.yaml (naming scenario and keyframe, which may be NULL) and, when bvh,
 * trajectory.bvh. *d and *end get the damage and why it ended. Prints the error (as prog)
 * and returns nonzero on failure, leaving no partial file. */
int tnt_write_fall(const char *prog, const tn_scenario *sc, const tn_control *c,
                   const char *scenario, const char *keyframe, const char *dir, int bvh,
                   tn_state *s, tn_damage *d, tn_episode_end *end);
const char *tnt_end_name(tn_episode_end e); /* "rest", "stopped" or "duration" */

#endif
