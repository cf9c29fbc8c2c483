/*
 * config_internal.h — private seams of the config library (server/config/). The public
 * face of the pipeline is shipsim/config_yaml.h (config_yaml.c); a file goes through
 * these steps, each in its own source file:
 *
 *   config_file.c    read the whole file into memory (SHIPSIM_E_IO on failure), paths
 *   config_locate.c  parse it with libyaml into a node tree: YAML syntax errors and
 *                    duplicate keys are refused here, and later any dotted field path
 *                    ("propulsors[1].max_rpm") can be mapped back to its line
 *   config_log.c     load it with libcyaml against a schema; libcyaml's log messages
 *                    are captured and turned into one diagnostic (field path + line)
 *   config_scalars.c then hold every number and boolean to a strict reading (libcyaml
 *                    1.3.1 reads "1,5" as 1 and "perhaps" as true)
 *   config_vessel.c / config_scenario.c
 *                    schema, defaults, copy into the public structs, semantic check
 *
 * Nothing here is exported from the library; names carry the second underscore.
 */
#ifndef SHIPSIM_CONFIG_INTERNAL_H
#define SHIPSIM_CONFIG_INTERNAL_H

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>

#include <cyaml/cyaml.h>
#include <yaml.h>

#include "shipsim/config.h"
#include "shipsim/config_yaml.h"

/* A YAML file held in memory, with its libyaml node tree once parsed. */
typedef struct shipsim__config_file {
  const char *path;            /* as given by the caller; not owned */
  char *text;                  /* whole file, NUL-terminated; owned */
  size_t length;               /* bytes in text, without the NUL */
  yaml_document_t document;    /* valid when has_document */
  bool has_document;
} shipsim__config_file;

/* What shipsim/config_yaml.h hands out: a file and the object libcyaml made of it. */
struct shipsim_config_yaml {
  shipsim__config_file file;
  const cyaml_schema_value_t *schema;   /* not owned */
  void *data;                           /* the libcyaml tree; owned */
};

/* ---- config_file.c ---------------------------------------------------------------- */

/*
 * Read `path` into file->text. On failure returns SHIPSIM_E_IO (or SHIPSIM_E_NOMEM) and
 * fills diag with the file name and strerror; file is then empty. `path` must outlive
 * the file object. Release with shipsim__config_file_release().
 */
int shipsim__config_file_read(const char *path, shipsim__config_file *file,
                              shipsim_diagnostic *diag);

/* Free the text and the node tree; the object can be read into again. */
void shipsim__config_file_release(shipsim__config_file *file);

/*
 * Write into buffer the directory part of path ("a/b/c.yaml" -> "a/b", "c.yaml" -> ".").
 * Returns SHIPSIM_OK or SHIPSIM_E_RANGE if buffer is too small.
 */
int shipsim__config_dirname(const char *path, char *buffer, size_t size);

/*
 * The file of vessel `name` as named by the scenario at scenario_path (rules at the top
 * of config_file.c). Returns SHIPSIM_OK or SHIPSIM_E_RANGE if buffer is too small.
 */
int shipsim__config_vessel_path(const char *scenario_path, const char *name, char *buffer,
                                size_t size);

/* ---- config_rao.c ----------------------------------------------------------------- */

/*
 * Read a VERES/ShipX motion transfer-function file (.re1) into *out, converted to the
 * body axes and relative direction of shipsim/vessel_config.h. SHIPSIM_E_IO when it cannot
 * be read, SHIPSIM_E_CONFIG with diag naming the file and line when it is malformed.
 */
int shipsim__config_read_motion_rao(const char *path, shipsim_motion_rao **out,
                                    shipsim_diagnostic *diag);
void shipsim__config_free_motion_rao(shipsim_motion_rao **table);

/* ---- config_locate.c -------------------------------------------------------------- */

/*
 * Parse file->text with libyaml into file->document. A syntax error, or a key that
 * appears twice in one mapping, gives SHIPSIM_E_CONFIG with diag naming the file and the
 * line (and the key). An empty file is accepted here (no root node).
 */
int shipsim__config_document_parse(shipsim__config_file *file, shipsim_diagnostic *diag);

/*
 * The 1-based line of the field at `path` ("particulars.mass", "fossen.added_mass[1][2]",
 * "" for the whole document), of its value or its key (shipsim_config_yaml_at). When the
 * path leaves the tree early (a member that is not written, because it took its default),
 * the line of the deepest node that exists is returned. 0 when there is no document at all.
 */
unsigned shipsim__config_locate(const shipsim__config_file *file, const char *path,
                                shipsim_config_yaml_at at);

/* Node `index` (1-based, 1 = root) of the parsed tree, or NULL. */
const yaml_node_t *shipsim__config_node(const shipsim__config_file *file, int index);

/* The node at the field path, or NULL when the path leaves the tree (or no document). */
const yaml_node_t *shipsim__config_node_at(const shipsim__config_file *file,
                                           const char *path);

/* The number of entries of the sequence at path, or -1 if there is no sequence there. */
long shipsim__config_entries(const shipsim__config_file *file, const char *path);

/* ---- config_scalars.c ------------------------------------------------------------ */

/*
 * Refuse a number or boolean that libcyaml 1.3.1 accepted loosely ("1,5", "2.5" for an
 * integer, "perhaps" for a boolean): SHIPSIM_E_CONFIG with file, line and field set.
 * Call after a successful libcyaml load of the same file with the same schema.
 */
int shipsim__config_strict_scalars(const shipsim__config_file *file,
                                   const cyaml_schema_value_t *schema,
                                   shipsim_diagnostic *diag);

/* ---- config_log.c ----------------------------------------------------------------- */

/* What libcyaml said during one load; the log context for shipsim__cyaml_log_write. */
typedef struct shipsim__cyaml_log {
  char text[4096];
  size_t length;
} shipsim__cyaml_log;

/*
 * Load file->text (already parsed by shipsim__config_document_parse) against schema, a
 * top-level mapping with CYAML_FLAG_POINTER. On success *data is the libcyaml tree (free
 * it with shipsim__config_cyaml_free). On failure returns SHIPSIM_E_CONFIG (or
 * SHIPSIM_E_NOMEM) with diag naming file, line and field path, and *data is untouched.
 */
int shipsim__config_cyaml_load(const shipsim__config_file *file,
                               const cyaml_schema_value_t *schema, void **data,
                               shipsim_diagnostic *diag);

/* Free a tree from shipsim__config_cyaml_load (NULL is allowed). */
void shipsim__config_cyaml_free(const cyaml_schema_value_t *schema, void *data);

#endif
