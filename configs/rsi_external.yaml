# mint as the RSI server for any RSI controller or third-party RSI simulator: listens on
# 127.0.0.1:49152 (move it with --set robot.params.listen=HOST:PORT) and answers every <Rob>
# packet with the perpendicularity module's correction. No simulated world: the three sensors
# read a fixed 150 mm each (a square surface), so the module measures zero tilt and sends zero
# increments (within the dead zones) while the link, IPOC echo and statistics are exercised.
#   mint run configs/rsi_external.yaml --out runs/rsi_external
#   mint run configs/rsi_external.yaml --set robot.params.listen=192.168.10.2:59152 \
#            --set robot.params.controller=192.168.10.1 --duration 60s
# mint is a server at the cell: when the controller stops sending (KRL program stopped), the
# silence is logged and mint keeps waiting; a restarted RSI program is answered as a new session
# (docs/rsi.md, "The link"). Ctrl-C ends it. Off loopback, name the controller's host
# (`controller:`) or say `any`.
# Replace the sources with { kind: replay, file: ..., column: ... } to play recorded distances.
# Do not give the sensors unequal fixed distances on a real robot: a fixed source does not change
# when the robot turns, so mint would keep turning it (up to the limits below).
mint: 1
description: kuka_rsi server for an external RSI controller, fixed sensor distances
cycle: { period_ms: 12, clock: robot, seed: 1, robot_timeout_ms: 60000 }
limits:
  max_step_rotation_deg: 0.1
  max_step_translation_mm: 0.5
  max_total_rotation_deg: 5
  max_total_translation_mm: 20
  max_step_change_rotation_deg: 0.2
  max_step_change_translation_mm: 1
robot:
  name: robot
  plugin: kuka_rsi
  params:
    listen: "127.0.0.1:49152"
    sen_type: ImFree                      # SENTYPE of the controller's ethernet XML
    controller: auto                      # loopback only; on a network the controller's IP (or any)
    max_step_rotation_deg: 0.1
    max_step_translation_mm: 0.5
    late_limit: 100
    transport_delay_cycles: 2
modules:
  - name: perp
    plugin: perpendicularity
    params:
      mount: { xyz_mm: [0, 0, 550], abc_deg: [0, 0, 0] }
      sensors:
        - { name: S1, plugin: leuze_odsl8, pose: { xyz_mm: [0, 0, 0] },   params: { source: { kind: fixed, distance_mm: 150.0 }, preset: paper } }
        - { name: S2, plugin: banner_q50,  pose: { xyz_mm: [100, 0, 0] }, params: { source: { kind: fixed, distance_mm: 150.0 }, preset: paper } }
        - { name: S3, plugin: leuze_odsl8, pose: { xyz_mm: [0, 85, 0] },  params: { source: { kind: fixed, distance_mm: 150.0 }, preset: paper } }
      filter: { plugin: kalman }
      estimator: { plugin: vectorial }
      compensator: { plugin: unity_saturation, params: { max_step_deg: 0.1, deadband_deg: [0.5, 1.5] } }
      inflight: all
      square_tolerance_deg: [0.5, 1.5]
