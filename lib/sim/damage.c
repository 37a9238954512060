/* Damage (the paper's 5.1) and injury measures, accumulated step by step. */
#include "tentou/damage.h"
#include "engine/spatial.h"
#include "sim.h"

#include <stdlib.h>

#define TNI_G 9.80665 /* standard gravity: HIC is defined with accelerations in g */

void tn_damage_init(tn_damage *d, const tn_model *m, int head_link)
{
    int l;
    memset(d, 0, sizeof *d);
    d->head_link = head_link;
    d->floor_stiffness = m->opt.floor_stiffness;
    d->floor_damping = m->opt.floor_damping;
    for (l = 0; l < TN_MAX_LINKS; l++)
        d->link_first_impact[l] = -1.0;
}

tn_status tn_damage_new(tn_damage **out, const tn_model *m, int head_link, tn_error *err)
{
    if (!(*out = malloc(sizeof **out)))
        return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "damage: out of memory");
    tn_damage_init(*out, m, head_link);
    return TN_OK;
}

void tn_damage_free(tn_damage *d)
{
    free(d);
}

/* world velocity of link l's CoM */
static void com_velocity(const tn_model *m, const tn_state *s, int l, double v[3])
{
    double c[3];
    tn_point_world(m, s, l, m->link_com[l], c);
    tn_point_velocity(m, s, l, c, v);
}

/* HIC: max over windows t2 - t1 <= 15 ms of (t2 - t1) * (mean |a| in g)^2.5, streaming over
 * a ring of the running integral of |a|. */
static void hic_sample(tn_damage *d, double t, double accel_g, double dt)
{
    int i, n = d->hic_count;
    d->cum_accel += accel_g * dt;
    for (i = 0; i < n; i++) {
        int k = (d->hic_next - 1 - i + TN_HIC_SAMPLES) % TN_HIC_SAMPLES;
        double span = t - d->hic_time[k], mean, hic;
        if (span > TN_HIC_WINDOW + 1e-12)
            break;
        if (span <= 0)
            continue;
        mean = (d->cum_accel - d->hic_cum[k]) / span;
        hic = span * mean * mean * sqrt(mean); /* mean^2.5, without pow's cost */
        if (hic > d->hic15) {
            d->hic15 = hic;
            d->hic_t1 = d->hic_time[k];
            d->hic_t2 = t;
        }
    }
    d->hic_time[d->hic_next] = t;
    d->hic_cum[d->hic_next] = d->cum_accel;
    d->hic_next = (d->hic_next + 1) % TN_HIC_SAMPLES;
    if (d->hic_count < TN_HIC_SAMPLES)
        d->hic_count++;
}

/* link l's touch at s is its first impact: its speed is taken then */
static int first_impact(const tn_damage *d, const tn_state *s, int l)
{
    return s->link_floor_force[l][2] > 0.0 && !d->link_touching[l] && d->started &&
           d->link_first_impact[l] < 0;
}

uint64_t tni_damage_reads(const tn_damage *d, const tn_model *m, const tn_state *s)
{
    uint64_t links = d->head_link >= 0 ? (uint64_t)1 << d->head_link : 0;
    int l;
    for (l = 0; l < m->nlink; l++)
        if (first_impact(d, s, l))
            links |= (uint64_t)1 << l;
    return links;
}

void tn_damage_record(tn_damage *d, const tn_model *m, const tn_state *s)
{
    double dt = m->opt.timestep;
    int l;
    for (l = 0; l < m->nlink; l++) {
        double fz = s->link_floor_force[l][2];
        int touching = fz > 0.0;
        if (fz > d->link_peak_force[l]) {
            d->link_peak_force[l] = fz;
            d->link_peak_time[l] = s->time;
        }
        d->link_impulse[l] += fz * dt;
        /* a touch counts as an impact when the link was clear of the floor before it */
        if (first_impact(d, s, l)) {
            double v[3];
            com_velocity(m, s, l, v);
            d->link_first_impact[l] = s->time;
            d->link_impact_speed[l] = v[2] < 0 ? -v[2] : 0.0;
        }
        if (!d->started && touching)
            d->link_first_impact[l] = 0.0; /* in contact from the start (the feet) */
        d->link_touching[l] = touching;
    }
    if (d->head_link >= 0) {
        double v[3], a[3], an;
        com_velocity(m, s, d->head_link, v);
        if (d->started) {
            a[0] = (v[0] - d->head_vel[0]) / dt - m->opt.gravity[0];
            a[1] = (v[1] - d->head_vel[1]) / dt - m->opt.gravity[1];
            a[2] = (v[2] - d->head_vel[2]) / dt - m->opt.gravity[2];
            an = sqrt(tni_dot(a, a));
            if (an > d->head_peak_accel)
                d->head_peak_accel = an;
            hic_sample(d, s->time, an / TNI_G, dt);
        }
        memcpy(d->head_vel, v, sizeof v);
    }
    d->damage = 0.0;
    for (l = 0; l < m->nlink; l++)
        d->damage += m->link_damage_weight[l] * d->link_peak_force[l];
    d->time = s->time;
    d->steps++;
    d->started = 1;
}
