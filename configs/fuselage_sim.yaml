# A narrow-body fuselage: the DFP's sensors (Wenglor CP08MHT80) on a convex cylinder of R 2 000 mm
# under the paper's Fig. 8 pattern. On this skin the DFP's L layout with the drilling point at S1
# reads 0.29 deg of tilt on a square tool (`mint budget configs/dfp_sim.yaml --radius 2000`); the
# layout and estimator here were chosen with `mint budget configs/fuselage_sim.yaml`: four
# sensors on a 20 mm ring round the drilling point, whose plane fit has no principle error to
# second order on any smooth skin, and surface_fit with the part's radius and axis, exact on the
# cylinder itself (docs/experiment.md, "A fuselage").
mint: 1
description: DFP sensors on a convex R 2000 mm fuselage skin, simulated KR210 following the Fig. 8 pattern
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
      shadow_estimators:
        - { plugin: surface_fit, name: plane, params: { model: plane } }
        - { plugin: plane_fit }
      compensator: { plugin: deadbeat, params: { max_step_deg: 0.5, gain: 0.3 } }
      inflight: all
      square_tolerance_deg: [0.1, 0.1]
# The skin: a cylinder about BASE's y through the point the tool first meets, convex (its centre
# line 2 000 mm beyond the skin). The pattern turns it about that point as it turns the plane of
# configs/dfp_sim.yaml; the truth is the skin's normal where the tool axis meets it.
world:
  plugin: sim_surface
  params:
    origin: { xyz_mm: [1200, 0, 630], abc_deg: [0, 0, 0] }
    surface: { type: cylinder, radius_mm: 2000, axis: y, convex: true }
    pattern: patterns/paper_fig8.yaml
    actuation_noise_deg: 0.05
    stop_at_pattern_end: true
    report_frames: { perp: { frame: *perp_frame, drill_point_mm: *perp_drill } }
