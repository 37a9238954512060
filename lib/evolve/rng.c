/* Counter-based random streams: SplitMix64 keyed by (seed, a, b). */
#include "tentou/rng.h"

#define GOLDEN 0x9e3779b97f4a7c15ULL /* 2^64 / golden ratio, odd: the Weyl increment */

uint64_t tn_rng_mix(uint64_t x)
{
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

tn_rng tn_rng_stream(uint64_t seed, uint64_t a, uint64_t b)
{
    /* chain the key words through the bijective mix so nearby keys land far apart */
    tn_rng r;
    uint64_t h = tn_rng_mix(seed + GOLDEN);
    h = tn_rng_mix(h ^ (a + 0x632be59bd9b4e019ULL));
    h = tn_rng_mix(h ^ (b + 0x85157af5ULL));
    r.state = h;
    return r;
}

uint64_t tn_rng_u64(tn_rng *r)
{
    r->state += GOLDEN;
    return tn_rng_mix(r->state);
}

double tn_rng_uniform(tn_rng *r)
{
    return (double)(tn_rng_u64(r) >> 11) * (1.0 / 9007199254740992.0); /* 2^-53 */
}

uint64_t tn_rng_below(tn_rng *r, uint64_t n)
{
    /* reject the top partial block so every residue is equally likely */
    uint64_t limit = (uint64_t)0 - ((uint64_t)0 - n) % n; /* largest multiple of n, mod 2^64 */
    uint64_t x;
    if (n <= 1)
        return 0;
    do {
        x = tn_rng_u64(r);
    } while (limit != 0 && x >= limit);
    return x % n;
}
