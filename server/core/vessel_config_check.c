/*
 * vessel_config_check.c — is a vessel config physically meaningful? (shipsim_vessel_config_check)
 *
 * Pure C on the plain structs of shipsim/vessel_config.h: no YAML, no I/O. The config
 * library calls it after parsing and maps the dotted field path of a refusal back to the
 * line of the file. The first problem found is reported; checks run in this order:
 *
 *   counts     rudders <= SHIPSIM_MAX_RUDDERS, propulsors <= SHIPSIM_MAX_PROPULSORS,
 *              telegraph steps <= SHIPSIM_MAX_TELEGRAPH_STEPS (per propulsor)
 *   finite     every number is finite (no inf, no nan)
 *   name       present; model known to shipsim_force_model_find(), with its block
 *              ("fossen" needs `fossen:`)
 *   particulars
 *              length, beam, draught, mass > 0; 950 <= water_density <= 1100 kg/m^3;
 *              beam < length, draught < length; block coefficient m / (rho L B T) in
 *              [0.05, 1] (catches mass in tonnes, or a displacement bigger than the box);
 *              |cg x| <= L/2, |cg y| <= B/2; gyration radii > 0 with r44 < B, r55 and
 *              r66 < L; GM_T, GM_L > 0 (a vessel unstable at rest is refused);
 *              0 < waterplane_area <= L B
 *   fossen     added_mass symmetric (1e-9 relative); diagonals of added_mass,
 *              linear_damping, speed_damping and quadratic_damping >= 0
 *   son_nomoto added masses and inertias >= 0; t, w_p in [0, 1); epsilon > 0,
 *              kappa >= 0; a rudder (rudders[0]) behind a shaft propeller
 *   mmg        added masses >= 0, R'_0 >= 0; t_P, w_P0, t_R, a_H in [0, 1); C_1 >= 0,
 *              C_2, gamma_R, epsilon, f_alpha, rudder_span > 0, kappa >= 0; behind each
 *              shaft propeller eta = D / rudder_span <= 1; 0 <= lateral_force_depth <= T
 *   son_nomoto and mmg: their shaft propellers' thrust_deduction and wake_fraction are 0
 *              (the model block holds those)
 *   heave_roll_pitch  added-inertia ratios in [0, 5], damping ratios in [0, 1]
 *   rudders    name present; 0 < area < L T (hull lateral area); aspect_ratio > 0;
 *              0 < max_angle_deg <= 90; max_rate_deg_s > 0; propulsor -1 or an index
 *   propulsors name present; 0 < diameter < B; min_rpm <= max_rpm, min_rpm <= 0 < max_rpm;
 *              max_rpm_rate > 0; min_pitch_ratio < max_pitch_ratio; kt[0] > 0; a
 *              torque curve, if given, has kq[0] > 0; no four_quadrant series on a
 *              tunnel thruster; shaft_time_constant >= 0, max_power >= 0;
 *              0 <= thrust_deduction < 1; 0 <= wake_fraction < 1; azimuth and pod:
 *              -360 <= min_azimuth_deg < max_azimuth_deg <= 360, rate > 0; shaft and
 *              tunnel: azimuth members 0 (they do not turn)
 *   telegraph  name present; step values unique; min_rpm <= rpm <= max_rpm; with
 *              controllable pitch, min_pitch_ratio <= pitch_ratio <= max_pitch_ratio
 *   wind, roll, seakeeping  the optional sea blocks (vessel_config_check_sea.c)
 */
#include "shipsim/vessel_config.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "check_common.h"
#include "shipsim/force_model.h"
#include "vessel_config_check_internal.h"

#define MIN_WATER_DENSITY 950.0
#define MAX_WATER_DENSITY 1100.0
#define MIN_BLOCK_COEFFICIENT 0.05
#define MAX_BLOCK_COEFFICIENT 1.0
#define SYMMETRY_TOLERANCE 1e-9
#define MAX_AZIMUTH_DEG 360.0

/* The helpers of check_common.h: a vessel's refusals are configuration errors. */
#define refuse(...) shipsim__refuse(SHIPSIM_E_CONFIG, __VA_ARGS__)

static const char *kind_name(shipsim_propulsor_kind kind)
{
  switch (kind) {
  case SHIPSIM_PROPULSOR_SHAFT: return "shaft";
  case SHIPSIM_PROPULSOR_TUNNEL: return "tunnel";
  case SHIPSIM_PROPULSOR_AZIMUTH: return "azimuth";
  case SHIPSIM_PROPULSOR_POD: return "pod";
  }
  return NULL;
}

/* ---- counts ------------------------------------------------------------------------- */

static int check_counts(const shipsim_vessel_config *config, shipsim_diagnostic *diag)
{
  if (config->rudder_count > SHIPSIM_MAX_RUDDERS)
    return refuse(diag, "", "rudders", "%u rudders, at most %d are supported "
                  "(SHIPSIM_MAX_RUDDERS)", config->rudder_count, SHIPSIM_MAX_RUDDERS);
  if (config->rudder_count > 0 && config->rudders == NULL)
    return refuse(diag, "", "rudders", "rudder_count is %u but there are no rudders",
                  config->rudder_count);
  if (config->propulsor_count > SHIPSIM_MAX_PROPULSORS)
    return refuse(diag, "", "propulsors", "%u propulsors, at most %d are supported "
                  "(SHIPSIM_MAX_PROPULSORS)", config->propulsor_count, SHIPSIM_MAX_PROPULSORS);
  if (config->propulsor_count > 0 && config->propulsors == NULL)
    return refuse(diag, "", "propulsors", "propulsor_count is %u but there are no propulsors",
                  config->propulsor_count);
  for (unsigned i = 0; i < config->propulsor_count; i++) {
    const shipsim_propulsor_config *propulsor = &config->propulsors[i];
    shipsim__field_path base;
    snprintf(base, sizeof base, "propulsors[%u]", i);
    if (propulsor->telegraph_count > SHIPSIM_MAX_TELEGRAPH_STEPS)
      return refuse(diag, base, "telegraph", "%u telegraph steps, at most %d are supported "
                    "(SHIPSIM_MAX_TELEGRAPH_STEPS)", propulsor->telegraph_count,
                    SHIPSIM_MAX_TELEGRAPH_STEPS);
    if (propulsor->telegraph_count > 0 && propulsor->telegraph == NULL)
      return refuse(diag, base, "telegraph", "telegraph_count is %u but there are no steps",
                    propulsor->telegraph_count);
  }
  return SHIPSIM_OK;
}

/* ---- finite numbers ----------------------------------------------------------------- */

typedef struct number_field {
  const char *name;
  size_t offset;
  unsigned count;   /* 1 for a scalar, n for double[n] */
} number_field;

#define NUMBER(type, member) { #member, offsetof(type, member), 1 }
#define NUMBERS(type, member, n) { #member, offsetof(type, member), n }

static const number_field particulars_numbers[] = {
  NUMBER(shipsim_particulars, length),
  NUMBER(shipsim_particulars, beam),
  NUMBER(shipsim_particulars, draught),
  NUMBER(shipsim_particulars, mass),
  NUMBER(shipsim_particulars, water_density),
  NUMBERS(shipsim_particulars, cg, 3),
  NUMBERS(shipsim_particulars, gyration, 3),
  NUMBER(shipsim_particulars, gm_transverse),
  NUMBER(shipsim_particulars, gm_longitudinal),
  NUMBER(shipsim_particulars, waterplane_area),
};

static const number_field rudder_numbers[] = {
  NUMBERS(shipsim_rudder_config, position, 3),
  NUMBER(shipsim_rudder_config, area),
  NUMBER(shipsim_rudder_config, aspect_ratio),
  NUMBER(shipsim_rudder_config, max_angle_deg),
  NUMBER(shipsim_rudder_config, max_rate_deg_s),
};

static const number_field propulsor_numbers[] = {
  NUMBERS(shipsim_propulsor_config, position, 3),
  NUMBER(shipsim_propulsor_config, diameter),
  NUMBER(shipsim_propulsor_config, min_rpm),
  NUMBER(shipsim_propulsor_config, max_rpm),
  NUMBER(shipsim_propulsor_config, max_rpm_rate),
  NUMBER(shipsim_propulsor_config, min_pitch_ratio),
  NUMBER(shipsim_propulsor_config, max_pitch_ratio),
  NUMBERS(shipsim_propulsor_config, kt, 3),
  NUMBERS(shipsim_propulsor_config, kq, 3),
  NUMBER(shipsim_propulsor_config, thrust_deduction),
  NUMBER(shipsim_propulsor_config, wake_fraction),
  NUMBER(shipsim_propulsor_config, min_azimuth_deg),
  NUMBER(shipsim_propulsor_config, max_azimuth_deg),
  NUMBER(shipsim_propulsor_config, max_azimuth_rate_deg_s),
  NUMBER(shipsim_propulsor_config, shaft_time_constant),
  NUMBER(shipsim_propulsor_config, max_power),
};

static const number_field telegraph_numbers[] = {
  NUMBER(shipsim_telegraph_step_config, rpm),
  NUMBER(shipsim_telegraph_step_config, pitch_ratio),
};

static const number_field fossen_numbers[] = {
  NUMBERS(shipsim_fossen_coefficients, quadratic_damping, 6),
};

#define SN(member) NUMBER(shipsim_son_nomoto_coefficients, member)
static const number_field son_nomoto_numbers[] = {
  SN(m_x), SN(m_y), SN(j_x), SN(j_z), SN(alpha_y), SN(l_x), SN(l_y),
  SN(x_uu), SN(x_vr), SN(x_vv), SN(x_rr), SN(x_phiphi),
  SN(y_v), SN(y_r), SN(y_p), SN(y_phi), SN(y_vvv), SN(y_rrr), SN(y_vvr), SN(y_vrr),
  SN(y_vvphi), SN(y_vphiphi), SN(y_rrphi), SN(y_rphiphi),
  SN(k_v), SN(k_r), SN(k_p), SN(k_phi), SN(k_vvv), SN(k_rrr), SN(k_vvr), SN(k_vrr),
  SN(k_vvphi), SN(k_vphiphi), SN(k_rrphi), SN(k_rphiphi),
  SN(n_v), SN(n_r), SN(n_p), SN(n_phi), SN(n_vvv), SN(n_rrr), SN(n_vvr), SN(n_vrr),
  SN(n_vvphi), SN(n_vphiphi), SN(n_rrphi), SN(n_rphiphi),
  SN(thrust_deduction), SN(wake_fraction), SN(tau), SN(c_pv), SN(c_pr), SN(epsilon),
  SN(kappa), SN(a_h), SN(x_h), SN(gamma), SN(c_rr), SN(c_rrrr), SN(c_rrrv), SN(c_rx),
};
#undef SN

#define MG(member) NUMBER(shipsim_mmg_coefficients, member)
static const number_field mmg_numbers[] = {
  MG(m_x), MG(m_y), MG(j_z), MG(r_0), MG(x_vv), MG(x_vr), MG(x_rr), MG(x_vvvv),
  MG(y_v), MG(y_r), MG(y_vvv), MG(y_vvr), MG(y_vrr), MG(y_rrr),
  MG(n_v), MG(n_r), MG(n_vvv), MG(n_vvr), MG(n_vrr), MG(n_rrr),
  MG(t_p), MG(w_p0), MG(c_1), MG(c_2_positive), MG(c_2_negative),
  MG(t_r), MG(a_h), MG(x_h), MG(gamma_r_negative), MG(gamma_r_positive), MG(l_r),
  MG(epsilon), MG(kappa), MG(f_alpha), MG(rudder_span), MG(lateral_force_depth),
};
#undef MG

#define HRP(member) NUMBER(shipsim_heave_roll_pitch, member)
static const number_field heave_roll_pitch_numbers[] = {
  HRP(heave_added_mass), HRP(roll_added_inertia), HRP(pitch_added_inertia),
  HRP(heave_damping), HRP(roll_damping), HRP(pitch_damping),
};
#undef HRP

static int check_finite(const void *object, const number_field *fields, size_t field_count,
                        const char *base, shipsim_diagnostic *diag)
{
  for (size_t f = 0; f < field_count; f++) {
    for (unsigned k = 0; k < fields[f].count; k++) {
      double value;
      memcpy(&value, (const char *)object + fields[f].offset + k * sizeof value, sizeof value);
      if (isfinite(value))
        continue;
      char member[64];
      if (fields[f].count > 1)
        snprintf(member, sizeof member, "%s[%u]", fields[f].name, k);
      else
        snprintf(member, sizeof member, "%s", fields[f].name);
      return refuse(diag, base, member, "must be a finite number, got %g", value);
    }
  }
  return SHIPSIM_OK;
}

static int check_finite_matrix(const double matrix[6][6], const char *name,
                               shipsim_diagnostic *diag)
{
  for (unsigned i = 0; i < 6; i++)
    for (unsigned j = 0; j < 6; j++)
      if (!isfinite(matrix[i][j])) {
        char member[64];
        snprintf(member, sizeof member, "%s[%u][%u]", name, i, j);
        return refuse(diag, "fossen", member, "must be a finite number, got %g", matrix[i][j]);
      }
  return SHIPSIM_OK;
}

#define COUNT_OF(a) (sizeof(a) / sizeof((a)[0]))

static int check_all_finite(const shipsim_vessel_config *config, shipsim_diagnostic *diag)
{
  int result = check_finite(&config->particulars, particulars_numbers,
                            COUNT_OF(particulars_numbers), "particulars", diag);
  if (result == SHIPSIM_OK && config->fossen != NULL) {
    result = check_finite_matrix(config->fossen->added_mass, "added_mass", diag);
    if (result == SHIPSIM_OK)
      result = check_finite_matrix(config->fossen->linear_damping, "linear_damping", diag);
    if (result == SHIPSIM_OK)
      result = check_finite_matrix(config->fossen->speed_damping, "speed_damping", diag);
    if (result == SHIPSIM_OK)
      result = check_finite(config->fossen, fossen_numbers, COUNT_OF(fossen_numbers),
                            "fossen", diag);
  }
  if (result == SHIPSIM_OK && config->son_nomoto != NULL)
    result = check_finite(config->son_nomoto, son_nomoto_numbers,
                          COUNT_OF(son_nomoto_numbers), "son_nomoto", diag);
  if (result == SHIPSIM_OK && config->mmg != NULL)
    result = check_finite(config->mmg, mmg_numbers, COUNT_OF(mmg_numbers), "mmg", diag);
  if (result == SHIPSIM_OK && config->heave_roll_pitch != NULL)
    result = check_finite(config->heave_roll_pitch, heave_roll_pitch_numbers,
                          COUNT_OF(heave_roll_pitch_numbers), "heave_roll_pitch", diag);
  for (unsigned i = 0; result == SHIPSIM_OK && i < config->rudder_count; i++) {
    shipsim__field_path base;
    snprintf(base, sizeof base, "rudders[%u]", i);
    result = check_finite(&config->rudders[i], rudder_numbers, COUNT_OF(rudder_numbers), base,
                          diag);
  }
  for (unsigned i = 0; result == SHIPSIM_OK && i < config->propulsor_count; i++) {
    const shipsim_propulsor_config *propulsor = &config->propulsors[i];
    shipsim__field_path base;
    snprintf(base, sizeof base, "propulsors[%u]", i);
    result = check_finite(propulsor, propulsor_numbers, COUNT_OF(propulsor_numbers), base,
                          diag);
    for (unsigned j = 0; result == SHIPSIM_OK && j < propulsor->telegraph_count; j++) {
      snprintf(base, sizeof base, "propulsors[%u].telegraph[%u]", i, j);
      result = check_finite(&propulsor->telegraph[j], telegraph_numbers,
                            COUNT_OF(telegraph_numbers), base, diag);
    }
  }
  return result;
}

/* ---- name and model ----------------------------------------------------------------- */

static void model_names(char *buffer, size_t size)
{
  const char *const *names = shipsim_force_model_names();
  size_t used = 0;
  buffer[0] = '\0';
  for (unsigned i = 0; names != NULL && names[i] != NULL && used < size; i++)
    used = shipsim__append(buffer, size, used, "%s%s", i > 0 ? ", " : "", names[i]);
  if (buffer[0] == '\0')
    snprintf(buffer, size, "(none registered)");
}

static int check_model(const shipsim_vessel_config *config, shipsim_diagnostic *diag)
{
  char known[160];
  if (shipsim__is_blank(config->name))
    return refuse(diag, "", "name", "must not be empty: the vessel's name");
  if (shipsim__is_blank(config->model)) {
    model_names(known, sizeof known);
    return refuse(diag, "", "model", "must name the force model; known models: %s", known);
  }
  if (shipsim_force_model_find(config->model) == NULL) {
    model_names(known, sizeof known);
    return refuse(diag, "", "model", "unknown force model '%s'; known models: %s",
                  config->model, known);
  }
  if (strcmp(config->model, "fossen") == 0 && config->fossen == NULL)
    return refuse(diag, "", "model", "model 'fossen' needs a 'fossen:' block with "
                  "added_mass, linear_damping and quadratic_damping");
  if (strcmp(config->model, "son_nomoto") == 0 && config->son_nomoto == NULL)
    return refuse(diag, "", "model", "model 'son_nomoto' needs a 'son_nomoto:' block with "
                  "the published coefficients");
  if (strcmp(config->model, "mmg") == 0 && config->mmg == NULL)
    return refuse(diag, "", "model", "model 'mmg' needs an 'mmg:' block with the hull and "
                  "interaction coefficients");
  return SHIPSIM_OK;
}

/* ---- particulars -------------------------------------------------------------------- */

static int check_positive(double value, const char *base, const char *member,
                          const char *unit, shipsim_diagnostic *diag)
{
  if (value > 0.0)
    return SHIPSIM_OK;
  return refuse(diag, base, member, "must be > 0%s%s, got %g", unit[0] != '\0' ? " " : "",
                unit, value);
}

static int check_particulars(const shipsim_particulars *p, shipsim_diagnostic *diag)
{
  static const char *const base = "particulars";
  int result;
  if ((result = check_positive(p->length, base, "length", "m", diag)) != SHIPSIM_OK ||
      (result = check_positive(p->beam, base, "beam", "m", diag)) != SHIPSIM_OK ||
      (result = check_positive(p->draught, base, "draught", "m", diag)) != SHIPSIM_OK ||
      (result = check_positive(p->mass, base, "mass", "kg", diag)) != SHIPSIM_OK)
    return result;
  if (p->water_density < MIN_WATER_DENSITY || p->water_density > MAX_WATER_DENSITY)
    return refuse(diag, base, "water_density", "must be between %g and %g kg/m^3 (fresh "
                  "water 1000, sea water 1025), got %g", MIN_WATER_DENSITY, MAX_WATER_DENSITY,
                  p->water_density);
  if (p->beam >= p->length)
    return refuse(diag, base, "beam", "beam %g m is not less than the length %g m",
                  p->beam, p->length);
  if (p->draught >= p->length)
    return refuse(diag, base, "draught", "draught %g m is not less than the length %g m",
                  p->draught, p->length);
  double box = p->water_density * p->length * p->beam * p->draught;
  double block = p->mass / box;
  if (block > MAX_BLOCK_COEFFICIENT)
    return refuse(diag, base, "mass", "mass %g kg is more than the box L*B*T of water "
                  "holds (%g kg): block coefficient %.3g > 1", p->mass, box, block);
  if (block < MIN_BLOCK_COEFFICIENT)
    return refuse(diag, base, "mass", "mass %g kg gives an implausible block coefficient "
                  "m/(rho L B T) = %.3g (< %g); is the mass in kg?", p->mass, block,
                  MIN_BLOCK_COEFFICIENT);
  if (fabs(p->cg[0]) > p->length / 2.0)
    return refuse(diag, base, "cg[0]", "centre of gravity x = %g m lies outside the hull "
                  "(|x| <= L/2 = %g m)", p->cg[0], p->length / 2.0);
  if (fabs(p->cg[1]) > p->beam / 2.0)
    return refuse(diag, base, "cg[1]", "centre of gravity y = %g m lies outside the hull "
                  "(|y| <= B/2 = %g m)", p->cg[1], p->beam / 2.0);
  static const char *const radius[3] = { "r44 (roll)", "r55 (pitch)", "r66 (yaw)" };
  const double largest[3] = { p->beam, p->length, p->length };
  const char *const largest_name[3] = { "beam", "length", "length" };
  for (unsigned k = 0; k < 3; k++) {
    char member[16];
    snprintf(member, sizeof member, "gyration[%u]", k);
    if (p->gyration[k] <= 0.0)
      return refuse(diag, base, member, "radius of gyration %s must be > 0 m, got %g",
                    radius[k], p->gyration[k]);
    if (p->gyration[k] >= largest[k])
      return refuse(diag, base, member, "radius of gyration %s = %g m is not less than the "
                    "%s %g m", radius[k], p->gyration[k], largest_name[k], largest[k]);
  }
  if (p->gm_transverse <= 0.0)
    return refuse(diag, base, "gm_transverse", "must be > 0 m, got %g: a vessel with a "
                  "transverse metacentric height <= 0 is unstable at rest (it lolls or "
                  "capsizes)", p->gm_transverse);
  if (p->gm_longitudinal <= 0.0)
    return refuse(diag, base, "gm_longitudinal", "must be > 0 m, got %g: a vessel with a "
                  "longitudinal metacentric height <= 0 is unstable at rest",
                  p->gm_longitudinal);
  if ((result = check_positive(p->waterplane_area, base, "waterplane_area", "m^2", diag)) !=
      SHIPSIM_OK)
    return result;
  if (p->waterplane_area > p->length * p->beam)
    return refuse(diag, base, "waterplane_area", "waterplane area %g m^2 is larger than "
                  "L*B = %g m^2", p->waterplane_area, p->length * p->beam);
  return SHIPSIM_OK;
}

/* ---- Fossen coefficients ------------------------------------------------------------ */

static int check_fossen(const shipsim_fossen_coefficients *fossen, shipsim_diagnostic *diag)
{
  char member[48];
  for (unsigned i = 0; i < 6; i++) {
    for (unsigned j = i + 1; j < 6; j++) {
      double upper = fossen->added_mass[i][j], lower = fossen->added_mass[j][i];
      double scale = fmax(fabs(upper), fabs(lower));
      if (fabs(upper - lower) <= SYMMETRY_TOLERANCE * scale)
        continue;
      snprintf(member, sizeof member, "added_mass[%u][%u]", j, i);
      return refuse(diag, "fossen", member, "the added mass matrix must be symmetric: "
                    "added_mass[%u][%u] = %g but added_mass[%u][%u] = %g", i, j, upper, j, i,
                    lower);
    }
  }
  for (unsigned i = 0; i < 6; i++) {
    if (fossen->added_mass[i][i] < 0.0) {
      snprintf(member, sizeof member, "added_mass[%u][%u]", i, i);
      return refuse(diag, "fossen", member, "diagonal of the added mass must be >= 0, got %g",
                    fossen->added_mass[i][i]);
    }
    if (fossen->linear_damping[i][i] < 0.0) {
      snprintf(member, sizeof member, "linear_damping[%u][%u]", i, i);
      return refuse(diag, "fossen", member, "diagonal of the linear damping must be >= 0 "
                    "(negative damping feeds energy in), got %g", fossen->linear_damping[i][i]);
    }
    if (fossen->speed_damping[i][i] < 0.0) {
      snprintf(member, sizeof member, "speed_damping[%u][%u]", i, i);
      return refuse(diag, "fossen", member, "diagonal of the speed-dependent damping must be "
                    ">= 0 (negative damping feeds energy in), got %g",
                    fossen->speed_damping[i][i]);
    }
    if (fossen->quadratic_damping[i] < 0.0) {
      snprintf(member, sizeof member, "quadratic_damping[%u]", i);
      return refuse(diag, "fossen", member, "quadratic damping must be >= 0 (negative "
                    "damping feeds energy in), got %g", fossen->quadratic_damping[i]);
    }
  }
  return SHIPSIM_OK;
}

/* ---- son_nomoto, mmg, heave_roll_pitch ----------------------------------------------- */

/* value within [low, high) (or [low, high] when closed), else a refusal. */
static int check_range(double value, double low, double high, bool closed, const char *base,
                       const char *member, const char *what, shipsim_diagnostic *diag)
{
  if (value >= low && (closed ? value <= high : value < high))
    return SHIPSIM_OK;
  return refuse(diag, base, member, "%s must be in [%g, %g%s, got %g", what, low, high,
                closed ? "]" : ")", value);
}

/* The model's own shaft propellers must leave t and w to the model block. */
static int check_model_owns_interaction(const shipsim_vessel_config *config,
                                        const char *block, shipsim_diagnostic *diag)
{
  for (unsigned i = 0; i < config->propulsor_count; i++) {
    const shipsim_propulsor_config *p = &config->propulsors[i];
    if (p->kind != SHIPSIM_PROPULSOR_SHAFT)
      continue;
    shipsim__field_path base;
    snprintf(base, sizeof base, "propulsors[%u]", i);
    if (p->thrust_deduction != 0.0)
      return refuse(diag, base, "thrust_deduction", "must be left out for model '%s': its "
                    "'%s:' block holds the thrust deduction of the shaft propeller",
                    config->model, block);
    if (p->wake_fraction != 0.0)
      return refuse(diag, base, "wake_fraction", "must be left out for model '%s': its "
                    "'%s:' block holds the wake of the shaft propeller", config->model, block);
  }
  return SHIPSIM_OK;
}

static int check_son_nomoto(const shipsim_vessel_config *config, shipsim_diagnostic *diag)
{
  const shipsim_son_nomoto_coefficients *c = config->son_nomoto;
  static const char *const base = "son_nomoto";
  const struct { const char *name; double value; } masses[] = {
    {"m_x", c->m_x}, {"m_y", c->m_y}, {"j_x", c->j_x}, {"j_z", c->j_z}};
  int result;
  for (size_t i = 0; i < COUNT_OF(masses); i++)
    if (masses[i].value < 0.0)
      return refuse(diag, base, masses[i].name, "added mass and inertia must be >= 0, got %g",
                    masses[i].value);
  if ((result = check_range(c->thrust_deduction, 0.0, 1.0, false, base, "thrust_deduction",
                            "thrust deduction t", diag)) != SHIPSIM_OK ||
      (result = check_range(c->wake_fraction, 0.0, 1.0, false, base, "wake_fraction",
                            "wake fraction w_p", diag)) != SHIPSIM_OK ||
      (result = check_positive(c->epsilon, base, "epsilon", "", diag)) != SHIPSIM_OK)
    return result;
  if (c->kappa < 0.0)
    return refuse(diag, base, "kappa", "must be >= 0, got %g", c->kappa);
  if (config->rudder_count < 1)
    return refuse(diag, "", "rudders", "model 'son_nomoto' needs a rudder (rudders[0]) behind "
                  "the shaft propeller");
  const int p = config->rudders[0].propulsor;
  if (p < 0 || (unsigned)p >= config->propulsor_count ||
      config->propulsors[p].kind != SHIPSIM_PROPULSOR_SHAFT)
    return refuse(diag, "rudders[0]", "propulsor", "model 'son_nomoto' needs rudders[0] "
                  "behind a shaft propeller: give that propulsor's index, got %d", p);
  return check_model_owns_interaction(config, base, diag);
}

static int check_mmg(const shipsim_vessel_config *config, shipsim_diagnostic *diag)
{
  const shipsim_mmg_coefficients *c = config->mmg;
  static const char *const base = "mmg";
  const struct { const char *name; double value; } not_negative[] = {
    {"m_x", c->m_x}, {"m_y", c->m_y}, {"j_z", c->j_z}, {"r_0", c->r_0}, {"c_1", c->c_1},
    {"kappa", c->kappa}};
  const struct { const char *name; double value; } positive[] = {
    {"c_2_positive", c->c_2_positive}, {"c_2_negative", c->c_2_negative},
    {"gamma_r_negative", c->gamma_r_negative}, {"gamma_r_positive", c->gamma_r_positive},
    {"epsilon", c->epsilon}, {"f_alpha", c->f_alpha}, {"rudder_span", c->rudder_span}};
  const struct { const char *name; double value; } fractions[] = {
    {"t_p", c->t_p}, {"w_p0", c->w_p0}, {"t_r", c->t_r}, {"a_h", c->a_h}};
  int result;
  for (size_t i = 0; i < COUNT_OF(not_negative); i++)
    if (not_negative[i].value < 0.0)
      return refuse(diag, base, not_negative[i].name, "must be >= 0, got %g",
                    not_negative[i].value);
  for (size_t i = 0; i < COUNT_OF(positive); i++)
    if ((result = check_positive(positive[i].value, base, positive[i].name, "", diag)) !=
        SHIPSIM_OK)
      return result;
  for (size_t i = 0; i < COUNT_OF(fractions); i++)
    if ((result = check_range(fractions[i].value, 0.0, 1.0, false, base, fractions[i].name,
                              fractions[i].name, diag)) != SHIPSIM_OK)
      return result;
  if ((result = check_range(c->lateral_force_depth, 0.0, config->particulars.draught, true,
                            base, "lateral_force_depth", "the depth of the hull's side force "
                            "(m below the waterline)", diag)) != SHIPSIM_OK)
    return result;
  for (unsigned k = 0; k < config->rudder_count; k++) {
    const int p = config->rudders[k].propulsor;
    if (p < 0 || (unsigned)p >= config->propulsor_count ||
        config->propulsors[p].kind != SHIPSIM_PROPULSOR_SHAFT)
      continue;
    const double eta = config->propulsors[p].diameter / c->rudder_span;
    if (eta > 1.0)
      return refuse(diag, base, "rudder_span", "rudder span %g m is less than the diameter "
                    "%g m of the propeller ahead of rudders[%u]: MMG's rudder inflow assumes "
                    "eta = D_P / H_R <= 1", c->rudder_span, config->propulsors[p].diameter, k);
  }
  return check_model_owns_interaction(config, base, diag);
}

static int check_heave_roll_pitch(const shipsim_heave_roll_pitch *h, shipsim_diagnostic *diag)
{
  static const char *const base = "heave_roll_pitch";
  const struct { const char *name; double value; double high; } members[] = {
    {"heave_added_mass", h->heave_added_mass, 5.0},
    {"roll_added_inertia", h->roll_added_inertia, 5.0},
    {"pitch_added_inertia", h->pitch_added_inertia, 5.0},
    {"heave_damping", h->heave_damping, 1.0},
    {"roll_damping", h->roll_damping, 1.0},
    {"pitch_damping", h->pitch_damping, 1.0}};
  for (size_t i = 0; i < COUNT_OF(members); i++) {
    int result = check_range(members[i].value, 0.0, members[i].high, true, base,
                             members[i].name, members[i].high > 1.0
                                                  ? "an added-inertia ratio"
                                                  : "a damping ratio (1 = critical)",
                             diag);
    if (result != SHIPSIM_OK)
      return result;
  }
  return SHIPSIM_OK;
}

/* ---- rudders ------------------------------------------------------------------------ */

static int check_rudder(const shipsim_vessel_config *config, unsigned index,
                        shipsim_diagnostic *diag)
{
  const shipsim_rudder_config *rudder = &config->rudders[index];
  const shipsim_particulars *p = &config->particulars;
  shipsim__field_path base;
  int result;
  snprintf(base, sizeof base, "rudders[%u]", index);

  if (shipsim__is_blank(rudder->name))
    return refuse(diag, base, "name", "must not be empty");
  if ((result = check_positive(rudder->area, base, "area", "m^2", diag)) != SHIPSIM_OK)
    return result;
  double lateral = p->length * p->draught;
  if (rudder->area >= lateral)
    return refuse(diag, base, "area", "rudder area %g m^2 is larger than the hull's lateral "
                  "area L*T = %g m^2", rudder->area, lateral);
  if ((result = check_positive(rudder->aspect_ratio, base, "aspect_ratio", "", diag)) !=
      SHIPSIM_OK)
    return result;
  if (rudder->max_angle_deg <= 0.0 || rudder->max_angle_deg > 90.0)
    return refuse(diag, base, "max_angle_deg", "must be in (0, 90] deg, got %g",
                  rudder->max_angle_deg);
  if ((result = check_positive(rudder->max_rate_deg_s, base, "max_rate_deg_s", "deg/s",
                               diag)) != SHIPSIM_OK)
    return result;
  if (rudder->propulsor < -1 ||
      (rudder->propulsor >= 0 && (unsigned)rudder->propulsor >= config->propulsor_count)) {
    if (config->propulsor_count == 0)
      return refuse(diag, base, "propulsor", "propulsor %d does not exist: the vessel has no "
                    "propulsors; use -1 for a rudder with no propeller ahead of it",
                    rudder->propulsor);
    return refuse(diag, base, "propulsor", "propulsor %d does not exist: must be -1 (none) "
                  "or an index of propulsors, 0 to %u", rudder->propulsor,
                  config->propulsor_count - 1);
  }
  return SHIPSIM_OK;
}

/* ---- propulsors --------------------------------------------------------------------- */

static int check_azimuth(const shipsim_propulsor_config *propulsor, const char *base,
                         shipsim_diagnostic *diag)
{
  bool turns = propulsor->kind == SHIPSIM_PROPULSOR_AZIMUTH ||
               propulsor->kind == SHIPSIM_PROPULSOR_POD;
  if (!turns) {
    const char *member = propulsor->min_azimuth_deg != 0.0   ? "min_azimuth_deg"
                         : propulsor->max_azimuth_deg != 0.0 ? "max_azimuth_deg"
                         : propulsor->max_azimuth_rate_deg_s != 0.0
                             ? "max_azimuth_rate_deg_s"
                             : NULL;
    if (member == NULL)
      return SHIPSIM_OK;
    return refuse(diag, base, member, "a %s propulsor does not turn: azimuth limits apply "
                  "to the azimuth and pod kinds only", kind_name(propulsor->kind));
  }
  if (propulsor->min_azimuth_deg < -MAX_AZIMUTH_DEG)
    return refuse(diag, base, "min_azimuth_deg", "must be >= %g deg, got %g", -MAX_AZIMUTH_DEG,
                  propulsor->min_azimuth_deg);
  if (propulsor->max_azimuth_deg > MAX_AZIMUTH_DEG)
    return refuse(diag, base, "max_azimuth_deg", "must be <= %g deg, got %g", MAX_AZIMUTH_DEG,
                  propulsor->max_azimuth_deg);
  if (propulsor->min_azimuth_deg >= propulsor->max_azimuth_deg)
    return refuse(diag, base, "min_azimuth_deg", "azimuth limits are the wrong way round: "
                  "min_azimuth_deg %g is not below max_azimuth_deg %g",
                  propulsor->min_azimuth_deg, propulsor->max_azimuth_deg);
  return check_positive(propulsor->max_azimuth_rate_deg_s, base, "max_azimuth_rate_deg_s",
                        "deg/s", diag);
}

static int check_telegraph(const shipsim_propulsor_config *propulsor, unsigned index,
                           shipsim_diagnostic *diag)
{
  for (unsigned j = 0; j < propulsor->telegraph_count; j++) {
    const shipsim_telegraph_step_config *step = &propulsor->telegraph[j];
    shipsim__field_path base;
    snprintf(base, sizeof base, "propulsors[%u].telegraph[%u]", index, j);
    if (shipsim__is_blank(step->name))
      return refuse(diag, base, "name", "must not be empty (e.g. \"half ahead\")");
    for (unsigned k = 0; k < j; k++)
      if (propulsor->telegraph[k].step == step->step)
        return refuse(diag, base, "step", "step %d appears twice (telegraph[%u] and "
                      "telegraph[%u]); each step needs its own number", step->step, k, j);
    if (step->rpm > propulsor->max_rpm)
      return refuse(diag, base, "rpm", "telegraph rpm %g is beyond max_rpm %g", step->rpm,
                    propulsor->max_rpm);
    if (step->rpm < propulsor->min_rpm)
      return refuse(diag, base, "rpm", "telegraph rpm %g is beyond min_rpm %g", step->rpm,
                    propulsor->min_rpm);
    if (propulsor->controllable_pitch && (step->pitch_ratio < propulsor->min_pitch_ratio ||
                                          step->pitch_ratio > propulsor->max_pitch_ratio))
      return refuse(diag, base, "pitch_ratio", "pitch ratio %g is outside the pitch limits "
                    "[%g, %g]", step->pitch_ratio, propulsor->min_pitch_ratio,
                    propulsor->max_pitch_ratio);
  }
  return SHIPSIM_OK;
}

static int check_propulsor(const shipsim_vessel_config *config, unsigned index,
                           shipsim_diagnostic *diag)
{
  const shipsim_propulsor_config *propulsor = &config->propulsors[index];
  const shipsim_particulars *p = &config->particulars;
  shipsim__field_path base;
  int result;
  snprintf(base, sizeof base, "propulsors[%u]", index);

  if (shipsim__is_blank(propulsor->name))
    return refuse(diag, base, "name", "must not be empty");
  if (kind_name(propulsor->kind) == NULL)
    return refuse(diag, base, "kind", "unknown kind %d; expected shaft, tunnel, azimuth or "
                  "pod", (int)propulsor->kind);
  if ((result = check_positive(propulsor->diameter, base, "diameter", "m", diag)) !=
      SHIPSIM_OK)
    return result;
  if (propulsor->diameter >= p->beam)
    return refuse(diag, base, "diameter", "diameter %g m is not smaller than the beam %g m",
                  propulsor->diameter, p->beam);
  if (propulsor->min_rpm > propulsor->max_rpm)
    return refuse(diag, base, "min_rpm", "min_rpm %g is above max_rpm %g: the rpm limits are "
                  "the wrong way round", propulsor->min_rpm, propulsor->max_rpm);
  if (propulsor->max_rpm <= 0.0)
    return refuse(diag, base, "max_rpm", "must be > 0 rev/min, got %g", propulsor->max_rpm);
  if (propulsor->min_rpm > 0.0)
    return refuse(diag, base, "min_rpm", "must be <= 0 rev/min (the most negative, astern, "
                  "revolutions; 0 if it does not reverse), got %g", propulsor->min_rpm);
  if ((result = check_positive(propulsor->max_rpm_rate, base, "max_rpm_rate",
                               "rev/min per second", diag)) != SHIPSIM_OK)
    return result;
  if (propulsor->min_pitch_ratio >= propulsor->max_pitch_ratio)
    return refuse(diag, base, "min_pitch_ratio", "pitch limits are the wrong way round: "
                  "min_pitch_ratio %g is not below max_pitch_ratio %g",
                  propulsor->min_pitch_ratio, propulsor->max_pitch_ratio);
  if (propulsor->kt[0] <= 0.0)
    return refuse(diag, base, "kt[0]", "K_T at J = 0 (bollard pull) must be > 0, got %g",
                  propulsor->kt[0]);
  if ((propulsor->kq[0] != 0.0 || propulsor->kq[1] != 0.0 || propulsor->kq[2] != 0.0) &&
      propulsor->kq[0] <= 0.0)
    return refuse(diag, base, "kq[0]", "K_Q at J = 0 must be > 0 when a torque curve is "
                  "given, got %g", propulsor->kq[0]);
  if (propulsor->four_quadrant < SHIPSIM_FOUR_QUADRANT_NONE ||
      propulsor->four_quadrant > SHIPSIM_FOUR_QUADRANT_B5_75_PD10)
    return refuse(diag, base, "four_quadrant", "unknown four-quadrant series %d",
                  (int)propulsor->four_quadrant);
  if (propulsor->kind == SHIPSIM_PROPULSOR_TUNNEL &&
      propulsor->four_quadrant != SHIPSIM_FOUR_QUADRANT_NONE)
    return refuse(diag, base, "four_quadrant", "a tunnel thruster's propeller is symmetric "
                  "and has no four-quadrant series of a B-series screw");
  if (propulsor->shaft_time_constant < 0.0)
    return refuse(diag, base, "shaft_time_constant", "must be >= 0 s (0: no lag), got %g",
                  propulsor->shaft_time_constant);
  if (propulsor->max_power < 0.0)
    return refuse(diag, base, "max_power", "must be >= 0 W (0: no torque limit), got %g",
                  propulsor->max_power);
  if (propulsor->thrust_deduction < 0.0 || propulsor->thrust_deduction >= 1.0)
    return refuse(diag, base, "thrust_deduction", "must be in [0, 1), got %g",
                  propulsor->thrust_deduction);
  if (propulsor->wake_fraction < 0.0 || propulsor->wake_fraction >= 1.0)
    return refuse(diag, base, "wake_fraction", "must be in [0, 1), got %g",
                  propulsor->wake_fraction);
  if ((result = check_azimuth(propulsor, base, diag)) != SHIPSIM_OK)
    return result;
  return check_telegraph(propulsor, index, diag);
}

int shipsim_vessel_config_check(const shipsim_vessel_config *config, shipsim_diagnostic *diag)
{
  shipsim_diagnostic scratch;
  int result;
  if (diag == NULL)
    diag = &scratch;
  shipsim_diagnostic_clear(diag); /* file and line are the caller's to fill */
  if (config == NULL) {
    shipsim_diagnostic_set(diag, NULL, "no vessel config");
    return SHIPSIM_E_INVALID;
  }
  if ((result = check_counts(config, diag)) != SHIPSIM_OK ||
      (result = check_all_finite(config, diag)) != SHIPSIM_OK ||
      (result = check_model(config, diag)) != SHIPSIM_OK ||
      (result = check_particulars(&config->particulars, diag)) != SHIPSIM_OK)
    return result;
  if (config->fossen != NULL && (result = check_fossen(config->fossen, diag)) != SHIPSIM_OK)
    return result;
  if (config->heave_roll_pitch != NULL &&
      (result = check_heave_roll_pitch(config->heave_roll_pitch, diag)) != SHIPSIM_OK)
    return result;
  for (unsigned i = 0; i < config->rudder_count; i++)
    if ((result = check_rudder(config, i, diag)) != SHIPSIM_OK)
      return result;
  for (unsigned i = 0; i < config->propulsor_count; i++)
    if ((result = check_propulsor(config, i, diag)) != SHIPSIM_OK)
      return result;
  if (strcmp(config->model, "son_nomoto") == 0 &&
      (result = check_son_nomoto(config, diag)) != SHIPSIM_OK)
    return result;
  if (strcmp(config->model, "mmg") == 0 && (result = check_mmg(config, diag)) != SHIPSIM_OK)
    return result;
  return shipsim__vessel_check_sea_blocks(config, diag);
}
