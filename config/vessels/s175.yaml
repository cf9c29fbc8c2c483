# S-175 container ship — Son & Nomoto's nonlinear 4-DOF model (surge, sway, roll, yaw),
# completed to 6 DOF.
#
# Source: K.H. Son & K. Nomoto, "On the coupled motion of steering and rolling of a
# high-speed container ship", J. SNAJ 150 (1981); data as in Fossen's MSS container.m,
# revision 2022 (corrected propeller inflow u_P; m_y = 0.007049). Every coefficient below
# is the published one (prime system: L = 175 m, rho = 1025 kg/m^3, U = |(u, v)|).
# The mass, inertias and positions that the model takes from the particulars and the
# actuator entries are the published ones made dimensional (1/2 rho L^3 = 2.74668e9 kg,
# 1/2 rho L^5 = 8.41171e13 kg m^2):
#   mass      rho V = 1025 x 21 222 m^3 (m' = 0.00792 gives 2.17537e7: same to 0.01 %)
#   r44       sqrt(I_x' / m') L = sqrt(0.0000176 / 0.00792) x 175 = 8.2496 m
#   r66       sqrt(I_z' / m') L = sqrt(0.000456 / 0.00792) x 175 = 41.991 m
#   CG        x_G = 0; KG = KM - GM = 10.39 - 0.3 = 10.09 m, so 1.59 m above the
#             waterline at d = 8.5 m (KM from container.m)
#   rudder    x_R' = -0.5 -> -87.5 m, z_R' = 0.033 below the CG -> 5.775 - 1.59 = 4.185 m
#   propeller x_P' = -0.526 -> -92.05 m (the shaft height is not in the model; 5.0 m)
# Not in Son & Nomoto, estimates for the 6-DOF completion (model_common.c): heave and
# pitch restoring from the ShipX hydrostatics of the same hull in MSS (C_w 0.704,
# GM_L 204.4 m, r55 42.0 m; ShipX is at d = 9.5 m, a small inconsistency we accept),
# added mass and damping from heave_roll_pitch below.
#
# Actuators: the original limits the rudder to 10 deg and 5 deg/s and the shaft to
# 160 rpm; here the IMO steering gear (35 deg, 2.32 deg/s) and a slow-speed diesel of
# 19 MW at 120 rpm (our estimate: the model absorbs 13.9 MW at 108 rpm, 22 kn, and
# P ~ n^3), whose torque limit 19 MW / (2 pi 2 rev/s) = 1.51 MN m governs how fast the
# shaft can be driven astern while the ship still moves ahead. The
# published K_T = 0.527 - 0.455 J holds in the first quadrant; elsewhere (astern, crash
# stop) the four-quadrant characteristic of a Wageningen B5-75 P/D 1.0 screw, scaled to
# the same bollard K_T. The S-175's screw is not specified beyond D and K_T in the
# published set: B5-75 P/D 1.0 is our choice of a typical container-ship screw.
# Shaft: 2 rpm/s (full ahead to full astern in about two minutes when the torque allows).
# The telegraph speeds were found with shipsim-validate's equilibrium search.
name: s175
description: S-175 container ship, Son & Nomoto nonlinear 4-DOF model completed to 6 DOF
model: son_nomoto
particulars:
  length: 175.0
  beam: 25.4
  draught: 8.5
  mass: 2.175255e7
  water_density: 1025.0
  cg: [0.0, 0.0, -1.59]
  gyration: [8.2496, 42.0, 41.991]
  gm_transverse: 0.3
  gm_longitudinal: 204.4
  waterplane_area: 3129.3          # C_w L B = 0.704 x 175 x 25.4
son_nomoto:
  m_x: 0.000238
  m_y: 0.007049
  j_x: 0.0000034
  j_z: 0.000419
  alpha_y: 0.05
  l_x: 0.0313
  l_y: 0.0313
  x_uu: -0.0004226
  x_vr: -0.00311
  x_vv: -0.00386
  x_rr: 0.00020
  x_phiphi: -0.00020
  y_v: -0.0116
  y_r: 0.00242
  y_p: 0.0
  y_phi: -0.000063
  y_vvv: -0.109
  y_rrr: 0.00177
  y_vvr: 0.0214
  y_vrr: -0.0405
  y_vvphi: 0.04605
  y_vphiphi: 0.00304
  y_rrphi: 0.009325
  y_rphiphi: -0.001368
  k_v: 0.0003026
  k_r: -0.000063
  k_p: -0.0000075
  k_phi: -0.000021
  k_vvv: 0.002843
  k_rrr: -0.0000462
  k_vvr: -0.000588
  k_vrr: 0.0010565
  k_vvphi: -0.0012012
  k_vphiphi: -0.0000793
  k_rrphi: -0.000243
  k_rphiphi: 0.00003569
  n_v: -0.0038545
  n_r: -0.00222
  n_p: 0.000213
  n_phi: -0.0001424
  n_vvv: 0.001492
  n_rrr: -0.00229
  n_vvr: -0.0424
  n_vrr: 0.00156
  n_vvphi: -0.019058
  n_vphiphi: -0.0053766
  n_rrphi: -0.0038592
  n_rphiphi: 0.0024195
  thrust_deduction: 0.175          # t
  wake_fraction: 0.184             # w_p
  tau: 1.09
  c_pv: 0.0
  c_pr: 0.0
  epsilon: 0.921
  kappa: 0.631                     # the published k of the rudder inflow
  a_h: 0.237
  x_h: -0.48
  gamma: 0.088
  c_rr: -0.156
  c_rrrr: -0.275
  c_rrrv: 1.96
  c_rx: 0.71
heave_roll_pitch:                  # the defaults (MSS otter.m best practice), written out
  heave_added_mass: 1.0
  pitch_added_inertia: 0.8
  heave_damping: 0.3
  pitch_damping: 0.4
rudders:
  - name: rudder
    position: [-87.5, 0.0, 4.185]
    area: 33.0376                  # A_R of container.m
    aspect_ratio: 1.8219           # container.m's "Delta", in f_alpha = 6.13 L / (L + 2.25)
    max_angle_deg: 35.0
    max_rate_deg_s: 2.32
    propulsor: 0
propulsors:
  - name: main engine
    kind: shaft
    position: [-92.05, 0.0, 5.0]
    diameter: 6.533
    min_rpm: -100
    max_rpm: 120
    max_rpm_rate: 2.0
    max_power: 19.0e6
    kt: [0.527, -0.455]
    four_quadrant: b5_75_pd10
    telegraph:
      - {name: full astern, step: -4, rpm: -90}
      - {name: half astern, step: -3, rpm: -60}
      - {name: slow astern, step: -2, rpm: -40}
      - {name: dead slow astern, step: -1, rpm: -20}
      - {name: stop, step: 0, rpm: 0}
      - {name: dead slow ahead, step: 1, rpm: 25}
      - {name: slow ahead, step: 2, rpm: 45}
      - {name: half ahead, step: 3, rpm: 70}
      - {name: full ahead, step: 4, rpm: 110}
      - {name: navigation full, step: 5, rpm: 120}
# Wind loads: Blendermann (1994) container-ship row. Son & Nomoto give no above-water
# geometry; the areas are our estimate for a 175 m feeder of this hull, not published:
# L_oa 183 m, freeboard 6.9 m (depth 15.4 m assumed), three tiers of deck containers
# (7.8 m) over 130 m, a bridge block 15 m long rising 5 m above the containers.
#   frontal  25.4 x (6.9 + 7.8) + 20 x 5          = 473 m^2
#   lateral  183 x 6.9 + 130 x 7.8 + 15 x 13       = 2 472 m^2
#   centroid 7.2 m above the waterline, amidships (the deck cargo forward balances the
#            bridge aft)
# With GM 0.3 m the heel is felt: 7.0 deg after 300 s at half ahead in a 20 m/s wind
# from 90 deg on the port bow (helm amidships: the ship also comes 47 deg up into it).
wind:
  type: container_ship
  frontal_area: 473.0
  lateral_area: 2472.0
  lateral_centroid: [0.0, 7.2]
  length_overall: 183.0
