/* GA settings files (lib/io/loader_ga.c). */
#include "fuzz.h"

#include "tentou.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tn_ga_params p;
    const char *path = tnf_input_file("input.yaml", data, size);
    tn_ga_params_default(&p);
    if (path)
        tn_ga_params_load(&p, path, NULL);
    return 0;
}
