/* The tentou program over MPI ranks (see mpi.h). Only the MPI standard's calls are used, so
 * Open MPI and MPICH both build it. */
#include "mpi.h"

#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The communication counted (TENTOU_MPI_STATS): the messages and bytes the job sends in all,
 * as the least any implementation sends them -- a broadcast or a gather N-1 messages, an
 * allreduce 2(N-1) (up a tree and back down) -- counted by every rank, printed by the leader
 * per unit of work (a generation, a window of falls). Counts, not times: they say what a
 * network must carry, whatever the machine. */
typedef struct stats {
    long collectives, messages, units;
    double bytes;
} stats;
static stats the_stats, the_setup; /* everything; what was sent before the work began */
static const char *the_unit;

#ifdef TN_MPI
#include <limits.h>
#include <mpi.h>

static void count(long collectives, long messages, double bytes)
{
    the_stats.collectives += collectives;
    the_stats.messages += messages;
    the_stats.bytes += bytes;
}

static int the_rank, the_size = 1, world_rank, world_size = 1;
static MPI_Comm the_comm = MPI_COMM_WORLD;

int tnt_mpi_init(int *argc, char ***argv)
{
    MPI_Init(argc, argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &world_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &world_size);
    the_rank = world_rank;
    the_size = world_size;
    return the_size;
}

/* alone: every collective over this rank only (MPI_COMM_SELF), rank 0 of 1 */
void tnt_mpi_alone(int alone)
{
    the_comm = alone ? MPI_COMM_SELF : MPI_COMM_WORLD;
    the_rank = alone ? 0 : world_rank;
    the_size = alone ? 1 : world_size;
}

static void print_stats(void);

void tnt_mpi_finalize(void)
{
    print_stats();
    MPI_Finalize();
}

int tnt_mpi_all(int ok)
{
    int in = ok != 0, out = 0;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MIN, the_comm);
    count(1, 2L * (the_size - 1), 2.0 * (the_size - 1) * sizeof in);
    return out;
}

int tnt_mpi_any(int flag)
{
    int in = flag != 0, out = 0;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MAX, the_comm);
    count(1, 2L * (the_size - 1), 2.0 * (the_size - 1) * sizeof in);
    return out;
}

/* every rank's part of a generation summed into all of them: each entry has one rank's value
 * and -0.0 from the others, so the sum is that value exactly, in any reduction order */
static void allreduce_sum(double *part, int n, void *user)
{
    (void)user;
    MPI_Allreduce(MPI_IN_PLACE, part, n, MPI_DOUBLE, MPI_SUM, the_comm);
    count(1, 2L * (the_size - 1), 2.0 * (the_size - 1) * n * sizeof *part);
}

/* the leader's n bytes to every rank, in pieces MPI's int counts can hold */
static void broadcast(void *buf, size_t n, void *user)
{
    size_t at = 0;
    (void)user;
    do {
        size_t piece = n - at < INT_MAX ? n - at : INT_MAX;
        MPI_Bcast((char *)buf + at, (int)piece, MPI_BYTE, 0, the_comm);
        at += piece;
    } while (at < n);
    count(1, the_size - 1, (double)(the_size - 1) * (double)n);
}

/* every rank's bytes to the leader: their sizes first, then the bytes (at most INT_MAX in all
 * per gather, MPI's int displacements; nonzero past that, on every rank) */
static int gather(const void *mine, size_t n, char **all, size_t *sizes, void *user)
{
    unsigned long long size = n, *got = NULL;
    int *counts = NULL, *displs = NULL, k, bad = 0;
    double total = 0;
    (void)user;
    *all = NULL;
    if (the_rank == 0 && !(got = malloc(sizeof *got * (size_t)the_size)))
        bad = 1;
    MPI_Gather(&size, 1, MPI_UNSIGNED_LONG_LONG, got, 1, MPI_UNSIGNED_LONG_LONG, 0,
               the_comm);
    if (the_rank == 0 && !bad) {
        counts = malloc(sizeof *counts * (size_t)the_size);
        displs = malloc(sizeof *displs * (size_t)the_size);
        for (k = 0; k < the_size; k++)
            total += (double)got[k];
        bad = !counts || !displs || total > INT_MAX || !(*all = malloc((size_t)total + 1));
        for (k = 0; !bad && k < the_size; k++) {
            sizes[k] = (size_t)got[k];
            counts[k] = (int)got[k];
            displs[k] = k ? displs[k - 1] + counts[k - 1] : 0;
        }
    }
    MPI_Bcast(&bad, 1, MPI_INT, 0, the_comm);
    count(2, 2L * (the_size - 1), (double)(the_size - 1) * (sizeof size + sizeof bad));
    if (!bad) {
        MPI_Gatherv(mine, (int)n, MPI_BYTE, *all, counts, displs, MPI_BYTE, 0, the_comm);
        count(1, the_size - 1, the_rank == 0 ? total - (double)got[0] : 0);
    }
    if (bad) {
        free(*all);
        *all = NULL;
    }
    free(got);
    free(counts);
    free(displs);
    return bad;
}

const char *tnt_mpi_name(void)
{
    static char name[MPI_MAX_LIBRARY_VERSION_STRING + 8];
    int len = 0, i;
    MPI_Get_library_version(name, &len);
    for (i = 0; i < len && name[i] && name[i] != '\n' && name[i] != ','; i++)
        ;
    name[i] = '\0';
    return name;
}

#else

static const int the_rank = 0, the_size = 1;

int tnt_mpi_init(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    return 1;
}

static void print_stats(void);
void tnt_mpi_finalize(void) { print_stats(); }
void tnt_mpi_alone(int alone) { (void)alone; }
int tnt_mpi_all(int ok) { return ok != 0; }
int tnt_mpi_any(int flag) { return flag != 0; }
static void (*const allreduce_sum)(double *, int, void *) = NULL;
static void (*const broadcast)(void *, size_t, void *) = NULL;
static int (*const gather)(const void *, size_t, char **, size_t *, void *) = NULL;
const char *tnt_mpi_name(void) { return NULL; }

#endif

int tnt_mpi_rank(void) { return the_rank; }
int tnt_mpi_size(void) { return the_size; }
int tnt_mpi_leader(void) { return the_rank == 0; }

void tnt_mpi_share(tn_ga_problem *pb)
{
    if (the_size > 1) {
        pb->share_index = the_rank;
        pb->share_count = the_size;
        pb->share = allreduce_sum;
        pb->share_user = NULL;
    }
}

int tnt_mpi_share_sweep(tn_sweep_share *sh, char *scratch, size_t size)
{
    const char *tmp = getenv("TMPDIR");
    memset(sh, 0, sizeof *sh);
    scratch[0] = '\0';
    if (the_size < 2)
        return 0;
    sh->index = the_rank;
    sh->count = the_size;
    sh->broadcast = broadcast;
    sh->gather = gather;
    if (the_rank > 0) { /* where this rank's falls wait to be sent: its node's own */
        snprintf(scratch, size, "%s/tentou-sweep-rank%d.XXXXXX", tmp && *tmp ? tmp : "/tmp",
                 the_rank);
        if (!mkdtemp(scratch))
            return -1;
        sh->scratch = scratch;
    }
    return 0;
}

void tnt_mpi_begin(void)
{
    the_setup = the_stats;
}

void tnt_mpi_unit(const char *unit)
{
    the_unit = unit;
    the_stats.units++;
}

/* the leader's line of counts, when TENTOU_MPI_STATS is set (and not 0) */
static void print_stats(void)
{
    const char *on = getenv("TENTOU_MPI_STATS"), *unit = the_unit ? the_unit : "unit";
    stats w = the_stats;
    double u = w.units > 0 ? (double)w.units : 1.0;
    if (!on || !*on || !strcmp(on, "0") || the_rank != 0 || the_size < 2)
        return;
    w.collectives -= the_setup.collectives;
    w.messages -= the_setup.messages;
    w.bytes -= the_setup.bytes;
    fprintf(stderr, "mpi: %d ranks, %ld %s%s: per %s %.2f collectives, %.2f messages, %.0f "
                    "bytes; before them %ld collectives, %ld messages, %.0f bytes\n",
            the_size, w.units, unit, w.units == 1 ? "" : "s", unit, (double)w.collectives / u,
            (double)w.messages / u, w.bytes / u, the_setup.collectives, the_setup.messages,
            the_setup.bytes);
}
