/* Scenario files (lib/io/loader_scenario.c); the input sits where models/scenarios/ files do, so
 * "../humanoid.yaml" and "../ranges/..." resolve. */
#include "fuzz.h"

#include "tentou.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static tn_scenario sc;
    const char *path = tnf_input_file("scenarios/input.yaml", data, size);
    if (path)
        tn_scenario_load(&sc, path, NULL, NULL);
    return 0;
}
