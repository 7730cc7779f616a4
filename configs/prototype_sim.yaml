# The paper's functional prototype (COBEM-2017-0994, Fig. 2a) in simulation:
# L1 = 100 mm (S1-S2), L2 = 85 mm (S1-S3); S1, S3 Leuze ODSL 8, S2 Banner Q50 with the paper's
# repeatability after calibration; Kalman filter; vectorial estimator with the tangent formula as
# a shadow; unit-gain compensator with saturation and the paper's dead zones (0.5 deg / 1.5 deg).
mint: 1
description: functional prototype, simulated KR210 following a plane moved by a simulated KR500
cycle: { period_ms: 12, clock: offline, seed: 2017 }
limits:                                   # the core's limits on the merged correction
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
    transport_delay_cycles: 2             # 24 ms at 12 ms (the paper)
    servo_lag_ms: 12
    max_step_rotation_deg: 0.5            # the robot's own per-cycle increment limit
    max_step_translation_mm: 8.0
    start_flange: { xyz_mm: [1200, 0, 0], abc_deg: [0, 0, 0] }
modules:
  - name: perp
    plugin: perpendicularity
    params:
      mount: &perp_frame { xyz_mm: [0, 0, 550], abc_deg: [0, 0, 0] }   # F_H_S: the module 550 mm in front of the flange
      sensors:
        - { name: S1, plugin: leuze_odsl8, pose: { xyz_mm: [0, 0, 0] },   params: { source: sim, preset: paper } }
        - { name: S2, plugin: banner_q50,  pose: { xyz_mm: [100, 0, 0] }, params: { source: sim, preset: paper } }
        - { name: S3, plugin: leuze_odsl8, pose: { xyz_mm: [0, 85, 0] },  params: { source: sim, preset: paper } }
      filter: { plugin: kalman }
      estimator: { plugin: vectorial }
      shadow_estimators: [ { plugin: tangent }, { plugin: plane_fit } ]
      compensator: { plugin: unity_saturation, params: { max_step_deg: 0.5, deadband_deg: [0.5, 1.5] } }
      inflight: all
      square_tolerance_deg: [0.5, 1.5]
# The simulated world (plugins/worlds/sim_plane): created before the robot, the sensors and the
# modules; advanced every cycle from the robot's reported flange pose. It writes the truth (the
# true tilt) in the module frame: report_frames reuses the module's mount (the YAML alias).
world:
  plugin: sim_plane
  params:
    plane: { xyz_mm: [1200, 0, 700], abc_deg: [0, 0, 0] }
    pattern: patterns/paper_fig8.yaml
    actuation_noise_deg: 0.05           # the KR500's orientation accuracy
    stop_at_pattern_end: true
    report_frames: { perp: *perp_frame }   # the truth in the module frame S (its mount)
