/*
 * wind_loads.c — Blendermann's (1994) wind loads on a vessel (equations, frames and source
 * in shipsim/wind.h).
 */
#include <math.h>
#include <string.h>

#include "shipsim/scalar_math.h"
#include "shipsim/wind.h"

/* Blendermann (1994) per type: CD_t, CD_l,AF(0) (bow), CD_l,AF(pi) (stern), delta, kappa.
 * Table as in MSS blendermann94.m; the drilling vessel's ranges are taken at mid-range. */
typedef struct blendermann_row {
  const char *name;
  double cd_t, cd_l_bow, cd_l_stern, delta, kappa;
} blendermann_row;

static const blendermann_row table[SHIPSIM_WIND_TYPE_COUNT] = {
  [SHIPSIM_WIND_CAR_CARRIER] = {"car_carrier", 0.95, 0.55, 0.60, 0.80, 1.2},
  [SHIPSIM_WIND_CARGO_LOADED] = {"cargo_loaded", 0.85, 0.65, 0.55, 0.40, 1.7},
  [SHIPSIM_WIND_CARGO_CONTAINERS_ON_DECK] = {"cargo_containers", 0.85, 0.55, 0.50,
                                              0.40, 1.4},
  [SHIPSIM_WIND_CONTAINER_SHIP] = {"container_ship", 0.90, 0.55, 0.55, 0.40, 1.4},
  [SHIPSIM_WIND_DESTROYER] = {"destroyer", 0.85, 0.60, 0.65, 0.65, 1.1},
  [SHIPSIM_WIND_DIVING_SUPPORT] = {"diving_support", 0.90, 0.60, 0.80, 0.55, 1.7},
  [SHIPSIM_WIND_DRILLING_VESSEL] = {"drilling_vessel", 1.00, 0.85, 0.925, 0.10, 1.7},
  [SHIPSIM_WIND_FERRY] = {"ferry", 0.90, 0.45, 0.50, 0.80, 1.1},
  [SHIPSIM_WIND_FISHING_VESSEL] = {"fishing_vessel", 0.95, 0.70, 0.70, 0.40, 1.1},
  [SHIPSIM_WIND_LNG_TANKER] = {"lng_tanker", 0.70, 0.60, 0.65, 0.50, 1.1},
  [SHIPSIM_WIND_OFFSHORE_SUPPLY] = {"offshore_supply", 0.90, 0.55, 0.80, 0.55, 1.2},
  [SHIPSIM_WIND_PASSENGER_LINER] = {"passenger_liner", 0.90, 0.40, 0.40, 0.80, 1.2},
  [SHIPSIM_WIND_RESEARCH_VESSEL] = {"research_vessel", 0.85, 0.55, 0.65, 0.60, 1.4},
  [SHIPSIM_WIND_SPEED_BOAT] = {"speed_boat", 0.90, 0.55, 0.60, 0.60, 1.1},
  [SHIPSIM_WIND_TANKER_LOADED] = {"tanker_loaded", 0.70, 0.90, 0.55, 0.40, 3.1},
  [SHIPSIM_WIND_TANKER_BALLAST] = {"tanker_ballast", 0.70, 0.75, 0.55, 0.40, 2.2},
  [SHIPSIM_WIND_TENDER] = {"tender", 0.85, 0.55, 0.55, 0.65, 1.1},
};

const char *shipsim_wind_type_name(shipsim_wind_vessel_type type)
{
  if ((int)type < 0 || type >= SHIPSIM_WIND_TYPE_COUNT)
    return NULL;
  return table[type].name;
}

void shipsim_wind_coefficients(const shipsim_wind_config *c, double gamma,
                               double coefficients[4])
{
  const blendermann_row *row = &table[c->type];
  gamma = remainder(gamma, 2.0 * SHIPSIM_PI);
  const double side = gamma < 0.0 ? -1.0 : 1.0;   /* the formulas hold for 0..pi */
  const double g = fabs(gamma);
  const double cd_l_af = g <= 0.5 * SHIPSIM_PI ? row->cd_l_bow : row->cd_l_stern;
  const double cd_l = cd_l_af * c->frontal_area / c->lateral_area;
  const double s2 = sin(2.0 * g);
  const double den = 1.0 - 0.5 * row->delta * (1.0 - cd_l / row->cd_t) * s2 * s2;
  const double cy = row->cd_t * sin(g) / den;
  const double mean_height = c->lateral_area / c->length_overall;
  coefficients[0] = -cd_l_af * cos(g) / den;
  coefficients[1] = side * cy;
  coefficients[2] = side * row->kappa * (c->lateral_centroid[1] / mean_height) * cy;
  coefficients[3] =
      side * (c->lateral_centroid[0] / c->length_overall - 0.18 * (g - 0.5 * SHIPSIM_PI)) * cy;
}

void shipsim_wind_load(const shipsim_wind_config *c, double speed, double direction,
                       const double eta[6], const double nu[6], double force[6])
{
  memset(force, 0, 6 * sizeof force[0]);
  if (c == NULL)
    return;
  /* Wind velocity (towards) in NED, then in body axes by the heading alone. */
  const double vn = -speed * cos(direction), ve = -speed * sin(direction);
  const double cpsi = cos(eta[5]), spsi = sin(eta[5]);
  const double u_w = cpsi * vn + spsi * ve;
  const double v_w = -spsi * vn + cpsi * ve;
  const double u_rw = nu[0] - u_w, v_rw = nu[1] - v_w;
  const double v2 = u_rw * u_rw + v_rw * v_rw;
  if (!(v2 > 0.0))
    return;
  double coefficient[4];
  shipsim_wind_coefficients(c, -atan2(v_rw, u_rw), coefficient);
  const double q = 0.5 * SHIPSIM_AIR_DENSITY * v2;
  const double mean_height = c->lateral_area / c->length_overall;
  force[0] = q * c->frontal_area * coefficient[0];
  force[1] = q * c->lateral_area * coefficient[1];
  force[3] = q * c->lateral_area * mean_height * coefficient[2];
  force[5] = q * c->lateral_area * c->length_overall * coefficient[3];
}
