/*
 * yaml_file.c - the file is read whole first, so that a missing or
 * unreadable file is told apart from bad YAML, and a reader error (bad
 * UTF-8, a control character) can be given a line and column from its byte
 * offset.
 */
#include "yaml_file.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scenario_error.h"

static int read_whole_file(const char *path, unsigned char **out,
			   size_t *out_len, struct scenario_error *err)
{
	struct scenario_src nowhere = { 0, 0 };
	unsigned char *buf = NULL;
	size_t len = 0;
	FILE *f;
	int ret = -1;

	errno = 0;
	f = fopen(path, "rb");
	if (!f)
		return scenario_error_set(err, path, nowhere,
					  "cannot open the file: %s",
					  strerror(errno ? errno : ENOENT));

	/* One byte more than allowed, to tell "too large" from "just fits". */
	buf = malloc(YAML_FILE_MAX_BYTES + 1);
	if (!buf) {
		scenario_error_set(err, path, nowhere, "out of memory");
		goto out;
	}
	errno = 0;
	len = fread(buf, 1, YAML_FILE_MAX_BYTES + 1, f);
	if (ferror(f)) {
		scenario_error_set(err, path, nowhere,
				   "cannot read the file: %s",
				   strerror(errno ? errno : EIO));
		goto out;
	}
	if (len > YAML_FILE_MAX_BYTES) {
		scenario_error_set(err, path, nowhere,
				   "the file is larger than %d bytes",
				   YAML_FILE_MAX_BYTES);
		goto out;
	}
	*out = buf;
	*out_len = len;
	buf = NULL;
	ret = 0;
out:
	free(buf);
	fclose(f);
	return ret;
}

/* Line and column (from 1) of byte offset in text. */
static struct scenario_src src_of_offset(const unsigned char *text, size_t len,
					 size_t offset)
{
	struct scenario_src src = { 1, 1 };
	size_t i;

	for (i = 0; i < offset && i < len; i++) {
		if (text[i] == '\n') {
			src.line++;
			src.column = 1;
		} else if ((text[i] & 0xc0) != 0x80) {
			/* count characters, not UTF-8 continuation bytes */
			src.column++;
		}
	}
	return src;
}

static struct scenario_src src_of_mark(yaml_mark_t mark)
{
	struct scenario_src src = { (int)mark.line + 1, (int)mark.column + 1 };

	return src;
}

static int parser_error(const yaml_parser_t *parser, const char *path,
			const unsigned char *text, size_t len,
			struct scenario_error *err)
{
	const char *problem = parser->problem ? parser->problem : "unknown";

	switch (parser->error) {
	case YAML_MEMORY_ERROR:
		return scenario_error_set(err, path,
					  src_of_offset(text, len, 0),
					  "out of memory while parsing");
	case YAML_READER_ERROR:
		return scenario_error_set(err, path,
					  src_of_offset(text, len,
							parser->problem_offset),
					  "not readable as YAML text: %s",
					  problem);
	default:
		break;
	}
	if (parser->context)
		return scenario_error_set(err, path,
					  src_of_mark(parser->problem_mark),
					  "YAML syntax error: %s (%s at line %d)",
					  problem, parser->context,
					  (int)parser->context_mark.line + 1);
	return scenario_error_set(err, path, src_of_mark(parser->problem_mark),
				  "YAML syntax error: %s", problem);
}

int yaml_file_load(const char *path, yaml_document_t *doc,
		   struct scenario_error *err)
{
	unsigned char *text = NULL;
	size_t len = 0;
	int ret;

	memset(doc, 0, sizeof(*doc));
	if (read_whole_file(path, &text, &len, err))
		return -1;
	ret = yaml_text_load(path, text, len, doc, err);
	free(text);
	return ret;
}

int yaml_text_load(const char *path, const unsigned char *text, size_t len,
		   yaml_document_t *doc, struct scenario_error *err)
{
	yaml_parser_t parser;
	yaml_document_t extra;
	yaml_node_t *extra_root;
	int ret = -1;

	memset(doc, 0, sizeof(*doc));
	if (!yaml_parser_initialize(&parser))
		return scenario_error_set(err, path,
					  src_of_offset(text, len, 0),
					  "out of memory");
	yaml_parser_set_input_string(&parser, text, len);
	if (!yaml_parser_load(&parser, doc)) {
		parser_error(&parser, path, text, len, err);
		goto out_parser;
	}
	if (!yaml_document_get_root_node(doc)) {
		scenario_error_set(err, path, src_of_offset(text, len, 0),
				   "the file holds no YAML document: it is "
				   "empty or only comments");
		goto out_doc;
	}

	/* A second document would be silently ignored: refuse it. */
	if (!yaml_parser_load(&parser, &extra)) {
		parser_error(&parser, path, text, len, err);
		goto out_doc;
	}
	extra_root = yaml_document_get_root_node(&extra);
	if (extra_root) {
		scenario_error_set(err, path,
				   src_of_mark(extra_root->start_mark),
				   "a second YAML document: a scenario file "
				   "holds exactly one");
		yaml_document_delete(&extra);
		goto out_doc;
	}
	yaml_document_delete(&extra);
	ret = 0;
	goto out_parser;

out_doc:
	yaml_document_delete(doc);
	memset(doc, 0, sizeof(*doc));
out_parser:
	yaml_parser_delete(&parser);
	return ret;
}
