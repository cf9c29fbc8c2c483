/* helm_protocol.c — the helm's line protocol as actions (helm.h). Pure. */
#include "helm.h"

#include "client_text.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "shipsim/scalar_math.h"

#define MAX_WORDS 6

const char helm_protocol_help[] =
    "  rudder DEG               follow-up: rudder order, + starboard / - port\n"
    "  tiller port|stbd|hold    non-follow-up: move the rudder to port / starboard / stop\n"
    "  heading DEG [ROT [LIM]]  autopilot to heading DEG, rate-of-turn limit ROT deg/min,\n"
    "                           rudder limit LIM deg (0 or left out: the vessel's default)\n"
    "  rot-limit ROT            autopilot: rate-of-turn limit, deg/min\n"
    "  rudder-limit LIM         autopilot: rudder limit, deg\n"
    "  mode fu|nfu|ap           switch steering mode bumplessly (ap holds the present heading)\n"
    "  telegraph STEP [P]       telegraph step of the vessel's table, on propulsor P (default:\n"
    "                           every propulsor with a telegraph)\n"
    "  rpm RPM [P]              shaft speed of propulsor P (default 0), rev/min\n"
    "  take [GROUP]             ask for control (default: steering and the engines)\n"
    "  release [GROUP]          give control back (default: all this console holds)\n"
    "  status                   one line: time, heading, rate of turn, speeds, rudder, rpm\n"
    "  wait S                   wait S seconds (wall clock), keeping the station alive\n"
    "  quit                     release control and stop\n";


static bool integer(const char *text, long lo, long hi, int *out)
{
  long v;
  if (!shipsim_text_integer(text, lo, hi, &v))
    return false;
  *out = (int)v;
  return true;
}

static bool is(const char *word, const char *a, const char *b)
{
  return strcmp(word, a) == 0 || (b != NULL && strcmp(word, b) == 0);
}

/* Numbers given by a person may be anything finite; the server judges the limits. */
#define ANY 1e9

int helm_parse_line(const char *line, helm_action *out, char *error, size_t size)
{
  char copy[256];
  char *words[MAX_WORDS + 1];
  int n = 0;
  memset(out, 0, sizeof *out);
  out->propulsor = -1;
  snprintf(copy, sizeof copy, "%s", line);
  char *hash = strchr(copy, '#');
  if (hash != NULL)
    *hash = '\0';
  for (char *w = strtok(copy, " \t\r\n"); w != NULL; w = strtok(NULL, " \t\r\n")) {
    if (n == MAX_WORDS)
      return shipsim_text_error(error, size, "too many words in '%s'", line);
    words[n++] = w;
  }
  if (n == 0)
    return 0;
  const char *w = words[0];
  for (char *c = words[0]; *c != '\0'; c++)
    *c = (char)tolower((unsigned char)*c);
  double v = 0.0;
  if (is(w, "rudder", NULL)) {
    if (n != 2 || !shipsim_text_number(words[1], -ANY, ANY, &v))
      return shipsim_text_error(error, size, "%s: expected 'rudder DEG'", w);
    out->kind = HELM_RUDDER;
    out->value = v * SHIPSIM_DEG;
    return 1;
  }
  if (is(w, "tiller", NULL)) {
    out->kind = HELM_TILLER;
    if (n == 2 && is(words[1], "port", "p"))
      out->step = -1;
    else if (n == 2 && is(words[1], "stbd", "starboard"))
      out->step = 1;
    else if (n == 2 && is(words[1], "hold", "0"))
      out->step = 0;
    else
      return shipsim_text_error(error, size, "%s: expected 'tiller port|stbd|hold'", w);
    return 1;
  }
  if (is(w, "heading", NULL)) {
    double rot = 0.0, limit = 0.0;
    if (n < 2 || n > 4 || !shipsim_text_number(words[1], -ANY, ANY, &v) ||
        (n > 2 && !shipsim_text_number(words[2], -ANY, ANY, &rot)) ||
        (n > 3 && !shipsim_text_number(words[3], -ANY, ANY, &limit)))
      return shipsim_text_error(error, size, "%s: expected 'heading DEG [ROT_DEG_PER_MIN [RUDDER_LIMIT_DEG]]'",
                 w);
    out->kind = HELM_HEADING;
    out->value = v * SHIPSIM_DEG;
    out->has_rot = n > 2;
    out->rot = rot * SHIPSIM_DEG / 60.0;
    out->has_rudder_limit = n > 3;
    out->rudder_limit = limit * SHIPSIM_DEG;
    return 1;
  }
  if (is(w, "rot-limit", "rudder-limit")) {
    if (n != 2 || !shipsim_text_number(words[1], -ANY, ANY, &v))
      return shipsim_text_error(error, size, "%s: expected a number", w);
    const bool rot = is(w, "rot-limit", NULL);
    out->kind = rot ? HELM_ROT_LIMIT : HELM_RUDDER_LIMIT;
    out->value = rot ? v * SHIPSIM_DEG / 60.0 : v * SHIPSIM_DEG;
    return 1;
  }
  if (is(w, "mode", NULL)) {
    out->kind = HELM_MODE;
    if (n == 2 && is(words[1], "fu", "follow-up"))
      out->mode = HELM_FOLLOW_UP;
    else if (n == 2 && is(words[1], "nfu", "non-follow-up"))
      out->mode = HELM_NON_FOLLOW_UP;
    else if (n == 2 && is(words[1], "ap", "autopilot"))
      out->mode = HELM_AUTOPILOT;
    else
      return shipsim_text_error(error, size, "%s: expected 'mode fu|nfu|ap'", w);
    return 1;
  }
  if (is(w, "telegraph", "rpm")) {
    const bool rpm = is(w, "rpm", NULL);
    int p = -1;
    if (n < 2 || n > 3 || (n == 3 && !integer(words[2], 0, HELM_MAX_PROPULSORS - 1, &p)))
      return shipsim_text_error(error, size, "%s: expected a value and an optional propulsor index", w);
    if (rpm ? !shipsim_text_number(words[1], -ANY, ANY, &v)
            : !integer(words[1], -1000, 1000, &out->step))
      return shipsim_text_error(error, size, "%s: expected %s", w, rpm ? "rev/min" : "a telegraph step");
    out->kind = rpm ? HELM_RPM : HELM_TELEGRAPH;
    out->value = v;
    out->propulsor = p;
    return 1;
  }
  if (is(w, "take", "release")) {
    if (n > 2)
      return shipsim_text_error(error, size, "%s: expected at most one group", w);
    out->kind = is(w, "take", NULL) ? HELM_TAKE : HELM_RELEASE;
    snprintf(out->group, sizeof out->group, "%s", n == 2 ? words[1] : "");
    return 1;
  }
  if (is(w, "wait", NULL)) {
    if (n != 2 || !shipsim_text_number(words[1], 0.0, 3600.0, &out->value))
      return shipsim_text_error(error, size, "%s: expected seconds from 0 to 3600", w);
    out->kind = HELM_WAIT;
    return 1;
  }
  if (is(w, "status", "quit") || is(w, "exit", NULL)) {
    if (n != 1)
      return shipsim_text_error(error, size, "%s takes no arguments", w);
    out->kind = is(w, "status", NULL) ? HELM_STATUS : HELM_QUIT;
    return 1;
  }
  return shipsim_text_error(error, size, "unknown order '%s' (rudder, tiller, heading, rot-limit, "
             "rudder-limit, mode, telegraph, rpm, take, release, status, wait, quit)", w);
}
