/*
 * yaml_file.h - read one YAML file into a libyaml document (internal to
 * sil/scenario).
 */
#ifndef SIL_SCENARIO_YAML_FILE_H
#define SIL_SCENARIO_YAML_FILE_H

#include <yaml.h>

#include "scenario/scenario.h"

/* Larger scenario files are refused: a scenario is a page of text. */
#define YAML_FILE_MAX_BYTES (1024 * 1024)

/*
 * Read the file at path and parse its single YAML document into *doc.
 * Returns 0 with *doc holding a root node (caller frees it with
 * yaml_document_delete()), or -1 with *err filled and nothing to free:
 * the file is missing, unreadable, too large, empty, not valid YAML, or
 * holds more than one document.
 */
int yaml_file_load(const char *path, yaml_document_t *doc,
		   struct scenario_error *err);

/*
 * The same for len bytes of text in memory, named path in messages (the
 * caller keeps text).
 */
int yaml_text_load(const char *path, const unsigned char *text, size_t len,
		   yaml_document_t *doc, struct scenario_error *err);

#endif /* SIL_SCENARIO_YAML_FILE_H */
