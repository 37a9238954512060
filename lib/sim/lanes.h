/* Lanes: several episodes of one scenario stepped side by side, one per SIMD lane -- what the
 * GA's evaluations run on (lib/evolve/fitness.c). 8 lanes with AVX-512 (lanes8.c), 4 with
 * AVX2 (lanes4.c), chosen at run time from the processor; elsewhere the one-by-one path runs.
 * Each lane's damage is bit-identical to tn_episode_run's for the same genome. */
#ifndef TENTOU_LANES_H
#define TENTOU_LANES_H

#include <stddef.h>
#include <stdint.h>

#include "tentou/scenario.h"

/* x86 builds compile lanes4.c and lanes8.c for their instructions (the Makefile) */
#if (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__)
#define TNI_LANES_X86 1
#else
#define TNI_LANES_X86 0
#endif

/* What a source that is more than genomes (the sweep's falls, lib/study) sees of each lane's
 * episode, all optional. */
typedef struct tnl_watch {
    /* when ticket is loaded: its own pushes (on the scenario's links, in their order; given
     * the scenario's) and reaction onset (given the scenario's) */
    void (*input)(void *user, int ticket, tn_push push[TN_MAX_PUSHES], double *onset);
    /* its state at the start and after every step, as tn_episode_run's frame callback sees it
     * at a record rate of one per step: time, q, v, link_pos, link_rot, link_vel, and the
     * floor forces (link_floor_force; zero at the start). Non-zero ends the episode
     * (TN_END_CALLER). */
    int (*step)(void *user, int ticket, const tn_model *m, const tn_state *s);
    /* its end, before put: TN_OK or TN_ERR_NONFINITE (the step blew up), why, and its last
     * state as step saw it (NULL after a blow-up) */
    void (*end)(void *user, int ticket, tn_status status, tn_episode_end why,
                const tn_state *last);
    /* what the coming step reads of the state it will see, asked with that state holding its
     * time and vertical floor forces (link_floor_force[l][2]): the links whose link_pos,
     * link_rot and link_vel it reads (a bit per link), and *coords (0 on entry) set when it
     * reads q, v or the horizontal floor forces. Only that is copied out of the lanes, the
     * rest of the state is stale; NULL: the whole state. end always sees the whole state. */
    uint64_t (*reads)(void *user, int ticket, const tn_model *m, const tn_state *s,
                      int *coords);
} tnl_watch;

/* Where a lane's genomes come from and its damages go (the GA's queue, through fitness.c). */
typedef struct tnl_source {
    int (*take)(void *user, double *genes); /* next genome into genes: its ticket, -1 if none */
    void (*put)(void *user, int ticket, double damage); /* +inf when the episode failed */
    void *user;
    const tnl_watch *watch; /* NULL: the scenario's pushes and onset, nothing watched */
} tnl_source;

/* The widest lanes that can run scenario sc on this processor, at most `most`: 8, 4, or 1
 * (none: rk4, a floating root and a settled start are needed, and the instructions). */
int tni_lanes_width(const tn_scenario *sc, int most);
/* What runs at that width, in words ("8 lanes (AVX-512)", "one by one"). */
const char *tni_lanes_name(int width);
/* A lane state of that width (4 or 8), aligned for its vectors; NULL when out of memory. */
void *tni_lanes_new(int width);
void tni_lanes_free(void *s);
/* Runs the episode of every genome src gives, `width` at a time on state s, refilling a lane
 * as soon as its episode ends. */
void tni_lanes_run(int width, const tn_scenario *sc, void *s, const tnl_source *src);

/* the two widths (lanes4.c, lanes8.c): the size of their state, their run */
size_t tni_lanes4_size(void);
void tni_lanes4_run(const tn_scenario *sc, void *s, const tnl_source *src);
size_t tni_lanes8_size(void);
void tni_lanes8_run(const tn_scenario *sc, void *s, const tnl_source *src);

#endif
