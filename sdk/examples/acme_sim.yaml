# The prototype loop of configs/prototype_sim.yaml with the out-of-tree example plugins: three
# acme_laser sensors, and acme_square_stop ending the run once the module has been square for
# 50 cycles. The target plane holds still, tilted 2 deg about BASE y and -1 deg about x.
#
#   MINT_PLUGIN_PATH=$PWD/build mint run acme_sim.yaml --cycles 2000 --out runs/acme
mint: 1
description: example out-of-tree plugins in the simulated prototype loop
cycle: { period_ms: 12, clock: offline, seed: 7 }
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
      mount: &perp_frame { xyz_mm: [0, 0, 550], abc_deg: [0, 0, 0] }
      sensors:
        - { name: S1, plugin: acme_laser, pose: { xyz_mm: [0, 0, 0] },   params: { source: sim } }
        - { name: S2, plugin: acme_laser, pose: { xyz_mm: [100, 0, 0] }, params: { source: sim } }
        - { name: S3, plugin: acme_laser, pose: { xyz_mm: [0, 85, 0] },  params: { source: sim } }
      filter: { plugin: kalman }
      estimator: { plugin: vectorial }
      compensator: { plugin: unity_saturation, params: { max_step_deg: 0.5, deadband_deg: [0.05, 0.05] } }
      square_tolerance_deg: [0.2, 0.2]
  - name: stop
    plugin: acme_square_stop
    params: { watch: perp, cycles: 50 }
# The simulated world (plugins/worlds/sim_plane): created before the robot, the sensors and the
# modules; advanced every cycle from the robot's reported flange pose. It writes the truth (the
# true tilt) in the module frame: report_frames reuses the module's mount (the YAML alias).
world:
  plugin: sim_plane
  params:
    plane: { xyz_mm: [1200, 0, 700], abc_deg: [0, 2, -1] }
    actuation_noise_deg: 0.0
    report_frames: { perp: *perp_frame }   # the truth in the module frame S (its mount)
