/* tentou: a small counter-based random number generator.
 *
 * A stream is keyed by (seed, a, b), e.g. (run seed, generation, individual), so that every
 * consumer gets its own reproducible sequence no matter in which order the streams are used.
 * The generator is SplitMix64 (a Weyl sequence through a 64-bit finaliser): fast, with a
 * 2^64 period per stream, good enough for stochastic search, not for cryptography. */
#ifndef TENTOU_RNG_H
#define TENTOU_RNG_H

#include <stdint.h>

#include "base.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One stream; plain value, copy it freely. */
typedef struct tn_rng {
    uint64_t state; /* Weyl counter, advanced by a fixed odd constant per draw */
} tn_rng;

/* The stream keyed by (seed, a, b); different keys give unrelated sequences. */
TN_API tn_rng tn_rng_stream(uint64_t seed, uint64_t a, uint64_t b);
TN_API uint64_t tn_rng_u64(tn_rng *r);            /* the next 64 uniformly random bits */
TN_API double tn_rng_uniform(tn_rng *r);          /* uniform in [0, 1), 53 random bits */
TN_API uint64_t tn_rng_below(tn_rng *r, uint64_t n); /* uniform in [0, n), unbiased; n > 0 */
/* The 64-bit finaliser of SplitMix64: a bijective mix of x (a building block for hashes). */
TN_API uint64_t tn_rng_mix(uint64_t x);

#ifdef __cplusplus
}
#endif
#endif
