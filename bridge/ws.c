/* RFC 6455 frames from a client: a parser that checks every rule before it trusts a byte
 * (masking, RSV bits, opcodes, control-frame limits, the declared length against the message
 * bound before any payload is read, fragment order, UTF-8 of whole text messages), and the
 * header writer for the server's unmasked frames. */
#include "internal.h"

#include <string.h>

static int failure(tni_ws_event *ev, int code, const char *why)
{
    ev->data = NULL;
    ev->len = 0;
    ev->code = code;
    ev->why = why;
    return TNI_WS_FAIL;
}

static int close_code_valid(int c)
{
    return (c >= 1000 && c <= 1003) || (c >= 1007 && c <= 1014) || (c >= 3000 && c <= 4999);
}

int tni_ws_parse(tni_ws_rx *rx, unsigned char *in, size_t n, size_t *used, tni_ws_event *ev)
{
    int fin, opcode, masked;
    uint64_t len;
    size_t hlen = 2, i;
    unsigned char *mask, *payload;

    *used = 0;
    memset(ev, 0, sizeof *ev);
    if (n < 2)
        return TNI_WS_MORE;
    fin = in[0] >> 7;
    opcode = in[0] & 0x0F;
    masked = in[1] >> 7;
    len = in[1] & 0x7F;
    if (in[0] & 0x70)
        return failure(ev, 1002, "RSV bits set without an extension");
    if ((opcode > 2 && opcode < 8) || opcode > 10)
        return failure(ev, 1002, "unknown opcode");
    if (!masked)
        return failure(ev, 1002, "client frame not masked");
    if (opcode >= 8 && (!fin || len > 125))
        return failure(ev, 1002, "fragmented or long control frame");
    if (len == 126) {
        if (n < 4)
            return TNI_WS_MORE;
        len = (uint64_t)in[2] << 8 | in[3];
        hlen = 4;
        if (len < 126)
            return failure(ev, 1002, "non-minimal length");
    } else if (len == 127) {
        if (n < 10)
            return TNI_WS_MORE;
        for (len = 0, i = 2; i < 10; i++)
            len = len << 8 | in[i];
        hlen = 10;
        if (len >> 63)
            return failure(ev, 1002, "length with the top bit set");
        if (len <= 0xFFFF)
            return failure(ev, 1002, "non-minimal length");
    }
    /* order and size, decided from the header alone */
    if (opcode == 0 && !rx->frag_opcode)
        return failure(ev, 1002, "continuation without a started message");
    if ((opcode == 1 || opcode == 2) && rx->frag_opcode)
        return failure(ev, 1002, "new message inside a fragmented one");
    if (opcode < 8 && len > rx->max_message - (opcode == 0 ? rx->msg.len : 0))
        return failure(ev, 1009, "message too big");
    if (n < hlen + 4 || n - hlen - 4 < len)
        return TNI_WS_MORE;

    mask = in + hlen;
    payload = mask + 4;
    for (i = 0; i < len; i++)
        payload[i] ^= mask[i & 3];
    *used = hlen + 4 + (size_t)len;

    switch (opcode) {
    case 8:
        if (len == 1)
            return failure(ev, 1002, "close payload of one byte");
        if (len >= 2) {
            ev->code = payload[0] << 8 | payload[1];
            if (!close_code_valid(ev->code))
                return failure(ev, 1002, "invalid close code");
            if (!tni_utf8_valid(payload + 2, (size_t)len - 2))
                return failure(ev, 1007, "close reason not UTF-8");
        }
        ev->data = payload;
        ev->len = (size_t)len;
        return TNI_WS_CLOSE;
    case 9:
    case 10:
        ev->data = payload;
        ev->len = (size_t)len;
        return opcode == 9 ? TNI_WS_PING : TNI_WS_PONG;
    default:
        break;
    }
    if (fin && opcode != 0) {
        /* a whole message in one frame: no copy */
        if (opcode == 1 && !tni_utf8_valid(payload, (size_t)len))
            return failure(ev, 1007, "text is not valid UTF-8");
        ev->data = payload;
        ev->len = (size_t)len;
        return opcode == 1 ? TNI_WS_TEXT : TNI_WS_BINARY;
    }
    if (opcode != 0) {
        rx->frag_opcode = opcode;
        rx->msg.len = 0;
    }
    tn_bytes_put(&rx->msg, payload, (size_t)len);
    if (rx->msg.failed)
        return failure(ev, 1011, "out of memory");
    if (!fin)
        return TNI_WS_MORE;
    opcode = rx->frag_opcode;
    rx->frag_opcode = 0;
    if (opcode == 1 && !tni_utf8_valid(rx->msg.data, rx->msg.len))
        return failure(ev, 1007, "text is not valid UTF-8");
    ev->data = rx->msg.data ? rx->msg.data : payload;
    ev->len = rx->msg.len;
    return opcode == 1 ? TNI_WS_TEXT : TNI_WS_BINARY;
}

void tni_ws_rx_free(tni_ws_rx *rx)
{
    tn_bytes_free(&rx->msg);
    rx->frag_opcode = 0;
}

size_t tni_ws_header(unsigned char h[10], int opcode, size_t len)
{
    int i;
    h[0] = (unsigned char)(0x80 | (opcode & 0x0F));
    if (len < 126) {
        h[1] = (unsigned char)len;
        return 2;
    }
    if (len <= 0xFFFF) {
        h[1] = 126;
        h[2] = (unsigned char)(len >> 8);
        h[3] = (unsigned char)len;
        return 4;
    }
    h[1] = 127;
    for (i = 0; i < 8; i++)
        h[2 + i] = (unsigned char)((uint64_t)len >> (56 - 8 * i));
    return 10;
}
