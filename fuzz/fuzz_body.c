/* Body files (lib/io/loader_body.c, through the YAML layer). */
#include "fuzz.h"

#include "tentou.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static tn_model m;
    const char *path = tnf_input_file("input.yaml", data, size);
    if (path)
        tn_model_load(&m, path, NULL, NULL);
    return 0;
}
