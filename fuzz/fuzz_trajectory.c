/* Trajectory CSV: the library's reader (lib/io/trajectory.c), then, for what it accepts, the
 * viewer's second pass (viewer/traj_csv.c: finite values, time order, link positions; its
 * messages come from viewer/gl.c). */
#include "fuzz.h"

#include "tentou.h"
#include "../viewer/viewer.h"

#include <stdlib.h>

static tn_model body;

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    if (tn_model_load(&body, "models/humanoid.yaml", NULL, NULL))
        abort();
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tn_trajectory t;
    tn_trajectory_info info;
    const char *path = tnf_input_file("input.csv", data, size);
    if (!path)
        return 0;
    tn_trajectory_read_info(path, &info, NULL);
    if (tn_trajectory_load(&t, path, &body, NULL) == TN_OK) {
        tnv_traj_verify(path, &body, &t);
        tn_trajectory_free(&t);
    }
    return 0;
}
