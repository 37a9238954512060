/* Collada meshes (lib/io/collada.c through tni_mesh_bounds, lib/io/xml.c's streaming parse),
 * through a file: what it accepts must give a finite box, placed by a turned, scaled pose. */
#include "fuzz.h"

#include "tentou.h"
#include "io/mesh.h"

#include <math.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const double scale[3] = {1, 2, 0.5}, R[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
    static const double t[3] = {0.1, 0.2, 0.3};
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    const char *path = tnf_input_file("input.dae", data, size);
    int i;
    if (!path || tni_mesh_bounds(path, scale, R, t, lo, hi, NULL) != TN_OK)
        return 0;
    for (i = 0; i < 3; i++)
        if (!(lo[i] <= hi[i]) || !isfinite(lo[i]) || !isfinite(hi[i]))
            abort();
    return 0;
}
