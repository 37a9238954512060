/* GA checkpoints (lib/evolve/ga_checkpoint.c), loaded into a GA of a small fixed problem.
 * TN_FUZZ_SEED=PATH writes a valid checkpoint of that problem to PATH first (the corpus seed). */
#include "fuzz.h"

#include "tentou.h"

#include <stdlib.h>
#include <string.h>

static tn_ga *ga;

static double sphere(const double *g, int n, void *user, int worker)
{
    double s = 0;
    int i;
    (void)user;
    (void)worker;
    for (i = 0; i < n; i++)
        s += g[i] * g[i];
    return s;
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    static const double lo[3] = {-1, -1, 0.1}, hi[3] = {1, 1, 10};
    static const unsigned char logs[3] = {0, 0, 1};
    tn_ga_problem pr;
    tn_ga_params p;
    const char *seed = getenv("TN_FUZZ_SEED");
    (void)argc;
    (void)argv;
    memset(&pr, 0, sizeof pr);
    pr.ngene = 3;
    pr.lo = lo;
    pr.hi = hi;
    pr.log_scale = logs;
    pr.fitness = sphere;
    pr.fingerprint = 0x7e47f022u;
    tn_ga_params_default(&p);
    p.population = 8;
    p.elites = 1;
    p.tournament = 2;
    p.generations = 2;
    p.threads = 1;
    if (tn_ga_new(&ga, &pr, &p, NULL))
        abort();
    if (seed) {
        tn_ga_run_opts o = {0};
        o.checkpoint = seed;
        if (tn_ga_run(ga, &o, NULL) != TN_OK)
            abort();
    }
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = tnf_input_file("input.ckpt", data, size);
    if (path)
        tn_ga_load(ga, path, NULL);
    return 0;
}
