/*
 * helm.h — shipsim-helm, the trainee's helm console (docs/helm.md).
 *
 * The parts:
 *   helm_orders.c    pure: what this console orders (rudder, tiller, autopilot settings,
 *                    telegraph), the actions that change it, and how a console that does
 *                    not hold a group mirrors what is in force so that taking over is
 *                    bumpless; turns an action into a command for the server
 *   helm_protocol.c  pure: the line protocol (stdin) and the one-shot options, as actions
 *   helm_link.c      the DDS side: what the server publishes, as plain values (helm_world),
 *                    and the commands and control requests it sends, with their answers
 *   helm_screen.c    the ncurses console
 *   helm_main.c      options and the three ways to run: one-shot, line protocol, console
 *
 * Units on the wire are SI and radians; a person types and reads degrees, knots and
 * degrees per minute (rate of turn).
 */
#ifndef SHIPSIM_HELM_H
#define SHIPSIM_HELM_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define HELM_MAX_RUDDERS 4
#define HELM_MAX_PROPULSORS 8
#define HELM_MAX_STEPS 16
#define HELM_MAX_GROUPS (1 + HELM_MAX_PROPULSORS)
#define HELM_MAX_ALARMS 6
#define HELM_LOG_LINES 6

/* Values as in SteeringMode of the IDL. */
typedef enum helm_mode { HELM_FOLLOW_UP = 0, HELM_NON_FOLLOW_UP = 1, HELM_AUTOPILOT = 2 } helm_mode;

/* ---- what the server says (helm_link.c fills it) ------------------------------------- */

typedef struct helm_propulsor {
  char name[48];
  bool shaft;                    /* a shaft line (the telegraph drives those) */
  double min_rpm, max_rpm;
  bool controllable_pitch;
  unsigned step_count;           /* its telegraph table, in the vessel's order */
  int step[HELM_MAX_STEPS];
  char step_name[HELM_MAX_STEPS][32];
  double step_rpm[HELM_MAX_STEPS];
} helm_propulsor;

typedef struct helm_vessel {     /* VesselDescription */
  bool known;
  char id[64];
  char name[96];
  unsigned rudder_count;
  double max_rudder;             /* rad, the smallest of the rudders' */
  unsigned propulsor_count;
  helm_propulsor propulsors[HELM_MAX_PROPULSORS];
} helm_vessel;

typedef struct helm_actuals {    /* VesselState */
  bool known;
  int64_t sim_time_ns;
  uint64_t step;
  double heading, rate_of_turn;  /* rad, rad/s */
  double speed_through_water, speed_over_ground, course_over_ground;
  unsigned rudder_count;
  double rudder_order[HELM_MAX_RUDDERS], rudder_angle[HELM_MAX_RUDDERS];
  bool rudder_failed[HELM_MAX_RUDDERS];
  unsigned propulsor_count;
  double rpm_order[HELM_MAX_PROPULSORS], rpm[HELM_MAX_PROPULSORS];
  double pitch_order[HELM_MAX_PROPULSORS];
  bool propulsor_failed[HELM_MAX_PROPULSORS];
  helm_mode mode;                /* steering in force */
  int tiller;
  double heading_order, rot_limit, rudder_limit;
} helm_actuals;

typedef struct helm_world {
  helm_vessel vessel;
  helm_actuals state;
  bool environment_known;
  double wind_speed, wind_direction, current_speed, current_direction;
  unsigned group_count;          /* ControlAuthority of the vessel */
  char group[HELM_MAX_GROUPS][32];
  char holder[HELM_MAX_GROUPS][64];
  bool server_known;
  char own_vessel[64];
  char run_state[24];
  bool silent;                   /* VesselState missed its deadline and nothing came since */
  unsigned alarm_count;          /* alarms raised and not cleared, newest last */
  char alarm_key[HELM_MAX_ALARMS][96];
  char alarm[HELM_MAX_ALARMS][160];
  unsigned log_count;            /* the latest events, newest first */
  char log[HELM_LOG_LINES][160];
  /* Grows by one at the first VesselState that arrives after news that the orders in
   * force may have changed behind this console's back: the server refused one of its
   * commands, reset the session, loaded a scenario, or the timeline gave an order. A
   * console re-takes its orders from that state, also for the groups it holds. */
  unsigned resync;
} helm_world;

/* ---- what this console orders (helm_orders.c) ----------------------------------------- */

typedef struct helm_orders {
  helm_mode mode;
  double rudder;                 /* rad, follow-up order */
  int tiller;                    /* -1, 0, +1 */
  double heading;                /* rad, autopilot */
  double rot_limit;              /* rad/s, 0 = the vessel's default */
  double rudder_limit;           /* rad, 0 = the vessel's default */
  bool engine_known[HELM_MAX_PROPULSORS];
  int telegraph[HELM_MAX_PROPULSORS];      /* the step in force (nearest to the rpm order) */
  double rpm[HELM_MAX_PROPULSORS];
} helm_orders;

typedef enum helm_action_kind {
  HELM_RUDDER,          /* value: rad, follow-up */
  HELM_RUDDER_BY,       /* value: rad more to starboard, from this console's order */
  HELM_TILLER,          /* step: -1, 0, +1 */
  HELM_HEADING,         /* value: rad; rot, rudder_limit if has_* */
  HELM_HEADING_BY,      /* value: rad */
  HELM_ROT_LIMIT,       /* value: rad/s */
  HELM_ROT_LIMIT_BY,
  HELM_RUDDER_LIMIT,    /* value: rad */
  HELM_RUDDER_LIMIT_BY,
  HELM_MODE,            /* mode: bumpless switch */
  HELM_TELEGRAPH,       /* step; propulsor (-1: every shaft with a telegraph) */
  HELM_TELEGRAPH_BY,    /* step: +1 / -1 through the table */
  HELM_RPM,             /* value: rev/min; propulsor */
  HELM_TAKE,            /* group ("" = the helm's groups) */
  HELM_RELEASE,
  HELM_STATUS,
  HELM_WAIT,            /* value: s */
  HELM_QUIT
} helm_action_kind;

typedef struct helm_action {
  helm_action_kind kind;
  double value;
  int step;
  int propulsor;
  helm_mode mode;
  bool has_rot, has_rudder_limit;
  double rot, rudder_limit;
  char group[32];
} helm_action;

/* A HelmCommand to send: steering and/or engine orders, and the groups it needs. */
typedef struct helm_command {
  bool steering;
  helm_mode mode;
  double rudder, heading, rot_limit, rudder_limit;
  int tiller;
  unsigned engine_count;
  struct {
    unsigned propulsor;
    bool telegraph;
    int step;
    double rpm, pitch_ratio;
  } engines[HELM_MAX_PROPULSORS];
} helm_command;

/* Zero orders (follow-up, midships). */
void helm_orders_init(helm_orders *o);

/* Take what is in force (bumpless): the steering, and the engines, from the vessel's
 * state. A console mirrors a group while it does not hold it. */
void helm_orders_mirror_steering(helm_orders *o, const helm_actuals *s);
void helm_orders_mirror_engine(helm_orders *o, unsigned propulsor, const helm_vessel *v,
                               const helm_actuals *s);

/*
 * Apply an order action (HELM_RUDDER .. HELM_RPM) to the orders and describe the command
 * to send. Returns 0, or -1 with a sentence in `error` (nothing changed): a mode that
 * needs the ship's state before it has arrived, a propulsor without a telegraph, the end
 * of the telegraph table... Values outside the vessel's limits given explicitly are sent
 * as they are (the server refuses them); key steps are kept within the limits.
 */
int helm_orders_apply(helm_orders *o, const helm_action *a, const helm_vessel *v,
                      const helm_actuals *s, helm_command *out, char *error, size_t size);

/* The groups a command needs ("steering", "propulsor:N"); returns how many. */
unsigned helm_command_groups(const helm_command *c, char groups[HELM_MAX_GROUPS][32]);

/* The groups a helm takes by default: steering (if the vessel has a rudder) and every
 * propulsor with a telegraph. */
unsigned helm_default_groups(const helm_vessel *v, char groups[HELM_MAX_GROUPS][32]);

/* The name of telegraph step `step` of propulsor p ("half ahead"), or NULL. */
const char *helm_step_name(const helm_vessel *v, unsigned p, int step);

/* ---- the line protocol and the one-shot options (helm_protocol.c) -------------------- */

/*
 * Parse one line of the protocol (docs/helm.md). Returns 1 with *out set, 0 for a blank
 * or comment line, -1 with a sentence in `error` for a line that is not understood.
 */
int helm_parse_line(const char *line, helm_action *out, char *error, size_t size);

/* The protocol's words, for --help and the console's ':' prompt. */
extern const char helm_protocol_help[];

#endif
