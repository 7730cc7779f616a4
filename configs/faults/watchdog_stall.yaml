# One scenario: S1's driver hangs for 500 ms inside sample() at t = 1 s (real clock). The
# watchdog notices within two cycles, sends Stop and ends the run:
#   mint run configs/faults/watchdog_stall.yaml --cycles 300 --out runs/stall
mint: 1
description: "S1 hangs in sample() at 1 s: the watchdog stops the robot"
cycle: { period_ms: 12, clock: realtime, seed: 7 }   # watchdog_ms: 18 (1.5 periods) by default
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
    params:
      mount: &perp_frame { xyz_mm: [0, 0, 550], abc_deg: [0, 0, 0] }
      sensors:
        - { name: S1, plugin: leuze_odsl8, pose: { xyz_mm: [0, 0, 0] },   params: { source: sim, preset: paper, faults: [ { kind: stall, at_s: 1.0, for_s: 0.5, busy_ms: 500 } ] } }
        - { name: S2, plugin: banner_q50,  pose: { xyz_mm: [100, 0, 0] }, params: { source: sim, preset: paper } }
        - { name: S3, plugin: leuze_odsl8, pose: { xyz_mm: [0, 85, 0] },  params: { source: sim, preset: paper } }
      filter: { plugin: kalman }
      estimator: { plugin: vectorial }
      compensator: { plugin: unity_saturation, params: { max_step_deg: 0.5, deadband_deg: [0, 0] } }
      square_tolerance_deg: [0.5, 1.5]
      fault_detection: { stuck_cycles: 50, max_rate_mm_s: 800, recover_cycles: 5 }
# The simulated world (plugins/worlds/sim_plane): created before the robot, the sensors and the
# modules; advanced every cycle from the robot's reported flange pose. It writes the truth (the
# true tilt) in the module frame: report_frames reuses the module's mount (the YAML alias).
world: { plugin: sim_plane, params: { plane: { xyz_mm: [1200, 0, 700], abc_deg: [0, 0, 3] }, actuation_noise_deg: 0, stop_at_pattern_end: false, report_frames: { perp: *perp_frame } } }
