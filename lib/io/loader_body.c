/* The body file: links scaled from stature, mass and sex by segment fractions, joints, DOFs.
 * The schema is in docs/model-format.md; this file checks it node by node. */
#include "tentou/loader.h"
#include "tentou/urdf.h"
#include "io.h"
#include "loader_yaml.h"
#include "engine/spatial.h"

#include <math.h>
#include <stdio.h>
#include <string.h>


enum { SEX_MALE = 0, SEX_FEMALE = 1 };
static const char *const sex_names[] = {"male", "female", NULL};
static const char *const axis_names[] = {"X", "Y", "Z", NULL};
static const char *const direction_names[] = {"+x", "-x", "+z", "-z", NULL};
static const char *const attach_names[] = {"origin", "end", NULL};
static const char *const proximal_names[] = {"start", "end", NULL};
static const char *const link_axis_names[] = {"x", "y", "z", NULL};

static const char *const body_keys[] = {"name", "stature", "mass", "sex", "floating",
                                        "defaults", "links", NULL};
static const char *const default_keys[] = {"damage_weight", "damping", "limit_stiffness",
                                           "limit_damping", "torque_limit", NULL};
static const char *const link_keys[] = {"name", "parent", "joint", "attach", "offset",
                                        "segment", "geometry", "damage_weight", "dofs", NULL};
static const char *const segment_keys[] = {"direction", "start", "proximal", "length",
                                           "mass", "com", "gyration", "sagittal", NULL};
/* the contact geometry: a mapping of these keys, its type first, then the keys of that type */
static const char *const geom_all_keys[] = {"type", "center", "size", "axis", "radius", "length",
                                            NULL};
static const char *const geom_type_names[] = {"box", "sphere", "capsule", NULL};
static const char *const geom_keys[][6] = {{"type", "center", "size", NULL},
                                           {"type", "center", "radius", NULL},
                                           {"type", "center", "axis", "radius", "length", NULL}};
static const char *const joint_type_names[] = {"revolute", "prismatic", NULL};
static const char *const dof_keys[] = {"name", "type", "axis", "sign", "motion", "range", "start",
                                       "damping", "limit_stiffness", "limit_damping",
                                       "torque_limit", NULL};
static const char *const sexed_keys[] = {"male", "female", NULL};

/* the per-DOF passive and actuation parameters, body-wide defaults first */
typedef struct dof_params {
    double damping, limit_stiffness, limit_damping, torque_limit;
} dof_params;

typedef struct body {
    const tni_yfile *f;
    tn_error *err;
    tn_model *m;
    int sex;
    double H, M;                          /* stature (m), body mass (kg) */
    const tn_body_size *size;             /* the subject replacing the file's, or NULL */
    double damage_weight;                 /* default w_i */
    dof_params def;
    double seg_end[TN_MAX_LINKS][3];      /* far end of each link's segment (m, link frame) */
    const tni_ynode *name_node[TN_MAX_LINKS];
    const tni_ynode *dof_node[TN_MAX_DOFS];
} body;

/* A value given once or per sex ({male: .., female: ..}); reads count numbers (1: a number,
 * else a sequence). Both columns are checked; *at is the node actually used. */
static tn_status sexed(body *b, const tni_ynode *n, int count, double *out,
                       const tni_ynode **at)
{
    double scratch[3];
    const tni_ynode *col[2];
    tn_status st;
    int s;
    if (n->kind == TNI_YMAP) {
        if ((st = tni_yaml_map(b->f, n, sexed_keys, b->err)) ||
            (st = tni_yaml_need(b->f, n, "male", &col[0], b->err)) ||
            (st = tni_yaml_need(b->f, n, "female", &col[1], b->err)))
            return st;
        for (s = 0; s < 2; s++) {
            double *dst = s == b->sex ? out : scratch;
            st = count == 1 ? tni_yaml_number(b->f, col[s], dst, b->err)
                            : tni_yaml_vector(b->f, col[s], count, dst, b->err);
            if (st)
                return st;
        }
        *at = col[b->sex];
        return TN_OK;
    }
    *at = n;
    return count == 1 ? tni_yaml_number(b->f, n, out, b->err)
                      : tni_yaml_vector(b->f, n, count, out, b->err);
}

/* sexed() on an optional member; an absent key leaves out as it is */
static tn_status sexed_key(body *b, const tni_ynode *map, const char *key, int required,
                           int count, double *out, const tni_ynode **at)
{
    const tni_ynode *n = tni_yaml_get(map, key);
    if (!n) {
        *at = NULL;
        return required ? tni_yaml_error(b->f, map, b->err, "missing key '%s'", key) : TN_OK;
    }
    return sexed(b, n, count, out, at);
}

static tn_status read_dof_params(body *b, const tni_ynode *map, dof_params *p)
{
    tn_status st;
    if ((st = tni_yaml_key_nonnegative(b->f, map, "damping", 0, &p->damping, b->err)) ||
        (st = tni_yaml_key_nonnegative(b->f, map, "limit_stiffness", 0, &p->limit_stiffness,
                                       b->err)) ||
        (st = tni_yaml_key_nonnegative(b->f, map, "limit_damping", 0, &p->limit_damping,
                                       b->err)) ||
        (st = tni_yaml_key_nonnegative(b->f, map, "torque_limit", 0, &p->torque_limit, b->err)))
        return st;
    return TN_OK;
}

/* Adds the file and a position to an error of the model builder. */
static tn_status at_node(body *b, const tni_ynode *n, tn_status st)
{
    if (b->err) {
        snprintf(b->err->file, sizeof b->err->file, "%s", b->f->path);
        b->err->line = n ? n->line : 0;
        b->err->column = n ? n->column : 0;
    }
    return st;
}

/* The segment: mass, centre of mass and inertia about it, and a contact box that has the same
 * radii of gyration (docs/model-format.md, "segment"). */
static tn_status read_segment(body *b, const tni_ynode *seg, int l, double *mass, double com[3],
                              double inertia[6], double box_c[3], double box_s[3])
{
    const tni_ynode *at, *dir_node;
    double start[3] = {0, 0, 0}, len, frac_m, frac_c, r[3], u[3] = {0, 0, 0}, p0[3], p1[3];
    double L, I[3];
    int dir, proximal = 0, along, sag = -1, k;
    tn_status st;

    if ((st = tni_yaml_map(b->f, seg, segment_keys, b->err)) ||
        (st = tni_yaml_need(b->f, seg, "direction", &dir_node, b->err)) ||
        (st = tni_yaml_enum(b->f, dir_node, direction_names, &dir, b->err)) ||
        (st = tni_yaml_key_enum(b->f, seg, "proximal", 0, proximal_names, &proximal, b->err)) ||
        (st = sexed_key(b, seg, "start", 0, 3, start, &at)) ||
        (st = tni_yaml_key_enum(b->f, seg, "sagittal", 0, link_axis_names, &sag, b->err)))
        return st;
    along = dir < 2 ? 0 : 2;
    if (sag < 0)
        sag = along == 2 ? 0 : 2;
    if (sag == along)
        return tni_yaml_error(b->f, tni_yaml_get(seg, "sagittal"), b->err,
                              "the sagittal axis must differ from the segment's direction");
    if ((st = sexed_key(b, seg, "length", 1, 1, &len, &at)))
        return st;
    if (!(len > 0))
        return tni_yaml_error(b->f, at, b->err, "expected a positive number for 'length'");
    if ((st = sexed_key(b, seg, "mass", 1, 1, &frac_m, &at)))
        return st;
    if (!(frac_m > 0))
        return tni_yaml_error(b->f, at, b->err, "expected a positive number for 'mass'");
    if ((st = sexed_key(b, seg, "com", 1, 1, &frac_c, &at)))
        return st;
    if (!(frac_c >= 0 && frac_c <= 1))
        return tni_yaml_error(b->f, at, b->err, "expected a number from 0 to 1 for 'com'");
    if ((st = sexed_key(b, seg, "gyration", 1, 3, r, &at)))
        return st;
    if (!(r[0] > 0 && r[1] > 0 && r[2] > 0))
        return tni_yaml_error(b->f, at, b->err, "radii of gyration must be positive");

    /* geometry in metres, link frame: the segment runs from p0 along u for L */
    u[along] = (dir % 2 == 0) ? 1.0 : -1.0;
    L = len * b->H;
    *mass = frac_m * b->M;
    for (k = 0; k < 3; k++) {
        p0[k] = start[k] * b->H;
        p1[k] = p0[k] + L * u[k];
        /* de Leva measures the CoM from the proximal end */
        com[k] = proximal == 0 ? p0[k] + frac_c * (p1[k] - p0[k])
                               : p1[k] + frac_c * (p0[k] - p1[k]);
        b->seg_end[l][k] = p1[k];
    }
    /* radii: [sagittal, transverse, longitudinal]; the longitudinal axis is the segment's,
     * the sagittal one is given (default x, or z for a segment along x), transverse the third */
    I[along] = *mass * (r[2] * L) * (r[2] * L);
    I[sag] = *mass * (r[0] * L) * (r[0] * L);
    I[3 - along - sag] = *mass * (r[1] * L) * (r[1] * L);
    inertia[0] = I[0];
    inertia[1] = I[1];
    inertia[2] = I[2];
    inertia[3] = inertia[4] = inertia[5] = 0.0;
    /* a uniform box with these moments: edge_i^2 = 6 (I_j + I_k - I_i) / m */
    for (k = 0; k < 3; k++) {
        double e2 = 6.0 * (I[(k + 1) % 3] + I[(k + 2) % 3] - I[k]) / *mass;
        if (!(e2 > 0))
            return tni_yaml_error(b->f, at, b->err,
                                  "radii of gyration break the triangle inequality");
        box_s[k] = sqrt(e2);
        box_c[k] = com[k];
    }
    return TN_OK;
}

/* A link's contact geometry as the model takes it (metres, link frame). */
typedef struct geometry {
    int type;                  /* tn_geom_type */
    double center[3], rot[9], size[3];
} geometry;

/* one size of a round geometry: radius > 0 or length >= 0, per sex, in H */
static tn_status round_size(body *b, const tni_ynode *map, int type, const char *key,
                            int positive, double *out)
{
    const tni_ynode *at;
    tn_status st;
    if ((st = sexed_key(b, map, key, 1, 1, out, &at)))
        return st;
    if (!(positive ? *out > 0 : *out >= 0))
        return tni_yaml_error(b->f, at, b->err, "a %s's %s must be %s 0 (it is %g)",
                              geom_type_names[type], key, positive ? ">" : ">=", *out);
    *out *= b->H;
    return TN_OK;
}

/* an explicit contact geometry replacing the box from the radii (docs/model-format.md) */
static tn_status read_geometry(body *b, const tni_ynode *n, geometry *g)
{
    /* the geometry's z along the link's x, y or z: capsule axes as rotations (columns: the
     * geometry's x, y, z in link axes; cyclic, so never mirrored) */
    static const double along[3][9] = {{0, 0, 1, 1, 0, 0, 0, 1, 0},
                                       {0, 1, 0, 0, 0, 1, 1, 0, 0},
                                       {1, 0, 0, 0, 1, 0, 0, 0, 1}};
    const tni_ynode *at;
    tn_status st;
    int k, axis;
    if ((st = tni_yaml_map(b->f, n, geom_all_keys, b->err)) ||
        (st = tni_yaml_key_enum(b->f, n, "type", 1, geom_type_names, &g->type, b->err)) ||
        (st = tni_yaml_map(b->f, n, geom_keys[g->type], b->err)) ||
        (st = sexed_key(b, n, "center", 1, 3, g->center, &at)))
        return st;
    for (k = 0; k < 3; k++)
        g->center[k] *= b->H;
    memcpy(g->rot, along[2], sizeof g->rot);
    memset(g->size, 0, sizeof g->size);
    if (g->type == TN_GEOM_BOX) {
        if ((st = sexed_key(b, n, "size", 1, 3, g->size, &at)))
            return st;
        for (k = 0; k < 3; k++) {
            if (!(g->size[k] >= 0))
                return tni_yaml_error(b->f, at, b->err, "box sizes must not be negative");
            g->size[k] *= b->H;
        }
        return TN_OK;
    }
    if ((st = round_size(b, n, g->type, "radius", 1, &g->size[0])))
        return st;
    if (g->type == TN_GEOM_SPHERE)
        return TN_OK;
    if ((st = tni_yaml_key_enum(b->f, n, "axis", 1, link_axis_names, &axis, b->err)) ||
        (st = round_size(b, n, g->type, "length", 0, &g->size[1])))
        return st;
    memcpy(g->rot, along[axis], sizeof g->rot);
    return TN_OK;
}

static tn_status read_dof(body *b, const tni_ynode *d)
{
    tn_model *m = b->m;
    const tni_ynode *n;
    char name[TN_NAME_MAX], motion[TN_NAME_MAX];
    double sign, range[2], start = 0.0, unit, dir[3];
    int type = TN_JOINT_REVOLUTE, axis = 0, along, j, k;
    dof_params p = b->def;
    tn_status st;

    if ((st = tni_yaml_map(b->f, d, dof_keys, b->err)) ||
        (st = tni_yaml_key_name(b->f, d, "name", 1, name, sizeof name, b->err)))
        return st;
    n = tni_yaml_get(d, "name");
    if ((j = tn_model_dof_index(m, name)) >= 0)
        return tni_yaml_error(b->f, n, b->err, "DOF '%s' is defined twice (first at line %d)",
                              name, b->dof_node[j]->line);
    /* the axis: X, Y or Z with a sign, or a direction [x, y, z] (the sign then optional) */
    n = tni_yaml_get(d, "axis");
    along = n && n->kind == TNI_YSEQ;
    sign = 1.0;
    if ((st = tni_yaml_key_enum(b->f, d, "type", 0, joint_type_names, &type, b->err)) ||
        (!along && (st = tni_yaml_key_enum(b->f, d, "axis", 1, axis_names, &axis, b->err))) ||
        (along && (st = tni_yaml_vector(b->f, n, 3, dir, b->err))) ||
        (st = tni_yaml_key_number(b->f, d, "sign", !along, &sign, b->err)))
        return st;
    if (sign != 1.0 && sign != -1.0)
        return tni_yaml_error(b->f, tni_yaml_get(d, "sign"), b->err,
                              "expected +1 or -1 for 'sign'");
    if (along && dir[0] == 0.0 && dir[1] == 0.0 && dir[2] == 0.0)
        return tni_yaml_error(b->f, n, b->err, "the axis [x, y, z] must not be zero");
    if ((st = tni_yaml_key_name(b->f, d, "motion", 1, motion, sizeof motion, b->err)) ||
        (st = read_dof_params(b, d, &p)))
        return st;
    for (k = 0; along && k < 3; k++)
        dir[k] *= sign;
    j = along ? tn_model_add_dof_along(m, name, (tn_joint_type)type, dir, motion, b->err)
              : tn_model_add_joint_dof(m, name, (tn_joint_type)type, (tn_axis)axis, sign, motion,
                                       b->err);
    if (j < 0)
        return at_node(b, d, b->err ? b->err->code : TN_ERR_MODEL);
    b->dof_node[j] = n;

    unit = tn_model_dof_unit(m, j); /* range and start in degrees, or in m */
    range[0] = m->dof_range[j][0] / unit;
    range[1] = m->dof_range[j][1] / unit;
    if ((n = tni_yaml_get(d, "range"))) {
        if ((st = tni_yaml_vector(b->f, n, 2, range, b->err)))
            return st;
        if (range[0] > range[1])
            return tni_yaml_error(b->f, n, b->err, "min %g is greater than max %g", range[0],
                                  range[1]);
    }
    if ((st = tni_yaml_key_number(b->f, d, "start", 0, &start, b->err)))
        return st;
    if (start < range[0] || start > range[1])
        return tni_yaml_error(b->f, tni_yaml_get(d, "start") ? tni_yaml_get(d, "start") : d,
                              b->err, "start %g is outside the range [%g, %g]", start,
                              range[0], range[1]);
    for (k = 0; k < 2; k++)
        m->dof_range[j][k] = range[k] * unit;
    m->dof_start[j] = start * unit;
    m->dof_damping[j] = p.damping;
    m->dof_limit_stiffness[j] = p.limit_stiffness;
    m->dof_limit_damping[j] = p.limit_damping;
    m->dof_torque_limit[j] = p.torque_limit;
    return TN_OK;
}

/* Finds the parent named by node pn for link l: earlier links only (parents come first). */
static tn_status find_parent(body *b, const tni_ynode *links, const tni_ynode *pn,
                             const char *self, int *parent)
{
    const tni_ynode *item;
    const char *name;
    tn_status st;
    if ((st = tni_yaml_string(b->f, pn, &name, b->err)))
        return st;
    if (strcmp(name, self) == 0)
        return tni_yaml_error(b->f, pn, b->err, "link '%s' cannot be its own parent", self);
    if ((*parent = tn_model_link_index(b->m, name)) >= 0)
        return TN_OK;
    for (item = links->child; item; item = item->next) {
        const tni_ynode *nn = tni_yaml_get(item, "name");
        if (nn && nn->kind == TNI_YSCALAR && strcmp(nn->text, name) == 0)
            return tni_yaml_error(b->f, pn, b->err,
                                  "parent '%.40s' of link '%s' is defined after it "
                                  "(list parents first)", name, self);
    }
    return tni_yaml_error(b->f, pn, b->err, "unknown parent '%.60s'", name);
}

static tn_status read_link(body *b, const tni_ynode *links, const tni_ynode *ln)
{
    tn_model *m = b->m;
    const tni_ynode *n, *at, *dofs, *d;
    char name[TN_NAME_MAX], joint[TN_NAME_MAX] = "";
    double offset[3] = {0, 0, 0}, origin[3] = {0, 0, 0}, mass = 0, com[3] = {0, 0, 0};
    double inertia[6] = {0, 0, 0, 0, 0, 0};
    double weight = b->damage_weight;
    geometry geom = {TN_GEOM_BOX, {0, 0, 0}, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0}};
    int l = m->nlink, parent = -1, attach = 0, i, k, count;
    tn_status st;

    if ((st = tni_yaml_map(b->f, ln, link_keys, b->err)) ||
        (st = tni_yaml_key_name(b->f, ln, "name", 1, name, sizeof name, b->err)))
        return st;
    n = tni_yaml_get(ln, "name");
    if ((i = tn_model_link_index(m, name)) >= 0)
        return tni_yaml_error(b->f, n, b->err, "link '%s' is defined twice (first at line %d)",
                              name, b->name_node[i]->line);
    if (l >= TN_MAX_LINKS)
        return tni_yaml_error(b->f, ln, b->err, "more than %d links", TN_MAX_LINKS);
    b->name_node[l] = n;

    if (l == 0) {
        /* the root: no joint, no parent */
        static const char *const not_root[] = {"parent", "joint", "attach", "offset", "dofs"};
        for (k = 0; k < 5; k++)
            if ((n = tni_yaml_get(ln, not_root[k])))
                return tni_yaml_key_error(b->f, n, b->err,
                                          "the first link '%s' is the root and takes no '%s'",
                                          name, not_root[k]);
    } else {
        if ((st = tni_yaml_need(b->f, ln, "parent", &n, b->err)) ||
            (st = find_parent(b, links, n, name, &parent)) ||
            (st = tni_yaml_key_name(b->f, ln, "joint", 1, joint, sizeof joint, b->err)) ||
            (st = tni_yaml_key_enum(b->f, ln, "attach", 0, attach_names, &attach, b->err)) ||
            (st = sexed_key(b, ln, "offset", 0, 3, offset, &at)))
            return st;
        for (i = 1; i < l; i++)
            if (strcmp(m->joint_name[i], joint) == 0)
                return tni_yaml_error(b->f, tni_yaml_get(ln, "joint"), b->err,
                                      "joint '%s' is defined twice", joint);
        for (k = 0; k < 3; k++)
            origin[k] = (attach == 1 ? b->seg_end[parent][k] : 0.0) + offset[k] * b->H;
    }
    if ((st = tni_yaml_need(b->f, ln, "segment", &n, b->err)) ||
        (st = read_segment(b, n, l, &mass, com, inertia, geom.center, geom.size)))
        return st;
    if ((n = tni_yaml_get(ln, "geometry")) && (st = read_geometry(b, n, &geom)))
        return st;
    if ((st = tni_yaml_key_nonnegative(b->f, ln, "damage_weight", 0, &weight, b->err)))
        return st;

    if (tn_model_add_link(m, name, parent, l ? joint : NULL, origin, mass, com, inertia,
                          b->err) < 0)
        return at_node(b, ln, b->err ? b->err->code : TN_ERR_MODEL);
    /* a box with no x edge is no geometry (docs: all 0) */
    if ((geom.type != TN_GEOM_BOX || geom.size[0] > 0) &&
        tn_model_add_geom(m, l, (tn_geom_type)geom.type, geom.center, geom.rot, geom.size,
                          b->err) < 0)
        return at_node(b, tni_yaml_get(ln, "geometry") ? tni_yaml_get(ln, "geometry") : ln,
                       b->err ? b->err->code : TN_ERR_MODEL);
    m->link_damage_weight[l] = weight;

    if (l == 0)
        return TN_OK;
    if ((st = tni_yaml_need(b->f, ln, "dofs", &dofs, b->err)) ||
        (st = tni_yaml_seq(b->f, dofs, b->err)))
        return st;
    if (dofs->n == 0)
        return tni_yaml_error(b->f, dofs, b->err, "joint '%s' needs 1 to 3 DOFs", joint);
    for (d = dofs->child, count = 0; d; d = d->next, count++) {
        if (count == 3)
            return tni_yaml_error(b->f, d, b->err, "joint '%s' has more than 3 DOFs", joint);
        if ((st = read_dof(b, d)))
            return st;
    }
    return TN_OK;
}

static tn_status read_body(body *b, const tni_ynode *root)
{
    const tni_yfile *f = b->f;
    const tni_ynode *n, *links, *ln;
    char name[TN_NAME_MAX];
    int floating = 1;
    tn_status st;

    if ((st = tni_yaml_map(f, root, body_keys, b->err)) ||
        (st = tni_yaml_key_name(f, root, "name", 1, name, sizeof name, b->err)) ||
        (st = tni_yaml_key_positive(f, root, "stature", 1, &b->H, b->err)) ||
        (st = tni_yaml_key_positive(f, root, "mass", 1, &b->M, b->err)) ||
        (st = tni_yaml_key_enum(f, root, "sex", 1, sex_names, &b->sex, b->err)) ||
        (st = tni_yaml_key_bool(f, root, "floating", 0, &floating, b->err)))
        return st;
    if (b->size) { /* the same segment fractions, scaled to another subject */
        if (b->size->stature > 0)
            b->H = b->size->stature;
        if (b->size->mass > 0)
            b->M = b->size->mass;
        if (b->size->sex >= 0)
            b->sex = b->size->sex;
    }
    b->damage_weight = 1.0;
    if ((n = tni_yaml_get(root, "defaults"))) {
        if ((st = tni_yaml_map(f, n, default_keys, b->err)) ||
            (st = tni_yaml_key_nonnegative(f, n, "damage_weight", 0, &b->damage_weight,
                                           b->err)) ||
            (st = read_dof_params(b, n, &b->def)))
            return st;
    }
    tn_model_init(b->m, name, floating);
    b->m->stature = b->H;
    if ((st = tni_yaml_need(f, root, "links", &links, b->err)) ||
        (st = tni_yaml_seq(f, links, b->err)))
        return st;
    if (links->n == 0)
        return tni_yaml_error(f, links, b->err, "a body needs at least one link");
    for (ln = links->child; ln; ln = ln->next)
        if ((st = read_link(b, links, ln)))
            return st;
    return TN_OK;
}

/* the body file read for subject size (NULL: the file's), the range table applied */
static tn_status read_sized(tn_model *m, const char *body_path, const char *ranges_path,
                            const tn_body_size *size, tn_error *err)
{
    tni_yfile f;
    tn_status st;

    tn_model_init(m, "", 1);
    if ((st = tni_yaml_load(&f, body_path, err)))
        return st;
    {
        body ctx;
        memset(&ctx, 0, sizeof ctx);
        ctx.f = &f;
        ctx.err = err;
        ctx.m = m;
        ctx.size = size;
        if (size && (!(size->stature >= 0 && size->stature < 3.0) ||
                     !(size->mass >= 0 && size->mass < 500.0) || size->sex < -1 || size->sex > 1))
            st = tn_error_set(err, TN_ERR_ARG, body_path, 0, 0,
                              "body size out of range: stature %g m (0 < H < 3), mass %g kg "
                              "(0 < M < 500), sex %d", size->stature, size->mass, size->sex);
        else
            st = read_body(&ctx, f.root);
    }
    tni_yaml_free(&f);
    if (!st && ranges_path)
        st = tn_model_apply_ranges(m, ranges_path, err);
    if (st) {
        tn_model_init(m, "", 1);
        return st;
    }
    tn_error_clear(err);
    return TN_OK;
}

tn_status tni_model_finish(tn_model *m, const char *body_path, tn_error *err)
{
    tn_status st = tn_model_finish(m, err);
    if (st) {
        if (err)
            snprintf(err->file, sizeof err->file, "%s", body_path);
        tn_model_init(m, "", 1);
    }
    return st;
}

tn_status tni_model_read(tn_model *m, const char *body_path, const char *ranges_path,
                         tn_error *err)
{
    return read_sized(m, body_path, ranges_path, NULL, err);
}

tn_status tn_model_load(tn_model *m, const char *body_path, const char *ranges_path,
                        tn_error *err)
{
    return tn_model_load_sized(m, body_path, ranges_path, NULL, err);
}

tn_status tn_model_load_sized(tn_model *m, const char *body_path, const char *ranges_path,
                              const tn_body_size *size, tn_error *err)
{
    size_t n = strlen(body_path);
    tn_status st;
    if (n > 5 && strcmp(body_path + n - 5, ".urdf") == 0) {
        if (size) {
            tn_model_init(m, "", 1);
            return tn_error_set(err, TN_ERR_ARG, body_path, 0, 0,
                                "a robot's URDF has its own size: it cannot be scaled");
        }
        return tn_urdf_load(m, body_path, ranges_path, NULL, err);
    }
    st = read_sized(m, body_path, ranges_path, size, err);
    return st ? st : tni_model_finish(m, body_path, err);
}
