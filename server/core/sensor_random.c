/*
 * sensor_random.c — the sensors' noise from the simulation's one generator
 * (shipsim/sensor_random.h on shipsim/random.h: xoshiro256** seeded through splitmix64),
 * with normal deviates by the Box-Muller transform (Box & Muller 1958, Ann. Math. Stat.
 * 29(2)): u1 in (0, 1], u2 in [0, 1): r = sqrt(-2 ln u1), z0 = r cos(2 pi u2),
 * z1 = r sin(2 pi u2); both values of a pair are used.
 */
#include "shipsim/sensor_random.h"

#include <math.h>

#include "shipsim/scalar_math.h"

void shipsim_sensor_rng_seed(shipsim_sensor_rng *rng, uint64_t seed)
{
  shipsim_random_seed(&rng->random, seed);
  rng->spare = 0.0;
  rng->has_spare = false;
}

uint64_t shipsim_sensor_rng_next(shipsim_sensor_rng *rng)
{
  return shipsim_random_next(&rng->random);
}

double shipsim_sensor_rng_uniform(shipsim_sensor_rng *rng)
{
  return shipsim_random_uniform(&rng->random);
}

double shipsim_sensor_rng_gaussian(shipsim_sensor_rng *rng)
{
  if (rng->has_spare) {
    rng->has_spare = false;
    return rng->spare;
  }
  double u1 = 1.0 - shipsim_sensor_rng_uniform(rng); /* (0, 1] */
  double u2 = shipsim_sensor_rng_uniform(rng);
  double r = sqrt(-2.0 * log(u1));
  rng->spare = r * sin(2.0 * SHIPSIM_PI * u2);
  rng->has_spare = true;
  return r * cos(2.0 * SHIPSIM_PI * u2);
}

uint64_t shipsim_sensor_rng_derive(uint64_t base, uint64_t a, uint64_t b, uint64_t c)
{
  return shipsim_random_derive(shipsim_random_derive(shipsim_random_derive(base, a + 1), b + 1),
                               c + 1);
}
