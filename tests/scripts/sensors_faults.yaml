# The server's sensors over DDS: every topic is published with the healthy quality, and
# the instructor's sensor faults show in the samples as docs/sensors.md says (GNSS dropout
# -> INVALID, cleared -> DIFFERENTIAL again; gyro drift -> the heading walks away while the
# gyro still reports NORMAL; MRU dropout -> INVALID; and each of the nine kinds added
# later: GNSS drift, gyro dropout and jump, MRU freeze, jump and drift, wind-sensor jump,
# drift and freeze, each cleared again). Default scenario: the S-175 on 045.
# A GNSS reading is stamped with its time of validity and leaves the receiver 0.1 s later,
# so an `at` on GnssPosition waits (5 s of wall time) for a stamp that is not yet out and
# then takes the newest: the GNSS checks are kept few.
name: sensors on DDS, and the instructor's sensor faults
scenario: default
timeout: 240
steps:
  - at: 5
    expect: {topic: GnssPosition, field: quality, equals: differential}
  - at: 5
    expect: {topic: GyroHeading, field: heading, near_deg: 45, tolerance_deg: 1}
  - at: 5
    expect: {topic: WindSensor, field: true_speed, near: 6.0, tolerance: 1.0}
  - at: 5
    expect: {topic: MotionReference, field: quality, equals: normal}
  - name: the MRU reports gravity as an upward specific force
    at: 5
    expect: {topic: MotionReference, field: acceleration.z, near: -9.81, tolerance: 0.2}
  - at: 10
    simulation: {action: inject_fault, fault: {kind: gnss_dropout, target: 0}}
  - expect_event: {code: applied}
  - at: 12
    expect: {topic: GnssPosition, field: quality, equals: invalid}
  - at: 15
    simulation: {action: clear_fault, fault: {kind: gnss_dropout, target: 0}}
  - expect_event: {code: applied}
  - at: 17
    expect: {topic: GnssPosition, field: quality, equals: differential}
  - at: 20
    simulation: {action: inject_fault, fault: {kind: gyro_drift, target: 0, value: 0.0017453}}
  - expect_event: {code: applied}
  - name: 0.1 deg/s for 30 s puts the gyro 3 deg off the ship's heading (about 045)
    at: 50
    expect: {topic: GyroHeading, field: heading, near_deg: 48, tolerance_deg: 1}
  - at: 50
    expect: {topic: GyroHeading, field: quality, equals: normal}
  - at: 50
    simulation: {action: inject_fault, fault: {kind: mru_dropout, target: 0}}
  - expect_event: {code: applied}
  - at: 52
    expect: {topic: MotionReference, field: quality, equals: invalid}
  - name: a sensor that does not exist is refused
    at: 53
    simulation: {action: inject_fault, fault: {kind: gnss_jump, target: 2, value: 10}}
  - expect_refusal: {code: out_of_range, field: fault.target}
  # Clear what is left on, then the nine sensor faults appended to FaultKind later.
  # Values go on the wire in SI units and radians. The exact sizes (against a noiseless
  # twin) are test_sensors' job; here each one is seen on DDS with the default noise.
  - at: 55
    simulation: {action: clear_fault, fault: {kind: mru_dropout, target: 0}}
  - expect_event: {code: applied}
  - at: 55
    simulation: {action: clear_fault, fault: {kind: gyro_drift, target: 0}}
  - expect_event: {code: applied}
  - name: cleared, the gyro's drift error is gone at once, as after a sensor reset
    at: 57
    expect: {topic: GyroHeading, field: heading, near_deg: 45, tolerance_deg: 1}
  - at: 57
    expect: {topic: MotionReference, field: quality, equals: normal}
  - at: 60
    simulation: {action: inject_fault, fault: {kind: gnss_drift, target: 0, value: 0.5}}
  - expect_event: {code: applied}
  - name: a drifting fix is what a receiver without corrections gives, NORMAL
    at: 65
    expect: {topic: GnssPosition, field: quality, equals: normal}
  - at: 65
    expect: {topic: GnssPosition, field: fault, equals: drift}
  - at: 66
    simulation: {action: clear_fault, fault: {kind: gnss_drift, target: 0}}
  - expect_event: {code: applied}
  - at: 68
    expect: {topic: GnssPosition, field: quality, equals: differential}
  - at: 70
    simulation: {action: inject_fault, fault: {kind: gyro_dropout, target: 0}}
  - expect_event: {code: applied}
  - at: 72
    expect: {topic: GyroHeading, field: quality, equals: invalid}
  - at: 72
    simulation: {action: clear_fault, fault: {kind: gyro_dropout, target: 0}}
  - expect_event: {code: applied}
  - name: a gyro jump of 10 deg (0.174533 rad) reads 055 and still says NORMAL
    at: 74
    simulation: {action: inject_fault, fault: {kind: gyro_jump, target: 0, value: 0.174533}}
  - expect_event: {code: applied}
  - at: 76
    expect: {topic: GyroHeading, field: heading, near_deg: 55, tolerance_deg: 1}
  - at: 76
    expect: {topic: GyroHeading, field: quality, equals: normal}
  - at: 76
    simulation: {action: clear_fault, fault: {kind: gyro_jump, target: 0}}
  - expect_event: {code: applied}
  - at: 78
    expect: {topic: GyroHeading, field: heading, near_deg: 45, tolerance_deg: 1}
  - at: 80
    simulation: {action: inject_fault, fault: {kind: mru_freeze, target: 0}}
  - expect_event: {code: applied}
  - name: a frozen MRU does not know it, the debrief field does
    at: 82
    expect: {topic: MotionReference, field: fault, equals: freeze}
  - at: 82
    expect: {topic: MotionReference, field: quality, equals: normal}
  - at: 82
    simulation: {action: clear_fault, fault: {kind: mru_freeze, target: 0}}
  - expect_event: {code: applied}
  # In this wind the S-175 heels slowly between about 0.3 and 0.6 deg and trims 0 (MRU
  # noise 0.02 deg): pitch shows an MRU fault closely, roll on top of the heel.
  - name: healthy, the MRU reads the ship at trim 0 and a heel of about half a degree
    at: 84
    expect: {topic: MotionReference, field: pitch, near_deg: 0, tolerance_deg: 0.2}
  - at: 84
    expect: {topic: MotionReference, field: roll, near_deg: 0.5, tolerance_deg: 0.5}
  - name: an MRU jump of 5 deg (0.0872665 rad) goes on roll and on pitch
    at: 84
    simulation: {action: inject_fault, fault: {kind: mru_jump, target: 0, value: 0.0872665}}
  - expect_event: {code: applied}
  - at: 86
    expect: {topic: MotionReference, field: pitch, near_deg: 5, tolerance_deg: 0.2}
  - at: 86
    expect: {topic: MotionReference, field: roll, near_deg: 5.5, tolerance_deg: 0.5}
  - at: 86
    simulation: {action: clear_fault, fault: {kind: mru_jump, target: 0}}
  - expect_event: {code: applied}
  - name: an MRU drift of 0.1 deg/s (0.0017453 rad/s) for 20 s puts roll and pitch 2 deg off
    at: 86
    simulation: {action: inject_fault, fault: {kind: mru_drift, target: 0, value: 0.0017453}}
  - expect_event: {code: applied}
  - at: 106
    expect: {topic: MotionReference, field: pitch, near_deg: 2, tolerance_deg: 0.2}
  - at: 106
    expect: {topic: MotionReference, field: roll, near_deg: 2.5, tolerance_deg: 0.5}
  - at: 106
    simulation: {action: clear_fault, fault: {kind: mru_drift, target: 0}}
  - expect_event: {code: applied}
  - name: cleared, the drift's error is gone at once
    at: 108
    expect: {topic: MotionReference, field: pitch, near_deg: 0, tolerance_deg: 0.2}
  - name: a wind jump of 30 deg (0.523599 rad) turns the westerly (270) to 300, 2 deg noise
    at: 110
    simulation: {action: inject_fault, fault: {kind: wind_sensor_jump, target: 0, value: 0.523599}}
  - expect_event: {code: applied}
  - at: 112
    expect: {topic: WindSensor, field: true_direction, near_deg: 300, tolerance_deg: 10}
  - at: 112
    expect: {topic: WindSensor, field: quality, equals: normal}
  - at: 112
    simulation: {action: clear_fault, fault: {kind: wind_sensor_jump, target: 0}}
  - expect_event: {code: applied}
  - at: 114
    expect: {topic: WindSensor, field: true_direction, near_deg: 270, tolerance_deg: 10}
  - name: a wind drift of 1 deg/s (0.0174533 rad/s) for 20 s turns it to 290
    at: 114
    simulation: {action: inject_fault, fault: {kind: wind_sensor_drift, target: 0, value: 0.0174533}}
  - expect_event: {code: applied}
  - at: 134
    expect: {topic: WindSensor, field: true_direction, near_deg: 290, tolerance_deg: 10}
  - at: 134
    simulation: {action: clear_fault, fault: {kind: wind_sensor_drift, target: 0}}
  - expect_event: {code: applied}
  - at: 134
    simulation: {action: inject_fault, fault: {kind: wind_sensor_freeze, target: 0}}
  - expect_event: {code: applied}
  - at: 136
    expect: {topic: WindSensor, field: fault, equals: freeze}
  - at: 136
    expect: {topic: WindSensor, field: quality, equals: normal}
  - at: 136
    simulation: {action: clear_fault, fault: {kind: wind_sensor_freeze, target: 0}}
  - expect_event: {code: applied}
  - at: 138
    expect: {topic: WindSensor, field: fault, equals: none}
