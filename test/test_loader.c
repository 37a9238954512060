/* The loader: broken files give the exact message at the exact line and column; good files
 * load with the values their numbers imply; failures leave models empty or unchanged. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "tentou.h"
#include "io/loader_yaml.h"

#define DATA "test/data/"

/* cmocka's float assertion works in single precision: compare doubles here */
#define assert_double_equal(a, b, tol) near_((a), (b), (tol), #a, __FILE__, __LINE__)
static void near_(double a, double b, double tol, const char *what, const char *file, int line)
{
    if (!(fabs(a - b) <= tol)) {
        print_error("%s:%d: %s = %.17g, expected %.17g (tolerance %g)\n", file, line, what, a, b,
                    tol);
        fail();
    }
}
#define DEG (3.14159265358979323846 / 180.0)

typedef struct bad_case {
    const char *body;     /* body file under test/data */
    const char *ranges;   /* range table under test/data, or NULL */
    tn_status code;
    int line, column;
    const char *message;
} bad_case;

/* the file named in the error is the last one given: the range table when there is one */
static const bad_case bad_cases[] = {
    {"bad-anchor.yaml", NULL, TN_ERR_PARSE, 5, 6,
     "anchors are not supported"},
    {"bad-axis.yaml", NULL, TN_ERR_SCHEMA, 16, 29,
     "expected one of X, Y, Z for 'axis'"},
    {"bad-axis-zero.yaml", NULL, TN_ERR_SCHEMA, 16, 29,
     "the axis [x, y, z] must not be zero"},
    {"bad-joint-type.yaml", NULL, TN_ERR_SCHEMA, 16, 29,
     "expected one of revolute, prismatic for 'type'"},
    {"bad-com.yaml", NULL, TN_ERR_SCHEMA, 13, 59,
     "expected a number from 0 to 1 for 'com'"},
    {"bad-comments-only.yaml", NULL, TN_ERR_PARSE, 1, 1,
     "the file is empty (no YAML document)"},
    {"bad-direction.yaml", NULL, TN_ERR_SCHEMA, 13, 26,
     "expected one of +x, -x, +z, -z for 'direction'"},
    {"bad-duplicate-dof.yaml", NULL, TN_ERR_SCHEMA, 16, 16,
     "DOF 'arm_y' is defined twice (first at line 15)"},
    {"bad-duplicate-key.yaml", NULL, TN_ERR_PARSE, 6, 1,
     "duplicate key 'mass' (first at line 4)"},
    {"bad-duplicate-link.yaml", NULL, TN_ERR_SCHEMA, 9, 11,
     "link 'base' is defined twice (first at line 7)"},
    {"bad-empty-dofs.yaml", NULL, TN_ERR_SCHEMA, 14, 11,
     "joint 'hinge' needs 1 to 3 DOFs"},
    {"bad-empty.yaml", NULL, TN_ERR_PARSE, 1, 1,
     "the file is empty (no YAML document)"},
    {"bad-four-dofs.yaml", NULL, TN_ERR_SCHEMA, 18, 9,
     "joint 'hinge' has more than 3 DOFs"},
    {"bad-geometry-axis.yaml", NULL, TN_ERR_SCHEMA, 14, 59,
     "expected one of x, y, z for 'axis'"},
    {"bad-geometry-key.yaml", NULL, TN_ERR_SCHEMA, 14, 52,
     "unknown key 'size'"},
    {"bad-geometry-length.yaml", NULL, TN_ERR_SCHEMA, 14, 84,
     "a capsule's length must be >= 0 (it is -0.1)"},
    {"bad-geometry-radius.yaml", NULL, TN_ERR_SCHEMA, 14, 60,
     "a sphere's radius must be > 0 (it is 0)"},
    {"bad-geometry-type.yaml", NULL, TN_ERR_SCHEMA, 14, 22,
     "expected one of box, sphere, capsule for 'type'"},
    {"bad-gyration.yaml", NULL, TN_ERR_SCHEMA, 13, 74,
     "radii of gyration break the triangle inequality"},
    {"bad-links-mapping.yaml", NULL, TN_ERR_SCHEMA, 6, 3,
     "expected a sequence for 'links'"},
    {"bad-long-name.yaml", NULL, TN_ERR_SCHEMA, 11, 12,
     "name longer than 31 bytes for 'joint'"},
    {"bad-min-gt-max.yaml", NULL, TN_ERR_SCHEMA, 15, 66,
     "min 90 is greater than max -10"},
    {"bad-missing-key.yaml", NULL, TN_ERR_SCHEMA, 2, 1,
     "missing key 'mass'"},
    {"bad-missing-motion.yaml", NULL, TN_ERR_SCHEMA, 16, 9,
     "missing key 'motion'"},
    {"bad-missing-parent.yaml", NULL, TN_ERR_SCHEMA, 9, 5,
     "missing key 'parent'"},
    {"bad-negative-damping.yaml", NULL, TN_ERR_SCHEMA, 16, 70,
     "expected a non-negative number for 'damping'"},
    {"bad-negative-stature.yaml", NULL, TN_ERR_SCHEMA, 3, 10,
     "expected a positive number for 'stature'"},
    {"bad-no-dofs.yaml", NULL, TN_ERR_SCHEMA, 9, 5,
     "missing key 'dofs'"},
    {"bad-nonfinite.yaml", NULL, TN_ERR_SCHEMA, 4, 7,
     "expected a finite number for 'mass'"},
    {"bad-not-yaml-bracket.yaml", NULL, TN_ERR_SCHEMA, 1, 1,
     "expected a mapping at the top of the file"},
    {"bad-not-yaml.yaml", NULL, TN_ERR_PARSE, 3, 1,
     "invalid YAML: found a tab character that violates indentation"},
    {"bad-parent-after-child.yaml", NULL, TN_ERR_SCHEMA, 10, 13,
     "parent 'arm' of link 'hand' is defined after it (list parents first)"},
    {"bad-quoted-number.yaml", NULL, TN_ERR_SCHEMA, 3, 10,
     "expected a number for 'stature'"},
    {"mini.yaml", "bad-ranges-extra-dof.yaml", TN_ERR_SCHEMA, 5, 3,
     "the body has no DOF 'arm_z'"},
    {"mini.yaml", "bad-ranges-min-gt-max.yaml", TN_ERR_SCHEMA, 5, 16,
     "min 40 is greater than max 30 for 'arm_x'"},
    {"mini.yaml", "bad-ranges-missing-dof.yaml", TN_ERR_SCHEMA, 3, 1,
     "DOF 'arm_x' of the body is missing from the table"},
    {"mini.yaml", "bad-ranges-missing-start.yaml", TN_ERR_SCHEMA, 4, 10,
     "missing key 'start'"},
    {"mini.yaml", "bad-ranges-not-map.yaml", TN_ERR_SCHEMA, 3, 3,
     "expected a mapping for 'dofs'"},
    {"mini.yaml", "bad-ranges-start-outside.yaml", TN_ERR_SCHEMA, 4, 36,
     "start 85 is outside the range [-5, 80] of 'arm_y'"},
    {"mini.yaml", "bad-ranges-unknown-key.yaml", TN_ERR_SCHEMA, 5, 40,
     "unknown key 'mid'"},
    {"mini.yaml", "bad-ranges-wrong-type.yaml", TN_ERR_SCHEMA, 4, 25,
     "expected a number for 'max'"},
    {"bad-root-parent.yaml", NULL, TN_ERR_SCHEMA, 8, 5,
     "the first link 'base' is the root and takes no 'parent'"},
    {"bad-self-parent.yaml", NULL, TN_ERR_SCHEMA, 10, 13,
     "link 'arm' cannot be its own parent"},
    {"bad-sexed.yaml", NULL, TN_ERR_SCHEMA, 13, 38,
     "missing key 'female'"},
    {"bad-sign.yaml", NULL, TN_ERR_SCHEMA, 16, 38,
     "expected +1 or -1 for 'sign'"},
    {"bad-start-outside.yaml", NULL, TN_ERR_SCHEMA, 15, 84,
     "start 95 is outside the range [-10, 90]"},
    {"bad-top-sequence.yaml", NULL, TN_ERR_SCHEMA, 1, 1,
     "expected a mapping at the top of the file"},
    {"bad-unclosed.yaml", NULL, TN_ERR_PARSE, 3, 4,
     "invalid YAML: did not find expected ',' or ']'"},
    {"bad-unknown-key.yaml", NULL, TN_ERR_SCHEMA, 6, 1,
     "unknown key 'colour'"},
    {"bad-unknown-parent.yaml", NULL, TN_ERR_SCHEMA, 10, 13,
     "unknown parent 'bsae'"},
    {"bad-unknown-sex.yaml", NULL, TN_ERR_SCHEMA, 5, 6,
     "expected one of male, female for 'sex'"},
    {"bad-utf8.yaml", NULL, TN_ERR_PARSE, 2, 6,
     "invalid YAML: invalid leading UTF-8 octet"},
    {"bad-vector-length.yaml", NULL, TN_ERR_SCHEMA, 13, 13,
     "expected a sequence of 3 numbers for 'offset'"},
    {"bad-wrong-type.yaml", NULL, TN_ERR_SCHEMA, 3, 10,
     "expected a number for 'stature'"},
    {"bad-zero-mass.yaml", NULL, TN_ERR_SCHEMA, 13, 49,
     "expected a positive number for 'mass'"},
};

static void test_bad_files(void **unused)
{
    size_t i, n = sizeof bad_cases / sizeof bad_cases[0];
    (void)unused;
    assert_true(n >= 25);
    for (i = 0; i < n; i++) {
        const bad_case *c = &bad_cases[i];
        char body[256], ranges[256], expect_file[256];
        tn_model *m = test_malloc(sizeof *m);
        tn_error err;
        tn_status st;
        snprintf(body, sizeof body, DATA "%s", c->body);
        snprintf(ranges, sizeof ranges, DATA "%s", c->ranges ? c->ranges : "");
        snprintf(expect_file, sizeof expect_file, "%s", c->ranges ? ranges : body);
        memset(m, 0x5a, sizeof *m);
        st = tn_model_load(m, body, c->ranges ? ranges : NULL, &err);
        if (st != c->code || err.line != c->line || err.column != c->column ||
            strcmp(err.message, c->message) != 0 || strcmp(err.file, expect_file) != 0)
            print_error("case %s: got %s %s:%d:%d: %s\n", c->ranges ? c->ranges : c->body,
                        tn_status_string(st), err.file, err.line, err.column, err.message);
        assert_int_equal(st, c->code);
        assert_int_equal(err.code, c->code);
        assert_string_equal(err.file, expect_file);
        assert_int_equal(err.line, c->line);
        assert_int_equal(err.column, c->column);
        assert_string_equal(err.message, c->message);
        /* a failed load leaves a defined empty model */
        assert_int_equal(m->nlink, 0);
        assert_int_equal(m->ndof, 0);
        assert_string_equal(m->name, "");
        test_free(m);
    }
}

static void test_missing_file(void **unused)
{
    tn_model m;
    tn_error err;
    char buf[512];
    (void)unused;
    assert_int_equal(tn_model_load(&m, DATA "no-such-file.yaml", NULL, &err), TN_ERR_IO);
    assert_string_equal(err.file, DATA "no-such-file.yaml");
    assert_int_equal(err.line, 0);
    assert_string_equal(err.message, "cannot open: No such file or directory");
    assert_int_equal(tn_model_load(&m, DATA "mini.yaml", DATA "no-such-table.yaml", &err),
                     TN_ERR_IO);
    assert_int_equal(m.nlink, 0);
    /* errors are optional */
    assert_int_equal(tn_model_load(&m, DATA "bad-axis.yaml", NULL, NULL), TN_ERR_SCHEMA);
    /* GCC-style formatting */
    assert_int_equal(tn_model_load(&m, DATA "bad-axis.yaml", NULL, &err), TN_ERR_SCHEMA);
    tn_error_format(&err, buf, sizeof buf);
    assert_string_equal(buf, DATA "bad-axis.yaml:16:29: error: expected one of X, Y, Z for 'axis'");
}

/* mini.yaml: stature 1 m, mass 10 kg; every number below follows from the file by hand */
static void test_mini_values(void **unused)
{
    tn_model m;
    tn_error err;
    int arm_y, arm_x;
    (void)unused;
    assert_int_equal(tn_model_load(&m, DATA "mini.yaml", NULL, &err), TN_OK);
    assert_int_equal(err.code, TN_OK);
    assert_string_equal(m.name, "mini");
    assert_int_equal(m.nlink, 2);
    assert_int_equal(m.ndof, 2);
    assert_int_equal(m.floating, 1);
    assert_int_equal(m.nq, 9);
    assert_int_equal(m.nv, 8);
    assert_double_equal(m.stature, 1.0, 1e-12);
    assert_double_equal(m.total_mass, 10.0, 1e-12);
    assert_double_equal(m.link_mass[0], 5.0, 1e-12);
    /* base: L = 0.1 down, CoM halfway; I = m (r L)^2 about x, y (0.3) and z (0.2) */
    assert_double_equal(m.link_com[0][2], -0.05, 1e-12);
    assert_double_equal(m.link_inertia[0][0], 5.0 * 0.03 * 0.03, 1e-12);
    assert_double_equal(m.link_inertia[0][1], 5.0 * 0.03 * 0.03, 1e-12);
    assert_double_equal(m.link_inertia[0][2], 5.0 * 0.02 * 0.02, 1e-12);
    /* box edges of the uniform box with those moments: e_x^2 = 6 (Iy + Iz - Ix) / m */
    assert_double_equal(m.geom_size[0][0], sqrt(6.0 * 0.0004), 1e-12);
    assert_double_equal(m.geom_size[0][2], sqrt(6.0 * (0.0009 + 0.0009 - 0.0004)), 1e-12);
    assert_double_equal(m.geom_pos[0][2], -0.05, 1e-12);
    /* arm: attached at the end of base, 0.1 below its origin */
    assert_int_equal(m.link_parent[1], 0);
    assert_string_equal(m.joint_name[1], "hinge");
    assert_double_equal(m.link_offset[1][2], -0.1, 1e-12);
    assert_double_equal(m.link_com[1][2], -0.1, 1e-12);
    assert_double_equal(m.link_damage_weight[1], 1.0, 0);
    arm_y = tn_model_dof_index(&m, "arm_y");
    arm_x = tn_model_dof_index(&m, "arm_x");
    assert_int_equal(arm_y, 0);
    assert_int_equal(arm_x, 1);
    assert_int_equal(m.dof_axis[arm_y], TN_AXIS_Y);
    assert_int_equal(m.dof_axis[arm_x], TN_AXIS_X);
    assert_double_equal(m.dof_sign[arm_x], -1.0, 0);
    assert_string_equal(m.dof_motion[arm_x], "abduction");
    assert_double_equal(m.dof_range[arm_y][0], -10 * DEG, 1e-12);
    assert_double_equal(m.dof_range[arm_y][1], 90 * DEG, 1e-12);
    /* no range given: the builder's default, a full turn */
    assert_double_equal(m.dof_range[arm_x][0], -180 * DEG, 1e-12);
    assert_double_equal(m.dof_start[arm_y], 0.0, 0);
    /* no defaults section: passive gains and torque limits are zero */
    assert_double_equal(m.dof_damping[arm_y], 0.0, 0);
    assert_double_equal(m.dof_torque_limit[arm_y], 0.0, 0);
}

/* Each link picks its contact geometry (stature fractions, per sex); a link without one has
 * the segment's box. */
static void test_geometry_choice(void **unused)
{
    static const double along_x[9] = {0, 0, 1, 1, 0, 0, 0, 1, 0};
    tn_model *m = test_malloc(sizeof *m);
    tn_error err;
    int k;
    (void)unused;
    assert_int_equal(tn_model_load(m, DATA "geometry.yaml", NULL, &err), TN_OK);
    assert_int_equal(m->ngeom, 4);
    assert_int_equal(m->npoint, 1 + 2 + 8 + 8);
    assert_int_equal(m->geom_type[0], TN_GEOM_SPHERE);
    assert_int_equal(m->geom_link[0], 0);
    assert_double_equal(m->geom_pos[0][2], -0.05 * 2.0, 1e-15);
    assert_double_equal(m->geom_size[0][0], 0.03 * 2.0, 1e-15); /* the female column */
    assert_int_equal(m->geom_type[1], TN_GEOM_CAPSULE);
    assert_int_equal(m->geom_link[1], 1);
    assert_double_equal(m->geom_size[1][0], 0.04, 1e-15);
    assert_double_equal(m->geom_size[1][1], 0.30, 1e-15);
    for (k = 0; k < 9; k++)
        assert_true(m->geom_rot[1][k] == along_x[k]);
    assert_int_equal(m->geom_point_adr[1], 1);
    assert_int_equal(m->geom_type[2], TN_GEOM_BOX);
    assert_double_equal(m->geom_size[2][2], 0.06, 1e-15);
    assert_int_equal(m->geom_rotated[2], 0);
    assert_int_equal(m->geom_type[3], TN_GEOM_BOX); /* the tip's box from its segment */
    assert_int_equal(m->geom_link[3], 3);
    assert_double_equal(m->geom_pos[3][2], m->link_com[3][2], 1e-15);
    test_free(m);
}

static void test_apply_ranges(void **unused)
{
    tn_model *m = test_malloc(sizeof *m), *copy = test_malloc(sizeof *copy);
    tn_error err;
    (void)unused;
    assert_int_equal(tn_model_load(m, DATA "mini.yaml", DATA "mini-ranges.yaml", &err), TN_OK);
    assert_double_equal(m->dof_range[0][0], -5 * DEG, 1e-12);
    assert_double_equal(m->dof_range[0][1], 80 * DEG, 1e-12);
    assert_double_equal(m->dof_start[0], 10 * DEG, 1e-12);
    assert_double_equal(m->dof_range[1][0], -20 * DEG, 1e-12);
    assert_double_equal(m->dof_range[1][1], 30 * DEG, 1e-12);
    /* a failing table leaves the model exactly as it was */
    memcpy(copy, m, sizeof *m);
    assert_int_equal(tn_model_apply_ranges(m, DATA "bad-ranges-start-outside.yaml", &err),
                     TN_ERR_SCHEMA);
    assert_memory_equal(m, copy, sizeof *m);
    assert_int_equal(tn_model_apply_ranges(m, DATA "bad-ranges-missing-dof.yaml", &err),
                     TN_ERR_SCHEMA);
    assert_memory_equal(m, copy, sizeof *m);
    assert_int_equal(tn_model_apply_ranges(m, DATA "bad-not-yaml.yaml", &err), TN_ERR_PARSE);
    assert_memory_equal(m, copy, sizeof *m);
    /* an empty model takes no table */
    tn_model_init(m, "", 1);
    assert_int_equal(tn_model_apply_ranges(m, DATA "mini-ranges.yaml", &err), TN_ERR_ARG);
    test_free(m);
    test_free(copy);
}

static void test_good_models(void **unused)
{
    static const char *const tables[] = {NULL, "models/ranges/elderly-65-85.yaml",
                                         "models/ranges/adult-30-50.yaml",
                                         "models/ranges/adult-30-50-b.yaml"};
    size_t i;
    (void)unused;
    for (i = 0; i < sizeof tables / sizeof tables[0]; i++) {
        tn_model m;
        tn_error err;
        char buf[512];
        tn_status st = tn_model_load(&m, "models/humanoid.yaml", tables[i], &err);
        if (st) {
            tn_error_format(&err, buf, sizeof buf);
            print_error("%s\n", buf);
        }
        assert_int_equal(st, TN_OK);
        assert_int_equal(m.nlink, 15);
        assert_int_equal(m.ndof, 21);
    }
}

/* A mapping of n keys "kI: 0", one a line; the last key is "k0" again when dup is set. */
static char *many_keys(int n, int dup, size_t *len)
{
    char *text = malloc((size_t)n * 16), *p = text;
    int i;
    assert_non_null(text);
    for (i = 0; i < n; i++)
        p += sprintf(p, "k%d: 0\n", dup && i == n - 1 ? 0 : i);
    *len = (size_t)(p - text);
    return text;
}

static double parse_seconds(const char *text, size_t len, tni_yfile *f, tn_error *err,
                            tn_status *st)
{
    clock_t t0 = clock();
    *st = tni_yaml_parse(f, "keys.yaml", text, len, err);
    return (double)(clock() - t0) / CLOCKS_PER_SEC;
}

/* The duplicate-key check is linear: a mapping at the key cap parses in milliseconds (a scan of
 * the earlier keys took seconds at this size), and a larger one is refused at the cap. CPU time
 * is bounded generously (sanitizers, a loaded machine): the quadratic check needs ~10 s. */
static void test_many_keys(void **unused)
{
    tni_yfile f;
    tn_error err;
    tn_status st;
    size_t len;
    char *text;
    double s;
    (void)unused;
    text = many_keys(TNI_YAML_MAX_KEYS, 0, &len);
    s = parse_seconds(text, len, &f, &err, &st);
    assert_int_equal(st, TN_OK);
    assert_int_equal(f.root->n, TNI_YAML_MAX_KEYS);
    assert_string_equal(tni_yaml_get(f.root, "k65535")->text, "0");
    tni_yaml_free(&f);
    free(text);
    assert_true(s < 1.5);

    text = many_keys(TNI_YAML_MAX_KEYS, 1, &len);
    s = parse_seconds(text, len, &f, &err, &st);
    assert_int_equal(st, TN_ERR_PARSE);
    assert_int_equal(err.line, TNI_YAML_MAX_KEYS);
    assert_int_equal(err.column, 1);
    assert_string_equal(err.message, "duplicate key 'k0' (first at line 1)");
    free(text);
    assert_true(s < 1.5);

    text = many_keys(80000, 0, &len);
    s = parse_seconds(text, len, &f, &err, &st);
    assert_int_equal(st, TN_ERR_PARSE);
    assert_int_equal(err.line, TNI_YAML_MAX_KEYS + 1);
    assert_string_equal(err.message, "more than 65536 keys in one mapping (it starts at line 1)");
    free(text);
    assert_true(s < 1.5);
}

/* a body file for another subject: loads as tn_model_load_sized's model to the bit, for the
 * humanoid and for a one-link body written in flow style on one line after a UTF-8 name, with
 * CR LF line ends and a quoted sex; what cannot load for the subject is refused, nothing
 * written */
static void sized_model_of(const char *body, const tn_body_size *size, tn_model *got,
                           tn_model *want)
{
    char path[] = "/tmp/tentou-sized-XXXXXX";
    int fd = mkstemp(path);
    tn_error err;
    assert_true(fd >= 0);
    close(fd);
    assert_int_equal(tn_body_write_sized(body, size, path, &err), TN_OK);
    assert_int_equal(tn_model_load(got, path, NULL, &err), TN_OK);
    assert_int_equal(tn_model_load_sized(want, body, NULL, size, &err), TN_OK);
    assert_memory_equal(got, want, sizeof *got);
    unlink(path);
}

static void test_write_sized(void **unused)
{
    static const char flow[] =
        "# one link\r\n"
        "{name: \"b\xC3\xB6\xC3\xB6" "dy\", stature: 1.7, mass: 60, sex: 'male', links: [{name: trunk,\r\n"
        "  segment: {direction: +z, length: {male: 0.3, female: 0.25}, mass: 1, com: 0.5,\r\n"
        "  gyration: [0.3, 0.3, 0.2]}}]}\r\n";
    tn_model *got = malloc(sizeof *got), *want = malloc(sizeof *want);
    tn_body_size size = {1.4499999999999999556, 52.5, 1}, none = {0, 0, -1};
    char path[] = "/tmp/tentou-flow-XXXXXX";
    FILE *f;
    tn_error err;
    int fd;
    (void)unused;
    assert_non_null(got);
    assert_non_null(want);
    sized_model_of("models/humanoid.yaml", &size, got, want);
    assert_true(got->stature == 1.45);
    assert_double_equal(got->total_mass, 52.5, 0.01); /* de Leva sums to 1 within 1e-4 */
    sized_model_of("models/humanoid.yaml", &none, got, want);
    assert_true(got->stature == 1.70);
    fd = mkstemp(path);
    assert_true(fd >= 0);
    f = fdopen(fd, "wb");
    assert_non_null(f);
    fputs(flow, f);
    fclose(f);
    size.stature = 2.1;
    size.mass = 0.1 + 0.2; /* 0.30000000000000004: all 17 digits */
    sized_model_of(path, &size, got, want);
    assert_true(got->total_mass == 0.1 + 0.2 && got->stature == 2.1);
    assert_double_equal(got->link_com[0][2], 0.5 * 0.25 * 2.1, 1e-15); /* the female column */
    unlink(path);
    /* refused: no body, a size out of range; nothing left behind */
    assert_int_equal(tn_body_write_sized("test/data/none.yaml", &size, "/tmp/tentou-none.yaml", &err),
                     TN_ERR_IO);
    assert_int_equal(tn_body_write_sized("test/data/urdf/ok-dae.urdf", NULL,
                                         "/tmp/tentou-none.yaml", &err), TN_ERR_ARG);
    size.stature = 7;
    assert_int_equal(tn_body_write_sized("models/humanoid.yaml", &size, "/tmp/tentou-none.yaml",
                                         &err), TN_ERR_ARG);
    assert_true(access("/tmp/tentou-none.yaml", F_OK) != 0);
    free(got);
    free(want);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_files),
        cmocka_unit_test(test_missing_file),
        cmocka_unit_test(test_mini_values),
        cmocka_unit_test(test_geometry_choice),
        cmocka_unit_test(test_apply_ranges),
        cmocka_unit_test(test_good_models),
        cmocka_unit_test(test_many_keys),
        cmocka_unit_test(test_write_sized),
    };
    return cmocka_run_group_tests_name("loader", tests, NULL, NULL);
}
