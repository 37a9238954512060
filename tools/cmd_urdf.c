/* tentou urdf: writes a body's URDF (tentou/urdf.h) to a file or to standard output. */
#include "tools.h"
#include "tentou/urdf.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void urdf_usage(FILE *f)
{
    fprintf(f, "usage: tentou urdf BODY.yaml [--ranges RANGES.yaml] [-o OUT.urdf]\n\n"
               "Writes the body as URDF: one revolute joint per DOF, named after the DOF, with\n"
               "massless links between the DOFs of a joint. Without -o it goes to stdout.\n"
               "  --ranges FILE  apply an age group's range table (the joint limits)\n"
               "  -o FILE        write FILE atomically instead of stdout\n");
}

static int report(const tn_error *err)
{
    char msg[600];
    tn_error_format(err, msg, sizeof msg);
    fprintf(stderr, "tentou urdf: %s\n", msg);
    return 1;
}

int tnt_cmd_urdf(int argc, char **argv)
{
    const char *body = NULL, *ranges = NULL, *out = NULL;
    static tn_model m;
    tn_error err;
    int i;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
            urdf_usage(stdout);
            return 0;
        } else if (!strcmp(argv[i], "--ranges") || !strcmp(argv[i], "-o")) {
            if (i + 1 >= argc) {
                fprintf(stderr, "tentou urdf: %s needs a file name\n", argv[i]);
                return 2;
            }
            if (argv[i][1] == 'o')
                out = argv[++i];
            else
                ranges = argv[++i];
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            fprintf(stderr, "tentou urdf: unknown option '%s'\n", argv[i]);
            urdf_usage(stderr);
            return 2;
        } else if (!body) {
            body = argv[i];
        } else {
            fprintf(stderr, "tentou urdf: one body file only ('%s' is extra)\n", argv[i]);
            return 2;
        }
    }
    if (!body) {
        urdf_usage(stderr);
        return 2;
    }
    if (tn_model_load(&m, body, ranges, &err) != TN_OK)
        return report(&err);
    if (out) {
        if (tn_urdf_write(&m, out, &err) != TN_OK)
            return report(&err);
        return 0;
    }
    if (tn_urdf_fwrite(&m, stdout, &err) != TN_OK || fflush(stdout) != 0) {
        if (err.code == TN_OK)
            tn_error_set(&err, TN_ERR_IO, "<stdout>", 0, 0, "writing failed");
        return report(&err);
    }
    return 0;
}
