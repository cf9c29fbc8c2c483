/*
 * check_common.h — what the checks of meaning share (vessel_config_check.c,
 * vessel_config_check_sea.c, scenario_check.c, environment_check.c, wave_check.c);
 * internal to server/core: refusing a value with its field path and a message for a
 * person, and the usual tests of a number.
 *
 * A refusal sets diag->field and diag->message (file and line are the loader's to add;
 * NULL diag is allowed) and returns `code`, the error its check reports:
 * SHIPSIM_E_CONFIG for vessels and scenarios, SHIPSIM_E_RANGE for environments and sea
 * systems. Each file binds its code once, e.g.
 *
 *     #define refuse(...) shipsim__refuse(SHIPSIM_E_CONFIG, __VA_ARGS__)
 *
 * The field is "base.member", or member alone when base is "".
 */
#ifndef SHIPSIM_CORE_CHECK_COMMON_H
#define SHIPSIM_CORE_CHECK_COMMON_H

#include <stdbool.h>
#include <stddef.h>

#include "shipsim/error.h"

/* A field path being built, e.g. "propulsors[3].telegraph[2]". */
typedef char shipsim__field_path[96];

/* true for NULL and for "". */
bool shipsim__is_blank(const char *text);

/* Refuse with field base.member and a printf-style message; returns code. */
int shipsim__refuse(int code, shipsim_diagnostic *diag, const char *base, const char *member,
                    const char *format, ...) __attribute__((format(printf, 5, 6)));

/*
 * Append printf-style text at buffer + used (used < size), cut to fit, for the lists in
 * messages ("known models: fossen, mmg"). Returns the new length: size or more once the
 * text did not fit (or could not be formatted), so a loop can go on while used < size.
 */
size_t shipsim__append(char *buffer, size_t size, size_t used, const char *format, ...)
    __attribute__((format(printf, 4, 5)));

/* SHIPSIM_OK for a finite value, else the refusal "must be a finite number, got V". */
int shipsim__check_finite(int code, double value, const char *base, const char *member,
                          shipsim_diagnostic *diag);

/*
 * SHIPSIM_OK for a finite value with low <= value <= high; else the refusal of
 * shipsim__check_finite, or "must be between LOW and HIGH UNIT, got V".
 */
int shipsim__check_between(int code, double value, double low, double high, const char *unit,
                           const char *base, const char *member, shipsim_diagnostic *diag);

#endif
