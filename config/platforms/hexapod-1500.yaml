# hexapod-1500 — a 1.5 m-class six-legged (6-6 Stewart-Gough) electric motion platform
# for a bridge mock-up of about 1500 kg.
#
# Our own design, in the size class of the commercial 1500 kg-payload electric hexapods
# used under driving and ship-bridge simulators; the numbers are ours, not a vendor's.
# Base joints on a circle of 1.80 m diameter in three pairs 18 deg apart (centred at 0,
# 120, 240 deg), platform joints on a circle of 1.20 m in three pairs 24 deg apart
# (centred at 60, 180, 300 deg); each leg runs from a base joint to the nearer platform
# joint of the neighbouring pair, the classic layout of Merlet, Parallel Robots (2006),
# ch. 2. The upper joint plane is 0.95 m above the base joints at neutral, where every
# leg is 1.1105 m long, the middle of its 0.40 m stroke (0.91 .. 1.31 m). Ball-screw
# actuators: 0.5 m/s, 8 m/s^2 (0.8 g). Alone, each axis then reaches about
# surge/sway +-0.30 m, heave +-0.20 m, roll/pitch +-22 deg, yaw +-25 deg; the
# workspace below keeps a margin for combined motion.
#
# Frames (docs/motion.md): base frame fixed to the floor, x forward, y starboard, z down,
# origin = the motion reference point (centre of the upper joints) at neutral; platform
# joints in the platform frame, same axes, same origin. Angles in degrees only where the
# key says _deg.
name: hexapod-1500
description: 1.5 m-class electric hexapod, 0.40 m stroke, for a bridge mock-up of ~1500 kg

geometry:
  base_joints:                        # B_i, base frame, m
    - [0.8889, -0.1408, 0.9500]       # leg 0 at  -9 deg
    - [0.8889, 0.1408, 0.9500]        # leg 1 at  +9 deg
    - [-0.3225, 0.8402, 0.9500]       # leg 2 at 111 deg
    - [-0.5664, 0.6994, 0.9500]       # leg 3 at 129 deg
    - [-0.5664, -0.6994, 0.9500]      # leg 4 at 231 deg
    - [-0.3225, -0.8402, 0.9500]      # leg 5 at 249 deg
  platform_joints:                    # P_i, platform frame, m
    - [0.4015, -0.4459, 0.0]          # leg 0 at -48 deg
    - [0.4015, 0.4459, 0.0]           # leg 1 at  48 deg
    - [0.1854, 0.5706, 0.0]           # leg 2 at  72 deg
    - [-0.5869, 0.1247, 0.0]          # leg 3 at 168 deg
    - [-0.5869, -0.1247, 0.0]         # leg 4 at 192 deg
    - [0.1854, -0.5706, 0.0]          # leg 5 at 288 deg

legs:
  min_length: 0.91                    # m, joint centre to joint centre, fully retracted
  max_length: 1.31                    # m, fully extended
  max_velocity: 0.5                   # m/s
  max_acceleration: 8.0               # m/s^2
  max_jerk: 100.0                     # m/s^3: 0 -> 8 m/s^2 in 0.08 s
  stroke_margin: 0.01                 # m kept free at each end (soft stops)

workspace:                            # soft limits of the pose, each way
  surge: 0.25                         # m
  sway: 0.25
  heave: 0.18
  roll_deg: 20
  pitch_deg: 20
  yaw_deg: 22
  knee: 0.7                           # compression starts at 70 % of a limit

# The bridge of the S-175 (config/vessels/s175.yaml; body origin midships on the
# waterline): accommodation aft, x about -0.35 L, eye height about 24 m. An estimate;
# give the real one with --cue-point.
cue_point: [-60.0, 0.0, -24.0]

safety:
  engage_time: 3.0                    # s, neutral -> cue
  disengage_time: 3.0                 # s, cue -> neutral
  park_time: 3.0                      # s, back to neutral when VesselState is lost
  state_timeout: 0.5                  # s, = the VesselState deadline (idl/README.md)

# Every key below is optional; these are the defaults (platform_config.c says why).
cueing:
  specific_force_scale: [0.5, 0.5, 0.5]
  specific_force_limit: [2.0, 2.0, 2.0]          # m/s^2
  angular_velocity_scale: [0.5, 0.5, 0.5]
  angular_velocity_limit_deg_s: [10, 10, 6]
  translation_omega: [1.5, 3.0, 3.5]             # rad/s
  translation_zeta: [1.0, 1.0, 1.0]
  translation_break: [0.3, 0.3, 0.3]             # rad/s
  rotation_omega: [0.1, 0.1, 0.3]                # rad/s
  rotation_zeta: [1.0, 1.0, 1.0]
  tilt_coordination: true
  tilt_omega: 2.0                                # rad/s
  tilt_zeta: 1.0
  tilt_rate_limit_deg_s: 3.0
  tilt_acceleration_limit_deg_s2: 8.0
  tilt_limit_deg: 10.0

replication:
  heave_scale: 1.0
  roll_scale: 1.0
  pitch_scale: 1.0
  yaw_scale: 1.0
