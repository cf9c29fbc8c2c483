/*
 * config_file.c — reading a config file into memory, and the paths between files:
 * where a scenario's vessel files are, and where a file named on the command line is.
 *
 *   vessel `name` in scenario S   ->  $SHIPSIM_VESSEL_DIR/name.yaml   if that is set
 *                                     dirname(S)/../vessels/name.yaml  otherwise
 *   vessel `a/b.yaml`, `b.yaml`   ->  dirname(S)/a/b.yaml (a path relative to S;
 *                                     an absolute path is used as it is)
 *   `name` of a KIND (scenarios,  ->  name itself if it is an existing file, else the
 *   platforms...)                     first existing <dir>/name.yaml for dir in
 *                                     $<KIND's variable>, $SHIPSIM_CONFIG_DIR/KIND,
 *                                     ./config/KIND, SHIPSIM_SOURCE_CONFIG_DIR/KIND
 *                                     (scenarios: $SHIPSIM_SCENARIO_DIR)
 */
#include "config_internal.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#ifndef SHIPSIM_SOURCE_CONFIG_DIR
#define SHIPSIM_SOURCE_CONFIG_DIR "config"
#endif

static int refuse_io(shipsim_diagnostic *diag, const char *path, const char *what, int error)
{
  if (diag != NULL) {
    shipsim_diagnostic_clear(diag);
    snprintf(diag->file, sizeof diag->file, "%s", path);
    shipsim_diagnostic_set(diag, NULL, "%s: %s", what, strerror(error));
  }
  return SHIPSIM_E_IO;
}

int shipsim__config_file_read(const char *path, shipsim__config_file *file,
                              shipsim_diagnostic *diag)
{
  int result = SHIPSIM_OK;
  char *text = NULL;
  size_t length = 0, capacity = 0;

  memset(file, 0, sizeof *file);
  file->path = path;
  errno = 0;
  FILE *stream = fopen(path, "rb");
  if (stream == NULL) {
    result = refuse_io(diag, path, "cannot open file", errno != 0 ? errno : ENOENT);
    goto out;
  }
  for (;;) {
    if (capacity - length < 4096) {
      size_t grown = capacity == 0 ? 8192 : capacity * 2;
      char *bigger = realloc(text, grown);
      if (bigger == NULL) {
        result = SHIPSIM_E_NOMEM;
        shipsim_diagnostic_set(diag, NULL, "out of memory reading the file");
        goto close_stream;
      }
      text = bigger;
      capacity = grown;
    }
    size_t got = fread(text + length, 1, capacity - length - 1, stream);
    length += got;
    if (got == 0)
      break;
  }
  if (ferror(stream)) {
    result = refuse_io(diag, path, "cannot read file", errno != 0 ? errno : EIO);
    goto close_stream;
  }
  text[length] = '\0';
  file->text = text;
  file->length = length;
  text = NULL;
close_stream:
  fclose(stream);
out:
  free(text);
  return result;
}

void shipsim__config_file_release(shipsim__config_file *file)
{
  if (file == NULL)
    return;
  if (file->has_document)
    yaml_document_delete(&file->document);
  free(file->text);
  const char *path = file->path;
  memset(file, 0, sizeof *file);
  file->path = path;
}

int shipsim__config_dirname(const char *path, char *buffer, size_t size)
{
  const char *slash = strrchr(path, '/');
  int needed;
  if (slash == NULL)
    needed = snprintf(buffer, size, ".");
  else if (slash == path)
    needed = snprintf(buffer, size, "/");
  else
    needed = snprintf(buffer, size, "%.*s", (int)(slash - path), path);
  return needed < 0 || (size_t)needed >= size ? SHIPSIM_E_RANGE : SHIPSIM_OK;
}

static bool ends_with(const char *text, const char *suffix)
{
  size_t n = strlen(text), m = strlen(suffix);
  return n >= m && strcmp(text + n - m, suffix) == 0;
}

/* buffer = a b c d, or SHIPSIM_E_RANGE when it does not fit. */
static int join(char *buffer, size_t size, const char *a, const char *b, const char *c,
                const char *d)
{
  int needed = snprintf(buffer, size, "%s%s%s%s", a, b, c, d);
  return needed < 0 || (size_t)needed >= size ? SHIPSIM_E_RANGE : SHIPSIM_OK;
}

int shipsim__config_vessel_path(const char *scenario_path, const char *name, char *buffer,
                                size_t size)
{
  char directory[4096];
  int result = shipsim__config_dirname(scenario_path, directory, sizeof directory);
  if (result != SHIPSIM_OK)
    return result;
  if (strchr(name, '/') != NULL || ends_with(name, ".yaml")) {
    if (name[0] == '/')
      return join(buffer, size, name, "", "", "");
    return join(buffer, size, directory, "/", name, "");
  }
  const char *vessel_dir = getenv("SHIPSIM_VESSEL_DIR");
  if (vessel_dir != NULL && vessel_dir[0] != '\0')
    return join(buffer, size, vessel_dir, "/", name, ".yaml");
  return join(buffer, size, directory, "/../vessels/", name, ".yaml");
}

static bool is_regular_file(const char *path)
{
  struct stat info;
  return stat(path, &info) == 0 && S_ISREG(info.st_mode);
}

int shipsim_config_find_file(const char *name, const char *kind, const char *dir_variable,
                             char *buffer, size_t size)
{
  if (name == NULL || name[0] == '\0' || buffer == NULL || size == 0)
    return SHIPSIM_E_INVALID;
  if (is_regular_file(name))
    return join(buffer, size, name, "", "", "");

  const char *suffix = ends_with(name, ".yaml") ? "" : ".yaml";
  char config_kind[4096] = "";
  const char *config_dir = getenv("SHIPSIM_CONFIG_DIR");
  if (config_dir != NULL && config_dir[0] != '\0')
    snprintf(config_kind, sizeof config_kind, "%s/%s", config_dir, kind);
  char here_kind[4096], source_kind[4096];
  snprintf(here_kind, sizeof here_kind, "./config/%s", kind);
  snprintf(source_kind, sizeof source_kind, "%s/%s", SHIPSIM_SOURCE_CONFIG_DIR, kind);
  const char *directories[] = {
    getenv(dir_variable),
    config_kind,
    here_kind,
    source_kind,
  };
  for (size_t i = 0; i < sizeof directories / sizeof directories[0]; i++) {
    char candidate[4096];
    if (directories[i] == NULL || directories[i][0] == '\0')
      continue;
    if (join(candidate, sizeof candidate, directories[i], "/", name, suffix) != SHIPSIM_OK)
      continue;
    if (is_regular_file(candidate))
      return join(buffer, size, candidate, "", "", "");
  }
  return SHIPSIM_E_NOT_FOUND;
}

int shipsim_config_find_scenario(const char *name, char *buffer, size_t size)
{
  return shipsim_config_find_file(name, "scenarios", "SHIPSIM_SCENARIO_DIR", buffer, size);
}
