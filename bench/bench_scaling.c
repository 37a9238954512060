/* Scaling benchmark: how the RK4 step's cost grows with the number of DOFs, for chains and
 * trees built with the C builder (a floating root; links of one hinge each, or of two when the
 * links would run out, the axes cycling X, Y, Z; a tree branches in two at every link, breadth
 * first), from 7 to 100 DOFs (TN_MAX_DOFS). ABA is O(n), so the step's time should be a
 * straight line in the DOF count: the least-squares line through the points, its fit (R^2) and
 * the largest point's distance from it say how straight.
 *
 *   bench_scaling [--quick]
 *
 * Prints the median over REPS runs of STEPS steps each (a passive tumble from a bent pose, no
 * floor) in ns per step and per DOF. --quick: 3 runs of 20 steps, to check that it runs (its
 * numbers mean little). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tentou.h"
#include "timing.h"

#define REPS 9   /* runs of a measure (3 with --quick) */
#define STEPS 200 /* steps of a run (20 with --quick) */

static const int dofs[] = {7, 14, 21, 28, 42, 56, 70, 85, 100};
#define NPOINTS ((int)(sizeof dofs / sizeof dofs[0]))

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
    return tn_model_finish(m, NULL) == TN_OK && m->ndof == n ? 0 : -1;
}

static double ns_per_step(const tn_model *m, tn_state *s, int reps, int steps)
{
    double t[REPS], t0;
    int r, i, j;
    for (r = 0; r < reps; r++) {
        tn_state_reset(m, s);
        for (j = 0; j < m->ndof; j++)
            s->q[7 + j] = 0.3 * ((j % 5) - 2);
        t0 = now_ns();
        for (i = 0; i < steps; i++)
            tn_step(m, NULL, s);
        t[r] = (now_ns() - t0) / steps;
    }
    qsort(t, (size_t)reps, sizeof t[0], cmp_double);
    return t[reps / 2];
}

/* the least-squares line y = a + b x through n points; its R^2 and the largest relative
 * distance of a point from it */
static void fit_line(const double *x, const double *y, int n, double *a, double *b,
                     double *r2, double *worst)
{
    double mx = 0, my = 0, sxx = 0, sxy = 0, ss = 0, sr = 0;
    int i;
    for (i = 0; i < n; i++) {
        mx += x[i] / n;
        my += y[i] / n;
    }
    for (i = 0; i < n; i++) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
    }
    *b = sxy / sxx;
    *a = my - *b * mx;
    *worst = 0;
    for (i = 0; i < n; i++) {
        double e = y[i] - (*a + *b * x[i]);
        ss += (y[i] - my) * (y[i] - my);
        sr += e * e;
        if (fabs(e) / y[i] > *worst)
            *worst = fabs(e) / y[i];
    }
    *r2 = ss > 0 ? 1.0 - sr / ss : 1.0;
}

int main(int argc, char **argv)
{
    static tn_model m;
    int quick = argc > 1 && strcmp(argv[1], "--quick") == 0, reps = quick ? 3 : REPS;
    int steps = quick ? 20 : STEPS, tree, k;
    if (argc > 2 || (argc == 2 && !quick)) {
        fprintf(stderr, "usage: bench_scaling [--quick]\n");
        return 2;
    }
    printf("scaling: RK4 step (no floor) against the DOF count, floating root, median of %d x %d "
           "steps%s\n", reps, steps, quick ? " (--quick: a check that it runs, not a measure)" : "");
    for (tree = 0; tree < 2; tree++) {
        double x[NPOINTS], y[NPOINTS], a, b, r2, worst;
        for (k = 0; k < NPOINTS; k++) {
            tn_state *s;
            if (build(&m, dofs[k], tree) != 0 || !(s = tn_state_new(&m))) {
                fprintf(stderr, "bench_scaling: cannot build a %d-DOF %s\n", dofs[k],
                        tree ? "tree" : "chain");
                return 1;
            }
            x[k] = dofs[k];
            y[k] = ns_per_step(&m, s, reps, steps);
            printf("scaling: %-5s %3d DOFs %10.1f ns per step %8.1f ns per DOF\n",
                   tree ? "tree" : "chain", dofs[k], y[k], y[k] / dofs[k]);
            tn_state_free(s);
        }
        fit_line(x, y, NPOINTS, &a, &b, &r2, &worst);
        printf("scaling: %-5s linear fit: %.1f ns + %.1f ns per DOF, R^2 %.4f, points within "
               "%.1f %% of the line\n", tree ? "tree" : "chain", a, b, r2, 100.0 * worst);
    }
    return 0;
}
