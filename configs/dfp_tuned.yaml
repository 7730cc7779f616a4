# configs/dfp_sim.yaml with its compensator tuned toward the physical limit of the rise
# (docs/compensators.md "The physical limit of a step's rise"): deadbeat with a fine band, the
# values found by `mint tune` (docs/experiment.md "The DFP compensator tuned", the command there).
mint: 1
description: compact DFP with its compensator tuned by mint tune, simulated KR210 following a plane moved by a simulated KR500
cycle: { period_ms: 12, clock: offline, seed: 2017 }
limits:
  max_step_rotation_deg: 0.5
  max_step_translation_mm: 8.0
  max_total_rotation_deg: 20
  max_total_translation_mm: 100
  max_step_change_rotation_deg: 1
  max_step_change_translation_mm: 16
# BASE is the experiment's common BASE, calibrated on the target plane at its origin pose (paper
# Sec. 3.1): its z points into the part, so the plane's origin orientation is A = B = C = 0.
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
    params:
      mount: &perp_frame { xyz_mm: [0, 0, 550], abc_deg: [0, 0, 0] }
      sensors:
        - { name: S1, plugin: wenglor_cp08, pose: { xyz_mm: [0, 0, 0] },  params: { source: sim } }
        - { name: S2, plugin: wenglor_cp08, pose: { xyz_mm: [20, 0, 0] }, params: { source: sim } }
        - { name: S3, plugin: wenglor_cp08, pose: { xyz_mm: [0, 20, 0] }, params: { source: sim } }
      filter: { plugin: kalman }
      estimator: { plugin: vectorial }
      shadow_estimators: [ { plugin: tangent }, { plugin: plane_fit } ]
      # Steps go at the robot's limit of 0.5 deg a cycle; the last 0.097 deg of a step and the
      # sensor noise (about 0.02 deg, always inside the band) are averaged by the gain.
      compensator: { plugin: deadbeat, params: { max_step_deg: 0.5, gain: 0.02, fine_band_deg: 0.096536 } }
      inflight: all
      square_tolerance_deg: [0.1, 0.1]
# The simulated world (plugins/worlds/sim_plane): created before the robot, the sensors and the
# modules; advanced every cycle from the robot's reported flange pose. It writes the truth (the
# true tilt) in the module frame: report_frames reuses the module's mount (the YAML alias).
world:
  plugin: sim_plane
  params:
    plane: { xyz_mm: [1200, 0, 630], abc_deg: [0, 0, 0] }
    pattern: patterns/paper_fig8.yaml
    actuation_noise_deg: 0.05
    stop_at_pattern_end: true
    report_frames: { perp: *perp_frame }   # the truth in the module frame S (its mount)
