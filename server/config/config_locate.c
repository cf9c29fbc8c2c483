/*
 * config_locate.c — the libyaml node tree of a config file: YAML syntax errors and
 * duplicate keys are found here, and a dotted field path is mapped back to a line.
 *
 * Field paths are the ones in diagnostics: mapping keys joined with '.', sequence
 * entries as "[i]" (0-based): "propulsors[1].telegraph[0].rpm", "fossen.added_mass[2][3]".
 * libcyaml knows the path of a value it refuses but not always the right line; the
 * semantic checks (shipsim_vessel_config_check, shipsim_scenario_check) know only the
 * path. Both come here for the line: the start of the value node, or, when the field is
 * not written in the file (it took its default), the line of the nearest parent key.
 *
 * Lines are 1-based as people count them (libyaml's marks are 0-based).
 */
#include "config_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Path segments deeper than this are not followed (no real config nests this deep). */
#define LOCATE_MAX_DEPTH 64

static const yaml_node_t *node_at(const yaml_document_t *document, int index)
{
  if (index < 1 || document->nodes.start + index > document->nodes.top)
    return NULL;
  return document->nodes.start + index - 1;
}

const yaml_node_t *shipsim__config_node(const shipsim__config_file *file, int index)
{
  return file->has_document ? node_at(&file->document, index) : NULL;
}

static unsigned line_of(const yaml_node_t *node)
{
  return (unsigned)node->start_mark.line + 1u;
}

static bool scalar_equals(const yaml_node_t *node, const char *text, size_t length)
{
  return node != NULL && node->type == YAML_SCALAR_NODE &&
         node->data.scalar.length == length &&
         memcmp(node->data.scalar.value, text, length) == 0;
}

/* ---- syntax errors ------------------------------------------------------------------ */

static unsigned line_of_offset(const shipsim__config_file *file, size_t offset)
{
  unsigned line = 1;
  for (size_t i = 0; i < offset && i < file->length; i++)
    if (file->text[i] == '\n')
      line++;
  return line;
}

static int refuse_syntax(const shipsim__config_file *file, const yaml_parser_t *parser,
                         shipsim_diagnostic *diag)
{
  const char *problem = parser->problem != NULL ? parser->problem : "malformed YAML";
  if (parser->error == YAML_MEMORY_ERROR) {
    shipsim_diagnostic_set(diag, NULL, "out of memory parsing the file");
    return SHIPSIM_E_NOMEM;
  }
  if (parser->error == YAML_READER_ERROR) {
    diag->line = line_of_offset(file, parser->problem_offset);
    shipsim_diagnostic_set(diag, NULL, "the file is not valid UTF-8 text: %s (byte %d)",
                           problem, parser->problem_value);
    return SHIPSIM_E_CONFIG;
  }
  diag->line = (unsigned)parser->problem_mark.line + 1u;
  size_t at = parser->problem_mark.index;
  const char *hint = at < file->length && file->text[at] == '\t'
                         ? "; YAML does not allow tabs for indentation, use spaces" : "";
  if (parser->context != NULL && parser->context_mark.line != parser->problem_mark.line)
    shipsim_diagnostic_set(diag, NULL, "YAML syntax error: %s (%s that starts at line %u)%s",
                           problem, parser->context,
                           (unsigned)parser->context_mark.line + 1u, hint);
  else if (parser->context != NULL)
    shipsim_diagnostic_set(diag, NULL, "YAML syntax error: %s (%s)%s", problem,
                           parser->context, hint);
  else
    shipsim_diagnostic_set(diag, NULL, "YAML syntax error: %s%s", problem, hint);
  return SHIPSIM_E_CONFIG;
}

/* ---- duplicate keys ----------------------------------------------------------------- */

/*
 * parent[i] is the collection node that holds node i (0 for the root), slot[i] the key
 * node (mapping parent) or the entry index (sequence parent). The first holder wins, so
 * aliases cannot make a loop out of it.
 */
static void link_parents(const yaml_document_t *document, int *parent, int *slot, int count)
{
  for (int index = 1; index <= count; index++) {
    const yaml_node_t *node = node_at(document, index);
    if (node == NULL)
      continue;
    if (node->type == YAML_MAPPING_NODE) {
      for (const yaml_node_pair_t *pair = node->data.mapping.pairs.start;
           pair < node->data.mapping.pairs.top; pair++) {
        if (pair->value >= 1 && pair->value <= count && parent[pair->value] == 0 &&
            pair->value != index) {
          parent[pair->value] = index;
          slot[pair->value] = pair->key;
        }
      }
    } else if (node->type == YAML_SEQUENCE_NODE) {
      int entry = 0;
      for (const yaml_node_item_t *item = node->data.sequence.items.start;
           item < node->data.sequence.items.top; item++, entry++) {
        if (*item >= 1 && *item <= count && parent[*item] == 0 && *item != index) {
          parent[*item] = index;
          slot[*item] = entry;
        }
      }
    }
  }
}

/* The dotted path of node `index` (see the top of the file), "" for the root. */
static void path_of(const yaml_document_t *document, const int *parent, const int *slot,
                    int index, char *buffer, size_t size)
{
  int chain[LOCATE_MAX_DEPTH];
  int depth = 0;
  for (int at = index; parent[at] != 0 && depth < LOCATE_MAX_DEPTH; at = parent[at])
    chain[depth++] = at;
  size_t used = 0;
  buffer[0] = '\0';
  while (depth-- > 0 && used < size) {
    int at = chain[depth];
    const yaml_node_t *holder = node_at(document, parent[at]);
    int written;
    if (holder == NULL)
      break;
    if (holder->type == YAML_SEQUENCE_NODE) {
      written = snprintf(buffer + used, size - used, "[%d]", slot[at]);
    } else {
      const yaml_node_t *key = node_at(document, slot[at]);
      const char *dot = used > 0 ? "." : "";
      if (key != NULL && key->type == YAML_SCALAR_NODE)
        written = snprintf(buffer + used, size - used, "%s%.*s", dot,
                           (int)key->data.scalar.length, (const char *)key->data.scalar.value);
      else
        written = snprintf(buffer + used, size - used, "%s?", dot);
    }
    if (written < 0)
      break;
    used += (size_t)written;
  }
}

static int refuse_duplicate_keys(const shipsim__config_file *file, shipsim_diagnostic *diag)
{
  const yaml_document_t *document = &file->document;
  int count = (int)(document->nodes.top - document->nodes.start);
  int result = SHIPSIM_OK;
  int *parent = calloc((size_t)count + 1, sizeof *parent);
  int *slot = calloc((size_t)count + 1, sizeof *slot);
  if (parent == NULL || slot == NULL) {
    shipsim_diagnostic_set(diag, NULL, "out of memory parsing the file");
    result = SHIPSIM_E_NOMEM;
    goto out;
  }
  link_parents(document, parent, slot, count);
  for (int index = 1; index <= count && result == SHIPSIM_OK; index++) {
    const yaml_node_t *node = node_at(document, index);
    if (node == NULL || node->type != YAML_MAPPING_NODE)
      continue;
    const yaml_node_pair_t *pairs = node->data.mapping.pairs.start;
    int pair_count = (int)(node->data.mapping.pairs.top - pairs);
    for (int later = 1; later < pair_count && result == SHIPSIM_OK; later++) {
      const yaml_node_t *key = node_at(document, pairs[later].key);
      if (key == NULL || key->type != YAML_SCALAR_NODE)
        continue;
      for (int earlier = 0; earlier < later; earlier++) {
        const yaml_node_t *first = node_at(document, pairs[earlier].key);
        if (!scalar_equals(first, (const char *)key->data.scalar.value,
                           key->data.scalar.length))
          continue;
        char where[sizeof diag->field - 32]; /* leaves room for the key */
        char field[sizeof diag->field];
        path_of(document, parent, slot, index, where, sizeof where);
        snprintf(field, sizeof field, "%s%s%.*s", where, where[0] != '\0' ? "." : "",
                 (int)key->data.scalar.length, (const char *)key->data.scalar.value);
        diag->line = line_of(key);
        shipsim_diagnostic_set(diag, field,
                               "key written twice in the same mapping (first at line %u); "
                               "keep one of them",
                               line_of(first));
        result = SHIPSIM_E_CONFIG;
        break;
      }
    }
  }
out:
  free(parent);
  free(slot);
  return result;
}

int shipsim__config_document_parse(shipsim__config_file *file, shipsim_diagnostic *diag)
{
  yaml_parser_t parser;
  int result = SHIPSIM_OK;

  shipsim_diagnostic_clear(diag);
  snprintf(diag->file, sizeof diag->file, "%s", file->path);
  if (!yaml_parser_initialize(&parser)) {
    shipsim_diagnostic_set(diag, NULL, "out of memory parsing the file");
    return SHIPSIM_E_NOMEM;
  }
  yaml_parser_set_input_string(&parser, (const unsigned char *)file->text, file->length);
  if (!yaml_parser_load(&parser, &file->document)) {
    result = refuse_syntax(file, &parser, diag);
    goto delete_parser;
  }
  file->has_document = true;
  result = refuse_duplicate_keys(file, diag);
delete_parser:
  yaml_parser_delete(&parser);
  return result;
}

/* ---- locating a field --------------------------------------------------------------- */

/*
 * Follow path from the root. *found is the node at the end of the path, or NULL when the
 * path leaves the tree; *key_line is the line of the last key (or sequence entry) that
 * was found on the way.
 */
static void follow(const shipsim__config_file *file, const char *path,
                   const yaml_node_t **found, unsigned *key_line)
{
  const yaml_document_t *document = &file->document;
  const yaml_node_t *node = node_at(document, 1);
  const char *at = path != NULL ? path : "";

  *found = NULL;
  *key_line = node != NULL ? line_of(node) : 1;
  for (int depth = 0; node != NULL && *at != '\0'; depth++) {
    const yaml_node_t *next = NULL;
    if (depth >= LOCATE_MAX_DEPTH)
      return;
    if (*at == '.')
      at++;
    if (*at == '[') {
      char *end = NULL;
      long entry = strtol(at + 1, &end, 10);
      if (end == at + 1 || *end != ']' || node->type != YAML_SEQUENCE_NODE)
        return;
      long entries = node->data.sequence.items.top - node->data.sequence.items.start;
      if (entry < 0 || entry >= entries)
        return;
      next = node_at(document, node->data.sequence.items.start[entry]);
      if (next != NULL)
        *key_line = line_of(next);
      at = end + 1;
    } else {
      size_t length = strcspn(at, ".[");
      if (node->type != YAML_MAPPING_NODE)
        return;
      for (const yaml_node_pair_t *pair = node->data.mapping.pairs.start;
           pair < node->data.mapping.pairs.top; pair++) {
        const yaml_node_t *key = node_at(document, pair->key);
        if (scalar_equals(key, at, length)) {
          next = node_at(document, pair->value);
          if (next != NULL)
            *key_line = line_of(key);
          break;
        }
      }
      at += length;
    }
    node = next;
  }
  *found = node;
}

unsigned shipsim__config_locate(const shipsim__config_file *file, const char *path,
                                shipsim_config_yaml_at at)
{
  if (!file->has_document)
    return 0;
  const yaml_node_t *node;
  unsigned key_line;
  follow(file, path, &node, &key_line);
  if (node == NULL || at == SHIPSIM_CONFIG_YAML_KEY)
    return key_line;
  return line_of(node);
}

const yaml_node_t *shipsim__config_node_at(const shipsim__config_file *file,
                                           const char *path)
{
  if (!file->has_document)
    return NULL;
  const yaml_node_t *node;
  unsigned key_line;
  follow(file, path, &node, &key_line);
  return node;
}

long shipsim__config_entries(const shipsim__config_file *file, const char *path)
{
  const yaml_node_t *node = shipsim__config_node_at(file, path);
  if (node == NULL || node->type != YAML_SEQUENCE_NODE)
    return -1;
  return node->data.sequence.items.top - node->data.sequence.items.start;
}
