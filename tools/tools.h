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

#endif
