# A real part from its CAD mesh: mint's example panel (plugins/worlds/sim_surface/panel_mesh.hpp,
# made by mint-make-panel-mesh), doubly curved, under the paper's Fig. 8 pattern, with the
# fuselage's four DFP sensors on a 20 mm ring round the drilling point (configs/fuselage_sim.yaml).
# The flat facets are the mesh's own error: a facet is up to 0.0125 mm from the skin it spans
# (docs/simulation.md, "Meshes").
mint: 1
description: DFP sensors on a doubly curved panel from its CAD mesh (configs/meshes/panel_600x400.obj), Fig. 8 pattern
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
      estimator: { plugin: surface_fit, params: { model: plane } }   # a ring: no principle error to 2nd order
      shadow_estimators:
        - { plugin: plane_fit }
      compensator: { plugin: deadbeat, params: { max_step_deg: 0.5, gain: 0.3 } }
      inflight: all
      square_tolerance_deg: [0.1, 0.1]
# The part: its CAD mesh (4 800 triangles, 600 x 400 mm, R 2 000 mm along x and 3 000 mm along y
# at its centre), read with assimp and cast with Embree; the mesh's frame is placed where the tool
# first meets it. The truth is the mesh's interpolated normal where the tool axis meets it.
world:
  plugin: sim_surface
  params:
    origin: { xyz_mm: [1200, 0, 630], abc_deg: [0, 0, 0] }
    surface: { type: mesh, file: meshes/panel_600x400.obj }
    pattern: patterns/paper_fig8.yaml
    actuation_noise_deg: 0.05
    stop_at_pattern_end: true
    report_frames: { perp: { frame: *perp_frame, drill_point_mm: *perp_drill } }
