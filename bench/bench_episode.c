/* Where an episode's steps go: for random reflexes of each group (kp log-uniform and targets
 * uniform within the GA's bounds, a fixed seed), the share of the steps that come after D's
 * last rise -- the most that any early stop could save -- and how many falls end with a
 * weighted link that never touched the floor: an early stop that provably keeps D would have
 * to prove that such a link never will, since its first touch alone raises D. Then, after the
 * scenario's own reflex has come to rest, the bound an energy argument gives on any link's
 * future floor force, against the smallest weighted peak. Counts, not timings: valid on a
 * loaded machine.
 *
 * The energy bound. After the pushes the body is passive: gravity, joint friction and limit
 * springs, PD springs toward fixed targets (saturating at the torque limit: the power of
 * sat(kp e - kv qd) is at most that of sat(kp e) alone, as sat is monotone), floor
 * spring-dampers (likewise for max(0, k d - c vz) against k d). So E = kinetic + gravity +
 * PD + limit + floor spring energy does not grow, and every later floor spring energy is at
 * most E less the least the other terms can be: gravity is at least sum_l m_l g (floor + h_l) -
 * (m_l g)^2 / 2k, where h_l is the least height of link l's centre of mass above its box's
 * lowest corner (its box's least half extent less the centre's offset along it) and the
 * square term what sinking that corner into the floor can give back. With U that energy, a
 * link's 8 corners push at most sum k d_c <= sqrt(8 k 2 U) (Cauchy-Schwarz), before damping.
 *
 *   bench_episode [--quick] [SCENARIO [RANGES...]]
 *
 * Default: models/scenarios/paper-push.yaml with the elderly and adult range tables, 20
 * reflexes each (--quick: 4), run from the repository's top folder. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tentou.h"

#define FALLS 20

/* D after every step, to find its last rise */
typedef struct rises {
    const tn_damage *d;
    double last_d;
    long last_rise;
} rises;

static int on_step(const tn_model *m, const tn_state *s, void *user)
{
    rises *r = user;
    (void)m;
    (void)s;
    if (r->d->steps > 0 && r->d->damage > r->last_d) {
        r->last_d = r->d->damage;
        r->last_rise = r->d->steps;
    }
    return 0;
}

static int group(const char *scenario, const char *ranges, int falls)
{
    static tn_scenario sc;
    static tn_damage d;
    double lo[2 * TN_MAX_DOFS], hi[2 * TN_MAX_DOFS], g[2 * TN_MAX_DOFS];
    unsigned char lg[2 * TN_MAX_DOFS];
    long steps = 0, after = 0;
    int i, j, l, untouched = 0, ran = 0, ng;
    tn_rng rng = tn_rng_stream(2024, 0, 0);
    tn_error err;
    tn_state *s;
    if (tn_scenario_load(&sc, scenario, ranges, &err) != TN_OK ||
        tn_scenario_prepare(&sc, &err) != TN_OK ||
        tn_fitness_bounds(&sc, lo, hi, lg, &err) != TN_OK || !(s = tn_state_new(&sc.model))) {
        char buf[600];
        tn_error_format(&err, buf, sizeof buf);
        fprintf(stderr, "bench_episode: %s\n", buf);
        return 1;
    }
    sc.record_rate = 1.0 / sc.model.opt.timestep; /* a frame after every step */
    ng = tn_fitness_ngene(&sc);
    for (i = 0; i < falls; i++) {
        rises r = {&d, 0.0, 0};
        int never = 0;
        for (j = 0; j < ng; j++) {
            double u = tn_rng_uniform(&rng);
            g[j] = lg[j] ? exp(log(lo[j]) + u * (log(hi[j]) - log(lo[j])))
                         : lo[j] + u * (hi[j] - lo[j]);
        }
        if (tn_fitness_episode(&sc, g, s, &d, on_step, &r, NULL) != TN_OK)
            continue; /* blew up: no D to keep */
        ran++;
        steps += d.steps;
        after += d.steps - r.last_rise;
        for (l = 0; l < sc.model.nlink; l++)
            never |= sc.model.link_damage_weight[l] > 0 && d.link_peak_force[l] <= 0.0;
        untouched += never;
    }
    printf("episode: %s: %d falls of random reflexes, %.0f steps each on average, %.1f %% of the "
           "steps after D's last rise; %d of %d end with a weighted link that never touched the "
           "floor\n",
           sc.ranges_path[0] ? sc.ranges_path : scenario, ran, ran ? (double)steps / ran : 0.0,
           steps ? 100.0 * after / steps : 0.0, untouched, ran);
    tn_state_free(s);
    return 0;
}

/* the least gravity potential of link l, its corner sunk as far as gravity alone can push it */
static double least_gravity(const tn_model *m, int l, double g)
{
    double h = INFINITY, w = m->link_mass[l] * g, c[3], size[3];
    int a;
    tn_model_link_bounds(m, l, c, size);
    for (a = 0; a < 3; a++)
        h = fmin(h, 0.5 * size[a] - fabs(m->link_com[l][a] - c[a]));
    return w * (m->opt.floor_height + h) - w * w / (2.0 * m->opt.floor_stiffness);
}

/* the scenario's own reflex, to rest: its energy above the potential's least, and the floor
 * force bound that gives, against its smallest weighted peak */
static int at_rest(const char *scenario)
{
    static tn_scenario sc;
    static tn_damage d;
    const tn_model *m = &sc.model;
    const tn_control *c = &sc.control;
    double g, k, kinetic, gravity, energy, smallest = INFINITY;
    tn_error err;
    tn_state *s;
    int j, l, corner;
    if (tn_scenario_load(&sc, scenario, NULL, &err) != TN_OK ||
        tn_scenario_prepare(&sc, &err) != TN_OK || !(s = tn_state_new(m)) ||
        tn_scenario_start(&sc, s, &err) != TN_OK) {
        char buf[600];
        tn_error_format(&err, buf, sizeof buf);
        fprintf(stderr, "bench_episode: %s\n", buf);
        return 1;
    }
    tn_damage_init(&d, m, sc.head_link);
    if (tn_episode_run(&sc, NULL, s, &d, NULL, NULL, NULL) != TN_OK)
        return 1;
    g = -m->opt.gravity[2];
    k = m->opt.floor_stiffness;
    tn_energy(m, s, &kinetic, &gravity);
    energy = kinetic + gravity;
    for (j = 0; j < m->ndof; j++) {
        double q = s->q[(m->floating ? 7 : 0) + j], e = fabs(c->target[j] - q), kp = c->kp[j];
        double lim = m->dof_torque_limit[j], lo = m->dof_range[j][0], hi = m->dof_range[j][1];
        double past = q < lo ? lo - q : q > hi ? q - hi : 0.0;
        energy += lim > 0 && kp * e > lim ? lim * e - lim * lim / (2 * kp) : 0.5 * kp * e * e;
        energy += 0.5 * m->dof_limit_stiffness[j] * past * past;
    }
    for (corner = 0; corner < s->ncontact; corner++) /* the floor springs' energy */
        energy += 0.5 * k * s->contact[corner].depth * s->contact[corner].depth;
    for (l = 0; l < m->nlink; l++) {
        energy -= least_gravity(m, l, g);
        if (m->link_damage_weight[l] > 0)
            smallest = fmin(smallest, d.link_peak_force[l]);
    }
    printf("episode: the scenario's reflex at rest (t = %.3f s): %.1f J above the potential's "
           "least bound a link's floor force by %.0f N; its smallest weighted peak is %.0f N\n",
           s->time, energy, sqrt(16.0 * k * fmax(energy, 0.0)), smallest);
    tn_state_free(s);
    return 0;
}

int main(int argc, char **argv)
{
    static const char *const groups[] = {"models/ranges/elderly-65-85.yaml",
                                         "models/ranges/adult-30-50.yaml"};
    int quick = argc > 1 && strcmp(argv[1], "--quick") == 0, first = 1 + quick, i, rc = 0;
    const char *scenario = argc > first ? argv[first] : "models/scenarios/paper-push.yaml";
    if (argc > first + 1) {
        for (i = first + 1; i < argc; i++)
            rc |= group(scenario, argv[i], quick ? 4 : FALLS);
    } else {
        for (i = 0; i < 2; i++)
            rc |= group(scenario, groups[i], quick ? 4 : FALLS);
    }
    return rc | at_rest(scenario);
}
