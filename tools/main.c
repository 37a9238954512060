/* tentou: the command-line program. Each subcommand lives in its own tools/cmd_*.c file. */
#include "tools.h"

#include <stdio.h>
#include <string.h>

static const tnt_command commands[] = {
    {"bridge", tnt_cmd_bridge, "serve the simulation to rosbridge clients (WebSocket)"},
    {"fall", tnt_cmd_fall, "simulate one fall: trajectory and damage report"},
    {"version", tnt_cmd_version, "print the version"},
    {"urdf", tnt_cmd_urdf, "write a body as URDF (for Pinocchio, MuJoCo, ROS)"},
    {"bvh", tnt_cmd_bvh, "write a trajectory as BVH motion (for Blender and other tools)"},
    {"evolve", tnt_cmd_evolve, "evolve the reflex that minimises the damage of a fall (GA)"},
};

static void usage(FILE *f)
{
    size_t i;
    fprintf(f, "usage: tentou COMMAND [ARGS]\n\ncommands:\n");
    for (i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(f, "  %-10s %s\n", commands[i].name, commands[i].help);
    fprintf(f, "\n'tentou COMMAND --help' describes one command.\n");
}

int main(int argc, char **argv)
{
    size_t i;
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    if (!strcmp(argv[1], "-h") || !strcmp(argv[1], "--help") || !strcmp(argv[1], "help")) {
        usage(stdout);
        return 0;
    }
    for (i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (!strcmp(argv[1], commands[i].name))
            return commands[i].run(argc - 1, argv + 1);
    fprintf(stderr, "tentou: unknown command '%s'\n", argv[1]);
    usage(stderr);
    return 2;
}
