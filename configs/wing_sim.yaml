# A wing skin, doubly curved: a torus with principal radii 2 500 mm along x and 1 000 mm along
# y at the drilling point, under the paper's Fig. 8 pattern. Six Wenglor CP08MHT80 on two rings
# round the drilling point (three at 15 mm, three at 25 mm, turned by 60 deg: six spots on no
# common conic), and surface_fit's quadric: the normal at the drilling point of any smooth skin
# to second order, without knowing its radii (docs/estimators.md, docs/experiment.md).
mint: 1
description: six DFP sensors on a doubly curved wing skin (R 2500 x 1000 mm), quadric fit, Fig. 8 pattern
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
      drill_point_mm: &perp_drill [0, 0]                                # the rings' centre
      sensors:
        - { name: S1, plugin: wenglor_cp08, pose: { xyz_mm: [0.000, 15.000, 0] }, params: { source: sim } }
        - { name: S2, plugin: wenglor_cp08, pose: { xyz_mm: [-12.990, -7.500, 0] }, params: { source: sim } }
        - { name: S3, plugin: wenglor_cp08, pose: { xyz_mm: [12.990, -7.500, 0] }, params: { source: sim } }
        - { name: S4, plugin: wenglor_cp08, pose: { xyz_mm: [21.651, 12.500, 0] }, params: { source: sim } }
        - { name: S5, plugin: wenglor_cp08, pose: { xyz_mm: [-21.651, 12.500, 0] }, params: { source: sim } }
        - { name: S6, plugin: wenglor_cp08, pose: { xyz_mm: [-0.000, -25.000, 0] }, params: { source: sim } }
      filter: { plugin: kalman }
      estimator: { plugin: surface_fit, params: { model: quadric } }
      shadow_estimators:
        - { plugin: plane_fit }
      compensator: { plugin: deadbeat, params: { max_step_deg: 0.5, gain: 0.3 } }
      inflight: all
      square_tolerance_deg: [0.1, 0.1]
world:
  plugin: sim_surface
  params:
    origin: { xyz_mm: [1200, 0, 630], abc_deg: [0, 0, 0] }
    surface: { type: torus, radius_mm: [2500, 1000], convex: true }
    pattern: patterns/paper_fig8.yaml
    actuation_noise_deg: 0.05
    stop_at_pattern_end: true
    report_frames: { perp: { frame: *perp_frame, drill_point_mm: *perp_drill } }
