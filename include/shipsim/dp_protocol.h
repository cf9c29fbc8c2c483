/*
 * shipsim/dp_protocol.h — the DP console's line protocol: one command per line, from the
 * operator view's command prompt, from stdin (scripts), or scheduled with `at`:
 *
 *   mode standby|joystick|auto-heading|auto-position
 *   joystick SURGE SWAY YAW          fractions of the thrust capacity, -1..1
 *   setpoint NORTH EAST HEADING_DEG  absolute (m, m, deg); in auto-position: a move
 *   move DNORTH DEAST                relative to the present setpoint (m)
 *   heading DEG                      a new heading setpoint (deg)
 *   thruster N on|off                take thruster N into or out of the allocation
 *   limits position WARNING ALARM    m
 *   limits heading WARNING ALARM     deg
 *   status                           one JSON line with the console's state
 *   quit
 *   at T COMMAND...                  run COMMAND when simulation time reaches T (s)
 * Blank lines and lines starting with '#' are ignored. Pure: parsing and applying, no I/O.
 */
#ifndef SHIPSIM_DP_PROTOCOL_H
#define SHIPSIM_DP_PROTOCOL_H

#include <stdbool.h>
#include <stddef.h>

#include "shipsim/dp_console.h"

typedef enum shipsim_dp_verb {
  SHIPSIM_DP_VERB_NONE = 0,   /* blank or comment */
  SHIPSIM_DP_VERB_MODE,
  SHIPSIM_DP_VERB_JOYSTICK,
  SHIPSIM_DP_VERB_SETPOINT,
  SHIPSIM_DP_VERB_MOVE,
  SHIPSIM_DP_VERB_HEADING,
  SHIPSIM_DP_VERB_THRUSTER,
  SHIPSIM_DP_VERB_LIMITS_POSITION,
  SHIPSIM_DP_VERB_LIMITS_HEADING,
  SHIPSIM_DP_VERB_STATUS,
  SHIPSIM_DP_VERB_QUIT,
  SHIPSIM_DP_VERB_CONTROL     /* ask the server for the thrusters again */
} shipsim_dp_verb;

typedef struct shipsim_dp_command {
  shipsim_dp_verb verb;
  bool scheduled;             /* `at T ...` */
  double at;                  /* s */
  int mode;                   /* shipsim_dp_mode */
  double value[3];
  unsigned index;
  bool on;
} shipsim_dp_command;

/* Parse one line. Returns SHIPSIM_OK, or SHIPSIM_E_INVALID with a reason in error. */
int shipsim_dp_command_parse(const char *line, shipsim_dp_command *out, char *error,
                             size_t error_size);

/* Apply a parsed command (not STATUS, QUIT, CONTROL or a scheduled one) to the console; a reply
 * for the operator in reply. Returns SHIPSIM_OK or the console's refusal. */
int shipsim_dp_command_apply(shipsim_dp_console *console, const shipsim_dp_command *command,
                             char *reply, size_t reply_size);

/* One JSON line of the console's state (mode, estimate, setpoint, deviation, tau, thrusters,
 * active alarms) into buffer, without a newline. */
void shipsim_dp_status_json(const shipsim_dp_console *console, char *buffer, size_t size);

#endif
