/* Running past one machine: the tentou program's view of MPI (built with `make MPI=1`, which
 * compiles tools/ with mpicc and TN_MPI; the library itself never sees MPI). Without MPI there
 * is one rank and every call is trivial, so the commands read the same either way.
 *
 * Every rank runs the same command on the same files; the work of each generation or study is
 * shared (tn_ga_problem.share), and rank 0 -- the leader -- writes every output, checkpoint
 * and progress line. The ranks read their inputs, and a resumed run's checkpoint, from the same
 * paths, so the output folder must be on a file system they all see (as on any cluster). */
#ifndef TENTOU_TOOLS_MPI_H
#define TENTOU_TOOLS_MPI_H

#include "tentou/ga.h"
#include "tentou/study.h"

/* Starts MPI (once, before anything else reads argv); returns the number of ranks. */
int tnt_mpi_init(int *argc, char ***argv);
/* Ends MPI; every rank calls it before exiting normally. */
void tnt_mpi_finalize(void);
int tnt_mpi_rank(void);   /* this rank, 0 .. tnt_mpi_size()-1 */
int tnt_mpi_size(void);   /* the number of ranks, 1 without MPI */
int tnt_mpi_leader(void); /* 1 on rank 0, the one that writes */
/* 1 when every rank passes ok != 0, else 0 on all of them (a collective call). */
int tnt_mpi_all(int ok);
/* 1 when any rank passes flag != 0, else 0 on all of them (a collective call). */
int tnt_mpi_any(int flag);
/* Shares the GA's evaluations over the ranks (sets pb's share fields when there are several). */
void tnt_mpi_share(tn_ga_problem *pb);
/* alone != 0: from here this rank works by itself (rank 0 of 1, collectives over it alone),
 * for the independent runs of `tentou batch`; 0: back to every rank. */
void tnt_mpi_alone(int alone);
/* Shares a sweep over the ranks (sh's fields; all zero on one rank). A rank other than the
 * leader gets a scratch folder of its own under $TMPDIR (or /tmp) in scratch (size bytes),
 * empty again after the sweep; the caller removes it. -1 when it cannot be made. */
int tnt_mpi_share_sweep(tn_sweep_share *sh, char *scratch, size_t size);
/* One unit of work done (a "generation", a "window" of falls), for TENTOU_MPI_STATS: when set
 * (not to 0) the leader prints at the end the messages and bytes sent per unit. */
void tnt_mpi_unit(const char *unit);
/* The work begins: what was sent until now is counted apart (as "before them"). */
void tnt_mpi_begin(void);
/* "MPI" and the library's version when built with MPI, for --version; NULL without. */
const char *tnt_mpi_name(void);

#endif
