/* The tentou program over MPI ranks (see mpi.h). Only the MPI standard's calls are used, so
 * Open MPI and MPICH both build it. */
#include "mpi.h"

#include <stddef.h>

#ifdef TN_MPI
#include <mpi.h>

static int the_rank, the_size = 1;

int tnt_mpi_init(int *argc, char ***argv)
{
    MPI_Init(argc, argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &the_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &the_size);
    return the_size;
}

void tnt_mpi_finalize(void)
{
    MPI_Finalize();
}

int tnt_mpi_all(int ok)
{
    int in = ok != 0, out = 0;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return out;
}

int tnt_mpi_any(int flag)
{
    int in = flag != 0, out = 0;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return out;
}

/* every rank's part of a generation summed into all of them: each entry has one rank's value
 * and -0.0 from the others, so the sum is that value exactly, in any reduction order */
static void allreduce_sum(double *part, int n, void *user)
{
    (void)user;
    MPI_Allreduce(MPI_IN_PLACE, part, n, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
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

void tnt_mpi_finalize(void) {}
int tnt_mpi_all(int ok) { return ok != 0; }
int tnt_mpi_any(int flag) { return flag != 0; }
static void (*const allreduce_sum)(double *, int, void *) = NULL;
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
