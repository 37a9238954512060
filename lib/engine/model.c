/* The model builder: links and DOFs in, validated tree and internal bodies out. */
#include "tentou/model.h"
#include "tentou/dynamics.h"
#include "spatial.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

tn_status tn_model_new(tn_model **out, const char *name, int floating, tn_error *err)
{
    if (!(*out = malloc(sizeof **out)))
        return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "model: out of memory");
    tn_model_init(*out, name, floating);
    return TN_OK;
}

void tn_model_free(tn_model *m)
{
    free(m);
}

tn_options tn_options_default(void)
{
    tn_options o;
    memset(&o, 0, sizeof o);
    o.timestep = 0.001;
    o.integrator = TN_RK4;
    o.gravity[2] = -9.81;
    o.floor_enabled = 0;
    o.floor_height = 0.0;
    o.floor_stiffness = 5e4;
    o.floor_damping = 150.0;
    o.floor_friction = 0.8;
    o.floor_slip = 0.01;
    return o;
}

void tn_model_init(tn_model *m, const char *name, int floating)
{
    memset(m, 0, sizeof *m);
    snprintf(m->name, sizeof m->name, "%s", name ? name : "");
    m->floating = floating ? 1 : 0;
    m->opt = tn_options_default();
}

static int name_ok(const char *name, tn_error *err, const char *what)
{
    if (!name || !name[0]) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "%s name is empty", what);
        return 0;
    }
    if (strlen(name) >= TN_NAME_MAX) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "%s name '%s' is longer than %d bytes",
                     what, name, TN_NAME_MAX - 1);
        return 0;
    }
    return 1;
}

int tn_model_add_link(tn_model *m, const char *name, int parent, const char *joint,
                      const double offset[3], double mass, const double com[3],
                      const double inertia[6], tn_error *err)
{
    int i = m->nlink, k;
    if (!name_ok(name, err, "link"))
        return -1;
    if (i >= TN_MAX_LINKS) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "too many links (at most %d)", TN_MAX_LINKS);
        return -1;
    }
    if (tn_model_link_index(m, name) >= 0) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "link '%s' is defined twice", name);
        return -1;
    }
    if (i == 0 ? parent != -1 : (parent < 0 || parent >= i)) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0,
                     i == 0 ? "the first link '%s' is the root and has no parent"
                            : "link '%s' needs a parent defined before it", name);
        return -1;
    }
    if (i > 0 && !name_ok(joint, err, "joint"))
        return -1;
    if (!(mass >= 0.0) || !isfinite(mass)) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "link '%s' has a negative mass", name);
        return -1;
    }
    snprintf(m->link_name[i], TN_NAME_MAX, "%s", name);
    snprintf(m->joint_name[i], TN_NAME_MAX, "%s", i > 0 ? joint : "");
    m->link_parent[i] = parent;
    m->link_mass[i] = mass;
    m->link_damage_weight[i] = 1.0;
    for (k = 0; k < 3; k++) {
        m->link_offset[i][k] = offset ? offset[k] : 0.0;
        m->link_com[i][k] = com ? com[k] : 0.0;
    }
    for (k = 0; k < 6; k++)
        m->link_inertia[i][k] = inertia ? inertia[k] : 0.0;
    m->link_dof_adr[i] = m->ndof;
    m->link_dof_num[i] = 0;
    m->nlink++;
    return i;
}

int tn_model_add_dof(tn_model *m, const char *name, tn_axis axis, double sign,
                     const char *motion, tn_error *err)
{
    return tn_model_add_joint_dof(m, name, TN_JOINT_REVOLUTE, axis, sign, motion, err);
}

/* Appends DOF name about or along the unit direction dir: axis k (0..2) when dir is e_k,
 * TN_AXIS_TILTED otherwise. Checks everything but the axis itself. */
static int add_dof(tn_model *m, const char *name, tn_joint_type type, int axis,
                   const double dir[3], double sign, const char *motion, tn_error *err)
{
    int l = m->nlink - 1, j = m->ndof;
    if (!name_ok(name, err, "DOF"))
        return -1;
    if (l <= 0) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "DOF '%s' needs a non-root link first", name);
        return -1;
    }
    if (m->link_dof_num[l] >= 3) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "joint '%s' has more than 3 DOFs",
                     m->joint_name[l]);
        return -1;
    }
    if (j >= TN_MAX_DOFS) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "too many DOFs (at most %d)", TN_MAX_DOFS);
        return -1;
    }
    if ((int)type != TN_JOINT_REVOLUTE && (int)type != TN_JOINT_PRISMATIC) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "DOF '%s' has an unknown joint type %d "
                     "(revolute %d or prismatic %d)", name, (int)type, TN_JOINT_REVOLUTE,
                     TN_JOINT_PRISMATIC);
        return -1;
    }
    if (m->link_dof_num[l] > 0 && m->dof_type[j - 1] == (int)type) {
        /* two coaxial hinges (or slides) at one point make the mass matrix singular */
        const double *u = m->dof_dir[j - 1];
        double c[3];
        c[0] = u[1] * dir[2] - u[2] * dir[1];
        c[1] = u[2] * dir[0] - u[0] * dir[2];
        c[2] = u[0] * dir[1] - u[1] * dir[0];
        if (c[0] * c[0] + c[1] * c[1] + c[2] * c[2] < 1e-12) {
            tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0,
                         "DOF '%s' repeats the axis of the DOF before it", name);
            return -1;
        }
    }
    if (tn_model_dof_index(m, name) >= 0) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "DOF '%s' is defined twice", name);
        return -1;
    }
    snprintf(m->dof_name[j], TN_NAME_MAX, "%s", name);
    snprintf(m->dof_motion[j], TN_NAME_MAX, "%s", motion ? motion : "");
    m->dof_link[j] = l;
    m->dof_type[j] = (int)type;
    m->dof_axis[j] = axis;
    memcpy(m->dof_dir[j], dir, sizeof m->dof_dir[j]);
    m->dof_sign[j] = sign;
    m->dof_range[j][0] = type == TN_JOINT_PRISMATIC ? -1.0 : -TNI_PI;
    m->dof_range[j][1] = type == TN_JOINT_PRISMATIC ? 1.0 : TNI_PI;
    m->dof_start[j] = 0.0;
    m->link_dof_num[l]++;
    m->ndof++;
    return j;
}

int tn_model_add_geom(tn_model *m, int link, tn_geom_type type, const double pos[3],
                      const double rot[9], const double size[3], tn_error *err)
{
    static const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    int g = m->ngeom;
    if (g >= TN_MAX_GEOMS) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "too many contact geometries (at most %d)",
                     TN_MAX_GEOMS);
        return -1;
    }
    if (link < 0 || link >= m->nlink) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "a contact geometry on link %d: the model "
                     "has links 0 to %d", link, m->nlink - 1);
        return -1;
    }
    m->geom_type[g] = (int)type;
    m->geom_link[g] = link;
    memcpy(m->geom_pos[g], pos, sizeof m->geom_pos[g]);
    memcpy(m->geom_rot[g], rot ? rot : identity, sizeof m->geom_rot[g]);
    memcpy(m->geom_size[g], size, sizeof m->geom_size[g]);
    m->ngeom++;
    return g;
}

/* Checks geometry g and derives its points, after those of the geometries before it. */
static tn_status finish_geom(tn_model *m, int g, tn_error *err)
{
    static const int points[3] = {8, 1, 2};
    static const char *const names[3] = {"box", "sphere", "capsule"};
    const double *R = m->geom_rot[g], *s = m->geom_size[g];
    const char *link;
    int t = m->geom_type[g], i, k, need;
    if (m->geom_link[g] < 0 || m->geom_link[g] >= m->nlink)
        return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "contact geometry %d is on link %d: "
                            "the model has links 0 to %d", g, m->geom_link[g], m->nlink - 1);
    link = m->link_name[m->geom_link[g]];
    if (t < TN_GEOM_BOX || t > TN_GEOM_CAPSULE)
        return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "contact geometry %d of link '%s' has "
                            "an unknown type %d (box %d, sphere %d or capsule %d)", g, link, t,
                            TN_GEOM_BOX, TN_GEOM_SPHERE, TN_GEOM_CAPSULE);
    need = t == TN_GEOM_BOX ? 3 : t == TN_GEOM_SPHERE ? 1 : 2;
    for (k = 0; k < need; k++)
        if (!(s[k] >= 0) || !isfinite(s[k]) || (t != TN_GEOM_BOX && k == 0 && !(s[k] > 0)))
            return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "the %s of link '%s' has a bad "
                                "size %g (%s)", names[t], link, s[k], t == TN_GEOM_BOX ?
                                "edges >= 0" : k == 0 ? "radius > 0" : "length >= 0");
    for (k = 0; k < 3; k++)
        if (!isfinite(m->geom_pos[g][k]))
            return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "the %s of link '%s' has a "
                                "non-finite centre", names[t], link);
    /* a rotation: orthonormal rows, determinant +1 */
    for (i = 0; i < 3; i++)
        for (k = 0; k < 3; k++) {
            double d = R[3 * i] * R[3 * k] + R[3 * i + 1] * R[3 * k + 1] + R[3 * i + 2] * R[3 * k + 2];
            if (!(fabs(d - (i == k)) < 1e-9))
                return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "the %s of link '%s' has axes "
                                    "that are not a rotation", names[t], link);
        }
    if (R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
        R[2] * (R[3] * R[7] - R[4] * R[6]) < 0)
        return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "the %s of link '%s' has mirrored "
                            "axes", names[t], link);
    m->geom_rotated[g] = 0;
    for (k = 0; k < 9; k++)
        if (R[k] != (k % 4 == 0 ? 1.0 : 0.0))
            m->geom_rotated[g] = 1;
    if (m->npoint + points[t] > TN_MAX_CONTACT_POINTS)
        return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "the contact geometries need more than "
                            "%d points", TN_MAX_CONTACT_POINTS);
    m->geom_point_adr[g] = m->npoint;
    m->geom_point_num[g] = points[t];
    m->npoint += points[t];
    return TN_OK;
}

int tn_model_add_joint_dof(tn_model *m, const char *name, tn_joint_type type, tn_axis axis,
                           double sign, const char *motion, tn_error *err)
{
    double dir[3] = {0, 0, 0};
    if ((int)axis < 0 || (int)axis > 2 || (sign != 1.0 && sign != -1.0)) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0,
                     "DOF '%s' needs axis X, Y or Z and sign +1 or -1", name ? name : "");
        return -1;
    }
    dir[axis] = 1.0;
    return add_dof(m, name, type, (int)axis, dir, sign, motion, err);
}

int tn_model_add_dof_along(tn_model *m, const char *name, tn_joint_type type,
                           const double axis[3], const char *motion, tn_error *err)
{
    double n = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]), dir[3];
    int k;
    if (!(n > 0) || !isfinite(n)) {
        tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "DOF '%s' needs a finite, non-zero axis",
                     name ? name : "");
        return -1;
    }
    for (k = 0; k < 3; k++) /* exactly along a coordinate axis: that axis and its sign */
        if (axis[(k + 1) % 3] == 0.0 && axis[(k + 2) % 3] == 0.0)
            return tn_model_add_joint_dof(m, name, type, (tn_axis)k, axis[k] > 0 ? 1.0 : -1.0,
                                          motion, err);
    for (k = 0; k < 3; k++)
        dir[k] = axis[k] / n;
    return add_dof(m, name, type, TN_AXIS_TILTED, dir, 1.0, motion, err);
}

/* Inertia about the body origin from inertia about the CoM: I_o = I_c + m (c.c 1 - c c^T). */
static void inertia_about_origin(double mass, const double c[3], const double Ic[6], double Io[6])
{
    double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    Io[0] = Ic[0] + mass * (cc - c[0] * c[0]);
    Io[1] = Ic[1] + mass * (cc - c[1] * c[1]);
    Io[2] = Ic[2] + mass * (cc - c[2] * c[2]);
    Io[3] = Ic[3] - mass * c[0] * c[1];
    Io[4] = Ic[4] - mass * c[0] * c[2];
    Io[5] = Ic[5] - mass * c[1] * c[2];
}

/* A pivot of the mass matrix counts as zero below this fraction of its row's scale: far above
 * the rounding a pivot carries (about 1e-16 of the scale) and far below any solid link (a rod
 * 1 mm thick and 10 cm long turns about its own length with 1e-4 of its scale). */
#define SINGULAR_PIVOT 1e-10

/* The scale of each row of the mass matrix, which no entry of the row exceeds: the mass that
 * row's DOF moves (a slide, the root's translations) or the trace of the inertia it turns
 * about its joint centre (a hinge, the root's turns), from the links at the pose of s. */
static void row_scales(const tn_model *m, const tn_state *s, double *scale)
{
    double cw[TN_MAX_LINKS][3];
    unsigned char below[TN_MAX_LINKS];
    int rv = 6 * m->floating, r, l, k;
    for (l = 0; l < m->nlink; l++)
        for (k = 0; k < 3; k++)
            cw[l][k] = s->link_pos[l][k] + s->link_rot[l][3 * k] * m->link_com[l][0] +
                       s->link_rot[l][3 * k + 1] * m->link_com[l][1] +
                       s->link_rot[l][3 * k + 2] * m->link_com[l][2];
    for (r = 0; r < m->nv; r++) {
        int top = r < rv ? 0 : m->dof_link[r - rv];
        int slides = r < rv ? r < 3 : m->dof_type[r - rv] == TN_JOINT_PRISMATIC;
        const double *o = s->link_pos[top];
        scale[r] = 0.0;
        for (l = top; l < m->nlink; l++) { /* a parent comes before its children */
            const double *I = m->link_inertia[l];
            double d2 = 0.0;
            below[l] = l == top || (l > top && below[m->link_parent[l]]);
            if (!below[l])
                continue;
            for (k = 0; k < 3; k++)
                d2 += (cw[l][k] - o[k]) * (cw[l][k] - o[k]);
            scale[r] += slides ? m->link_mass[l] : I[0] + I[1] + I[2] + 2 * m->link_mass[l] * d2;
        }
    }
}

/* Refuses a model whose joint-space mass matrix is singular at the zero pose, where the
 * articulated-body algorithm would divide by zero: the CRBA's matrix there, factored by
 * Cholesky root first, names the first DOF whose pivot vanishes. */
static tn_status check_mass_matrix(const tn_model *m, tn_error *err)
{
    static const char axis_name[3] = {'x', 'y', 'z'};
    int nv = m->nv, rv = 6 * m->floating, i, j, k;
    tn_state *s = nv ? calloc(1, sizeof *s) : NULL;
    double *M = nv ? malloc(sizeof(double) * (size_t)nv * (size_t)nv) : NULL;
    double scale[TN_MAX_NV];
    tn_status st = TN_OK;
    if (nv == 0)
        return TN_OK;
    if (!s || !M) {
        free(s);
        free(M);
        return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "model: out of memory");
    }
    if (m->floating)
        s->q[3] = 1.0; /* the identity quaternion; everything else 0 */
    tn_crba(m, s, M);
    row_scales(m, s, scale);
    for (j = 0; j < nv && !st; j++) {
        double diag = M[j * nv + j], d = diag;
        for (k = 0; k < j; k++)
            d -= M[j * nv + k] * M[j * nv + k];
        if (!(d > SINGULAR_PIVOT * scale[j])) {
            const char *dof = j < rv ? "" : m->dof_name[j - rv];
            const char *link = m->link_name[j < rv ? 0 : m->dof_link[j - rv]];
            if (j < rv)
                st = tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "the links have no %s the %c "
                                  "axis of the floating root '%s' at the zero pose: the mass "
                                  "matrix is singular; give them %s", j < 3 ? "mass along"
                                  : "inertia about", axis_name[j % 3], link,
                                  j < 3 ? "mass" : "inertia");
            else if (!(diag > SINGULAR_PIVOT * scale[j]))
                st = tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "link '%s' and every link "
                                  "below it have no mass %s DOF '%s': the mass matrix is "
                                  "singular; give them mass%s", link,
                                  m->dof_type[j - rv] == TN_JOINT_PRISMATIC
                                      ? "to slide along" : "or no inertia about the axis of",
                                  dof, m->dof_type[j - rv] == TN_JOINT_PRISMATIC
                                      ? "" : " and inertia");
            else
                st = tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "at the zero pose DOF '%s' "
                                  "with the DOFs before it moves link '%s' and the links below "
                                  "it without kinetic energy: the mass matrix is singular; give "
                                  "those links mass and inertia", dof, link);
            break;
        }
        M[j * nv + j] = d = sqrt(d);
        for (i = j + 1; i < nv; i++) {
            double e = M[i * nv + j];
            for (k = 0; k < j; k++)
                e -= M[i * nv + k] * M[j * nv + k];
            M[i * nv + j] = e / d;
        }
    }
    free(s);
    free(M);
    return st;
}

/* A body's body_shifted: bit i set when coordinate i of its origin in the parent's frame may
 * not be 0 -- its offset's, or the one a slide moves (all three along a tilted axis) -- so that
 * the transforms leave out the products with the others (lib/engine/stage_spatial.h). */
static int body_offset_mark(const double offset[3], int type, int axis)
{
    int i, mark = 0;
    for (i = 0; i < 3; i++)
        mark |= (offset[i] != 0.0) << i;
    if (type == TN_JOINT_PRISMATIC)
        mark |= axis == TN_AXIS_TILTED ? 7 : 1 << axis;
    return mark;
}

/* A body's body_inertia_mark: the first pattern of the rigid inertias' products
 * (spatial.h, TNI_INERTIA_*) outside which its numbers are all 0 */
static int inertia_mark(const double I[21])
{
    static const int pattern[] = {TNI_INERTIA_ALONG_Z, TNI_INERTIA_ALONG_X, TNI_INERTIA_ALONG_Y};
    int i, mark = 0;
    for (i = 0; i < 21; i++)
        mark |= (I[i] != 0.0) << i;
    for (i = 0; i < 3; i++)
        if (!(mark & ~pattern[i]))
            return pattern[i];
    return TNI_INERTIA_ANY;
}

tn_status tn_model_finish(tn_model *m, tn_error *err)
{
    int l, j, k;
    if (m->nlink < 1)
        return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "the model has no links");
    m->total_mass = 0.0;
    for (l = 0; l < m->nlink; l++) {
        const double *I = m->link_inertia[l];
        if (l > 0 && m->link_dof_num[l] == 0)
            return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "joint '%s' of link '%s' has no DOF",
                                m->joint_name[l], m->link_name[l]);
        /* a physical inertia: principal moments obey the triangle inequality (diagonal test) */
        if (I[0] < 0 || I[1] < 0 || I[2] < 0 || I[0] + I[1] < I[2] * (1 - 1e-12) ||
            I[1] + I[2] < I[0] * (1 - 1e-12) || I[0] + I[2] < I[1] * (1 - 1e-12))
            return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0,
                                "link '%s' has a non-physical inertia", m->link_name[l]);
        /* inertia is a sum of r^2 dm, so none without mass; the dynamics take a massless link
         * as empty, and its inertia would hide a singular mass matrix from the check below */
        if (!(m->link_mass[l] > 0) && (I[0] != 0 || I[1] != 0 || I[2] != 0 || I[3] != 0 ||
                                       I[4] != 0 || I[5] != 0))
            return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "link '%s' has an inertia but "
                                "no mass: give it mass or no inertia", m->link_name[l]);
        m->total_mass += m->link_mass[l];
    }
    for (j = 0; j < m->ndof; j++) {
        const double *u = m->dof_dir[j];
        double n2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        if (m->dof_axis[j] < 0 || m->dof_axis[j] > TN_AXIS_TILTED ||
            (m->dof_axis[j] < TN_AXIS_TILTED && u[m->dof_axis[j]] != 1.0) ||
            !(fabs(n2 - 1) < 1e-12))
            return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "DOF '%s' needs a unit axis "
                                "(X, Y, Z or tilted, with dof_dir its unit vector)",
                                m->dof_name[j]);
        if (m->dof_type[j] != TN_JOINT_REVOLUTE && m->dof_type[j] != TN_JOINT_PRISMATIC)
            return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "DOF '%s' has an unknown joint "
                                "type %d (revolute %d or prismatic %d)", m->dof_name[j],
                                m->dof_type[j], TN_JOINT_REVOLUTE, TN_JOINT_PRISMATIC);
        if (!(m->dof_range[j][0] <= m->dof_range[j][1]))
            return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "DOF '%s' has min > max",
                                m->dof_name[j]);
        if (m->dof_damping[j] < 0 || m->dof_limit_stiffness[j] < 0 ||
            m->dof_limit_damping[j] < 0 || m->dof_torque_limit[j] < 0)
            return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0,
                                "DOF '%s' has a negative gain or torque limit", m->dof_name[j]);
    }
    if (m->floating && !(m->link_mass[0] > 0))
        return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0,
                            "the floating root '%s' needs a positive mass", m->link_name[0]);
    if (!(m->opt.timestep > 0))
        return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "timestep must be positive");
    m->npoint = 0;
    for (k = 0; k < m->ngeom; k++) {
        tn_status st = finish_geom(m, k, err);
        if (st)
            return st;
    }

    m->nbody = 1 + m->ndof;
    m->nq = 7 * m->floating + m->ndof;
    m->nv = 6 * m->floating + m->ndof;

    /* body 0 is the root link; each DOF is one body, the joint's last one carries the link */
    memset(m->body_offset, 0, sizeof m->body_offset);
    m->body_parent[0] = -1;
    m->body_link[0] = 0;
    m->link_body[0] = 0;
    for (l = 1; l < m->nlink; l++) {
        int first = 1 + m->link_dof_adr[l], n = m->link_dof_num[l];
        for (k = 0; k < n; k++) {
            int b = first + k;
            j = b - 1;
            m->body_parent[b] = k == 0 ? m->link_body[m->link_parent[l]] : b - 1;
            m->body_link[b] = l;
            m->body_type[b] = m->dof_type[j];
            m->body_axis[b] = m->dof_axis[j];
            memcpy(m->body_dir[b], m->dof_dir[j], sizeof m->body_dir[b]);
            m->body_sign[b] = m->dof_sign[j];
            if (k == 0)
                memcpy(m->body_offset[b], m->link_offset[l], sizeof m->body_offset[b]);
            m->body_shifted[b] = body_offset_mark(m->body_offset[b], m->dof_type[j],
                                                  m->dof_axis[j]);
        }
        m->link_body[l] = first + n - 1;
    }
    memset(m->body_mass, 0, sizeof m->body_mass);
    memset(m->body_h, 0, sizeof m->body_h);
    memset(m->body_I, 0, sizeof m->body_I);
    for (l = 0; l < m->nlink; l++) {
        int b = m->link_body[l];
        m->body_mass[b] = m->link_mass[l];
        for (k = 0; k < 3; k++)
            m->body_h[b][k] = m->link_mass[l] * m->link_com[l][k];
        inertia_about_origin(m->link_mass[l], m->link_com[l], m->link_inertia[l], m->body_I[b]);
    }
    for (k = 0; k < m->nbody; k++) {
        tni_inertia_rigid(m->body_mass[k], m->body_h[k], m->body_I[k], m->body_inertia[k]);
        m->body_inertia_mark[k] = inertia_mark(m->body_inertia[k]);
    }
    {
        tn_status st = check_mass_matrix(m, err);
        if (st)
            return st;
    }
    tn_error_clear(err);
    return TN_OK;
}

double tn_model_dof_unit(const tn_model *m, int dof)
{
    return m->dof_type[dof] == TN_JOINT_PRISMATIC ? 1.0 : TNI_PI / 180.0;
}

void tn_model_link_bounds(const tn_model *m, int l, double center[3], double size[3])
{
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    int g, k, a, n = 0, last = -1;
    for (g = 0; g < m->ngeom; g++) {
        const double *R = m->geom_rot[g], *s = m->geom_size[g];
        double half[3];
        if (m->geom_link[g] != l)
            continue;
        n++;
        last = g;
        /* half extents along the link axes: a box's |R| h, a sphere's r, a capsule's r + |z| L/2 */
        for (a = 0; a < 3; a++) {
            if (m->geom_type[g] == TN_GEOM_BOX)
                half[a] = 0.5 * (fabs(R[3 * a]) * s[0] + fabs(R[3 * a + 1]) * s[1] +
                                 fabs(R[3 * a + 2]) * s[2]);
            else if (m->geom_type[g] == TN_GEOM_SPHERE)
                half[a] = s[0];
            else
                half[a] = s[0] + 0.5 * fabs(R[3 * a + 2]) * s[1];
            if (m->geom_pos[g][a] - half[a] < lo[a]) lo[a] = m->geom_pos[g][a] - half[a];
            if (m->geom_pos[g][a] + half[a] > hi[a]) hi[a] = m->geom_pos[g][a] + half[a];
        }
    }
    if (n == 1 && m->geom_type[last] == TN_GEOM_BOX && !m->geom_rotated[last]) {
        memcpy(center, m->geom_pos[last], 3 * sizeof(double));
        memcpy(size, m->geom_size[last], 3 * sizeof(double));
        return;
    }
    for (k = 0; k < 3; k++) {
        center[k] = n ? 0.5 * (lo[k] + hi[k]) : 0.0;
        size[k] = n ? hi[k] - lo[k] : 0.0;
    }
}

void tn_model_dof_axis(const tn_model *m, int dof, double v[3])
{
    int k;
    for (k = 0; k < 3; k++)
        v[k] = m->dof_dir[dof][k] != 0.0 ? m->dof_sign[dof] * m->dof_dir[dof][k] : 0.0;
}

int tn_model_link_index(const tn_model *m, const char *name)
{
    int i;
    for (i = 0; i < m->nlink; i++)
        if (strcmp(m->link_name[i], name) == 0)
            return i;
    return -1;
}

int tn_model_dof_index(const tn_model *m, const char *name)
{
    int j;
    for (j = 0; j < m->ndof; j++)
        if (strcmp(m->dof_name[j], name) == 0)
            return j;
    return -1;
}

void tn_model_start_q(const tn_model *m, double *q)
{
    int j, base = 0;
    if (m->floating) {
        q[0] = q[1] = q[2] = 0.0;
        q[3] = 1.0;
        q[4] = q[5] = q[6] = 0.0;
        base = 7;
    }
    for (j = 0; j < m->ndof; j++)
        q[base + j] = m->dof_start[j];
}
