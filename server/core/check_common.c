/* check_common.c — refusals and number tests of the checks of meaning (check_common.h). */
#include "check_common.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

bool shipsim__is_blank(const char *text)
{
  return text == NULL || text[0] == '\0';
}

int shipsim__refuse(int code, shipsim_diagnostic *diag, const char *base, const char *member,
                    const char *format, ...)
{
  char field[sizeof diag->field];
  char message[sizeof diag->message];
  va_list args;
  va_start(args, format);
  vsnprintf(message, sizeof message, format, args);
  va_end(args);
  if (snprintf(field, sizeof field, "%s%s%s", base, base[0] != '\0' ? "." : "", member) < 0)
    field[0] = '\0';
  shipsim_diagnostic_set(diag, field, "%s", message);
  return code;
}

size_t shipsim__append(char *buffer, size_t size, size_t used, const char *format, ...)
{
  va_list args;
  va_start(args, format);
  int written = vsnprintf(buffer + used, size - used, format, args);
  va_end(args);
  return written < 0 ? size : used + (size_t)written;
}

int shipsim__check_finite(int code, double value, const char *base, const char *member,
                          shipsim_diagnostic *diag)
{
  if (isfinite(value))
    return SHIPSIM_OK;
  return shipsim__refuse(code, diag, base, member, "must be a finite number, got %g", value);
}

int shipsim__check_between(int code, double value, double low, double high, const char *unit,
                           const char *base, const char *member, shipsim_diagnostic *diag)
{
  int result = shipsim__check_finite(code, value, base, member, diag);
  if (result != SHIPSIM_OK || (value >= low && value <= high))
    return result;
  return shipsim__refuse(code, diag, base, member, "must be between %g and %g %s, got %g",
                         low, high, unit, value);
}
