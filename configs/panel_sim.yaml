# A curved panel drilled hole by hole (a part program): the fuselage skin of configs/fuselage_sim.yaml
# (cylinder R 2 000 mm), the same four DFP sensors on a ring round the drilling point and
# surface_fit with the part's radius; 24 holes, each approached with up to 3 deg of tilt error.
# `mint holes RUN_DIR` sums the part up (holes.csv, holes.md).
mint: 1
description: a curved panel (R 2000 mm) drilled hole by hole, 24 holes approached with up to 3 deg of error
cycle: { period_ms: 12, clock: offline, seed: 2017 }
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
    params:
      mount: &perp_frame { xyz_mm: [0, 0, 550], abc_deg: [0, 0, 0] }   # F_H_S: its origin on the tool axis
      drill_point_mm: &perp_drill [0, 0]                                # the tool axis: the ring's centre
      sensors:
        - { name: S1, plugin: wenglor_cp08, pose: { xyz_mm: [20, 0, 0] },  params: { source: sim } }
        - { name: S2, plugin: wenglor_cp08, pose: { xyz_mm: [0, 20, 0] },  params: { source: sim } }
        - { name: S3, plugin: wenglor_cp08, pose: { xyz_mm: [-20, 0, 0] }, params: { source: sim } }
        - { name: S4, plugin: wenglor_cp08, pose: { xyz_mm: [0, -20, 0] }, params: { source: sim } }
      filter: { plugin: kalman }
      estimator: { plugin: surface_fit, params: { model: cylinder, radius_mm: 2000, axis: y } }
      compensator: { plugin: deadbeat, params: { max_step_deg: 0.5, gain: 0.3 } }
      inflight: all
      square_tolerance_deg: [0.1, 0.1]
# The panel: a cylinder about BASE's y, convex. No pattern: a part program. At each hole the part is
# placed with the hole on the tool axis, off by its approach error (configs/holes/panel_holes.csv);
# the hole is done when the module has reported square for 25 cycles (0.3 s), or after 6 s.
world:
  plugin: sim_surface
  params:
    origin: { xyz_mm: [1200, 0, 630], abc_deg: [0, 0, 0] }
    surface: { type: cylinder, radius_mm: 2000, axis: y, convex: true }
    holes: holes/panel_holes.csv
    hole_program:
      frame: perp
      standoff_mm: 80
      done: [ { channel: perp.square, cycles: 25 } ]
      timeout_s: 6
    report_frames: { perp: { frame: *perp_frame, drill_point_mm: *perp_drill } }
