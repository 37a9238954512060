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

void *tni_lanes_new(int width)
{
    size_t size = 0;
    unsigned char *raw, *at;
#if TNI_LANES_X86
    size = width == 8 ? tni_lanes8_size() : width == 4 ? tni_lanes4_size() : 0;
#else
    (void)width;
#endif
    if (!size || !(raw = malloc(size + LANES_ALIGN + sizeof(void *))))
        return NULL;
    /* the vectors need more alignment than malloc promises: the block's start sits before */
    at = raw + sizeof(void *);
    at += (LANES_ALIGN - (uintptr_t)at % LANES_ALIGN) % LANES_ALIGN;
    memcpy(at - sizeof(void *), &raw, sizeof(void *));
    memset(at, 0, size);
    return at;
}

void tni_lanes_free(void *s)
{
    void *raw;
    if (!s)
        return;
    memcpy(&raw, (unsigned char *)s - sizeof(void *), sizeof(void *));
    free(raw);
}

void tni_lanes_run(int width, const tn_scenario *sc, void *s, const tnl_source *src)
{
#if TNI_LANES_X86
    if (width == 8)
        tni_lanes8_run(sc, s, src);
    else if (width == 4)
        tni_lanes4_run(sc, s, src);
#else
    (void)width;
    (void)sc;
    (void)s;
    (void)src;
#endif
}
