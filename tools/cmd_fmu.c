/* tentou fmu SCENARIO [--ranges FILE] -o FILE.fmu
 * Packs a scenario's fall as an FMI 2.0 co-simulation FMU: modelDescription.xml, the FMU's
 * shared library of this build (binaries/linux64/<id>.so, carried inside the program, see
 * fmu_binary.S), and the scenario, body and range table under resources/, laid out so that the
 * scenario's relative body path still holds. The archive is built in memory with libzip and
 * written through tn_atomic_*; every entry carries a fixed date, so the same inputs give the
 * same bytes. */
#include "fmu_pack.h"
#include "opts.h"
#include "tools.h"

#include <stdlib.h>
#include <string.h>
#include <zip.h>

extern const char tnt_fmu_binary[], tnt_fmu_binary_end[];

static const char usage[] =
    "usage: tentou fmu SCENARIO [--ranges FILE] -o FILE.fmu\n"
    "  Packs the scenario's fall as an FMI 2.0 co-simulation FMU (docs/python.md): outputs the\n"
    "  root pose, joint angles, head height and damage so far; inputs joint torques; parameters\n"
    "  the push and the reflex (gains, targets, onset). The model identifier is FILE's name.\n"
    "  --ranges FILE     joint-range table replacing the scenario's\n"
    "  -o, --output FILE the FMU to write\n";

#define PROG "tentou fmu"
#define FIXED_DATE 315532800 /* 1980-01-01, the first date a zip entry can carry */
#define MAX_ENTRIES 6

typedef struct entry {
    char name[1100];     /* path inside the archive */
    const char *file;    /* copied from this file, or ... */
    const void *data;    /* ... these bytes */
    size_t size;
} entry;

/* the model identifier: the output's file name without .fmu, made a C identifier */
static void identifier(const char *out, char *id, size_t size)
{
    const char *base = strrchr(out, '/') ? strrchr(out, '/') + 1 : out;
    size_t n = 0;
    if (*base >= '0' && *base <= '9')
        id[n++] = '_';
    for (; *base && n + 1 < size && strcmp(base, ".fmu"); base++)
        id[n++] = (char)((*base >= 'a' && *base <= 'z') || (*base >= 'A' && *base <= 'Z') ||
                         (*base >= '0' && *base <= '9') ? *base : '_');
    id[n] = '\0';
    if (!n)
        snprintf(id, size, "fall");
}

/* Where the scenario goes under resources/ so that its body path, relative to it, reaches the
 * body: k leading "../" put the scenario k folders deep. Fills dir (the scenario's folder)
 * and body (the body's archive name); -1 with err set for a path an FMU cannot carry. */
static int place(const tn_scenario *sc, const char *scenario, char *dir, char *body, size_t size,
                 tn_error *err)
{
    const char *slash = strrchr(scenario, '/'), *text = sc->body_path, *p;
    size_t prefix = slash ? (size_t)(slash - scenario) + 1 : 0;
    int up = 0, i;
    if (prefix && !strncmp(text, scenario, prefix))
        text += prefix;
    if (text[0] == '/') {
        tn_error_set(err, TN_ERR_ARG, scenario, 0, 0, "the scenario names its body by an "
                     "absolute path (%s); an FMU carries only relative ones", text);
        return -1;
    }
    for (;;) {
        if (!strncmp(text, "../", 3))
            up++, text += 3;
        else if (!strncmp(text, "./", 2))
            text += 2;
        else
            break;
    }
    for (p = text; (p = strstr(p, "..")); p += 2)
        if ((p == text || p[-1] == '/') && (p[2] == '/' || !p[2])) {
            tn_error_set(err, TN_ERR_ARG, scenario, 0, 0, "the body path %s climbs back up; "
                         "an FMU carries only plain relative paths", sc->body_path);
            return -1;
        }
    snprintf(dir, size, "scenario");
    for (i = 1; i < up; i++)
        strncat(dir, "/scenario", size - strlen(dir) - 1);
    snprintf(body, size, up ? "resources/%s" : "resources/scenario/%s", text);
    return 0;
}

static int add_entry(zip_t *za, const entry *e, tn_error *err)
{
    zip_source_t *src = e->file ? zip_source_file(za, e->file, 0, -1)
                                : zip_source_buffer(za, e->data, e->size, 0);
    zip_int64_t i;
    if (!src || (i = zip_file_add(za, e->name, src, ZIP_FL_ENC_UTF_8)) < 0) {
        if (src)
            zip_source_free(src);
        tn_error_set(err, TN_ERR_IO, e->file ? e->file : e->name, 0, 0, "cannot pack %s: %s",
                     e->name, zip_strerror(za));
        return -1;
    }
    zip_file_set_mtime(za, (zip_uint64_t)i, FIXED_DATE, 0);
    return 0;
}

/* the archive of the entries, in memory, written to out atomically */
static int write_zip(const entry *e, int n, const char *out, tn_error *err)
{
    zip_error_t ze;
    zip_source_t *mem;
    zip_t *za;
    tn_atomic_file af;
    char buf[65536];
    zip_int64_t got;
    int i, rc = -1;
    zip_error_init(&ze);
    if (!(mem = zip_source_buffer_create(NULL, 0, 0, &ze)) ||
        !(za = zip_open_from_source(mem, ZIP_TRUNCATE, &ze))) {
        if (mem)
            zip_source_free(mem);
        tn_error_set(err, TN_ERR_NOMEM, out, 0, 0, "cannot start the archive: %s",
                     zip_error_strerror(&ze));
        zip_error_fini(&ze);
        return -1;
    }
    zip_source_keep(mem);
    for (i = 0; i < n; i++)
        if (add_entry(za, &e[i], err) != 0) {
            zip_discard(za);
            goto out;
        }
    if (zip_close(za) != 0) {
        tn_error_set(err, TN_ERR_IO, out, 0, 0, "cannot build the archive: %s", zip_strerror(za));
        zip_discard(za);
        goto out;
    }
    if (zip_source_open(mem) != 0) {
        tn_error_set(err, TN_ERR_IO, out, 0, 0, "cannot read the archive back");
        goto out;
    }
    if (tn_atomic_open(&af, out, err) == TN_OK) {
        while ((got = zip_source_read(mem, buf, sizeof buf)) > 0)
            fwrite(buf, 1, (size_t)got, af.fp);
        if (got < 0) {
            tn_atomic_abort(&af);
            tn_error_set(err, TN_ERR_IO, out, 0, 0, "cannot read the archive back");
        } else if (tn_atomic_commit(&af, err) == TN_OK) {
            rc = 0;
        }
    }
    zip_source_close(mem);
out:
    zip_source_free(mem);
    zip_error_fini(&ze);
    return rc;
}

/* everything the FMU holds, described in e (n entries) and packed */
static int pack(const tnf_sim *x, const char *scenario, const char *out, tn_error *err)
{
    const tn_scenario *sc = &x->sc;
    const char *base = strrchr(scenario, '/') ? strrchr(scenario, '/') + 1 : scenario;
    const char *rbase = strrchr(sc->ranges_path, '/') ? strrchr(sc->ranges_path, '/') + 1
                                                       : sc->ranges_path;
    char id[64], dir[600], body[1100], manifest[2400], *xml = NULL;
    size_t xml_size = 0;
    entry e[MAX_ENTRIES];
    int n = 0, rc;
    FILE *f;
    identifier(out, id, sizeof id);
    if (place(sc, scenario, dir, body, sizeof dir, err) != 0)
        return -1;
    memset(e, 0, sizeof e);
    if (!(f = open_memstream(&xml, &xml_size)) || tnt_fmu_description(x, id, scenario, f) != 0 ||
        fclose(f) != 0) {
        free(xml);
        return tn_error_set(err, TN_ERR_NOMEM, out, 0, 0, "cannot write the model description"), -1;
    }
    snprintf(manifest, sizeof manifest, "# the fall of this FMU (paths relative to resources/)\n"
             "scenario: %s/%s\nranges: %s%s\n", dir, base, sc->ranges_path[0] ? "ranges/" : "",
             rbase);
    snprintf(e[n].name, sizeof e[n].name, "modelDescription.xml");
    e[n].data = xml, e[n++].size = xml_size;
    snprintf(e[n].name, sizeof e[n].name, "binaries/linux64/%s.so", id);
    e[n].data = tnt_fmu_binary, e[n++].size = (size_t)(tnt_fmu_binary_end - tnt_fmu_binary);
    snprintf(e[n].name, sizeof e[n].name, "resources/tentou-fmu.txt");
    e[n].data = manifest, e[n++].size = strlen(manifest);
    snprintf(e[n].name, sizeof e[n].name, "resources/%s/%s", dir, base);
    e[n++].file = scenario;
    snprintf(e[n].name, sizeof e[n].name, "%s", body);
    e[n++].file = sc->body_path;
    if (sc->ranges_path[0]) {
        snprintf(e[n].name, sizeof e[n].name, "resources/ranges/%s", rbase);
        e[n++].file = sc->ranges_path;
    }
    rc = write_zip(e, n, out, err);
    free(xml);
    return rc;
}

int tnt_cmd_fmu(int argc, char **argv)
{
    const char *scenario, *ranges = NULL, *out = NULL, *pos[1];
    const tnt_opt opts[] = {
        {"ranges", 0, TNT_OPT_STRING, &ranges, 0, 0, NULL},
        {"output", 'o', TNT_OPT_STRING, &out, 0, 0, NULL},
        {NULL, 0, TNT_OPT_FLAG, NULL, 0, 0, NULL},
    };
    tnf_sim *x;
    tn_error err;
    int npos, rc = tnt_opts_parse(PROG, usage, opts, argc, argv, pos, 1, &npos);
    if (rc != TNT_OPTS_OK)
        return rc == TNT_OPTS_HELP ? 0 : 2;
    if (!npos)
        return tnt_opts_error(PROG, "needs a SCENARIO file");
    if (!out)
        return tnt_opts_error(PROG, "needs the FMU to write: -o FILE.fmu");
    scenario = pos[0];
    if (!(x = malloc(sizeof *x)))
        return tnt_failf(PROG, NULL, "out of memory");
    tn_error_clear(&err);
    rc = tnf_sim_init(x, scenario, ranges, &err) != TN_OK || pack(x, scenario, out, &err) != 0
             ? tnt_fail(PROG, &err) : 0;
    if (!rc)
        printf("fmu: %s (FMI 2.0 co-simulation, %d variables) from %s\n", out, x->nvar, scenario);
    tnf_sim_free(x);
    free(x);
    return rc;
}
