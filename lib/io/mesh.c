/* Mesh extents: STL (binary and ASCII) and OBJ vertices, streamed; Collada in collada.c
 * (mesh.h). */
#include "mesh.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

typedef struct extent {
    const double *scale, *R, *t;
    double *lo, *hi;
    long n;
} extent;

static void grow(extent *x, const double v[3])
{
    double s[3], p[3];
    int i;
    for (i = 0; i < 3; i++)
        s[i] = x->scale[i] * v[i];
    for (i = 0; i < 3; i++) {
        p[i] = x->R[3 * i] * s[0] + x->R[3 * i + 1] * s[1] + x->R[3 * i + 2] * s[2] + x->t[i];
        if (p[i] < x->lo[i])
            x->lo[i] = p[i];
        if (p[i] > x->hi[i])
            x->hi[i] = p[i];
    }
    x->n++;
}

static float le_float(const unsigned char *b)
{
    uint32_t u = (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* binary STL: 80-byte header, a little-endian count, 50 bytes per triangle */
static int read_binary_stl(FILE *fp, long size, extent *x)
{
    unsigned char head[84], tri[50];
    uint32_t n, k;
    int i, j;
    if (size < 84 || fread(head, 1, 84, fp) != 84)
        return 0;
    n = (uint32_t)head[80] | (uint32_t)head[81] << 8 | (uint32_t)head[82] << 16 |
        (uint32_t)head[83] << 24;
    if ((long)n * 50 + 84 != size)
        return 0;
    for (k = 0; k < n; k++) {
        if (fread(tri, 1, 50, fp) != 50)
            return -1;
        for (i = 0; i < 3; i++) {
            double v[3];
            for (j = 0; j < 3; j++)
                v[j] = le_float(tri + 12 + 12 * i + 4 * j);
            if (!isfinite(v[0]) || !isfinite(v[1]) || !isfinite(v[2]))
                return -1;
            grow(x, v);
        }
    }
    return 1;
}

/* ASCII STL ("vertex x y z") and OBJ ("v x y z") lines; *line_no gets a bad line */
static int read_text(FILE *fp, const char *keyword, extent *x, long *line_no)
{
    char line[1024];
    size_t k = strlen(keyword);
    long no = 0;
    while (fgets(line, sizeof line, fp)) {
        char *p = line, *end;
        double v[3];
        int i;
        no++;
        while (isspace((unsigned char)*p))
            p++;
        if (strncmp(p, keyword, k) != 0 || !isspace((unsigned char)p[k]))
            continue;
        p += k;
        for (i = 0; i < 3; i++) {
            v[i] = strtod(p, &end);
            if (end == p || !isfinite(v[i])) {
                *line_no = no;
                return -1;
            }
            p = end;
        }
        grow(x, v);
    }
    return ferror(fp) ? -1 : 1;
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    return n >= k && strcasecmp(s + n - k, suffix) == 0;
}

/* a box whose vertices, finite in the file, were scaled and placed past the largest double */
static tn_status finite_box(const char *path, const double lo[3], const double hi[3],
                            tn_error *err)
{
    int i;
    for (i = 0; i < 3; i++)
        if (!isfinite(lo[i]) || !isfinite(hi[i]))
            return tn_error_set(err, TN_ERR_SCHEMA, path, 0, 0,
                                "a mesh vertex, scaled and placed, is beyond the finite numbers "
                                "(its coordinates must stay within +-1.8e308)");
    return TN_OK;
}

tn_status tni_mesh_bounds(const char *path, const double scale[3], const double R[9],
                          const double t[3], double lo[3], double hi[3], tn_error *err)
{
    tn_status st;
    extent x;
    FILE *fp;
    long size, bad_line = 0;
    int ok;
    x.scale = scale;
    x.R = R;
    x.t = t;
    x.lo = lo;
    x.hi = hi;
    x.n = 0;
    if (ends_with(path, ".dae")) {
        st = tni_collada_bounds(path, scale, R, t, lo, hi, err);
        return st ? st : finite_box(path, lo, hi, err);
    }
    if (!ends_with(path, ".stl") && !ends_with(path, ".obj"))
        return tn_error_set(err, TN_ERR_SCHEMA, path, 0, 0,
                            "mesh format not read (STL, OBJ and Collada are): give the "
                            "collision geometry as a box, sphere, cylinder or an STL, OBJ or "
                            "Collada mesh");
    fp = fopen(path, "rb");
    if (!fp)
        return tn_error_set(err, TN_ERR_IO, path, 0, 0, "cannot open the mesh: %s",
                            strerror(errno));
    fseek(fp, 0, SEEK_END);
    size = ftell(fp);
    rewind(fp);
    if (ends_with(path, ".obj")) {
        ok = read_text(fp, "v", &x, &bad_line);
    } else {
        ok = read_binary_stl(fp, size, &x);
        if (ok == 0) {
            rewind(fp);
            ok = read_text(fp, "vertex", &x, &bad_line);
        }
    }
    fclose(fp);
    if (ok < 0)
        return tn_error_set(err, TN_ERR_PARSE, path, (int)bad_line, 0, "unreadable mesh vertex");
    if (x.n == 0)
        return tn_error_set(err, TN_ERR_PARSE, path, 0, 0, "the mesh has no vertices");
    return finite_box(path, lo, hi, err);
}
