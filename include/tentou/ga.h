/* tentou: a generic real-coded genetic algorithm (minimisation).
 *
 * The GA knows only a vector of real genes, each with bounds [lo, hi] and optionally a
 * log scale, and a fitness callback (lower is better). Each generation keeps the best
 * `elites` individuals unchanged and breeds the rest: binary tournament selection, SBX
 * (Deb & Agrawal 1995, Complex Systems 9:115-148) or BLX-alpha (Eshelman & Schaffer 1993,
 * Foundations of Genetic Algorithms 2) crossover, polynomial mutation (Deb & Goyal 1996,
 * Computer Science and Informatics 26(4):30-45).
 *
 * Determinism: every random draw happens in the single-threaded breeding step, from a stream
 * keyed by (seed, generation, pair), so a run is bit-identical for any thread count and any
 * order of evaluation; only the fitness evaluations run in parallel. The fitness must depend
 * only on the genes (per-worker scratch must be reset by the callback): a child that is bit
 * for bit one of its parents (no crossover and no mutation changed it) takes the parent's
 * fitness without a call, and counts as evaluated.
 *
 * Log-scale genes are searched in ln(value): the operators see ln(lo) .. ln(hi), the fitness
 * and every accessor see the value itself.
 *
 * Typical use: tn_ga_params_default, fill a tn_ga_problem, tn_ga_new, optionally tn_ga_load
 * to resume, tn_ga_run (with a checkpoint path and a stop flag), tn_ga_best, tn_ga_free. */
#ifndef TENTOU_GA_H
#define TENTOU_GA_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "base.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TN_GA_CHECKPOINT_VERSION 1 /* format version written into and required of checkpoints */
#define TN_GA_MAX_GENES 4096       /* genes per individual */
#define TN_GA_MAX_POPULATION 100000
/* Returned by tn_ga_run when the caller's stop flag ended the run between generations; the
 * state (and the checkpoint, when one is configured) is complete, tn_ga_run resumes it.
 * Distinct from every tn_status. */
#define TN_GA_STOPPED 100

typedef enum tn_ga_crossover {
    TN_GA_SBX = 0, /* simulated binary crossover, bounded variant (index sbx_eta) */
    TN_GA_BLX = 1  /* BLX-alpha: uniform in the parents' interval widened by alpha each side */
} tn_ga_crossover;

/* Search parameters; tn_ga_params_default gives the documented defaults. */
typedef struct tn_ga_params {
    int population;        /* individuals per generation, >= 2; default 30 (the paper) */
    int generations;       /* generations bred after the initial one, >= 0; default 500 */
    int tournament;        /* tournament size, 1 .. population; default 2 */
    int crossover;         /* tn_ga_crossover; default TN_GA_SBX */
    double sbx_eta;        /* SBX distribution index, > 0; default 15 */
    double blx_alpha;      /* BLX widening, >= 0; default 0.5 */
    double crossover_prob; /* probability that a pair is crossed, [0, 1]; default 0.9 */
    double mutation_eta;   /* polynomial mutation index, > 0; default 20 */
    double mutation_prob;  /* per-gene mutation probability, [0, 1]; < 0 means 1/ngene (default) */
    int elites;            /* best individuals copied unchanged, 0 .. population-1; default 1 */
    uint64_t seed;         /* random seed; default 1 */
    int threads;           /* evaluation threads; 0 = all online cores (default 1) */
    double init_spread;    /* the initial population: 0 (default) uniform within the bounds;
                              in (0, 1] around the problem's init_center, each gene offset by
                              init_spread x its search range x a unit-sd bounded normal
                              deviate, clipped to the bounds. Shapes generation 0 only. */
} tn_ga_params;

/* Fitness of one genome (ngene values in real units, not log); lower is better. Called from
 * `worker` in [0, tn_ga_threads()), never from two threads with the same worker at once.
 * A NaN or infinite result counts as +inf (worst). */
typedef double (*tn_ga_fitness)(const double *genes, int ngene, void *user, int worker);

/* The genomes of one generation still without a fitness, shared by the workers. */
typedef struct tn_ga_queue tn_ga_queue;
/* Takes the next genome (ngene values in real units) into genes and returns its ticket, or
 * returns -1 (genes untouched) when none is left. Safe from several workers at once. */
TN_API int tn_ga_queue_take(tn_ga_queue *q, double *genes);
/* Gives the fitness of the genome of `ticket`; NaN or infinite counts as +inf. */
TN_API void tn_ga_queue_put(tn_ga_queue *q, int ticket, double fitness);
/* Optional: many evaluations at once (several genomes side by side, say). Called once per
 * worker and generation; takes genomes from q until it is empty and puts each one's fitness,
 * which must be exactly what `fitness` returns for that genome -- so that results never depend
 * on which path, worker or neighbour evaluated it. */
typedef void (*tn_ga_fitness_many)(tn_ga_queue *q, void *user, int worker);

/* The problem; the arrays are read by tn_ga_new and copied (the caller keeps ownership). */
typedef struct tn_ga_problem {
    int ngene;                     /* genes per individual, 1 .. TN_GA_MAX_GENES */
    const double *lo;              /* (ngene) lower bounds, finite */
    const double *hi;              /* (ngene) upper bounds, finite, >= lo (equal: a fixed gene) */
    const unsigned char *log_scale;/* (ngene) 1: search in ln(value), needs lo > 0; NULL: none */
    tn_ga_fitness fitness;         /* required */
    tn_ga_fitness_many fitness_many; /* optional; used instead of fitness when set */
    void *user;                    /* passed to fitness and fitness_many */
    const double *init_center;     /* (ngene) centre of the initial population in real units
                                      when params.init_spread > 0; NULL: the bounds' middle */
    /* One search shared by several processes (MPI ranks, machines): each runs the same GA with
     * the same parameters and evaluates only its share of every generation -- the k-th genome
     * still without a fitness goes to process k % share_count -- then share(part, n, user)
     * turns part (n: this process's new fitness values, -0.0 elsewhere) into the element-wise
     * sum over the processes (an allreduce; exact in any order, -0.0 being the identity of
     * addition), so that every process holds the same generation and the results are bit for
     * bit those of one process. share NULL: this process evaluates all. */
    int share_index;               /* this process, 0 .. share_count-1 */
    int share_count;               /* processes sharing the search; 0 or 1: none */
    void (*share)(double *part, int n, void *user);
    void *share_user;
    uint64_t fingerprint;          /* caller's hash of everything else that defines the
                                      problem (scenario, model...): a checkpoint with another
                                      fingerprint is refused; see tn_ga_hash */
} tn_ga_problem;

/* What tn_ga_run reports after each generation (the initial population is generation 0). */
typedef struct tn_ga_progress {
    int generation;        /* generations completed: 0 .. generations */
    int generations;       /* generations planned */
    double best;           /* lowest fitness in this generation (+inf if all invalid) */
    double best_ever;      /* lowest fitness seen in the run, resumed runs included */
    double mean;           /* mean of the finite fitness values (NaN if none) */
    double worst;          /* highest finite fitness (NaN if none) */
    double std;            /* population standard deviation of the finite values (NaN if none) */
    int invalid;           /* individuals whose fitness was not finite */
    long evaluations;      /* fitness evaluations so far, resumed runs included */
    long new_evaluations;  /* evaluations made in this generation */
    long inherited;        /* of these, children identical to a parent that took its fitness
                              without a call */
    double seconds;        /* wall-clock seconds of search so far, resumed runs included */
} tn_ga_progress;

/* Called after each generation (after its checkpoint); return 0 to go on, non-zero to stop as
 * if the stop flag had been set. */
typedef int (*tn_ga_callback)(const tn_ga_progress *p, void *user);

/* Options of one tn_ga_run call; all may be zero/NULL. */
typedef struct tn_ga_run_opts {
    const char *checkpoint;           /* saved atomically after every generation; NULL: none */
    volatile sig_atomic_t *stop;      /* non-zero: stop after the current generation */
    tn_ga_callback callback;          /* per-generation report */
    void *callback_user;              /* passed to callback */
} tn_ga_run_opts;

typedef struct tn_ga tn_ga; /* a GA run: problem, parameters, population; opaque */

TN_API void tn_ga_params_default(tn_ga_params *p); /* fills p with the defaults documented above */
/* Checks params against problem and explains the first problem found in err. */
TN_API tn_status tn_ga_check(const tn_ga_problem *problem, const tn_ga_params *params,
                             tn_error *err);
/* Creates a GA (problem and params are copied) with its initial population drawn but not yet
 * evaluated; *out is owned by the caller (tn_ga_free). */
TN_API tn_status tn_ga_new(tn_ga **out, const tn_ga_problem *problem, const tn_ga_params *params,
                           tn_error *err);
TN_API void tn_ga_free(tn_ga *ga); /* frees ga; ga may be NULL */

/* Evaluates and breeds until params.generations are done (or stopped): returns TN_OK when
 * complete, TN_GA_STOPPED when stopped between generations, or a tn_status error (err says
 * why; the state is that of the last completed generation). Starts and ends its threads. */
TN_API int tn_ga_run(tn_ga *ga, const tn_ga_run_opts *opts, tn_error *err);

/* Writes the complete state to path atomically (temp file in the same directory, fsync,
 * rename), as text with hex floats so that every double round-trips exactly. */
TN_API tn_status tn_ga_save(const tn_ga *ga, const char *path, tn_error *err);
/* Replaces ga's state by the checkpoint at path, so tn_ga_run continues bit-identically.
 * Refuses (leaving ga untouched) a file that is truncated or corrupt (checksum), of another
 * format version, of another problem (fingerprint, gene count, bounds) or made with other
 * search parameters; params.generations and params.threads may differ. */
TN_API tn_status tn_ga_load(tn_ga *ga, const char *path, tn_error *err);

TN_API int tn_ga_generation(const tn_ga *ga);  /* generations completed; -1 before the first run */
TN_API int tn_ga_threads(const tn_ga *ga);     /* worker count fitness calls may see */
TN_API long tn_ga_evaluations(const tn_ga *ga);/* fitness evaluations so far */
TN_API int tn_ga_population(const tn_ga *ga);  /* individuals per generation */
TN_API int tn_ga_ngene(const tn_ga *ga);       /* genes per individual */
/* The best genome seen so far (ngene values, real units) into genes (may be NULL); returns
 * its fitness, +inf before any evaluation. */
TN_API double tn_ga_best(const tn_ga *ga, double *genes);
/* Individual i of the current population into genes (may be NULL); returns its fitness
 * (NaN if not evaluated yet). */
TN_API double tn_ga_individual(const tn_ga *ga, int i, double *genes);

/* FNV-1a 64 of n bytes, continuing from h (start with TN_GA_HASH_INIT): a fingerprint helper. */
#define TN_GA_HASH_INIT 0xcbf29ce484222325ULL
TN_API uint64_t tn_ga_hash(uint64_t h, const void *data, size_t n);

#ifdef __cplusplus
}
#endif
#endif
