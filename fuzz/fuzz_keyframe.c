/* Keyframe files (lib/io/loader_scenario.c), over the paper scenario's control. */
#include "fuzz.h"

#include "tentou.h"

#include <stdlib.h>

static tn_scenario sc;

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    if (tn_scenario_load(&sc, "models/scenarios/paper-push.yaml", NULL, NULL))
        abort();
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tn_control c = sc.control;
    const char *path = tnf_input_file("input.yaml", data, size);
    if (path)
        tn_keyframe_load(&c, &sc.model, path, NULL);
    return 0;
}
