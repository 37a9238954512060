/* The HTTP upgrade request (bridge/http.c): the head's end, then the handshake checks with a
 * configured Origin, as the server calls them. */
#include "fuzz.h"

#include "../bridge/internal.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const char *const origins[] = {"https://app.foxglove.dev", "http://example.org:8080"};
    char resp[1024], why[256];
    const char *req = (const char *)data;
    size_t head = tni_http_head_length(req, size);
    int status;
    if (head > size)
        abort();
    status = tni_http_handshake(req, head ? head : size, origins, 2, resp, sizeof resp, why,
                                sizeof why);
    if (status != 101 && status != 400 && status != 403 && status != 405 && status != 426)
        abort();
    if (strlen(resp) >= sizeof resp || strlen(why) >= sizeof why)
        abort();
    return 0;
}
