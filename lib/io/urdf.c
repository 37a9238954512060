/* URDF writer: a model as links, revolute and prismatic joints and massless links between the
 * DOFs of a joint. */
#include "tentou/urdf.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Where the text goes: a caller buffer (counting what it would need) or a stream. */
typedef struct sink {
    char *buf;     /* NULL when writing to f */
    size_t size;   /* bytes of buf */
    size_t len;    /* bytes produced so far (buffer mode: needed, even past size) */
    FILE *f;       /* NULL when writing to buf */
    int failed;    /* a write to f failed */
} sink;

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void out(sink *s, const char *fmt, ...)
{
    va_list ap;
    int n;
    va_start(ap, fmt);
    if (s->f) {
        n = vfprintf(s->f, fmt, ap);
        if (n < 0)
            s->failed = 1;
    } else {
        char *dst = s->len < s->size ? s->buf + s->len : NULL;
        size_t room = s->len < s->size ? s->size - s->len : 0;
        n = vsnprintf(dst, room, fmt, ap);
    }
    va_end(ap);
    if (n > 0)
        s->len += (size_t)n;
}

/* A name as XML attribute text: the five special characters escaped. */
static void out_name(sink *s, const char *name)
{
    for (; *name; name++) {
        switch (*name) {
        case '&': out(s, "&amp;"); break;
        case '<': out(s, "&lt;"); break;
        case '>': out(s, "&gt;"); break;
        case '"': out(s, "&quot;"); break;
        case '\'': out(s, "&apos;"); break;
        default: out(s, "%c", *name);
        }
    }
}

/* The name of the link that DOF j of link l ends at: the link itself for its last DOF. */
static void out_dof_child(sink *s, const tn_model *m, int l, int j)
{
    out_name(s, m->link_name[l]);
    if (j < m->link_dof_adr[l] + m->link_dof_num[l] - 1) {
        out(s, "__");
        out_name(s, m->dof_name[j]);
    }
}

static void out_vec(sink *s, const double v[3])
{
    out(s, "%.17g %.17g %.17g", v[0], v[1], v[2]);
}

/* roll, pitch, yaw of rotation R (row-major), URDF's fixed-axis X-Y-Z: R = Rz(y) Ry(p) Rx(r) */
static void out_rpy(sink *s, const double R[9])
{
    double pitch = asin(R[6] < -1 ? 1 : R[6] > 1 ? -1 : -R[6]), roll, yaw;
    if (fabs(R[6]) < 1 - 1e-12) {
        roll = atan2(R[7], R[8]);
        yaw = atan2(R[3], R[0]);
    } else { /* gimbal lock: the roll folds into the yaw */
        roll = 0.0;
        yaw = atan2(-R[1], R[4]);
    }
    out(s, "%.17g %.17g %.17g", roll + 0.0, pitch + 0.0, yaw + 0.0); /* no -0 */
}

/* one <visual> or <collision> element: a shape at centre c with axes R in the link frame */
static void out_shape(sink *s, const char *what, const double c[3], const double R[9],
                      const char *shape)
{
    out(s, "    <%s>\n      <origin xyz=\"", what);
    out_vec(s, c);
    out(s, "\" rpy=\"");
    out_rpy(s, R);
    out(s, "\"/>\n      <geometry>%s</geometry>\n    </%s>\n", shape, what);
}

/* Geometry g as visual and collision elements. URDF has no capsule: a capsule is written as
 * its cylinder (the same radius and length), which tentou's reader takes back as the same
 * capsule; the comment says so to other readers. */
static void out_geom(sink *s, const tn_model *m, int g)
{
    const double *sz = m->geom_size[g], *R = m->geom_rot[g], *c = m->geom_pos[g];
    char shape[160];
    int v;
    if (m->geom_type[g] == TN_GEOM_CAPSULE)
        out(s, "    <!-- a capsule: this cylinder capped by two half spheres of its radius -->\n");
    for (v = 0; v < 2; v++) {
        const char *what = v == 0 ? "visual" : "collision";
        if (m->geom_type[g] == TN_GEOM_BOX)
            snprintf(shape, sizeof shape, "<box size=\"%.17g %.17g %.17g\"/>", sz[0], sz[1], sz[2]);
        else if (m->geom_type[g] == TN_GEOM_SPHERE)
            snprintf(shape, sizeof shape, "<sphere radius=\"%.17g\"/>", sz[0]);
        else
            snprintf(shape, sizeof shape, "<cylinder radius=\"%.17g\" length=\"%.17g\"/>", sz[0],
                     sz[1]);
        out_shape(s, what, c, R, shape);
    }
}

static void out_link(sink *s, const tn_model *m, int l)
{
    const double *I = m->link_inertia[l];
    int g;
    out(s, "  <link name=\"");
    out_name(s, m->link_name[l]);
    out(s, "\">\n    <inertial>\n      <origin xyz=\"");
    out_vec(s, m->link_com[l]);
    out(s, "\" rpy=\"0 0 0\"/>\n      <mass value=\"%.17g\"/>\n", m->link_mass[l]);
    out(s, "      <inertia ixx=\"%.17g\" ixy=\"%.17g\" ixz=\"%.17g\" iyy=\"%.17g\" iyz=\"%.17g\" "
           "izz=\"%.17g\"/>\n    </inertial>\n",
        I[0], I[3], I[4], I[1], I[5], I[2]);
    /* a box with a zero edge is flat: not written */
    for (g = 0; g < m->ngeom; g++)
        if (m->geom_link[g] == l && (m->geom_type[g] != TN_GEOM_BOX ||
                                     (m->geom_size[g][0] > 0 && m->geom_size[g][1] > 0 &&
                                      m->geom_size[g][2] > 0)))
            out_geom(s, m, g);
    out(s, "  </link>\n");
}

/* A massless link between two DOFs of one joint: an explicit zero inertial, which Pinocchio
 * reads as exactly zero and MuJoCo raises to its bounds (see out_model). */
static void out_intermediate(sink *s, const tn_model *m, int l, int j)
{
    out(s, "  <link name=\"");
    out_dof_child(s, m, l, j);
    out(s, "\">\n    <inertial>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n"
           "      <mass value=\"0\"/>\n"
           "      <inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/>\n"
           "    </inertial>\n  </link>\n");
}

static void out_joint(sink *s, const tn_model *m, int l, int j)
{
    static const double zero[3] = {0, 0, 0};
    int first = j == m->link_dof_adr[l];
    double axis[3];
    double effort = m->dof_torque_limit[j] > 0 ? m->dof_torque_limit[j] : TN_URDF_EFFORT_UNBOUNDED;
    tn_model_dof_axis(m, j, axis);
    out(s, "  <joint name=\"");
    out_name(s, m->dof_name[j]);
    out(s, "\" type=\"%s\">\n    <parent link=\"",
        m->dof_type[j] == TN_JOINT_PRISMATIC ? "prismatic" : "revolute");
    if (first)
        out_name(s, m->link_name[m->link_parent[l]]);
    else
        out_dof_child(s, m, l, j - 1);
    out(s, "\"/>\n    <child link=\"");
    out_dof_child(s, m, l, j);
    out(s, "\"/>\n    <origin xyz=\"");
    out_vec(s, first ? m->link_offset[l] : zero);
    out(s, "\" rpy=\"0 0 0\"/>\n    <axis xyz=\"");
    out_vec(s, axis);
    out(s, "\"/>\n    <limit lower=\"%.17g\" upper=\"%.17g\" effort=\"%.17g\" "
           "velocity=\"%.17g\"/>\n  </joint>\n",
        m->dof_range[j][0], m->dof_range[j][1], effort, TN_URDF_VELOCITY_LIMIT);
}

static void out_model(sink *s, const tn_model *m)
{
    int l, j;
    out(s, "<?xml version=\"1.0\"?>\n");
    out(s, "<!-- tentou model '");
    /* "--" may not appear inside an XML comment: markup characters and a dash before a dash
     * become '_' */
    {
        const char *c;
        for (c = m->name; *c; c++) {
            int bad = (*c == '-' && c[1] == '-') || *c == '<' || *c == '>' || *c == '&';
            out(s, "%c", bad ? '_' : *c);
        }
    }
    out(s, "': %d links, %d DOFs, %s root (the root joint is not written), total mass %.17g kg."
           " Joints are named after the DOFs.\n"
           "     For kinematics and dynamics tools (Pinocchio, RBDL, ROS): one revolute joint per "
           "DOF, massless\n     links between the DOFs of one joint, the contact geometries as "
           "visual and collision geometry\n     (a capsule as its cylinder).\n"
           "     Not a simulation set-up: a URDF has no root joint (readers fix the root unless "
           "told\n     otherwise) and no floor. For MuJoCo write MJCF with `tentou mjcf`: "
           "this file loaded in\n     MuJoCo directly gets a fixed base and contacts between "
           "links, since the massless\n     in-between links defeat its parent-child contact "
           "filter. -->\n",
        m->nlink, m->ndof, m->floating ? "floating" : "fixed", m->total_mass);
    out(s, "<robot name=\"");
    out_name(s, m->name[0] ? m->name : "tentou");
    out(s, "\">\n");
    /* MuJoCo's URDF extension (other readers skip unknown elements): keep every link a body,
     * keep the boxes, and lift the massless intermediate links to a negligible mass, since
     * MuJoCo refuses moving bodies without mass (real links are many orders above the bound) */
    out(s, "  <!-- MuJoCo's URDF extension: only the compiler options MuJoCo needs to load this "
           "file; the\n       falling body for MuJoCo (free root, floor, link-floor contacts "
           "only) is `tentou mjcf`. -->\n");
    out(s, "  <mujoco>\n    <compiler fusestatic=\"false\" discardvisual=\"false\" "
           "boundmass=\"%g\" boundinertia=\"%g\"/>\n  </mujoco>\n",
        TN_URDF_MUJOCO_BOUNDMASS, TN_URDF_MUJOCO_BOUNDINERTIA);
    out_link(s, m, 0);
    for (l = 1; l < m->nlink; l++) {
        int adr = m->link_dof_adr[l], n = m->link_dof_num[l];
        for (j = adr; j < adr + n - 1; j++)
            out_intermediate(s, m, l, j);
        for (j = adr; j < adr + n; j++)
            out_joint(s, m, l, j);
        out_link(s, m, l);
    }
    out(s, "</robot>\n");
}

/* The name out_dof_child would print, into buf; 0 when it does not fit. */
static int dof_child_name(const tn_model *m, int l, int j, char *buf, size_t size)
{
    int n = snprintf(buf, size, "%s__%s", m->link_name[l], m->dof_name[j]);
    return n >= 0 && (size_t)n < size;
}

tn_status tn_urdf_validate(const tn_model *m, tn_error *err)
{
    int l, j, k;
    char name[2 * TN_NAME_MAX + 2];
    if (!m || m->nlink < 1 || m->nbody != 1 + m->ndof)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "the model is empty or not finished (tn_model_finish)");
    for (l = 1; l < m->nlink; l++) {
        if (m->link_dof_num[l] < 1 || m->link_dof_num[l] > 3)
            return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "link '%s' has %d DOFs",
                                m->link_name[l], m->link_dof_num[l]);
        /* an intermediate link may not take the name of a real link */
        for (j = m->link_dof_adr[l]; j < m->link_dof_adr[l] + m->link_dof_num[l] - 1; j++) {
            if (!dof_child_name(m, l, j, name, sizeof name))
                return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0, "DOF '%s' name too long",
                                    m->dof_name[j]);
            for (k = 0; k < m->nlink; k++)
                if (strcmp(name, m->link_name[k]) == 0)
                    return tn_error_set(err, TN_ERR_MODEL, NULL, 0, 0,
                                        "link name '%s' clashes with the URDF intermediate link "
                                        "between DOFs of joint '%s'",
                                        name, m->joint_name[l]);
        }
    }
    tn_error_clear(err);
    return TN_OK;
}

size_t tn_urdf_string(const tn_model *m, char *buf, size_t size)
{
    sink s;
    if (tn_urdf_validate(m, NULL) != TN_OK) {
        if (buf && size > 0)
            buf[0] = '\0';
        return 0;
    }
    memset(&s, 0, sizeof s);
    s.buf = buf;
    s.size = buf ? size : 0;
    if (buf && size > 0)
        buf[0] = '\0';
    out_model(&s, m);
    return s.len;
}

tn_status tn_urdf_fwrite(const tn_model *m, FILE *f, tn_error *err)
{
    sink s;
    tn_status st = tn_urdf_validate(m, err);
    if (st != TN_OK)
        return st;
    if (!f)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "no output stream");
    memset(&s, 0, sizeof s);
    s.f = f;
    out_model(&s, m);
    if (s.failed || ferror(f))
        return tn_error_set(err, TN_ERR_IO, NULL, 0, 0, "writing the URDF failed: %s",
                            strerror(errno));
    return TN_OK;
}

tn_status tn_urdf_write(const tn_model *m, const char *path, tn_error *err)
{
    tn_atomic_file out;
    tn_status st = tn_urdf_validate(m, err);
    if (st != TN_OK || (st = tn_atomic_open(&out, path, err)))
        return st;
    if ((st = tn_urdf_fwrite(m, out.fp, err))) {
        tn_atomic_abort(&out);
        if (err)
            snprintf(err->file, sizeof err->file, "%s", path);
        return st;
    }
    return tn_atomic_commit(&out, err);
}
