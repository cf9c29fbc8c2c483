# KVLCC2 tanker at full scale — the MMG standard method, completed to 6 DOF.
#
# Source: H. Yasukawa & Y. Yoshimura, "Introduction of MMG standard method for ship
# maneuvering predictions", J. Mar. Sci. Technol. 20 (2015) 37-52, Tables 1-4 (the
# KVLCC2 data set, captive tests on the 7 m model L7; prime system with L, d, U).
# Every coefficient below is the published one; the full-scale ship uses them unchanged
# (the paper's simulations do the same, so resistance and self-propulsion are those of
# the model: no skin-friction correction). The paper's C_1 and C_2 of the wake law are
# in its table, not in our REFERENCE.md.
#
# Lever arms are lengths: x'_P = -0.48 -> x_P = -153.6 m (-0.69 or -0.65 in some public
# codes puts the propeller behind the stern; -0.48 is the paper's), x'_R = -0.5 ->
# x_R = -160 m (made dimensional with L like every other arm), x'_H = -0.464 stays prime
# in the block (the model multiplies by L).
#
# Particulars: L 320 m, B 58 m, d 20.8 m, 312 600 m^3, x_G 11.2 m (paper); GM 5.71 m,
# radii of gyration k_xx 0.4 B, k_yy = k_zz 0.24 L (SIMMAN 2020 case 1.2). Estimates of
# ours, for the vertical modes and roll only (MMG is 3-DOF):
#   C_w 0.90 (assumed)                 A_wp = C_w L B = 16 704 m^2
#   KB  = d (5/6 - C_b / (3 C_w))      = 11.09 m (Morrish), C_b 0.81
#   BM_T = k B^3 L / (12 V), k = 6 C_w^3 / ((1 + C_w)(1 + 2 C_w)) (Munro-Smith) = 13.68 m
#   KG  = KB + BM_T - GM = 19.06 m     z_G = d - KG = +1.74 m (below the waterline)
#   GM_L = KB + 0.7 L^3 B / (12 V) - KG = 346.7 m (I_L as in MSS osv.m)
# The rudder and shaft heights are not in the paper either: rudder centre d - H_R/2 =
# 12.9 m below the waterline, shaft 15.0 m.
#
# Propeller: K_T = k0 + k1 J + k2 J^2 as published in the first quadrant; astern the
# four-quadrant series of the Wageningen B4-70 P/D 0.8, the nearest tabulated relative of
# the KVLCC2's KP458 screw (4 blades, P/D 0.721, A_E/A_0 0.431), scaled to the same
# bollard K_T. Engine: the MMG set balances at 105 rpm for 15.5 kn (shipsim-validate's
# equilibrium search); because the full-scale ship keeps the model's resistance R'_0,
# its shaft absorbs the Froude-scaled model power (90 MW, lambda^3.5 times what the 7 m
# model absorbs), not a real VLCC's 25-30 MW. The engine is sized to that: rated 110 rpm,
# 104 MW, i.e. 10 % torque margin over full ahead, which is what governs the crash stop.
# Shaft rate 2 rpm/s.
# Steering gear: 35 deg at 2.32 deg/s (SIMMAN: 2.32 deg/s full scale).
name: kvlcc2
description: KVLCC2 tanker, full scale, MMG standard method (Yasukawa & Yoshimura 2015)
model: mmg
particulars:
  length: 320.0
  beam: 58.0
  draught: 20.8
  mass: 3.204150e8                 # 312 600 m^3 x 1025 kg/m^3
  water_density: 1025.0
  cg: [11.2, 0.0, 1.74]
  gyration: [23.2, 76.8, 76.8]
  gm_transverse: 5.71
  gm_longitudinal: 346.7
  waterplane_area: 16704.0
mmg:
  m_x: 0.022
  m_y: 0.223
  j_z: 0.011
  r_0: 0.022
  x_vv: -0.040
  x_vr: 0.002
  x_rr: 0.011
  x_vvvv: 0.771
  y_v: -0.315
  y_r: 0.083
  y_vvv: -1.607
  y_vvr: 0.379
  y_vrr: -0.391
  y_rrr: 0.008
  n_v: -0.137
  n_r: -0.049
  n_vvv: -0.030
  n_vvr: -0.294
  n_vrr: 0.055
  n_rrr: -0.013
  t_p: 0.220
  w_p0: 0.40
  c_1: 2.0
  c_2_positive: 1.6
  c_2_negative: 1.1
  t_r: 0.387
  a_h: 0.312
  x_h: -0.464
  gamma_r_negative: 0.395
  gamma_r_positive: 0.640
  l_r: -0.710
  epsilon: 1.09
  kappa: 0.50
  f_alpha: 2.747
  rudder_span: 15.77               # H_R 0.345 m x 45.714
heave_roll_pitch:                  # the defaults (MSS otter.m best practice), written out
  heave_added_mass: 1.0
  roll_added_inertia: 0.2
  pitch_added_inertia: 0.8
  heave_damping: 0.3
  roll_damping: 0.2
  pitch_damping: 0.4
rudders:
  - name: rudder
    position: [-160.0, 0.0, 12.9]
    area: 112.5
    aspect_ratio: 1.827            # f_alpha 2.747 = 6.13 L / (L + 2.25); mmg uses f_alpha
    max_angle_deg: 35.0
    max_rate_deg_s: 2.32
    propulsor: 0
propulsors:
  - name: main engine
    kind: shaft
    position: [-153.6, 0.0, 15.0]
    diameter: 9.86
    min_rpm: -100
    max_rpm: 110
    max_rpm_rate: 2.0
    max_power: 104.0e6
    kt: [0.2931, -0.2753, -0.1385]
    four_quadrant: b4_70_pd08
    telegraph:
      - {name: full astern, step: -4, rpm: -80}
      - {name: half astern, step: -3, rpm: -55}
      - {name: stop, step: 0, rpm: 0}
      - {name: half ahead, step: 3, rpm: 70}
      - {name: full ahead, step: 4, rpm: 105}
# Wind loads: Blendermann (1994) loaded-tanker row. The MMG data give no above-water
# geometry; the areas are our estimate for the full-scale KVLCC2 at its design draught
# (depth 30.0 m, so 9.2 m freeboard; L_oa 333 m assumed), with an accommodation block
# aft 45 m wide, 30 m long and 22 m high above the deck, centred 140 m aft of amidships:
#   frontal  58 x 9.2 + 45 x 22        = 1 524 m^2
#   lateral  333 x 9.2 + 30 x 22       = 3 724 m^2
#   centroid 24.8 m aft, 7.4 m above the waterline
# (The model-scale kvlcc2_l7 has no wind block: a towing tank has no wind.)
wind:
  type: tanker_loaded
  frontal_area: 1524.0
  lateral_area: 3724.0
  lateral_centroid: [-24.8, 7.4]
  length_overall: 333.0
