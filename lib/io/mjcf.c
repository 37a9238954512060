/* MJCF writer: one MuJoCo body per link, one hinge per DOF, the floor, and (from a scenario)
 * the stance keyframe, the reflex as position actuators and the pushes (tentou/mjcf.h). */
#include "tentou/mjcf.h"

#include <stdlib.h>
#include <string.h>

/* Lower bounds for MuJoCo's compiler, which refuses moving bodies without mass or inertia:
 * they lift only links that have none (a URDF's massless frames), never a human segment. */
#define MJCF_BOUNDMASS 1e-12
#define MJCF_BOUNDINERTIA 1e-14

/* MuJoCo's contact bits: links collide with the floor, never with each other */
#define LINK_CONTYPE 2
#define LINK_CONAFFINITY 1
#define FLOOR_CONTYPE 1
#define FLOOR_CONAFFINITY 2

/* a name as XML attribute text, the five special characters escaped */
static void put_name(FILE *f, const char *name)
{
    for (; *name; name++) {
        switch (*name) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&apos;", f); break;
        default: fputc(*name, f);
        }
    }
}

/* text inside an XML comment: no "--" and no markup */
static void put_comment_text(FILE *f, const char *text)
{
    for (; *text; text++) {
        int bad = (*text == '-' && text[1] == '-') || *text == '<' || *text == '>' || *text == '&';
        fputc(bad ? '_' : *text, f);
    }
}

static void put_vec(FILE *f, const double *v, int n, double scale)
{
    int i;
    for (i = 0; i < n; i++)
        fprintf(f, "%s%.17g", i ? " " : "", scale * v[i]);
}

static void indent(FILE *f, int depth)
{
    fprintf(f, "%*s", 2 * depth, "");
}

/* Link l's contact geometries as MuJoCo geoms: a box by its half sizes, a sphere by its
 * radius, a capsule by its segment's ends (fromto) and radius. The first is named after the
 * link, the others after it with their number. */
static void put_geoms(FILE *f, const tn_model *m, int l, int depth)
{
    int g, n = 0;
    for (g = 0; g < m->ngeom; g++) {
        const double *s = m->geom_size[g], *R = m->geom_rot[g], *c = m->geom_pos[g];
        if (m->geom_link[g] != l ||
            (m->geom_type[g] == TN_GEOM_BOX && !(s[0] > 0 && s[1] > 0 && s[2] > 0)))
            continue;
        indent(f, depth);
        fputs("<geom name=\"", f);
        put_name(f, m->link_name[l]);
        if (n++ > 0)
            fprintf(f, "_%d", n);
        if (m->geom_type[g] == TN_GEOM_CAPSULE) {
            double ends[6];
            int k;
            for (k = 0; k < 3; k++) {
                ends[k] = c[k] - 0.5 * s[1] * R[3 * k + 2];
                ends[3 + k] = c[k] + 0.5 * s[1] * R[3 * k + 2];
            }
            fputs("\" type=\"capsule\" fromto=\"", f);
            put_vec(f, ends, 6, 1.0);
            fprintf(f, "\" size=\"%.17g", s[0]);
        } else {
            fprintf(f, "\" type=\"%s\" pos=\"", m->geom_type[g] == TN_GEOM_BOX ? "box" : "sphere");
            put_vec(f, c, 3, 1.0);
            if (m->geom_type[g] == TN_GEOM_BOX && m->geom_rotated[g]) {
                /* MuJoCo's xyaxes: the box's x and y axes in the body frame */
                double xy[6] = {R[0], R[3], R[6], R[1], R[4], R[7]};
                fputs("\" xyaxes=\"", f);
                put_vec(f, xy, 6, 1.0);
            }
            fputs("\" size=\"", f);
            put_vec(f, s, m->geom_type[g] == TN_GEOM_BOX ? 3 : 1,
                    m->geom_type[g] == TN_GEOM_BOX ? 0.5 : 1.0);
        }
        fputs("\"/>\n", f);
    }
}

static void put_link(FILE *f, const tn_model *m, const tn_scenario *sc, int l, int depth)
{
    const double *I = m->link_inertia[l];
    int j, k, p;
    indent(f, depth);
    fputs("<body name=\"", f);
    put_name(f, m->link_name[l]);
    fputs("\" pos=\"", f);
    put_vec(f, m->link_offset[l], 3, 1.0);
    fputs("\">\n", f);
    if (l == 0 && m->floating) {
        indent(f, depth + 1);
        fputs("<freejoint name=\"root\"/>\n", f);
    }
    for (j = m->link_dof_adr[l]; l > 0 && j < m->link_dof_adr[l] + m->link_dof_num[l]; j++) {
        double axis[3];
        tn_model_dof_axis(m, j, axis);
        indent(f, depth + 1);
        fputs("<joint name=\"", f);
        put_name(f, m->dof_name[j]);
        fputs("\" type=\"hinge\" axis=\"", f);
        put_vec(f, axis, 3, 1.0);
        fprintf(f, "\" range=\"%.17g %.17g\" damping=\"%.17g\"/>\n", m->dof_range[j][0],
                m->dof_range[j][1], m->dof_damping[j]);
    }
    indent(f, depth + 1);
    fputs("<inertial pos=\"", f);
    put_vec(f, m->link_com[l], 3, 1.0);
    /* MuJoCo's fullinertia order (xx yy zz xy xz yz) is tentou's */
    fprintf(f, "\" mass=\"%.17g\" fullinertia=\"%.17g %.17g %.17g %.17g %.17g %.17g\"/>\n",
            m->link_mass[l], I[0], I[1], I[2], I[3], I[4], I[5]);
    put_geoms(f, m, l, depth + 1);
    for (p = 0; sc && p < sc->npush; p++)
        if (sc->push[p].link == l) {
            indent(f, depth + 1);
            fprintf(f, "<site name=\"push%d\" pos=\"", p);
            put_vec(f, sc->push[p].point, 3, 1.0);
            fputs("\"/>\n", f);
        }
    for (k = l + 1; k < m->nlink; k++)
        if (m->link_parent[k] == l)
            put_link(f, m, sc, k, depth + 1);
    indent(f, depth);
    fputs("</body>\n", f);
}

static void put_header(FILE *f, const tn_model *m, const tn_scenario *sc)
{
    fputs("<?xml version=\"1.0\"?>\n<!-- tentou model '", f);
    put_comment_text(f, m->name);
    fprintf(f, "': %d links, %d DOFs, %s root, total mass %.17g kg, for MuJoCo (written by "
               "`tentou mjcf`).\n",
            m->nlink, m->ndof, m->floating ? "floating" : "fixed", m->total_mass);
    fputs("     One body per link, one hinge per DOF named after it (qpos = tentou's q; the free\n"
          "     joint's qvel has its linear part in world axes). Link boxes touch the floor only,\n"
          "     never each other (contype/conaffinity). MuJoCo's soft contact and limit\n"
          "     constraints are not tentou's corner springs and restoring limit springs: the\n"
          "     unconstrained dynamics are the same, a fall agrees in shape, not in numbers.\n", f);
    if (sc) {
        fputs("     Scenario '", f);
        put_comment_text(f, sc->path);
        fprintf(f, "': keyframe 'stance' is its settled start with ctrl = the reflex targets;\n"
                   "     actuators are the reflex PD (tentou's kp, kv, torque limit as forcerange)");
        if (sc->control.onset > 0)
            fprintf(f, " from the onset\n     at %g s: the standing gains before it are not "
                       "expressed here", sc->control.onset);
        fprintf(f, ".\n     Floor stiffness %g N/m and damping %g N s/m per contact point in tentou "
                   "(MuJoCo's default solref here).\n",
                m->opt.floor_stiffness, m->opt.floor_damping);
        if (sc->npush > 0)
            fputs("     Pushes: site pushN on the pushed link, custom numeric pushN = world force "
                  "(N)\n     fx fy fz, start (s), duration (s).\n", f);
    } else {
        fputs("     No scenario: keyframe 'start' is the start pose with the root at the origin;\n"
              "     no actuators.\n", f);
    }
    fputs("-->\n<mujoco model=\"", f);
    put_name(f, m->name[0] ? m->name : "tentou");
    fputs("\">\n", f);
}

static void put_options(FILE *f, const tn_model *m)
{
    double mu = m->opt.floor_friction;
    fprintf(f, "  <compiler angle=\"radian\" inertiafromgeom=\"false\" autolimits=\"true\" "
               "boundmass=\"%g\" boundinertia=\"%g\"/>\n",
            MJCF_BOUNDMASS, MJCF_BOUNDINERTIA);
    fprintf(f, "  <option timestep=\"%.17g\" integrator=\"%s\" gravity=\"", m->opt.timestep,
            m->opt.integrator == TN_RK4 ? "RK4" : "Euler");
    put_vec(f, m->opt.gravity, 3, 1.0);
    fputs("\"/>\n", f);
    fprintf(f, "  <default>\n    <geom contype=\"%d\" conaffinity=\"%d\" friction=\"%.17g 0.005 "
               "0.0001\" rgba=\"0.8 0.6 0.5 1\"/>\n  </default>\n",
            LINK_CONTYPE, LINK_CONAFFINITY, mu);
    fputs("  <worldbody>\n    <light pos=\"0 0 4\" dir=\"0 0 -1\"/>\n", f);
    fprintf(f, "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" pos=\"0 0 %.17g\" "
               "contype=\"%d\" conaffinity=\"%d\" rgba=\"0.5 0.55 0.6 1\"/>\n",
            m->opt.floor_height, FLOOR_CONTYPE, FLOOR_CONAFFINITY);
}

static void put_actuators(FILE *f, const tn_model *m, const tn_control *c)
{
    int j;
    fputs("  <actuator>\n", f);
    for (j = 0; j < m->ndof; j++) {
        fputs("    <position name=\"", f);
        put_name(f, m->dof_name[j]);
        fputs("\" joint=\"", f);
        put_name(f, m->dof_name[j]);
        fprintf(f, "\" kp=\"%.17g\" kv=\"%.17g\"", c->kp[j], c->kv[j]);
        if (m->dof_torque_limit[j] > 0)
            fprintf(f, " forcerange=\"%.17g %.17g\"", -m->dof_torque_limit[j],
                    m->dof_torque_limit[j]);
        fputs("/>\n", f);
    }
    fputs("  </actuator>\n", f);
}

static void put_keyframe(FILE *f, const tn_model *m, const tn_scenario *sc, const double *q)
{
    int j;
    fprintf(f, "  <keyframe>\n    <key name=\"%s\" qpos=\"", sc ? "stance" : "start");
    put_vec(f, q, m->nq, 1.0);
    fputc('"', f);
    if (sc) {
        fputs(" ctrl=\"", f);
        for (j = 0; j < m->ndof; j++)
            fprintf(f, "%s%.17g", j ? " " : "", sc->control.target[j]);
        fputc('"', f);
    }
    fputs("/>\n  </keyframe>\n", f);
}

tn_status tn_mjcf_fwrite(const tn_model *m, const tn_scenario *sc, FILE *f, tn_error *err)
{
    double q[TN_MAX_NQ];
    tn_status st;
    int p;
    if (!m || m->nlink < 1 || m->nbody != 1 + m->ndof)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "the model is empty or not finished (tn_model_finish)");
    if (sc && m != &sc->model)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "the scenario does not hold the model");
    if (!f)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "no output stream");
    if (sc) {
        tn_state *s = tn_state_new(m);
        if (!s)
            return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "out of memory");
        st = tn_scenario_start(sc, s, err);
        memcpy(q, s->q, sizeof(double) * (size_t)m->nq);
        tn_state_free(s);
        if (st)
            return st;
    } else {
        tn_model_start_q(m, q);
    }
    put_header(f, m, sc);
    put_options(f, m);
    put_link(f, m, sc, 0, 2);
    fputs("  </worldbody>\n", f);
    if (sc) {
        put_actuators(f, m, &sc->control);
        if (sc->npush > 0) {
            fputs("  <custom>\n", f);
            for (p = 0; p < sc->npush; p++) {
                const tn_push *u = &sc->push[p];
                fprintf(f, "    <numeric name=\"push%d\" data=\"", p);
                put_vec(f, u->force, 3, 1.0);
                fprintf(f, " %.17g %.17g\"/>\n", u->start, u->duration);
            }
            fputs("  </custom>\n", f);
        }
    }
    put_keyframe(f, m, sc, q);
    fputs("</mujoco>\n", f);
    if (ferror(f))
        return tn_error_set(err, TN_ERR_IO, NULL, 0, 0, "writing the MJCF failed");
    return TN_OK;
}

tn_status tn_mjcf_write(const tn_model *m, const tn_scenario *sc, const char *path,
                        tn_error *err)
{
    tn_atomic_file out;
    tn_status st = tn_atomic_open(&out, path, err);
    if (st)
        return st;
    st = tn_mjcf_fwrite(m, sc, out.fp, err);
    if (st) {
        tn_atomic_abort(&out);
        if (err && !err->file[0])
            snprintf(err->file, sizeof err->file, "%s", path);
        return st;
    }
    return tn_atomic_commit(&out, err);
}
