/* URDF robots (lib/io/urdf_read.c on lib/io/xml.c's tree parse, meshes through lib/io/mesh.c),
 * through a file beside the suite's meshes: what it accepts must be a model whose forward
 * dynamics is finite at its start pose, and, when it can be exported, one whose URDF can be
 * written. */
#include "fuzz.h"

#include "tentou.h"

#include <math.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static tn_model m;
    static tn_state s;
    const char *path = tnf_input_file("urdf/input.urdf", data, size);
    int i;
    if (!path || tn_urdf_load(&m, path, NULL, NULL, NULL) != TN_OK)
        return 0;
    tn_state_reset(&m, &s);
    tn_kinematics(&m, &s);
    tn_aba(&m, &s, NULL, NULL, s.qacc);
    for (i = 0; i < m.nv; i++)
        if (!isfinite(s.qacc[i]))
            abort();
    if (tn_urdf_validate(&m, NULL) == TN_OK && tn_urdf_string(&m, NULL, 0) == 0)
        abort();
    return 0;
}
