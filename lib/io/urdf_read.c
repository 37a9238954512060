/* URDF reader: a robot's links, joints, inertias and collision geometry as a tentou model
 * (tentou/urdf.h says what maps to what). */
#include "tentou/loader.h"
#include "tentou/urdf.h"
#include "mesh.h"
#include "xml.h"
#include "engine/spatial.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* a joint axis counts as the root's X, Y or Z when its other two components are this small
 * (the rounding a chain of rotated joint frames leaves, e.g. 1e-11 in Talos's grippers; 1e-10
 * rad moves nothing measurable);
 * any other is a tilted axis, which costs the engine a little more */
#define AXIS_TOLERANCE 1e-10

typedef struct ulink {
    const tni_xel *el;
    const char *name;
    int joint;          /* the joint it is the child of, -1 for the root */
    double R[9], P[3];  /* its frame at the zero pose, in the root's frame */
    int owner;          /* the tentou link that carries it */
    /* mass properties gathered into an owner: mass, first moment, inertia about P_owner */
    double mass, h[3], I[6];
} ulink;

/* a collision geometry, in its owner's frame, until the owner is a tentou link */
typedef struct ugeom {
    int owner;                        /* the ulink that carries it */
    int type;                         /* tn_geom_type */
    double pos[3], rot[9], size[3];
} ugeom;

typedef struct ujoint {
    const tni_xel *el;
    const char *name, *type;
    int parent, child;
} ujoint;

typedef struct reader {
    tni_xfile f;
    tn_error *err;
    tn_urdf_import *info;
    tn_urdf_bounds bounds; /* 0: none */
    char dir[512];      /* the URDF's folder */
    int nlink, njoint;
    ulink *link;
    ujoint *joint;
    int *order;         /* links in depth-first order from the root */
    int ngeom;
    ugeom geom[TN_MAX_GEOMS];
} reader;

/* ---- numbers and poses ---- */

static tn_status numbers(reader *r, const tni_xel *e, const char *attr, int n, int required,
                         const double *dflt, double *out)
{
    const char *s = tni_xml_attr(e, attr);
    char *end;
    int i;
    if (!s) {
        if (required)
            return tni_xml_error(&r->f, e, r->err, "<%s> needs the attribute '%s'", e->name,
                                 attr);
        for (i = 0; i < n; i++)
            out[i] = dflt ? dflt[i] : 0.0;
        return TN_OK;
    }
    for (i = 0; i < n; i++) {
        out[i] = strtod(s, &end);
        if (end == s || !isfinite(out[i]))
            return tni_xml_error(&r->f, e, r->err, "<%s %s=\"%s\">: expected %d number%s",
                                 e->name, attr, tni_xml_attr(e, attr), n, n > 1 ? "s" : "");
        s = end;
    }
    while (*s == ' ' || *s == '\t' || *s == '\n' || *s == '\r')
        s++;
    if (*s)
        return tni_xml_error(&r->f, e, r->err, "<%s %s=\"%s\">: expected %d number%s",
                             e->name, attr, tni_xml_attr(e, attr), n, n > 1 ? "s" : "");
    return TN_OK;
}

/* URDF's roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll), row-major */
static void rpy_matrix(const double rpy[3], double R[9])
{
    double cr = cos(rpy[0]), sr = sin(rpy[0]), cp = cos(rpy[1]), sp = sin(rpy[1]);
    double cy = cos(rpy[2]), sy = sin(rpy[2]);
    R[0] = cy * cp; R[1] = cy * sp * sr - sy * cr; R[2] = cy * sp * cr + sy * sr;
    R[3] = sy * cp; R[4] = sy * sp * sr + cy * cr; R[5] = sy * sp * cr - cy * sr;
    R[6] = -sp;     R[7] = cp * sr;                R[8] = cp * cr;
}

static void mat_mul(const double A[9], const double B[9], double C[9])
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
}

static void mat_vec(const double A[9], const double v[3], double out[3])
{
    int i;
    for (i = 0; i < 3; i++)
        out[i] = A[3 * i] * v[0] + A[3 * i + 1] * v[1] + A[3 * i + 2] * v[2];
}

/* an <origin xyz rpy> (either absent: zero) */
static tn_status origin(reader *r, const tni_xel *parent, double R[9], double p[3])
{
    const tni_xel *o = tni_xml_child(parent, "origin");
    double rpy[3] = {0, 0, 0};
    tn_status st;
    p[0] = p[1] = p[2] = 0.0;
    if (o && ((st = numbers(r, o, "xyz", 3, 0, NULL, p)) ||
              (st = numbers(r, o, "rpy", 3, 0, NULL, rpy))))
        return st;
    rpy_matrix(rpy, R);
    return TN_OK;
}

static tn_status name_of(reader *r, const tni_xel *e, const char **name)
{
    *name = tni_xml_attr(e, "name");
    if (!*name || !**name)
        return tni_xml_error(&r->f, e, r->err, "<%s> needs a name", e->name);
    return TN_OK;
}

static int link_index(const reader *r, const char *name)
{
    int i;
    for (i = 0; i < r->nlink; i++)
        if (strcmp(r->link[i].name, name) == 0)
            return i;
    return -1;
}

/* ---- the tree ---- */

static tn_status read_tree(reader *r)
{
    const tni_xel *root = r->f.root, *e;
    int i, n;
    tn_status st;
    if (strcmp(root->name, "robot") != 0)
        return tni_xml_error(&r->f, root, r->err, "expected <robot>, found <%s>", root->name);
    for (e = root->child; e; e = e->next) {
        r->nlink += strcmp(e->name, "link") == 0;
        r->njoint += strcmp(e->name, "joint") == 0;
    }
    if (r->nlink == 0)
        return tni_xml_error(&r->f, root, r->err, "the robot has no <link>");
    r->link = calloc((size_t)r->nlink, sizeof *r->link);
    r->joint = calloc((size_t)r->njoint + 1, sizeof *r->joint);
    r->order = calloc((size_t)r->nlink, sizeof *r->order);
    if (!r->link || !r->joint || !r->order)
        return tn_error_set(r->err, TN_ERR_NOMEM, r->f.path, 0, 0, "out of memory");
    for (n = 0, e = tni_xml_child(root, "link"); e; e = tni_xml_next(e), n++) {
        r->link[n].el = e;
        r->link[n].joint = -1;
        if ((st = name_of(r, e, &r->link[n].name)))
            return st;
        r->nlink = n; /* link_index sees the links before this one */
        if (link_index(r, r->link[n].name) >= 0)
            return tni_xml_error(&r->f, e, r->err, "link '%s' is defined twice", r->link[n].name);
    }
    r->nlink = n;
    for (n = 0, e = tni_xml_child(root, "joint"); e; e = tni_xml_next(e), n++) {
        ujoint *j = &r->joint[n];
        const tni_xel *pe = tni_xml_child(e, "parent"), *ce = tni_xml_child(e, "child");
        const char *pn = pe ? tni_xml_attr(pe, "link") : NULL;
        const char *cn = ce ? tni_xml_attr(ce, "link") : NULL;
        j->el = e;
        if ((st = name_of(r, e, &j->name)))
            return st;
        for (i = 0; i < n; i++)
            if (strcmp(r->joint[i].name, j->name) == 0)
                return tni_xml_error(&r->f, e, r->err, "joint '%s' is defined twice", j->name);
        if (!(j->type = tni_xml_attr(e, "type")))
            return tni_xml_error(&r->f, e, r->err, "joint '%s' needs a type", j->name);
        if (!pn || !cn)
            return tni_xml_error(&r->f, e, r->err, "joint '%s' needs <parent link=...> and "
                                 "<child link=...>", j->name);
        if ((j->parent = link_index(r, pn)) < 0)
            return tni_xml_error(&r->f, pe, r->err, "no link '%s'", pn);
        if ((j->child = link_index(r, cn)) < 0)
            return tni_xml_error(&r->f, ce, r->err, "no link '%s'", cn);
        if (r->link[j->child].joint >= 0)
            return tni_xml_error(&r->f, ce, r->err, "link '%s' is the child of two joints", cn);
        r->link[j->child].joint = n;
    }
    return TN_OK;
}

/* Orders the links depth first from the root (parents before children, as tentou's model
 * needs) and sets their zero-pose frames. */
static tn_status walk(reader *r)
{
    int root = -1, i, n = 0, top = 0;
    int *stack;
    tn_status st;
    for (i = 0; i < r->nlink; i++)
        if (r->link[i].joint < 0) {
            if (root >= 0)
                return tni_xml_error(&r->f, r->link[i].el, r->err,
                                     "links '%s' and '%s' both have no parent joint: a robot "
                                     "is one tree", r->link[root].name, r->link[i].name);
            root = i;
        }
    if (root < 0)
        return tni_xml_error(&r->f, r->f.root, r->err, "every link has a parent: the joints "
                             "form a loop");
    stack = malloc(sizeof(int) * (size_t)r->nlink);
    if (!stack)
        return tn_error_set(r->err, TN_ERR_NOMEM, r->f.path, 0, 0, "out of memory");
    memset(r->link[root].R, 0, sizeof r->link[root].R);
    r->link[root].R[0] = r->link[root].R[4] = r->link[root].R[8] = 1.0;
    stack[top++] = root;
    while (top > 0) {
        int p = stack[--top];
        r->order[n++] = p;
        /* children pushed last to first, so that they come out in file order */
        for (i = r->njoint - 1; i >= 0; i--) {
            const ujoint *j = &r->joint[i];
            ulink *c = &r->link[j->child];
            double Ro[9], po[3], d[3];
            if (j->parent != p)
                continue;
            if ((st = origin(r, j->el, Ro, po))) {
                free(stack);
                return st;
            }
            mat_mul(r->link[p].R, Ro, c->R);
            mat_vec(r->link[p].R, po, d);
            c->P[0] = r->link[p].P[0] + d[0];
            c->P[1] = r->link[p].P[1] + d[1];
            c->P[2] = r->link[p].P[2] + d[2];
            stack[top++] = j->child;
        }
    }
    free(stack);
    if (n < r->nlink)
        for (i = 0; i < r->nlink; i++) {
            int k;
            for (k = 0; k < n && r->order[k] != i; k++)
                ;
            if (k == n)
                return tni_xml_error(&r->f, r->link[i].el, r->err,
                                     "link '%s' is not connected to the root '%s' (its joints "
                                     "form a loop)", r->link[i].name, r->link[root].name);
        }
    return TN_OK;
}

/* ---- mass properties and geometry, gathered into the owning tentou link ---- */

static tn_status add_inertial(reader *r, const ulink *u, ulink *owner)
{
    const tni_xel *in = tni_xml_child(u->el, "inertial"), *me, *ie;
    double Ri[9], c[3], Rw[9], cw[3], mass, v[6], I[9], T[9], Iw[9];
    tn_status st;
    int i, k;
    if (!in)
        return TN_OK;
    if (!(me = tni_xml_child(in, "mass")) || !(ie = tni_xml_child(in, "inertia")))
        return tni_xml_error(&r->f, in, r->err, "<inertial> of link '%s' needs <mass> and "
                             "<inertia>", u->name);
    if ((st = origin(r, in, Ri, c)) || (st = numbers(r, me, "value", 1, 1, NULL, &mass)))
        return st;
    if (mass < 0)
        return tni_xml_error(&r->f, me, r->err, "link '%s' has a negative mass", u->name);
    {
        static const char *const names[6] = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"};
        for (k = 0; k < 6; k++)
            if ((st = numbers(r, ie, names[k], 1, 1, NULL, &v[k])))
                return st;
    }
    if (v[0] < 0 || v[1] < 0 || v[2] < 0 || v[0] + v[1] < v[2] * (1 - 1e-12) ||
        v[1] + v[2] < v[0] * (1 - 1e-12) || v[0] + v[2] < v[1] * (1 - 1e-12))
        return tni_xml_error(&r->f, ie, r->err, "link '%s' has a non-physical inertia (a "
                             "moment is negative or exceeds the sum of the other two)", u->name);
    I[0] = v[0]; I[1] = v[3]; I[2] = v[4];
    I[3] = v[3]; I[4] = v[1]; I[5] = v[5];
    I[6] = v[4]; I[7] = v[5]; I[8] = v[2];
    /* into the root's axes: Iw = Rw I Rw^T, Rw = R_link R_inertial; the centre of mass
     * relative to the owner's origin */
    mat_mul(u->R, Ri, Rw);
    mat_mul(Rw, I, T);
    for (i = 0; i < 3; i++)
        for (k = 0; k < 3; k++)
            Iw[3 * i + k] = T[3 * i] * Rw[3 * k] + T[3 * i + 1] * Rw[3 * k + 1] +
                            T[3 * i + 2] * Rw[3 * k + 2];
    mat_vec(u->R, c, cw);
    for (i = 0; i < 3; i++)
        cw[i] += u->P[i] - owner->P[i];
    /* about the owner's origin: I_o = I_c + m (c.c 1 - c c^T) */
    {
        double cc = cw[0] * cw[0] + cw[1] * cw[1] + cw[2] * cw[2];
        owner->I[0] += Iw[0] + mass * (cc - cw[0] * cw[0]);
        owner->I[1] += Iw[4] + mass * (cc - cw[1] * cw[1]);
        owner->I[2] += Iw[8] + mass * (cc - cw[2] * cw[2]);
        owner->I[3] += Iw[1] - mass * cw[0] * cw[1];
        owner->I[4] += Iw[2] - mass * cw[0] * cw[2];
        owner->I[5] += Iw[5] - mass * cw[1] * cw[2];
    }
    owner->mass += mass;
    for (i = 0; i < 3; i++)
        owner->h[i] += mass * cw[i];
    return TN_OK;
}

/* "package://PKG/rest": a folder named PKG at or above the URDF's folder, or beside one */
static int resolve_mesh(const reader *r, const char *uri, char *out, size_t size)
{
    struct stat st;
    char dir[512], pkg[256];
    const char *rest;
    if (strncmp(uri, "file://", 7) == 0) {
        snprintf(out, size, "%s", uri + 7);
        return stat(out, &st) == 0;
    }
    if (strncmp(uri, "package://", 10) != 0) {
        if (uri[0] == '/')
            snprintf(out, size, "%s", uri);
        else
            snprintf(out, size, "%s/%s", r->dir, uri);
        return stat(out, &st) == 0;
    }
    uri += 10;
    while (*uri == '/') /* "package:///name/..." is seen in the wild */
        uri++;
    rest = strchr(uri, '/');
    if (!rest || rest == uri || (size_t)(rest - uri) >= sizeof pkg)
        return 0;
    snprintf(pkg, sizeof pkg, "%.*s", (int)(rest - uri), uri);
    snprintf(dir, sizeof dir, "%s", r->dir);
    for (;;) {
        char *slash = strrchr(dir, '/');
        const char *base = slash ? slash + 1 : dir;
        if (strcmp(base, pkg) == 0 &&
            snprintf(out, size, "%s%s", dir, rest) < (int)size && stat(out, &st) == 0)
            return 1;
        if (snprintf(out, size, "%s/%s%s", dir, pkg, rest) < (int)size && stat(out, &st) == 0)
            return 1;
        if (!slash || slash == dir)
            return 0;
        *slash = '\0';
    }
}

/* A collision element of link u as a geometry of its owner o: a box, a sphere exactly; a
 * cylinder as the capsule of its radius and length (its cylinder capped by two half spheres);
 * a mesh as its bounding box in o's frame. */
static tn_status add_collision(reader *r, const ulink *u, const tni_xel *col, int owner)
{
    static const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const tni_xel *g = tni_xml_child(col, "geometry"), *s;
    const ulink *o = &r->link[owner];
    double Rc[9], pc[3];
    ugeom *out;
    tn_status st;
    int i;
    if (!g || !g->child)
        return tni_xml_error(&r->f, col, r->err, "<collision> of link '%s' needs a <geometry>",
                             u->name);
    s = g->child;
    if (r->ngeom >= TN_MAX_GEOMS)
        return tni_xml_error(&r->f, col, r->err, "more than %d collision geometries "
                             "(TN_MAX_GEOMS)", TN_MAX_GEOMS);
    out = &r->geom[r->ngeom];
    out->owner = owner;
    if ((st = origin(r, col, Rc, pc)))
        return st;
    mat_mul(u->R, Rc, out->rot);
    mat_vec(u->R, pc, out->pos);
    for (i = 0; i < 3; i++)
        out->pos[i] += u->P[i] - o->P[i];
    memset(out->size, 0, sizeof out->size);
    if (!strcmp(s->name, "box")) {
        if ((st = numbers(r, s, "size", 3, 1, NULL, out->size)))
            return st;
        out->type = TN_GEOM_BOX;
        r->info->boxes++;
    } else if (!strcmp(s->name, "sphere")) {
        if ((st = numbers(r, s, "radius", 1, 1, NULL, out->size)))
            return st;
        out->type = TN_GEOM_SPHERE;
        r->info->spheres++;
    } else if (!strcmp(s->name, "cylinder")) {
        if ((st = numbers(r, s, "radius", 1, 1, NULL, out->size)) ||
            (st = numbers(r, s, "length", 1, 1, NULL, out->size + 1)))
            return st;
        out->type = TN_GEOM_CAPSULE; /* along the cylinder's own z, rot's third column */
        r->info->cylinders++;
    } else if (!strcmp(s->name, "mesh")) {
        static const double one[3] = {1, 1, 1};
        const char *uri = tni_xml_attr(s, "filename");
        char path[1024];
        double scale[3], lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
        double hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
        tn_error merr;
        if (!uri)
            return tni_xml_error(&r->f, s, r->err, "<mesh> needs a filename");
        if ((st = numbers(r, s, "scale", 3, 0, one, scale)))
            return st;
        if (!resolve_mesh(r, uri, path, sizeof path))
            return tni_xml_error(&r->f, s, r->err, "mesh '%s' not found (a package:// name "
                                 "is looked for at and above the URDF's folder)", uri);
        if ((st = tni_mesh_bounds(path, scale, out->rot, out->pos, lo, hi, &merr)))
            /* a fault inside the mesh file is shown where it is */
            return merr.line > 0 ? tn_error_set(r->err, st, merr.file, merr.line, merr.column,
                                                "%s (the mesh of link '%s', URDF line %d)",
                                                merr.message, u->name, s->line)
                                 : tni_xml_error(&r->f, s, r->err, "mesh '%s': %s", uri,
                                                 merr.message);
        for (i = 0; i < 3; i++) {
            out->pos[i] = 0.5 * (lo[i] + hi[i]);
            out->size[i] = hi[i] - lo[i];
        }
        memcpy(out->rot, identity, sizeof out->rot);
        out->type = TN_GEOM_BOX;
        r->info->meshes++;
    } else {
        return tni_xml_error(&r->f, s, r->err, "unknown geometry <%s> (box, sphere, cylinder "
                             "or mesh)", s->name);
    }
    for (i = 0; i < 3; i++)
        if (!(out->size[i] >= 0) || !isfinite(out->size[i]))
            return tni_xml_error(&r->f, s, r->err, "<%s> has a negative size", s->name);
    if (out->type != TN_GEOM_BOX && !(out->size[0] > 0))
        return tni_xml_error(&r->f, s, r->err, "<%s> needs a positive radius", s->name);
    /* a box of no extent at all (a mesh of one point) is nothing to touch with */
    if (out->type == TN_GEOM_BOX && !(out->size[0] > 0 || out->size[1] > 0 || out->size[2] > 0))
        return TN_OK;
    r->ngeom++;
    return TN_OK;
}

/* ---- bounds on mass and inertia ---- */

/* The principal moments lam and axes (the columns of V, row-major) of the symmetric inertia
 * I (xx yy zz xy xz yz), by cyclic Jacobi rotations: each zeroes one off-diagonal entry, and a
 * few sweeps bring all three to rounding. */
static void principal_moments(const double I[6], double lam[3], double V[9])
{
    double A[9];
    int sweep, p, q, k;
    A[0] = I[0]; A[1] = I[3]; A[2] = I[4];
    A[3] = I[3]; A[4] = I[1]; A[5] = I[5];
    A[6] = I[4]; A[7] = I[5]; A[8] = I[2];
    memset(V, 0, 9 * sizeof(double));
    V[0] = V[4] = V[8] = 1.0;
    for (sweep = 0; sweep < 50; sweep++) {
        double off = fabs(A[1]) + fabs(A[2]) + fabs(A[5]);
        if (off <= 1e-300 || off <= 1e-17 * (fabs(A[0]) + fabs(A[4]) + fabs(A[8])))
            break;
        for (p = 0; p < 2; p++)
            for (q = p + 1; q < 3; q++) {
                double apq = A[3 * p + q], theta, t, c, sn;
                if (apq == 0.0)
                    continue;
                theta = (A[3 * q + q] - A[3 * p + p]) / (2 * apq);
                t = (theta >= 0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1));
                c = 1 / sqrt(t * t + 1);
                sn = t * c;
                for (k = 0; k < 3; k++) { /* A = A J, then A = J^T A; V = V J */
                    double akp = A[3 * k + p], akq = A[3 * k + q];
                    A[3 * k + p] = c * akp - sn * akq;
                    A[3 * k + q] = sn * akp + c * akq;
                }
                for (k = 0; k < 3; k++) {
                    double apk = A[3 * p + k], aqk = A[3 * q + k];
                    A[3 * p + k] = c * apk - sn * aqk;
                    A[3 * q + k] = sn * apk + c * aqk;
                }
                for (k = 0; k < 3; k++) {
                    double vkp = V[3 * k + p], vkq = V[3 * k + q];
                    V[3 * k + p] = c * vkp - sn * vkq;
                    V[3 * k + q] = sn * vkp + c * vkq;
                }
            }
    }
    for (k = 0; k < 3; k++)
        lam[k] = A[4 * k];
}

/* Raises a link's mass and principal moments of inertia about its centre of mass to the
 * bounds, as MuJoCo's compiler does with boundmass and boundinertia (its inertia is always
 * principal): a raised mass stays at the centre of mass (a massless link's is its origin), a
 * raised moment keeps its principal axis. Returns what it raised: 1 the mass, 2 the inertia. */
static int apply_bounds(const tn_urdf_bounds *b, double *mass, double I[6])
{
    double lam[3], V[9];
    int raised = 0, i, j, k;
    if (*mass < b->mass) {
        *mass = b->mass;
        raised |= 1;
    }
    if (!(b->inertia > 0))
        return raised;
    principal_moments(I, lam, V);
    if (lam[0] >= b->inertia && lam[1] >= b->inertia && lam[2] >= b->inertia)
        return raised; /* left exactly as read */
    for (k = 0; k < 3; k++)
        if (lam[k] < b->inertia)
            lam[k] = b->inertia;
    {
        static const int row[6] = {0, 1, 2, 0, 0, 1}, col[6] = {0, 1, 2, 1, 2, 2};
        for (i = 0; i < 6; i++) { /* I = V diag(lam) V^T */
            double sum = 0.0;
            for (j = 0; j < 3; j++)
                sum += V[3 * row[i] + j] * lam[j] * V[3 * col[i] + j];
            I[i] = sum;
        }
    }
    return raised | 2;
}

/* ---- the model ---- */

static tn_status add_joint(reader *r, tn_model *m, const ujoint *j, const ulink *u)
{
    const tni_xel *ax = tni_xml_child(j->el, "axis"), *lim = tni_xml_child(j->el, "limit");
    const tni_xel *dyn = tni_xml_child(j->el, "dynamics");
    static const double xaxis[3] = {1, 0, 0};
    double a[3], w[3], n, lo = -TNI_PI, hi = TNI_PI, effort = 0, damping = 0;
    int k, best = 0, d, prismatic = !strcmp(j->type, "prismatic");
    tn_status st;
    if (ax && (st = numbers(r, ax, "xyz", 3, 0, xaxis, a)))
        return st;
    if (!ax)
        memcpy(a, xaxis, sizeof a);
    n = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(n > 0))
        return tni_xml_error(&r->f, ax, r->err, "joint '%s' has a zero axis", j->name);
    for (k = 0; k < 3; k++)
        a[k] /= n;
    mat_vec(u->R, a, w);
    for (k = 1; k < 3; k++)
        if (fabs(w[k]) > fabs(w[best]))
            best = k;
    if (fabs(w[(best + 1) % 3]) <= AXIS_TOLERANCE && fabs(w[(best + 2) % 3]) <= AXIS_TOLERANCE) {
        /* snapped onto that axis exactly */
        double sign = w[best] > 0 ? 1.0 : -1.0;
        w[0] = w[1] = w[2] = 0.0;
        w[best] = sign;
    }
    if (!strcmp(j->type, "revolute") || prismatic) {
        if (!lim)
            return tni_xml_error(&r->f, j->el, r->err, "%s joint '%s' needs a <limit>", j->type,
                                 j->name);
        if ((st = numbers(r, lim, "lower", 1, 1, NULL, &lo)) ||
            (st = numbers(r, lim, "upper", 1, 1, NULL, &hi)))
            return st;
        if (!(lo <= hi))
            return tni_xml_error(&r->f, lim, r->err, "joint '%s': lower > upper", j->name);
    }
    if (lim && (st = numbers(r, lim, "effort", 1, 0, NULL, &effort)))
        return st;
    if (effort < 0)
        return tni_xml_error(&r->f, lim, r->err, "joint '%s' has a negative effort", j->name);
    if (dyn && (st = numbers(r, dyn, "damping", 1, 0, NULL, &damping)))
        return st;
    if (damping < 0)
        return tni_xml_error(&r->f, dyn, r->err, "joint '%s' has a negative damping", j->name);
    /* a slide's limits are metres, its effort newtons and its damping N s/m: tentou's units */
    d = tn_model_add_dof_along(m, j->name, prismatic ? TN_JOINT_PRISMATIC : TN_JOINT_REVOLUTE,
                               w, j->type, r->err);
    if (d < 0)
        return tni_xml_error(&r->f, j->el, r->err, "%s", r->err ? r->err->message : "bad joint");
    m->dof_range[d][0] = lo;
    m->dof_range[d][1] = hi;
    m->dof_start[d] = lo > 0 ? lo : hi < 0 ? hi : 0.0;
    m->dof_torque_limit[d] = effort;
    m->dof_damping[d] = damping;
    return TN_OK;
}

/* The owners: the root and every link below a moving joint; a fixed joint's child is
 * merged into its parent's owner. */
static tn_status assign_owners(reader *r, int *nown)
{
    int k;
    *nown = 0;
    for (k = 0; k < r->nlink; k++) {
        ulink *u = &r->link[r->order[k]];
        const ujoint *j = u->joint >= 0 ? &r->joint[u->joint] : NULL;
        if (!j) {
            u->owner = r->order[k];
            ++*nown;
        } else if (!strcmp(j->type, "fixed")) {
            u->owner = r->link[j->parent].owner;
            r->info->merged++;
        } else if (!strcmp(j->type, "revolute") || !strcmp(j->type, "continuous") ||
                   !strcmp(j->type, "prismatic")) {
            u->owner = r->order[k];
            ++*nown;
            r->info->prismatic += !strcmp(j->type, "prismatic");
        } else {
            return tni_xml_error(&r->f, j->el, r->err, "joint '%s' has type '%s' (revolute, "
                                 "continuous, prismatic or fixed)", j->name, j->type);
        }
    }
    if (*nown > TN_MAX_LINKS)
        return tni_xml_error(&r->f, r->f.root, r->err, "the robot has %d moving links with its "
                             "root, more than tentou's %d (TN_MAX_LINKS)", *nown, TN_MAX_LINKS);
    return TN_OK;
}

static tn_status build(reader *r, tn_model *m)
{
    int k, i, nown;
    tn_status st;
    const char *rname = tni_xml_attr(r->f.root, "name");
    if ((st = assign_owners(r, &nown)))
        return st;
    for (k = 0; k < r->nlink; k++) {
        ulink *u = &r->link[r->order[k]], *o = &r->link[u->owner];
        const tni_xel *c;
        if ((st = add_inertial(r, u, o)))
            return st;
        for (c = tni_xml_child(u->el, "collision"); c; c = tni_xml_next(c))
            if ((st = add_collision(r, u, c, u->owner)))
                return st;
    }
    tn_model_init(m, rname ? rname : "", 1);
    if (rname && strlen(rname) >= TN_NAME_MAX)
        snprintf(m->name, sizeof m->name, "%.*s", TN_NAME_MAX - 1, rname);
    for (k = 0; k < r->nlink; k++) {
        int li = r->order[k], l, parent = -1;
        ulink *u = &r->link[li];
        const ujoint *j = u->joint >= 0 ? &r->joint[u->joint] : NULL;
        double off[3] = {0, 0, 0}, com[3] = {0, 0, 0}, I[6], mass;
        int raised;
        if (u->owner != li)
            continue;
        if (j) {
            const ulink *po = &r->link[r->link[j->parent].owner];
            parent = tn_model_link_index(m, po->name);
            for (i = 0; i < 3; i++)
                off[i] = u->P[i] - po->P[i];
        }
        /* inertia about the centre of mass from the one about the origin */
        if (u->mass > 0)
            for (i = 0; i < 3; i++)
                com[i] = u->h[i] / u->mass;
        I[0] = u->I[0] - u->mass * (com[1] * com[1] + com[2] * com[2]);
        I[1] = u->I[1] - u->mass * (com[0] * com[0] + com[2] * com[2]);
        I[2] = u->I[2] - u->mass * (com[0] * com[0] + com[1] * com[1]);
        I[3] = u->I[3] + u->mass * com[0] * com[1];
        I[4] = u->I[4] + u->mass * com[0] * com[2];
        I[5] = u->I[5] + u->mass * com[1] * com[2];
        mass = u->mass;
        raised = apply_bounds(&r->bounds, &mass, I);
        l = tn_model_add_link(m, u->name, parent, j ? j->name : NULL, off, mass, com, I,
                              r->err);
        if (l < 0)
            return tni_xml_error(&r->f, u->el, r->err, "%s", r->err ? r->err->message : "bad link");
        r->info->bounded[l] = (unsigned char)raised;
        r->info->bounded_mass += raised & 1;
        r->info->bounded_inertia += (raised & 2) != 0;
        for (i = 0; i < r->ngeom; i++)
            if (r->geom[i].owner == li) {
                const ugeom *g = &r->geom[i];
                if (tn_model_add_geom(m, l, (tn_geom_type)g->type, g->pos, g->rot, g->size,
                                      r->err) < 0)
                    return tni_xml_error(&r->f, u->el, r->err, "%s",
                                         r->err ? r->err->message : "bad geometry");
            }
        if (j && (st = add_joint(r, m, j, u)))
            return st;
    }
    if ((st = tn_model_finish(m, r->err)) && r->err) {
        /* the file's name before the model's reason (copied: the reason is in r->err), and for
         * a singular mass matrix (massless links, as many robot files have) the remedy */
        char why[sizeof r->err->message];
        snprintf(why, sizeof why, "%s", r->err->message);
        return tn_error_set(r->err, st, r->f.path, 0, 0, "%s%s", why,
                            strstr(why, "mass matrix is singular") && !(r->bounds.mass > 0)
                                ? " (tentou urdf --bound-mass KG --bound-inertia KGM2)" : "");
    }
    return st;
}

static void write_note(tn_urdf_import *in, const tn_urdf_bounds *b)
{
    int n = 0;
    n = snprintf(in->note, sizeof in->note, "%d fixed joint%s merged into %s parent%s",
                 in->merged, in->merged == 1 ? "" : "s", in->merged == 1 ? "its" : "their",
                 in->merged == 1 ? "" : "s");
    if (in->boxes + in->meshes + in->spheres + in->cylinders == 0)
        n += snprintf(in->note + n, sizeof in->note - (size_t)n, "; no collision geometry: no "
                      "link touches the floor");
    if (in->prismatic > 0 && (size_t)n < sizeof in->note)
        n += snprintf(in->note + n, sizeof in->note - (size_t)n, "; %d prismatic joint%s",
                      in->prismatic, in->prismatic == 1 ? "" : "s");
    if (in->cylinders > 0 && (size_t)n < sizeof in->note)
        n += snprintf(in->note + n, sizeof in->note - (size_t)n, "; %d cylinder%s approximated "
                      "by the capsule%s of the same radius and length (the cylinder capped by "
                      "half spheres)", in->cylinders, in->cylinders == 1 ? "" : "s",
                      in->cylinders == 1 ? "" : "s");
    if (in->meshes > 0 && (size_t)n < sizeof in->note)
        n += snprintf(in->note + n, sizeof in->note - (size_t)n, "; %d mesh%s approximated by "
                      "%s bounding box%s", in->meshes, in->meshes == 1 ? "" : "es",
                      in->meshes == 1 ? "its" : "their", in->meshes == 1 ? "" : "es");
    if (in->bounded_mass > 0 && (size_t)n < sizeof in->note)
        n += snprintf(in->note + n, sizeof in->note - (size_t)n, "; the mass of %d link%s raised "
                      "to %g kg", in->bounded_mass, in->bounded_mass == 1 ? "" : "s", b->mass);
    if (in->bounded_inertia > 0 && (size_t)n < sizeof in->note)
        snprintf(in->note + n, sizeof in->note - (size_t)n, "; principal inertias of %d link%s "
                 "raised to %g kg m^2", in->bounded_inertia, in->bounded_inertia == 1 ? "" : "s",
                 b->inertia);
}

tn_status tn_urdf_load(tn_model *m, const char *path, const char *ranges_path,
                       tn_urdf_import *info, tn_error *err)
{
    return tn_urdf_load_bounded(m, path, ranges_path, NULL, info, err);
}

tn_status tn_urdf_load_bounded(tn_model *m, const char *path, const char *ranges_path,
                               const tn_urdf_bounds *bounds, tn_urdf_import *info, tn_error *err)
{
    reader r;
    tn_urdf_import scratch;
    tn_status st;
    const char *slash = strrchr(path, '/');
    memset(&r, 0, sizeof r);
    r.err = err;
    r.info = info ? info : &scratch;
    memset(r.info, 0, sizeof *r.info);
    tn_error_clear(err);
    if (bounds) {
        if (!(bounds->mass >= 0 && bounds->mass < HUGE_VAL) ||
            !(bounds->inertia >= 0 && bounds->inertia < HUGE_VAL)) {
            tn_model_init(m, "", 1);
            return tn_error_set(err, TN_ERR_ARG, path, 0, 0, "bounds on mass %g kg and inertia "
                                "%g kg m^2: each needs a finite value >= 0", bounds->mass,
                                bounds->inertia);
        }
        r.bounds = *bounds;
    }
    if (slash)
        snprintf(r.dir, sizeof r.dir, "%.*s", (int)(slash - path), path);
    else
        snprintf(r.dir, sizeof r.dir, ".");
    if ((st = tni_xml_load(&r.f, path, err)))
        goto done;
    if ((st = read_tree(&r)) || (st = walk(&r)) || (st = build(&r, m)))
        goto done;
    if (ranges_path && (st = tn_model_apply_ranges(m, ranges_path, err)))
        goto done;
    write_note(r.info, &r.bounds);
done:
    if (st)
        tn_model_init(m, "", 1);
    tni_xml_free(&r.f);
    free(r.link);
    free(r.joint);
    free(r.order);
    return st;
}
