/* The rosbridge message handler (bridge/rosbridge.c, bridge/rosapi.c, bridge/msgdef.c): each
 * line of the input is one text message of an open client, in order, so that sequences
 * (advertise, subscribe, publish, fragments) are reached. */
#include "fuzz.h"
#include "bridge_fixture.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tni_client *c;
    int peer;
    tn_bridge *b = fx_bridge(1, &c, &peer);
    const char *p = (const char *)data, *end = p + size;
    while (p < end && c->state == TNI_C_OPEN) {
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        size_t n = (size_t)((nl ? nl : end) - p);
        tni_rb_message(b, c, p, n);
        fx_drain(b, peer, 1);
        p += n + 1;
    }
    close(peer);
    tn_bridge_free(b);
    return 0;
}
