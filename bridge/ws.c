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

/* a frame's header, checked against every rule that needs no payload */
typedef struct frame {
    int fin, opcode;
    uint64_t len;  /* payload bytes */
    size_t hlen;   /* header bytes before the mask */
} frame;

/* Reads and checks the header at in (n bytes): -1 when it is good and the whole frame is in,
 * else TNI_WS_MORE or a failure. */
static int read_header(const tni_ws_rx *rx, const unsigned char *in, size_t n, frame *fr,
                       tni_ws_event *ev)
{
    size_t i;
    if (n < 2)
        return TNI_WS_MORE;
    fr->fin = in[0] >> 7;
    fr->opcode = in[0] & 0x0F;
    fr->len = in[1] & 0x7F;
    fr->hlen = 2;
    if (in[0] & 0x70)
        return failure(ev, 1002, "RSV bits set without an extension");
    if ((fr->opcode > 2 && fr->opcode < 8) || fr->opcode > 10)
        return failure(ev, 1002, "unknown opcode");
    if (!(in[1] >> 7))
        return failure(ev, 1002, "client frame not masked");
    if (fr->opcode >= 8 && (!fr->fin || fr->len > 125))
        return failure(ev, 1002, "fragmented or long control frame");
    if (fr->len == 126) {
        if (n < 4)
            return TNI_WS_MORE;
        fr->len = (uint64_t)in[2] << 8 | in[3];
        fr->hlen = 4;
        if (fr->len < 126)
            return failure(ev, 1002, "non-minimal length");
    } else if (fr->len == 127) {
        if (n < 10)
            return TNI_WS_MORE;
        for (fr->len = 0, i = 2; i < 10; i++)
            fr->len = fr->len << 8 | in[i];
        fr->hlen = 10;
        if (fr->len >> 63)
            return failure(ev, 1002, "length with the top bit set");
        if (fr->len <= 0xFFFF)
            return failure(ev, 1002, "non-minimal length");
    }
    /* order and size, decided from the header alone */
    if (fr->opcode == 0 && !rx->frag_opcode)
        return failure(ev, 1002, "continuation without a started message");
    if ((fr->opcode == 1 || fr->opcode == 2) && rx->frag_opcode)
        return failure(ev, 1002, "new message inside a fragmented one");
    if (fr->opcode < 8 && fr->len > rx->max_message - (fr->opcode == 0 ? rx->msg.len : 0))
        return failure(ev, 1009, "message too big");
    if (n < fr->hlen + 4 || n - fr->hlen - 4 < fr->len)
        return TNI_WS_MORE;
    return -1;
}

/* a close, ping or pong frame's event */
static int control(const frame *fr, unsigned char *payload, tni_ws_event *ev)
{
    if (fr->opcode == 8) {
        if (fr->len == 1)
            return failure(ev, 1002, "close payload of one byte");
        if (fr->len >= 2) {
            ev->code = payload[0] << 8 | payload[1];
            if (!close_code_valid(ev->code))
                return failure(ev, 1002, "invalid close code");
            if (!tni_utf8_valid(payload + 2, (size_t)fr->len - 2))
                return failure(ev, 1007, "close reason not UTF-8");
        }
    }
    ev->data = payload;
    ev->len = (size_t)fr->len;
    return fr->opcode == 8 ? TNI_WS_CLOSE : fr->opcode == 9 ? TNI_WS_PING : TNI_WS_PONG;
}

/* a data frame: a whole message, or a fragment gathered into rx->msg */
static int data(tni_ws_rx *rx, const frame *fr, unsigned char *payload, tni_ws_event *ev)
{
    int opcode = fr->opcode;
    if (fr->fin && opcode != 0) {
        /* a whole message in one frame: no copy */
        if (opcode == 1 && !tni_utf8_valid(payload, (size_t)fr->len))
            return failure(ev, 1007, "text is not valid UTF-8");
        ev->data = payload;
        ev->len = (size_t)fr->len;
        return opcode == 1 ? TNI_WS_TEXT : TNI_WS_BINARY;
    }
    if (opcode != 0) {
        rx->frag_opcode = opcode;
        rx->msg.len = 0;
    }
    tn_bytes_put(&rx->msg, payload, (size_t)fr->len);
    if (rx->msg.failed)
        return failure(ev, 1011, "out of memory");
    if (!fr->fin)
        return TNI_WS_MORE;
    opcode = rx->frag_opcode;
    rx->frag_opcode = 0;
    if (opcode == 1 && !tni_utf8_valid(rx->msg.data, rx->msg.len))
        return failure(ev, 1007, "text is not valid UTF-8");
    ev->data = rx->msg.data ? rx->msg.data : payload;
    ev->len = rx->msg.len;
    return opcode == 1 ? TNI_WS_TEXT : TNI_WS_BINARY;
}

int tni_ws_parse(tni_ws_rx *rx, unsigned char *in, size_t n, size_t *used, tni_ws_event *ev)
{
    frame fr;
    unsigned char *mask, *payload;
    uint64_t i;
    int rc;
    *used = 0;
    memset(ev, 0, sizeof *ev);
    if ((rc = read_header(rx, in, n, &fr, ev)) >= 0)
        return rc;
    mask = in + fr.hlen;
    payload = mask + 4;
    for (i = 0; i < fr.len; i++)
        payload[i] ^= mask[i & 3];
    *used = fr.hlen + 4 + (size_t)fr.len;
    return fr.opcode >= 8 ? control(&fr, payload, ev) : data(rx, &fr, payload, ev);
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
