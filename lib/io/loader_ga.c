/* GA parameter files for `tentou evolve --ga FILE` (tentou/fitness.h; schema: docs/evolve.md). */
#include "tentou/fitness.h"
#include "loader_yaml.h"

#include <limits.h>
#include <stdint.h>

/* an optional integer member within [lo, hi] */
static tn_status key_int(const tni_yfile *f, const tni_ynode *map, const char *key, long lo,
                         long hi, int *out, tn_error *err)
{
    const tni_ynode *n = tni_yaml_get(map, key);
    long v;
    tn_status st;
    if (!n)
        return TN_OK;
    if ((st = tni_yaml_integer(f, n, &v, err)))
        return st;
    if (v < lo || v > hi)
        return tni_yaml_error(f, n, err, "'%s' must be within %ld .. %ld", key, lo, hi);
    *out = (int)v;
    return TN_OK;
}

tn_status tn_ga_params_load(tn_ga_params *p, const char *path, tn_error *err)
{
    static const char *const keys[] = {"population", "generations", "tournament", "crossover",
                                       "sbx_eta", "blx_alpha", "crossover_prob",
                                       "mutation_eta", "mutation_prob", "elites", "seed",
                                       "threads", "init_spread", NULL};
    static const char *const crossovers[] = {"sbx", "blx", NULL};
    tni_yfile f;
    tn_ga_params out = *p;
    const tni_ynode *n;
    long seed;
    tn_status st;
    if ((st = tni_yaml_load(&f, path, err)))
        return st;
    if ((st = tni_yaml_map(&f, f.root, keys, err)) ||
        (st = key_int(&f, f.root, "population", 2, TN_GA_MAX_POPULATION, &out.population, err)) ||
        (st = key_int(&f, f.root, "generations", 0, INT_MAX, &out.generations, err)) ||
        (st = key_int(&f, f.root, "tournament", 1, TN_GA_MAX_POPULATION, &out.tournament, err)) ||
        (st = tni_yaml_key_enum(&f, f.root, "crossover", 0, crossovers, &out.crossover, err)) ||
        (st = tni_yaml_key_positive(&f, f.root, "sbx_eta", 0, &out.sbx_eta, err)) ||
        (st = tni_yaml_key_nonnegative(&f, f.root, "blx_alpha", 0, &out.blx_alpha, err)) ||
        (st = tni_yaml_key_nonnegative(&f, f.root, "crossover_prob", 0, &out.crossover_prob,
                                       err)) ||
        (st = tni_yaml_key_positive(&f, f.root, "mutation_eta", 0, &out.mutation_eta, err)) ||
        (st = tni_yaml_key_number(&f, f.root, "mutation_prob", 0, &out.mutation_prob, err)) ||
        (st = key_int(&f, f.root, "elites", 0, TN_GA_MAX_POPULATION - 1, &out.elites, err)) ||
        (st = key_int(&f, f.root, "threads", 0, 4096, &out.threads, err)) ||
        (st = tni_yaml_key_nonnegative(&f, f.root, "init_spread", 0, &out.init_spread, err)))
        goto done;
    if ((n = tni_yaml_get(f.root, "init_spread")) && out.init_spread > 1.0) {
        st = tni_yaml_error(&f, n, err, "'init_spread' must be within [0, 1]");
        goto done;
    }
    if ((n = tni_yaml_get(f.root, "crossover_prob")) && out.crossover_prob > 1.0) {
        st = tni_yaml_error(&f, n, err, "'crossover_prob' must be within [0, 1]");
        goto done;
    }
    if ((n = tni_yaml_get(f.root, "mutation_prob")) && out.mutation_prob > 1.0) {
        st = tni_yaml_error(&f, n, err, "'mutation_prob' must be at most 1 (negative: 1/genes)");
        goto done;
    }
    if ((n = tni_yaml_get(f.root, "seed"))) {
        if ((st = tni_yaml_integer(&f, n, &seed, err)))
            goto done;
        if (seed < 0) {
            st = tni_yaml_error(&f, n, err, "'seed' must be a non-negative integer");
            goto done;
        }
        out.seed = (uint64_t)seed;
    }
    *p = out;
done:
    tni_yaml_free(&f);
    return st;
}
