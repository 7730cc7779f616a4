# The functional prototype in a real cell: its three sensors read through Modbus TCP from the
# analog input module of a bus coupler (docs/sensors.md "Sources"). S1, S3: Leuze ODSL 8 on
# 4-20 mA inputs (16 bit over 0-24 mA), S2: Banner Q50 on a 0-10 V input (16 bit). The robot is
# still simulated here (sim_kuka), so the file can be checked anywhere (`mint check` opens no
# connection); for the cell, take robot: from configs/rsi_external.yaml. Addresses and registers
# are examples: set them to your coupler's.
mint: 1
description: prototype with its sensors on a Modbus TCP coupler
cycle: { period_ms: 12, clock: realtime, seed: 2017 }
limits:
  max_step_rotation_deg: 0.5
  max_step_translation_mm: 8.0
  max_step_change_rotation_deg: 1.0
  max_step_change_translation_mm: 16.0
  max_total_rotation_deg: 20
  max_total_translation_mm: 100
robot:
  plugin: sim_kuka
  params:
    transport_delay_cycles: 2
    max_step_rotation_deg: 0.5
    max_step_translation_mm: 8.0
    start_flange: { xyz_mm: [1200, 0, 0], abc_deg: [0, 0, 0] }
modules:
  - name: perp
    plugin: perpendicularity
    params:
      mount: &perp_frame { xyz_mm: [0, 0, 550], abc_deg: [0, 0, 0] }
      sensors:
        - name: S1
          plugin: leuze_odsl8
          pose: { xyz_mm: [0, 0, 0] }
          params:
            preset: paper
            source: { kind: modbus_tcp, host: 192.168.1.20, port: 502, unit_id: 1, register: 0,
                      register_type: input, encoding: s16, raw_range: [0, 32767], signal_range_mA: [0, 24],
                      poll_ms: 2, timeout_ms: 20, max_age_ms: 15 }
        - name: S2
          plugin: banner_q50
          pose: { xyz_mm: [100, 0, 0] }
          params:
            preset: paper
            source: { kind: modbus_tcp, host: 192.168.1.20, port: 502, unit_id: 1, register: 1,
                      register_type: input, encoding: s16, raw_range: [0, 32767], signal_range_V: [0, 10],
                      poll_ms: 2, timeout_ms: 20, max_age_ms: 15 }
        - name: S3
          plugin: leuze_odsl8
          pose: { xyz_mm: [0, 85, 0] }
          params:
            preset: paper
            source: { kind: modbus_tcp, host: 192.168.1.20, port: 502, unit_id: 1, register: 2,
                      register_type: input, encoding: s16, raw_range: [0, 32767], signal_range_mA: [0, 24],
                      poll_ms: 2, timeout_ms: 20, max_age_ms: 15 }
      filter: { plugin: kalman }
      estimator: { plugin: vectorial }
      compensator: { plugin: unity_saturation, params: { max_step_deg: 0.5, deadband_deg: [0.5, 1.5] } }
      inflight: all
      square_tolerance_deg: [0.5, 1.5]
# The simulated world (plugins/worlds/sim_plane): created before the robot, the sensors and the
# modules; advanced every cycle from the robot's reported flange pose. It writes the truth (the
# true tilt) in the module frame: report_frames reuses the module's mount (the YAML alias).
world:                                   # only sim_kuka's own bookkeeping: the sensors read Modbus
  plugin: sim_plane
  params:
    plane: { xyz_mm: [1200, 0, 700], abc_deg: [0, 0, 0] }
    actuation_noise_deg: 0
    stop_at_pattern_end: false
    report_frames: { perp: *perp_frame }   # the truth in the module frame S (its mount)
