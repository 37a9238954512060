/* The socket side of the server (bridge/server.c): the input is what a client sends on a
 * socketpair, handshake and frames, cut into pieces whose sizes the first byte chooses, with the
 * server polled between pieces and its output read. */
#include "fuzz.h"
#include "bridge_fixture.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    tni_client *c;
    int peer;
    tn_bridge *b;
    size_t piece, off = 1;
    if (size < 1)
        return 0;
    piece = (size_t)(data[0] % 64) * 16 + 1;
    b = fx_bridge(0, &c, &peer);
    while (off < size) {
        size_t n = size - off < piece ? size - off : piece;
        if (send(peer, data + off, n, MSG_DONTWAIT | MSG_NOSIGNAL) < 0)
            break;
        off += n;
        fx_drain(b, peer, 2);
    }
    shutdown(peer, SHUT_WR);
    fx_drain(b, peer, 3);
    close(peer);
    tn_bridge_free(b);
    return 0;
}
