/*
 * config_log.c — loading a file with libcyaml, and turning what libcyaml says about a
 * refused file into one diagnostic for a person.
 *
 * libcyaml (1.3) reports a refusal through its log callback: one message, then a
 * backtrace from the innermost state outwards, e.g.
 *
 *     Load: Invalid ENUM value: paddle
 *     Load: Backtrace:
 *       in mapping field 'kind' (line: 10, column: 11)
 *       in sequence entry '1' (line: 9, column: 5)      <- 1-based: entry [0]
 *       in mapping field 'propulsors' (line: 9, column: 3)
 *
 * which becomes
 *
 *     FILE:10: field 'propulsors[0].kind': expected one of shaft, tunnel, azimuth, pod;
 *     got 'paddle'
 *
 * The schema is walked along the same path to say what was expected (a number, one of
 * the enum words, the keys of a mapping...). For an unknown or a missing key libcyaml's
 * innermost entry is the mapping, not the key, and its line is the mapping's; there the
 * line comes from the libyaml tree instead (config_locate.c).
 */
#include "config_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BACKTRACE_MAX 32

typedef enum frame_kind { FRAME_FIELD, FRAME_ENTRY, FRAME_MAPPING } frame_kind;

typedef struct frame {
  frame_kind kind;
  char field[64];      /* FRAME_FIELD: the key */
  unsigned entry;      /* FRAME_ENTRY: libcyaml's 1-based count */
  unsigned line;
} frame;

typedef struct cyaml_refusal {
  char message[256];               /* libcyaml's message, without "Load: " */
  frame frames[BACKTRACE_MAX];     /* outermost first */
  unsigned frame_count;
} cyaml_refusal;

__attribute__((format(printf, 3, 0)))
static void log_write(cyaml_log_t level, void *context, const char *format, va_list args)
{
  shipsim__cyaml_log *log = context;
  if (level < CYAML_LOG_ERROR || log->length + 1 >= sizeof log->text)
    return;
  size_t room = sizeof log->text - log->length;
  int written = vsnprintf(log->text + log->length, room, format, args);
  if (written > 0)
    log->length += (size_t)written < room ? (size_t)written : room - 1;
}

static const cyaml_config_t free_config = {
  .log_fn = NULL,
  .mem_fn = cyaml_mem,
  .log_level = CYAML_LOG_ERROR,
  .flags = CYAML_CFG_DEFAULT,
};

void shipsim__config_cyaml_free(const cyaml_schema_value_t *schema, void *data)
{
  if (data != NULL)
    cyaml_free(&free_config, schema, data, 0);
}

/* ---- reading libcyaml's log --------------------------------------------------------- */

/* Copy text into buffer, cut to fit. */
static void copy_cut(char *buffer, size_t size, const char *text)
{
  size_t length = strnlen(text, size - 1);
  memcpy(buffer, text, length);
  buffer[length] = '\0';
}

static bool parse_frame(const char *line, frame *out)
{
  const char *at = strstr(line, "in ");
  if (at == NULL)
    return false;
  at += 3;
  const char *position = strstr(at, "(line: ");
  memset(out, 0, sizeof *out);
  if (position != NULL)
    out->line = (unsigned)strtoul(position + 7, NULL, 10);
  if (strncmp(at, "mapping field '", 15) == 0) {
    const char *name = at + 15;
    const char *end = strstr(name, "' (line");
    if (end == NULL)
      end = name + strcspn(name, "'");
    out->kind = FRAME_FIELD;
    snprintf(out->field, sizeof out->field, "%.*s", (int)(end - name), name);
    return true;
  }
  if (strncmp(at, "sequence entry '", 16) == 0) {
    out->kind = FRAME_ENTRY;
    out->entry = (unsigned)strtoul(at + 16, NULL, 10);
    return true;
  }
  if (strncmp(at, "mapping", 7) == 0) {
    out->kind = FRAME_MAPPING;
    return true;
  }
  return false;
}

static void read_log(const shipsim__cyaml_log *log, cyaml_refusal *out)
{
  frame innermost_first[BACKTRACE_MAX];
  unsigned count = 0;
  bool in_backtrace = false;
  const char *line = log->text;

  memset(out, 0, sizeof *out);
  while (line < log->text + log->length && *line != '\0') {
    size_t length = strcspn(line, "\n");
    char text[512];
    snprintf(text, sizeof text, "%.*s", (int)length, line);
    line += length + (line[length] == '\n' ? 1 : 0);

    const char *body = strncmp(text, "Load: ", 6) == 0 ? text + 6 : text;
    if (strcmp(body, "Backtrace:") == 0) {
      if (in_backtrace)
        break; /* a second refusal: the first one is the one to report */
      in_backtrace = true;
    } else if (in_backtrace) {
      if (count < BACKTRACE_MAX && parse_frame(body, &innermost_first[count]))
        count++;
    } else if (out->message[0] == '\0' && body[0] != '\0') {
      copy_cut(out->message, sizeof out->message, body);
    }
  }
  for (unsigned i = 0; i < count; i++)
    out->frames[i] = innermost_first[count - 1 - i];
  out->frame_count = count;
}

/* Join frames [0, count) into a dotted field path. */
static void frames_path(const cyaml_refusal *refusal, unsigned count, char *buffer, size_t size)
{
  size_t used = 0;
  buffer[0] = '\0';
  for (unsigned i = 0; i < count && used < size; i++) {
    const frame *f = &refusal->frames[i];
    int written = 0;
    if (f->kind == FRAME_FIELD)
      written = snprintf(buffer + used, size - used, "%s%s", used > 0 ? "." : "", f->field);
    else if (f->kind == FRAME_ENTRY)
      written = snprintf(buffer + used, size - used, "[%u]", f->entry > 0 ? f->entry - 1 : 0);
    if (written < 0)
      break;
    used += (size_t)written;
  }
}

/* ---- what the schema expected ------------------------------------------------------- */

/* The schema of the value at frames [0, count), or NULL if the path leaves the schema. */
static const cyaml_schema_value_t *schema_at(const cyaml_schema_value_t *schema,
                                             const cyaml_refusal *refusal, unsigned count)
{
  for (unsigned i = 0; i < count && schema != NULL; i++) {
    const frame *f = &refusal->frames[i];
    if (f->kind == FRAME_FIELD) {
      if (schema->type != CYAML_MAPPING)
        return NULL;
      const cyaml_schema_field_t *field = schema->mapping.fields;
      while (field->key != NULL && strcmp(field->key, f->field) != 0)
        field++;
      schema = field->key != NULL ? &field->value : NULL;
    } else if (f->kind == FRAME_ENTRY) {
      if (schema->type != CYAML_SEQUENCE && schema->type != CYAML_SEQUENCE_FIXED)
        return NULL;
      schema = schema->sequence.entry;
    }
  }
  return schema;
}

static size_t append(char *buffer, size_t size, size_t used, const char *text)
{
  if (used >= size)
    return used;
  int written = snprintf(buffer + used, size - used, "%s", text);
  if (written < 0)
    return used;
  return used + (size_t)written < size ? used + (size_t)written : size - 1;
}

static void list_keys(const cyaml_schema_value_t *mapping, char *buffer, size_t size)
{
  size_t used = 0;
  buffer[0] = '\0';
  for (const cyaml_schema_field_t *field = mapping->mapping.fields; field->key != NULL;
       field++) {
    used = append(buffer, size, used, field == mapping->mapping.fields ? "" : ", ");
    used = append(buffer, size, used, field->key);
  }
}

static void list_words(const cyaml_schema_value_t *enumeration, char *buffer, size_t size)
{
  size_t used = 0;
  buffer[0] = '\0';
  for (uint32_t i = 0; i < enumeration->enumeration.count; i++) {
    used = append(buffer, size, used, i == 0 ? "" : ", ");
    used = append(buffer, size, used, enumeration->enumeration.strings[i].str);
  }
}

/* What a single value of each scalar type is called: one of them, and several. */
static const struct scalar_words {
  cyaml_type_e type;
  const char *one, *several;
} scalar_words[] = {
  { CYAML_INT, "a whole number", "whole numbers" },
  { CYAML_UINT, "a whole number >= 0", "whole numbers >= 0" },
  { CYAML_FLOAT, "a number", "numbers" },
  { CYAML_BOOL, "true or false", "true or false values" },
  { CYAML_STRING, "a string", "strings" },
};

/* "a number", "a list of 3 numbers", "one of shaft, tunnel, azimuth, pod"... */
static void describe(const cyaml_schema_value_t *schema, bool plural, char *buffer,
                     size_t size)
{
  char inner[300];
  if (schema == NULL) {
    snprintf(buffer, size, "%s", plural ? "values" : "a value");
    return;
  }
  for (size_t i = 0; i < sizeof scalar_words / sizeof scalar_words[0]; i++) {
    if (scalar_words[i].type == schema->type) {
      snprintf(buffer, size, "%s", plural ? scalar_words[i].several : scalar_words[i].one);
      return;
    }
  }
  switch (schema->type) {
  case CYAML_ENUM:
    list_words(schema, inner, sizeof inner);
    snprintf(buffer, size, "one of %s", inner);
    break;
  case CYAML_MAPPING:
    list_keys(schema, inner, sizeof inner);
    snprintf(buffer, size, "%s with the keys %s", plural ? "mappings" : "a mapping", inner);
    break;
  case CYAML_SEQUENCE:
    describe(schema->sequence.entry, true, inner, sizeof inner);
    if (schema->sequence.max != CYAML_UNLIMITED && schema->sequence.min > 0)
      snprintf(buffer, size, "%s of %u to %u %s", plural ? "lists" : "a list",
               (unsigned)schema->sequence.min, (unsigned)schema->sequence.max, inner);
    else
      snprintf(buffer, size, "%s of %s", plural ? "lists" : "a list", inner);
    break;
  case CYAML_SEQUENCE_FIXED:
    describe(schema->sequence.entry, true, inner, sizeof inner);
    snprintf(buffer, size, "%s of %u %s", plural ? "lists" : "a list",
             (unsigned)schema->sequence.min, inner);
    break;
  default:
    snprintf(buffer, size, "%s", plural ? "values" : "a value");
    break;
  }
}

/* Levenshtein distance, for "did you mean"; keys are short. */
static size_t edit_distance(const char *a, const char *b)
{
  size_t n = strlen(a), m = strlen(b);
  size_t row[64];
  if (n >= 64 || m >= 64)
    return 64;
  for (size_t j = 0; j <= m; j++)
    row[j] = j;
  for (size_t i = 1; i <= n; i++) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= m; j++) {
      size_t above = row[j];
      size_t best = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      if (above + 1 < best)
        best = above + 1;
      if (row[j - 1] + 1 < best)
        best = row[j - 1] + 1;
      row[j] = best;
      diagonal = above;
    }
  }
  return row[m];
}

/* The length of the first word of a key ("tick" of "tick_hz"). */
static size_t first_word(const char *key)
{
  return strcspn(key, "_");
}

/*
 * The key the writer most likely meant: the nearest within two edits ("lenght" ->
 * "length"), else the only key with the same first word ("tick_rate" -> "tick_hz",
 * "heading" -> "heading_deg"). NULL if there is no good guess.
 */
static const char *closest_key(const cyaml_schema_value_t *mapping, const char *key)
{
  const char *best = NULL, *same_word = NULL;
  size_t best_distance = 3;
  unsigned same_word_count = 0;
  size_t word = first_word(key);
  for (const cyaml_schema_field_t *field = mapping->mapping.fields; field->key != NULL;
       field++) {
    size_t distance = edit_distance(key, field->key);
    if (distance < best_distance) {
      best_distance = distance;
      best = field->key;
    }
    if (word >= 3 && first_word(field->key) == word && strncmp(field->key, key, word) == 0) {
      same_word = field->key;
      same_word_count++;
    }
  }
  if (best == NULL && same_word_count == 1)
    best = same_word;
  return best;
}

static const char *event_words(const char *event)
{
  if (strncmp(event, "SCALAR", 6) == 0)
    return "a single value";
  if (strncmp(event, "SEQUENCE_START", 14) == 0)
    return "a list";
  if (strncmp(event, "MAPPING_START", 13) == 0)
    return "a mapping";
  if (strncmp(event, "ALIAS", 5) == 0)
    return "an alias";
  return "something else";
}

/* ---- the diagnostic ----------------------------------------------------------------- */

/* buffer = parent.key, cut to fit. */
static void join_field(char *buffer, size_t size, const char *parent, const char *key)
{
  buffer[0] = '\0';
  size_t used = append(buffer, size, 0, parent);
  used = append(buffer, size, used, parent[0] != '\0' ? "." : "");
  append(buffer, size, used, key);
}

static void diagnose(const cyaml_refusal *refusal, const cyaml_schema_value_t *top,
                     const shipsim__config_file *file, shipsim_diagnostic *diag)
{
  const char *message = refusal->message;
  unsigned count = refusal->frame_count;
  const frame *innermost = count > 0 ? &refusal->frames[count - 1] : NULL;
  char path[sizeof diag->field];
  char field[sizeof diag->field];
  char expected[340];
  const char *rest;

  /* Unknown and missing keys: the innermost frame is the mapping that holds them. */
  bool unknown_key = strncmp(message, "Unexpected key: ", 16) == 0;
  bool missing_key = strncmp(message, "Missing required mapping field: ", 32) == 0;
  bool repeated_key = strncmp(message, "Mapping field already seen: ", 28) == 0;
  bool about_a_key = unknown_key || missing_key || repeated_key;
  unsigned mapping_depth = count;
  if (about_a_key && innermost != NULL && innermost->kind != FRAME_ENTRY)
    mapping_depth = count - 1;
  /* Too few or too many entries: the innermost frame is the sequence itself. */
  bool about_a_count = strncmp(message, "Insufficient entries", 20) == 0 ||
                       strncmp(message, "Excessive entries", 17) == 0;
  unsigned value_depth = count;
  if (about_a_count && innermost != NULL && innermost->kind == FRAME_ENTRY)
    value_depth = count - 1;

  snprintf(diag->file, sizeof diag->file, "%s", file->path);
  diag->line = 0;

  if ((rest = strchr(message, ':')) != NULL && about_a_key) {
    const char *key = rest + 2;
    const cyaml_schema_value_t *mapping = schema_at(top, refusal, mapping_depth);
    frames_path(refusal, mapping_depth, path, sizeof path);
    join_field(field, sizeof field, path, key);
    if (unknown_key) {
      diag->line = shipsim__config_locate(file, field, SHIPSIM_CONFIG_YAML_KEY);
      if (mapping != NULL && mapping->type == CYAML_MAPPING) {
        const char *suggestion = closest_key(mapping, key);
        char keys[300];
        list_keys(mapping, keys, sizeof keys);
        if (suggestion != NULL)
          shipsim_diagnostic_set(diag, field, "unknown key; did you mean '%s'? (keys here: %s)",
                                 suggestion, keys);
        else
          shipsim_diagnostic_set(diag, field, "unknown key (keys here: %s)", keys);
      } else {
        shipsim_diagnostic_set(diag, field, "unknown key");
      }
    } else if (missing_key) {
      diag->line = shipsim__config_locate(file, path, SHIPSIM_CONFIG_YAML_KEY);
      const cyaml_schema_field_t *entry = NULL;
      if (mapping != NULL && mapping->type == CYAML_MAPPING)
        for (entry = mapping->mapping.fields; entry->key != NULL; entry++)
          if (strcmp(entry->key, key) == 0)
            break;
      describe(entry != NULL && entry->key != NULL ? &entry->value : NULL, false, expected,
               sizeof expected);
      shipsim_diagnostic_set(diag, field, "required key is missing (expected %s)", expected);
    } else {
      diag->line = shipsim__config_locate(file, field, SHIPSIM_CONFIG_YAML_KEY);
      shipsim_diagnostic_set(diag, field, "key written twice in the same mapping");
    }
    return;
  }

  frames_path(refusal, value_depth, path, sizeof path);
  const cyaml_schema_value_t *schema = schema_at(top, refusal, value_depth);
  describe(schema, false, expected, sizeof expected);
  if (about_a_count) {
    diag->line = shipsim__config_locate(file, path, SHIPSIM_CONFIG_YAML_VALUE);
    long entries = shipsim__config_entries(file, path);
    if (entries >= 0)
      shipsim_diagnostic_set(diag, path, "expected %s, got %ld", expected, entries);
    else
      shipsim_diagnostic_set(diag, path, "expected %s", expected);
    return;
  }

  diag->line = innermost != NULL && innermost->line > 0
                   ? innermost->line
                   : shipsim__config_locate(file, path, SHIPSIM_CONFIG_YAML_VALUE);
  if (strncmp(message, "Invalid ", 8) == 0 && (rest = strstr(message, " value: ")) != NULL) {
    shipsim_diagnostic_set(diag, path, "expected %s%s got '%s'", expected,
                           strchr(expected, ',') != NULL ? ";" : ",", rest + 8);
  } else if (strncmp(message, "Expecting ", 10) == 0 &&
             (rest = strstr(message, "got event: ")) != NULL) {
    shipsim_diagnostic_set(diag, path, "expected %s%s got %s", expected,
                           strchr(expected, ',') != NULL ? ";" : ",", event_words(rest + 11));
  } else {
    char plain[sizeof refusal->message];
    copy_cut(plain, sizeof plain, message[0] != '\0' ? message : "refused by the schema");
    size_t length = strlen(plain);
    while (length > 0 && (plain[length - 1] == '.' || plain[length - 1] == ' '))
      plain[--length] = '\0';
    shipsim_diagnostic_set(diag, path, "%s (expected %s)", plain, expected);
  }
}

int shipsim__config_cyaml_load(const shipsim__config_file *file,
                               const cyaml_schema_value_t *schema, void **data,
                               shipsim_diagnostic *diag)
{
  shipsim__cyaml_log *log = calloc(1, sizeof *log);
  cyaml_data_t *tree = NULL;
  cyaml_refusal *what = NULL;
  char expected[340];
  int result = SHIPSIM_OK;

  if (log == NULL)
    goto out_of_memory;
  const cyaml_config_t config = {
    .log_fn = log_write,
    .log_ctx = log,
    .mem_fn = cyaml_mem,
    .log_level = CYAML_LOG_ERROR,
    .flags = CYAML_CFG_DEFAULT,
  };
  cyaml_err_t error = cyaml_load_data((const uint8_t *)file->text, file->length, &config,
                                      schema, &tree, NULL);
  if (error == CYAML_ERR_OOM)
    goto out_of_memory;
  if (error == CYAML_OK && tree == NULL) {
    snprintf(diag->file, sizeof diag->file, "%s", file->path);
    diag->line = 1;
    describe(schema, false, expected, sizeof expected);
    shipsim_diagnostic_set(diag, NULL, "the file is empty; expected %s", expected);
    result = SHIPSIM_E_CONFIG;
    goto out;
  }
  if (error != CYAML_OK) {
    what = calloc(1, sizeof *what);
    if (what == NULL)
      goto out_of_memory;
    read_log(log, what);
    if (what->message[0] == '\0')
      copy_cut(what->message, sizeof what->message, cyaml_strerror(error));
    diagnose(what, schema, file, diag);
    result = SHIPSIM_E_CONFIG;
    goto out;
  }
  result = shipsim__config_strict_scalars(file, schema, diag);
  if (result != SHIPSIM_OK)
    goto out;
  *data = tree;
  tree = NULL;
  goto out;

out_of_memory:
  snprintf(diag->file, sizeof diag->file, "%s", file->path);
  shipsim_diagnostic_set(diag, NULL, "out of memory loading the file");
  result = SHIPSIM_E_NOMEM;
out:
  shipsim__config_cyaml_free(schema, tree);
  free(what);
  free(log);
  return result;
}
