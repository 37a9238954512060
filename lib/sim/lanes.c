/* Lanes: which width runs, and the state of a width (lanes.h). Compiled without the vector
 * instructions, so that it can ask the processor before anything uses them. */
#include "lanes.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define LANES_ALIGN 64 /* an AVX-512 vector */

int tni_lanes_width(const tn_scenario *sc, int most)
{
    const tn_model *m = &sc->model;
    if (!sc->settled || !m->floating || m->opt.integrator != TN_RK4)
        return 1;
#if TNI_LANES_X86
    if (most >= 8 && __builtin_cpu_supports("avx512f"))
        return 8;
    if (most >= 4 && __builtin_cpu_supports("avx2"))
        return 4;
#else
    (void)most;
#endif
    return 1;
}

const char *tni_lanes_name(int width)
{
    return width == 8 ? "8 lanes (AVX-512)" : width == 4 ? "4 lanes (AVX2)" : "one by one";
}

/* what tni_lanes_new gives: a width's state, and for 8 lanes the 4 that finish a run */
typedef struct lanes_set {
    int width, narrow;      /* narrow: 4, or 0 when the processor lacks AVX2 or width is 4 */
    int hand_over;          /* the 8 lanes hand their last episodes to the 4 (tni_lanes_narrow) */
    void *wide, *tail;      /* their states, aligned */
    void *wide_raw, *tail_raw;
    long handed;            /* episodes the 4 lanes finished for the 8 */
    tnl_handoff handoff;
} lanes_set;

/* a state of `size` bytes, aligned for the vectors, into *at; its block, or NULL */
static void *aligned_state(size_t size, void **at)
{
    unsigned char *raw = size ? malloc(size + LANES_ALIGN) : NULL;
    if (!raw)
        return NULL;
    *at = raw + (LANES_ALIGN - (uintptr_t)raw % LANES_ALIGN) % LANES_ALIGN;
    memset(*at, 0, size);
    return raw;
}

void *tni_lanes_new(int width)
{
    lanes_set *set = calloc(1, sizeof *set);
    size_t size = 0, tail = 0;
    if (!set)
        return NULL;
#if TNI_LANES_X86
    size = width == 8 ? tni_lanes8_size() : width == 4 ? tni_lanes4_size() : 0;
    if (width == 8 && __builtin_cpu_supports("avx2"))
        tail = tni_lanes4_size();
#endif
    set->width = width;
    if (!(set->wide_raw = aligned_state(size, &set->wide)) ||
        (tail && !(set->tail_raw = aligned_state(tail, &set->tail)))) {
        tni_lanes_free(set);
        return NULL;
    }
    set->narrow = tail ? TNL_NARROW : 0;
    set->hand_over = 1;
    return set;
}

int tni_lanes_narrow(void *s, int on)
{
    lanes_set *set = s;
    set->hand_over = on != 0;
    return set->narrow && set->hand_over ? set->narrow : 0;
}

long tni_lanes_handed(const void *s)
{
    return ((const lanes_set *)s)->handed;
}

const char *tni_lanes_set_name(const void *s)
{
    const lanes_set *set = s;
    if (set && set->width == 8 && set->narrow && set->hand_over)
        return "8 lanes (AVX-512), a batch's last 4 episodes in 4 lanes (AVX2)";
    return tni_lanes_name(set ? set->width : 1);
}

void tni_lanes_free(void *s)
{
    lanes_set *set = s;
    if (!set)
        return;
    free(set->wide_raw);
    free(set->tail_raw);
    free(set);
}

#if TNI_LANES_X86
static int take_none(void *user, double *genes)
{
    (void)user;
    (void)genes;
    return -1;
}
#endif

void tni_lanes_run(int width, const tn_scenario *sc, void *s, const tnl_source *src)
{
    lanes_set *set = s;
    tnl_handoff *h = &set->handoff;
    h->n = 0;
    h->narrow = 0;
#if TNI_LANES_X86
    if (width == 8 && set->width == 8) {
        h->narrow = set->hand_over ? set->narrow : 0;
        tni_lanes8_run(sc, set->wide, src, h);
        if (h->n > 0) { /* the last few episodes, in 4 lanes, which take no new genome:
                           those that come meanwhile are for the 8 (tnl_source.waiting) */
            tnl_source tail = *src;
            tail.take = take_none;
            tail.waiting = NULL;
            set->handed += h->n;
            h->narrow = 0;
            tni_lanes4_run(sc, set->tail, &tail, h);
        }
    } else if (width == 4 && set->width == 4) {
        tni_lanes4_run(sc, set->wide, src, h);
    }
#else
    (void)width;
    (void)sc;
    (void)src;
#endif
}
