# The RSI link alone, against `mint rsi-sim` on this machine (no modules: zero corrections):
#   terminal 1:  mint run configs/rsi/loopback_sim.yaml --cycles 2500
#   terminal 2:  mint rsi-sim --target 127.0.0.1:49152 --period-ms 12 --duration 30
# summary.json then holds the robot's RSI statistics (packets, replies, late replies,
# rejected packets by reason, reply latency p50/p99/p99.9/max).
mint: 1
description: kuka_rsi against the local RSI controller simulator
cycle: { period_ms: 12, clock: robot, robot_timeout_ms: 60000 }   # wait for the simulator to start
limits:
  max_step_rotation_deg: 0.1
  max_step_translation_mm: 0.5
  max_total_rotation_deg: 10
  max_total_translation_mm: 20
  max_step_change_rotation_deg: 0.2
  max_step_change_translation_mm: 1
robot:
  name: robot
  plugin: kuka_rsi
  params:
    listen: "127.0.0.1:49152"
    sen_type: ImFree
    controller: auto
    max_step_rotation_deg: 0.1
    max_step_translation_mm: 0.5
    late_limit: 100
