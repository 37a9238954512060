/* MJCF cross-check dumper: writes a scenario's MJCF (tentou/mjcf.h) and prints tentou's
 * accelerations at random states as JSON lines, for test/crosscheck_mjcf.py to compare with
 * MuJoCo stepping that file.
 *
 *   crosscheck_mjcf SCENARIO OUT.xml NSTATES SEED
 *
 * The first line describes the model (sizes, DOF names); each further line is one state: q
 * (random root pose, every DOF uniform inside its range, so that tentou's passive torque is
 * its joint friction alone, as MuJoCo's joint damping), v (random), tau (random generalized
 * forces), qacc = ABA(q, v, tau), and qacc_full = ABA(q, v, tau + passive + reflex PD): the
 * forward dynamics of the step without contact, which MuJoCo computes from the file's joint
 * damping and position actuators with ctrl = the reflex targets. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "tentou.h"
#include "crosscheck_model.h"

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
    static tn_scenario sc;
    double tau[TN_MAX_NV], full[TN_MAX_NV], passive[TN_MAX_NV], control[TN_MAX_NV];
    double qacc[TN_MAX_NV], qacc_full[TN_MAX_NV];
    const tn_model *m = &sc.model;
    tn_state *s;
    tn_error err;
    uint64_t rng;
    int n, k, i, j;

    (void)xc_build_model; /* the builder body is crosscheck_dump's; here the scenario's */
    if (argc != 5) {
        fprintf(stderr, "usage: crosscheck_mjcf SCENARIO OUT.xml NSTATES SEED\n");
        return 2;
    }
    n = atoi(argv[3]);
    rng = (uint64_t)strtoull(argv[4], NULL, 10);
    if (tn_scenario_load(&sc, argv[1], NULL, &err) != TN_OK ||
        tn_scenario_prepare(&sc, &err) != TN_OK ||
        tn_mjcf_write(m, &sc, argv[2], &err) != TN_OK) {
        char msg[700];
        tn_error_format(&err, msg, sizeof msg);
        fprintf(stderr, "crosscheck_mjcf: %s\n", msg);
        return 1;
    }
    s = tn_state_new(m);
    if (!s)
        return 1;
    printf("{\"model\": \"%s\", \"nq\": %d, \"nv\": %d, \"floating\": %d, \"dofs\": [", m->name,
           m->nq, m->nv, m->floating);
    for (j = 0; j < m->ndof; j++)
        printf("%s\"%s\"", j ? ", " : "", m->dof_name[j]);
    printf("]}\n");
    for (k = 0; k < n; k++) {
        xc_random_state(m, s, &rng);
        for (j = 0; j < m->ndof; j++) {
            const double *r = m->dof_range[j];
            s->q[7 * m->floating + j] = r[0] + (r[1] - r[0]) * xc_uniform(&rng);
        }
        for (i = 0; i < m->nv; i++)
            tau[i] = 20.0 * xc_gauss(&rng);
        tn_aba(m, s, tau, NULL, qacc);
        /* the torques of a step's evaluation (tentou/dynamics.h), after the reflex onset */
        tn_kinematics(m, s);
        tn_passive_torques(m, s, passive);
        tn_control_torques(m, s, &sc.control, sc.control.onset, control);
        for (i = 0; i < m->nv; i++)
            full[i] = tau[i] + passive[i] + control[i];
        tn_aba(m, s, full, NULL, qacc_full);
        printf("{");
        print_array("q", s->q, m->nq, 0);
        print_array("v", s->v, m->nv, 0);
        print_array("tau", tau, m->nv, 0);
        print_array("qacc", qacc, m->nv, 0);
        print_array("qacc_full", qacc_full, m->nv, 1);
        printf("}\n");
    }
    tn_state_free(s);
    return ferror(stdout) ? 1 : 0;
}
