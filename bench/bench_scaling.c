/* Scaling benchmark: how the RK4 step's cost grows with the number of DOFs, for chains and
 * trees built with the C builder (a floating root; links of one hinge each, or of two or
 * three when the links would run out, the axes cycling X, Y, Z; a tree branches in two at
 * every link, breadth first), from 7 DOFs to the most a model holds (TN_MAX_DOFS). ABA is
 * O(n), so ns per step per DOF should stay about flat.
 *
 *   bench_scaling
 *
 * Prints the median over REPS runs of STEPS steps each (a passive tumble from a bent pose, no
 * floor) in ns per step and per DOF. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tentou.h"
#include "timing.h"

#define REPS 9
#define STEPS 200

/* n DOFs hanging from a floating root as a chain (tree = 0) or a binary tree (tree = 1) */
static int build(tn_model *m, int n, int tree)
{
    static const double I[6] = {0.02, 0.02, 0.01, 0, 0, 0}, com[3] = {0, 0, -0.1};
    static const double zero[3] = {0, 0, 0}, down[3] = {0, 0, -0.2};
    char name[32];
    int per = (n + TN_MAX_LINKS - 2) / (TN_MAX_LINKS - 1), nlink = (n + per - 1) / per, l, k;
    tn_model_init(m, tree ? "tree" : "chain", 1);
    if (tn_model_add_link(m, "root", -1, NULL, zero, 5.0, zero, I, NULL) < 0)
        return -1;
    for (l = 1; l <= nlink; l++) {
        int parent = tree ? (l - 1) / 2 : l - 1;
        snprintf(name, sizeof name, "l%d", l);
        if (tn_model_add_link(m, name, parent, name, down, 1.0, com, I, NULL) < 0)
            return -1;
        for (k = 0; k < per && m->ndof < n; k++) {
            snprintf(name, sizeof name, "q%d_%d", l, k);
            if (tn_model_add_dof(m, name, (tn_axis)((l + k) % 3), 1.0, "bend", NULL) < 0)
                return -1;
        }
    }
    return tn_model_finish(m, NULL) == TN_OK ? 0 : -1;
}

static double ns_per_step(const tn_model *m, tn_state *s)
{
    double t[REPS], t0;
    int r, i, j;
    for (r = 0; r < REPS; r++) {
        tn_state_reset(m, s);
        for (j = 0; j < m->ndof; j++)
            s->q[7 + j] = 0.3 * ((j % 5) - 2);
        t0 = now_ns();
        for (i = 0; i < STEPS; i++)
            tn_step(m, NULL, s);
        t[r] = (now_ns() - t0) / STEPS;
    }
    qsort(t, REPS, sizeof t[0], cmp_double);
    return t[REPS / 2];
}

int main(void)
{
    static tn_model m;
    static const int dofs[] = {7, 14, 21, 28, 42, 56, TN_MAX_DOFS};
    int tree, k;
    printf("scaling: RK4 step (no floor) against the DOF count, floating root, median of %d x %d "
           "steps\n", REPS, STEPS);
    for (tree = 0; tree < 2; tree++)
        for (k = 0; k < (int)(sizeof dofs / sizeof dofs[0]); k++) {
            tn_state *s;
            double ns;
            if (build(&m, dofs[k], tree) != 0 || !(s = tn_state_new(&m))) {
                fprintf(stderr, "bench_scaling: cannot build a %d-DOF %s\n", dofs[k],
                        tree ? "tree" : "chain");
                return 1;
            }
            ns = ns_per_step(&m, s);
            printf("scaling: %-5s %3d DOFs %10.1f ns per step %8.1f ns per DOF\n",
                   tree ? "tree" : "chain", dofs[k], ns, ns / dofs[k]);
            tn_state_free(s);
        }
    return 0;
}
