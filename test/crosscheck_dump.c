/* Cross-check dumper: writes a model's URDF and prints tentou's dynamics at random states as
 * JSON lines, for test/crosscheck_pinocchio.py to compare with Pinocchio and MuJoCo.
 *
 *   crosscheck_dump URDF_OUT NSTATES SEED
 *
 * The first line describes the model (sizes, gravity, DOF names in tentou's order); each
 * further line is one state: q, v (random, unit root quaternion), tau (random) with
 * qacc = ABA(q, v, tau), a (random) with rnea = RNEA(q, v, a), and M = CRBA(q) row-major. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "tentou.h"
#include "tentou/urdf.h"
#include "crosscheck_model.h"

/* splitmix64: a small, portable generator so the states do not depend on the C library */
static double uniform(uint64_t *st)
{
    uint64_t z = (*st += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

static double gauss(uint64_t *st)
{
    double u = uniform(st), w = uniform(st);
    return sqrt(-2.0 * log(u + 1e-300)) * cos(6.283185307179586 * w);
}

static void print_array(const char *key, const double *x, int n, int last)
{
    int i;
    printf("\"%s\": [", key);
    for (i = 0; i < n; i++)
        printf("%s%.17g", i ? ", " : "", x[i]);
    printf("]%s", last ? "" : ", ");
}

int main(int argc, char **argv)
{
    static tn_model model;
    static double M[TN_MAX_NV * TN_MAX_NV];
    double tau[TN_MAX_NV], a[TN_MAX_NV], qacc[TN_MAX_NV], out[TN_MAX_NV];
    tn_model *m = &model;
    tn_state *s;
    tn_error err;
    uint64_t rng;
    int n, k, i, j;

    if (argc != 4) {
        fprintf(stderr, "usage: crosscheck_dump URDF_OUT NSTATES SEED\n");
        return 2;
    }
    n = atoi(argv[2]);
    rng = (uint64_t)strtoull(argv[3], NULL, 10);
    if (xc_build_model(m, &err) != TN_OK || tn_urdf_write(m, argv[1], &err) != TN_OK) {
        char msg[600];
        tn_error_format(&err, msg, sizeof msg);
        fprintf(stderr, "crosscheck_dump: %s\n", msg);
        return 1;
    }
    s = tn_state_new(m);
    if (!s)
        return 1;

    printf("{\"model\": \"%s\", \"nq\": %d, \"nv\": %d, \"floating\": %d, ", m->name, m->nq, m->nv,
           m->floating);
    print_array("gravity", m->opt.gravity, 3, 0);
    printf("\"dofs\": [");
    for (j = 0; j < m->ndof; j++)
        printf("%s\"%s\"", j ? ", " : "", m->dof_name[j]);
    printf("]}\n");

    for (k = 0; k < n; k++) {
        int base = m->floating ? 7 : 0;
        if (m->floating) {
            double nrm = 0;
            for (i = 0; i < 3; i++)
                s->q[i] = 2 * uniform(&rng) - 1;
            for (i = 3; i < 7; i++) {
                s->q[i] = gauss(&rng);
                nrm += s->q[i] * s->q[i];
            }
            for (i = 3; i < 7; i++)
                s->q[i] /= sqrt(nrm);
        }
        for (j = 0; j < m->ndof; j++)
            s->q[base + j] = 3.0 * (2 * uniform(&rng) - 1); /* beyond the ranges on purpose */
        for (i = 0; i < m->nv; i++) {
            s->v[i] = 2.0 * gauss(&rng);
            tau[i] = 20.0 * gauss(&rng);
            a[i] = 5.0 * gauss(&rng);
        }
        tn_aba(m, s, tau, NULL, qacc);
        tn_rnea(m, s, a, NULL, out);
        tn_crba(m, s, M);
        printf("{");
        print_array("q", s->q, m->nq, 0);
        print_array("v", s->v, m->nv, 0);
        print_array("tau", tau, m->nv, 0);
        print_array("qacc", qacc, m->nv, 0);
        print_array("a", a, m->nv, 0);
        print_array("rnea", out, m->nv, 0);
        print_array("M", M, m->nv * m->nv, 1);
        printf("}\n");
    }
    tn_state_free(s);
    return ferror(stdout) ? 1 : 0;
}
