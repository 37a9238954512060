/* The WebSocket layer without sockets: the upgrade handshake (RFC 6455 4.2) and the frame
 * parser's rules (5.2-5.5), each checked with hand-built byte strings. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../bridge/internal.h"

static const char *const no_origins[1] = {NULL};

static int shake(const char *req, char *resp, size_t cap)
{
    char why[256];
    static const char *const extra[] = {"https://app.foxglove.dev"};
    return tni_http_handshake(req, strlen(req), extra, 1, resp, cap, why, sizeof why);
}

static void test_handshake(void **st)
{
    char resp[1024];
    (void)st;
    /* roslibpy's spelling */
    assert_int_equal(shake("GET / HTTP/1.1\r\nHost: 127.0.0.1:9090\r\nUpgrade: WebSocket\r\n"
                           "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                           "Sec-WebSocket-Version: 13\r\nPragma: no-cache\r\n\r\n",
                           resp, sizeof resp),
                     101);
    assert_non_null(strstr(resp, "Sec-WebSocket-Accept: s3pPLMBiTxaQ9kYGzzhZRbK+xOo=\r\n"));
    assert_null(strstr(resp, "Extensions"));
    assert_null(strstr(resp, "Sec-WebSocket-Protocol"));
    /* a browser: token list, an offered extension and a loopback Origin */
    assert_int_equal(shake("GET /ws HTTP/1.1\r\nhost: x\r\nupgrade: websocket\r\n"
                           "connection: keep-alive, Upgrade\r\nsec-websocket-key: "
                           "AAAAAAAAAAAAAAAAAAAAAA==\r\nsec-websocket-version: 13\r\n"
                           "Sec-WebSocket-Extensions: permessage-deflate; client_max_window_bits\r\n"
                           "Origin: http://localhost:8080\r\n\r\n",
                           resp, sizeof resp),
                     101);
    assert_null(strstr(resp, "deflate"));
    /* a configured Origin passes, a foreign one gets 403 */
    assert_int_equal(shake("GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                           "Sec-WebSocket-Key: AAAAAAAAAAAAAAAAAAAAAA==\r\nSec-WebSocket-Version: 13\r\n"
                           "Origin: https://app.foxglove.dev\r\n\r\n", resp, sizeof resp), 101);
    assert_int_equal(shake("GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                           "Sec-WebSocket-Key: AAAAAAAAAAAAAAAAAAAAAA==\r\nSec-WebSocket-Version: 13\r\n"
                           "Origin: http://evil.example\r\n\r\n", resp, sizeof resp), 403);
    assert_non_null(strstr(resp, "HTTP/1.1 403 "));
    /* wrong version: 426 naming 13 */
    assert_int_equal(shake("GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                           "Sec-WebSocket-Key: AAAAAAAAAAAAAAAAAAAAAA==\r\nSec-WebSocket-Version: 8\r\n"
                           "\r\n", resp, sizeof resp), 426);
    assert_non_null(strstr(resp, "Sec-WebSocket-Version: 13"));
    /* no upgrade at all, a POST, a bad key, HTTP/1.0 */
    assert_int_equal(shake("GET / HTTP/1.1\r\nHost: x\r\n\r\n", resp, sizeof resp), 426);
    assert_int_equal(shake("POST / HTTP/1.1\r\nHost: x\r\n\r\n", resp, sizeof resp), 405);
    assert_int_equal(shake("GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                           "Sec-WebSocket-Key: c2hvcnQ=\r\nSec-WebSocket-Version: 13\r\n\r\n",
                           resp, sizeof resp), 400);
    assert_int_equal(shake("GET / HTTP/1.0\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                           "Sec-WebSocket-Key: AAAAAAAAAAAAAAAAAAAAAA==\r\nSec-WebSocket-Version: 13\r\n"
                           "\r\n", resp, sizeof resp), 400);
    assert_int_equal(shake("garbage\r\n\r\n", resp, sizeof resp), 400);
    (void)no_origins;
}

static void test_origin(void **st)
{
    (void)st;
    assert_true(tni_origin_allowed("http://localhost", 16, NULL, 0));
    assert_true(tni_origin_allowed("http://127.0.0.1:3000", 21, NULL, 0));
    assert_false(tni_origin_allowed("http://localhost.evil.example", 29, NULL, 0));
    assert_false(tni_origin_allowed("http://localhost:80x", 20, NULL, 0));
    assert_false(tni_origin_allowed("https://localhost", 17, NULL, 0));
    assert_false(tni_origin_allowed("null", 4, NULL, 0));
}

static void test_head_length(void **st)
{
    (void)st;
    assert_int_equal(tni_http_head_length("GET / HTTP/1.1\r\n\r\nrest", 22), 18);
    assert_int_equal(tni_http_head_length("GET / HTTP/1.1\r\n", 16), 0);
}

/* a masked client frame: opcode, fin, payload */
static size_t frame(unsigned char *out, int fin, int opcode, const void *payload, size_t n)
{
    static const unsigned char key[4] = {0x37, 0xfa, 0x21, 0x3d};
    size_t h = 0, i;
    out[h++] = (unsigned char)((fin ? 0x80 : 0) | opcode);
    if (n < 126)
        out[h++] = (unsigned char)(0x80 | n);
    else if (n <= 0xFFFF) {
        out[h++] = 0x80 | 126;
        out[h++] = (unsigned char)(n >> 8);
        out[h++] = (unsigned char)n;
    } else {
        out[h++] = 0x80 | 127;
        for (i = 0; i < 8; i++)
            out[h++] = (unsigned char)((unsigned long long)n >> (56 - 8 * i));
    }
    memcpy(out + h, key, 4);
    h += 4;
    for (i = 0; i < n; i++)
        out[h + i] = ((const unsigned char *)payload)[i] ^ key[i & 3];
    return h + n;
}

static void test_frames(void **st)
{
    tni_ws_rx rx;
    tni_ws_event ev;
    unsigned char buf[70000];
    size_t n, used;
    (void)st;
    memset(&rx, 0, sizeof rx);
    rx.max_message = 65536;

    /* RFC 6455 5.7: a masked "Hello" */
    n = frame(buf, 1, 1, "Hello", 5);
    assert_int_equal(tni_ws_parse(&rx, buf, n - 1, &used, &ev), TNI_WS_MORE);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_TEXT);
    assert_int_equal(used, n);
    assert_int_equal(ev.len, 5);
    assert_memory_equal(ev.data, "Hello", 5);

    /* fragments with a ping between them */
    n = frame(buf, 0, 1, "Hel", 3);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_MORE);
    assert_int_equal(used, n);
    n = frame(buf, 1, 9, "pp", 2);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_PING);
    assert_memory_equal(ev.data, "pp", 2);
    n = frame(buf, 1, 0, "lo", 2);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_TEXT);
    assert_int_equal(ev.len, 5);
    assert_memory_equal(ev.data, "Hello", 5);

    /* a 16-bit length */
    memset(buf + 1000, 'x', 300);
    n = frame(buf, 1, 2, buf + 1000, 300);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_BINARY);
    assert_int_equal(ev.len, 300);

    /* unmasked */
    buf[0] = 0x81; buf[1] = 0x01; buf[2] = 'a';
    assert_int_equal(tni_ws_parse(&rx, buf, 3, &used, &ev), TNI_WS_FAIL);
    assert_int_equal(ev.code, 1002);
    /* RSV1 set */
    n = frame(buf, 1, 1, "a", 1);
    buf[0] |= 0x40;
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_FAIL);
    assert_int_equal(ev.code, 1002);
    /* reserved opcodes */
    n = frame(buf, 1, 3, "a", 1);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_FAIL);
    n = frame(buf, 1, 0xB, "a", 1);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_FAIL);
    /* a declared 2^40 bytes fails from the 10 header bytes alone */
    buf[0] = 0x82; buf[1] = 0x80 | 127;
    memset(buf + 2, 0, 8);
    buf[4] = 1; /* 2^40 */
    assert_int_equal(tni_ws_parse(&rx, buf, 10, &used, &ev), TNI_WS_FAIL);
    assert_int_equal(ev.code, 1009);
    /* the top bit of a 64-bit length */
    buf[2] = 0x80;
    assert_int_equal(tni_ws_parse(&rx, buf, 10, &used, &ev), TNI_WS_FAIL);
    assert_int_equal(ev.code, 1002);
    /* just above the message bound */
    buf[0] = 0x82; buf[1] = 0x80 | 127;
    memset(buf + 2, 0, 8);
    buf[7] = 0x01; buf[8] = 0x00; buf[9] = 0x01; /* 65537 */
    assert_int_equal(tni_ws_parse(&rx, buf, 10, &used, &ev), TNI_WS_FAIL);
    assert_int_equal(ev.code, 1009);
    /* fragments that add up past the bound */
    memset(buf + 200, 'y', 1);
    {
        static unsigned char big[40000];
        memset(big, 'z', sizeof big);
        n = frame(buf, 0, 2, big, sizeof big);
        assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_MORE);
        n = frame(buf, 0, 0, big, sizeof big);
        assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_FAIL);
        assert_int_equal(ev.code, 1009);
        rx.frag_opcode = 0;
    }
    /* continuation without a start, a start inside a message */
    n = frame(buf, 1, 0, "a", 1);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_FAIL);
    assert_int_equal(ev.code, 1002);
    n = frame(buf, 0, 1, "a", 1);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_MORE);
    n = frame(buf, 1, 1, "b", 1);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_FAIL);
    assert_int_equal(ev.code, 1002);
    rx.frag_opcode = 0;
    /* control frames: fragmented or longer than 125 */
    n = frame(buf, 0, 9, "a", 1);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_FAIL);
    memset(buf + 1000, 'p', 126);
    n = frame(buf, 1, 9, buf + 1000, 126);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_FAIL);
    assert_int_equal(ev.code, 1002);
    /* bad UTF-8, whole and split across fragments (valid only when joined) */
    n = frame(buf, 1, 1, "\xed\xa0\x80", 3);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_FAIL);
    assert_int_equal(ev.code, 1007);
    n = frame(buf, 0, 1, "\xce", 1);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_MORE);
    n = frame(buf, 1, 0, "\xba", 1);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_TEXT);
    assert_memory_equal(ev.data, "\xce\xba", 2);
    /* close: with a code, with none, with one byte, with an invalid code */
    n = frame(buf, 1, 8, "\x03\xe8" "bye", 5);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_CLOSE);
    assert_int_equal(ev.code, 1000);
    n = frame(buf, 1, 8, "", 0);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_CLOSE);
    assert_int_equal(ev.code, 0);
    n = frame(buf, 1, 8, "\x03", 1);
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_FAIL);
    n = frame(buf, 1, 8, "\x03\xed", 2); /* 1005 may not be sent */
    assert_int_equal(tni_ws_parse(&rx, buf, n, &used, &ev), TNI_WS_FAIL);
    assert_int_equal(ev.code, 1002);
    tni_ws_rx_free(&rx);
}

static void test_header(void **st)
{
    unsigned char h[10];
    (void)st;
    assert_int_equal(tni_ws_header(h, 1, 5), 2);
    assert_int_equal(h[0], 0x81);
    assert_int_equal(h[1], 5);
    assert_int_equal(tni_ws_header(h, 2, 300), 4);
    assert_int_equal(h[1], 126);
    assert_int_equal(h[2] << 8 | h[3], 300);
    assert_int_equal(tni_ws_header(h, 1, 70000), 10);
    assert_int_equal(h[1], 127);
    assert_int_equal(h[7] << 16 | h[8] << 8 | h[9], 70000);
}

/* two Origin headers: 400, whichever of them is allowed (with one, the check would see only one) */
static void test_two_origins(void **st)
{
    char resp[1024], why[256];
    const char *req = "GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                      "Sec-WebSocket-Key: AAAAAAAAAAAAAAAAAAAAAA==\r\nSec-WebSocket-Version: 13\r\n"
                      "Origin: http://evil.example\r\norigin: http://localhost\r\n\r\n";
    (void)st;
    assert_int_equal(tni_http_handshake(req, strlen(req), no_origins, 0, resp, sizeof resp, why,
                                        sizeof why), 400);
    assert_string_equal(why, "repeated Origin");
    assert_non_null(strstr(resp, "HTTP/1.1 400 "));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_handshake), cmocka_unit_test(test_origin),
        cmocka_unit_test(test_head_length), cmocka_unit_test(test_frames),
        cmocka_unit_test(test_header), cmocka_unit_test(test_two_origins),
    };
    return cmocka_run_group_tests_name("bridge_ws", tests, NULL, NULL);
}
