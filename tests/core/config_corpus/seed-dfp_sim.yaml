# The compact DFP of the paper (Fig. 2b) in simulation: three Wenglor CP08MHT80 (10 um class)
# about 20 mm apart, the same loop as the prototype.
mint: 1
description: compact DFP, simulated KR210 following a plane moved by a simulated KR500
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
      # The DFP aims at +-0.1 deg (docs/conventions.md §Hardware). At that level the loop's own
      # reaction to sensor noise dominates the static error: a delay-aware compensator with a gain
      # of 0.3 per cycle averages it (max error ~0.03 deg in a hold) where unit gain with a 0.02 deg
      # dead zone leaves ~0.05 deg (measured with tests/core/data/step_bc.yaml).
      compensator: { plugin: deadbeat, params: { max_step_deg: 0.5, gain: 0.3 } }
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
