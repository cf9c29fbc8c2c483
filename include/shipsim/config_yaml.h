/*
 * shipsim/config_yaml.h — reading a YAML file of the project (vessels, scenarios, motion
 * platforms, test scripts) into an object described by a libcyaml schema, so that every
 * mistake is reported the same way, naming the file, the line and the field:
 *
 *     config/platforms/bad.yaml:14: field 'legs.max_length': expected a number, got 'abc'
 *
 * shipsim_config_yaml_load() runs the whole pipeline: it reads the file, parses it with
 * libyaml (syntax errors and keys written twice are refused), loads it with libcyaml
 * against the schema (unknown keys, with a "did you mean"; missing required keys; values
 * of the wrong type; unknown enum words) and holds every number and boolean to a strict
 * reading (libcyaml 1.3.1 alone reads "1,5" as 1 and "perhaps" as true).
 *
 * The loaded file keeps its libyaml tree, so that a loader's own checks of meaning, which
 * know only a field path, can still name the line (shipsim_config_yaml_place), and so
 * that the parts of a file a schema cannot describe can be read (shipsim_config_yaml_find).
 *
 * Field paths are mapping keys joined with '.' and 0-based sequence entries as "[i]":
 * "propulsors[1].telegraph[0].rpm", "" for the whole document. Lines are 1-based.
 */
#ifndef SHIPSIM_CONFIG_YAML_H
#define SHIPSIM_CONFIG_YAML_H

#include <stdbool.h>
#include <stddef.h>

#include <cyaml/cyaml.h>

#include "shipsim/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A loaded file: its text, its libyaml tree and the object libcyaml made of it. */
typedef struct shipsim_config_yaml shipsim_config_yaml;

/*
 * A loader's own advice on a YAML syntax error (or a key written twice): called with the
 * text of the line at fault (`length` bytes, not NUL-terminated); may append to
 * diag->message.
 */
typedef void shipsim_config_yaml_hint(const char *line, size_t length,
                                      shipsim_diagnostic *diag);

/*
 * Load the file at `path` against `schema`, a top-level mapping with CYAML_FLAG_POINTER.
 * `hint` may be NULL. `path` and `schema` are not copied: both must outlive *out.
 * On success returns SHIPSIM_OK, *out is owned by the caller (free it with
 * shipsim_config_yaml_free) and diag holds only the file name. Otherwise returns
 * SHIPSIM_E_IO (unreadable), SHIPSIM_E_CONFIG or SHIPSIM_E_NOMEM with diag naming the
 * file, the line and the field, and *out is NULL. diag may be NULL.
 */
int shipsim_config_yaml_load(const char *path, const cyaml_schema_value_t *schema,
                             shipsim_config_yaml_hint *hint, shipsim_config_yaml **out,
                             shipsim_diagnostic *diag);

/* Free a loaded file and the object in it; *yaml becomes NULL. NULL and *yaml NULL are
 * allowed. */
void shipsim_config_yaml_free(shipsim_config_yaml **yaml);

/* The object libcyaml loaded (of the schema's top-level type); owned by yaml. */
void *shipsim_config_yaml_data(const shipsim_config_yaml *yaml);

typedef enum shipsim_config_yaml_at {
  SHIPSIM_CONFIG_YAML_VALUE, /* the line where the value of the field starts */
  SHIPSIM_CONFIG_YAML_KEY    /* the line of the key itself (of the entry, for "[i]") */
} shipsim_config_yaml_at;

/*
 * The line of the field at `path`. A field that is not written (it took its default)
 * gives the line of the deepest parent that is.
 */
unsigned shipsim_config_yaml_line(const shipsim_config_yaml *yaml, const char *path,
                                  shipsim_config_yaml_at at);

/*
 * Finish a diagnostic from a check of meaning: set diag->file to the file's path and,
 * when diag->line is 0, diag->line to the line of diag->field.
 */
void shipsim_config_yaml_place(const shipsim_config_yaml *yaml, shipsim_diagnostic *diag);

/*
 * Set diag->field and a printf-style message, and return SHIPSIM_E_CONFIG: the way a
 * loader refuses a value it found while building its object (place it afterwards).
 * NULL diag is allowed.
 */
int shipsim_config_refuse(shipsim_diagnostic *diag, const char *field, const char *format,
                          ...) __attribute__((format(printf, 3, 4)));

/*
 * *copy = a malloc'd copy of text, for a loader's own object (the loaded one, with its
 * strings, goes with shipsim_config_yaml_free); NULL stays NULL. Returns SHIPSIM_OK or
 * SHIPSIM_E_NOMEM.
 */
int shipsim_config_copy_text(const char *text, char **copy);

/* ---- what is written, for the parts of a file a schema cannot describe -------------- */

typedef enum shipsim_config_yaml_kind {
  SHIPSIM_CONFIG_YAML_ABSENT,  /* nothing is written at the path */
  SHIPSIM_CONFIG_YAML_SCALAR,  /* a single value (also an empty one: `key:`) */
  SHIPSIM_CONFIG_YAML_LIST,
  SHIPSIM_CONFIG_YAML_MAPPING
} shipsim_config_yaml_kind;

/* A node of the file as written. Pointers are into yaml and live as long as it. */
typedef struct shipsim_config_yaml_node {
  shipsim_config_yaml_kind kind;
  unsigned line;        /* where it starts; 0 when absent */
  const char *text;     /* SCALAR: the value, `length` bytes, not NUL-terminated */
  size_t length;
  size_t entries;       /* LIST: items; MAPPING: key-value pairs */
} shipsim_config_yaml_node;

/* The node at `path`; kind SHIPSIM_CONFIG_YAML_ABSENT when there is none. */
shipsim_config_yaml_node shipsim_config_yaml_find(const shipsim_config_yaml *yaml,
                                                  const char *path);

/*
 * Entry `index` (0-based, in file order) of the mapping at `path`: *key and *value.
 * Returns false, with both absent, when there is no such mapping or entry.
 */
bool shipsim_config_yaml_entry(const shipsim_config_yaml *yaml, const char *path,
                               size_t index, shipsim_config_yaml_node *key,
                               shipsim_config_yaml_node *value);

/* ---- finding a file ------------------------------------------------------------------ */

/*
 * Find a config file by name: `name` itself when it is an existing file; otherwise the
 * first existing <dir>/<name>.yaml (".yaml" not doubled) for dir in $<dir_variable>,
 * $SHIPSIM_CONFIG_DIR/<kind>, ./config/<kind> and the source tree's config/<kind>
 * (kind "scenarios", "platforms"...). Writes the path into buffer; returns SHIPSIM_OK,
 * SHIPSIM_E_NOT_FOUND if none, SHIPSIM_E_RANGE if buffer is too small, SHIPSIM_E_INVALID
 * for a NULL or empty name or no buffer.
 */
int shipsim_config_find_file(const char *name, const char *kind, const char *dir_variable,
                             char *buffer, size_t size);

#ifdef __cplusplus
}
#endif

#endif
