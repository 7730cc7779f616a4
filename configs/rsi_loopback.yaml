# The paper's experiment (prototype_sim.yaml) through real UDP: mint is the RSI server (kuka_rsi),
# `mint rsi-sim` plays the KR210's controller on this machine, and the world plugin sim_plane (the
# same as in prototype_sim.yaml) is the simulated target plane, whose true flange pose is the
# controller's RIst and whose time follows the packets' IPOC. One command runs both and checks the result:
#   scripts/rsi_loopback.sh                 # the whole Fig. 8 pattern: 605 s at 12 ms
#   scripts/rsi_loopback.sh --quick         # the first 3 holds (15 s)
# or by hand, in two terminals (mint first: it waits up to 60 s for the first packet):
#   mint run configs/rsi_loopback.yaml --out runs/rsi_loopback
#   mint rsi-sim --period-ms 12 --start-pose 1200 0 0 0 0 0 --delay-cycles 2 --setpoint-delay-cycles 2 \
#                --servo-lag-ms 12 --max-step-rotation-deg 0.5 --max-step-translation-mm 8 \
#                --max-total-rotation-deg 25 --max-total-translation-mm 120   # wider than mint's limits
# At the pattern's end the world ends the run and kuka_rsi answers with <Stop>1</Stop>: the
# simulator ends ("stop_reason": "stop") and mint ends ("world ended (world)"). The simulator's options mirror sim_kuka's model of
# prototype_sim.yaml: an increment shows in RSol and RIst two packets later (24 ms), RIst follows
# with a 12 ms first-order lag, the same per-cycle and total limits.
mint: 1
description: functional prototype over RSI/UDP against mint-rsi-sim, simulated plane moved by a simulated KR500
cycle: { period_ms: 12, clock: robot, seed: 2017, robot_timeout_ms: 60000 }
limits:
  max_step_rotation_deg: 0.5
  max_step_translation_mm: 8.0
  max_total_rotation_deg: 20
  max_total_translation_mm: 100
  max_step_change_rotation_deg: 1
  max_step_change_translation_mm: 16
robot:
  name: robot
  plugin: kuka_rsi
  params:
    listen: "127.0.0.1:49152"
    sen_type: ImFree
    controller: auto
    max_step_rotation_deg: 0.5            # the per-cycle limit of an RKorr increment
    max_step_translation_mm: 8.0
    late_limit: 100
    transport_delay_cycles: 2             # what mint-rsi-sim is told (--delay-cycles 2 --setpoint-delay-cycles 2)
    end_after_silence_ms: 1000            # the simulator gone for 1 s: end the run
modules:
  - name: perp
    plugin: perpendicularity
    params:
      mount: &perp_frame { xyz_mm: [0, 0, 550], abc_deg: [0, 0, 0] }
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
# The simulated plane, as in prototype_sim.yaml (the same world plugin; kuka_rsi has no simulation
# code): the true flange pose is the controller's RIst, the time follows the packets' IPOC. The
# flange starts at mint-rsi-sim's --start-pose.
world:
  plugin: sim_plane
  params:
    plane: { xyz_mm: [1200, 0, 700], abc_deg: [0, 0, 0] }
    pattern: patterns/paper_fig8.yaml
    actuation_noise_deg: 0.05
    stop_at_pattern_end: true             # the controller is sent Stop at the pattern's end
    time: ipoc                            # the world's clock is the controller's
    ipoc_unit_ms: 1                       # RSI 3.x: the IPOC counts milliseconds
    report_frames: { perp: *perp_frame }  # the truth in the module frame S (its mount)
