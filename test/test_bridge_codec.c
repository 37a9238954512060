/* The bridge's codecs against published vectors: SHA-1 (RFC 3174), base64 (RFC 4648), the
 * WebSocket accept key (RFC 6455 1.3), UTF-8 (RFC 3629 edge cases), CBOR (RFC 8949 appendix A),
 * and the JSON reader and writer. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../bridge/internal.h"

static void hex(const unsigned char *d, size_t n, char *out)
{
    size_t i;
    for (i = 0; i < n; i++)
        sprintf(out + 2 * i, "%02x", d[i]);
}

static void test_sha1(void **st)
{
    unsigned char d[20];
    char h[41];
    char *big;
    (void)st;
    tni_sha1("abc", 3, d);
    hex(d, 20, h);
    assert_string_equal(h, "a9993e364706816aba3e25717850c26c9cd0d89d");
    tni_sha1("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq", 56, d);
    hex(d, 20, h);
    assert_string_equal(h, "84983e441c3bd26ebaae4aa1f95129e5e54670f1");
    big = malloc(1000000);
    assert_non_null(big);
    memset(big, 'a', 1000000);
    tni_sha1(big, 1000000, d);
    hex(d, 20, h);
    assert_string_equal(h, "34aa973cd4c4daa4f61eeb2bdbad27316534016f");
    {
        size_t i;
        for (i = 0; i < 80; i++)
            memcpy(big + 8 * i, "01234567", 8);
        tni_sha1(big, 640, d);
        hex(d, 20, h);
        assert_string_equal(h, "dea356a2cddd90c7a7ecedc5ebb563934f460452");
    }
    free(big);
    tni_sha1("", 0, d);
    hex(d, 20, h);
    assert_string_equal(h, "da39a3ee5e6b4b0d3255bfef95601890afd80709");
}

static void test_base64(void **st)
{
    static const char *plain[] = {"", "f", "fo", "foo", "foob", "fooba", "foobar"};
    static const char *coded[] = {"", "Zg==", "Zm8=", "Zm9v", "Zm9vYg==", "Zm9vYmE=", "Zm9vYmFy"};
    char out[32];
    unsigned char raw[32];
    size_t i;
    (void)st;
    for (i = 0; i < 7; i++) {
        long n;
        tni_base64_encode((const unsigned char *)plain[i], strlen(plain[i]), out);
        assert_string_equal(out, coded[i]);
        n = tni_base64_decode(coded[i], strlen(coded[i]), raw, sizeof raw);
        assert_int_equal(n, (long)strlen(plain[i]));
        assert_memory_equal(raw, plain[i], (size_t)n);
    }
    assert_int_equal(tni_base64_decode("Zg=", 3, raw, sizeof raw), -1);
    assert_int_equal(tni_base64_decode("Z===", 4, raw, sizeof raw), -1);
    assert_int_equal(tni_base64_decode("Zg=a", 4, raw, sizeof raw), -1);
    assert_int_equal(tni_base64_decode("Zm9v!A==", 8, raw, sizeof raw), -1);
    assert_int_equal(tni_base64_decode("Zm9vYmFy", 8, raw, 5), -1); /* the cap holds */
}

static void test_accept_key(void **st)
{
    char acc[29];
    (void)st;
    tni_ws_accept_key("dGhlIHNhbXBsZSBub25jZQ==", 24, acc);
    assert_string_equal(acc, "s3pPLMBiTxaQ9kYGzzhZRbK+xOo=");
}

static void test_utf8(void **st)
{
    (void)st;
    assert_true(tni_utf8_valid((const unsigned char *)"plain ascii", 11));
    assert_true(tni_utf8_valid((const unsigned char *)"\xce\xba\xe1\xbd\xb9\xcf\x83", 7));
    assert_true(tni_utf8_valid((const unsigned char *)"\xf4\x8f\xbf\xbf", 4));  /* U+10FFFF */
    assert_true(tni_utf8_valid((const unsigned char *)"\xef\xbf\xbf", 3));      /* U+FFFF */
    assert_false(tni_utf8_valid((const unsigned char *)"\xf4\x90\x80\x80", 4)); /* > U+10FFFF */
    assert_false(tni_utf8_valid((const unsigned char *)"\xc0\xaf", 2));         /* overlong / */
    assert_false(tni_utf8_valid((const unsigned char *)"\xe0\x80\xaf", 3));     /* overlong */
    assert_false(tni_utf8_valid((const unsigned char *)"\xf0\x80\x80\xaf", 4)); /* overlong */
    assert_false(tni_utf8_valid((const unsigned char *)"\xed\xa0\x80", 3));     /* surrogate */
    assert_false(tni_utf8_valid((const unsigned char *)"\xed\xbf\xbf", 3));     /* surrogate */
    assert_false(tni_utf8_valid((const unsigned char *)"\x80", 1));             /* lone cont. */
    assert_false(tni_utf8_valid((const unsigned char *)"\xce", 1));             /* truncated */
    assert_false(tni_utf8_valid((const unsigned char *)"\xce\x41", 2));
    assert_false(tni_utf8_valid((const unsigned char *)"\xff", 1));
    /* each boundary of RFC 3629's table 3: the shortest form only, surrogates excluded */
    assert_true(tni_utf8_valid((const unsigned char *)"\xc2\x80", 2));         /* U+0080 */
    assert_false(tni_utf8_valid((const unsigned char *)"\xc1\xbf", 2));        /* overlong U+007F */
    assert_true(tni_utf8_valid((const unsigned char *)"\xe0\xa0\x80", 3));     /* U+0800 */
    assert_false(tni_utf8_valid((const unsigned char *)"\xe0\x9f\xbf", 3));    /* overlong U+07FF */
    assert_false(tni_utf8_valid((const unsigned char *)"\xe0\x82\x80", 3));    /* overlong U+0080 */
    assert_true(tni_utf8_valid((const unsigned char *)"\xf0\x90\x80\x80", 4)); /* U+10000 */
    assert_false(tni_utf8_valid((const unsigned char *)"\xf0\x8f\xbf\xbf", 4)); /* overlong U+FFFF */
    assert_true(tni_utf8_valid((const unsigned char *)"\xed\x9f\xbf", 3));     /* U+D7FF */
    assert_true(tni_utf8_valid((const unsigned char *)"\xee\x80\x80", 3));     /* U+E000 */
}

static void expect_cbor(tn_bytes *b, const char *want_hex)
{
    char h[256];
    assert_false(b->failed);
    hex(b->data, b->len, h);
    assert_string_equal(h, want_hex);
    b->len = 0;
}

static void test_cbor(void **st)
{
    tn_bytes b = {0};
    static const unsigned char raw4[4] = {1, 2, 3, 4};
    (void)st;
    /* RFC 8949 appendix A */
    tni_cbor_uint(&b, 0); expect_cbor(&b, "00");
    tni_cbor_uint(&b, 23); expect_cbor(&b, "17");
    tni_cbor_uint(&b, 24); expect_cbor(&b, "1818");
    tni_cbor_uint(&b, 1000); expect_cbor(&b, "1903e8");
    tni_cbor_uint(&b, 1000000); expect_cbor(&b, "1a000f4240");
    tni_cbor_uint(&b, 1000000000000ULL); expect_cbor(&b, "1b000000e8d4a51000");
    tni_cbor_int(&b, -1); expect_cbor(&b, "20");
    tni_cbor_int(&b, -1000); expect_cbor(&b, "3903e7");
    tni_cbor_f64(&b, 1.1); expect_cbor(&b, "fb3ff199999999999a");
    tni_cbor_f64(&b, -4.1); expect_cbor(&b, "fbc010666666666666");
    tni_cbor_bool(&b, 0); expect_cbor(&b, "f4");
    tni_cbor_bool(&b, 1); expect_cbor(&b, "f5");
    tni_cbor_null(&b); expect_cbor(&b, "f6");
    tni_cbor_bytes(&b, raw4, 4); expect_cbor(&b, "4401020304");
    tni_cbor_text(&b, "IETF", 4); expect_cbor(&b, "6449455446");
    tni_cbor_array(&b, 3); tni_cbor_uint(&b, 1); tni_cbor_uint(&b, 2); tni_cbor_uint(&b, 3);
    expect_cbor(&b, "83010203");
    tni_cbor_map(&b, 2); tni_cbor_text(&b, "a", 1); tni_cbor_uint(&b, 1);
    tni_cbor_text(&b, "b", 1); tni_cbor_array(&b, 2); tni_cbor_uint(&b, 2); tni_cbor_uint(&b, 3);
    expect_cbor(&b, "a26161016162820203");
    tn_bytes_free(&b);
}

static void test_json_read(void **st)
{
    tn_json_doc doc;
    tn_error err;
    const char *text =
        " {\"op\": \"publish\", \"n\": [0, -1.5e2, 3], \"s\": \"a\\\"b\\u00e9\\ud83d\\ude00\","
        " \"t\": true, \"z\": null, \"o\": {}} ";
    const tn_json *v;
    double x;
    (void)st;
    assert_int_equal(tn_json_parse(&doc, text, strlen(text), 32, &err), TN_OK);
    assert_int_equal(doc.root->type, TN_JSON_OBJECT);
    assert_int_equal(doc.root->len, 6);
    assert_string_equal(tn_json_string(tn_json_get(doc.root, "op")), "publish");
    v = tn_json_get(doc.root, "n");
    assert_int_equal(v->len, 3);
    assert_true(tn_json_number(tn_json_at(v, 0), &x));
    assert_true(x == 0.0 && tn_json_at(v, 0)->is_int);
    assert_true(tn_json_number(tn_json_at(v, 1), &x));
    assert_true(x == -150.0 && !tn_json_at(v, 1)->is_int);
    assert_null(tn_json_at(v, 3));
    assert_string_equal(tn_json_string(tn_json_get(doc.root, "s")),
                        "a\"b\xc3\xa9\xf0\x9f\x98\x80");
    assert_int_equal(tn_json_get(doc.root, "t")->type, TN_JSON_BOOL);
    assert_int_equal(tn_json_get(doc.root, "z")->type, TN_JSON_NULL);
    assert_null(tn_json_get(doc.root, "missing"));
    tn_json_doc_free(&doc);
}

static void test_json_reject(void **st)
{
    static const char *bad[] = {
        "", "{", "[1,]", "{\"a\" 1}", "{\"a\":1,}", "01", "1.", ".5", "-", "1e", "tru", "nul",
        "\"abc", "\"a\\x\"", "\"\\ud800\"", "\"\\udc00\"", "\"\\u0000\"", "\"a\tb\"", "[1] 2",
        "{\"a\":NaN}", "Infinity", "[1e999]", "'single'",
    };
    char deep[100];
    tn_json_doc doc;
    tn_error err;
    size_t i;
    (void)st;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        tn_error_clear(&err);
        assert_int_not_equal(tn_json_parse(&doc, bad[i], strlen(bad[i]), 32, &err), TN_OK);
        assert_null(doc.root);
        assert_int_equal(err.code, TN_ERR_PARSE);
    }
    /* depth: 32 nested arrays pass at the bound, 33 fail */
    memset(deep, '[', 32);
    memset(deep + 32, ']', 32);
    assert_int_equal(tn_json_parse(&doc, deep, 64, 32, &err), TN_OK);
    tn_json_doc_free(&doc);
    memset(deep, '[', 33);
    memset(deep + 33, ']', 33);
    assert_int_not_equal(tn_json_parse(&doc, deep, 66, 32, &err), TN_OK);
}

static void test_json_write(void **st)
{
    tn_jw w;
    char buf[40];
    tn_json_doc doc;
    tn_error err;
    const double samples[] = {0.1, 1.0 / 3.0, 0.5999999352289561, 1.6242599753854424e-06,
                              -2.5e-300, 1e21, 123456789012345678.0};
    size_t i;
    (void)st;
    tn_jw_init(&w);
    tn_jw_object_begin(&w);
    tn_jw_key(&w, "a");
    tn_jw_array_begin(&w);
    tn_jw_double(&w, 0.0);
    tn_jw_double(&w, 1.0);
    tn_jw_double(&w, -0.5);
    tn_jw_double(&w, NAN);
    tn_jw_int(&w, 42);
    tn_jw_array_end(&w);
    tn_jw_key(&w, "s\"");
    tn_jw_string(&w, "q\"\\\n\x01\xc3\xa9");
    tn_jw_key(&w, "b");
    tn_jw_bool(&w, 1);
    tn_jw_object_end(&w);
    assert_false(w.failed);
    assert_true(w.nonfinite);
    assert_string_equal((const char *)w.out.data,
                        "{\"a\":[0.0,1.0,-0.5,null,42],\"s\\\"\":\"q\\\"\\\\\\u000a\\u0001\xc3\xa9\","
                        "\"b\":true}");
    /* the output parses back, and echoed values keep their JSON type */
    assert_int_equal(tn_json_parse(&doc, (const char *)w.out.data, w.out.len, 32, &err), TN_OK);
    tn_jw_reset(&w);
    tn_jw_value(&w, doc.root);
    assert_string_equal((const char *)w.out.data,
                        "{\"a\":[0.0,1.0,-0.5,null,42],\"s\\\"\":\"q\\\"\\\\\\u000a\\u0001\xc3\xa9\","
                        "\"b\":true}");
    tn_json_doc_free(&doc);
    tn_jw_free(&w);
    /* shortest round trip */
    for (i = 0; i < sizeof samples / sizeof samples[0]; i++) {
        tn_json_format_double(buf, samples[i]);
        assert_true(strtod(buf, NULL) == samples[i]);
        assert_non_null(strpbrk(buf, ".e"));
    }
    tn_json_format_double(buf, 0.1);
    assert_string_equal(buf, "0.1");
    tn_json_format_double(buf, 0.5999999352289561);
    assert_string_equal(buf, "0.5999999352289561");
    tn_json_format_double(buf, 1e21);
    assert_string_equal(buf, "1e+21");
}

static void test_msg(void **st)
{
    tn_msg m;
    char h[256];
    (void)st;
    /* rosgraph_msgs/Clock at 0.72 s in its three encodings: the ROS 1 serialization (secs and
     * nsecs as little-endian uint32), rosbridge v2's JSON, and CBOR (RFC 8949) */
    tn_msg_init(&m);
    tn_msg_struct_begin(&m, NULL);
    tn_msg_time(&m, "clock", 0.72);
    tn_msg_struct_end(&m);
    assert_false(m.failed);
    hex(m.raw.data, m.raw.len, h);
    assert_string_equal(h, "000000000054ea2a");
    assert_string_equal((const char *)m.json.out.data, "{\"clock\":{\"secs\":0,\"nsecs\":720000000}}");
    hex(m.cbor.data, m.cbor.len, h);
    /* {"clock": {"secs": 0, "nsecs": 720000000}} */
    assert_string_equal(h, "a165636c6f636ba264736563730065"
                           "6e736563731a2aea5400");
    /* an array of strings and floats: counts in ROS 1, minimal heads in CBOR */
    tn_msg_reset(&m);
    tn_msg_struct_begin(&m, NULL);
    tn_msg_array_begin(&m, "name");
    tn_msg_string(&m, NULL, "ab");
    tn_msg_array_end(&m);
    tn_msg_array_begin(&m, "p");
    tn_msg_f64(&m, NULL, 1.0);
    tn_msg_f64(&m, NULL, 0.0);
    tn_msg_array_end(&m);
    tn_msg_struct_end(&m);
    assert_false(m.failed);
    assert_int_equal(m.depth, 0);
    hex(m.raw.data, m.raw.len, h);
    assert_string_equal(h, "0100000002000000616202000000000000000000f03f0000000000000000");
    hex(m.cbor.data, m.cbor.len, h);
    assert_string_equal(h, "a2646e616d6581626162617082fb3ff0000000000000fb0000000000000000");
    assert_string_equal((const char *)m.json.out.data, "{\"name\":[\"ab\"],\"p\":[1.0,0.0]}");
    tn_msg_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sha1),       cmocka_unit_test(test_base64),
        cmocka_unit_test(test_accept_key), cmocka_unit_test(test_utf8),
        cmocka_unit_test(test_cbor),       cmocka_unit_test(test_json_read),
        cmocka_unit_test(test_json_reject), cmocka_unit_test(test_json_write),
        cmocka_unit_test(test_msg),
    };
    return cmocka_run_group_tests_name("bridge_codec", tests, NULL, NULL);
}
