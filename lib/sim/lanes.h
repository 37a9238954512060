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
    /* Optional, for a source that several GAs feed (lib/evolve/fitness_shared.c): the
     * scenario of a ticket's episode, of which its settled start, stance and movable ranges
     * are taken (everything else is the run's scenario's; NULL: the run's), and whether genomes
     * wait now (NULL: take's -1 is final). With `waiting`, an idle lane asks again at every
     * step while genomes wait, and the 8 lanes hand over only once none waits, to a tail that
     * takes no new genome. */
    const tn_scenario *(*scenario)(void *user, int ticket);
    int (*waiting)(void *user);
} tnl_source;

/* One lane's episode in flight, in no width's layout: what a narrower width needs to go on
 * with it bit for bit (its kinematics follow from q and v, as after every step). */
typedef struct tnl_lane {
    int ticket;
    long steps;
    double time, still, onset, quiet_from;
    double q[TN_MAX_NQ], v[TN_MAX_NV];
    double anchor[TN_MAX_CONTACT_POINTS][2];
    unsigned char stuck[TN_MAX_CONTACT_POINTS];
    double floor_force[TN_MAX_LINKS][3], peak[TN_MAX_LINKS];
    double kp[TN_MAX_DOFS], target[TN_MAX_DOFS], range[TN_MAX_DOFS][2], stand[TN_MAX_DOFS];
    double push_from[TN_MAX_PUSHES], push_until[TN_MAX_PUSHES];
    double push_point[TN_MAX_PUSHES][3], push_force[TN_MAX_PUSHES][3];
} tnl_lane;

/* The episodes a width hands to a narrower one at a generation's end. */
#define TNL_NARROW 4
typedef struct tnl_handoff {
    int narrow;               /* in: hand the lanes over once the source gave its last genome
                                 and at most this many lanes run (0: never) */
    int n;                    /* in: episodes to go on with first; out: those handed over */
    tnl_lane lane[TNL_NARROW];
} tnl_handoff;

/* The widest lanes that can run scenario sc on this processor, at most `most`: 8, 4, or 1
 * (none: rk4, a floating root and a settled start are needed, and the instructions). */
int tni_lanes_width(const tn_scenario *sc, int most);
/* What runs at that width, in words ("8 lanes (AVX-512)", "one by one"). */
const char *tni_lanes_name(int width);
/* The lane states of that width (4 or 8), aligned for their vectors: 8 lanes come with 4
 * for the end of a run; NULL when out of memory. */
void *tni_lanes_new(int width);
void tni_lanes_free(void *s);
/* Runs the episode of every genome src gives, `width` at a time on states s, refilling a lane
 * as soon as its episode ends. On 8 lanes, once src has no genome left and at most 4 episodes
 * still run, they go on in 4 lanes, whose step costs about 0.6 of the 8 lanes' on processors
 * that have both: the same bits, less work for the lanes left idle. */
void tni_lanes_run(int width, const tn_scenario *sc, void *s, const tnl_source *src);

/* Whether the 8 lanes of s hand their last episodes to its 4 (on by default); returns how
 * many they hand over then: 4, or 0 (off, 4 lanes already, or no AVX2). Results do not change:
 * this is to compare the paths. */
int tni_lanes_narrow(void *s, int on);
/* Episodes s's 4 lanes have finished for its 8 so far. */
long tni_lanes_handed(const void *s);
/* What runs on s, in words: tni_lanes_name, and the hand-over when there is one. */
const char *tni_lanes_set_name(const void *s);

/* the two widths (lanes4.c, lanes8.c): the size of their state, their run; the run goes on
 * first with the h->n episodes handed over, and hands its own over as h->narrow says */
size_t tni_lanes4_size(void);
void tni_lanes4_run(const tn_scenario *sc, void *s, const tnl_source *src, tnl_handoff *h);
size_t tni_lanes8_size(void);
void tni_lanes8_run(const tn_scenario *sc, void *s, const tnl_source *src, tnl_handoff *h);

#endif
