# One scenario: S3 spins 8 ms in sample() at t = 1 s; the module's budget is 3 ms and its policy
# is stop: that tick commands zero and the run ends (stop_reason names the module).
#   mint run configs/faults/module_overrun_stop.yaml --cycles 300 --out runs/overrun
mint: 1
description: S3 overruns at 1 s, on_fault stop
cycle: { period_ms: 12, clock: offline, seed: 7 }
limits: { max_step_rotation_deg: 0.01, max_step_translation_mm: 1.0, max_total_rotation_deg: 20, max_total_translation_mm: 100, max_step_change_rotation_deg: 0.02, max_step_change_translation_mm: 2 }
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
    on_fault: stop
    budget_us: 3000
    params:
      mount: &perp_frame { xyz_mm: [0, 0, 550], abc_deg: [0, 0, 0] }
      sensors:
        - { name: S1, plugin: leuze_odsl8, pose: { xyz_mm: [0, 0, 0] },   params: { source: sim, preset: paper } }
        - { name: S2, plugin: banner_q50,  pose: { xyz_mm: [100, 0, 0] }, params: { source: sim, preset: paper } }
        - { name: S3, plugin: leuze_odsl8, pose: { xyz_mm: [0, 85, 0] },  params: { source: sim, preset: paper, faults: [ { kind: overrun, at_s: 1.0, for_s: 0.012, busy_ms: 8 } ] } }
      filter: { plugin: kalman }
      estimator: { plugin: vectorial }
      compensator: { plugin: unity_saturation, params: { max_step_deg: 0.5, deadband_deg: [0, 0] } }
      square_tolerance_deg: [0.5, 1.5]
# The simulated world (plugins/worlds/sim_plane): created before the robot, the sensors and the
# modules; advanced every cycle from the robot's reported flange pose. It writes the truth (the
# true tilt) in the module frame: report_frames reuses the module's mount (the YAML alias).
world: { plugin: sim_plane, params: { plane: { xyz_mm: [1200, 0, 700], abc_deg: [0, 0, 3] }, actuation_noise_deg: 0, stop_at_pattern_end: false, report_frames: { perp: *perp_frame } } }
