/* WebSocket frames from a client (bridge/ws.c): the parser runs over the input as a stream,
 * frame after frame, until it fails or needs more, as the server drives it. */
#include "fuzz.h"

#include "../bridge/internal.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    unsigned char *buf = malloc(size ? size : 1);
    tni_ws_rx rx;
    size_t off = 0;
    if (!buf)
        return 0;
    memcpy(buf, data, size);
    memset(&rx, 0, sizeof rx);
    rx.max_message = 1u << 16;
    while (off < size) {
        tni_ws_event ev;
        size_t used = 0;
        int kind = tni_ws_parse(&rx, buf + off, size - off, &used, &ev);
        if (used > size - off)
            abort();
        off += used;
        if (kind == TNI_WS_FAIL || kind == TNI_WS_CLOSE || (kind == TNI_WS_MORE && !used))
            break;
    }
    tni_ws_rx_free(&rx);
    free(buf);
    return 0;
}
