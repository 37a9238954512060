/* A scenario outside its file: its allocation, and its preparation for episodes (the balanced
 * stance, the stability check of the gains and the floor against the step, the settled start). */
#include "tentou/scenario.h"
#include "sim.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

tn_status tn_scenario_new(tn_scenario **out, tn_error *err)
{
    if (!(*out = calloc(1, sizeof **out)))
        return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "scenario: out of memory");
    return TN_OK;
}

void tn_scenario_free(tn_scenario *sc)
{
    free(sc);
}

/* Explicit integrators go unstable when a gain is too stiff for the inertia it moves: check
 * every DOF's springs and dampers against its diagonal mass-matrix entry at the stance. */
static tn_status check_stability(const tn_scenario *sc, tn_error *err)
{
    const tn_model *m = &sc->model;
    double h = m->opt.timestep;
    tn_state *s = tn_state_new(m);
    double *M = malloc(sizeof(double) * TN_MAX_NV * TN_MAX_NV);
    int j;
    if (!s || !M) {
        tn_state_free(s);
        free(M);
        return tn_error_set(err, TN_ERR_NOMEM, sc->path, 0, 0, "out of memory");
    }
    memcpy(s->q + 7 * m->floating, sc->start_dof, sizeof(double) * (size_t)m->ndof);
    tn_crba(m, s, M);
    for (j = 0; j < m->ndof; j++) {
        int k = 6 * m->floating + j;
        double I = M[k * m->nv + k];
        double kmax = sc->control.stand_kp[j], cmax = sc->control.stand_kv[j];
        const char *what = "reaction gains";
        if (sc->control.kp[j] > kmax) kmax = sc->control.kp[j];
        if (sc->reflex_kp_range[1] > kmax) kmax = sc->reflex_kp_range[1];
        if (sc->control.kv[j] > cmax) cmax = sc->control.kv[j];
        kmax += m->dof_limit_stiffness[j];
        cmax += m->dof_limit_damping[j] + m->dof_damping[j];
        /* RK4 is stable for h * omega < 2.83 and h * c / I < 2.78; keep a small margin */
        if (h * sqrt(kmax / I) > 2.6 || h * cmax / I > 2.6) {
            tn_state_free(s);
            free(M);
            return tn_error_set(err, TN_ERR_SCHEMA, sc->path, 0, 0,
                                "%s of DOF '%s' are too stiff for a %g s step (stiffness %g N m/rad, "
                                "damping %g N m s/rad on an inertia of %.3g kg m^2): lower them "
                                "or the step", what, m->dof_name[j], h, kmax, cmax, I);
        }
    }
    /* the floor: four points on the lightest link with contact geometry, on its own mass (a
     * necessary condition; a link turning about its joint can be stiffer still, which the
     * step reports as non-finite) */
    if (m->opt.floor_enabled) {
        int light = -1, g;
        for (g = 0; g < m->ngeom; g++) {
            j = m->geom_link[g];
            if (m->link_mass[j] > 0 && (light < 0 || m->link_mass[j] < m->link_mass[light]))
                light = j;
        }
        if (light >= 0) {
            double mass = m->link_mass[light];
            if (h * sqrt(4 * m->opt.floor_stiffness / mass) > 2.6 ||
                h * 4 * m->opt.floor_damping / mass > 2.6) {
                tn_state_free(s);
                free(M);
                return tn_error_set(err, TN_ERR_SCHEMA, sc->path, 0, 0,
                                    "the floor (stiffness %g N/m, damping %g N s/m per corner) is "
                                    "too stiff for link '%s' (%.3g kg) at a %g s step: soften it "
                                    "or shorten the step", m->opt.floor_stiffness,
                                    m->opt.floor_damping, m->link_name[light], mass, h);
            }
        }
    }
    tn_state_free(s);
    free(M);
    return TN_OK;
}

tn_status tn_scenario_prepare(tn_scenario *sc, tn_error *err)
{
    tn_status st;
    sc->settled = 0;
    if ((st = tni_stance_balance(sc, err)))
        return st;
    memcpy(sc->control.stand_target, sc->start_dof, sizeof sc->start_dof);
    memcpy(sc->control.target, sc->start_dof, sizeof sc->start_dof);
    if ((st = check_stability(sc, err)))
        return st;
    return tni_stance_settle(sc, err);
}
