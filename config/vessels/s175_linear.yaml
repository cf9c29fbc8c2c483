# S-175 container ship — Fossen matrix model linearised from the Son & Nomoto set.
#
# Source: Son, K.H. & Nomoto, K. (1981), J. SNAJ 150, data as in Fossen's MSS
# container.m (revised 2022). The published coefficients are non-dimensional (prime
# system, L = 175 m, rho = 1025 kg/m^3). They are made dimensional here at the
# linearisation speed U0 = 7.0 m/s (the speed MSS runs the model at):
#   mass-like  x 1/2 rho L^3 (2.7467e9)       Y_v        x 1/2 rho L^2 U0 (1.0987e8)
#   inertia    x 1/2 rho L^5 (8.4118e13)      Y_r, N_v, K_v  x 1/2 rho L^3 U0 (1.9227e10)
#   coupling   x 1/2 rho L^4 (4.8067e11)      N_r, K_p, K_r, N_p  x 1/2 rho L^4 U0 (3.3647e12)
# Linear damping D = -(derivative); the sway-yaw entry also carries the m_x u0 r part of
# the model's -(m + m_x) u r (the m u r part comes from the rigid-body Coriolis term).
# The roll-angle terms (Y_phi, K_phi, N_phi) and the cubic terms are not in a linear
# matrix model: the full nonlinear Son & Nomoto model is s175.yaml (model son_nomoto).
# This file stays as an example of the fossen model with a linearised manoeuvring set.
# Heave and pitch are not in Son & Nomoto: restoring from the ShipX hydrostatics of the
# same hull (C_w 0.704, GM_L 204.4 m, r55 42.0 m); added mass taken equal to the rigid
# body's (an estimate for a slender hull at low frequency) and 20 % of critical damping.
name: s175_linear
description: S-175 container ship (Son & Nomoto), linearised at 7 m/s (fossen example)
model: fossen
particulars:
  length: 175.0
  beam: 25.4
  draught: 8.5
  mass: 2.17537e7                 # m' 0.00792 (21 222 m^3)
  water_density: 1025.0
  cg: [0.0, 0.0, -1.0]            # VCG 9.55 m above the keel (ShipX) at draught 8.5 m
  gyration: [8.25, 42.0, 42.0]    # r44 from I_x' 0.0000176, r55 ShipX, r66 from I_z' 0.000456
  gm_transverse: 0.3
  gm_longitudinal: 204.4
  waterplane_area: 3129.3         # C_w L B
fossen:
  added_mass:
    #  surge      sway        heave      roll        pitch      yaw
    - [6.5371e5,  0,          0,         0,          0,         0]            # m_x' 0.000238
    - [0,         1.9361e7,   0,        -1.0605e8,   0,         1.6941e8]     # m_y' 0.007049, -m_y l_y, m_y alpha_y
    - [0,         0,          2.1754e7,  0,          0,         0]            # estimate: = m
    - [0,        -1.0605e8,   0,         2.8600e8,   0,         0]            # J_x' 0.0000034
    - [0,         0,          0,         0,          3.8374e10, 0]            # estimate: = I_yy
    - [0,         1.6941e8,   0,         0,          0,         3.5245e10]    # J_z' 0.000419
  linear_damping:
    - [0,         0,          0,         0,          0,         0]
    - [0,         1.2745e6,   0,         0,          0,        -4.1953e7]     # -Y_v, -Y_r + m_x U0
    - [0,         0,          1.4800e7,  0,          0,         0]            # 0.2 critical
    - [0,        -5.8180e6,   0,         2.5235e7,   0,         2.1198e8]     # -K_v, -K_p, -K_r
    - [0,         0,          0,         0,          2.3144e10, 0]            # 0.2 critical
    - [0,         7.4110e7,   0,        -7.1668e8,   0,         7.4696e9]     # -N_v, -N_p, -N_r
  quadratic_damping: [6632.8, 0, 0, 0, 0, 0]   # -X_uu' 0.0004226 x 1/2 rho L^2
  added_mass_coriolis: false      # Son & Nomoto's N_v already holds the Munk moment
rudders:
  - name: rudder
    position: [-87.5, 0.0, 5.78]  # x_R' -0.5, z_R' 0.033
    area: 33.04
    aspect_ratio: 1.8
    max_angle_deg: 35.0           # IMO steering gear (Son & Nomoto limit the model to 10)
    max_rate_deg_s: 2.32
    propulsor: 0
propulsors:
  - name: main engine
    kind: shaft
    position: [-92.05, 0.0, 5.0]  # x_p' -0.526
    diameter: 6.533
    min_rpm: -100
    max_rpm: 160
    max_rpm_rate: 2.0             # slow-speed diesel: full ahead to full astern in ~1.5 min
    kt: [0.527, -0.455]
    thrust_deduction: 0.175
    wake_fraction: 0.184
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
      - {name: navigation full, step: 5, rpm: 150}
# Wind loads: the same estimate as s175.yaml (Blendermann 1994 container-ship row; areas
# ours, derived there).
wind:
  type: container_ship
  frontal_area: 473.0
  lateral_area: 2472.0
  lateral_centroid: [0.0, 7.2]
  length_overall: 183.0
