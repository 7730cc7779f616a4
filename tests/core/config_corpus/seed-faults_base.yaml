# The base of the fault scenarios (docs/safety.md): the prototype's module facing a plane tilted
# by 3 deg about x, with a small per-cycle limit, so the module is correcting (a non-zero
# increment every tick) for the first seconds. The other files here add one fault each; the
# fault-matrix test (tests/core) overrides this one with `--set`.
#   mint run configs/faults/base_sim.yaml --cycles 500 --out runs/faults
mint: 1
description: fault scenarios, base (no fault)
cycle: { period_ms: 12, clock: offline, seed: 7 }
limits:
  max_step_rotation_deg: 0.01
  max_step_translation_mm: 1.0
  max_total_rotation_deg: 20
  max_total_translation_mm: 100
  max_step_change_rotation_deg: 0.02
  max_step_change_translation_mm: 2
robot:
  plugin: sim_kuka
  params:
    transport_delay_cycles: 2
    servo_lag_ms: 0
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
        - { name: S1, plugin: leuze_odsl8, pose: { xyz_mm: [0, 0, 0] },   params: { source: sim, preset: paper } }
        - { name: S2, plugin: banner_q50,  pose: { xyz_mm: [100, 0, 0] }, params: { source: sim, preset: paper } }
        - { name: S3, plugin: leuze_odsl8, pose: { xyz_mm: [0, 85, 0] },  params: { source: sim, preset: paper } }
      filter: { plugin: kalman }
      estimator: { plugin: vectorial }
      compensator: { plugin: unity_saturation, params: { max_step_deg: 0.5, deadband_deg: [0, 0] } }
      square_tolerance_deg: [0.5, 1.5]
      fault_detection: { stuck_cycles: 25, max_rate_mm_s: 400, max_age_ms: 18, recover_cycles: 5 }
# The simulated world (plugins/worlds/sim_plane): created before the robot, the sensors and the
# modules; advanced every cycle from the robot's reported flange pose. It writes the truth (the
# true tilt) in the module frame: report_frames reuses the module's mount (the YAML alias).
world:
  plugin: sim_plane
  params:
    plane: { xyz_mm: [1200, 0, 700], abc_deg: [0, 0, 3] }
    actuation_noise_deg: 0
    stop_at_pattern_end: false
    report_frames: { perp: *perp_frame }   # the truth in the module frame S (its mount)
