/* Cross-check dumper: writes a model's URDF and prints tentou's dynamics at random states as
 * JSON lines, for test/crosscheck_pinocchio.py to compare with Pinocchio and MuJoCo.
 *
 *   crosscheck_dump URDF_OUT NSTATES SEED [BODY.yaml]
 *
 * The model is BODY.yaml when given (tn_model_load), a robot when it ends in .urdf
 * (tn_urdf_load), else the builder's test body (crosscheck_model.h).
 * The first line describes the model (sizes, gravity, DOF names in tentou's order); each
 * further line is one state: q, v (random, unit root quaternion), tau (random) with
 * qacc = ABA(q, v, tau), a (random) with rnea = RNEA(q, v, a), M = CRBA(q) row-major, and
 * xfrc (random link forces: world force, world torque about the link origin) with
 * qacc_x = ABA(q, v, tau, xfrc) and the link poses link_rot (row-major) and link_pos. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tentou.h"
#include "tentou/urdf.h"
#include "crosscheck_model.h"

static void print_array(const char *key, const double *x, int n, int last)
{
    int i;
    printf("\"%s\": [", key);
    for (i = 0; i < n; i++)
        printf("%s%.17g", i ? ", " : "", x[i]);
    printf("]%s", last ? "" : ", ");
}

static int is_urdf(const char *path)
{
    size_t n = strlen(path);
    return n > 5 && strcmp(path + n - 5, ".urdf") == 0;
}

int main(int argc, char **argv)
{
    static tn_model model;
    static double M[TN_MAX_NV * TN_MAX_NV];
    static double xfrc[TN_MAX_LINKS][6], rot[TN_MAX_LINKS * 9], pos[TN_MAX_LINKS * 3];
    double tau[TN_MAX_NV], a[TN_MAX_NV], qacc[TN_MAX_NV], qacc_x[TN_MAX_NV], out[TN_MAX_NV];
    tn_model *m = &model;
    tn_state *s;
    tn_error err;
    uint64_t rng;
    int n, k, i, j;

    if (argc != 4 && argc != 5) {
        fprintf(stderr, "usage: crosscheck_dump URDF_OUT NSTATES SEED [BODY.yaml]\n");
        return 2;
    }
    n = atoi(argv[2]);
    rng = (uint64_t)strtoull(argv[3], NULL, 10);
    if ((argc < 5 ? xc_build_model(m, &err)
         : is_urdf(argv[4]) ? tn_urdf_load(m, argv[4], NULL, NULL, &err)
                            : tn_model_load(m, argv[4], NULL, &err)) != TN_OK ||
        tn_urdf_write(m, argv[1], &err) != TN_OK) {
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
    /* the DOF whose URDF joint a link hangs from (its last one), -1 for the root */
    printf("], \"link_dof\": [");
    for (j = 0; j < m->nlink; j++)
        printf("%s%d", j ? ", " : "", j ? m->link_dof_adr[j] + m->link_dof_num[j] - 1 : -1);
    printf("]}\n");

    for (k = 0; k < n; k++) {
        xc_random_state(m, s, &rng);
        for (i = 0; i < m->nv; i++) {
            tau[i] = 20.0 * xc_gauss(&rng);
            a[i] = 5.0 * xc_gauss(&rng);
        }
        for (j = 0; j < m->nlink; j++)
            for (i = 0; i < 6; i++)
                xfrc[j][i] = 30.0 * xc_gauss(&rng);
        tn_aba(m, s, tau, (const double(*)[6])xfrc, qacc_x);
        for (j = 0; j < m->nlink; j++) {
            memcpy(rot + 9 * j, s->link_rot[j], sizeof s->link_rot[j]);
            memcpy(pos + 3 * j, s->link_pos[j], sizeof s->link_pos[j]);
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
        print_array("M", M, m->nv * m->nv, 0);
        print_array("xfrc", xfrc[0], 6 * m->nlink, 0);
        print_array("qacc_x", qacc_x, m->nv, 0);
        print_array("link_rot", rot, 9 * m->nlink, 0);
        print_array("link_pos", pos, 3 * m->nlink, 1);
        printf("}\n");
    }
    tn_state_free(s);
    return ferror(stdout) ? 1 : 0;
}
