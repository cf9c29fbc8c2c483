/*
 * shipsim/dp_console.h — the DP console without its transport: sensor readings and
 * thruster feedback in, thruster orders out, with the operator's modes and the alarms.
 * shipsim-dp (DDS) and the in-process bench and tuner drive the same code.
 *
 * Each control step (shipsim_dp_console_step, typically 10 Hz):
 *   1. which measurements count (quality, age, frozen-output and innovation tests),
 *   2. the observer advances with the thrust the thrusters gave (from their feedback),
 *   3. the reference model advances towards the setpoint (auto modes),
 *   4. the controller (or the joystick) gives tau, the allocation the orders,
 *   5. the alarms are updated.
 *
 * Modes: STANDBY (no orders), JOYSTICK (tau from the joystick), AUTO_HEADING (heading held
 * by the controller, surge and sway from the joystick), AUTO_POSITION (all three held),
 * MOVE (auto position while the reference model travels to a new setpoint; back to
 * AUTO_POSITION on arrival). Every transfer is bumpless: entering an auto mode presets
 * the integral so the first output equals the last, and leaving one ramps from the last
 * output to the joystick's over joystick_ramp seconds.
 */
#ifndef SHIPSIM_DP_CONSOLE_H
#define SHIPSIM_DP_CONSOLE_H

#include <stdbool.h>
#include <stdint.h>

#include "shipsim/dp_allocation.h"
#include "shipsim/dp_controller.h"
#include "shipsim/dp_model.h"
#include "shipsim/dp_observer.h"
#include "shipsim/dp_reference.h"
#include "shipsim/sensors.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum shipsim_dp_mode {
  SHIPSIM_DP_STANDBY = 0,
  SHIPSIM_DP_JOYSTICK = 1,
  SHIPSIM_DP_AUTO_HEADING = 2,
  SHIPSIM_DP_AUTO_POSITION = 3,
  SHIPSIM_DP_MOVE = 4
} shipsim_dp_mode;

typedef enum shipsim_dp_alarm {
  SHIPSIM_DP_ALARM_POSITION_WARNING = 0,
  SHIPSIM_DP_ALARM_POSITION = 1,
  SHIPSIM_DP_ALARM_HEADING_WARNING = 2,
  SHIPSIM_DP_ALARM_HEADING = 3,
  SHIPSIM_DP_ALARM_SATURATION = 4,
  SHIPSIM_DP_ALARM_GNSS_LOST = 5,
  SHIPSIM_DP_ALARM_GNSS_REJECTED = 6,
  SHIPSIM_DP_ALARM_GYRO_LOST = 7,
  SHIPSIM_DP_ALARM_GYRO_REJECTED = 8,
  SHIPSIM_DP_ALARM_WIND_LOST = 9,
  SHIPSIM_DP_ALARM_MRU_LOST = 10,
  SHIPSIM_DP_ALARM_THRUSTER_FAILED = 11,
  SHIPSIM_DP_ALARM_SERVER_LOST = 12,
  SHIPSIM_DP_ALARM_NO_CONTROL = 13,   /* an active mode without the thrusters */
  SHIPSIM_DP_ALARM_COUNT
} shipsim_dp_alarm;

typedef struct shipsim_dp_settings {
  double position_warning, position_alarm;   /* m from the reference (3, 5) */
  double heading_warning, heading_alarm;     /* rad (3 deg, 5 deg) */
  double gnss_hold, gyro_hold;               /* s a reading counts as current (1.0, 0.5) */
  double sensor_timeout;                     /* s without a valid reading: lost (3) */
  double saturation_time;                    /* s saturated before the warning, and met
                                                before it clears (5) */
  double gnss_gate;                          /* m: a fix this far off the estimate is
                                                rejected (10 m + 0.1 m per s since the
                                                last accepted one) */
  double gyro_gate;                          /* rad: a heading this far off the estimate
                                                is rejected (5 deg + 0.5 deg per s since
                                                the last accepted one) */
  unsigned freeze_count;                     /* identical fixes (GNSS) or heading and
                                                rate readings (gyro) in a row = frozen (4) */
  double joystick_ramp;                      /* s (5) */
  double wind_filter_time;                   /* s, low-pass of the wind feed-forward (2) */
  double arrival_distance, arrival_heading;  /* MOVE ends within these (0.2 m, 0.2 deg) */
} shipsim_dp_settings;

/* A change of an alarm, for the log and the operator. */
typedef struct shipsim_dp_alarm_event {
  shipsim_dp_alarm alarm;
  bool active;
  bool is_alarm;            /* false: a warning */
  double time;              /* s */
  char text[160];
} shipsim_dp_alarm_event;

#define SHIPSIM_DP_EVENT_QUEUE 32

/* What the console orders after a step. */
typedef struct shipsim_dp_orders {
  bool command;             /* false in STANDBY: send nothing */
  unsigned count;
  double rpm[SHIPSIM_DP_MAX_THRUSTERS];
  double azimuth[SHIPSIM_DP_MAX_THRUSTERS];  /* rad */
} shipsim_dp_orders;

typedef struct shipsim_dp_console {
  shipsim_dp_model model;
  shipsim_dp_settings settings;
  shipsim_dp_observer observer;
  shipsim_dp_reference reference;
  shipsim_dp_controller controller;
  shipsim_dp_allocation allocation;
  shipsim_dp_mode mode;
  bool mode_pending;                 /* an auto mode asked for before the first estimate */
  shipsim_dp_mode pending_mode;
  double time;                       /* s, of the last step */
  double joystick[3];                /* -1..1 of the capacity per DOF */
  double tau[3];                     /* the demand of the last step */
  double ramp_from[3];               /* auto -> joystick: tau at the hand-over */
  double ramp_start;

  /* measurements */
  double gnss_north, gnss_east, gnss_time;   /* last accepted fix (antenna); gnss_lost
                                                is raised sensor_timeout after it */
  double gnss_last_north, gnss_last_east;
  unsigned gnss_same;
  bool gnss_rejected;
  bool position_lost, heading_lost;          /* dead reckoning past sensor_timeout */
  double heading, rate_of_turn, gyro_time;  /* last accepted heading reading */
  double gyro_last_heading, gyro_last_rate;  /* last reading (frozen-output test) */
  unsigned gyro_same;
  bool gyro_rejected;
  double roll, pitch, mru_time;
  double wind_speed, wind_direction, wind_time;  /* apparent, off the bow */
  double wind_load[3];                       /* filtered estimate, body frame */
  double started;                            /* time of the first step */
  bool server_silent;
  bool in_command;                           /* this console holds the thrusters */

  /* thrusters */
  bool have_feedback;
  double feedback_rpm[SHIPSIM_DP_MAX_THRUSTERS];
  double feedback_azimuth[SHIPSIM_DP_MAX_THRUSTERS];
  bool feedback_failed[SHIPSIM_DP_MAX_THRUSTERS];
  bool operator_off[SHIPSIM_DP_MAX_THRUSTERS];

  /* alarms */
  bool alarm_active[SHIPSIM_DP_ALARM_COUNT];
  double saturated_since;                    /* start of the saturation run, or -1 */
  double met_since;                          /* start of the run without it, or -1 */
  shipsim_dp_alarm_event events[SHIPSIM_DP_EVENT_QUEUE];
  unsigned event_head, event_count;
} shipsim_dp_console;

void shipsim_dp_settings_default(shipsim_dp_settings *settings);

/* Set up a console in STANDBY for model (settings, gains NULL: defaults). */
void shipsim_dp_console_init(shipsim_dp_console *c, const shipsim_dp_model *model,
                             const shipsim_dp_settings *settings,
                             const shipsim_dp_controller_gains *controller,
                             const shipsim_dp_reference_limits *reference,
                             const shipsim_dp_observer_gains *observer);

/* Readings (times in s of simulation time). Invalid or non-finite readings are counted
 * as seen but not used. */
void shipsim_dp_console_gnss(shipsim_dp_console *c, double time, shipsim_sensor_quality q,
                             double north, double east);
void shipsim_dp_console_gyro(shipsim_dp_console *c, double time, shipsim_sensor_quality q,
                             double heading, double rate_of_turn);
void shipsim_dp_console_mru(shipsim_dp_console *c, double time, shipsim_sensor_quality q,
                            double roll, double pitch);
void shipsim_dp_console_wind(shipsim_dp_console *c, double time, shipsim_sensor_quality q,
                             double apparent_speed, double apparent_direction);
/* One reading of the server's sensor models, whatever its kind. */
void shipsim_dp_console_sample(shipsim_dp_console *c, const shipsim_sensor_sample *s);

/* Where the thrusters are (rpm, azimuth rad, failed), from the vessel's feedback. */
void shipsim_dp_console_feedback(shipsim_dp_console *c, unsigned count, const double rpm[],
                                 const double azimuth[], const bool failed[]);
/* The transport says whether the server's state still arrives. */
void shipsim_dp_console_server(shipsim_dp_console *c, bool silent);
/* Whether this console holds the thrusters (the server's control authority; true from
 * init, for in-process use). Without them an active mode raises no_control and its
 * integral holds still; getting them back restarts the reference from where the vessel
 * is and presets the integral to the thrust in force, so the first orders continue what
 * the thrusters were doing (bumpless), and auto-position travels back to its setpoint. */
void shipsim_dp_console_command(shipsim_dp_console *c, bool in_command);

/* Operator commands. Return SHIPSIM_OK, or SHIPSIM_E_STATE (with why) when the console
 * cannot do it. An auto mode asked for before the console has a position and heading
 * estimate is armed (why says so) and engaged at the first step that has one. */
int shipsim_dp_console_set_mode(shipsim_dp_console *c, shipsim_dp_mode mode, char *why,
                                unsigned why_size);
void shipsim_dp_console_set_joystick(shipsim_dp_console *c, double surge, double sway,
                                     double yaw);
/* A new setpoint (north, east m; heading rad). In AUTO_POSITION it starts a MOVE. */
int shipsim_dp_console_set_setpoint(shipsim_dp_console *c, double north, double east,
                                    double heading, char *why, unsigned why_size);
/* Take thruster i out of (false) or back into (true) the allocation. */
void shipsim_dp_console_set_thruster(shipsim_dp_console *c, unsigned i, bool in_use);

/* One control step at time `time` (s), dt s since the last. */
void shipsim_dp_console_step(shipsim_dp_console *c, double time, double dt,
                             shipsim_dp_orders *orders);

/* Deviation of the estimate from the reference: distance (m) and heading (rad, signed). */
void shipsim_dp_console_deviation(const shipsim_dp_console *c, double *distance,
                                  double *heading);

/* Take the oldest alarm change. Returns false if none. */
bool shipsim_dp_console_take_event(shipsim_dp_console *c, shipsim_dp_alarm_event *out);

/* Stable words: "standby", "joystick", "auto-heading", "auto-position", "move";
 * "position_warning", "position", ... Parse returns -1 if unknown. */
const char *shipsim_dp_mode_name(shipsim_dp_mode mode);
int shipsim_dp_mode_parse(const char *text);
const char *shipsim_dp_alarm_name(shipsim_dp_alarm alarm);

#ifdef __cplusplus
}
#endif

#endif
