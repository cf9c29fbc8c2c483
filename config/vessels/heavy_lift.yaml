# Semi-submersible heavy-lift ship with two pods — Fossen's matrix model with
# coefficients estimated from main dimensions.
#
# From the project's source material (REFERENCE.md): two pod propellers of 4 700 kW,
# 0-155 rpm, 3 blades, D 4.0 m, four-quadrant characteristics. Nothing else about the
# hull is given; the particulars are ours, for a ship of that power: L_pp 160 m,
# B 43 m, transit draught 7.5 m, C_b 0.88 (a box-like semi-submersible hull), 46 560 t,
# KG 12.0 m (deck cargo), C_w 0.95.
#
# Sway and yaw: Clarke, Gedling & Hine (1983) (Trans. RINA 125; formulas as in
# rescue_tug.yaml and MSS clarke83.m), S = pi (T/L)^2 = 0.0069029; this hull is well
# outside the regression's data (B/T 5.7, B/L 0.27), so treat these as an order of
# magnitude:
#   Y'_vdot -0.009933  Y'_rdot -0.000494  N'_vdot -0.000418  N'_rdot -0.000555
#   Y'_v    -0.020834  Y'_r    +0.002536  N'_v    -0.004228  N'_r    -0.002230
# dimensional with 1/2 rho L^3 = 2.0992e9 kg: A22 = 2.0850e7 kg, A26 = 1.5319e8 kg m
# (mean of the cross terms), A66 = 2.9831e10 kg m^2; speed_damping D22 = 2.7334e5,
# D26 = -5.3241e6, D62 = 8.8755e6, D66 = 7.4911e8 (x U). Cross-flow drag (Hoerner C_D
# at B/2T = 2.87: 0.590). Surge: A11 (Soding) = 6.2479e6 kg; linear damping (m + A11)/L;
# quadratic drag calibrated to an assumed 12 kn at full power (9.4 MW x eta_D 0.60:
# R = 914 kN, X_uu = 23 973 N s^2/m^2). Heave, roll, pitch: Fossen's hydrostatic
# estimates (Morrish KB 3.93 m, Munro-Smith BM_T 21.2 m): GM_T 13.17 m, GM_L 218.2 m,
# A_wp 6 536 m^2; radii 0.35 B, 0.25 L, 0.25 L; A33 = m, A44 = 0.2 I_xx, A55 = 0.8 I_yy,
# zeta 0.3 / 0.2 / 0.4 (MSS otter.m best practice).
# Pods: electric motors of 4 700 kW with constant torque below 155 rpm (max_power),
# first-quadrant K_T and K_Q of a Wageningen B3-65 P/D 1.0 (quadratic fit of Oosterveld
# & van Oossanen 1975 over J 0-0.8), astern its four-quadrant series; thrust deduction
# 0.05, wake 0.05 (estimates: pods sit clear of the hull). The pods steer: shipsim-validate
# turns both so that their thrust points to port for starboard helm; slew 5 deg/s
# (estimate, faster than the 2.32 deg/s IMO asks of a rudder). No rudders.
name: heavy_lift
description: Semi-submersible heavy-lift ship, 2 x 4 700 kW pods; Clarke (1983) + cross-flow drag
model: fossen
particulars:
  length: 160.0
  beam: 43.0
  draught: 7.5
  mass: 4.6543e7
  water_density: 1025.0
  cg: [0.0, 0.0, -4.5]
  gyration: [15.05, 40.0, 40.0]
  gm_transverse: 13.17
  gm_longitudinal: 218.2
  waterplane_area: 6536.0
fossen:
  added_mass:
    - [6.2479e+06, 0, 0, 0, 0, 0]
    - [0, 2.0850e+07, 0, 0, 0, 1.5319e+08]
    - [0, 0, 4.6543e+07, 0, 0, 0]
    - [0, 0, 0, 2.1084e+09, 0, 0]
    - [0, 0, 0, 0, 5.9575e+10, 0]
    - [0, 1.5319e+08, 0, 0, 0, 2.9831e+10]
  linear_damping:
    - [3.2994e+05, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0]
    - [0, 0, 4.6930e+07, 0, 0, 0]
    - [0, 0, 0, 3.6166e+09, 0, 0]
    - [0, 0, 0, 0, 9.2773e+10, 0]
    - [0, 0, 0, 0, 0, 0]
  speed_damping:
    - [0, 0, 0, 0, 0, 0]
    - [0, 2.7334e+05, 0, 0, 0, -5.3241e+06]
    - [0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0]
    - [0, 8.8755e+06, 0, 0, 0, 7.4911e+08]
  quadratic_damping: [23973, 0, 0, 0, 0, 0]
  added_mass_coriolis: false
  cross_flow_drag: true
  blend_surge_damping: true
propulsors:
  - name: port pod
    kind: pod
    position: [-72.0, -10.0, 9.5]
    diameter: 4.0
    min_rpm: -155
    max_rpm: 155
    max_rpm_rate: 15.5
    kt: [0.4432, -0.3280, -0.1020]
    kq: [0.06742, -0.04397, -0.01662]
    four_quadrant: b3_65_pd10
    thrust_deduction: 0.05
    wake_fraction: 0.05
    max_power: 4.7e6
    max_azimuth_rate_deg_s: 5
    telegraph:
      - {name: full astern, step: -4, rpm: -155}
      - {name: half astern, step: -3, rpm: -100}
      - {name: stop, step: 0, rpm: 0}
      - {name: half ahead, step: 3, rpm: 100}
      - {name: full ahead, step: 4, rpm: 155}
  - name: starboard pod
    kind: pod
    position: [-72.0, 10.0, 9.5]
    diameter: 4.0
    min_rpm: -155
    max_rpm: 155
    max_rpm_rate: 15.5
    kt: [0.4432, -0.3280, -0.1020]
    kq: [0.06742, -0.04397, -0.01662]
    four_quadrant: b3_65_pd10
    thrust_deduction: 0.05
    wake_fraction: 0.05
    max_power: 4.7e6
    max_azimuth_rate_deg_s: 5
    telegraph:
      - {name: full astern, step: -4, rpm: -155}
      - {name: half astern, step: -3, rpm: -100}
      - {name: stop, step: 0, rpm: 0}
      - {name: half ahead, step: 3, rpm: 100}
      - {name: full ahead, step: 4, rpm: 155}
# Wind loads: Blendermann (1994) offshore-supply row, the nearest shape in his table (a
# tall block forward, a long open deck aft); the areas are our estimate for the empty
# ship at transit draught: freeboard 2.5 m over L_oa 165 m, an accommodation block
# forward 43 m wide, 20 m long and 20 m high, centred 65 m forward, and two buoyancy
# casings aft, 8 m long and 12 m high, centred 70 m aft. Deck cargo changes all of it:
# a loaded voyage needs its own file.
#   frontal  43 x 2.5 + 43 x 20 + 2 x 8 x 12 / 4  = 1 016 m^2 (casings partly shadowed)
#   lateral  165 x 2.5 + 20 x 20 + 2 x 8 x 12      = 1 004 m^2
#   centroid 12.5 m forward, 7.1 m above the waterline
wind:
  type: offshore_supply
  frontal_area: 1016.0
  lateral_area: 1004.0
  lateral_centroid: [12.5, 7.1]
  length_overall: 165.0
