# The soak: the prototype loop following the paper's Fig. 8 pattern, with a sensor fault of every
# kind now and then, for as long as it is asked to run (docs/safety.md):
#   build-asan/bin/mint_fault_soak configs/faults/soak_sim.yaml 1000000 /tmp/mint-soak
mint: 1
description: soak, 1e6 offline cycles with periodic sensor faults
cycle: { period_ms: 12, clock: offline, seed: 11 }
limits:
  max_step_rotation_deg: 0.5
  max_step_translation_mm: 8.0
  max_total_rotation_deg: 20
  max_total_translation_mm: 100
  max_step_change_rotation_deg: 1
  max_step_change_translation_mm: 16
robot:
  plugin: sim_kuka
  params:
    transport_delay_cycles: 2
    servo_lag_ms: 12
    max_step_rotation_deg: 0.5
    max_step_translation_mm: 8.0
    start_flange: { xyz_mm: [1200, 0, 0], abc_deg: [0, 0, 0] }
modules:
  - name: perp
    plugin: perpendicularity
    on_fault: hold
    params:
      mount: &perp_frame { xyz_mm: [0, 0, 550], abc_deg: [0, 0, 0] }
      sensors:
        - name: S1
          plugin: leuze_odsl8
          pose: { xyz_mm: [0, 0, 0] }
          params:
            source: sim
            preset: paper
            faults:
              - { kind: dropout, at_s: 20, for_s: 0.5 }
              - { kind: nan, at_s: 700, for_s: 0.1 }
              - { kind: stuck, at_s: 2500, for_s: 2 }
              - { kind: throw, at_s: 6000, for_s: 0.2 }
        - name: S2
          plugin: banner_q50
          pose: { xyz_mm: [100, 0, 0] }
          params:
            source: sim
            preset: paper
            faults:
              - { kind: jump, at_s: 40, for_s: 1, value_mm: 25 }
              - { kind: stale, at_s: 1500, for_s: 0.3 }
              - { kind: inf, at_s: 8000, for_s: 0.05 }
        - name: S3
          plugin: leuze_odsl8
          pose: { xyz_mm: [0, 85, 0] }
          params:
            source: sim
            preset: paper
            faults:
              - { kind: out_of_range, at_s: 55, for_s: 0.2 }
              - { kind: error, at_s: 4000, for_s: 0.5 }
              - { kind: dropout, at_s: 11000, for_s: 5 }
      filter: { plugin: kalman }
      estimator: { plugin: vectorial }
      shadow_estimators: [ { plugin: tangent }, { plugin: plane_fit } ]
      compensator: { plugin: unity_saturation, params: { max_step_deg: 0.5, deadband_deg: [0.5, 1.5] } }
      square_tolerance_deg: [0.5, 1.5]
      fault_detection: { stuck_cycles: 50, max_rate_mm_s: 800, recover_cycles: 5 }
# The simulated world (plugins/worlds/sim_plane): created before the robot, the sensors and the
# modules; advanced every cycle from the robot's reported flange pose. It writes the truth (the
# true tilt) in the module frame: report_frames reuses the module's mount (the YAML alias).
world:
  plugin: sim_plane
  params:
    plane: { xyz_mm: [1200, 0, 700], abc_deg: [0, 0, 0] }
    pattern: ../patterns/paper_fig8.yaml
    actuation_noise_deg: 0.05
    stop_at_pattern_end: false
    report_frames: { perp: *perp_frame }   # the truth in the module frame S (its mount)
