/* Study files (lib/io/loader_study.c), through a file where models/studies/ files sit, so that
 * "../scenarios/..." and "../ranges/..." resolve: what it accepts must give every fall finite
 * values (drawn for studies of at most 4096 falls, to keep an input fast). */
#include "fuzz.h"

#include "tentou.h"

#include <math.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static tn_study *st;
    const char *path = tnf_input_file("studies/input.yaml", data, size);
    tn_fall_values *fv;
    long i;
    int k;
    if (!st && !(st = tn_study_new()))
        abort();
    if (!path || tn_study_load(st, path, NULL) != TN_OK || st->samples > 4096)
        return 0;
    if (!(fv = tn_study_falls(st)))
        abort();
    for (i = 0; i < st->samples; i++)
        for (k = 0; k < TN_VAR_COUNT; k++)
            if (!isfinite(fv[i].v[k]))
                abort();
    free(fv);
    return 0;
}
