/*
 * config_vessel.c — a vessel file (config/vessels/NAME.yaml) -> shipsim_vessel_config.
 *
 * The schema below refuses unknown keys, missing required keys, values of the wrong type
 * and enum words it does not know; then the defaults are filled in and the result goes
 * through shipsim_vessel_config_check(). Keys are the member names of
 * shipsim/vessel_config.h. Every key not in this table is required.
 *
 *   key                                          default when left out
 *   -------------------------------------------  -----------------------------------------
 *   description                                  none (NULL)
 *   particulars.water_density                    1025 kg/m^3
 *   fossen                                       none (NULL); model "fossen" requires it
 *   fossen.added_mass_coriolis                   false
 *   fossen.speed_damping                         all 0 (no speed-dependent damping)
 *   fossen.cross_flow_drag                       false
 *   fossen.blend_surge_damping                   false
 *   son_nomoto                                   none (NULL); model "son_nomoto" requires it
 *   son_nomoto.y_p, .c_pv, .c_pr                 0 (as in MSS container.m)
 *   mmg                                          none (NULL); model "mmg" requires it
 *   mmg.c_1                                      0 (with the C_2 default: constant wake w_P0)
 *   mmg.c_2_positive, mmg.c_2_negative           1
 *   mmg.lateral_force_depth                      particulars.draught / 2
 *   heave_roll_pitch                             none (NULL: the core's defaults, which
 *                                                are also what each key below defaults to)
 *   heave_roll_pitch.heave_added_mass            1.0   (A33 / m; MSS otter.m best practice)
 *   heave_roll_pitch.roll_added_inertia          0.2   (A44 / I_xx)
 *   heave_roll_pitch.pitch_added_inertia         0.8   (A55 / I_yy)
 *   heave_roll_pitch.heave_damping               0.3   (relative damping ratio)
 *   heave_roll_pitch.roll_damping                0.2
 *   heave_roll_pitch.pitch_damping               0.4
 *   rudders                                      none (rudder_count 0)
 *   rudders[i].aspect_ratio                      1.5
 *   rudders[i].max_angle_deg                     35 deg
 *   rudders[i].max_rate_deg_s                    2.32 deg/s (IMO: 35 to 30 deg in 28 s)
 *   rudders[i].propulsor                         -1 (no propeller ahead of it)
 *   propulsors                                   none (propulsor_count 0)
 *   propulsors[i].max_rpm_rate                   max_rpm / 10 per second
 *   propulsors[i].controllable_pitch             false
 *   propulsors[i].min_pitch_ratio                0
 *   propulsors[i].max_pitch_ratio                1.5
 *   propulsors[i].kt                             required: 2 or 3 terms, K_T(J) = kt0 + kt1 J
 *                                                (+ kt2 J^2)
 *   propulsors[i].kq                             none (all 0: no torque curve); 2 or 3 terms
 *   propulsors[i].four_quadrant                  none; or b3_65_pd10, b4_70_pd08, b4_70_pd10,
 *                                                b5_75_pd10
 *   propulsors[i].thrust_deduction               0
 *   propulsors[i].wake_fraction                  0
 *   propulsors[i].shaft_time_constant            0 s (the rate limit alone)
 *   propulsors[i].max_power                      0 W (no torque limit)
 *   propulsors[i].min_azimuth_deg                -180 for azimuth and pod, else 0
 *   propulsors[i].max_azimuth_deg                 180 for azimuth and pod, else 0
 *   propulsors[i].max_azimuth_rate_deg_s          30 deg/s for azimuth and pod, else 0
 *   propulsors[i].telegraph                      none (NULL, telegraph_count 0)
 *   propulsors[i].telegraph[j].pitch_ratio       0; required when controllable_pitch
 *   wind                                         none (NULL): no wind loads
 *   roll                                         none (NULL): the hull model's roll only
 *   roll.cubic_damping, .restoring_cubic,
 *       .restoring_quintic                       0
 *   seakeeping                                   none (NULL): the defaults below
 *   seakeeping.roll_damping_ratio                0.05
 *   seakeeping.wave_frequency_motion             true
 *   seakeeping.drift_forces                      true
 *   seakeeping.motion_rao                        none (NULL): motion estimated from the
 *                                                particulars; else a VERES .re1 file, its
 *                                                path relative to the vessel file (read by
 *                                                config_rao.c into motion_table)
 *   sensors                                      none (NULL): the defaults of
 *                                                shipsim/sensors.h (config_sensors.c)
 *
 * propulsors[i].kind is one of: shaft, tunnel, azimuth, pod.
 * wind.type is one of Blendermann's (1994) types, the words of wind_types[] below.
 */
#include "config_internal.h"
#include "config_sensors.h"

#include <stdlib.h>
#include <string.h>

#define DEFAULT_WATER_DENSITY 1025.0
#define DEFAULT_ASPECT_RATIO 1.5
#define DEFAULT_MAX_ANGLE_DEG 35.0
#define DEFAULT_MAX_RATE_DEG_S 2.32
#define DEFAULT_RUDDER_PROPULSOR (-1)
#define DEFAULT_RPM_RATE_FRACTION 0.1     /* of max_rpm, per second */
#define DEFAULT_MAX_PITCH_RATIO 1.5
#define DEFAULT_AZIMUTH_LIMIT_DEG 180.0
#define DEFAULT_AZIMUTH_RATE_DEG_S 30.0
#define DEFAULT_ROLL_DAMPING_RATIO 0.05

/* ---- what the file holds: the public structs plus a pointer for each optional value
 *      whose default is not zero (NULL = left out) ------------------------------------- */

typedef struct raw_particulars {
  shipsim_particulars value;
  double *water_density;
} raw_particulars;

typedef struct raw_rudder {
  shipsim_rudder_config value;
  double *aspect_ratio;
  double *max_angle_deg;
  double *max_rate_deg_s;
  int *propulsor;
} raw_rudder;

typedef struct raw_telegraph_step {
  shipsim_telegraph_step_config value;
  double *pitch_ratio;
} raw_telegraph_step;

typedef struct raw_propulsor {
  shipsim_propulsor_config value;
  double *max_rpm_rate;
  double *max_pitch_ratio;
  double *min_azimuth_deg;
  double *max_azimuth_deg;
  double *max_azimuth_rate_deg_s;
  raw_telegraph_step *telegraph;
  unsigned telegraph_count;
} raw_propulsor;

typedef struct raw_seakeeping {
  double *roll_damping_ratio;
  bool *wave_frequency_motion;
  bool *drift_forces;
  char *motion_rao;
} raw_seakeeping;

typedef struct raw_son_nomoto {
  shipsim_son_nomoto_coefficients value;   /* y_p, c_pv, c_pr default to 0 */
} raw_son_nomoto;

typedef struct raw_mmg {
  shipsim_mmg_coefficients value;
  double *c_2_positive;
  double *c_2_negative;
  double *lateral_force_depth;
} raw_mmg;

typedef struct raw_heave_roll_pitch {
  double *heave_added_mass;
  double *roll_added_inertia;
  double *pitch_added_inertia;
  double *heave_damping;
  double *roll_damping;
  double *pitch_damping;
} raw_heave_roll_pitch;

typedef struct raw_vessel {
  shipsim_vessel_config value;   /* name, description, model, fossen */
  raw_son_nomoto *son_nomoto;
  raw_mmg *mmg;
  raw_heave_roll_pitch *heave_roll_pitch;
  raw_seakeeping *seakeeping;
  raw_particulars particulars;
  raw_rudder *rudders;
  unsigned rudder_count;
  raw_propulsor *propulsors;
  unsigned propulsor_count;
  shipsim__raw_sensors *sensors;   /* config_sensors.c */
} raw_vessel;

/* ---- schema ------------------------------------------------------------------------- */

#define REQUIRED CYAML_FLAG_DEFAULT
#define OPTIONAL CYAML_FLAG_OPTIONAL

static const cyaml_schema_value_t number = { CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double) };
static const cyaml_schema_value_t matrix_row = {
  CYAML_VALUE_SEQUENCE_FIXED(CYAML_FLAG_DEFAULT, double, &number, 6),
};

static const cyaml_schema_field_t particulars_fields[] = {
  CYAML_FIELD_FLOAT("length", REQUIRED, raw_particulars, value.length),
  CYAML_FIELD_FLOAT("beam", REQUIRED, raw_particulars, value.beam),
  CYAML_FIELD_FLOAT("draught", REQUIRED, raw_particulars, value.draught),
  CYAML_FIELD_FLOAT("mass", REQUIRED, raw_particulars, value.mass),
  CYAML_FIELD_FLOAT_PTR("water_density", OPTIONAL, raw_particulars, water_density),
  CYAML_FIELD_SEQUENCE_FIXED("cg", REQUIRED, raw_particulars, value.cg, &number, 3),
  CYAML_FIELD_SEQUENCE_FIXED("gyration", REQUIRED, raw_particulars, value.gyration, &number,
                             3),
  CYAML_FIELD_FLOAT("gm_transverse", REQUIRED, raw_particulars, value.gm_transverse),
  CYAML_FIELD_FLOAT("gm_longitudinal", REQUIRED, raw_particulars, value.gm_longitudinal),
  CYAML_FIELD_FLOAT("waterplane_area", REQUIRED, raw_particulars, value.waterplane_area),
  CYAML_FIELD_END,
};

static const cyaml_schema_field_t fossen_fields[] = {
  CYAML_FIELD_SEQUENCE_FIXED("added_mass", REQUIRED, shipsim_fossen_coefficients, added_mass,
                             &matrix_row, 6),
  CYAML_FIELD_SEQUENCE_FIXED("linear_damping", REQUIRED, shipsim_fossen_coefficients,
                             linear_damping, &matrix_row, 6),
  CYAML_FIELD_SEQUENCE_FIXED("quadratic_damping", REQUIRED, shipsim_fossen_coefficients,
                             quadratic_damping, &number, 6),
  CYAML_FIELD_BOOL("added_mass_coriolis", OPTIONAL, shipsim_fossen_coefficients,
                   added_mass_coriolis),
  CYAML_FIELD_SEQUENCE_FIXED("speed_damping", OPTIONAL, shipsim_fossen_coefficients,
                             speed_damping, &matrix_row, 6),
  CYAML_FIELD_BOOL("cross_flow_drag", OPTIONAL, shipsim_fossen_coefficients, cross_flow_drag),
  CYAML_FIELD_BOOL("blend_surge_damping", OPTIONAL, shipsim_fossen_coefficients,
                   blend_surge_damping),
  CYAML_FIELD_END,
};

/* Blendermann's vessel types, in the order of shipsim_wind_vessel_type (the words are
 * those of shipsim_wind_type_name(); test_config loads each). */
static const cyaml_strval_t wind_types[] = {
  { "car_carrier", SHIPSIM_WIND_CAR_CARRIER },
  { "cargo_loaded", SHIPSIM_WIND_CARGO_LOADED },
  { "cargo_containers", SHIPSIM_WIND_CARGO_CONTAINERS_ON_DECK },
  { "container_ship", SHIPSIM_WIND_CONTAINER_SHIP },
  { "destroyer", SHIPSIM_WIND_DESTROYER },
  { "diving_support", SHIPSIM_WIND_DIVING_SUPPORT },
  { "drilling_vessel", SHIPSIM_WIND_DRILLING_VESSEL },
  { "ferry", SHIPSIM_WIND_FERRY },
  { "fishing_vessel", SHIPSIM_WIND_FISHING_VESSEL },
  { "lng_tanker", SHIPSIM_WIND_LNG_TANKER },
  { "offshore_supply", SHIPSIM_WIND_OFFSHORE_SUPPLY },
  { "passenger_liner", SHIPSIM_WIND_PASSENGER_LINER },
  { "research_vessel", SHIPSIM_WIND_RESEARCH_VESSEL },
  { "speed_boat", SHIPSIM_WIND_SPEED_BOAT },
  { "tanker_loaded", SHIPSIM_WIND_TANKER_LOADED },
  { "tanker_ballast", SHIPSIM_WIND_TANKER_BALLAST },
  { "tender", SHIPSIM_WIND_TENDER },
};

static const cyaml_schema_field_t wind_fields[] = {
  CYAML_FIELD_ENUM("type", CYAML_FLAG_STRICT, shipsim_wind_config, type, wind_types,
                   CYAML_ARRAY_LEN(wind_types)),
  CYAML_FIELD_FLOAT("frontal_area", REQUIRED, shipsim_wind_config, frontal_area),
  CYAML_FIELD_FLOAT("lateral_area", REQUIRED, shipsim_wind_config, lateral_area),
  CYAML_FIELD_SEQUENCE_FIXED("lateral_centroid", REQUIRED, shipsim_wind_config,
                             lateral_centroid, &number, 2),
  CYAML_FIELD_FLOAT("length_overall", REQUIRED, shipsim_wind_config, length_overall),
  CYAML_FIELD_END,
};

static const cyaml_schema_field_t roll_fields[] = {
  CYAML_FIELD_FLOAT("cubic_damping", OPTIONAL, shipsim_roll_config, cubic_damping),
  CYAML_FIELD_FLOAT("restoring_cubic", OPTIONAL, shipsim_roll_config, restoring_cubic),
  CYAML_FIELD_FLOAT("restoring_quintic", OPTIONAL, shipsim_roll_config, restoring_quintic),
  CYAML_FIELD_END,
};

static const cyaml_schema_field_t seakeeping_fields[] = {
  CYAML_FIELD_FLOAT_PTR("roll_damping_ratio", OPTIONAL, raw_seakeeping, roll_damping_ratio),
  CYAML_FIELD_BOOL_PTR("wave_frequency_motion", OPTIONAL, raw_seakeeping, wave_frequency_motion),
  CYAML_FIELD_BOOL_PTR("drift_forces", OPTIONAL, raw_seakeeping, drift_forces),
  CYAML_FIELD_STRING_PTR("motion_rao", OPTIONAL, raw_seakeeping, motion_rao, 1, CYAML_UNLIMITED),
  CYAML_FIELD_END,
};
#define SN_FIELD(key, flags) CYAML_FIELD_FLOAT(#key, flags, raw_son_nomoto, value.key)
static const cyaml_schema_field_t son_nomoto_fields[] = {
  SN_FIELD(m_x, REQUIRED), SN_FIELD(m_y, REQUIRED), SN_FIELD(j_x, REQUIRED),
  SN_FIELD(j_z, REQUIRED), SN_FIELD(alpha_y, REQUIRED), SN_FIELD(l_x, REQUIRED),
  SN_FIELD(l_y, REQUIRED),
  SN_FIELD(x_uu, REQUIRED), SN_FIELD(x_vr, REQUIRED), SN_FIELD(x_vv, REQUIRED),
  SN_FIELD(x_rr, REQUIRED), SN_FIELD(x_phiphi, REQUIRED),
  SN_FIELD(y_v, REQUIRED), SN_FIELD(y_r, REQUIRED), SN_FIELD(y_p, OPTIONAL),
  SN_FIELD(y_phi, REQUIRED), SN_FIELD(y_vvv, REQUIRED), SN_FIELD(y_rrr, REQUIRED),
  SN_FIELD(y_vvr, REQUIRED), SN_FIELD(y_vrr, REQUIRED), SN_FIELD(y_vvphi, REQUIRED),
  SN_FIELD(y_vphiphi, REQUIRED), SN_FIELD(y_rrphi, REQUIRED), SN_FIELD(y_rphiphi, REQUIRED),
  SN_FIELD(k_v, REQUIRED), SN_FIELD(k_r, REQUIRED), SN_FIELD(k_p, REQUIRED),
  SN_FIELD(k_phi, REQUIRED), SN_FIELD(k_vvv, REQUIRED), SN_FIELD(k_rrr, REQUIRED),
  SN_FIELD(k_vvr, REQUIRED), SN_FIELD(k_vrr, REQUIRED), SN_FIELD(k_vvphi, REQUIRED),
  SN_FIELD(k_vphiphi, REQUIRED), SN_FIELD(k_rrphi, REQUIRED), SN_FIELD(k_rphiphi, REQUIRED),
  SN_FIELD(n_v, REQUIRED), SN_FIELD(n_r, REQUIRED), SN_FIELD(n_p, REQUIRED),
  SN_FIELD(n_phi, REQUIRED), SN_FIELD(n_vvv, REQUIRED), SN_FIELD(n_rrr, REQUIRED),
  SN_FIELD(n_vvr, REQUIRED), SN_FIELD(n_vrr, REQUIRED), SN_FIELD(n_vvphi, REQUIRED),
  SN_FIELD(n_vphiphi, REQUIRED), SN_FIELD(n_rrphi, REQUIRED), SN_FIELD(n_rphiphi, REQUIRED),
  SN_FIELD(thrust_deduction, REQUIRED), SN_FIELD(wake_fraction, REQUIRED),
  SN_FIELD(tau, REQUIRED), SN_FIELD(c_pv, OPTIONAL), SN_FIELD(c_pr, OPTIONAL),
  SN_FIELD(epsilon, REQUIRED), SN_FIELD(kappa, REQUIRED), SN_FIELD(a_h, REQUIRED),
  SN_FIELD(x_h, REQUIRED), SN_FIELD(gamma, REQUIRED), SN_FIELD(c_rr, REQUIRED),
  SN_FIELD(c_rrrr, REQUIRED), SN_FIELD(c_rrrv, REQUIRED), SN_FIELD(c_rx, REQUIRED),
  CYAML_FIELD_END,
};
#undef SN_FIELD

#define MMG_FIELD(key) CYAML_FIELD_FLOAT(#key, REQUIRED, raw_mmg, value.key)
static const cyaml_schema_field_t mmg_fields[] = {
  MMG_FIELD(m_x), MMG_FIELD(m_y), MMG_FIELD(j_z),
  MMG_FIELD(r_0), MMG_FIELD(x_vv), MMG_FIELD(x_vr), MMG_FIELD(x_rr), MMG_FIELD(x_vvvv),
  MMG_FIELD(y_v), MMG_FIELD(y_r), MMG_FIELD(y_vvv), MMG_FIELD(y_vvr), MMG_FIELD(y_vrr),
  MMG_FIELD(y_rrr),
  MMG_FIELD(n_v), MMG_FIELD(n_r), MMG_FIELD(n_vvv), MMG_FIELD(n_vvr), MMG_FIELD(n_vrr),
  MMG_FIELD(n_rrr),
  MMG_FIELD(t_p), MMG_FIELD(w_p0),
  CYAML_FIELD_FLOAT("c_1", OPTIONAL, raw_mmg, value.c_1),
  CYAML_FIELD_FLOAT_PTR("c_2_positive", OPTIONAL, raw_mmg, c_2_positive),
  CYAML_FIELD_FLOAT_PTR("c_2_negative", OPTIONAL, raw_mmg, c_2_negative),
  MMG_FIELD(t_r), MMG_FIELD(a_h), MMG_FIELD(x_h), MMG_FIELD(gamma_r_negative),
  MMG_FIELD(gamma_r_positive), MMG_FIELD(l_r), MMG_FIELD(epsilon), MMG_FIELD(kappa),
  MMG_FIELD(f_alpha), MMG_FIELD(rudder_span),
  CYAML_FIELD_FLOAT_PTR("lateral_force_depth", OPTIONAL, raw_mmg, lateral_force_depth),
  CYAML_FIELD_END,
};
#undef MMG_FIELD

#define HRP_FIELD(key) CYAML_FIELD_FLOAT_PTR(#key, OPTIONAL, raw_heave_roll_pitch, key)
static const cyaml_schema_field_t heave_roll_pitch_fields[] = {
  HRP_FIELD(heave_added_mass), HRP_FIELD(roll_added_inertia), HRP_FIELD(pitch_added_inertia),
  HRP_FIELD(heave_damping), HRP_FIELD(roll_damping), HRP_FIELD(pitch_damping),
  CYAML_FIELD_END,
};
#undef HRP_FIELD

static const cyaml_schema_field_t rudder_fields[] = {
  CYAML_FIELD_STRING_PTR("name", REQUIRED, raw_rudder, value.name, 0, CYAML_UNLIMITED),
  CYAML_FIELD_SEQUENCE_FIXED("position", REQUIRED, raw_rudder, value.position, &number, 3),
  CYAML_FIELD_FLOAT("area", REQUIRED, raw_rudder, value.area),
  CYAML_FIELD_FLOAT_PTR("aspect_ratio", OPTIONAL, raw_rudder, aspect_ratio),
  CYAML_FIELD_FLOAT_PTR("max_angle_deg", OPTIONAL, raw_rudder, max_angle_deg),
  CYAML_FIELD_FLOAT_PTR("max_rate_deg_s", OPTIONAL, raw_rudder, max_rate_deg_s),
  CYAML_FIELD_INT_PTR("propulsor", OPTIONAL, raw_rudder, propulsor),
  CYAML_FIELD_END,
};
static const cyaml_schema_value_t rudder_schema = {
  CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, raw_rudder, rudder_fields),
};

static const cyaml_schema_field_t telegraph_fields[] = {
  CYAML_FIELD_STRING_PTR("name", REQUIRED, raw_telegraph_step, value.name, 0,
                         CYAML_UNLIMITED),
  CYAML_FIELD_INT("step", REQUIRED, raw_telegraph_step, value.step),
  CYAML_FIELD_FLOAT("rpm", REQUIRED, raw_telegraph_step, value.rpm),
  CYAML_FIELD_FLOAT_PTR("pitch_ratio", OPTIONAL, raw_telegraph_step, pitch_ratio),
  CYAML_FIELD_END,
};
static const cyaml_schema_value_t telegraph_schema = {
  CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, raw_telegraph_step, telegraph_fields),
};

static const cyaml_strval_t propulsor_kinds[] = {
  { "shaft", SHIPSIM_PROPULSOR_SHAFT },
  { "tunnel", SHIPSIM_PROPULSOR_TUNNEL },
  { "azimuth", SHIPSIM_PROPULSOR_AZIMUTH },
  { "pod", SHIPSIM_PROPULSOR_POD },
};

static const cyaml_strval_t four_quadrant_series[] = {
  { "none", SHIPSIM_FOUR_QUADRANT_NONE },
  { "b3_65_pd10", SHIPSIM_FOUR_QUADRANT_B3_65_PD10 },
  { "b4_70_pd08", SHIPSIM_FOUR_QUADRANT_B4_70_PD08 },
  { "b4_70_pd10", SHIPSIM_FOUR_QUADRANT_B4_70_PD10 },
  { "b5_75_pd10", SHIPSIM_FOUR_QUADRANT_B5_75_PD10 },
};

static const cyaml_schema_field_t propulsor_fields[] = {
  CYAML_FIELD_STRING_PTR("name", REQUIRED, raw_propulsor, value.name, 0, CYAML_UNLIMITED),
  CYAML_FIELD_ENUM("kind", CYAML_FLAG_STRICT, raw_propulsor, value.kind, propulsor_kinds,
                   CYAML_ARRAY_LEN(propulsor_kinds)),
  CYAML_FIELD_SEQUENCE_FIXED("position", REQUIRED, raw_propulsor, value.position, &number, 3),
  CYAML_FIELD_FLOAT("diameter", REQUIRED, raw_propulsor, value.diameter),
  CYAML_FIELD_FLOAT("min_rpm", REQUIRED, raw_propulsor, value.min_rpm),
  CYAML_FIELD_FLOAT("max_rpm", REQUIRED, raw_propulsor, value.max_rpm),
  CYAML_FIELD_FLOAT_PTR("max_rpm_rate", OPTIONAL, raw_propulsor, max_rpm_rate),
  CYAML_FIELD_BOOL("controllable_pitch", OPTIONAL, raw_propulsor, value.controllable_pitch),
  CYAML_FIELD_FLOAT("min_pitch_ratio", OPTIONAL, raw_propulsor, value.min_pitch_ratio),
  CYAML_FIELD_FLOAT_PTR("max_pitch_ratio", OPTIONAL, raw_propulsor, max_pitch_ratio),
  CYAML_FIELD_SEQUENCE_COUNT("kt", REQUIRED, raw_propulsor, value.kt, value.kt_terms, &number,
                             2, 3),
  CYAML_FIELD_SEQUENCE_COUNT("kq", OPTIONAL, raw_propulsor, value.kq, value.kq_terms, &number,
                             2, 3),
  CYAML_FIELD_ENUM("four_quadrant", CYAML_FLAG_STRICT | OPTIONAL, raw_propulsor,
                   value.four_quadrant, four_quadrant_series,
                   CYAML_ARRAY_LEN(four_quadrant_series)),
  CYAML_FIELD_FLOAT("shaft_time_constant", OPTIONAL, raw_propulsor, value.shaft_time_constant),
  CYAML_FIELD_FLOAT("max_power", OPTIONAL, raw_propulsor, value.max_power),
  CYAML_FIELD_FLOAT("thrust_deduction", OPTIONAL, raw_propulsor, value.thrust_deduction),
  CYAML_FIELD_FLOAT("wake_fraction", OPTIONAL, raw_propulsor, value.wake_fraction),
  CYAML_FIELD_FLOAT_PTR("min_azimuth_deg", OPTIONAL, raw_propulsor, min_azimuth_deg),
  CYAML_FIELD_FLOAT_PTR("max_azimuth_deg", OPTIONAL, raw_propulsor, max_azimuth_deg),
  CYAML_FIELD_FLOAT_PTR("max_azimuth_rate_deg_s", OPTIONAL, raw_propulsor,
                        max_azimuth_rate_deg_s),
  CYAML_FIELD_SEQUENCE_COUNT("telegraph", CYAML_FLAG_POINTER | OPTIONAL, raw_propulsor,
                             telegraph, telegraph_count, &telegraph_schema, 0,
                             CYAML_UNLIMITED),
  CYAML_FIELD_END,
};
static const cyaml_schema_value_t propulsor_schema = {
  CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, raw_propulsor, propulsor_fields),
};

static const cyaml_schema_field_t vessel_fields[] = {
  CYAML_FIELD_STRING_PTR("name", REQUIRED, raw_vessel, value.name, 0, CYAML_UNLIMITED),
  CYAML_FIELD_STRING_PTR("description", OPTIONAL, raw_vessel, value.description, 0,
                         CYAML_UNLIMITED),
  CYAML_FIELD_STRING_PTR("model", REQUIRED, raw_vessel, value.model, 0, CYAML_UNLIMITED),
  CYAML_FIELD_MAPPING("particulars", REQUIRED, raw_vessel, particulars, particulars_fields),
  CYAML_FIELD_MAPPING_PTR("fossen", OPTIONAL, raw_vessel, value.fossen, fossen_fields),
  CYAML_FIELD_MAPPING_PTR("wind", OPTIONAL, raw_vessel, value.wind, wind_fields),
  CYAML_FIELD_MAPPING_PTR("roll", OPTIONAL, raw_vessel, value.roll, roll_fields),
  CYAML_FIELD_MAPPING_PTR("seakeeping", OPTIONAL, raw_vessel, seakeeping, seakeeping_fields),
  CYAML_FIELD_MAPPING_PTR("son_nomoto", OPTIONAL, raw_vessel, son_nomoto, son_nomoto_fields),
  CYAML_FIELD_MAPPING_PTR("mmg", OPTIONAL, raw_vessel, mmg, mmg_fields),
  CYAML_FIELD_MAPPING_PTR("heave_roll_pitch", OPTIONAL, raw_vessel, heave_roll_pitch,
                          heave_roll_pitch_fields),
  /* No schema maximum on the counts: shipsim_vessel_config_check says it better. */
  CYAML_FIELD_SEQUENCE_COUNT("rudders", CYAML_FLAG_POINTER | OPTIONAL, raw_vessel, rudders,
                             rudder_count, &rudder_schema, 0, CYAML_UNLIMITED),
  CYAML_FIELD_SEQUENCE_COUNT("propulsors", CYAML_FLAG_POINTER | OPTIONAL, raw_vessel,
                             propulsors, propulsor_count, &propulsor_schema, 0,
                             CYAML_UNLIMITED),
  CYAML_FIELD_MAPPING_PTR("sensors", OPTIONAL, raw_vessel, sensors,
                          shipsim__config_sensors_fields),
  CYAML_FIELD_END,
};
static const cyaml_schema_value_t vessel_schema = {
  CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, raw_vessel, vessel_fields),
};

/* ---- raw -> public, with the defaults ------------------------------------------------ */

static double or_default(const double *given, double fallback)
{
  return given != NULL ? *given : fallback;
}

static int build_rudder(const raw_rudder *raw, shipsim_rudder_config *rudder)
{
  *rudder = raw->value;
  rudder->aspect_ratio = or_default(raw->aspect_ratio, DEFAULT_ASPECT_RATIO);
  rudder->max_angle_deg = or_default(raw->max_angle_deg, DEFAULT_MAX_ANGLE_DEG);
  rudder->max_rate_deg_s = or_default(raw->max_rate_deg_s, DEFAULT_MAX_RATE_DEG_S);
  rudder->propulsor = raw->propulsor != NULL ? *raw->propulsor : DEFAULT_RUDDER_PROPULSOR;
  return shipsim_config_copy_text(raw->value.name, &rudder->name);
}

static int build_propulsor(const raw_propulsor *raw, unsigned index,
                           shipsim_propulsor_config *propulsor, shipsim_diagnostic *diag)
{
  bool turns = raw->value.kind == SHIPSIM_PROPULSOR_AZIMUTH ||
               raw->value.kind == SHIPSIM_PROPULSOR_POD;
  *propulsor = raw->value;
  propulsor->name = NULL;
  propulsor->telegraph = NULL;
  propulsor->telegraph_count = 0;
  propulsor->max_rpm_rate =
      or_default(raw->max_rpm_rate, raw->value.max_rpm * DEFAULT_RPM_RATE_FRACTION);
  propulsor->max_pitch_ratio = or_default(raw->max_pitch_ratio, DEFAULT_MAX_PITCH_RATIO);
  propulsor->min_azimuth_deg =
      or_default(raw->min_azimuth_deg, turns ? -DEFAULT_AZIMUTH_LIMIT_DEG : 0.0);
  propulsor->max_azimuth_deg =
      or_default(raw->max_azimuth_deg, turns ? DEFAULT_AZIMUTH_LIMIT_DEG : 0.0);
  propulsor->max_azimuth_rate_deg_s =
      or_default(raw->max_azimuth_rate_deg_s, turns ? DEFAULT_AZIMUTH_RATE_DEG_S : 0.0);
  if (shipsim_config_copy_text(raw->value.name, &propulsor->name) != SHIPSIM_OK)
    return SHIPSIM_E_NOMEM;
  if (raw->telegraph_count == 0)
    return SHIPSIM_OK;

  propulsor->telegraph = calloc(raw->telegraph_count, sizeof *propulsor->telegraph);
  if (propulsor->telegraph == NULL)
    return SHIPSIM_E_NOMEM;
  propulsor->telegraph_count = raw->telegraph_count;
  for (unsigned j = 0; j < raw->telegraph_count; j++) {
    const raw_telegraph_step *given = &raw->telegraph[j];
    shipsim_telegraph_step_config *step = &propulsor->telegraph[j];
    *step = given->value;
    step->name = NULL;
    step->pitch_ratio = or_default(given->pitch_ratio, 0.0);
    if (shipsim_config_copy_text(given->value.name, &step->name) != SHIPSIM_OK)
      return SHIPSIM_E_NOMEM;
    if (raw->value.controllable_pitch && given->pitch_ratio == NULL) {
      char field[sizeof diag->field];
      snprintf(field, sizeof field, "propulsors[%u].telegraph[%u].pitch_ratio", index, j);
      return shipsim_config_refuse(diag, field,
                                   "required for a controllable-pitch propeller "
                                   "(controllable_pitch: true): the P/D of this step");
    }
  }
  return SHIPSIM_OK;
}

/* Read the motion table named by seakeeping.motion_rao, relative to the vessel file. */
static int load_motion_rao(const char *vessel_path, shipsim_seakeeping_config *seakeeping,
                           shipsim_diagnostic *diag)
{
  char directory[512], path[1024];
  const char *name = seakeeping->motion_rao;
  if (name[0] == '/') {
    snprintf(path, sizeof path, "%s", name);
  } else {
    if (shipsim__config_dirname(vessel_path, directory, sizeof directory) != SHIPSIM_OK)
      return shipsim_config_refuse(diag, "seakeeping.motion_rao", "the vessel's path is too long");
    int needed = snprintf(path, sizeof path, "%s/%s", directory, name);
    if (needed < 0 || (size_t)needed >= sizeof path)
      return shipsim_config_refuse(diag, "seakeeping.motion_rao", "the path is too long");
  }
  shipsim_diagnostic inner;
  shipsim_diagnostic_clear(&inner);
  int rc = shipsim__config_read_motion_rao(path, &seakeeping->motion_table, &inner);
  if (rc == SHIPSIM_E_NOMEM)
    return rc;
  if (rc != SHIPSIM_OK) {
    /* The table's own file and line, named in the message of the vessel's field. */
    if (inner.line > 0)
      return shipsim_config_refuse(diag, "seakeeping.motion_rao", "%s:%u: %s", inner.file,
                                   inner.line, inner.message);
    return shipsim_config_refuse(diag, "seakeeping.motion_rao", "%s: %s", path, inner.message);
  }
  return SHIPSIM_OK;
}

/* The son_nomoto, mmg and heave_roll_pitch blocks with their defaults. */
static int build_model_blocks(const raw_vessel *raw, shipsim_vessel_config *vessel)
{
  if (raw->son_nomoto != NULL) {
    vessel->son_nomoto = malloc(sizeof *vessel->son_nomoto);
    if (vessel->son_nomoto == NULL)
      return SHIPSIM_E_NOMEM;
    *vessel->son_nomoto = raw->son_nomoto->value;
  }
  if (raw->mmg != NULL) {
    vessel->mmg = malloc(sizeof *vessel->mmg);
    if (vessel->mmg == NULL)
      return SHIPSIM_E_NOMEM;
    *vessel->mmg = raw->mmg->value;
    vessel->mmg->c_2_positive = or_default(raw->mmg->c_2_positive, 1.0);
    vessel->mmg->c_2_negative = or_default(raw->mmg->c_2_negative, 1.0);
    vessel->mmg->lateral_force_depth =
        or_default(raw->mmg->lateral_force_depth, 0.5 * vessel->particulars.draught);
  }
  if (raw->heave_roll_pitch != NULL) {
    const raw_heave_roll_pitch *h = raw->heave_roll_pitch;
    vessel->heave_roll_pitch = malloc(sizeof *vessel->heave_roll_pitch);
    if (vessel->heave_roll_pitch == NULL)
      return SHIPSIM_E_NOMEM;
    *vessel->heave_roll_pitch = (shipsim_heave_roll_pitch){
        or_default(h->heave_added_mass, SHIPSIM_DEFAULT_HEAVE_ADDED_MASS),
        or_default(h->roll_added_inertia, SHIPSIM_DEFAULT_ROLL_ADDED_INERTIA),
        or_default(h->pitch_added_inertia, SHIPSIM_DEFAULT_PITCH_ADDED_INERTIA),
        or_default(h->heave_damping, SHIPSIM_DEFAULT_HEAVE_DAMPING),
        or_default(h->roll_damping, SHIPSIM_DEFAULT_ROLL_DAMPING),
        or_default(h->pitch_damping, SHIPSIM_DEFAULT_PITCH_DAMPING)};
  }
  return SHIPSIM_OK;
}

/* Fill *vessel (zeroed) from raw. On error *vessel may hold part of it: free it. */
static int build_vessel(const char *path, const raw_vessel *raw, shipsim_vessel_config *vessel,
                        shipsim_diagnostic *diag)
{
  int result;
  if (shipsim_config_copy_text(raw->value.name, &vessel->name) != SHIPSIM_OK ||
      shipsim_config_copy_text(raw->value.description, &vessel->description) != SHIPSIM_OK ||
      shipsim_config_copy_text(raw->value.model, &vessel->model) != SHIPSIM_OK)
    return SHIPSIM_E_NOMEM;

  vessel->particulars = raw->particulars.value;
  vessel->particulars.water_density =
      or_default(raw->particulars.water_density, DEFAULT_WATER_DENSITY);

  if (raw->value.fossen != NULL) {
    vessel->fossen = malloc(sizeof *vessel->fossen);
    if (vessel->fossen == NULL)
      return SHIPSIM_E_NOMEM;
    *vessel->fossen = *raw->value.fossen;
  }
  if (raw->value.wind != NULL) {
    vessel->wind = malloc(sizeof *vessel->wind);
    if (vessel->wind == NULL)
      return SHIPSIM_E_NOMEM;
    *vessel->wind = *raw->value.wind;
  }
  if (raw->value.roll != NULL) {
    vessel->roll = malloc(sizeof *vessel->roll);
    if (vessel->roll == NULL)
      return SHIPSIM_E_NOMEM;
    *vessel->roll = *raw->value.roll;
  }
  if (raw->seakeeping != NULL) {
    const raw_seakeeping *given = raw->seakeeping;
    vessel->seakeeping = malloc(sizeof *vessel->seakeeping);
    if (vessel->seakeeping == NULL)
      return SHIPSIM_E_NOMEM;
    vessel->seakeeping->roll_damping_ratio =
        or_default(given->roll_damping_ratio, DEFAULT_ROLL_DAMPING_RATIO);
    vessel->seakeeping->wave_frequency_motion =
        given->wave_frequency_motion != NULL ? *given->wave_frequency_motion : true;
    vessel->seakeeping->drift_forces = given->drift_forces != NULL ? *given->drift_forces : true;
    vessel->seakeeping->motion_rao = NULL;
    vessel->seakeeping->motion_table = NULL;
    if (shipsim_config_copy_text(given->motion_rao, &vessel->seakeeping->motion_rao) != SHIPSIM_OK)
      return SHIPSIM_E_NOMEM;
    if (given->motion_rao != NULL &&
        (result = load_motion_rao(path, vessel->seakeeping, diag)) != SHIPSIM_OK)
      return result;
  }
  if ((result = build_model_blocks(raw, vessel)) != SHIPSIM_OK)
    return result;

  if (raw->rudder_count > 0) {
    vessel->rudders = calloc(raw->rudder_count, sizeof *vessel->rudders);
    if (vessel->rudders == NULL)
      return SHIPSIM_E_NOMEM;
    for (unsigned i = 0; i < raw->rudder_count; i++) {
      vessel->rudder_count = i + 1;
      if (build_rudder(&raw->rudders[i], &vessel->rudders[i]) != SHIPSIM_OK)
        return SHIPSIM_E_NOMEM;
    }
  }

  if (raw->propulsor_count > 0) {
    vessel->propulsors = calloc(raw->propulsor_count, sizeof *vessel->propulsors);
    if (vessel->propulsors == NULL)
      return SHIPSIM_E_NOMEM;
    for (unsigned i = 0; i < raw->propulsor_count; i++) {
      vessel->propulsor_count = i + 1;
      result = build_propulsor(&raw->propulsors[i], i, &vessel->propulsors[i], diag);
      if (result != SHIPSIM_OK)
        return result;
    }
  }
  if (raw->sensors != NULL)
    return shipsim__config_build_sensors(raw->sensors, vessel, &vessel->sensors, diag);
  return SHIPSIM_OK;
}

void shipsim_config_free_vessel(shipsim_vessel_config **config)
{
  if (config == NULL || *config == NULL)
    return;
  shipsim_vessel_config *vessel = *config;
  for (unsigned i = 0; vessel->rudders != NULL && i < vessel->rudder_count; i++)
    free(vessel->rudders[i].name);
  free(vessel->rudders);
  for (unsigned i = 0; vessel->propulsors != NULL && i < vessel->propulsor_count; i++) {
    shipsim_propulsor_config *propulsor = &vessel->propulsors[i];
    for (unsigned j = 0; propulsor->telegraph != NULL && j < propulsor->telegraph_count; j++)
      free(propulsor->telegraph[j].name);
    free(propulsor->telegraph);
    free(propulsor->name);
  }
  free(vessel->propulsors);
  free(vessel->sensors);
  free(vessel->fossen);
  free(vessel->wind);
  free(vessel->roll);
  if (vessel->seakeeping != NULL) {
    shipsim__config_free_motion_rao(&vessel->seakeeping->motion_table);
    free(vessel->seakeeping->motion_rao);
  }
  free(vessel->seakeeping);
  free(vessel->son_nomoto);
  free(vessel->mmg);
  free(vessel->heave_roll_pitch);
  free(vessel->model);
  free(vessel->description);
  free(vessel->name);
  free(vessel);
  *config = NULL;
}

int shipsim_config_load_vessel(const char *path, shipsim_vessel_config **out,
                               shipsim_diagnostic *diag)
{
  shipsim_diagnostic scratch;
  shipsim_config_yaml *yaml = NULL;
  shipsim_vessel_config *vessel = NULL;
  int result;

  if (diag == NULL)
    diag = &scratch;
  shipsim_diagnostic_clear(diag);
  if (path == NULL || out == NULL) {
    shipsim_diagnostic_set(diag, NULL, "no vessel file given");
    return SHIPSIM_E_INVALID;
  }
  result = shipsim_config_yaml_load(path, &vessel_schema, NULL, &yaml, diag);
  if (result != SHIPSIM_OK)
    return result;

  vessel = calloc(1, sizeof *vessel);
  result = vessel != NULL ? build_vessel(path, shipsim_config_yaml_data(yaml), vessel, diag)
                          : SHIPSIM_E_NOMEM;
  if (result == SHIPSIM_OK)
    result = shipsim_vessel_config_check(vessel, diag);
  if (result == SHIPSIM_E_NOMEM) {
    shipsim_diagnostic_set(diag, NULL, "out of memory loading the vessel");
    snprintf(diag->file, sizeof diag->file, "%s", path);
    goto free_vessel;
  }
  if (result != SHIPSIM_OK) {
    shipsim_config_yaml_place(yaml, diag);
    goto free_vessel;
  }
  shipsim_diagnostic_clear(diag);
  *out = vessel;
  vessel = NULL;

free_vessel:
  shipsim_config_free_vessel(&vessel);
  shipsim_config_yaml_free(&yaml);
  return result;
}
