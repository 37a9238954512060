/* The bridge's topics (bridge_node.h): the robot description, the state out (/joint_states,
 * /tf, /clock), /rosout, and /joint_command in. */
#include "bridge_node.h"

#include "tentou/urdf.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the robot description ---- */

/* The URDF of the model (tentou/urdf.h): one revolute joint per DOF, multi-DOF joints through
 * intermediate links "LINK__DOF"; /tf publishes exactly that tree. */
static char *make_urdf(const tn_model *m)
{
    size_t n = tn_urdf_string(m, NULL, 0);
    char *u = n ? malloc(n + 1) : NULL;
    if (u)
        tn_urdf_string(m, u, n + 1);
    return u;
}

int tnt_node_publish_description(tnt_node *x)
{
    tn_jw w;
    char *u = make_urdf(&x->model);
    if (!u)
        return -1;
    free(x->urdf);
    x->urdf = u;
    tn_msg_reset(&x->msg);
    tn_msg_struct_begin(&x->msg, NULL);
    tn_msg_string(&x->msg, "data", u);
    tn_msg_struct_end(&x->msg);
    tn_bridge_publish(x->b, "/robot_description", &x->msg, x->s->time);
    tn_jw_init(&w);
    tn_jw_string(&w, u);
    tn_bridge_set_param(x->b, "/robot_description", (const char *)w.out.data);
    tn_jw_free(&w);
    return 0;
}

/* ---- state out ---- */

static void rot_to_quat(const double R[9], double q[4]) /* x y z w */
{
    double t = R[0] + R[4] + R[8], s;
    if (t > 0) {
        s = sqrt(t + 1.0) * 2;
        q[3] = 0.25 * s;
        q[0] = (R[7] - R[5]) / s;
        q[1] = (R[2] - R[6]) / s;
        q[2] = (R[3] - R[1]) / s;
    } else if (R[0] > R[4] && R[0] > R[8]) {
        s = sqrt(1.0 + R[0] - R[4] - R[8]) * 2;
        q[3] = (R[7] - R[5]) / s;
        q[0] = 0.25 * s;
        q[1] = (R[1] + R[3]) / s;
        q[2] = (R[2] + R[6]) / s;
    } else if (R[4] > R[8]) {
        s = sqrt(1.0 + R[4] - R[0] - R[8]) * 2;
        q[3] = (R[2] - R[6]) / s;
        q[0] = (R[1] + R[3]) / s;
        q[1] = 0.25 * s;
        q[2] = (R[5] + R[7]) / s;
    } else {
        s = sqrt(1.0 + R[8] - R[0] - R[4]) * 2;
        q[3] = (R[3] - R[1]) / s;
        q[0] = (R[2] + R[6]) / s;
        q[1] = (R[5] + R[7]) / s;
        q[2] = 0.25 * s;
    }
}

/* one geometry_msgs/TransformStamped: translation p, rotation quaternion q (x y z w) */
static void transform_q(tn_msg *m, unsigned seq, double t, const char *parent, const char *child,
                        const double p[3], const double q[4])
{
    tn_msg_struct_begin(m, NULL);
    tn_msg_header(m, "header", seq, t, parent);
    tn_msg_string(m, "child_frame_id", child);
    tn_msg_struct_begin(m, "transform");
    tn_msg_struct_begin(m, "translation");
    tn_msg_f64(m, "x", p[0]);
    tn_msg_f64(m, "y", p[1]);
    tn_msg_f64(m, "z", p[2]);
    tn_msg_struct_end(m);
    tn_msg_struct_begin(m, "rotation");
    tn_msg_f64(m, "x", q[0]);
    tn_msg_f64(m, "y", q[1]);
    tn_msg_f64(m, "z", q[2]);
    tn_msg_f64(m, "w", q[3]);
    tn_msg_struct_end(m);
    tn_msg_struct_end(m);
    tn_msg_struct_end(m);
}

static void transform(tn_msg *m, unsigned seq, double t, const char *parent, const char *child,
                      const double p[3], const double R[9])
{
    double q[4];
    rot_to_quat(R, q);
    transform_q(m, seq, t, parent, child, p, q);
}

/* one revolute joint: a rotation by angle about a unit axis, after a translation */
static void axis_transform(tn_msg *m, unsigned seq, double t, const char *parent,
                           const char *child, const double p[3], const double axis[3],
                           double angle)
{
    double q[4], s = sin(0.5 * angle);
    q[0] = axis[0] * s;
    q[1] = axis[1] * s;
    q[2] = axis[2] * s;
    q[3] = cos(0.5 * angle);
    transform_q(m, seq, t, parent, child, p, q);
}

/* sensor_msgs/JointState: every DOF's angle (rad), rate (rad/s) and torque (N m) */
static void publish_joint_states(tnt_node *x, double t)
{
    const tn_model *m = &x->model;
    const tn_state *s = x->s;
    tn_msg *g = &x->msg;
    int i, j0 = tnt_node_joint0(m), q0 = m->nq - m->ndof;
    tn_msg_reset(g);
    tn_msg_struct_begin(g, NULL);
    tn_msg_header(g, "header", x->seq, t, "");
    tn_msg_array_begin(g, "name");
    for (i = 0; i < m->ndof; i++)
        tn_msg_string(g, NULL, m->dof_name[i]);
    tn_msg_array_end(g);
    tn_msg_array_begin(g, "position");
    for (i = 0; i < m->ndof; i++)
        tn_msg_f64(g, NULL, s->q[q0 + i]);
    tn_msg_array_end(g);
    tn_msg_array_begin(g, "velocity");
    for (i = 0; i < m->ndof; i++)
        tn_msg_f64(g, NULL, s->v[j0 + i]);
    tn_msg_array_end(g);
    tn_msg_array_begin(g, "effort");
    for (i = 0; i < m->ndof; i++)
        tn_msg_f64(g, NULL, s->qfrc_control[j0 + i] + x->effort[i]);
    tn_msg_array_end(g);
    tn_msg_struct_end(g);
    tn_bridge_publish(x->b, "/joint_states", g, t);
}

/* tf2_msgs/TFMessage: the root in the world, then the URDF's chain of every link */
static void publish_tf(tnt_node *x, double t)
{
    static const double zero[3] = {0, 0, 0}, I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const tn_model *m = &x->model;
    tn_state *s = x->s;
    tn_msg *g = &x->msg;
    int i, k, q0 = m->nq - m->ndof;
    tn_kinematics(m, s);
    tn_msg_reset(g);
    tn_msg_struct_begin(g, NULL);
    tn_msg_array_begin(g, "transforms");
    transform(g, x->seq, t, "world", m->link_name[0], s->link_pos[0], s->link_rot[0]);
    for (i = 1; i < m->nlink; i++) {
        /* the first DOF carries the joint offset, each DOF rotates by dof_sign * q about its
         * axis, and the last one ends at the link itself */
        char parent[2 * TN_NAME_MAX + 2], child[2 * TN_NAME_MAX + 2];
        int nd = m->link_dof_num[i], d0 = m->link_dof_adr[i];
        snprintf(parent, sizeof parent, "%s", m->link_name[m->link_parent[i]]);
        if (nd == 0)
            transform(g, x->seq, t, parent, m->link_name[i], m->link_offset[i], I);
        for (k = 0; k < nd; k++) {
            int d = d0 + k;
            if (k < nd - 1)
                snprintf(child, sizeof child, "%s__%s", m->link_name[i], m->dof_name[d]);
            else
                snprintf(child, sizeof child, "%s", m->link_name[i]);
            axis_transform(g, x->seq, t, parent, child, k ? zero : m->link_offset[i],
                           m->dof_dir[d], m->dof_sign[d] * s->q[q0 + d]);
            memcpy(parent, child, sizeof parent);
        }
    }
    tn_msg_array_end(g);
    tn_msg_struct_end(g);
    tn_bridge_publish(x->b, "/tf", g, t);
}

void tnt_node_publish_state(tnt_node *x)
{
    tn_msg *g = &x->msg;
    double t = x->s->time;
    x->seq++;
    tn_bridge_set_time(x->b, t);
    if (tn_bridge_subscribers(x->b, "/joint_states"))
        publish_joint_states(x, t);
    if (tn_bridge_subscribers(x->b, "/tf"))
        publish_tf(x, t);
    tn_msg_reset(g);
    tn_msg_struct_begin(g, NULL);
    tn_msg_time(g, "clock", t);
    tn_msg_struct_end(g);
    tn_bridge_publish(x->b, "/clock", g, t);
}

void tnt_node_rosout(tnt_node *x, int level, const char *text)
{
    tn_msg *g = &x->msg;
    tn_msg_reset(g);
    tn_msg_struct_begin(g, NULL);
    tn_msg_header(g, "header", ++x->seq, x->s->time, "");
    tn_msg_i8(g, "level", level);
    tn_msg_string(g, "name", "/tentou_sim");
    tn_msg_string(g, "msg", text);
    tn_msg_string(g, "file", "");
    tn_msg_string(g, "function", "");
    tn_msg_u32(g, "line", 0);
    tn_msg_array_begin(g, "topics");
    tn_msg_array_end(g);
    tn_msg_struct_end(g);
    tn_bridge_publish(x->b, "/rosout", g, x->s->time);
}

/* ---- commands in ---- */

/* reads an optional float array of length n into out (NULL field: *present = 0) */
static int read_array(const tn_json *msg, const char *key, int n, double *out, int *present,
                      char *error, size_t size)
{
    const tn_json *a = tn_json_get(msg, key), *e;
    int i = 0;
    *present = 0;
    if (!a || a->type == TN_JSON_NULL || (a->type == TN_JSON_ARRAY && a->len == 0 && n > 0 &&
                                          strcmp(key, "position")))
        return 0; /* an absent (or empty) field keeps the previous values */
    if (a->type != TN_JSON_ARRAY || (int)a->len != n) {
        snprintf(error, size, "joint_command: '%s' must be an array of %d numbers", key, n);
        return -1;
    }
    for (e = a->child; e; e = e->next, i++)
        if (!tn_json_number(e, &out[i]) || !isfinite(out[i])) {
            snprintf(error, size, "joint_command: %s[%d] is not a finite number", key, i);
            return -1;
        }
    *present = 1;
    return 0;
}

/* the DOFs a command names, into idx (none named: every DOF in order); their count, or -1 */
static int command_dofs(const tn_model *m, const tn_json *names, int *idx, char *error,
                        size_t size)
{
    const tn_json *e;
    int n;
    if (!names || names->type == TN_JSON_NULL ||
        (names->type == TN_JSON_ARRAY && names->len == 0)) {
        for (n = 0; n < m->ndof; n++)
            idx[n] = n;
        return n;
    }
    if (names->type != TN_JSON_ARRAY || (int)names->len > m->ndof) {
        snprintf(error, size, "joint_command: 'name' must be an array of at most %d names",
                 m->ndof);
        return -1;
    }
    for (n = 0, e = names->child; e; e = e->next, n++) {
        const char *s = tn_json_string(e);
        if (!s || (idx[n] = tn_model_dof_index(m, s)) < 0) {
            snprintf(error, size, "joint_command: unknown joint '%.64s'", s ? s : "?");
            return -1;
        }
    }
    return n;
}

/* The first command replaces the scenario's stance control by one that holds every
 * uncommanded joint with the standing gains (or the reflex's, once it has begun). */
static void take_control(tnt_node *x)
{
    const tn_model *m = &x->model;
    tn_control c = x->control;
    int i;
    for (i = 0; i < m->ndof; i++) {
        int before = x->s->time < c.onset;
        x->control.kp[i] = before ? c.stand_kp[i] : c.kp[i];
        x->control.kv[i] = before ? c.stand_kv[i] : c.kv[i];
        x->control.target[i] = before ? c.stand_target[i] : c.target[i];
        x->control.target_vel[i] = before ? 0 : c.target_vel[i];
    }
    x->control.onset = -1e9;
    x->commanded = 1;
}

int tnt_node_on_publish(void *user, const char *topic, const tn_json *msg, char *error,
                        size_t size)
{
    static const char *const keys[5] = {"position", "velocity", "effort", "kp", "kd"};
    tnt_node *x = user;
    const tn_model *m = &x->model;
    int idx[TN_MAX_DOFS], n, i, has[5];
    double val[5][TN_MAX_DOFS];
    if (strcmp(topic, "/joint_command")) {
        snprintf(error, size, "%s is not an input topic", topic);
        return 1;
    }
    if ((n = command_dofs(m, tn_json_get(msg, "name"), idx, error, size)) < 0)
        return 1;
    for (i = 0; i < 5; i++)
        if (read_array(msg, keys[i], n, val[i], &has[i], error, size))
            return 1;
    for (i = 3; i < 5; i++) {
        int k;
        for (k = 0; k < n && has[i]; k++)
            if (val[i][k] < 0) {
                snprintf(error, size, "joint_command: %s must be >= 0", keys[i]);
                return 1;
            }
    }
    /* valid as a whole: apply */
    if (!x->commanded)
        take_control(x);
    for (i = 0; i < n; i++) {
        int d = idx[i];
        if (has[0]) x->control.target[d] = val[0][i];
        if (has[1]) x->control.target_vel[d] = val[1][i];
        if (has[2]) {
            double lim = m->dof_torque_limit[d];
            x->effort[d] = lim > 0 ? fmax(-lim, fmin(lim, val[2][i])) : val[2][i];
        }
        if (has[3]) x->control.kp[d] = val[3][i];
        if (has[4]) x->control.kv[d] = val[4][i];
    }
    return 0;
}
