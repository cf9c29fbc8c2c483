/*
 * dp_protocol.c — the DP console's line protocol (shipsim/dp_protocol.h): parse a line,
 * apply it to the console, and the status line.
 */
#include "shipsim/dp_protocol.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shipsim/scalar_math.h"

#define MAX_WORDS 8

static int fail(char *error, size_t size, const char *format, ...)
    __attribute__((format(printf, 3, 4)));

static int fail(char *error, size_t size, const char *format, ...)
{
  va_list ap;
  va_start(ap, format);
  vsnprintf(error, size, format, ap);
  va_end(ap);
  return SHIPSIM_E_INVALID;
}

static bool number(const char *text, double *out)
{
  char *end = NULL;
  errno = 0;
  double v = strtod(text, &end);
  if (end == text || *end != '\0' || errno != 0 || !isfinite(v))
    return false;
  *out = v;
  return true;
}

static unsigned split(char *line, char *words[MAX_WORDS])
{
  unsigned n = 0;
  for (char *save = NULL, *w = strtok_r(line, " \t\r\n", &save); w != NULL && n < MAX_WORDS;
       w = strtok_r(NULL, " \t\r\n", &save))
    words[n++] = w;
  return n;
}

static int numbers(char **words, unsigned count, unsigned want, double *out, char *error,
                   size_t size, const char *verb)
{
  if (count != want) {
    snprintf(error, size, "'%s' takes %u number%s", verb, want, want == 1 ? "" : "s");
    return SHIPSIM_E_INVALID;
  }
  for (unsigned i = 0; i < want; i++)
    if (!number(words[i], &out[i]))
      return fail(error, size, "'%s' is not a number", words[i]);
  return SHIPSIM_OK;
}

int shipsim_dp_command_parse(const char *text, shipsim_dp_command *out, char *error,
                             size_t error_size)
{
  char line[512];
  memset(out, 0, sizeof *out);
  snprintf(line, sizeof line, "%s", text);
  char *words[MAX_WORDS];
  unsigned n = split(line, words);
  if (n == 0 || words[0][0] == '#')
    return SHIPSIM_OK;
  unsigned first = 0;
  if (strcmp(words[0], "at") == 0) {
    if (n < 3 || !number(words[1], &out->at) || out->at < 0.0)
      return fail(error, error_size, "%s", "'at' takes a time (s) and a command");
    out->scheduled = true;
    first = 2;
  }
  const char *verb = words[first];
  char **args = words + first + 1;
  const unsigned count = n - first - 1;
  if (strcmp(verb, "mode") == 0) {
    if (count != 1 || (out->mode = shipsim_dp_mode_parse(args[0])) < 0 ||
        out->mode == SHIPSIM_DP_MOVE)
      return fail(error, error_size, "%s",
                  "'mode' takes standby, joystick, auto-heading or auto-position");
    out->verb = SHIPSIM_DP_VERB_MODE;
    return SHIPSIM_OK;
  }
  if (strcmp(verb, "joystick") == 0) {
    out->verb = SHIPSIM_DP_VERB_JOYSTICK;
    int rc = numbers(args, count, 3, out->value, error, error_size, verb);
    for (int i = 0; rc == SHIPSIM_OK && i < 3; i++)
      if (fabs(out->value[i]) > 1.0)
        rc = fail(error, error_size, "%s", "joystick demands are fractions from -1 to 1");
    return rc;
  }
  if (strcmp(verb, "setpoint") == 0) {
    out->verb = SHIPSIM_DP_VERB_SETPOINT;
    return numbers(args, count, 3, out->value, error, error_size, verb);
  }
  if (strcmp(verb, "move") == 0) {
    out->verb = SHIPSIM_DP_VERB_MOVE;
    return numbers(args, count, 2, out->value, error, error_size, verb);
  }
  if (strcmp(verb, "heading") == 0) {
    out->verb = SHIPSIM_DP_VERB_HEADING;
    return numbers(args, count, 1, out->value, error, error_size, verb);
  }
  if (strcmp(verb, "thruster") == 0) {
    double index = 0.0;
    if (count != 2 || !number(args[0], &index) || index < 0.0 || index >= SHIPSIM_DP_MAX_THRUSTERS ||
        index != floor(index) || (strcmp(args[1], "on") != 0 && strcmp(args[1], "off") != 0))
      return fail(error, error_size, "%s", "'thruster' takes an index and on or off");
    out->verb = SHIPSIM_DP_VERB_THRUSTER;
    out->index = (unsigned)index;
    out->on = strcmp(args[1], "on") == 0;
    return SHIPSIM_OK;
  }
  if (strcmp(verb, "limits") == 0) {
    if (count != 3 || (strcmp(args[0], "position") != 0 && strcmp(args[0], "heading") != 0))
      return fail(error, error_size, "%s", "'limits' takes position|heading WARNING ALARM");
    out->verb = strcmp(args[0], "position") == 0 ? SHIPSIM_DP_VERB_LIMITS_POSITION
                                                 : SHIPSIM_DP_VERB_LIMITS_HEADING;
    int rc = numbers(args + 1, 2, 2, out->value, error, error_size, "limits");
    if (rc == SHIPSIM_OK && !(out->value[0] > 0.0 && out->value[1] > out->value[0]))
      rc = fail(error, error_size, "%s", "limits need 0 < WARNING < ALARM");
    return rc;
  }
  if (strcmp(verb, "status") == 0 && count == 0) {
    out->verb = SHIPSIM_DP_VERB_STATUS;
    return SHIPSIM_OK;
  }
  if (strcmp(verb, "quit") == 0 && count == 0) {
    out->verb = SHIPSIM_DP_VERB_QUIT;
    return SHIPSIM_OK;
  }
  if (strcmp(verb, "control") == 0 && count == 0) {
    out->verb = SHIPSIM_DP_VERB_CONTROL;
    return SHIPSIM_OK;
  }
  return fail(error, error_size, "unknown command '%s' (mode, joystick, setpoint, move, heading, "
                                 "thruster, limits, status, control, quit, at)", verb);
}

int shipsim_dp_command_apply(shipsim_dp_console *c, const shipsim_dp_command *cmd, char *reply,
                             size_t size)
{
  char why[160] = "";
  int rc = SHIPSIM_OK;
  const double *v = cmd->value;
  switch (cmd->verb) {
  case SHIPSIM_DP_VERB_MODE:
    rc = shipsim_dp_console_set_mode(c, (shipsim_dp_mode)cmd->mode, why, sizeof why);
    if (rc == SHIPSIM_OK && !c->mode_pending)
      snprintf(why, sizeof why, "mode %s", shipsim_dp_mode_name(c->mode));
    break;
  case SHIPSIM_DP_VERB_JOYSTICK:
    shipsim_dp_console_set_joystick(c, v[0], v[1], v[2]);
    snprintf(why, sizeof why, "joystick %.2f %.2f %.2f", v[0], v[1], v[2]);
    break;
  case SHIPSIM_DP_VERB_SETPOINT:
    rc = shipsim_dp_console_set_setpoint(c, v[0], v[1], v[2] * SHIPSIM_DEG, why, sizeof why);
    if (rc == SHIPSIM_OK)
      snprintf(why, sizeof why, "setpoint %.1f m N, %.1f m E, %.1f deg", v[0], v[1], v[2]);
    break;
  case SHIPSIM_DP_VERB_MOVE:
    rc = shipsim_dp_console_set_setpoint(c, c->reference.target[0] + v[0],
                                         c->reference.target[1] + v[1], c->reference.target[2],
                                         why, sizeof why);
    if (rc == SHIPSIM_OK)
      snprintf(why, sizeof why, "moving %.1f m N, %.1f m E", v[0], v[1]);
    break;
  case SHIPSIM_DP_VERB_HEADING:
    rc = shipsim_dp_console_set_setpoint(c, c->reference.target[0], c->reference.target[1],
                                         v[0] * SHIPSIM_DEG, why, sizeof why);
    if (rc == SHIPSIM_OK)
      snprintf(why, sizeof why, "heading %.1f deg", v[0]);
    break;
  case SHIPSIM_DP_VERB_THRUSTER:
    if (cmd->index >= c->model.thruster_count) {
      snprintf(why, sizeof why, "there is no thruster %u (0..%u)", cmd->index,
               c->model.thruster_count - 1);
      rc = SHIPSIM_E_RANGE;
      break;
    }
    shipsim_dp_console_set_thruster(c, cmd->index, cmd->on);
    snprintf(why, sizeof why, "thruster %u %s", cmd->index, cmd->on ? "on" : "off");
    break;
  case SHIPSIM_DP_VERB_LIMITS_POSITION:
    c->settings.position_warning = v[0];
    c->settings.position_alarm = v[1];
    snprintf(why, sizeof why, "position limits %.1f m, %.1f m", v[0], v[1]);
    break;
  case SHIPSIM_DP_VERB_LIMITS_HEADING:
    c->settings.heading_warning = v[0] * SHIPSIM_DEG;
    c->settings.heading_alarm = v[1] * SHIPSIM_DEG;
    snprintf(why, sizeof why, "heading limits %.1f deg, %.1f deg", v[0], v[1]);
    break;
  case SHIPSIM_DP_VERB_NONE:
  case SHIPSIM_DP_VERB_STATUS:
  case SHIPSIM_DP_VERB_QUIT:
  case SHIPSIM_DP_VERB_CONTROL:
    break;
  }
  snprintf(reply, size, "%s", why);
  return rc;
}

void shipsim_dp_status_json(const shipsim_dp_console *c, char *buffer, size_t size)
{
  double distance, heading;
  shipsim_dp_console_deviation(c, &distance, &heading);
  size_t used = 0;
#define ADD(...)                                                                              \
  do {                                                                                        \
    int k = snprintf(buffer + used, used < size ? size - used : 0, __VA_ARGS__);              \
    if (k > 0)                                                                                \
      used += (size_t)k;                                                                      \
  } while (0)
  ADD("{\"time\": %.2f, \"mode\": \"%s\", \"north\": %.3f, \"east\": %.3f, \"heading_deg\": %.3f, "
      "\"setpoint\": [%.3f, %.3f, %.3f], \"deviation_m\": %.3f, \"heading_deviation_deg\": %.3f, "
      "\"tau\": [%.0f, %.0f, %.0f], \"saturated\": %s, \"capacity_saturated\": %s, "
      "\"thrusters\": [",
      c->time, shipsim_dp_mode_name(c->mode), c->observer.eta[0], c->observer.eta[1],
      fmod(c->observer.eta[2] / SHIPSIM_DEG + 360.0, 360.0), c->reference.target[0],
      c->reference.target[1], fmod(c->reference.target[2] / SHIPSIM_DEG + 360.0, 360.0), distance,
      heading / SHIPSIM_DEG, c->tau[0], c->tau[1], c->tau[2],
      c->allocation.saturated ? "true" : "false",
      c->allocation.capacity_saturated ? "true" : "false");
  for (unsigned j = 0; j < c->model.thruster_count; j++)
    ADD("%s{\"thrust\": %.0f, \"rpm\": %.1f, \"azimuth_deg\": %.1f, \"in_use\": %s}",
        j > 0 ? ", " : "", c->allocation.thrust[j], c->allocation.rpm[j],
        c->allocation.azimuth[j] / SHIPSIM_DEG, c->model.thrusters[j].available ? "true" : "false");
  ADD("], \"alarms\": [");
  bool first = true;
  for (unsigned a = 0; a < SHIPSIM_DP_ALARM_COUNT; a++)
    if (c->alarm_active[a]) {
      ADD("%s\"%s\"", first ? "" : ", ", shipsim_dp_alarm_name((shipsim_dp_alarm)a));
      first = false;
    }
  ADD("]}");
#undef ADD
}
