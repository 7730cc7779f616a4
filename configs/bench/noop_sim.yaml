# The core's own cost per cycle: the simulated robot and one module that does nothing (zero
# correction). No sensors, no pattern: the plane stands still and the run never ends by itself,
# so give it a length: `mint run configs/bench/noop_sim.yaml --cycles 100000 --out runs/noop`.
# See docs/performance.md.
mint: 1
description: core overhead benchmark, simulated robot and a no-op module
cycle: { period_ms: 12, clock: offline, seed: 1 }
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
  - { name: noop, plugin: noop }
# The simulated world (plugins/worlds/sim_plane): created before the robot; advanced every cycle
# from the robot's reported flange pose.
world:
  plugin: sim_plane
  params:
    plane: { xyz_mm: [1200, 0, 700], abc_deg: [0, 0, 0] }
    actuation_noise_deg: 0
    stop_at_pattern_end: false
