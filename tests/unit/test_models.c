/*
 * test_models.c — each force model's right-hand side at a few states, against numbers
 * worked out by hand from the coefficient tables below (the published sets), and the
 * mirror symmetry of a symmetric model.
 *
 * The hand computations use the published equations directly (the prime system, as the
 * papers write it), not the SI form the models are coded in, so a slip in the expansion
 * shows. The rigid-body Coriolis and restoring terms, tested on their own in
 * test_vessel_dynamics.c, are taken from shipsim/rigid_body.h here; everything else is
 * in the expected numbers.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "shipsim/force_model.h"
#include "shipsim/rigid_body.h"
#include "shipsim/scalar_math.h"
#include "test_assert.h"

/* Relative comparison for forces of very different sizes. */
#define assert_close(a, b) assert_near((a), (b), 1e-7 * fmax(1.0, fabs((double)(b))))

/* ---- Son & Nomoto: the published table (MSS container.m, 2022) ---------------------- */

typedef struct son_nomoto_vessel {
  shipsim_vessel_config config;
  shipsim_son_nomoto_coefficients c;
  shipsim_rudder_config rudder;
  shipsim_propulsor_config propeller;
} son_nomoto_vessel;

static void son_nomoto_vessel_init(son_nomoto_vessel *v)
{
  memset(v, 0, sizeof *v);
  v->c = (shipsim_son_nomoto_coefficients){
      .m_x = 0.000238, .m_y = 0.007049, .j_x = 0.0000034, .j_z = 0.000419, .alpha_y = 0.05,
      .l_x = 0.0313, .l_y = 0.0313,
      .x_uu = -0.0004226, .x_vr = -0.00311, .x_vv = -0.00386, .x_rr = 0.00020,
      .x_phiphi = -0.00020,
      .y_v = -0.0116, .y_r = 0.00242, .y_p = 0.0, .y_phi = -0.000063, .y_vvv = -0.109,
      .y_rrr = 0.00177, .y_vvr = 0.0214, .y_vrr = -0.0405, .y_vvphi = 0.04605,
      .y_vphiphi = 0.00304, .y_rrphi = 0.009325, .y_rphiphi = -0.001368,
      .k_v = 0.0003026, .k_r = -0.000063, .k_p = -0.0000075, .k_phi = -0.000021,
      .k_vvv = 0.002843, .k_rrr = -0.0000462, .k_vvr = -0.000588, .k_vrr = 0.0010565,
      .k_vvphi = -0.0012012, .k_vphiphi = -0.0000793, .k_rrphi = -0.000243,
      .k_rphiphi = 0.00003569,
      .n_v = -0.0038545, .n_r = -0.00222, .n_p = 0.000213, .n_phi = -0.0001424,
      .n_vvv = 0.001492, .n_rrr = -0.00229, .n_vvr = -0.0424, .n_vrr = 0.00156,
      .n_vvphi = -0.019058, .n_vphiphi = -0.0053766, .n_rrphi = -0.0038592,
      .n_rphiphi = 0.0024195,
      .thrust_deduction = 0.175, .wake_fraction = 0.184, .tau = 1.09, .epsilon = 0.921,
      .kappa = 0.631, .a_h = 0.237, .x_h = -0.48, .gamma = 0.088, .c_rr = -0.156,
      .c_rrrr = -0.275, .c_rrrv = 1.96, .c_rx = 0.71};
  /* L 175 m, the CG at the body origin (the published reference point), x_R' = -0.5,
   * z_R' = 0.033 (5.775 m below the CG), x_P' = -0.526, A_R 33.0376, Lambda 1.8219. */
  v->rudder = (shipsim_rudder_config){.name = "rudder", .position = {-87.5, 0.0, 5.775},
                                      .area = 33.0376, .aspect_ratio = 1.8219,
                                      .max_angle_deg = 35.0, .max_rate_deg_s = 2.32,
                                      .propulsor = 0};
  v->propeller = (shipsim_propulsor_config){
      .name = "main engine", .kind = SHIPSIM_PROPULSOR_SHAFT, .position = {-92.05, 0.0, 0.0},
      .diameter = 6.533, .min_rpm = -100.0, .max_rpm = 160.0, .max_rpm_rate = 2.0,
      .kt = {0.527, -0.455, 0.0}, .four_quadrant = SHIPSIM_FOUR_QUADRANT_B5_75_PD10};
  v->config = (shipsim_vessel_config){
      .name = "s175 test", .model = "son_nomoto",
      .particulars = {.length = 175.0, .beam = 25.4, .draught = 8.5, .mass = 2.175255e7,
                      .water_density = 1025.0, .cg = {0.0, 0.0, 0.0},
                      .gyration = {8.2496, 42.0, 41.991}, .gm_transverse = 0.3,
                      .gm_longitudinal = 204.4, .waterplane_area = 3129.3},
      .son_nomoto = &v->c, .rudders = &v->rudder, .rudder_count = 1,
      .propulsors = &v->propeller, .propulsor_count = 1};
}

/* Forces of model `config` at eta/nu (nu_r = nu) with one rudder angle and shaft speed. */
static void evaluate(const shipsim_vessel_config *config, const double eta[6],
                     const double nu[6], double rudder, double rpm, shipsim_force_output *out,
                     double mass[36])
{
  const shipsim_force_model_ops *ops = shipsim_force_model_find(config->model);
  assert_non_null(ops);
  void *model = NULL;
  shipsim_diagnostic diag;
  assert_int_equal(ops->create(config, &model, &diag), SHIPSIM_OK);
  shipsim_actuator_state a;
  shipsim_actuators_init(config, &a);
  for (unsigned k = 0; k < a.rudder_count; k++)
    a.rudders[k].angle = rudder;
  for (unsigned k = 0; k < a.propulsor_count; k++)
    a.propulsors[k].rpm = rpm;
  const shipsim_force_input in = {.time = 0.0, .eta = eta, .nu = nu, .nu_r = nu,
                                  .actuators = &a};
  assert_int_equal(ops->forces(model, &in, out), 0);
  if (mass != NULL)
    ops->mass_matrix(model, mass);
  ops->destroy(model);
}

/* expected = hand-computed hydrodynamic part (surge, sway, roll, yaw) - C_RB nu - g(eta) */
static void expect_forces(const shipsim_vessel_config *config, const double eta[6],
                          const double nu[6], const double hand[4],
                          const shipsim_force_output *out)
{
  double coriolis[6], restoring[6], expected[6] = {hand[0], hand[1], 0.0, hand[2], 0.0,
                                                   hand[3]};
  shipsim_rigid_body_coriolis(&config->particulars, nu, coriolis);
  shipsim_hydrostatic_restoring(&config->particulars, eta, restoring);
  for (int i = 0; i < 6; i++) {
    expected[i] -= coriolis[i] + restoring[i];
    assert_close(out->force[i], expected[i]);
  }
}

/*
 * Straight ahead, u = 7 m/s, 70 rpm, rudder amidships (U = 7, u' = 1, v' = r' = 0):
 *   u_P' = 1 x (1 - 0.184) = 0.816,  V_A = 0.816 x 7 = 5.712 m/s,  n = 70/60 rev/s
 *   J = 5.712 / (1.16667 x 6.533) = 0.749426,  K_T = 0.527 - 0.455 J = 0.186011
 *   (advance angle 18.8 deg, inside the published curve: no four-quadrant blend)
 *   T = rho n^2 D^4 K_T = 1025 x 1.36111 x 1821.62 x 0.186011 = 472 723.41 N
 *   alpha_R = 0 + atan(0) = 0: F_N = 0
 *   X = 1/2 rho L^2 U^2 X_uu + (1 - t) T
 *     = 0.5 x 1025 x 30625 x 49 x (-0.0004226) + 0.825 x 472 723.41
 *     = -324 999.1 + 389 996.8 = 64 987.70 N;  Y = K = N = 0
 */
static void test_son_nomoto_straight(void **state)
{
  (void)state;
  son_nomoto_vessel v;
  son_nomoto_vessel_init(&v);
  const double eta[6] = {0}, nu[6] = {7.0, 0, 0, 0, 0, 0};
  shipsim_force_output out;
  evaluate(&v.config, eta, nu, 0.0, 70.0, &out, NULL);
  const double hand[4] = {64987.7005537, 0.0, 0.0, 0.0};
  expect_forces(&v.config, eta, nu, hand, &out);
  assert_close(out.propulsor_thrust[0], 472723.411656);
}

/*
 * Turning with drift and heel: u 7, v -0.7, p 0.002, r 0.01, phi 0.05 rad, rudder
 * 10 deg, 70 rpm. U = 7.034913, u' 0.995037, v' -0.099504, r' = r L / U 0.248759,
 * p' 0.049752.
 *   propeller  u_P' = u' (0.816 + 1.09 (v' - 0.526 r')^2) = 0.869500, V_A 6.116860 m/s,
 *              J 0.802544, K_T 0.161842, T 411 301.24 N
 *   rudder     u_R' = 0.921 u_P' sqrt(1 + 8 x 0.631 K_T / (pi J^2)) = 0.948803
 *              v_R' = 0.088 v' - 0.156 r' - 0.275 r'^3 + 1.96 r'^2 v' = -0.063865
 *              alpha_R = 10 deg + atan(v_R'/u_R') = 0.107324 rad
 *              F_N = -(6.13 x 1.8219 / 4.0719)(33.0376 / 175^2)(u_R'^2 + v_R'^2)
 *                    sin(alpha_R) x 1/2 rho L^2 U^2 = -222 630.23 N
 *   X = (surge polynomial) + 0.825 T + 0.71 F_N sin(delta) + m_y 1/2 rho L^3 v r
 *   Y = (sway polynomial) + 1.237 F_N cos(delta) - m_x 1/2 rho L^3 u r
 *   K = (roll polynomial) - 1.237 x 5.775 F_N cos(delta) + m_x l_x 1/2 rho L^4 u r
 *   N = (yaw polynomial) + (-0.5 + 0.237 x (-0.48)) L F_N cos(delta)
 * with the polynomials of the model file evaluated term by term; sums:
 *   X -109 329.03 N, Y 1 422 856.38 N, K -6 335 703.95 N m, N -21 923 482.92 N m
 * (the rigid-body m v r, -m u r and the roll restoring are added by expect_forces).
 */
static void test_son_nomoto_turning_state(void **state)
{
  (void)state;
  son_nomoto_vessel v;
  son_nomoto_vessel_init(&v);
  const double eta[6] = {0, 0, 0, 0.05, 0, 0}, nu[6] = {7.0, -0.7, 0, 0.002, 0, 0.01};
  shipsim_force_output out;
  evaluate(&v.config, eta, nu, 10.0 * SHIPSIM_DEG, 70.0, &out, NULL);
  const double hand[4] = {-109329.034239, 1422856.38268, -6335703.9513, -21923482.9204};
  expect_forces(&v.config, eta, nu, hand, &out);
  assert_close(out.propulsor_thrust[0], 411301.238057);
}

/* The published model is symmetric: the mirrored state (v, p, r, phi, delta negated)
 * gives the same X and opposite Y, K, N, to rounding. */
static void test_son_nomoto_mirror_symmetry(void **state)
{
  (void)state;
  son_nomoto_vessel v;
  son_nomoto_vessel_init(&v);
  const double eta[6] = {0, 0, 0, 0.05, 0, 0}, nu[6] = {7.0, -0.7, 0, 0.002, 0, 0.01};
  const double eta_m[6] = {0, 0, 0, -0.05, 0, 0}, nu_m[6] = {7.0, 0.7, 0, -0.002, 0, -0.01};
  shipsim_force_output a, b;
  evaluate(&v.config, eta, nu, 10.0 * SHIPSIM_DEG, 70.0, &a, NULL);
  evaluate(&v.config, eta_m, nu_m, -10.0 * SHIPSIM_DEG, 70.0, &b, NULL);
  const double sign[6] = {1, -1, 1, -1, 1, -1};
  for (int i = 0; i < 6; i++)
    assert_near(b.force[i], sign[i] * a.force[i], 1e-9 * fmax(1.0, fabs(a.force[i])));
}

/*
 * The mass matrix about the CG (here the origin): 1/2 rho L^3 = 2.746680e9 kg,
 * 1/2 rho L^4 = 4.806689e11 kg m, 1/2 rho L^5 = 8.411707e13 kg m^2.
 *   M11 = m + m_x 1/2 rho L^3 = 2.175255e7 + 6.537098e5 = 2.2406260e7
 *   M22 = m + m_y ... = 2.175255e7 + 1.9361345e7 = 4.1113895e7
 *   M24 = -m_y l_y 1/2 rho L^4 = -1.0605177e8,  M26 = m_y alpha_y 1/2 rho L^4 = 1.6941177e8
 *   M44 = m r44^2 + J_x 1/2 rho L^5 = 1.4803735e9 + 2.8599802e8 = 1.7663874e9
 *   M66 = m r66^2 + J_z 1/2 rho L^5 = 3.8355053e10 + 3.5245052e10 = 7.3600105e10
 *   M33 = m + 1.0 m (heave completion) = 4.350510e7
 */
static void test_son_nomoto_mass(void **state)
{
  (void)state;
  son_nomoto_vessel v;
  son_nomoto_vessel_init(&v);
  const double eta[6] = {0}, nu[6] = {7.0, 0, 0, 0, 0, 0};
  shipsim_force_output out;
  double mass[36];
  evaluate(&v.config, eta, nu, 0.0, 70.0, &out, mass);
  assert_near(mass[0], 2.2406260e7, 1e2);
  assert_near(mass[7], 4.1113895e7, 1e2);
  assert_near(mass[6 * 1 + 3], -1.0605177e8, 1e2);
  assert_near(mass[6 * 3 + 1], -1.0605177e8, 1e2);
  assert_near(mass[6 * 1 + 5], 1.6941177e8, 1e2);
  assert_near(mass[6 * 3 + 3], 1.7663874e9, 1e3);
  assert_near(mass[6 * 5 + 5], 7.3600105e10, 1e4);
  assert_near(mass[6 * 2 + 2], 4.350510e7, 1e2);
}

/* ---- MMG: KVLCC2 L7 (Yasukawa & Yoshimura 2015, Tables 1-4) -------------------------- */

typedef struct mmg_vessel {
  shipsim_vessel_config config;
  shipsim_mmg_coefficients c;
  shipsim_rudder_config rudder;
  shipsim_propulsor_config propeller;
} mmg_vessel;

static void mmg_vessel_init(mmg_vessel *v)
{
  memset(v, 0, sizeof *v);
  v->c = (shipsim_mmg_coefficients){
      .m_x = 0.022, .m_y = 0.223, .j_z = 0.011, .r_0 = 0.022, .x_vv = -0.040, .x_vr = 0.002,
      .x_rr = 0.011, .x_vvvv = 0.771, .y_v = -0.315, .y_r = 0.083, .y_vvv = -1.607,
      .y_vvr = 0.379, .y_vrr = -0.391, .y_rrr = 0.008, .n_v = -0.137, .n_r = -0.049,
      .n_vvv = -0.030, .n_vvr = -0.294, .n_vrr = 0.055, .n_rrr = -0.013, .t_p = 0.220,
      .w_p0 = 0.40, .c_1 = 2.0, .c_2_positive = 1.6, .c_2_negative = 1.1, .t_r = 0.387,
      .a_h = 0.312, .x_h = -0.464, .gamma_r_negative = 0.395, .gamma_r_positive = 0.640,
      .l_r = -0.710, .epsilon = 1.09, .kappa = 0.50, .f_alpha = 2.747, .rudder_span = 0.345,
      .lateral_force_depth = 0.23};
  /* L 7 m, d 0.46 m, 3 270 kg (fresh water), x_G 0.25 m on the waterline; x_P = -0.48 L,
   * x_R = -0.5 L with the rudder centre 0.282 m down; A_R 0.0539 m^2, D_P 0.216 m. */
  v->rudder = (shipsim_rudder_config){.name = "rudder", .position = {-3.5, 0.0, 0.282},
                                      .area = 0.0539, .aspect_ratio = 1.827,
                                      .max_angle_deg = 35.0, .max_rate_deg_s = 15.68,
                                      .propulsor = 0};
  v->propeller = (shipsim_propulsor_config){
      .name = "propeller", .kind = SHIPSIM_PROPULSOR_SHAFT, .position = {-3.36, 0.0, 0.0},
      .diameter = 0.216, .min_rpm = -676.0, .max_rpm = 744.0, .max_rpm_rate = 91.4,
      .kt = {0.2931, -0.2753, -0.1385}, .four_quadrant = SHIPSIM_FOUR_QUADRANT_B4_70_PD08};
  v->config = (shipsim_vessel_config){
      .name = "kvlcc2 l7 test", .model = "mmg",
      .particulars = {.length = 7.0, .beam = 1.27, .draught = 0.46, .mass = 3270.0,
                      .water_density = 1000.0, .cg = {0.25, 0.0, 0.0},
                      .gyration = {0.508, 1.68, 1.68}, .gm_transverse = 0.125,
                      .gm_longitudinal = 7.58, .waterplane_area = 8.001},
      .mmg = &v->c, .rudders = &v->rudder, .rudder_count = 1, .propulsors = &v->propeller,
      .propulsor_count = 1};
}

/*
 * Straight ahead at the SIMMAN approach speed, u = 1.179 m/s, 709.3 rpm, rudder 0:
 *   X_H = -R'_0 1/2 rho L d U^2 = -0.022 x 0.5 x 1000 x 7 x 0.46 x 1.390041 = -49.235 N
 *   beta = beta_P = 0: 1 - w_P = 1 - w_P0 = 0.6; n = 11.8217 rev/s
 *   J_P = 1.179 x 0.6 / (11.8217 x 0.216) = 0.277034
 *   K_T = 0.2931 - 0.2753 J - 0.1385 J^2 = 0.206203,  T = rho n^2 D^4 K_T = 62.729 N
 *   X_P = (1 - 0.22) T = 48.929 N;  rudder: v_R = 0, alpha_R = 0, F_N = 0
 *   X = -0.306724 N (the ship is a little short of its equilibrium rpm), Y = K = N = 0
 */
static void test_mmg_straight(void **state)
{
  (void)state;
  mmg_vessel v;
  mmg_vessel_init(&v);
  const double eta[6] = {0}, nu[6] = {1.179, 0, 0, 0, 0, 0};
  shipsim_force_output out;
  evaluate(&v.config, eta, nu, 0.0, 709.3, &out, NULL);
  const double hand[4] = {-0.30672351563, 0.0, 0.0, 0.0};
  expect_forces(&v.config, eta, nu, hand, &out);
  assert_close(out.propulsor_thrust[0], 62.7288829543);
}

/*
 * Turning with drift: u 1.1, v_m -0.1, r 0.02 rad/s, rudder 0.2 rad, 709.3 rpm.
 *   U 1.104536, v' -0.090536, r' = r L / U = 0.126750, beta = atan2(0.1, 1.1) = 0.090660
 *   hull (1/2 rho L d U^2 = 1 966.93 N, and x L for N):
 *     X_H = -43.452617, Y_H = 80.945315, N_H = 79.787645
 *   propeller: beta_P = beta - (-0.48) r' = 0.151500 > 0: C_2 = 1.6,
 *     1 - w_P = 0.6 (1 + (1 - exp(-2 x 0.1515)) x 0.6) = 0.694104
 *     J 0.299009, K_T 0.198400, T 60.355077 N, X_P = 0.78 T = 47.076960 N
 *   rudder: eta = 0.216 / 0.345 = 0.626087
 *     u_R = 1.09 u (1 - w_P) sqrt(eta {1 + 0.5 (sqrt(1 + 8 K_T / (pi J^2)) - 1)}^2
 *           + 1 - eta) = 1.283565 m/s
 *     beta_R = beta - (-0.71) r' = 0.180652 > 0: gamma_R = 0.640, v_R = U gamma_R beta_R
 *           = 0.127704 m/s,  alpha_R = 0.2 - atan(v_R / u_R) = 0.100835 rad
 *     F_N = 1/2 rho A_R (u_R^2 + v_R^2) 2.747 sin(alpha_R) = 12.399548 N
 *     X_R = -(1 - 0.387) F_N sin 0.2 = -1.510070, Y_R = -1.312 F_N cos 0.2 = -15.943926,
 *     N_R = -(-3.5 + 0.312 x (-0.464 x 7)) F_N cos 0.2 = 54.848273
 *   added-mass Coriolis (1/2 rho L^2 d = 11 270 kg): X += m_y s v r = -5.026420,
 *     Y -= m_x s u r = -5.454680
 *   roll: K = -0.23 Y_H - 0.282 Y_R = -14.121235
 *   X = -2.912148, Y = 59.546708, K = -14.121235, N = 134.635919
 */
static void test_mmg_turning_state(void **state)
{
  (void)state;
  mmg_vessel v;
  mmg_vessel_init(&v);
  const double eta[6] = {0}, nu[6] = {1.1, -0.1, 0, 0, 0, 0.02};
  shipsim_force_output out;
  evaluate(&v.config, eta, nu, 0.2, 709.3, &out, NULL);
  const double hand[4] = {-2.91214778195, 59.5467082636, -14.1212351274, 134.635918642};
  expect_forces(&v.config, eta, nu, hand, &out);
  assert_close(out.propulsor_thrust[0], 60.355076682);
}

/* ---- Fossen: cross-flow drag ---------------------------------------------------------- */

/*
 * A 100 m x 16 m x 6 m box, nothing but cross-flow drag. B/2T = 1.3333 on Hoerner's
 * curve: between (1.3081, 0.7599) and (1.6392, 0.6914): C_D = 0.7599 - 0.0685 x 0.02523 /
 * 0.3311 = 0.754680.
 *   pure sway v = 0.5:  Y = -1/2 rho T C_D L v|v| = -0.5 x 1025 x 6 x 0.754680 x 100 x 0.25
 *                       = -58 016.0 N (exact for any strip count), N = 0
 *   pure yaw r = 0.01:  Y = 0 (odd integrand); N = -1/2 rho T C_D r|r| int x^2|x| dx,
 *                       int over [-L/2, L/2] = L^4 / 32 = 3.125e6 m^4 for the exact
 *                       integral; the 20 midpoint strips give 3.109375e6 (-0.5 %):
 *                       N = -0.5 x 1025 x 6 x 0.754680 x 1e-4 x 3.109375e6 = -721 574 N m
 */
static void test_fossen_cross_flow(void **state)
{
  (void)state;
  shipsim_fossen_coefficients f;
  memset(&f, 0, sizeof f);
  f.cross_flow_drag = true;
  shipsim_vessel_config c = {
      .name = "box", .model = "fossen",
      .particulars = {.length = 100.0, .beam = 16.0, .draught = 6.0, .mass = 6.0e6,
                      .water_density = 1025.0, .gyration = {6.0, 25.0, 25.0},
                      .gm_transverse = 1.2, .gm_longitudinal = 110.0,
                      .waterplane_area = 1200.0},
      .fossen = &f};
  const double eta[6] = {0};
  const double sway[6] = {0, 0.5, 0, 0, 0, 0}, yaw[6] = {0, 0, 0, 0, 0, 0.01};
  shipsim_force_output out;
  double coriolis[6];
  evaluate(&c, eta, sway, 0.0, 0.0, &out, NULL);
  shipsim_rigid_body_coriolis(&c.particulars, sway, coriolis);
  assert_near(out.force[1] + coriolis[1], -58015.99, 0.05);
  assert_near(out.force[5] + coriolis[5], 0.0, 1e-6);
  evaluate(&c, eta, yaw, 0.0, 0.0, &out, NULL);
  shipsim_rigid_body_coriolis(&c.particulars, yaw, coriolis);
  assert_near(out.force[1] + coriolis[1], 0.0, 1e-6);
  assert_near(out.force[5] + coriolis[5], -721573.90, 0.05);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_son_nomoto_straight),
      cmocka_unit_test(test_son_nomoto_turning_state),
      cmocka_unit_test(test_son_nomoto_mirror_symmetry),
      cmocka_unit_test(test_son_nomoto_mass),
      cmocka_unit_test(test_mmg_straight),
      cmocka_unit_test(test_mmg_turning_state),
      cmocka_unit_test(test_fossen_cross_flow),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
