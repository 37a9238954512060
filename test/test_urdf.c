/* URDF writer: structure, exact round trip of every number, buffer sizing, atomic file output. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tentou.h"
#include "tentou/urdf.h"
#include "crosscheck_model.h"
#include "writes.h"

static char *urdf_of(const tn_model *m)
{
    size_t n = tn_urdf_string(m, NULL, 0);
    char *buf;
    assert_true(n > 0);
    buf = malloc(n + 1);
    assert_non_null(buf);
    assert_int_equal(tn_urdf_string(m, buf, n + 1), n);
    assert_int_equal(strlen(buf), n);
    return buf;
}

static int count(const char *text, const char *what)
{
    int n = 0;
    for (; (text = strstr(text, what)) != NULL; text++)
        n++;
    return n;
}

/* The element that starts with head (e.g. "<link name=\"torso\">"), up to its closing tag. */
static const char *element(const char *text, const char *head)
{
    const char *e = strstr(text, head);
    assert_non_null(e);
    return e;
}

/* Reads n doubles from attribute attr="..." found after from (and before the end tag end). */
static void attr(const char *from, const char *end_tag, const char *attr_name, double *x, int n)
{
    char key[64];
    const char *p, *end = strstr(from, end_tag);
    int i;
    snprintf(key, sizeof key, " %s=\"", attr_name);
    p = strstr(from, key);
    assert_non_null(p);
    assert_non_null(end);
    assert_true(p < end);
    p += strlen(key);
    for (i = 0; i < n; i++) {
        char *next;
        x[i] = strtod(p, &next);
        assert_true(next != p);
        p = next;
    }
    assert_int_equal(*p, '"');
}

static void test_structure(void **state)
{
    static tn_model m;
    char *u;
    int l, extra = 0;
    (void)state;
    assert_int_equal(xc_build_model(&m, NULL), TN_OK);
    u = urdf_of(&m);
    for (l = 1; l < m.nlink; l++)
        extra += m.link_dof_num[l] - 1;
    assert_int_equal(extra, 10); /* the fixture has 2-DOF and 3-DOF joints */
    assert_int_equal(count(u, "<link "), m.nlink + extra);
    assert_int_equal(count(u, "<joint "), m.ndof);
    assert_int_equal(count(u, "type=\"revolute\""), m.ndof);
    assert_int_equal(count(u, "<box "), 2 * m.nlink); /* visual + collision of every link */
    /* the root link comes first, and is nobody's child */
    assert_true(strstr(u, "<link ") == strstr(u, "<link name=\"pelvis\">"));
    assert_null(strstr(u, "<child link=\"pelvis\""));
    /* a 3-DOF joint: neck_x -> head__neck_x -> neck_y -> head__neck_y -> neck_z -> head */
    assert_non_null(strstr(u, "<joint name=\"neck_x\" type=\"revolute\">\n"
                              "    <parent link=\"torso\"/>\n    <child link=\"head__neck_x\"/>"));
    assert_non_null(strstr(u, "<joint name=\"neck_y\" type=\"revolute\">\n"
                              "    <parent link=\"head__neck_x\"/>\n"
                              "    <child link=\"head__neck_y\"/>"));
    assert_non_null(strstr(u, "<joint name=\"neck_z\" type=\"revolute\">\n"
                              "    <parent link=\"head__neck_y\"/>\n    <child link=\"head\"/>"));
    assert_non_null(strstr(u, "</robot>\n"));
    free(u);
}

static void test_round_trip_exact(void **state)
{
    static tn_model m;
    char *u, head[128];
    double x[6];
    int l, j, k;
    (void)state;
    assert_int_equal(xc_build_model(&m, NULL), TN_OK);
    u = urdf_of(&m);
    for (l = 0; l < m.nlink; l++) {
        const char *e;
        snprintf(head, sizeof head, "<link name=\"%s\">", m.link_name[l]);
        e = element(u, head);
        attr(e, "</inertial>", "xyz", x, 3);
        for (k = 0; k < 3; k++)
            assert_true(x[k] == m.link_com[l][k]);
        attr(e, "</inertial>", "value", x, 1);
        assert_true(x[0] == m.link_mass[l]);
        attr(e, "</inertial>", "ixx", x + 0, 1);
        attr(e, "</inertial>", "iyy", x + 1, 1);
        attr(e, "</inertial>", "izz", x + 2, 1);
        attr(e, "</inertial>", "ixy", x + 3, 1);
        attr(e, "</inertial>", "ixz", x + 4, 1);
        attr(e, "</inertial>", "iyz", x + 5, 1);
        for (k = 0; k < 6; k++)
            assert_true(x[k] == m.link_inertia[l][k]);
        attr(strstr(e, "<collision>"), "</collision>", "xyz", x, 3);
        for (k = 0; k < 3; k++)
            assert_true(x[k] == m.geom_pos[l][k]);
        attr(strstr(e, "<collision>"), "</collision>", "size", x, 3);
        for (k = 0; k < 3; k++)
            assert_true(x[k] == m.geom_size[l][k]);
    }
    for (j = 0; j < m.ndof; j++) {
        const char *e;
        int l = m.dof_link[j], first = j == m.link_dof_adr[l];
        snprintf(head, sizeof head, "<joint name=\"%s\"", m.dof_name[j]);
        e = element(u, head);
        attr(e, "</joint>", "xyz", x, 3); /* origin: the offset on the chain's first joint only */
        for (k = 0; k < 3; k++)
            assert_true(x[k] == (first ? m.link_offset[l][k] : 0.0));
        attr(strstr(e, "<axis"), "</joint>", "xyz", x, 3);
        for (k = 0; k < 3; k++)
            assert_true(x[k] == (k == m.dof_axis[j] ? m.dof_sign[j] : 0.0));
        attr(e, "</joint>", "lower", x, 1);
        assert_true(x[0] == m.dof_range[j][0]);
        attr(e, "</joint>", "upper", x, 1);
        assert_true(x[0] == m.dof_range[j][1]);
        attr(e, "</joint>", "effort", x, 1);
        assert_true(x[0] == (m.dof_torque_limit[j] > 0 ? m.dof_torque_limit[j]
                                                       : TN_URDF_EFFORT_UNBOUNDED));
        attr(e, "</joint>", "velocity", x, 1);
        assert_true(x[0] == TN_URDF_VELOCITY_LIMIT);
    }
    /* spot checks against literal values, independent of the writer's own arithmetic */
    assert_non_null(strstr(u, "<mass value=\"11.199999999999999\"/>"));
    assert_non_null(strstr(u, "<axis xyz=\"0 0 -1\"/>")); /* waist_z has sign -1 */
    assert_non_null(strstr(u, "effort=\"1000000\"")); /* unbounded DOFs */
    free(u);
}

/* Boxes turned in their link, spheres and capsules (written as their cylinders) read back as
 * the same geometry table. */
static void test_geometry_round_trip(void **state)
{
    static tn_model m, back;
    /* a quarter turn about z, then 0.3 rad about x; a capsule's z along (0, 0.6, 0.8) */
    const double c3 = cos(0.3), s3 = sin(0.3);
    const double turned[9] = {0, -c3, s3, 1, 0, 0, 0, s3, c3};
    const double tilted[9] = {1, 0, 0, 0, 0.8, 0.6, 0, -0.6, 0.8};
    const double zero[3] = {0, 0, 0}, I[6] = {0.1, 0.1, 0.1, 0, 0, 0}, off[3] = {0, 0, -0.3};
    const double pb[3] = {0.01, 0.02, 0.03}, sb[3] = {0.3, 0.2, 0.1}, ps[3] = {0.1, 0, 0.05};
    const double ss[3] = {0.04, 0, 0}, pc[3] = {0, 0, -0.15}, sc[3] = {0.03, 0.2, 0};
    char path[] = "/tmp/tn_urdf_geomXXXXXX";
    tn_error err;
    int fd = mkstemp(path), g, k;
    (void)state;
    assert_true(fd >= 0);
    close(fd);
    tn_model_init(&m, "shapes", 1);
    assert_int_equal(tn_model_add_link(&m, "base", -1, NULL, zero, 2, zero, I, &err), 0);
    assert_int_equal(tn_model_add_link(&m, "arm", 0, "shoulder", off, 1, pc, I, &err), 1);
    assert_int_equal(tn_model_add_dof(&m, "shoulder_y", TN_AXIS_Y, 1, "flexion", &err), 0);
    assert_int_equal(tn_model_add_geom(&m, 0, TN_GEOM_BOX, pb, turned, sb, &err), 0);
    assert_int_equal(tn_model_add_geom(&m, 0, TN_GEOM_SPHERE, ps, NULL, ss, &err), 1);
    assert_int_equal(tn_model_add_geom(&m, 1, TN_GEOM_CAPSULE, pc, tilted, sc, &err), 2);
    assert_int_equal(tn_model_finish(&m, &err), TN_OK);
    assert_int_equal(tn_urdf_write(&m, path, &err), TN_OK);
    assert_int_equal(tn_urdf_load(&back, path, NULL, NULL, &err), TN_OK);
    unlink(path);
    assert_int_equal(back.ngeom, 3);
    for (g = 0; g < 3; g++) {
        assert_int_equal(back.geom_type[g], m.geom_type[g]);
        assert_int_equal(back.geom_link[g], m.geom_link[g]);
        for (k = 0; k < 3; k++) {
            assert_true(fabs(back.geom_pos[g][k] - m.geom_pos[g][k]) < 1e-15);
            assert_true(back.geom_size[g][k] == m.geom_size[g][k]);
        }
        for (k = 0; k < 9; k++)
            assert_true(fabs(back.geom_rot[g][k] - m.geom_rot[g][k]) < 1e-15);
    }
}

static void test_buffer_sizing(void **state)
{
    static tn_model m;
    char small[64], *full;
    size_t n;
    (void)state;
    assert_int_equal(xc_build_model(&m, NULL), TN_OK);
    full = urdf_of(&m);
    n = strlen(full);
    memset(small, 'x', sizeof small);
    assert_int_equal(tn_urdf_string(&m, small, sizeof small), n);
    assert_int_equal(strlen(small), sizeof small - 1); /* truncated and terminated */
    assert_memory_equal(small, full, sizeof small - 1);
    assert_int_equal(tn_urdf_string(&m, small, 0), n); /* size 0 touches nothing */
    free(full);
}

static void test_name_clash_and_escaping(void **state)
{
    static tn_model m;
    tn_error err;
    char *u;
    static const double I[6] = {0.01, 0.01, 0.01, 0, 0, 0};
    (void)state;
    tn_model_init(&m, "a&b", 1);
    assert_int_equal(tn_model_add_link(&m, "base", -1, NULL, NULL, 1.0, NULL, I, NULL), 0);
    assert_int_equal(tn_model_add_link(&m, "arm<1>", 0, "j", NULL, 1.0, NULL, I, NULL), 1);
    assert_int_equal(tn_model_add_dof(&m, "d\"1", TN_AXIS_X, 1, NULL, NULL), 0);
    assert_int_equal(tn_model_add_dof(&m, "d2", TN_AXIS_Y, 1, NULL, NULL), 1);
    assert_int_equal(tn_model_finish(&m, NULL), TN_OK);
    assert_int_equal(tn_urdf_validate(&m, &err), TN_OK);
    u = urdf_of(&m);
    assert_non_null(strstr(u, "<robot name=\"a&amp;b\">"));
    assert_non_null(strstr(u, "<link name=\"arm&lt;1&gt;__d&quot;1\">"));
    assert_non_null(strstr(u, "<joint name=\"d&quot;1\""));
    free(u);

    /* a real link named like the intermediate link of another joint */
    tn_model_init(&m, "clash", 1);
    assert_int_equal(tn_model_add_link(&m, "base", -1, NULL, NULL, 1.0, NULL, I, NULL), 0);
    assert_int_equal(tn_model_add_link(&m, "arm", 0, "j", NULL, 1.0, NULL, I, NULL), 1);
    assert_int_equal(tn_model_add_dof(&m, "x", TN_AXIS_X, 1, NULL, NULL), 0);
    assert_int_equal(tn_model_add_dof(&m, "y", TN_AXIS_Y, 1, NULL, NULL), 1);
    assert_int_equal(tn_model_add_link(&m, "arm__x", 1, "k", NULL, 1.0, NULL, I, NULL), 2);
    assert_int_equal(tn_model_add_dof(&m, "z", TN_AXIS_Z, 1, NULL, NULL), 2);
    assert_int_equal(tn_model_finish(&m, NULL), TN_OK);
    assert_int_equal(tn_urdf_validate(&m, &err), TN_ERR_MODEL);
    assert_non_null(strstr(err.message, "arm__x"));
    assert_int_equal(tn_urdf_string(&m, NULL, 0), 0);
    assert_int_equal(tn_urdf_write(&m, "/tmp/never-written.urdf", &err), TN_ERR_MODEL);
    assert_int_equal(access("/tmp/never-written.urdf", F_OK), -1);

    /* an unfinished model */
    tn_model_init(&m, "empty", 1);
    assert_int_equal(tn_urdf_validate(&m, &err), TN_ERR_ARG);
}

static void test_file_output(void **state)
{
    static tn_model m;
    char dir[] = "/tmp/tn_urdf_XXXXXX", path[64], *u, *back;
    FILE *f;
    long n;
    tn_error err;
    DIR *d;
    struct dirent *de;
    int files = 0;
    (void)state;
    assert_int_equal(xc_build_model(&m, NULL), TN_OK);
    u = urdf_of(&m);
    assert_non_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/body.urdf", dir);
    assert_int_equal(tn_urdf_write(&m, path, &err), TN_OK);
    assert_int_equal(tn_urdf_write(&m, path, &err), TN_OK); /* replaces an existing file */
    f = fopen(path, "r");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    rewind(f);
    assert_int_equal(n, (long)strlen(u));
    back = malloc((size_t)n + 1);
    assert_int_equal(fread(back, 1, (size_t)n, f), (size_t)n);
    back[n] = '\0';
    fclose(f);
    assert_string_equal(back, u);
    free(back);
    /* no temporary file is left behind */
    d = opendir(dir);
    assert_non_null(d);
    while ((de = readdir(d)) != NULL)
        if (de->d_name[0] != '.')
            files++;
    closedir(d);
    assert_int_equal(files, 1);
    /* a stream gets the same text */
    f = tmpfile();
    assert_non_null(f);
    assert_int_equal(tn_urdf_fwrite(&m, f, &err), TN_OK);
    assert_int_equal(ftell(f), (long)strlen(u));
    fclose(f);
    unlink(path);
    rmdir(dir);
    /* a directory that does not exist: an I/O error naming the path */
    assert_int_equal(tn_urdf_write(&m, "/nonexistent-dir/x.urdf", &err), TN_ERR_IO);
    assert_string_equal(err.file, "/nonexistent-dir/x.urdf");
    free(u);
}

static tn_status write_urdf(const char *path, void *m, tn_error *err)
{
    return tn_urdf_write(m, path, err);
}

/* tn_urdf_write is atomic: a write that fails half-way leaves the old file and no temporary;
 * a good one replaces it with the URDF text (writes.h). */
static void test_write_is_atomic(void **state)
{
    static tn_model m;
    char *u, *text;
    (void)state;
    assert_int_equal(xc_build_model(&m, NULL), TN_OK);
    u = urdf_of(&m);
    text = tt_check_atomic_writer(write_urdf, &m);
    assert_string_equal(text, u);
    free(text);
    free(u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_structure),
        cmocka_unit_test(test_round_trip_exact),
        cmocka_unit_test(test_geometry_round_trip),
        cmocka_unit_test(test_buffer_sizing),
        cmocka_unit_test(test_name_clash_and_escaping),
        cmocka_unit_test(test_file_output),
        cmocka_unit_test(test_write_is_atomic),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
