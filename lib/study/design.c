/* The design of a study: every fall's values from the variables' levels or distributions. */
#include "tentou/rng.h"
#include "tentou/study.h"

#include <math.h>
#include <stdlib.h>

/* standard normal CDF */
static double phi(double z)
{
    return 0.5 * erfc(-z / sqrt(2.0));
}

/* the value at probability u in [0, 1) of variable v: a level, or the distribution's quantile
 * (the normal's by bisection on its CDF, within its truncation) */
static double quantile(const tn_study_var *v, double u)
{
    if (v->form == TN_FORM_LEVELS) {
        int k = (int)(u * v->nlevel);
        return v->level[k < v->nlevel ? k : v->nlevel - 1];
    }
    if (v->form == TN_FORM_UNIFORM)
        return v->a + u * (v->b - v->a);
    {
        double lo = (v->lo - v->a) / v->b, hi = (v->hi - v->a) / v->b;
        double p = phi(lo) + u * (phi(hi) - phi(lo)), a = lo, b = hi;
        int it;
        for (it = 0; it < 80; it++) {
            double mid = 0.5 * (a + b);
            if (phi(mid) < p)
                a = mid;
            else
                b = mid;
        }
        return v->a + v->b * 0.5 * (a + b);
    }
}

/* a random permutation of [0, n) for variable id (Fisher-Yates on its own stream) */
static void permutation(const tn_study *st, int id, long *perm)
{
    tn_rng r = tn_rng_stream(st->seed, 0x1a7c0000u + (uint64_t)id, (uint64_t)st->samples);
    long i;
    for (i = 0; i < st->samples; i++)
        perm[i] = i;
    for (i = st->samples - 1; i > 0; i--) {
        long j = (long)tn_rng_below(&r, (uint64_t)i + 1), t = perm[i];
        perm[i] = perm[j];
        perm[j] = t;
    }
}

/* the mass from the body mass index when the study gives it, else the index of the mass */
static void pair_mass(const tn_study *st, tn_fall_values *fv, long n)
{
    long i;
    for (i = 0; i < n; i++) {
        double *v = fv[i].v, s2 = v[TN_VAR_STATURE] * v[TN_VAR_STATURE];
        if (st->mass_from_bmi)
            v[TN_VAR_MASS] = v[TN_VAR_BMI] * s2;
        else
            v[TN_VAR_BMI] = v[TN_VAR_MASS] / s2;
    }
}

tn_fall_values *tn_study_falls(const tn_study *st)
{
    long n = st->samples, i, *perm = NULL;
    tn_fall_values *out = malloc(sizeof *out * (size_t)(n > 0 ? n : 1));
    int id, k;
    if (!out)
        return NULL;
    if (st->design == TN_DESIGN_GRID) {
        for (i = 0; i < n; i++) {
            long rest = i;
            for (id = 0; id < TN_VAR_COUNT; id++)
                out[i].v[id] = st->var[id].level[0];
            for (k = st->nvar - 1; k >= 0; k--) { /* the last named varies fastest */
                const tn_study_var *v = &st->var[st->order[k]];
                out[i].v[st->order[k]] = v->level[rest % v->nlevel];
                rest /= v->nlevel;
            }
        }
        pair_mass(st, out, n);
        return out;
    }
    if (st->design == TN_DESIGN_LHS && !(perm = malloc(sizeof *perm * (size_t)n))) {
        free(out);
        return NULL;
    }
    for (id = 0; id < TN_VAR_COUNT; id++) {
        const tn_study_var *v = &st->var[id];
        if (st->design == TN_DESIGN_LHS)
            permutation(st, id, perm);
        for (i = 0; i < n; i++) {
            tn_rng r = tn_rng_stream(st->seed, (uint64_t)i, (uint64_t)id);
            double u = tn_rng_uniform(&r);
            if (st->design == TN_DESIGN_LHS)
                u = ((double)perm[i] + u) / (double)n;
            out[i].v[id] = v->nlevel == 1 && v->form == TN_FORM_LEVELS ? v->level[0]
                                                                        : quantile(v, u);
        }
    }
    free(perm);
    pair_mass(st, out, n);
    return out;
}
