/*
 * test_platform_config.c — the platform file: the shipped hexapod loads with the values
 * it says, left-out keys take their documented defaults, and each kind of mistake is
 * refused with the file, the line and the field.
 *
 * Each mistake is the shipped file with one line replaced, written to a temporary file;
 * the line asserted is the line of that replacement.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "platform_config.h"
#include "test_assert.h"
#include "shipsim/scalar_math.h"

static char shipped[4096];

static char *read_all(const char *path)
{
  FILE *f = fopen(path, "rb");
  assert_non_null(f);
  static char text[65536];
  size_t n = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  text[n] = '\0';
  return text;
}

/* Open a new temporary file for writing; its name goes into path. */
static FILE *temp_file(char *path, size_t size)
{
  const char *tmp = getenv("TMPDIR");
  snprintf(path, size, "%s/platform-XXXXXX", tmp != NULL && tmp[0] != '\0' ? tmp : "/tmp");
  int fd = mkstemp(path);
  assert_true(fd >= 0);
  FILE *f = fdopen(fd, "w");
  assert_non_null(f);
  return f;
}

/*
 * Write the shipped file with the first line starting with `old` (after indentation)
 * replaced by `replacement` (a whole line, without its newline; "" deletes the line) to
 * a temporary file named in path. Returns the 1-based line of the replacement.
 */
static unsigned edited_copy(const char *old, const char *replacement, char *path, size_t size)
{
  const char *text = read_all(shipped);
  const char *at = NULL;
  for (const char *line = text; *line != '\0';) {
    const char *start = line + strspn(line, " ");
    if (strncmp(start, old, strlen(old)) == 0) {
      at = line;
      break;
    }
    const char *next = strchr(line, '\n');
    if (next == NULL)
      break;
    line = next + 1;
  }
  if (at == NULL)
    fail_msg("no line starting with '%s' in %s", old, shipped);
  unsigned number = 1;
  for (const char *p = text; p < at; p++)
    number += *p == '\n';
  const char *end = strchr(at, '\n');
  FILE *f = temp_file(path, size);
  fwrite(text, 1, (size_t)(at - text), f);
  if (replacement[0] != '\0')
    fprintf(f, "%s\n", replacement);
  if (end != NULL)
    fputs(end + 1, f);
  fclose(f);
  return number;
}

/* The 1-based line of the shipped file that starts with `start` (after indentation). */
static unsigned line_of(const char *start)
{
  const char *text = read_all(shipped);
  unsigned number = 1;
  for (const char *line = text; *line != '\0'; number++) {
    if (strncmp(line + strspn(line, " "), start, strlen(start)) == 0)
      return number;
    const char *next = strchr(line, '\n');
    if (next == NULL)
      break;
    line = next + 1;
  }
  fail_msg("no line starting with '%s'", start);
  return 0;
}

/* Load the shipped file with one line replaced; expect the refusal at `line` (0: the
 * line replaced) naming `field`, its message containing `words` (NULL: any). */
static void refused_at(const char *old, const char *replacement, unsigned expected_line,
                       const char *field, const char *words)
{
  char path[4096];
  unsigned line = edited_copy(old, replacement, path, sizeof path);
  if (expected_line != 0)
    line = expected_line;
  shipsim_platform_config *c = NULL;
  shipsim_diagnostic diag;
  int result = shipsim_platform_config_load(path, &c, &diag);
  char message[1024];
  shipsim_diagnostic_format(&diag, message, sizeof message);
  print_message("%s\n", message);
  unlink(path);
  assert_int_equal(result, SHIPSIM_E_CONFIG);
  assert_null(c);
  assert_string_equal(diag.file, path);
  assert_int_equal(diag.line, line);
  assert_string_equal(diag.field, field);
  if (words != NULL && strstr(diag.message, words) == NULL)
    fail_msg("'%s' does not say '%s'", diag.message, words);
}

static void refused(const char *old, const char *replacement, const char *field,
                    const char *words)
{
  refused_at(old, replacement, 0, field, words);
}

static int find_shipped(void **state)
{
  (void)state;
  return shipsim_platform_config_find("hexapod-1500", shipped, sizeof shipped) == SHIPSIM_OK ? 0 : -1;
}

static void shipped_platform_loads(void **state)
{
  (void)state;
  shipsim_platform_config *c = NULL;
  shipsim_diagnostic diag;
  assert_int_equal(shipsim_platform_config_load(shipped, &c, &diag), SHIPSIM_OK);
  assert_string_equal(c->name, "hexapod-1500");
  assert_near(c->geometry.base[3][1], 0.6994, 0.0);
  assert_near(c->geometry.platform[5][1], -0.5706, 0.0);
  assert_near(c->geometry.max_velocity, 0.5, 0.0);
  assert_near(c->workspace[3], 20.0 * SHIPSIM_DEG, 1e-15);
  assert_near(c->cue_point[2], -24.0, 0.0);
  assert_near(c->washout.tilt_rate_limit, 3.0 * SHIPSIM_DEG, 1e-15);
  assert_near(c->washout.translation_omega[2], 3.5, 0.0);
  for (int i = 0; i < 6; i++)
    assert_near(c->neutral_lengths[i], 1.1105, 5e-4);
  shipsim_platform_config_free(&c);
  assert_null(c);
}

static void left_out_keys_take_the_defaults(void **state)
{
  (void)state;
  /* without the whole cueing section the defaults are those the file lists */
  char path[4096];
  const char *text = read_all(shipped);
  const char *cut = strstr(text, "\ncueing:");
  const char *resume = strstr(text, "\nreplication:");
  assert_non_null(cut);
  assert_non_null(resume);
  FILE *f = temp_file(path, sizeof path);
  fwrite(text, 1, (size_t)(cut - text) + 1, f);
  fputs(resume + 1, f);
  fclose(f);
  shipsim_platform_config *with = NULL, *without = NULL;
  shipsim_diagnostic diag;
  assert_int_equal(shipsim_platform_config_load(shipped, &with, &diag), SHIPSIM_OK);
  assert_int_equal(shipsim_platform_config_load(path, &without, &diag), SHIPSIM_OK);
  unlink(path);
  assert_memory_equal(&with->washout, &without->washout, sizeof with->washout);
  shipsim_platform_config_free(&with);
  shipsim_platform_config_free(&without);
}

static void unknown_key(void **state)
{
  (void)state;
  refused("max_velocity:", "  max_speed: 0.5", "legs.max_speed", NULL);
}

static void missing_key(void **state)
{
  (void)state;
  /* a missing key is reported at its mapping */
  refused_at("max_acceleration:", "", line_of("legs:"), "legs.max_acceleration", "missing");
}

static void loose_number(void **state)
{
  (void)state;
  refused("max_velocity:", "  max_velocity: 0,5", "legs.max_velocity", "a number");
}

static void joint_with_two_coordinates(void **state)
{
  (void)state;
  refused("- [0.8889, 0.1408", "    - [0.8889, 0.1408]", "geometry.base_joints[1]", NULL);
}

static void stroke_upside_down(void **state)
{
  (void)state;
  refused("max_length:", "  max_length: 0.80", "legs.max_length", "min_length");
}

static void neutral_outside_the_stroke(void **state)
{
  (void)state;
  refused("min_length:", "  min_length: 1.15", "legs.min_length", "neutral pose");
}

static void singular_geometry(void **state)
{
  (void)state;
  /* every platform joint straight above its base joint: six parallel legs, which cannot
   * hold the platform sideways */
  char path[4096];
  char copy[65536];
  snprintf(copy, sizeof copy, "%s", read_all(shipped));
  char *base = strstr(copy, "base_joints:"), *joints = strstr(copy, "platform_joints:");
  assert_non_null(base);
  assert_non_null(joints);
  for (int i = 0; i < 6; i++) {
    double x, y, z;
    base = strchr(base, '[');
    assert_int_equal(sscanf(base, "[%lf, %lf, %lf]", &x, &y, &z), 3);
    base = strchr(base, ']');
    char *open = strchr(joints, '['), *close = strchr(open, ']');
    char point[64];
    int n = snprintf(point, sizeof point, "[%.4f, %.4f, 0", x, y);
    assert_true(n <= close - open);
    memset(open, ' ', (size_t)(close - open));
    memcpy(open, point, (size_t)n);
    joints = close;
  }
  FILE *f = temp_file(path, sizeof path);
  fputs(copy, f);
  fclose(f);
  shipsim_platform_config *c = NULL;
  shipsim_diagnostic diag;
  assert_int_equal(shipsim_platform_config_load(path, &c, &diag), SHIPSIM_E_CONFIG);
  unlink(path);
  assert_string_equal(diag.field, "geometry");
  assert_non_null(strstr(diag.message, "singular"));
}

static void tilt_rate_negative(void **state)
{
  (void)state;
  refused("tilt_rate_limit_deg_s:", "  tilt_rate_limit_deg_s: -3", "cueing.tilt_rate_limit_deg_s",
          "deg/s");
}

static void axis_value_out_of_range(void **state)
{
  (void)state;
  refused("translation_zeta:", "  translation_zeta: [1.0, 0.0, 1.0]", "cueing.translation_zeta[1]",
          NULL);
}

static void not_a_boolean(void **state)
{
  (void)state;
  refused("tilt_coordination:", "  tilt_coordination: perhaps", "cueing.tilt_coordination",
          "true or false");
}

static void workspace_angle_too_large(void **state)
{
  (void)state;
  refused("roll_deg:", "  roll_deg: 60", "workspace.roll_deg", "45");
}

static void ramp_too_short(void **state)
{
  (void)state;
  refused("engage_time:", "  engage_time: 0.1", "safety.engage_time", ">= 0.5");
}

static void missing_file(void **state)
{
  (void)state;
  shipsim_platform_config *c = NULL;
  shipsim_diagnostic diag;
  assert_int_equal(shipsim_platform_config_load("/nonexistent/p.yaml", &c, &diag), SHIPSIM_E_IO);
  assert_string_equal(diag.file, "/nonexistent/p.yaml");
  assert_int_equal(shipsim_platform_config_find("no-such-platform", shipped + 0, 0),
                   SHIPSIM_E_INVALID);
  char buffer[256];
  assert_int_equal(shipsim_platform_config_find("no-such-platform", buffer, sizeof buffer),
                   SHIPSIM_E_NOT_FOUND);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(shipped_platform_loads),
      cmocka_unit_test(left_out_keys_take_the_defaults),
      cmocka_unit_test(unknown_key),
      cmocka_unit_test(missing_key),
      cmocka_unit_test(loose_number),
      cmocka_unit_test(joint_with_two_coordinates),
      cmocka_unit_test(stroke_upside_down),
      cmocka_unit_test(neutral_outside_the_stroke),
      cmocka_unit_test(singular_geometry),
      cmocka_unit_test(tilt_rate_negative),
      cmocka_unit_test(axis_value_out_of_range),
      cmocka_unit_test(not_a_boolean),
      cmocka_unit_test(workspace_angle_too_large),
      cmocka_unit_test(ramp_too_short),
      cmocka_unit_test(missing_file),
  };
  return cmocka_run_group_tests(tests, find_shipped, NULL);
}
