/* The fall of an FMU and its variable list (see sim.h). */
#include "sim.h"

#include <stdio.h>
#include <string.h>

const tnf_unit tnf_units[] = {
    {"m", 0, 1, 0, 0},        {"1", 0, 0, 0, 0},           {"N", 1, 1, -2, 0},
    {"s", 0, 0, 1, 0},        {"rad", 0, 0, 0, 1},         {"N.m", 1, 2, -2, 0},
    {"N.m/rad", 1, 2, -2, -1}, {"N.m.s/rad", 1, 2, -1, -1}, {NULL, 0, 0, 0, 0},
};

static void add(tnf_sim *x, tnf_causality causality, int tunable, const char *unit,
                const char *description, double *slot, const char *fmt, const char *name)
{
    tnf_var *v = &x->var[x->nvar++];
    snprintf(v->name, sizeof v->name, fmt, name);
    v->causality = causality;
    v->tunable = tunable;
    v->unit = unit;
    v->description = description;
    v->slot = slot;
}

static void list_variables(tnf_sim *x)
{
    static const char *const root[7] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
    static const char *const axis[3] = {"push.fx", "push.fy", "push.fz"};
    const tn_model *m = &x->sc.model;
    int rq = m->floating ? 7 : 0, rv = m->floating ? 6 : 0, j;
    (void)rv;
    x->nvar = 0;
    for (j = 0; j < rq; j++)
        add(x, TNF_OUTPUT, 0, j < 3 ? "m" : "1",
            j < 3 ? "pelvis position in world" : "pelvis orientation, unit quaternion (w x y z)",
            &x->s->q[j], "root.%s", root[j]);
    for (j = 0; j < m->ndof; j++)
        add(x, TNF_OUTPUT, 0, "rad", "joint angle (anatomical sign)", &x->s->q[rq + j], "q.%s",
            m->dof_name[j]);
    if (x->sc.head_link >= 0)
        add(x, TNF_OUTPUT, 0, "m", "height of the head link's origin (the neck joint)",
            &x->head_height, "%s", "head_height");
    add(x, TNF_OUTPUT, 0, "N", "damage so far: sum of w_i * peak vertical floor force",
        &x->d.damage, "%s", "damage");
    for (j = 0; j < m->ndof; j++)
        add(x, TNF_INPUT, 0, "N.m", "joint torque added to the reflex's", &x->tau[j], "tau.%s",
            m->dof_name[j]);
    if (x->sc.npush > 0) {
        for (j = 0; j < 3; j++)
            add(x, TNF_PARAMETER, 0, "N", "push force (world)", &x->in.push[0].force[j], "%s",
                axis[j]);
        add(x, TNF_PARAMETER, 0, "s", "push start", &x->in.push[0].start, "%s", "push.start");
        add(x, TNF_PARAMETER, 0, "s", "push duration", &x->in.push[0].duration, "%s",
            "push.duration");
    }
    add(x, TNF_PARAMETER, 1, "s", "reaction time: the reflex starts here", &x->c.onset, "%s",
        "reflex.onset");
    for (j = 0; j < m->ndof; j++)
        add(x, TNF_PARAMETER, 1, "N.m/rad", "reflex stiffness", &x->c.kp[j], "reflex.kp.%s",
            m->dof_name[j]);
    for (j = 0; j < m->ndof; j++)
        add(x, TNF_PARAMETER, 1, "N.m.s/rad", "reflex damping", &x->c.kv[j], "reflex.kv.%s",
            m->dof_name[j]);
    for (j = 0; j < m->ndof; j++)
        add(x, TNF_PARAMETER, 1, "rad", "reflex target angle", &x->c.target[j],
            "reflex.target.%s", m->dof_name[j]);
}

tn_status tnf_sim_restart(tnf_sim *x, tn_error *err)
{
    tn_status st = tn_scenario_start(&x->sc, x->s, err);
    if (st != TN_OK)
        return st;
    tn_damage_init(&x->d, &x->sc.model, x->sc.head_link);
    tnf_sim_outputs(x);
    return TN_OK;
}

tn_status tnf_sim_init(tnf_sim *x, const char *scenario, const char *ranges, tn_error *err)
{
    tn_status st;
    memset(x, 0, sizeof *x);
    if ((st = tn_scenario_load(&x->sc, scenario, ranges, err)) != TN_OK ||
        (st = tn_scenario_prepare(&x->sc, err)) != TN_OK)
        return st;
    if (!(x->s = tn_state_new(&x->sc.model)))
        return tn_error_set(err, TN_ERR_NOMEM, scenario, 0, 0, "no memory for a state");
    x->c = x->sc.control;
    tn_input_clear(&x->in);
    x->in.npush = x->sc.npush;
    memcpy(x->in.push, x->sc.push, sizeof x->in.push);
    x->in.control = &x->c;
    list_variables(x);
    return tnf_sim_restart(x, err);
}

void tnf_sim_free(tnf_sim *x)
{
    tn_state_free(x->s);
    x->s = NULL;
}

tn_status tnf_sim_step(tnf_sim *x)
{
    const tn_model *m = &x->sc.model;
    int rv = m->floating ? 6 : 0;
    tn_status st;
    memcpy(x->in.tau + rv, x->tau, sizeof(double) * (size_t)m->ndof);
    if ((st = tn_step(m, &x->in, x->s)) != TN_OK)
        return st;
    tn_damage_record(&x->d, m, x->s);
    tnf_sim_outputs(x);
    return TN_OK;
}

void tnf_sim_outputs(tnf_sim *x)
{
    if (x->sc.head_link >= 0)
        x->head_height = x->s->link_pos[x->sc.head_link][2];
}

void tnf_sim_guid(const tnf_sim *x, char *buf, size_t size)
{
    uint64_t a = tn_fitness_fingerprint(&x->sc, NULL), b = tn_rng_mix(a ^ 0x746e665f67756964ULL);
    snprintf(buf, size, "{%08x-%04x-%04x-%04x-%012llx}", (unsigned)(a >> 32),
             (unsigned)(a >> 16) & 0xffffu, (unsigned)a & 0xffffu, (unsigned)(b >> 48),
             (unsigned long long)(b & 0xffffffffffffULL));
}
