# A non-follow-up tiller that is held when its station loses steering is let go: the
# server stops the tiller (nfu_tiller 0) and the rudder stays where it is, whatever took
# the group away — the station dying (heartbeats stop), releasing it, the instructor
# revoking it, overriding it, or granting it to another station. Without that the rudder
# ran on to the stops with nobody in control. The S-175's gear turns at 2.32 deg/s, so
# the tiller held for T seconds moves the rudder 2.32 T deg.
name: a held non-follow-up tiller stops when its station loses steering
scenario: default
take_control: false
stations:
  - {id: helm-a, role: helm}
  - {id: helm-b, role: helm}
  - {id: teacher, role: instructor}
timeout: 90
steps:
  # 1. the station dies: 2 s of starboard tiller, 4.64 deg
  - at: 1
    station: helm-a
    control: {action: request, group: steering}
  - expect_event: {kind: ack, code: applied}
  - at: 1
    station: helm-a
    helm: {nfu_tiller: 1}
  - expect_event: {kind: ack, code: applied}
  - name: helm-a dies holding the tiller to starboard
    at: 3
    silence: helm-a
  - at: 3
    hold: 4.5
  - name: it has lost steering
    at: 3.02
    expect: {topic: ControlAuthority, field: "holders[0].station_id", equals: ""}
  - name: the tiller is let go
    at: 3.02
    expect: {topic: VesselState, field: steering.nfu_tiller, equals: 0}
  - name: still non-follow-up (nothing else changes)
    at: 3.02
    expect: {topic: VesselState, field: steering.mode, equals: non-follow-up}
  - name: the rudder stays where the loss found it
    during: [3.02, 8]
    expect: {topic: VesselState, field: "rudders[0].angle", near_deg: 4.64, tolerance_deg: 1e-9}

  # 2. released: 2.5 s of port tiller, 4.64 - 5.8 = -1.16 deg
  - at: 8
    station: helm-b
    control: {action: request, group: steering}
  - expect_event: {kind: ack, code: applied}
  - at: 8
    station: helm-b
    helm: {nfu_tiller: -1}
  - expect_event: {kind: ack, code: applied}
  - at: 10.5
    station: helm-b
    control: {action: release, group: steering}
  - expect_event: {kind: ack, code: applied}
  - at: 10.52
    expect: {topic: VesselState, field: steering.nfu_tiller, equals: 0}
  - name: released, the rudder stays
    during: [10.52, 14]
    expect: {topic: VesselState, field: "rudders[0].angle", near_deg: -1.16, tolerance_deg: 1e-9}

  # 3. revoked by the instructor: 1 s of starboard tiller, -1.16 + 2.32 = 1.16 deg
  - at: 14
    station: helm-b
    control: {action: request, group: steering}
  - expect_event: {kind: ack, code: applied}
  - at: 14
    station: helm-b
    helm: {nfu_tiller: 1}
  - expect_event: {kind: ack, code: applied}
  - at: 15
    station: teacher
    control: {action: revoke, group: steering}
  - expect_event: {kind: ack, code: applied}
  - at: 15.02
    expect: {topic: VesselState, field: steering.nfu_tiller, equals: 0}
  - name: revoked, the rudder stays
    during: [15.02, 18]
    expect: {topic: VesselState, field: "rudders[0].angle", near_deg: 1.16, tolerance_deg: 1e-9}

  # 4. overridden by the instructor: 1 s of port tiller, back to -1.16 deg
  - at: 18
    station: helm-b
    control: {action: request, group: steering}
  - expect_event: {kind: ack, code: applied}
  - at: 18
    station: helm-b
    helm: {nfu_tiller: -1}
  - expect_event: {kind: ack, code: applied}
  - at: 19
    station: teacher
    control: {action: override, group: steering}
  - expect_event: {kind: ack, code: applied}
  - at: 19.02
    expect: {topic: VesselState, field: steering.nfu_tiller, equals: 0}
  - name: overridden, the rudder stays
    during: [19.02, 22]
    expect: {topic: VesselState, field: "rudders[0].angle", near_deg: -1.16, tolerance_deg: 1e-9}

  # 5. the instructor holds the tiller and grants steering to a trainee: 1 s, 1.16 deg
  - at: 22
    station: teacher
    helm: {nfu_tiller: 1}
  - expect_event: {kind: ack, code: applied}
  - at: 23
    station: teacher
    control: {action: grant, group: steering, target_station: helm-b}
  - expect_event: {kind: ack, code: applied}
  - at: 23.02
    expect: {topic: VesselState, field: steering.nfu_tiller, equals: 0}
  - name: handed over, the rudder stays until the new holder orders
    during: [23.02, 26]
    expect: {topic: VesselState, field: "rudders[0].angle", near_deg: 1.16, tolerance_deg: 1e-9}
  - name: and the new holder can move it again
    at: 26
    station: helm-b
    helm: {nfu_tiller: 1}
  - expect_event: {kind: ack, code: applied}
  - at: 27
    expect: {topic: VesselState, field: "rudders[0].angle", near_deg: 3.48, tolerance_deg: 1e-6}
  - at: 27
    expect: {topic: SimulationStatus, field: commands_refused, equals: 0}
