/* Mesh extents (lib/io/mesh.c, collada.c): a hand-made Collada box whose every number is known
 * (a unit, Y up, nested node transforms, a stride-4 accessor, an unplaced geometry), the same
 * placed by a caller's scale and pose, generated files whose numbers straddle the reader's
 * 64 KiB buffer at every cut with a <matrix> and a second instance, bad files refused at their
 * line and column, and a URDF whose link is approximated by the box of its Collada mesh. Only
 * the vertices that a primitive's <p> names count. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tentou.h"
#include "io/mesh.h"

#define DIR "test/data/mesh/"

static const double one[3] = {1, 1, 1}, I3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, zero[3] = {0};

static void near(double got, double want, double tol)
{
    if (fabs(got - want) > tol) {
        print_error("got %.17g, want %.17g\n", got, want);
        fail();
    }
}

static void empty(double lo[3], double hi[3])
{
    int i;
    for (i = 0; i < 3; i++) {
        lo[i] = HUGE_VAL;
        hi[i] = -HUGE_VAL;
    }
}

static void expect_box(const double lo[3], const double hi[3], const double want_lo[3],
                       const double want_hi[3], double tol)
{
    int i;
    for (i = 0; i < 3; i++) {
        near(lo[i], want_lo[i], tol);
        near(hi[i], want_hi[i], tol);
    }
}

/* box.dae: [0, 1] x [0, 2] x [0, 3] cm, scaled by 2, turned 90 degrees about z, moved 100 cm
 * along x, Y up turned to Z up: [0.96, 1] x [-0.06, 0] x [0, 0.02] m */
static void test_box(void **state)
{
    static const double want_lo[3] = {0.96, -0.06, 0}, want_hi[3] = {1.0, 0, 0.02};
    double lo[3], hi[3];
    tn_error err;
    (void)state;
    empty(lo, hi);
    assert_int_equal(tni_mesh_bounds(DIR "box.dae", one, I3, zero, lo, hi, &err), TN_OK);
    expect_box(lo, hi, want_lo, want_hi, 1e-15);
}

/* the caller's map after the file's: R (scale .* v) + t, here scale (2, 1, 1), R = Rz(90 deg),
 * t = (1, 2, 3); the box grows, never shrinks, from what it holds */
static void test_box_placed(void **state)
{
    static const double scale[3] = {2, 1, 1}, R[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
    static const double t[3] = {1, 2, 3};
    static const double want_lo[3] = {1.0, 3.92, 3.0}, want_hi[3] = {1.06, 4.0, 3.02};
    double lo[3], hi[3];
    tn_error err;
    (void)state;
    empty(lo, hi);
    assert_int_equal(tni_mesh_bounds(DIR "box.dae", scale, R, t, lo, hi, &err), TN_OK);
    expect_box(lo, hi, want_lo, want_hi, 1e-15);
    lo[2] = -1.0; /* already holds more */
    assert_int_equal(tni_mesh_bounds(DIR "box.dae", scale, R, t, lo, hi, &err), TN_OK);
    near(lo[2], -1.0, 0);
}

/* A file with one vertex (123.456, 0.5, 0.5) whose first number begins `cut` bytes before the
 * reader's 64 KiB buffer ends, among (0, 0, 0) and (0.5, 0.5, 0.5)s; the accessor skips a
 * leading 999 (offset 1). Placed twice: as it is, and by a <matrix> to (y, x, z - 5). */
static void write_straddling(const char *path, int cut)
{
    const long boundary = 65536;
    FILE *fp = fopen(path, "w");
    long filler, k, n;
    assert_non_null(fp);
    fprintf(fp, "<?xml version=\"1.0\"?>\n<COLLADA version=\"1.5.0\">\n"
                "<asset><up_axis>Z_UP</up_axis></asset>\n<library_geometries>\n"
                "<geometry id=\"g\"><mesh><source id=\"p\">\n");
    /* the vertices' count is fixed in width, so that the layout is known before it is written */
    n = (boundary - 400) / 12;
    fprintf(fp, "<float_array id=\"a\" count=\"%08ld\">999 0 0 0", 1 + 3 * (n + 1));
    for (k = 0; k < n - 1; k++)
        fprintf(fp, " 0.5 0.5 0.5");
    filler = boundary - cut - ftell(fp);
    assert_true(filler > 0);
    for (k = 0; k < filler; k++)
        fputc(k % 7 == 3 ? '\n' : ' ', fp);
    fprintf(fp, "123.456 0.5 0.5</float_array>\n"
                "<technique_common><accessor source=\"#a\" count=\"%ld\" stride=\"3\" "
                "offset=\"1\"/></technique_common>\n"
                "</source><vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/>"
                "</vertices>\n<triangles><input semantic=\"VERTEX\" source=\"#v\"/><p>", n + 1);
    for (k = 0; k <= n; k++) /* every vertex */
        fprintf(fp, "%ld ", k);
    fprintf(fp, "</p></triangles></mesh></geometry>\n</library_geometries>\n"
                "<library_visual_scenes><visual_scene id=\"s\">\n"
                "<node><instance_geometry url=\"#g\"/></node>\n"
                "<node><matrix>0 1 0 0\n1 0 0 0\n0 0 1 -5\n0 0 0 1</matrix>"
                "<instance_geometry url=\"#g\"/></node>\n"
                "</visual_scene></library_visual_scenes>\n</COLLADA>\n");
    fclose(fp);
}

static void test_buffer_boundary(void **state)
{
    static const double want_lo[3] = {0, 0, -5}, want_hi[3] = {123.456, 123.456, 0.5};
    char path[] = "/tmp/tn_mesh_XXXXXX"; /* no .dae ending: read as Collada by name */
    int cut, fd;
    (void)state;
    fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    for (cut = 1; cut <= 8; cut++) {
        double lo[3], hi[3];
        tn_error err;
        write_straddling(path, cut);
        empty(lo, hi);
        if (tni_collada_bounds(path, one, I3, zero, lo, hi, &err) != TN_OK) {
            print_error("cut %d: %s:%d:%d: %s\n", cut, err.file, err.line, err.column,
                        err.message);
            fail();
        }
        expect_box(lo, hi, want_lo, want_hi, 0); /* exact: the maps are 0, 1 and -5 */
    }
    unlink(path);
}

/* One vertex (1, 2, 3) under each <up_axis>, and none (COLLADA's default, Y up), turned to
 * Z up: X_UP's (x, y, z) is (-y, -z, x), Y_UP's (x, -z, y) */
static void test_up_axes(void **state)
{
    static const char *const axes[] = {"<up_axis>X_UP</up_axis>", "<up_axis>Y_UP</up_axis>",
                                       "", "<up_axis> Z_UP </up_axis>"};
    static const double want[4][3] = {{-2, -3, 1}, {1, -3, 2}, {1, -3, 2}, {1, 2, 3}};
    char path[] = "/tmp/tn_mesh_XXXXXX";
    int a, fd;
    (void)state;
    fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    for (a = 0; a < 4; a++) {
        FILE *fp = fopen(path, "w");
        double lo[3], hi[3];
        tn_error err;
        assert_non_null(fp);
        fprintf(fp, "<COLLADA><asset>%s</asset><library_geometries><geometry id=\"g\"><mesh>"
                    "<source id=\"p\"><float_array id=\"a\" count=\"3\">1 2 3</float_array>"
                    "</source><vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/>"
                    "</vertices><lines><input semantic=\"VERTEX\" source=\"#v\"/><p>0 0</p>"
                    "</lines></mesh></geometry></library_geometries><library_visual_scenes>"
                    "<visual_scene id=\"s\"><node><instance_geometry url=\"#g\"/></node>"
                    "</visual_scene></library_visual_scenes></COLLADA>\n", axes[a]);
        fclose(fp);
        empty(lo, hi);
        assert_int_equal(tni_collada_bounds(path, one, I3, zero, lo, hi, &err), TN_OK);
        expect_box(lo, hi, want[a], want[a], 0);
    }
    unlink(path);
}

/* Each bad file: the status, the line and column, and words of the message. */
static void expect(const char *file, tn_status code, int line, int column, const char *words)
{
    double lo[3], hi[3];
    tn_error err;
    empty(lo, hi);
    assert_int_equal(tni_mesh_bounds(file, one, I3, zero, lo, hi, &err), code);
    assert_string_equal(err.file, file);
    if (err.line != line || err.column != column || !strstr(err.message, words)) {
        print_error("%s: got %d:%d '%s', want %d:%d and '%s'\n", file, err.line, err.column,
                    err.message, line, column, words);
        fail();
    }
}

static void test_bad_files(void **state)
{
    (void)state;
    expect(DIR "bad-xml.dae", TN_ERR_PARSE, 13, 9, "not well-formed XML");
    expect(DIR "bad-number.dae", TN_ERR_PARSE, 8, 52, "'x1' is not a finite number");
    expect(DIR "bad-count.dae", TN_ERR_SCHEMA, 8, 11, "count=\"7\"> holds 6 numbers");
    expect(DIR "bad-url.dae", TN_ERR_SCHEMA, 19, 9, "no such <geometry>");
    expect(DIR "bad-index.dae", TN_ERR_SCHEMA, 12, 80, "vertex index 2: the mesh has 2");
    expect(DIR "bad-index-huge.dae", TN_ERR_SCHEMA, 12, 80,
           "vertex index 1111111111111111111111111111: the mesh has 2");
    expect(DIR "bad-up-axis.dae", TN_ERR_SCHEMA, 3, 27, "expected X_UP, Y_UP or Z_UP");
    expect(DIR "bad-rotate.dae", TN_ERR_SCHEMA, 18, 20, "<rotate> holds 3 numbers, not 4");
    expect(DIR "bad-lookat.dae", TN_ERR_SCHEMA, 18, 20, "<lookat> is not read");
    expect(DIR "missing.dae", TN_ERR_IO, 0, 0, "cannot open");
    expect(DIR "../urdf/ok-two.urdf", TN_ERR_SCHEMA, 0, 0, "STL, OBJ and Collada");
}

/* finite vertices scaled and placed past the largest double: refused, not an infinite box
 * (Collada, then an OBJ whose vertex is 1e308 doubled) */
static void test_overflow(void **state)
{
    static const double huge[3] = {1e308, 1e308, 1e308}, twice[3] = {2, 2, 2};
    char dir[] = "/tmp/tn_mesh_XXXXXX", path[64];
    double lo[3], hi[3];
    tn_error err;
    FILE *fp;
    (void)state;
    empty(lo, hi);
    assert_int_equal(tni_mesh_bounds(DIR "box.dae", huge, I3, huge, lo, hi, &err),
                     TN_ERR_SCHEMA); /* 1e308 x + 1e308, x = 1 m at the box's far corner */
    assert_non_null(strstr(err.message, "beyond the finite numbers"));
    assert_non_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/v.obj", dir);
    assert_non_null(fp = fopen(path, "w"));
    fputs("v 0 0 0\nv 1e308 1 1\n", fp);
    assert_int_equal(fclose(fp), 0);
    empty(lo, hi);
    assert_int_equal(tni_mesh_bounds(path, one, I3, zero, lo, hi, &err), TN_OK);
    empty(lo, hi);
    assert_int_equal(tni_mesh_bounds(path, twice, I3, zero, lo, hi, &err), TN_ERR_SCHEMA);
    assert_non_null(strstr(err.message, "beyond the finite numbers"));
    unlink(path);
    rmdir(dir);
}

/* the URDF importer: the link's box is the mesh's, placed by the URDF, and says so */
static void test_urdf(void **state)
{
    static tn_model m;
    tn_urdf_import info;
    tn_error err;
    int l;
    (void)state;
    assert_int_equal(tn_urdf_load(&m, "test/data/urdf/ok-dae.urdf", NULL, &info, &err), TN_OK);
    l = tn_model_link_index(&m, "base");
    assert_true(l >= 0);
    assert_int_equal(m.ngeom, 1);
    assert_int_equal(m.geom_type[0], TN_GEOM_BOX);
    assert_int_equal(m.geom_link[0], l);
    near(m.geom_pos[0][0], 0.98, 1e-15);
    near(m.geom_pos[0][1], -0.03, 1e-15);
    near(m.geom_pos[0][2], 1.02, 1e-15);
    near(m.geom_size[0][0], 0.04, 1e-15);
    near(m.geom_size[0][1], 0.06, 1e-15);
    near(m.geom_size[0][2], 0.04, 1e-15);
    assert_int_equal(info.meshes, 1);
    assert_non_null(strstr(info.note, "1 mesh approximated by its bounding box"));
    /* a fault inside the mesh is shown in the mesh, at its line and column */
    assert_int_equal(tn_urdf_load(&m, "test/data/urdf/bad-dae.urdf", NULL, NULL, &err),
                     TN_ERR_PARSE);
    assert_non_null(strstr(err.file, "mesh/bad-number.dae"));
    assert_int_equal(err.line, 8);
    assert_int_equal(err.column, 52);
    assert_non_null(strstr(err.message, "the mesh of link 'base', URDF line 5"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_box),
        cmocka_unit_test(test_box_placed),
        cmocka_unit_test(test_buffer_boundary),
        cmocka_unit_test(test_up_axes),
        cmocka_unit_test(test_bad_files),
        cmocka_unit_test(test_overflow),
        cmocka_unit_test(test_urdf),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
