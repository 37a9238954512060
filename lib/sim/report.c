/* The damage report as YAML. */
#include "tentou/damage.h"

void tn_damage_print_yaml(const tn_damage *d, const tn_model *m, FILE *f)
{
    int l;
    fprintf(f, "damage: %.9g            # D = sum of w_i * peak vertical floor force (N)\n", d->damage);
    fprintf(f, "floor:\n  stiffness: %.9g       # N/m per box corner\n", d->floor_stiffness);
    fprintf(f, "  damping: %.9g         # N s/m per box corner\n", d->floor_damping);
    fprintf(f, "timestep: %.9g\nintegrator: %s\n", m->opt.timestep,
            m->opt.integrator == TN_RK4 ? "rk4" : "semi-implicit");
    fprintf(f, "time: %.9g                # s simulated\n", d->time);
    if (d->head_link >= 0) {
        fprintf(f, "head:\n  link: %s\n", m->link_name[d->head_link]);
        fprintf(f, "  hic15: %.9g\n  hic15_window: [%.9g, %.9g]   # s\n", d->hic15, d->hic_t1,
                d->hic_t2);
        fprintf(f, "  peak_acceleration: %.9g   # m/s^2, gravity removed\n", d->head_peak_accel);
    }
    fprintf(f, "links:\n");
    for (l = 0; l < m->nlink; l++) {
        fprintf(f, "  %s:\n", m->link_name[l]);
        fprintf(f, "    weight: %.9g\n", m->link_damage_weight[l]);
        fprintf(f, "    peak_force: %.9g       # N, vertical\n", d->link_peak_force[l]);
        if (d->link_first_impact[l] < 0)
            fprintf(f, "    peak_time: null         # never touched the floor\n");
        else
            fprintf(f, "    peak_time: %.9g          # s\n", d->link_peak_time[l]);
        fprintf(f, "    impulse: %.9g          # N s, vertical\n", d->link_impulse[l]);
        if (d->link_first_impact[l] < 0)
            fprintf(f, "    first_impact: null      # never touched the floor\n");
        else
            fprintf(f, "    first_impact: %.9g     # s (0: touching from the start)\n",
                    d->link_first_impact[l]);
        fprintf(f, "    impact_speed: %.9g     # m/s, downward CoM speed at first impact\n",
                d->link_impact_speed[l]);
    }
}
