/* The bridge's Origin check (bridge/http.c) on the edge cases a prefix or byte-wise match gets
 * wrong. An origin is RFC 6454's serialisation, scheme "://" host [":" port]: scheme and host
 * compare ignoring case, the port as a number (absent = the scheme's default), and anything else
 * (userinfo, a path, a port over 65535) is refused. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "../bridge/internal.h" /* and tentou/bridge.h */

static const char *const foxglove[] = {"https://app.foxglove.dev"};

static int allowed(const char *origin)
{
    return tni_origin_allowed(origin, strlen(origin), foxglove, 1);
}

static void test_configured_origin(void **st)
{
    (void)st;
    assert_true(allowed("https://app.foxglove.dev"));
    /* the allowed origin as a prefix of a longer host, or of something after it */
    assert_false(allowed("https://app.foxglove.dev.evil.com"));
    assert_false(allowed("https://app.foxglove.devil.com"));
    assert_false(allowed("https://app.foxglove.dev/"));
    assert_false(allowed("https://app.foxglove.dev@evil.com"));
    /* a suffix match either */
    assert_false(allowed("https://evil-app.foxglove.dev"));
    assert_false(allowed("https://foxglove.dev"));
    /* the scheme and the port are part of the origin */
    assert_false(allowed("http://app.foxglove.dev"));
    assert_false(allowed("https://app.foxglove.dev:8443"));
    assert_false(allowed("wss://app.foxglove.dev"));
    /* ...but the default port written out is the same origin (RFC 6454 section 4) */
    assert_true(allowed("https://app.foxglove.dev:443"));
    /* scheme and host ignore case (RFC 3986 6.2.2.1) */
    assert_true(allowed("HTTPS://App.FoxGlove.DEV"));
    assert_true(allowed("https://APP.FOXGLOVE.DEV"));
    /* a port of six digits, or over 65535, is no port */
    assert_false(allowed("https://app.foxglove.dev:000443"));
    assert_false(allowed("https://app.foxglove.dev:65536"));
    assert_false(allowed("https://app.foxglove.dev:"));
    /* userinfo before the host */
    assert_false(allowed("https://user@app.foxglove.dev"));
    assert_false(allowed("https://user:pw@app.foxglove.dev"));
    /* the length given is what counts, not a terminator further on */
    assert_false(tni_origin_allowed("https://app.foxglove.de", 23, foxglove, 1));
    assert_false(tni_origin_allowed("https://app.foxglove.devX", 25, foxglove, 1));
    assert_true(tni_origin_allowed("https://app.foxglove.devX", 24, foxglove, 1));
}

static void test_configured_with_port(void **st)
{
    static const char *const dev[] = {"http://Example.org:8080", "not an origin", NULL};
    (void)st;
    assert_true(tni_origin_allowed("http://example.org:8080", 23, dev, 3));
    assert_false(tni_origin_allowed("http://example.org", 18, dev, 3));
    assert_false(tni_origin_allowed("http://example.org:80800", 24, dev, 3));
    assert_false(tni_origin_allowed("http://example.org:808", 22, dev, 3));
    assert_false(tni_origin_allowed("not an origin", 13, dev, 3)); /* a malformed entry matches nothing */
}

static void test_loopback(void **st)
{
    (void)st;
    assert_true(tni_origin_allowed("http://localhost", 16, NULL, 0));
    assert_true(tni_origin_allowed("http://LOCALHOST:3000", 21, NULL, 0));
    assert_true(tni_origin_allowed("http://127.0.0.1:65535", 22, NULL, 0));
    assert_true(tni_origin_allowed("http://[::1]:8080", 17, NULL, 0));
    assert_false(tni_origin_allowed("http://localhost:123456", 23, NULL, 0));
    assert_false(tni_origin_allowed("http://localhost:65536", 22, NULL, 0));
    assert_false(tni_origin_allowed("http://localhost:0", 18, NULL, 0));
    assert_false(tni_origin_allowed("http://localhost.evil.example", 29, NULL, 0));
    assert_false(tni_origin_allowed("http://127.0.0.1.evil.example", 29, NULL, 0));
    assert_false(tni_origin_allowed("http://user@localhost", 21, NULL, 0));
    assert_false(tni_origin_allowed("http://evil.example@localhost", 29, NULL, 0));
    assert_false(tni_origin_allowed("http://localhost@evil.example", 29, NULL, 0));
    assert_false(tni_origin_allowed("http://[::1", 11, NULL, 0));
    assert_false(tni_origin_allowed("http://[::2]", 12, NULL, 0));
    assert_false(tni_origin_allowed("https://localhost", 17, NULL, 0));
    assert_false(tni_origin_allowed("null", 4, NULL, 0));
    assert_false(tni_origin_allowed("", 0, NULL, 0));
    assert_false(tni_origin_allowed("http://", 7, NULL, 0));
}

/* the handshake refuses what the check refuses, and only that */
static void test_handshake_uses_it(void **st)
{
    static const char *const head = "GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\n"
                                    "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                                    "Sec-WebSocket-Version: 13\r\nOrigin: ";
    static const char *const cases[][2] = {
        {"https://app.foxglove.dev", "101"},         {"https://app.foxglove.dev.evil.com", "403"},
        {"https://App.Foxglove.Dev:443", "101"},     {"https://app.foxglove.dev:444", "403"},
        {"https://u@app.foxglove.dev", "403"},       {"http://localhost:99999", "403"},
    };
    size_t i;
    (void)st;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char req[512], resp[512], why[256];
        int n = snprintf(req, sizeof req, "%s%s\r\n\r\n", head, cases[i][0]);
        int status = tni_http_handshake(req, (size_t)n, foxglove, 1, resp, sizeof resp, why, sizeof why);
        assert_int_equal(status, atoi(cases[i][1]));
    }
}

/* a configured entry that is not an origin is refused when the bridge is made, not ignored */
static void test_bad_configured_origin(void **st)
{
    static const char *const bad[][1] = {{"https://app.foxglove.dev/"}, {"app.foxglove.dev"},
                                          {"https://u@app.foxglove.dev"}, {"*"}};
    static const char *const good[] = {"https://app.foxglove.dev", "http://[::1]:8080"};
    tn_bridge_config cfg = tn_bridge_config_default();
    tn_bridge *b;
    tn_error err;
    size_t i;
    (void)st;
    cfg.port = 0;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        cfg.allow_origins = bad[i];
        cfg.nallow_origins = 1;
        assert_null(tn_bridge_new(&cfg, &err));
        assert_non_null(strstr(err.message, bad[i][0]));
    }
    cfg.allow_origins = good;
    cfg.nallow_origins = 2;
    b = tn_bridge_new(&cfg, &err);
    assert_non_null(b);
    tn_bridge_free(b);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_configured_origin),
        cmocka_unit_test(test_configured_with_port),
        cmocka_unit_test(test_loopback),
        cmocka_unit_test(test_handshake_uses_it),
        cmocka_unit_test(test_bad_configured_origin),
    };
    return cmocka_run_group_tests_name("bridge_origin", tests, NULL, NULL);
}
