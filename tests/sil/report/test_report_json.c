/*
 * test_report_json.c - the JSON writer: string escaping, UTF-8 repair,
 * numbers that round-trip, null for non-finite values, layout and misuse.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "report/json.h"
#include "report/numfmt.h"

static void assert_quoted(const char *in, const char *expected)
{
	struct strbuf b = STRBUF_INIT;

	json_quote(&b, in);
	assert_false(b.failed);
	assert_string_equal(b.data, expected);
	strbuf_free(&b);
}

static void test_quote_specials(void **state)
{
	(void)state;
	assert_quoted("", "\"\"");
	assert_quoted("plain", "\"plain\"");
	assert_quoted("a\"b", "\"a\\\"b\"");
	assert_quoted("C:\\dir\\", "\"C:\\\\dir\\\\\"");
	assert_quoted("\b\f\n\r\t", "\"\\b\\f\\n\\r\\t\"");
	assert_quoted("\x01x\x1f", "\"\\u0001x\\u001f\"");
	/* DEL and '/' need no escape. */
	assert_quoted("\x7f/", "\"\x7f/\"");
}

static void test_quote_utf8(void **state)
{
	(void)state;
	/* Valid two-, three- and four-byte sequences pass through. */
	assert_quoted("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80",
		      "\"caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\"");
	/* A stray byte, an overlong '/', a surrogate, a cut sequence. */
	assert_quoted("a\xffz", "\"a\\ufffdz\"");
	assert_quoted("\xc0\xaf", "\"\\ufffd\\ufffd\"");
	assert_quoted("\xed\xa0\x80", "\"\\ufffd\\ufffd\\ufffd\"");
	assert_quoted("\xe2\x82", "\"\\ufffd\\ufffd\"");
	/* Above U+10FFFF. */
	assert_quoted("\xf4\x90\x80\x80", "\"\\ufffd\\ufffd\\ufffd\\ufffd\"");
}

static void assert_number(double v, const char *expected)
{
	struct strbuf b = STRBUF_INIT;
	struct json_writer w;

	json_init(&w, &b);
	json_number(&w, v);
	assert_int_equal(json_finish(&w), 0);
	assert_string_equal(b.data, expected);
	strbuf_free(&b);
}

static void test_numbers(void **state)
{
	(void)state;
	assert_number(NAN, "null\n");
	assert_number(INFINITY, "null\n");
	assert_number(-INFINITY, "null\n");
	assert_number(0.1, "0.1\n");
	assert_number(3600, "3600\n");
	assert_number(-0.0, "-0\n");
	assert_number(1.0 / 3.0, "0.3333333333333333\n");
	assert_number(0.1 + 0.2, "0.30000000000000004\n");
	assert_number(1e300, "1e+300\n");
	assert_number(5e-324, "4.94065645841247e-324\n");
}

/* Many bit patterns: every finite double must read back exactly. */
static void test_round_trip(void **state)
{
	uint64_t x = 0x9e3779b97f4a7c15u;
	char buf[NUMFMT_MAX];
	int i, finite = 0;

	(void)state;
	for (i = 0; i < 20000; i++) {
		double v;

		x ^= x << 13;
		x ^= x >> 7;
		x ^= x << 17;
		memcpy(&v, &x, sizeof(v));
		if (!isfinite(v)) {
			assert_false(numfmt_double(buf, v));
			assert_string_equal(buf, "");
			continue;
		}
		finite++;
		assert_true(numfmt_double(buf, v));
		assert_true(strtod(buf, NULL) == v);
	}
	assert_true(finite > 19000);
}

static void test_layout(void **state)
{
	struct strbuf b = STRBUF_INIT;
	struct json_writer w;

	(void)state;
	json_init(&w, &b);
	json_begin_object(&w, false);
	json_key(&w, "s");
	json_string(&w, NULL);
	json_key(&w, "n");
	json_uint(&w, UINT64_MAX);
	json_key(&w, "empty");
	json_begin_object(&w, false);
	json_end_object(&w);
	json_key(&w, "list");
	json_begin_array(&w, false);
	json_bool(&w, true);
	json_begin_object(&w, true);
	json_key(&w, "a");
	json_begin_array(&w, false); /* made compact by its parent */
	json_null(&w);
	json_number(&w, 2.5);
	json_end_array(&w);
	json_key(&w, "b");
	json_bool(&w, false);
	json_end_object(&w);
	json_end_array(&w);
	json_key(&w, "none");
	json_begin_array(&w, true);
	json_end_array(&w);
	json_end_object(&w);
	assert_int_equal(json_finish(&w), 0);
	assert_string_equal(b.data,
			    "{\n"
			    "  \"s\": null,\n"
			    "  \"n\": 18446744073709551615,\n"
			    "  \"empty\": {},\n"
			    "  \"list\": [\n"
			    "    true,\n"
			    "    {\"a\": [null, 2.5], \"b\": false}\n"
			    "  ],\n"
			    "  \"none\": []\n"
			    "}\n");
	strbuf_free(&b);
}

/* Each misuse must make json_finish() fail. */
static void test_misuse(void **state)
{
	struct strbuf b = STRBUF_INIT;
	struct json_writer w;
	int i;

	(void)state;
	/* A member without its key. */
	json_init(&w, &b);
	json_begin_object(&w, false);
	json_bool(&w, true);
	json_end_object(&w);
	assert_int_equal(json_finish(&w), -1);

	/* A key with no value. */
	json_init(&w, &b);
	json_begin_object(&w, false);
	json_key(&w, "k");
	json_end_object(&w);
	assert_int_equal(json_finish(&w), -1);

	/* A key in an array. */
	json_init(&w, &b);
	json_begin_array(&w, false);
	json_key(&w, "k");
	json_end_array(&w);
	assert_int_equal(json_finish(&w), -1);

	/* Unbalanced, or the wrong closer. */
	json_init(&w, &b);
	json_begin_array(&w, false);
	assert_int_equal(json_finish(&w), -1);
	json_init(&w, &b);
	json_begin_array(&w, false);
	json_end_object(&w);
	assert_int_equal(json_finish(&w), -1);

	/* Two top-level values; no value at all. */
	json_init(&w, &b);
	json_null(&w);
	json_null(&w);
	assert_int_equal(json_finish(&w), -1);
	json_init(&w, &b);
	assert_int_equal(json_finish(&w), -1);

	/* Deeper than JSON_MAX_DEPTH. */
	json_init(&w, &b);
	for (i = 0; i <= JSON_MAX_DEPTH; i++)
		json_begin_array(&w, true);
	for (i = 0; i <= JSON_MAX_DEPTH; i++)
		json_end_array(&w);
	assert_int_equal(json_finish(&w), -1);

	/* Exactly JSON_MAX_DEPTH is fine. */
	json_init(&w, &b);
	for (i = 0; i < JSON_MAX_DEPTH; i++)
		json_begin_array(&w, true);
	for (i = 0; i < JSON_MAX_DEPTH; i++)
		json_end_array(&w);
	assert_int_equal(json_finish(&w), 0);
	strbuf_free(&b);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_quote_specials),
		cmocka_unit_test(test_quote_utf8),
		cmocka_unit_test(test_numbers),
		cmocka_unit_test(test_round_trip),
		cmocka_unit_test(test_layout),
		cmocka_unit_test(test_misuse),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
