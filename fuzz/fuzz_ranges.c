/* Range tables (lib/io/loader_ranges.c), applied to the humanoid body. */
#include "fuzz.h"

#include "tentou.h"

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
    static tn_model m;
    const char *path = tnf_input_file("input.yaml", data, size);
    m = body;
    if (path)
        tn_model_apply_ranges(&m, path, NULL);
    return 0;
}
