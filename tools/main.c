/* tentou: the command-line program. Each subcommand lives in its own tools/cmd_*.c file. */
#include "mpi.h"
#include "tools.h"

#include <stdio.h>
#include <string.h>

/* in the order a user meets them: simulate, optimise, export, serve */
static const tnt_command commands[] = {
    {"fall", tnt_cmd_fall, "simulate one fall: trajectory and damage report"},
    {"evolve", tnt_cmd_evolve, "evolve the reflex that minimises the damage of a fall (GA)"},
    {"sweep", tnt_cmd_sweep, "run a study of many falls into a labelled dataset (CSV, IMU)"},
    {"batch", tnt_cmd_batch,
     "run a list of evolve, sweep and fall runs (over MPI ranks, or evolves on shared lanes)"},
    {"bvh", tnt_cmd_bvh, "write a trajectory as BVH motion (for Blender and other tools)"},
    {"urdf", tnt_cmd_urdf, "write a body as URDF (for Pinocchio, MuJoCo, ROS)"},
    {"mjcf", tnt_cmd_mjcf, "write a body (and a scenario) as MJCF for MuJoCo"},
    {"fmu", tnt_cmd_fmu, "pack a scenario's fall as an FMI 2.0 co-simulation FMU"},
    {"bridge", tnt_cmd_bridge, "serve the simulation to rosbridge clients (WebSocket)"},
    {"version", tnt_cmd_version, "print the version"},
};
#define NCOMMANDS (sizeof commands / sizeof commands[0])

static void usage(FILE *f)
{
    size_t i;
    fprintf(f, "usage: tentou COMMAND [ARGS]\n\ncommands:\n");
    for (i = 0; i < NCOMMANDS; i++)
        fprintf(f, "  %-10s %s\n", commands[i].name, commands[i].help);
    fprintf(f, "\n'tentou COMMAND --help' describes one command; 'tentou --version' prints the "
               "version.\n");
}

/* Levenshtein distance of a and b (short words: one row of at most 64 entries) */
static size_t edit_distance(const char *a, const char *b)
{
    size_t row[65], i, j, la = strlen(a), lb = strlen(b);
    if (la > 64 || lb > 64)
        return (size_t)-1;
    for (j = 0; j <= lb; j++)
        row[j] = j;
    for (i = 1; i <= la; i++) {
        size_t diag = row[0];
        row[0] = i;
        for (j = 1; j <= lb; j++) {
            size_t up = row[j], best = diag + (a[i - 1] != b[j - 1]);
            if (up + 1 < best)
                best = up + 1;
            if (row[j - 1] + 1 < best)
                best = row[j - 1] + 1;
            diag = up;
            row[j] = best;
        }
    }
    return row[lb];
}

/* the command a mistyped name most likely meant: within 2 edits (1 for short names), or NULL */
static const char *closest(const char *name)
{
    const char *best = NULL;
    size_t i, best_d = (size_t)-1;
    for (i = 0; i < NCOMMANDS; i++) {
        size_t d = edit_distance(name, commands[i].name);
        if (d < best_d) {
            best_d = d;
            best = commands[i].name;
        }
    }
    return best_d <= (strlen(name) <= 3 ? 1u : 2u) ? best : NULL;
}

const tnt_command *tnt_command_find(const char *name)
{
    size_t i;
    for (i = 0; i < NCOMMANDS; i++)
        if (!strcmp(name, commands[i].name))
            return &commands[i];
    return NULL;
}

/* the commands that share their work over MPI ranks; the others run on one */
static int runs_on_ranks(const char *name)
{
    return !strcmp(name, "evolve") || !strcmp(name, "sweep") || !strcmp(name, "batch");
}

static int run(int argc, char **argv)
{
    const char *guess;
    size_t i;
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    if (!strcmp(argv[1], "-h") || !strcmp(argv[1], "--help") || !strcmp(argv[1], "help")) {
        usage(stdout);
        return 0;
    }
    if (!strcmp(argv[1], "--version") || !strcmp(argv[1], "-V"))
        return tnt_cmd_version(1, argv + 1);
    for (i = 0; i < NCOMMANDS; i++)
        if (!strcmp(argv[1], commands[i].name)) {
            if (tnt_mpi_size() > 1 && !runs_on_ranks(argv[1])) {
                if (tnt_mpi_leader())
                    fprintf(stderr, "tentou %s: error: runs on one MPI rank, not %d (only "
                                    "evolve, sweep and batch share their work over ranks)\n",
                            argv[1], tnt_mpi_size());
                return 2;
            }
            return commands[i].run(argc - 1, argv + 1);
        }
    guess = closest(argv[1]);
    fprintf(stderr, "tentou: error: %s '%s'", argv[1][0] == '-' ? "unknown option" :
            "unknown command", argv[1]);
    if (guess && argv[1][0] != '-')
        fprintf(stderr, "; did you mean '%s'?", guess);
    fprintf(stderr, "\n(see 'tentou --help')\n");
    return 2;
}

int main(int argc, char **argv)
{
    int status;
    tnt_mpi_init(&argc, &argv);
    status = run(argc, argv);
    tnt_mpi_finalize();
    return status;
}
