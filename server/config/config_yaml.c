/*
 * config_yaml.c — the public face of the YAML pipeline (shipsim/config_yaml.h): one call
 * that runs the steps of config_internal.h in order, the loaded file as an object, and
 * the ways a loader asks it for lines and nodes afterwards.
 */
#include "config_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Hand the line of a parse error (diag->line) to the loader's hint, if it is there. */
static void give_hint(const shipsim__config_file *file, shipsim_config_yaml_hint *hint,
                      shipsim_diagnostic *diag)
{
  const char *line = file->text;
  for (unsigned n = 1; line != NULL && n < diag->line; n++) {
    line = strchr(line, '\n');
    if (line != NULL)
      line++;
  }
  if (line == NULL || diag->line == 0)
    return;
  hint(line, strcspn(line, "\n"), diag);
}

int shipsim_config_yaml_load(const char *path, const cyaml_schema_value_t *schema,
                             shipsim_config_yaml_hint *hint, shipsim_config_yaml **out,
                             shipsim_diagnostic *diag)
{
  shipsim_diagnostic scratch;
  if (diag == NULL)
    diag = &scratch;
  *out = NULL;
  shipsim_config_yaml *yaml = calloc(1, sizeof *yaml);
  if (yaml == NULL) {
    snprintf(diag->file, sizeof diag->file, "%s", path);
    shipsim_diagnostic_set(diag, NULL, "out of memory loading the file");
    return SHIPSIM_E_NOMEM;
  }
  int result = shipsim__config_file_read(path, &yaml->file, diag);
  if (result != SHIPSIM_OK)
    goto free_yaml;
  result = shipsim__config_document_parse(&yaml->file, diag);
  if (result != SHIPSIM_OK) {
    if (hint != NULL)
      give_hint(&yaml->file, hint, diag);
    goto free_yaml;
  }
  result = shipsim__config_cyaml_load(&yaml->file, schema, &yaml->data, diag);
  if (result != SHIPSIM_OK)
    goto free_yaml;
  yaml->schema = schema;
  *out = yaml;
  return SHIPSIM_OK;

free_yaml:
  shipsim_config_yaml_free(&yaml);
  return result;
}

void shipsim_config_yaml_free(shipsim_config_yaml **yaml)
{
  if (yaml == NULL || *yaml == NULL)
    return;
  shipsim__config_cyaml_free((*yaml)->schema, (*yaml)->data);
  shipsim__config_file_release(&(*yaml)->file);
  free(*yaml);
  *yaml = NULL;
}

void *shipsim_config_yaml_data(const shipsim_config_yaml *yaml)
{
  return yaml->data;
}

unsigned shipsim_config_yaml_line(const shipsim_config_yaml *yaml, const char *path,
                                  shipsim_config_yaml_at at)
{
  return shipsim__config_locate(&yaml->file, path, at);
}

void shipsim_config_yaml_place(const shipsim_config_yaml *yaml, shipsim_diagnostic *diag)
{
  snprintf(diag->file, sizeof diag->file, "%s", yaml->file.path);
  if (diag->line == 0)
    diag->line = shipsim__config_locate(&yaml->file, diag->field, SHIPSIM_CONFIG_YAML_VALUE);
}

int shipsim_config_refuse(shipsim_diagnostic *diag, const char *field, const char *format,
                          ...)
{
  char message[sizeof diag->message];
  va_list args;
  va_start(args, format);
  vsnprintf(message, sizeof message, format, args);
  va_end(args);
  shipsim_diagnostic_set(diag, field, "%s", message);
  return SHIPSIM_E_CONFIG;
}

int shipsim_config_copy_text(const char *text, char **copy)
{
  *copy = NULL;
  if (text == NULL)
    return SHIPSIM_OK;
  size_t size = strlen(text) + 1;
  *copy = malloc(size);
  if (*copy == NULL)
    return SHIPSIM_E_NOMEM;
  memcpy(*copy, text, size);
  return SHIPSIM_OK;
}

/* ---- nodes as written ---------------------------------------------------------------- */

static shipsim_config_yaml_node describe_node(const yaml_node_t *node)
{
  shipsim_config_yaml_node out = { .kind = SHIPSIM_CONFIG_YAML_ABSENT };
  if (node == NULL)
    return out;
  switch (node->type) {
  case YAML_SCALAR_NODE:
    out.kind = SHIPSIM_CONFIG_YAML_SCALAR;
    out.text = (const char *)node->data.scalar.value;
    out.length = node->data.scalar.length;
    break;
  case YAML_SEQUENCE_NODE:
    out.kind = SHIPSIM_CONFIG_YAML_LIST;
    out.entries = (size_t)(node->data.sequence.items.top - node->data.sequence.items.start);
    break;
  case YAML_MAPPING_NODE:
    out.kind = SHIPSIM_CONFIG_YAML_MAPPING;
    out.entries = (size_t)(node->data.mapping.pairs.top - node->data.mapping.pairs.start);
    break;
  default:
    return out;
  }
  out.line = (unsigned)node->start_mark.line + 1u;
  return out;
}

shipsim_config_yaml_node shipsim_config_yaml_find(const shipsim_config_yaml *yaml,
                                                  const char *path)
{
  return describe_node(shipsim__config_node_at(&yaml->file, path));
}

bool shipsim_config_yaml_entry(const shipsim_config_yaml *yaml, const char *path,
                               size_t index, shipsim_config_yaml_node *key,
                               shipsim_config_yaml_node *value)
{
  const yaml_node_t *mapping = shipsim__config_node_at(&yaml->file, path);
  *key = *value = describe_node(NULL);
  if (mapping == NULL || mapping->type != YAML_MAPPING_NODE ||
      index >= (size_t)(mapping->data.mapping.pairs.top - mapping->data.mapping.pairs.start))
    return false;
  const yaml_node_pair_t *pair = &mapping->data.mapping.pairs.start[index];
  *key = describe_node(shipsim__config_node(&yaml->file, pair->key));
  *value = describe_node(shipsim__config_node(&yaml->file, pair->value));
  return true;
}
