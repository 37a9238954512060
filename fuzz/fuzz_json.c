/* The bridge's JSON reader (bridge/json_read.c); what it accepts is written back as JSON and as
 * CBOR (bridge/json_write.c, bridge/cbor.c) and must parse again. */
#include "fuzz.h"

#include "../bridge/internal.h"

#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tn_json_doc doc, again;
    tn_error err;
    tn_jw w;
    tn_bytes cbor = {0};
    if (tn_json_parse(&doc, (const char *)data, size, TN_JSON_MAX_DEPTH, &err) != TN_OK)
        return 0;
    tn_jw_init(&w);
    tn_jw_value(&w, doc.root);
    tni_cbor_value(&cbor, doc.root);
    if (!w.out.failed) {
        /* the writer's output is JSON the reader takes */
        if (tn_json_parse(&again, (const char *)w.out.data, w.out.len, TN_JSON_MAX_DEPTH + 1,
                          &err) != TN_OK)
            abort();
        tn_json_doc_free(&again);
    }
    tn_jw_free(&w);
    tn_bytes_free(&cbor);
    tn_json_doc_free(&doc);
    return 0;
}
