# Ten minutes of the default exercise in lockstep: the S-175 (Son & Nomoto model) holds
# half ahead, goes to full ahead (the shaft accelerates at 2 rpm/s until the engine's 19 MW
# torque limit holds it back), turns to starboard on 15 deg of rudder, steadies, and slows
# to dead slow ahead. The runner acknowledges all 30 000 ticks; the run takes a few seconds of wall time.
name: 600 s lockstep run with telegraph changes and a turn
scenario: default
timeout: 120
steps:
  # --- half ahead (the scenario's start): the speed settles --------------------------------
  - at: 0
    expect: {topic: VesselState, field: speed_through_water, near: 7.3, tolerance: 1e-9}
  - at: 0
    expect: {topic: VesselState, field: "propulsors[0].rpm", equals: 70}
  # The scenario starts at 7.3 m/s through the water, about what half ahead holds.
  - name: speed holds at half ahead
    during: [90, 120]
    expect: {topic: VesselState, field: speed_through_water, between: [7.28, 7.36]}
  # The 6 m/s wind from the port quarter (the S-175 has Blendermann wind loads) turns her
  # slowly to port with the helm amidships: 45.0 deg at 30 s, 44.4 at 100 s, 42.7 at 200 s.
  - name: course steady before the turn (a slow fall-off in the wind)
    during: [60, 200]
    expect: {topic: VesselState, field: pose.yaw, between_deg: [42, 46]}

  # --- full ahead at 120 s: the shaft speeds up at 2 rpm/s, then at the torque limit -------
  - at: 120
    helm: {telegraph: 4}
  - expect_event: {kind: ack, code: applied}
  - name: halfway from 70 to 110 rpm after 10 s at 2 rpm/s
    at: 130
    expect: {topic: VesselState, field: "propulsors[0].rpm", near: 90, tolerance: 0.01}
  - name: the torque limit slows the last part of the run-up
    at: 145
    expect: {topic: VesselState, field: "propulsors[0].rpm", between: [95, 105]}
  - within: [120, 200]
    expect: {topic: VesselState, field: "propulsors[0].rpm", at_least: 105}
  - during: [120, 200]
    expect: {topic: VesselState, field: "propulsors[0].rpm", at_most: 110}
  - within: [120, 200]
    expect: {topic: VesselState, field: speed_through_water, at_least: 9.3}

  # --- starboard turn at 200 s, midships at 330 s -----------------------------------------
  - at: 200
    helm: {rudder_deg: 15}
  - expect_event: {code: applied}
  - name: turning to starboard
    during: [220, 330]
    expect: {topic: VesselState, field: velocity.yaw, at_least: 0.005}
  - name: heading through 150 deg
    within: [200, 330]
    expect: {topic: VesselState, field: pose.yaw, at_least_deg: 150}
  - at: 330
    helm: {rudder_deg: 0}
  - expect_event: {code: applied}
  - name: the swing slows (the S-175 is only just course-stable)
    within: [330, 450]
    expect: {topic: VesselState, field: velocity.yaw, between: [0, 0.003]}
  - name: new course about 183 deg
    at: 400
    expect: {topic: VesselState, field: pose.yaw, near_deg: 183, tolerance_deg: 3}

  # --- dead slow ahead at 400 s -------------------------------------------------------------
  - at: 400
    helm: {telegraph: 1}
  - expect_event: {code: applied}
  - within: [400, 450]
    expect: {topic: VesselState, field: "propulsors[0].rpm", near: 25, tolerance: 0.001}
  - name: slowing down
    during: [450, 600]
    expect: {topic: VesselState, field: speed_through_water, between: [4.5, 9.7]}
  - at: 600
    expect: {topic: VesselState, field: speed_through_water, between: [4.5, 5.5]}

  # --- the session's own counts ------------------------------------------------------------
  - at: 600
    expect: {topic: VesselState, field: step, equals: 30000}
  - at: 600
    expect: {topic: SimulationStatus, field: sim_time_ns, equals: 600000000000}
  - at: 600
    expect: {topic: SimulationStatus, field: commands_accepted, equals: 4}
  - at: 600
    expect: {topic: SimulationStatus, field: commands_refused, equals: 0}
  - at: 600
    expect: {topic: SimulationStatus, field: overruns, equals: 0}
