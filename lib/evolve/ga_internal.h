/* Internal: the GA's state, shared by ga.c (set-up, run), ga_ops.c (breeding) and
 * ga_checkpoint.c (save, load). Not installed. */
#ifndef TENTOU_GA_INTERNAL_H
#define TENTOU_GA_INTERNAL_H

#include "tentou/ga.h"

struct tn_ga {
    /* the problem (copied), in search coordinates: ln(value) for log-scale genes */
    int ngene;
    int pop;                   /* params.population */
    tn_ga_params par;          /* params with mutation_prob and threads resolved */
    double *lo, *hi;           /* (ngene) search bounds */
    double *lo_real, *hi_real; /* (ngene) bounds in real units, for clamping decoded values */
    unsigned char *logs;       /* (ngene) 1: log-scale gene */
    double *center;            /* (ngene) centre of the initial population, search coordinates */
    tn_ga_fitness fitness;
    tn_ga_fitness_many fitness_many;
    void *user;
    int share_index, share_count; /* this process's share of each generation (share_count >= 1) */
    void (*share)(double *part, int n, void *user);
    void *share_user;
    uint64_t fingerprint;      /* the caller's problem hash */
    uint64_t bounds_hash;      /* our own hash of ngene, bounds and log flags */
    int threads;               /* resolved worker count */

    /* the state a checkpoint carries */
    int generation;            /* generations completed, -1 before generation 0 is evaluated */
    double *genes;             /* (pop x ngene) current population, search coordinates */
    double *fit;               /* (pop) fitness, NaN while not evaluated */
    double *best_genes;        /* (ngene) best genome seen, search coordinates */
    double best_fit;           /* its fitness, +inf before any evaluation */
    long evaluations;          /* individuals given a fitness so far (the elites carried over
                                  not counted): fitness calls and inherited fitnesses */
    double seconds;            /* wall-clock search time of completed generations */

    /* scratch */
    double *next_genes;        /* (pop x ngene) the generation being bred */
    double *next_fit;          /* (pop) */
    double *spare;             /* (ngene) the second child of a pair that has no slot */
    int *order;                /* (pop) indices sorted by (fitness, index) */
    int *rank;                 /* (pop) position of each individual in order */
    double *decoded;           /* (threads x ngene) genes in real units, one row per worker */
    unsigned char *mine;       /* (pop) 1: this process evaluates individual i now */
    double *part;              /* (pop) this process's new fitness values, for share */
    tn_ga_queue *queue;        /* the generation's genomes for fitness_many */
    int inherited;             /* children of the last breeding that took a parent's fitness */
};

/* Draws the initial population (generation 0) into ga->genes; fitness becomes NaN. */
void tni_ga_init_population(tn_ga *ga);
/* Breeds generation ga->generation + 1 from the evaluated current one into ga->genes/fit:
 * elites keep their fitness, a child identical to a parent takes its fitness (counted in
 * ga->inherited), the other children get NaN (to be evaluated). */
void tni_ga_breed(tn_ga *ga);
/* Genes of one genome from search coordinates to real units. */
void tni_ga_decode(const tn_ga *ga, const double *search, double *real);

/* The queue of fitness_many (ga_queue.c): created with the GA, rewound every generation. */
tn_ga_queue *tni_ga_queue_new(tn_ga *ga);
void tni_ga_queue_free(tn_ga_queue *q);
void tni_ga_queue_rewind(tn_ga_queue *q);

#endif
