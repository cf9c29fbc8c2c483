# End to end over DDS, in lockstep: shipsim-server (scenario dp_osv: the OSV in Hs 2.5 m,
# 12 m/s gusting wind and 0.5 m/s current, all from ahead), shipsim-dp (the DP console, a
# lockstep station) and this script (another one).
# run_dp.sh gives shipsim-dp the commands in the `# dp-command:` lines and checks its
# output for the `# expect-dp-output:` lines.
#
# dp-command: mode auto-position
# dp-command: at 150 move 10 0
# dp-command: at 350 heading 10
# dp-command: at 860 control
# expect-dp-output: control request: ACK
# expect-dp-output: ok auto-position armed
# expect-dp-output: ok moving 10.0 m N, 0.0 m E
# expect-dp-output: ok heading 10.0 deg
# expect-dp-output: ALARM gnss_lost raised
# expect-dp-output: ALARM gnss_lost cleared
# expect-dp-output: ALARM thruster_failed raised
# expect-dp-output: ALARM no_control raised
# expect-dp-output: ok control of the propulsors requested
# expect-dp-output: ALARM no_control cleared
name: DP holds the OSV, steps 10 m and 10 deg, rides out a GNSS dropout and a thruster loss
scenario: dp_osv
vessel: osv
timeout: 240
take_control: false    # the thrusters are the DP console's: it asks for them itself
steps:
  - name: station keeping (true position, wave motion and GNSS bias included)
    during: [100, 150]
    expect: {topic: VesselState, field: pose.north, between: [-1.5, 1.5]}
  - during: [100, 150]
    expect: {topic: VesselState, field: pose.east, between: [-1.5, 1.5]}
  - during: [100, 150]
    expect: {topic: VesselState, field: pose.yaw, near_deg: 0, tolerance_deg: 1}
# (headings are compared with near_deg: it wraps, so 359.9 deg is near 0; at_least_deg and
# between_deg do not wrap)
  - name: 10 m position step at 150 s reaches 9.5 m within 90 s
    within: [150, 240]
    expect: {topic: VesselState, field: pose.north, at_least: 9.5}
  - name: ... and overshoots by less than 1.5 m (true position, GNSS bias of up to 1 m included)
    during: [150, 350]
    expect: {topic: VesselState, field: pose.north, at_most: 11.5}
  - name: ... and settles within 1 m of 10 m by 250 s
    during: [250, 350]
    expect: {topic: VesselState, field: pose.north, between: [9.0, 11.0]}
  - name: 10 deg heading step at 350 s comes within 0.5 deg within 120 s (near_deg wraps)
    within: [350, 470]
    expect: {topic: VesselState, field: pose.yaw, near_deg: 10.0, tolerance_deg: 0.5}
  - name: ... overshoots by less than 1 deg (near_deg wraps, so 359.9 counts as -0.1)
    during: [350, 550]
    expect: {topic: VesselState, field: pose.yaw, near_deg: 5.0, tolerance_deg: 6.0}
  - during: [470, 550]
    expect: {topic: VesselState, field: pose.yaw, near_deg: 10.0, tolerance_deg: 1.0}
  - name: the instructor takes the GNSS away
    at: 550
    simulation: {action: inject_fault, fault: {kind: gnss_dropout, target: 0}}
  - expect_event: {code: applied}
  - name: dead reckoning keeps the vessel inside the 5 m alarm circle for a minute
    during: [552, 610]
    expect: {topic: VesselState, field: pose.north, between: [5.5, 14.5]}
  - during: [552, 610]
    expect: {topic: VesselState, field: pose.east, between: [-4.5, 4.5]}
  - name: the DP console's alarm reaches the other stations on the Event topic
    within: [552, 560]
    expect: {topic: Event, where: {code: dp_gnss_lost, kind: alarm}, field: source, contains: "dp-"}
  - at: 610
    simulation: {action: clear_fault, fault: {kind: gnss_dropout, target: 0}}
  - expect_event: {code: applied}
  - name: ... and its clearing
    within: [610, 615]
    expect: {topic: Event, where: {code: dp_gnss_lost, kind: alarm_cleared}, field: severity, equals: info}
  - name: back on the setpoint once the fix returns
    during: [690, 720]
    expect: {topic: VesselState, field: pose.north, between: [8.5, 11.5]}
  - name: the instructor fails the port azimuth (655 kN, the largest thruster)
    at: 720
    simulation: {action: inject_fault, fault: {kind: thruster_failure, target: 3}}
  - expect_event: {code: applied}
  - at: 720.1
    expect: {topic: VesselState, field: "propulsors[3].failed", equals: true}
  - within: [720, 725]
    expect: {topic: Event, where: {code: dp_thruster_failed, kind: alarm}, field: severity, equals: alarm}
  - name: station is kept on the three thrusters left
    during: [722, 840]
    expect: {topic: VesselState, field: pose.north, between: [5.0, 15.0]}
  - during: [722, 840]
    expect: {topic: VesselState, field: pose.east, between: [-5.0, 5.0]}
  - during: [722, 840]
    expect: {topic: VesselState, field: pose.yaw, near_deg: 10.0, tolerance_deg: 2.0}
  - at: 840
    expect: {topic: SimulationStatus, field: refused.out_of_range, equals: 0}
  - name: the instructor takes the thrusters away from the DP console
    at: 850
    control: {action: revoke, group: propulsors}
  - expect_event: {kind: ack, code: applied}
  - name: the console says it is out of command
    within: [850, 852]
    expect: {topic: Event, where: {code: dp_no_control, kind: alarm}, field: severity, equals: alarm}
  - name: and orders nothing meanwhile (no refusal for a group it does not hold)
    at: 859
    expect: {topic: SimulationStatus, field: refused.no_authority, equals: 0}
  - name: the operator asks again at 860 (dp-command 'control'); the alarm clears
    within: [860, 863]
    expect: {topic: Event, where: {code: dp_no_control, kind: alarm_cleared}, field: severity, equals: info}
  - name: and the vessel is brought back to the setpoint
    during: [930, 960]
    expect: {topic: VesselState, field: pose.north, between: [7.0, 13.0]}
  - during: [930, 960]
    expect: {topic: VesselState, field: pose.east, between: [-3.0, 3.0]}
