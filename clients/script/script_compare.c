/*
 * script_compare.c — holding a JSON value from a sample to an expectation (script.h).
 * Pure: no DDS, no I/O.
 *
 *   equals X        number = number (exactly), true/false = boolean, null = null, else the
 *                   string; an enum literal (upper case words joined by '_') also matches
 *                   without its first word (the type's prefix), in any case, with '-' for
 *                   '_': RUN_PAUSED ~ paused, STEERING_NON_FOLLOW_UP ~ non-follow-up
 *   one_of [X, Y]   equals any of them
 *   near A, tol B   |value - A| <= B; near_deg compares the angle difference wrapped to
 *                   [-180, 180] deg, so 359.9 is near 0.1
 *   at_least A      value >= A          at_most A   value <= A
 *   between [A, B]  A <= value <= B
 * Angles on the wire are radians; the _deg forms were converted by the loader and values
 * are shown back in degrees.
 */
#include "script.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shipsim/scalar_math.h"

static bool whole_text_number(const char *text, double *out)
{
  char *end = NULL;
  errno = 0;
  if (text[0] == '\0' || isspace((unsigned char)text[0]))
    return false;
  double v = strtod(text, &end);
  if (end == text || *end != '\0' || errno == ERANGE)
    return false;
  *out = v;
  return true;
}

static bool whole_text_integer(const char *text, long long *out)
{
  char *end = NULL;
  errno = 0;
  if (text[0] == '\0' || isspace((unsigned char)text[0]))
    return false;
  long long v = strtoll(text, &end, 10);
  if (end == text || *end != '\0' || errno == ERANGE)
    return false;
  *out = v;
  return true;
}

static bool text_boolean(const char *text, bool *out)
{
  static const char *const yes[] = {"true", "True", "TRUE"};
  static const char *const no[] = {"false", "False", "FALSE"};
  for (size_t i = 0; i < 3; i++) {
    if (strcmp(text, yes[i]) == 0) {
      *out = true;
      return true;
    }
    if (strcmp(text, no[i]) == 0) {
      *out = false;
      return true;
    }
  }
  return false;
}

static bool enum_literal(const char *s)
{
  if (*s == '\0')
    return false;
  for (; *s != '\0'; s++)
    if (!(isupper((unsigned char)*s) || isdigit((unsigned char)*s) || *s == '_'))
      return false;
  return true;
}

static bool same_word_char(char a, char b)
{
  if (a == '-')
    a = '_';
  if (b == '-')
    b = '_';
  return toupper((unsigned char)a) == toupper((unsigned char)b);
}

static bool same_words(const char *literal, const char *text)
{
  for (; *literal != '\0' && *text != '\0'; literal++, text++)
    if (!same_word_char(*literal, *text))
      return false;
  return *literal == '\0' && *text == '\0';
}

/* "paused" ~ "RUN_PAUSED", "non-follow-up" ~ "STEERING_NON_FOLLOW_UP" (but "follow-up" is
 * not), "run_paused" too: the literal, or the literal without its first word (the enum's
 * prefix), in any case, '-' for '_'. */
static bool matches_literal(const char *literal, const char *text)
{
  if (!enum_literal(literal))
    return false;
  const char *rest = strchr(literal, '_');
  return same_words(literal, text) || (rest != NULL && same_words(rest + 1, text));
}

bool script_value_equals(const json_t *value, const char *text)
{
  if (value == NULL || text == NULL)
    return false;
  switch (json_typeof(value)) {
  case JSON_NULL:
    return strcmp(text, "null") == 0 || strcmp(text, "~") == 0;
  case JSON_TRUE:
  case JSON_FALSE: {
    bool b;
    return text_boolean(text, &b) && b == json_is_true(value);
  }
  case JSON_INTEGER: {
    long long i;
    double d;
    if (whole_text_integer(text, &i))
      return i == (long long)json_integer_value(value);
    return whole_text_number(text, &d) && d == (double)json_integer_value(value);
  }
  case JSON_REAL: {
    double d;
    return whole_text_number(text, &d) && d == json_real_value(value);
  }
  case JSON_STRING: {
    const char *s = json_string_value(value);
    return strcmp(s, text) == 0 || matches_literal(s, text);
  }
  case JSON_OBJECT:
  case JSON_ARRAY:
    break;
  }
  return false;
}

/* %.10g without a trailing exponent surprise for ordinary values. */
static void format_number(double v, char *buffer, size_t size)
{
  snprintf(buffer, size, "%.10g", v);
}

void script_format_value(const json_t *value, bool degrees, char *buffer, size_t size)
{
  char number[64];
  if (value == NULL) {
    snprintf(buffer, size, "nothing");
    return;
  }
  switch (json_typeof(value)) {
  case JSON_NULL:
    snprintf(buffer, size, "null (NaN or infinite on the wire, or undecodable)");
    return;
  case JSON_TRUE:
    snprintf(buffer, size, "true");
    return;
  case JSON_FALSE:
    snprintf(buffer, size, "false");
    return;
  case JSON_INTEGER:
  case JSON_REAL: {
    double v = json_number_value(value);
    if (degrees) {
      format_number(v / SHIPSIM_DEG, number, sizeof number);
      snprintf(buffer, size, "%s deg", number);
    } else if (json_is_integer(value)) {
      snprintf(buffer, size, "%lld", (long long)json_integer_value(value));
    } else {
      format_number(v, number, sizeof number);
      snprintf(buffer, size, "%s", number);
    }
    return;
  }
  case JSON_STRING:
    snprintf(buffer, size, "'%s'", json_string_value(value));
    return;
  case JSON_OBJECT:
    snprintf(buffer, size, "a mapping of %zu members", json_object_size(value));
    return;
  case JSON_ARRAY:
    snprintf(buffer, size, "a list of %zu entries", json_array_size(value));
    return;
  }
  snprintf(buffer, size, "?");
}

static void describe_target(const script_expect *e, char *buffer, size_t size)
{
  const double scale = e->degrees ? 1.0 / SHIPSIM_DEG : 1.0;
  const char *unit = e->degrees ? " deg" : "";
  char a[64], b[64];
  format_number(e->a * scale, a, sizeof a);
  format_number(e->b * scale, b, sizeof b);
  switch (e->comparator) {
  case SCRIPT_EQUALS:
    snprintf(buffer, size, "equals %s", e->texts[0]);
    return;
  case SCRIPT_CONTAINS:
    snprintf(buffer, size, "contains '%s'", e->texts[0]);
    return;
  case SCRIPT_ONE_OF: {
    size_t used = (size_t)snprintf(buffer, size, "one of ");
    for (unsigned i = 0; i < e->text_count && used < size; i++)
      used += (size_t)snprintf(buffer + used, size - used, "%s%s", i > 0 ? ", " : "",
                               e->texts[i]);
    return;
  }
  case SCRIPT_NEAR:
    snprintf(buffer, size, "near %s +/- %s%s", a, b, unit);
    return;
  case SCRIPT_AT_LEAST:
    snprintf(buffer, size, "at least %s%s", a, unit);
    return;
  case SCRIPT_AT_MOST:
    snprintf(buffer, size, "at most %s%s", a, unit);
    return;
  case SCRIPT_BETWEEN:
    snprintf(buffer, size, "between %s and %s%s", a, b, unit);
    return;
  }
  snprintf(buffer, size, "?");
}

bool script_compare(const script_expect *e, const json_t *value, char *seen, size_t seen_size,
                    char *target, size_t target_size)
{
  describe_target(e, target, target_size);
  script_format_value(value, e->degrees && json_is_number(value), seen, seen_size);
  if (value == NULL)
    return false;
  if (e->comparator == SCRIPT_CONTAINS)
    return json_is_string(value) && strstr(json_string_value(value), e->texts[0]) != NULL;
  if (e->comparator == SCRIPT_EQUALS || e->comparator == SCRIPT_ONE_OF) {
    for (unsigned i = 0; i < e->text_count; i++)
      if (script_value_equals(value, e->texts[i]))
        return true;
    return false;
  }
  if (!json_is_number(value))
    return false;
  const double v = json_number_value(value);
  switch (e->comparator) {
  case SCRIPT_NEAR: {
    double difference = v - e->a;
    if (e->degrees)
      difference = remainder(difference, 2.0 * SHIPSIM_PI);
    return fabs(difference) <= e->b;
  }
  case SCRIPT_AT_LEAST:
    return v >= e->a;
  case SCRIPT_AT_MOST:
    return v <= e->a;
  case SCRIPT_BETWEEN:
    return v >= e->a && v <= e->b;
  case SCRIPT_EQUALS:
  case SCRIPT_ONE_OF:
  case SCRIPT_CONTAINS:
    break;
  }
  return false;
}
