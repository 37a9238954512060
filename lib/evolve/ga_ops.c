/* GA breeding: initial population, tournament selection, SBX / BLX-alpha crossover,
 * polynomial mutation, elitism (their sources are cited in tentou/ga.h). Single-threaded:
 * every random draw of generation g comes from the stream (seed, g, pair), so breeding is
 * reproducible whatever happened in the parallel evaluation. */
#include "ga_internal.h"

#include "tentou/rng.h"

#include <math.h>
#include <string.h>

static double clamp(double x, double lo, double hi)
{
    return x < lo ? lo : x > hi ? hi : x;
}

void tni_ga_decode(const tn_ga *ga, const double *search, double *real)
{
    int j;
    for (j = 0; j < ga->ngene; j++)
        real[j] = ga->logs[j] ? clamp(exp(search[j]), ga->lo_real[j], ga->hi_real[j]) : search[j];
}

/* A deviate of mean 0 and sd 1, bounded at +-2 sqrt(3): the Irwin-Hall sum of four uniforms,
 * centred and scaled. Plain arithmetic and sqrt only (IEEE-exact), so the same seed gives the
 * same bits on every libm. */
static double bounded_normal(tn_rng *r)
{
    double sum = tn_rng_uniform(r) + tn_rng_uniform(r) + tn_rng_uniform(r) + tn_rng_uniform(r);
    return (sum - 2.0) * sqrt(3.0);
}

void tni_ga_init_population(tn_ga *ga)
{
    int i, j;
    double spread = ga->par.init_spread;
    for (i = 0; i < ga->pop; i++) {
        tn_rng r = tn_rng_stream(ga->par.seed, 0, (uint64_t)i);
        double *x = ga->genes + (size_t)i * ga->ngene;
        for (j = 0; j < ga->ngene; j++) {
            double width = ga->hi[j] - ga->lo[j], v;
            if (spread > 0.0)
                v = ga->center[j] + spread * width * bounded_normal(&r);
            else
                v = ga->lo[j] + tn_rng_uniform(&r) * width;
            x[j] = clamp(v, ga->lo[j], ga->hi[j]);
        }
        ga->fit[i] = NAN;
    }
}

/* stable insertion sort of indices by fitness (fitness is never NaN here), ties by index */
static void sort_by_fitness(tn_ga *ga)
{
    int i, k;
    for (i = 0; i < ga->pop; i++) {
        int v = i;
        for (k = i; k > 0 && ga->fit[ga->order[k - 1]] > ga->fit[v]; k--)
            ga->order[k] = ga->order[k - 1];
        ga->order[k] = v;
    }
    for (i = 0; i < ga->pop; i++)
        ga->rank[ga->order[i]] = i;
}

/* the best (lowest rank) of `tournament` individuals drawn with replacement */
static int tournament(const tn_ga *ga, tn_rng *r)
{
    int t, best = (int)tn_rng_below(r, (uint64_t)ga->pop);
    for (t = 1; t < ga->par.tournament; t++) {
        int c = (int)tn_rng_below(r, (uint64_t)ga->pop);
        if (ga->rank[c] < ga->rank[best])
            best = c;
    }
    return best;
}

/* the spread factor of bounded SBX on one side: beta = 1 + 2 (distance to bound) / (y2 - y1) */
static double sbx_betaq(double beta, double eta, double u)
{
    double alpha = 2.0 - pow(beta, -(eta + 1.0));
    if (u <= 1.0 / alpha)
        return pow(u * alpha, 1.0 / (eta + 1.0));
    return pow(1.0 / (2.0 - u * alpha), 1.0 / (eta + 1.0));
}

/* bounded SBX (Deb & Agrawal 1995, the variant of the NSGA-II code): each gene is crossed with
 * probability 1/2, children placed symmetrically so that both stay inside the bounds */
static void sbx(const tn_ga *ga, double *c1, double *c2, tn_rng *r)
{
    double eta = ga->par.sbx_eta;
    int j;
    for (j = 0; j < ga->ngene; j++) {
        double yl = ga->lo[j], yu = ga->hi[j], y1, y2, b1, b2, u, v1, v2;
        if (tn_rng_uniform(r) >= 0.5)
            continue;
        y1 = c1[j] < c2[j] ? c1[j] : c2[j];
        y2 = c1[j] < c2[j] ? c2[j] : c1[j];
        if (!(y2 - y1 > 1e-14 * (yu - yl)))
            continue; /* (nearly) equal parents: nothing to spread */
        u = tn_rng_uniform(r);
        b1 = sbx_betaq(1.0 + 2.0 * (y1 - yl) / (y2 - y1), eta, u);
        b2 = sbx_betaq(1.0 + 2.0 * (yu - y2) / (y2 - y1), eta, u);
        v1 = clamp(0.5 * ((y1 + y2) - b1 * (y2 - y1)), yl, yu);
        v2 = clamp(0.5 * ((y1 + y2) + b2 * (y2 - y1)), yl, yu);
        if (tn_rng_uniform(r) < 0.5) {
            c1[j] = v2;
            c2[j] = v1;
        } else {
            c1[j] = v1;
            c2[j] = v2;
        }
    }
}

/* BLX-alpha: each child gene uniform in [min - alpha d, max + alpha d], d = |p1 - p2| */
static void blx(const tn_ga *ga, double *c1, double *c2, tn_rng *r)
{
    double a = ga->par.blx_alpha;
    int j;
    for (j = 0; j < ga->ngene; j++) {
        double y1 = c1[j] < c2[j] ? c1[j] : c2[j];
        double y2 = c1[j] < c2[j] ? c2[j] : c1[j];
        double lo = y1 - a * (y2 - y1), hi = y2 + a * (y2 - y1);
        c1[j] = clamp(lo + tn_rng_uniform(r) * (hi - lo), ga->lo[j], ga->hi[j]);
        c2[j] = clamp(lo + tn_rng_uniform(r) * (hi - lo), ga->lo[j], ga->hi[j]);
    }
}

/* polynomial mutation, bounded form (Deb's NSGA-II code): the perturbation shrinks toward
 * whichever bound is near, so the child never needs clipping except for rounding */
static void mutate(const tn_ga *ga, double *x, tn_rng *r)
{
    double eta = ga->par.mutation_eta, pw = 1.0 / (eta + 1.0);
    int j;
    for (j = 0; j < ga->ngene; j++) {
        double yl = ga->lo[j], yu = ga->hi[j], y = x[j], d1, d2, u, dq;
        if (tn_rng_uniform(r) >= ga->par.mutation_prob || !(yu > yl))
            continue;
        d1 = (y - yl) / (yu - yl);
        d2 = (yu - y) / (yu - yl);
        u = tn_rng_uniform(r);
        if (u < 0.5) {
            double val = 2.0 * u + (1.0 - 2.0 * u) * pow(1.0 - d1, eta + 1.0);
            dq = pow(val, pw) - 1.0;
        } else {
            double val = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * pow(1.0 - d2, eta + 1.0);
            dq = 1.0 - pow(val, pw);
        }
        x[j] = clamp(y + dq * (yu - yl), yl, yu);
    }
}

/* The fitness of a child that is bit for bit one of its parents -- neither crossover nor
 * mutation changed a gene, as for about 6 % of the children with the default rates -- is
 * that parent's: the fitness depends only on the genes (tentou/ga.h), so evaluating it again
 * could only give the same number. NaN (to be evaluated) for any other child. */
static double inherited(const tn_ga *ga, const double *child, int a, int b)
{
    size_t bytes = (size_t)ga->ngene * sizeof(double);
    if (memcmp(child, ga->genes + (size_t)a * ga->ngene, bytes) == 0)
        return ga->fit[a];
    if (memcmp(child, ga->genes + (size_t)b * ga->ngene, bytes) == 0)
        return ga->fit[b];
    return NAN;
}

void tni_ga_breed(tn_ga *ga)
{
    size_t n = (size_t)ga->ngene, bytes = n * sizeof(double);
    uint64_t gen = (uint64_t)ga->generation + 1, pair = 0;
    int slot, e;
    double *swap;

    sort_by_fitness(ga);
    for (e = 0; e < ga->par.elites; e++) {
        memcpy(ga->next_genes + (size_t)e * n, ga->genes + (size_t)ga->order[e] * n, bytes);
        ga->next_fit[e] = ga->fit[ga->order[e]];
    }
    for (slot = ga->par.elites; slot < ga->pop; pair++) {
        tn_rng r = tn_rng_stream(ga->par.seed, gen, pair);
        int a = tournament(ga, &r), b = tournament(ga, &r);
        double *c1 = ga->next_genes + (size_t)slot * n;
        double *c2 = slot + 1 < ga->pop ? c1 + n : ga->spare;
        memcpy(c1, ga->genes + (size_t)a * n, bytes);
        memcpy(c2, ga->genes + (size_t)b * n, bytes);
        if (tn_rng_uniform(&r) < ga->par.crossover_prob) {
            if (ga->par.crossover == TN_GA_BLX)
                blx(ga, c1, c2, &r);
            else
                sbx(ga, c1, c2, &r);
        }
        mutate(ga, c1, &r);
        mutate(ga, c2, &r);
        ga->next_fit[slot++] = inherited(ga, c1, a, b);
        if (slot < ga->pop)
            ga->next_fit[slot++] = inherited(ga, c2, a, b);
    }
    for (ga->inherited = 0, slot = ga->par.elites; slot < ga->pop; slot++)
        ga->inherited += !isnan(ga->next_fit[slot]);
    swap = ga->genes;
    ga->genes = ga->next_genes;
    ga->next_genes = swap;
    swap = ga->fit;
    ga->fit = ga->next_fit;
    ga->next_fit = swap;
}
