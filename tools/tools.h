/* Shared declarations of the tentou command-line program (tnt_ prefix). */
#ifndef TENTOU_TOOLS_H
#define TENTOU_TOOLS_H

#include "tentou.h"

typedef struct tnt_command {
    const char *name;
    int (*run)(int argc, char **argv); /* argv[0] is the command name; returns the exit status */
    const char *help;
} tnt_command;

int tnt_cmd_version(int argc, char **argv);
int tnt_cmd_urdf(int argc, char **argv);

#endif
