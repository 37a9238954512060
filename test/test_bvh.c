/* BVH export checked by an independent reader: its own parser and its own forward kinematics
 * (M_j = M_parent T(OFFSET) R_ch1 R_ch2 R_ch3, root position channels absolute) must put every
 * joint where tentou's kinematics put the link, at every frame.
 *
 * Run as `test_bvh --fixture DIR` it writes DIR/trajectory.csv, DIR/fall.bvh and
 * DIR/positions.csv (tentou's joint positions in BVH axes) for the Python cross-check. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <cmocka.h>

#include <unistd.h>

#include "models.h"
#include "tentou/bvh.h"
#include "writes.h"

#define PI 3.14159265358979323846

/* ---------------------------------------------------------------- the test's BVH reader */

#define RD_MAX_NODES 96
#define RD_MAX_CH (6 * RD_MAX_NODES)

typedef struct rd_node {
    char name[64];
    int parent;    /* -1 for the root */
    int end;       /* 1 for an End Site */
    double off[3];
    int nch;
    int ch[6];     /* 0..2 = X/Y/Z position, 3..5 = X/Y/Z rotation */
    int first;     /* index of its first channel in a frame line */
} rd_node;

typedef struct rd_bvh {
    int nnode;
    rd_node node[RD_MAX_NODES];
    int nchan;
    long nframe;
    double frame_time;
    double *data; /* nframe x nchan */
} rd_bvh;

static int split(char *line, char **tok, int max)
{
    int n = 0;
    char *p = strtok(line, " \t\r");
    while (p && n < max) {
        tok[n++] = p;
        p = strtok(NULL, " \t\r");
    }
    return n;
}

static int channel_code(const char *s)
{
    static const char *const names[6] = {"Xposition", "Yposition", "Zposition",
                                         "Xrotation", "Yrotation", "Zrotation"};
    int i;
    for (i = 0; i < 6; i++)
        if (!strcmp(s, names[i]))
            return i;
    fail_msg("unknown channel '%s'", s);
    return -1;
}

/* Next line of the buffer (modified in place), NULL at the end. */
static char *next_line(char **cur)
{
    char *s = *cur, *e;
    if (!s || !*s)
        return NULL;
    e = strchr(s, '\n');
    if (e) {
        *e = '\0';
        *cur = e + 1;
    } else {
        *cur = s + strlen(s);
    }
    return s;
}

/* Reads path strictly: '{' and '}' alone on their lines, OFFSET then CHANNELS after each
 * '{', exactly 2 tokens on "Frames:", 3 on "Frame Time:", nchan numbers on every frame line. */
static void rd_load(rd_bvh *b, const char *path)
{
    FILE *f = fopen(path, "rb");
    long size;
    char *buf, *cur, *line, *tok[RD_MAX_CH + 4];
    int stack[RD_MAX_NODES], depth = 0, n, i, lineno = 0;
    long k;
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    size = ftell(f);
    fseek(f, 0, SEEK_SET);
    buf = malloc((size_t)size + 1);
    assert_non_null(buf);
    assert_int_equal(fread(buf, 1, (size_t)size, f), (size_t)size);
    buf[size] = '\0';
    fclose(f);
    memset(b, 0, sizeof *b);
    cur = buf;

    line = next_line(&cur);
    assert_non_null(line);
    assert_string_equal(line, "HIERARCHY");
    for (;;) {
        line = next_line(&cur);
        assert_non_null(line);
        lineno++;
        n = split(line, tok, RD_MAX_CH + 4);
        assert_true(n > 0);
        if (!strcmp(tok[0], "ROOT") || !strcmp(tok[0], "JOINT") || !strcmp(tok[0], "End")) {
            rd_node *nd = &b->node[b->nnode];
            assert_true(b->nnode < RD_MAX_NODES);
            assert_int_equal(n, 2);
            nd->end = !strcmp(tok[0], "End");
            if (nd->end)
                assert_string_equal(tok[1], "Site");
            assert_int_equal(!strcmp(tok[0], "ROOT"), depth == 0);
            snprintf(nd->name, sizeof nd->name, "%s", nd->end ? "" : tok[1]);
            nd->parent = depth ? stack[depth - 1] : -1;
            line = next_line(&cur); /* '{' on its own line */
            assert_non_null(line);
            n = split(line, tok, 4);
            assert_int_equal(n, 1);
            assert_string_equal(tok[0], "{");
            line = next_line(&cur); /* then OFFSET */
            n = split(line, tok, 8);
            assert_int_equal(n, 4);
            assert_string_equal(tok[0], "OFFSET");
            for (i = 0; i < 3; i++)
                nd->off[i] = strtod(tok[1 + i], NULL);
            if (!nd->end) { /* then CHANNELS */
                line = next_line(&cur);
                n = split(line, tok, 16);
                assert_true(n >= 2);
                assert_string_equal(tok[0], "CHANNELS");
                nd->nch = atoi(tok[1]);
                assert_int_equal(n, 2 + nd->nch);
                for (i = 0; i < nd->nch; i++)
                    nd->ch[i] = channel_code(tok[2 + i]);
                nd->first = b->nchan;
                b->nchan += nd->nch;
            }
            stack[depth++] = b->nnode++;
        } else if (!strcmp(tok[0], "}")) {
            assert_int_equal(n, 1);
            assert_true(depth > 0);
            depth--;
        } else if (!strcmp(tok[0], "MOTION")) {
            assert_int_equal(n, 1);
            assert_int_equal(depth, 0);
            break;
        } else {
            fail_msg("unexpected line '%s'", tok[0]);
        }
    }
    line = next_line(&cur);
    n = split(line, tok, 8);
    assert_int_equal(n, 2);
    assert_string_equal(tok[0], "Frames:");
    b->nframe = atol(tok[1]);
    line = next_line(&cur);
    n = split(line, tok, 8);
    assert_int_equal(n, 3);
    assert_string_equal(tok[0], "Frame");
    assert_string_equal(tok[1], "Time:");
    b->frame_time = strtod(tok[2], NULL);
    assert_true(b->nframe >= 1);
    b->data = malloc((size_t)b->nframe * (size_t)b->nchan * sizeof *b->data);
    assert_non_null(b->data);
    for (k = 0; k < b->nframe; k++) {
        line = next_line(&cur);
        assert_non_null(line);
        n = split(line, tok, RD_MAX_CH + 4);
        assert_int_equal(n, b->nchan);
        for (i = 0; i < n; i++) {
            char *end;
            b->data[k * b->nchan + i] = strtod(tok[i], &end);
            assert_true(*end == '\0');
        }
    }
    assert_null(next_line(&cur)); /* nothing after the last frame */
    free(buf);
}

static void rd_free(rd_bvh *b)
{
    free(b->data);
    b->data = NULL;
}

static int rd_find(const rd_bvh *b, const char *name)
{
    int i;
    for (i = 0; i < b->nnode; i++)
        if (!b->node[i].end && !strcmp(b->node[i].name, name))
            return i;
    return -1;
}

/* 3x3 row-major helpers of the reader, independent of the library's */
static void m3_mul(const double A[9], const double B[9], double C[9])
{
    double t[9];
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            t[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
    memcpy(C, t, sizeof t);
}

static void m3_rot(int axis, double deg, double R[9])
{
    double c = cos(deg * PI / 180), s = sin(deg * PI / 180);
    static const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    memcpy(R, I, sizeof I);
    if (axis == 0) {
        R[4] = c; R[5] = -s; R[7] = s; R[8] = c;
    } else if (axis == 1) {
        R[0] = c; R[2] = s; R[6] = -s; R[8] = c;
    } else {
        R[0] = c; R[1] = -s; R[3] = s; R[4] = c;
    }
}

/* World positions of every node (End Sites included) at frame k, in file axes. */
static void rd_fk(const rd_bvh *b, long k, double (*pos)[3])
{
    static double rot[RD_MAX_NODES][9];
    int i, c, a;
    for (i = 0; i < b->nnode; i++) {
        const rd_node *nd = &b->node[i];
        const double *v = b->data + k * b->nchan + nd->first;
        double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, t[3], A[9];
        int has_pos = 0;
        memcpy(t, nd->off, sizeof t);
        for (c = 0; c < nd->nch; c++)
            if (nd->ch[c] < 3) {
                if (!has_pos)
                    t[0] = t[1] = t[2] = 0; /* position channels are absolute */
                has_pos = 1;
                t[nd->ch[c]] = v[c];
            }
        for (c = 0; c < nd->nch; c++)
            if (nd->ch[c] >= 3) {
                m3_rot(nd->ch[c] - 3, v[c], A);
                m3_mul(R, A, R);
            }
        if (nd->parent < 0) {
            memcpy(rot[i], R, sizeof R);
            memcpy(pos[i], t, sizeof t);
        } else {
            const double *P = rot[nd->parent];
            for (a = 0; a < 3; a++)
                pos[i][a] = pos[nd->parent][a] + P[3 * a] * t[0] + P[3 * a + 1] * t[1] +
                            P[3 * a + 2] * t[2];
            m3_mul(P, R, rot[i]);
        }
    }
}

/* The test's own statement of the axis change: BVH (X, Y, Z) = tentou (y, z, x). */
static void to_yup(const double w[3], double out[3])
{
    out[0] = w[1];
    out[1] = w[2];
    out[2] = w[0];
}

/* ---------------------------------------------------------------- a humanoid-like model */

static void box_link(tn_model *m, const char *name, int parent, const char *joint, double ox,
                     double oy, double oz, double mass, const double box_c[3],
                     const double box_s[3])
{
    double off[3] = {ox, oy, oz}, I[6] = {0, 0, 0, 0, 0, 0};
    double a = box_s[0], b = box_s[1], c = box_s[2];
    int l;
    I[0] = mass * (b * b + c * c) / 12;
    I[1] = mass * (a * a + c * c) / 12;
    I[2] = mass * (a * a + b * b) / 12;
    l = tn_model_add_link(m, name, parent, joint, off, mass, box_c, I, NULL);
    assert_true(l >= 0);
    assert_true(tn_model_add_geom(m, l, TN_GEOM_BOX, box_c, NULL, box_s, NULL) >= 0);
}

static void dof(tn_model *m, const char *name, tn_axis axis, double sign)
{
    assert_true(tn_model_add_dof(m, name, axis, sign, "test", NULL) >= 0);
}

/* 15 links, 21 DOFs: waist 2, neck 3, shoulder 2, elbow 1, wrist 1, hip 2, knee 1, ankle 1. */
static void humanoid(tn_model *m)
{
    static const double pel_c[3] = {0, 0, 0.05}, pel_s[3] = {0.185, 0.23, 0.14};
    static const double tor_c[3] = {0, 0, 0.22}, tor_s[3] = {0.17, 0.33, 0.45};
    static const double head_c[3] = {0.01, 0, 0.12}, head_s[3] = {0.16, 0.15, 0.24};
    static const double ua_c[3] = {0, 0, -0.14}, ua_s[3] = {0.09, 0.09, 0.28};
    static const double fa_c[3] = {0, 0, -0.13}, fa_s[3] = {0.06, 0.06, 0.26};
    static const double hand_c[3] = {0, 0, -0.09}, hand_s[3] = {0.036, 0.114, 0.18};
    static const double th_c[3] = {0, 0, -0.21}, th_s[3] = {0.15, 0.15, 0.42};
    static const double sh_c[3] = {0, 0, -0.21}, sh_s[3] = {0.1, 0.1, 0.42};
    static const double ft_c[3] = {0.06, 0, -0.035}, ft_s[3] = {0.25, 0.09, 0.07};
    int side;
    tn_model_init(m, "humanoid-test", 1);
    box_link(m, "pelvis", -1, NULL, 0, 0, 0, 8.0, pel_c, pel_s);
    box_link(m, "torso", 0, "waist", 0, 0, 0.12, 21.0, tor_c, tor_s);
    dof(m, "waist_y", TN_AXIS_Y, 1);
    dof(m, "waist_z", TN_AXIS_Z, 1);
    box_link(m, "head", 1, "neck", 0, 0, 0.45, 4.5, head_c, head_s);
    dof(m, "neck_x", TN_AXIS_X, 1);
    dof(m, "neck_y", TN_AXIS_Y, 1);
    dof(m, "neck_z", TN_AXIS_Z, 1);
    for (side = 0; side < 2; side++) {
        const char *p = side ? "l_" : "r_";
        double y = side ? 1 : -1, mir = side ? -1 : 1;
        char n1[32], n2[32], n3[32];
        int ua, fa;
        snprintf(n1, sizeof n1, "%supperarm", p);
        box_link(m, n1, 1, side ? "l_shoulder" : "r_shoulder", 0, 0.2 * y, 0.42, 1.8, ua_c, ua_s);
        ua = m->nlink - 1;
        snprintf(n2, sizeof n2, "%sshoulder_y", p);
        snprintf(n3, sizeof n3, "%sshoulder_z", p);
        dof(m, n2, TN_AXIS_Y, -1);
        dof(m, n3, TN_AXIS_Z, mir);
        snprintf(n1, sizeof n1, "%sforearm", p);
        box_link(m, n1, ua, side ? "l_elbow" : "r_elbow", 0, 0, -0.28, 1.05, fa_c, fa_s);
        fa = m->nlink - 1;
        snprintf(n2, sizeof n2, "%selbow_y", p);
        dof(m, n2, TN_AXIS_Y, -1);
        snprintf(n1, sizeof n1, "%shand", p);
        box_link(m, n1, fa, side ? "l_wrist" : "r_wrist", 0, 0, -0.26, 0.4, hand_c, hand_s);
        snprintf(n2, sizeof n2, "%swrist_x", p);
        dof(m, n2, TN_AXIS_X, mir);
    }
    for (side = 0; side < 2; side++) {
        const char *p = side ? "l_" : "r_";
        double y = side ? 1 : -1, mir = side ? -1 : 1;
        char n1[32], n2[32], n3[32];
        int th, sh;
        snprintf(n1, sizeof n1, "%sthigh", p);
        box_link(m, n1, 0, side ? "l_hip" : "r_hip", 0, 0.09 * y, 0, 9.2, th_c, th_s);
        th = m->nlink - 1;
        snprintf(n2, sizeof n2, "%ship_x", p);
        snprintf(n3, sizeof n3, "%ship_y", p);
        dof(m, n2, TN_AXIS_X, mir);
        dof(m, n3, TN_AXIS_Y, -1);
        snprintf(n1, sizeof n1, "%sshank", p);
        box_link(m, n1, th, side ? "l_knee" : "r_knee", 0, 0, -0.42, 2.8, sh_c, sh_s);
        sh = m->nlink - 1;
        snprintf(n2, sizeof n2, "%sknee_y", p);
        dof(m, n2, TN_AXIS_Y, 1);
        snprintf(n1, sizeof n1, "%sfoot", p);
        box_link(m, n1, sh, side ? "l_ankle" : "r_ankle", 0, 0, -0.43, 0.9, ft_c, ft_s);
        snprintf(n2, sizeof n2, "%sankle_y", p);
        dof(m, n2, TN_AXIS_Y, -1);
    }
    assert_int_equal(tn_model_finish(m, NULL), TN_OK);
    assert_int_equal(m->nlink, 15);
    assert_int_equal(m->ndof, 21);
}

/* ---------------------------------------------------------------- a recorded motion */

#define REC_EVERY 10 /* steps per recorded frame: 100 frames per second at 1 ms */
#define REC_FRAMES 101

typedef struct recording {
    double q[REC_FRAMES][TN_MAX_NQ];
    double link_pos[REC_FRAMES][TN_MAX_LINKS][3]; /* tentou world, z-up */
    double end_pos[REC_FRAMES][TN_MAX_LINKS][3];  /* End Sites (world), for leaf links */
} recording;

static char tmpdir[256];

static void make_tmpdir(void)
{
    const char *base = getenv("TMPDIR");
    snprintf(tmpdir, sizeof tmpdir, "%s/tentou-bvh-XXXXXX", base && *base ? base : "/tmp");
    assert_non_null(mkdtemp(tmpdir));
}

static void tmp_path(char *out, size_t size, const char *name)
{
    snprintf(out, size, "%s/%s", tmpdir, name);
}

static int file_exists(const char *path)
{
    FILE *f = fopen(path, "r");
    if (f)
        fclose(f);
    return f != NULL;
}

/* A tumbling, flailing body under gravity: the root turns through the Euler singularity and
 * the joints sweep past +-90 and +-180 degrees. Written to traj_path as a trajectory CSV. */
static void record_motion(const tn_model *m, recording *rec, const char *traj_path)
{
    tn_state *s = tn_state_new(m);
    tn_trajectory_writer w;
    tt_rng r = {2024};
    int i, k, l;
    assert_non_null(s);
    tn_state_reset(m, s);
    s->q[2] = 1.0;
    s->q[3] = cos(35 * PI / 180); /* pitched 70 degrees forward about y */
    s->q[5] = sin(35 * PI / 180);
    s->q[7 + tn_model_dof_index(m, "r_knee_y")] = 130 * PI / 180;
    s->q[7 + tn_model_dof_index(m, "l_elbow_y")] = -100 * PI / 180;
    s->q[7 + tn_model_dof_index(m, "neck_y")] = 40 * PI / 180;
    s->v[0] = 0.5; s->v[1] = -0.2; s->v[2] = 2.0;
    s->v[3] = 1.5; s->v[4] = 3.0; s->v[5] = 1.0;
    for (i = 6; i < m->nv; i++)
        s->v[i] = tt_uniform(&r, -4, 4);
    tn_kinematics(m, s);
    assert_int_equal(tn_trajectory_open(&w, m, traj_path, NULL, NULL), TN_OK);
    for (k = 0; k < REC_FRAMES; k++) {
        if (k > 0)
            for (i = 0; i < REC_EVERY; i++)
                assert_int_equal(tn_step(m, NULL, s), TN_OK);
        assert_int_equal(tn_trajectory_append(&w, m, s, NULL), TN_OK);
        memcpy(rec->q[k], s->q, sizeof s->q);
        for (l = 0; l < m->nlink; l++) {
            double local[3];
            memcpy(rec->link_pos[k][l], s->link_pos[l], sizeof s->link_pos[l]);
            if (tn_bvh_end_site(m, l, local))
                tn_point_world(m, s, l, local, rec->end_pos[k][l]);
        }
    }
    assert_int_equal(tn_trajectory_commit(&w, NULL), TN_OK);
    tn_state_free(s);
}

/* Largest distance between the reader's joints (and End Sites) and the recorded links at the
 * recorded frames, stepping `stride` BVH frames per recorded frame. */
static double compare_positions(const tn_model *m, const rd_bvh *b, const recording *rec,
                                int stride, long nrec)
{
    static double pos[RD_MAX_NODES][3];
    double worst = 0;
    long k;
    int i, l, a;
    for (k = 0; k < nrec; k++) {
        rd_fk(b, k * stride, pos);
        for (i = 0; i < b->nnode; i++) {
            double want[3];
            const rd_node *nd = &b->node[i];
            if (nd->end) {
                l = tn_model_link_index(m, b->node[nd->parent].name);
                to_yup(rec->end_pos[k][l], want);
            } else {
                l = tn_model_link_index(m, nd->name);
                assert_true(l >= 0);
                to_yup(rec->link_pos[k][l], want);
            }
            for (a = 0; a < 3; a++)
                if (fabs(pos[i][a] - want[a]) > worst)
                    worst = fabs(pos[i][a] - want[a]);
        }
    }
    return worst;
}

/* ---------------------------------------------------------------- tests */

static tn_model hum;
static recording rec;
static char traj_path[512];

static int setup(void **ctx)
{
    (void)ctx;
    make_tmpdir();
    humanoid(&hum);
    tmp_path(traj_path, sizeof traj_path, "trajectory.csv");
    record_motion(&hum, &rec, traj_path);
    return 0;
}

static int teardown(void **ctx)
{
    char cmd[600];
    (void)ctx;
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    return system(cmd) == 0 ? 0 : -1;
}

/* The hierarchy: 15 joints + 5 End Sites, root 6 channels, every JOINT 3 rotations in ZXY. */
static void hierarchy_shape(void **ctx)
{
    tn_trajectory t;
    rd_bvh b;
    char out[512];
    int i, nend = 0, njoint = 0;
    static const char *const leaves[5] = {"head", "r_hand", "l_hand", "r_foot", "l_foot"};
    (void)ctx;
    tmp_path(out, sizeof out, "shape.bvh");
    assert_int_equal(tn_trajectory_load(&t, traj_path, &hum, NULL), TN_OK);
    assert_int_equal(tn_bvh_write(out, &hum, &t, 100, NULL), TN_OK);
    rd_load(&b, out);
    for (i = 0; i < b.nnode; i++) {
        const rd_node *nd = &b.node[i];
        if (nd->end) {
            nend++;
            continue;
        }
        njoint++;
        if (nd->parent < 0) {
            static const int root_ch[6] = {0, 1, 2, 5, 3, 4};
            assert_int_equal(nd->nch, 6);
            assert_memory_equal(nd->ch, root_ch, sizeof root_ch);
            assert_true(nd->off[0] == 0 && nd->off[1] == 0 && nd->off[2] == 0);
        } else {
            int l = tn_model_link_index(&hum, nd->name), pl;
            double want[3];
            assert_true(l > 0);
            pl = tn_model_link_index(&hum, b.node[nd->parent].name);
            assert_int_equal(pl, hum.link_parent[l]);
            assert_int_equal(nd->nch, 3);
            assert_int_equal(nd->ch[0], 5);
            assert_int_equal(nd->ch[1], 3);
            assert_int_equal(nd->ch[2], 4);
            to_yup(hum.link_offset[l], want);
            assert_true(fabs(nd->off[0] - want[0]) < 1e-9 && fabs(nd->off[1] - want[1]) < 1e-9 &&
                        fabs(nd->off[2] - want[2]) < 1e-9);
        }
    }
    assert_int_equal(njoint, 15);
    assert_int_equal(nend, 5);
    for (i = 0; i < 5; i++) {
        int j = rd_find(&b, leaves[i]), e;
        assert_true(j >= 0);
        for (e = 0; e < b.nnode; e++)
            if (b.node[e].end && b.node[e].parent == j)
                break;
        assert_true(e < b.nnode);
    }
    /* End Sites at the far faces: head top, fingertip, toe (BVH axes: X = y, Y = z, Z = x) */
    {
        const rd_node *head = &b.node[rd_find(&b, "head") + 1];
        const rd_node *hand = &b.node[rd_find(&b, "r_hand") + 1];
        const rd_node *foot = &b.node[rd_find(&b, "l_foot") + 1];
        assert_true(head->end && hand->end && foot->end);
        assert_true(fabs(head->off[0]) < 1e-12 && fabs(head->off[1] - 0.24) < 1e-12 &&
                    fabs(head->off[2] - 0.01) < 1e-12);
        assert_true(fabs(hand->off[0]) < 1e-12 && fabs(hand->off[1] + 0.18) < 1e-12 &&
                    fabs(hand->off[2]) < 1e-12);
        assert_true(fabs(foot->off[0]) < 1e-12 && fabs(foot->off[1] + 0.035) < 1e-12 &&
                    fabs(foot->off[2] - 0.185) < 1e-12);
    }
    assert_int_equal(b.nframe, REC_FRAMES);
    assert_true(fabs(b.frame_time - 0.01) < 1e-9);
    rd_free(&b);
    tn_trajectory_free(&t);
}

/* At the recording rate, every joint and End Site of every frame lands on tentou's links. */
static void positions_match_at_recording_rate(void **ctx)
{
    tn_trajectory t;
    rd_bvh b;
    char out[512];
    double worst;
    (void)ctx;
    tmp_path(out, sizeof out, "rate.bvh");
    assert_int_equal(tn_trajectory_load(&t, traj_path, &hum, NULL), TN_OK);
    assert_int_equal(t.nframe, REC_FRAMES);
    assert_int_equal(tn_bvh_write(out, &hum, &t, 100, NULL), TN_OK);
    rd_load(&b, out);
    assert_int_equal(b.nframe, REC_FRAMES);
    worst = compare_positions(&hum, &b, &rec, 1, REC_FRAMES);
    print_message("humanoid, %d frames: max joint position error %.3g m\n", REC_FRAMES, worst);
    assert_true(worst < 1e-6);
    rd_free(&b);
    tn_trajectory_free(&t);
}

/* Resampled at half and at double the rate, the coinciding frames still match; the in-between
 * frames match tentou's kinematics of the interpolated pose. */
static void resampled_rates(void **ctx)
{
    tn_trajectory t;
    rd_bvh b;
    char out[512];
    static double pos[RD_MAX_NODES][3], want[TN_MAX_LINKS][3];
    double worst;
    tn_state *s = tn_state_new(&hum);
    long k;
    int i, a;
    (void)ctx;
    tmp_path(out, sizeof out, "resampled.bvh");
    assert_int_equal(tn_trajectory_load(&t, traj_path, &hum, NULL), TN_OK);

    assert_int_equal(tn_bvh_write(out, &hum, &t, 50, NULL), TN_OK);
    rd_load(&b, out);
    assert_int_equal(b.nframe, 51);
    {
        static recording half;
        for (k = 0; k < 51; k++) {
            memcpy(half.link_pos[k], rec.link_pos[2 * k], sizeof half.link_pos[k]);
            memcpy(half.end_pos[k], rec.end_pos[2 * k], sizeof half.end_pos[k]);
        }
        worst = compare_positions(&hum, &b, &half, 1, 51);
    }
    assert_true(worst < 1e-6);
    rd_free(&b);

    assert_int_equal(tn_bvh_write(out, &hum, &t, 200, NULL), TN_OK);
    rd_load(&b, out);
    assert_int_equal(b.nframe, 201);
    worst = compare_positions(&hum, &b, &rec, 2, REC_FRAMES);
    assert_true(worst < 1e-6);
    worst = 0;
    for (k = 1; k < 201; k += 2) {
        double q[TN_MAX_NQ];
        tn_bvh_sample(&hum, &t, (double)k / 200, q);
        tn_bvh_joint_positions(&hum, s, q, want);
        rd_fk(&b, k, pos);
        for (i = 0; i < b.nnode; i++) {
            int l;
            if (b.node[i].end)
                continue;
            l = tn_model_link_index(&hum, b.node[i].name);
            for (a = 0; a < 3; a++)
                if (fabs(pos[i][a] - want[l][a]) > worst)
                    worst = fabs(pos[i][a] - want[l][a]);
        }
    }
    assert_true(worst < 1e-6);
    rd_free(&b);
    tn_state_free(s);
    tn_trajectory_free(&t);
}

/* The body of models/humanoid.yaml, tumbling: every joint and End Site at every frame. */
static void humanoid_yaml_matches(void **ctx)
{
    static tn_model m;
    static recording r;
    tn_trajectory t;
    tn_error err;
    rd_bvh b;
    char traj[512], out[512];
    double worst;
    (void)ctx;
    if (tn_model_load(&m, "models/humanoid.yaml", NULL, &err) != TN_OK)
        fail_msg("models/humanoid.yaml: %s", err.message);
    tmp_path(traj, sizeof traj, "yaml-trajectory.csv");
    tmp_path(out, sizeof out, "yaml.bvh");
    record_motion(&m, &r, traj);
    assert_int_equal(tn_trajectory_load(&t, traj, &m, NULL), TN_OK);
    assert_int_equal(tn_bvh_write(out, &m, &t, 100, NULL), TN_OK);
    rd_load(&b, out);
    assert_int_equal(b.nframe, REC_FRAMES);
    assert_int_equal(b.nnode, m.nlink + 5);
    worst = compare_positions(&m, &b, &r, 1, REC_FRAMES);
    print_message("models/humanoid.yaml, %d frames: max joint position error %.3g m\n",
                  REC_FRAMES, worst);
    assert_true(worst < 1e-6);
    rd_free(&b);
    tn_trajectory_free(&t);
}

/* Interpolation: joint angles and root position linearly, the quaternion by slerp. */
static void sample_interpolates(void **ctx)
{
    tn_trajectory t;
    double q[TN_MAX_NQ];
    int i;
    (void)ctx;
    assert_int_equal(tn_trajectory_load(&t, traj_path, &hum, NULL), TN_OK);
    tn_bvh_sample(&hum, &t, 0.455, q);
    for (i = 0; i < 3; i++)
        assert_true(fabs(q[i] - 0.5 * (rec.q[45][i] + rec.q[46][i])) < 1e-9);
    for (i = 7; i < hum.nq; i++)
        assert_true(fabs(q[i] - 0.5 * (rec.q[45][i] + rec.q[46][i])) < 1e-9);
    {
        /* the slerp midpoint of unit quaternions is their normalized sum (same hemisphere) */
        double s[4], n = 0, d = 0;
        for (i = 0; i < 4; i++)
            d += rec.q[45][3 + i] * rec.q[46][3 + i];
        for (i = 0; i < 4; i++) {
            s[i] = rec.q[45][3 + i] + (d < 0 ? -1 : 1) * rec.q[46][3 + i];
            n += s[i] * s[i];
        }
        for (i = 0; i < 4; i++)
            assert_true(fabs(q[3 + i] - s[i] / sqrt(n)) < 1e-9);
    }
    /* clamped at both ends */
    tn_bvh_sample(&hum, &t, -1, q);
    assert_true(q[7] == rec.q[0][7]);
    tn_bvh_sample(&hum, &t, 99, q);
    assert_true(q[7] == rec.q[REC_FRAMES - 1][7]);
    tn_trajectory_free(&t);
}

/* Every joint of this body composes its DOFs in an order that is a part of Z-X-Y in BVH axes
 * (tentou X -> BVH Z, Y -> X, Z -> Y), so its channels must be exactly its DOF angles, even
 * past 90 and 180 degrees: no branch flips, no wrapping. */
static void channels_follow_dof_angles(void **ctx)
{
    tn_trajectory t;
    rd_bvh b;
    char out[512];
    /* tentou axis -> index in "Zrotation Xrotation Yrotation": x is BVH Z (first), y is BVH X
     * (second), z is BVH Y (third) */
    static const int bvh_channel[3] = {0, 1, 2};
    double worst = 0, sweep = 0;
    long k;
    int i, c;
    (void)ctx;
    tmp_path(out, sizeof out, "channels.bvh");
    assert_int_equal(tn_trajectory_load(&t, traj_path, &hum, NULL), TN_OK);
    assert_int_equal(tn_bvh_write(out, &hum, &t, 100, NULL), TN_OK);
    rd_load(&b, out);
    for (k = 0; k < b.nframe; k++)
        for (i = 0; i < b.nnode; i++) {
            const rd_node *nd = &b.node[i];
            double want[3] = {0, 0, 0};
            int l;
            if (nd->end || nd->parent < 0)
                continue;
            l = tn_model_link_index(&hum, nd->name);
            for (c = 0; c < hum.link_dof_num[l]; c++) {
                int j = hum.link_dof_adr[l] + c;
                want[bvh_channel[hum.dof_axis[j]]] = hum.dof_sign[j] * rec.q[k][7 + j] * 180 / PI;
                if (fabs(want[bvh_channel[hum.dof_axis[j]]]) > sweep)
                    sweep = fabs(want[bvh_channel[hum.dof_axis[j]]]);
            }
            for (c = 0; c < 3; c++) {
                double d = fabs(b.data[k * b.nchan + nd->first + c] - want[c]);
                if (d > worst)
                    worst = d;
            }
        }
    print_message("joint channels vs DOF angles: max %.3g deg (angles up to %.0f deg)\n", worst,
                  sweep);
    assert_true(sweep > 180); /* the motion really passes the awkward angles */
    assert_true(worst < 1e-5);
    rd_free(&b);
    tn_trajectory_free(&t);
}

/* The root tumbles; its Euler angles never jump by a full turn between frames. */
static void root_angles_continuous(void **ctx)
{
    tn_trajectory t;
    rd_bvh b;
    char out[512];
    double jump = 0, tilt = 0;
    long k;
    int c;
    (void)ctx;
    tmp_path(out, sizeof out, "root.bvh");
    assert_int_equal(tn_trajectory_load(&t, traj_path, &hum, NULL), TN_OK);
    assert_int_equal(tn_bvh_write(out, &hum, &t, 100, NULL), TN_OK);
    rd_load(&b, out);
    for (k = 0; k < b.nframe; k++) {
        if (fabs(b.data[k * b.nchan + 4]) > tilt)
            tilt = fabs(b.data[k * b.nchan + 4]);
        if (k > 0)
            for (c = 3; c < 6; c++) {
                double d = fabs(b.data[k * b.nchan + c] - b.data[(k - 1) * b.nchan + c]);
                if (d > jump)
                    jump = d;
            }
    }
    print_message("root: largest X rotation %.1f deg, largest step %.2f deg\n", tilt, jump);
    assert_true(jump < 90);
    rd_free(&b);
    tn_trajectory_free(&t);
}

/* The root exactly at the Euler singularity (pitched 90 degrees, BVH X = 90) and around it:
 * the angles still rebuild the rotation, and stay continuous through it. */
static void root_gimbal_lock(void **ctx)
{
    static double q[41 * TN_MAX_NQ];
    char out[512];
    rd_bvh b;
    int k, e, nq = hum.nq;
    double jump = 0;
    (void)ctx;
    tmp_path(out, sizeof out, "gimbal.bvh");
    for (k = 0; k < 41; k++) {
        /* q = qy(pitch) * qz(yaw), i.e. Rx(pitch) Ry(yaw) in BVH axes: the body's up axis
         * passes the forward axis as pitch sweeps 70..110 deg, while it turns about itself */
        double pitch = (70 + k) * PI / 180, yaw = 3.0 * k * PI / 180;
        double w1 = cos(yaw / 2), z1 = sin(yaw / 2), w2 = cos(pitch / 2), y2 = sin(pitch / 2);
        double *r = q + k * nq;
        tn_model_start_q(&hum, r);
        r[3] = w1 * w2; r[4] = y2 * z1; r[5] = w1 * y2; r[6] = w2 * z1;
    }
    assert_int_equal(tn_bvh_write_frames(out, &hum, q, 41, 0.01, NULL), TN_OK);
    rd_load(&b, out);
    for (k = 0; k < 41; k++) {
        const double *v = b.data + k * b.nchan;
        double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, A[9], W[9];
        m3_rot(2, v[3], A); m3_mul(R, A, R);
        m3_rot(0, v[4], A); m3_mul(R, A, R);
        m3_rot(1, v[5], A); m3_mul(R, A, R);
        m3_rot(0, 70.0 + k, W); m3_rot(1, 3.0 * k, A); m3_mul(W, A, W); /* in BVH axes */
        for (e = 0; e < 9; e++)
            assert_true(fabs(R[e] - W[e]) < 1e-7);
        if (k == 20)
            assert_true(fabs(fabs(v[4]) - 90) < 1e-6);
        if (k > 0)
            for (e = 3; e < 6; e++)
                if (fabs(v[e] - v[e - b.nchan]) > jump)
                    jump = fabs(v[e] - v[e - b.nchan]);
    }
    /* the pitch goes on past 90 instead of flipping yaw and roll by 180 */
    print_message("root through the singularity: largest step %.3g deg\n", jump);
    assert_true(jump < 10);
    rd_free(&b);
}

/* Random trees (any axis order, 1-3 DOFs, repeated non-adjacent axes) and random poses. */
static void random_models_match(void **ctx)
{
    static tn_model m;
    static double q[20][TN_MAX_NQ], want[20][TN_MAX_LINKS][3];
    static double pos[RD_MAX_NODES][3];
    char out[512];
    double worst = 0;
    tt_rng r = {99};
    int seed, k, i, a;
    (void)ctx;
    tmp_path(out, sizeof out, "random.bvh");
    for (seed = 0; seed < 20; seed++) {
        tn_state *s;
        rd_bvh b;
        tt_random_model(&m, 12, seed % 4 != 3, 500 + (uint64_t)seed);
        s = tn_state_new(&m);
        for (k = 0; k < 20; k++) {
            tt_random_state(&m, s, &r, 1.0);
            for (i = 0; i < m.nq; i++)
                s->q[i] *= 2.0; /* angles up to +-3 rad */
            if (m.floating) {
                double n = sqrt(s->q[3] * s->q[3] + s->q[4] * s->q[4] + s->q[5] * s->q[5] +
                                s->q[6] * s->q[6]);
                for (i = 3; i < 7; i++)
                    s->q[i] /= n;
            }
            memcpy(q[k], s->q, sizeof q[k]);
            tn_kinematics(&m, s);
            for (i = 0; i < m.nlink; i++)
                to_yup(s->link_pos[i], want[k][i]);
        }
        /* the writer reads rows nq apart */
        {
            static double packed[20 * TN_MAX_NQ];
            for (k = 0; k < 20; k++)
                memcpy(packed + k * m.nq, q[k], (size_t)m.nq * sizeof(double));
            assert_int_equal(tn_bvh_write_frames(out, &m, packed, 20, 0.02, NULL), TN_OK);
        }
        rd_load(&b, out);
        assert_int_equal(b.nframe, 20);
        for (k = 0; k < 20; k++) {
            rd_fk(&b, k, pos);
            for (i = 0; i < b.nnode; i++) {
                int l;
                if (b.node[i].end)
                    continue;
                l = tn_model_link_index(&m, b.node[i].name);
                assert_true(l >= 0);
                for (a = 0; a < 3; a++)
                    if (fabs(pos[i][a] - want[k][l][a]) > worst)
                        worst = fabs(pos[i][a] - want[k][l][a]);
            }
        }
        rd_free(&b);
        tn_state_free(s);
    }
    print_message("20 random trees x 20 poses: max joint position error %.3g m\n", worst);
    assert_true(worst < 1e-6);
}

/* Exact channel values for single poses: the root's Euler angles and a 130-degree knee. */
static void single_pose_channels(void **ctx)
{
    double q[TN_MAX_NQ];
    char out[512];
    rd_bvh b;
    int knee, hip, sh;
    const double *v;
    (void)ctx;
    tmp_path(out, sizeof out, "pose.bvh");
    tn_model_start_q(&hum, q);
    q[0] = 0.1; q[1] = 0.2; q[2] = 0.9;
    /* root: rotation 30 deg about tentou z (BVH Y, yaw), then 20 deg about tentou y (BVH X) */
    {
        double a = 15 * PI / 180, c = 10 * PI / 180;
        /* q = qz(30) * qy(20) */
        double w1 = cos(a), z1 = sin(a), w2 = cos(c), y2 = sin(c);
        q[3] = w1 * w2; q[4] = -z1 * y2; q[5] = w1 * y2; q[6] = z1 * w2;
    }
    knee = tn_model_dof_index(&hum, "r_knee_y");
    hip = tn_model_dof_index(&hum, "l_hip_x");
    sh = tn_model_dof_index(&hum, "r_shoulder_y");
    q[7 + knee] = 130 * PI / 180;
    q[7 + hip] = 25 * PI / 180;
    q[7 + hip + 1] = -95 * PI / 180;
    q[7 + sh] = 170 * PI / 180;
    q[7 + sh + 1] = 30 * PI / 180;
    assert_int_equal(tn_bvh_write_frames(out, &hum, q, 1, 1.0 / 30, NULL), TN_OK);
    rd_load(&b, out);
    v = b.data;
    /* root position in BVH axes: (y, z, x) */
    assert_true(fabs(v[0] - 0.2) < 1e-8 && fabs(v[1] - 0.9) < 1e-8 && fabs(v[2] - 0.1) < 1e-8);
    /* tentou Rz(30) Ry(20) is Ry(30) Rx(20) in BVH axes, not in Z-X-Y form: compare matrices */
    {
        double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, A[9], W[9];
        int e;
        m3_rot(2, v[3], A); m3_mul(R, A, R);
        m3_rot(0, v[4], A); m3_mul(R, A, R);
        m3_rot(1, v[5], A); m3_mul(R, A, R);
        m3_rot(1, 30, W); m3_rot(0, 20, A); m3_mul(W, A, W); /* Ry(30) Rx(20) */
        for (e = 0; e < 9; e++)
            assert_true(fabs(R[e] - W[e]) < 1e-7);
    }
    v = b.data + b.node[rd_find(&b, "r_shank")].first;
    assert_true(fabs(v[0]) < 1e-9 && fabs(v[1] - 130) < 1e-6 && fabs(v[2]) < 1e-9);
    v = b.data + b.node[rd_find(&b, "l_thigh")].first;
    /* l_hip_x sign -1 about tentou x (BVH Z), l_hip_y sign -1 about tentou y (BVH X) */
    assert_true(fabs(v[0] + 25) < 1e-6 && fabs(v[1] - 95) < 1e-6 && fabs(v[2]) < 1e-9);
    v = b.data + b.node[rd_find(&b, "r_upperarm")].first;
    /* r_shoulder_y sign -1 (BVH X), r_shoulder_z sign +1 (BVH Y) */
    assert_true(fabs(v[0]) < 1e-9 && fabs(v[1] + 170) < 1e-6 && fabs(v[2] - 30) < 1e-6);
    rd_free(&b);
}

/* Bad input: a clear error, and the destination untouched, no temp file left. */
static void errors_leave_no_file(void **ctx)
{
    tn_trajectory t;
    tn_model other;
    tn_error err;
    char out[512], bad[512];
    FILE *f;
    static const double fps[3] = {0, -30, 1e9};
    int i, files;
    (void)ctx;
    tmp_path(out, sizeof out, "keep.bvh");
    f = fopen(out, "w");
    assert_non_null(f);
    fputs("old\n", f);
    fclose(f);
    files = tt_entries(tmpdir);
    assert_int_equal(tn_trajectory_load(&t, traj_path, &hum, NULL), TN_OK);
    for (i = 0; i < 4; i++) {
        double r = i == 3 ? NAN : fps[i];
        assert_int_equal(tn_bvh_write(out, &hum, &t, r, &err), TN_ERR_ARG);
        assert_non_null(strstr(err.message, "frame rate"));
    }
    /* a model with other coordinates */
    tt_random_model(&other, 5, 1, 3);
    assert_int_equal(tn_bvh_write(out, &other, &t, 30, &err), TN_ERR_ARG);
    assert_non_null(strstr(err.message, "coordinates"));
    /* a DOF about a tilted axis: BVH channels turn about X, Y and Z only */
    {
        static const double dir[3] = {0.6, 0.8, 0}, mass_i[6] = {0.1, 0.1, 0.1, 0, 0, 0};
        double q[8] = {0, 0, 1, 1, 0, 0, 0, 0.3};
        tn_model_init(&other, "tilted", 1);
        assert_int_equal(tn_model_add_link(&other, "base", -1, NULL, NULL, 1, NULL, mass_i, &err),
                         0);
        assert_int_equal(tn_model_add_link(&other, "arm", 0, "hinge", NULL, 1, NULL, mass_i, &err),
                         1);
        assert_int_equal(tn_model_add_dof_along(&other, "tilt", TN_JOINT_REVOLUTE, dir, "x", &err),
                         0);
        assert_int_equal(tn_model_finish(&other, &err), TN_OK);
        assert_int_equal(tn_bvh_write_frames(out, &other, q, 1, 1.0 / 30, &err), TN_ERR_MODEL);
        assert_non_null(strstr(err.message, "DOF 'tilt' turns about a tilted axis (0.6, 0.8, 0)"));
        tt_random_model(&other, 5, 1, 3);
    }
    /* a trajectory of this body for another model does not load */
    {
        tn_trajectory t2;
        assert_int_equal(tn_trajectory_load(&t2, traj_path, &other, &err), TN_ERR_SCHEMA);
    }
    /* time that does not increase */
    t.time[5] = t.time[4];
    assert_int_equal(tn_bvh_write(out, &hum, &t, 30, &err), TN_ERR_ARG);
    assert_non_null(strstr(err.message, "frame 6"));
    t.time[5] = 0.05;
    t.q[3 * t.nq + 9] = NAN;
    assert_int_equal(tn_bvh_write(out, &hum, &t, 30, &err), TN_ERR_NONFINITE);
    t.q[3 * t.nq + 9] = 0;
    /* an unwritable place */
    snprintf(bad, sizeof bad, "%s/no/such/dir/x.bvh", tmpdir);
    assert_int_equal(tn_bvh_write(bad, &hum, &t, 30, &err), TN_ERR_IO);
    assert_false(file_exists(bad));
    assert_int_equal(tt_entries(tmpdir), files); /* no temporary left by any of them */
    {
        char line[16] = "";
        f = fopen(out, "r");
        assert_non_null(fgets(line, sizeof line, f));
        fclose(f);
        assert_string_equal(line, "old\n");
    }
    tn_trajectory_free(&t);
}

static tn_status write_bvh_file(const char *path, void *t, tn_error *err)
{
    return tn_bvh_write(path, &hum, t, 100, err);
}

/* ten frames of the recorded motion as a trajectory file */
static tn_status write_trajectory_file(const char *path, void *t_, tn_error *err)
{
    const tn_trajectory *t = t_;
    tn_trajectory_writer w;
    tn_state *s = tn_state_new(&hum);
    tn_status st;
    int k;
    assert_non_null(s);
    if ((st = tn_trajectory_open(&w, &hum, path, NULL, err)) == TN_OK) {
        for (k = 0; k < 10; k++) {
            s->time = t->time[k];
            memcpy(s->q, t->q + (size_t)k * (size_t)t->nq, sizeof(double) * (size_t)t->nq);
            tn_kinematics(&hum, s);
            assert_int_equal(tn_trajectory_append(&w, &hum, s, NULL), TN_OK);
        }
        st = tn_trajectory_commit(&w, err);
    }
    tn_state_free(s);
    return st;
}

/* The BVH and trajectory writers are atomic: a write that fails half-way leaves the old file
 * and no temporary, a good one replaces it (writes.h). */
static void writers_are_atomic(void **ctx)
{
    tn_trajectory t;
    char *text;
    (void)ctx;
    assert_int_equal(tn_trajectory_load(&t, traj_path, &hum, NULL), TN_OK);
    text = tt_check_atomic_writer(write_bvh_file, &t);
    assert_true(strncmp(text, "HIERARCHY\n", 10) == 0);
    free(text);
    text = tt_check_atomic_writer(write_trajectory_file, &t);
    assert_true(strncmp(text, "# tentou trajectory 1\n", 22) == 0);
    free(text);
    tn_trajectory_free(&t);
}

/* ---------------------------------------------------------------- fixture for bvh_bvhio.sh */

static int write_fixture(const char *dir)
{
    static tn_model m;
    static recording r;
    tn_trajectory t;
    tn_error err;
    tn_state *s;
    char path[700];
    FILE *f;
    int k, l;
    humanoid(&m);
    snprintf(path, sizeof path, "%s/trajectory.csv", dir);
    record_motion(&m, &r, path);
    if (tn_trajectory_load(&t, path, &m, &err) != TN_OK)
        return 1;
    snprintf(path, sizeof path, "%s/fall.bvh", dir);
    if (tn_bvh_write(path, &m, &t, 100, &err) != TN_OK) {
        fprintf(stderr, "%s\n", err.message);
        return 1;
    }
    snprintf(path, sizeof path, "%s/positions.csv", dir);
    f = fopen(path, "w");
    if (!f)
        return 1;
    s = tn_state_new(&m);
    fprintf(f, "frame,joint,x,y,z\n");
    for (k = 0; k < t.nframe; k++) {
        double pos[TN_MAX_LINKS][3];
        tn_bvh_joint_positions(&m, s, t.q + (size_t)k * (size_t)t.nq, pos);
        for (l = 0; l < m.nlink; l++)
            fprintf(f, "%d,%s,%.9f,%.9f,%.9f\n", k, m.link_name[l], pos[l][0], pos[l][1],
                    pos[l][2]);
    }
    fclose(f);
    tn_state_free(s);
    tn_trajectory_free(&t);
    return 0;
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(hierarchy_shape),
        cmocka_unit_test(positions_match_at_recording_rate),
        cmocka_unit_test(resampled_rates),
        cmocka_unit_test(humanoid_yaml_matches),
        cmocka_unit_test(sample_interpolates),
        cmocka_unit_test(channels_follow_dof_angles),
        cmocka_unit_test(root_angles_continuous),
        cmocka_unit_test(root_gimbal_lock),
        cmocka_unit_test(random_models_match),
        cmocka_unit_test(single_pose_channels),
        cmocka_unit_test(errors_leave_no_file),
        cmocka_unit_test(writers_are_atomic),
    };
    if (argc == 3 && !strcmp(argv[1], "--fixture"))
        return write_fixture(argv[2]);
    return cmocka_run_group_tests_name("bvh", tests, setup, teardown);
}
