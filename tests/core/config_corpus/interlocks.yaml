mint: 1
limits: { max_step_rotation_deg: 0.1, max_step_translation_mm: 0.5, max_total_rotation_deg: 10, max_total_translation_mm: 20, max_step_change_rotation_deg: 0.2, max_step_change_translation_mm: 1 }
robot: { plugin: sim_kuka }
modules: [ { name: perp, plugin: x }, { name: drill, plugin: y } ]
interlocks:
  - { when: "drill.in_material == 1", hold: [perp] }
  - { when: "drill.depth_mm>=-0.5 and perp.square != 0", hold: [drill, perp] }
  - { when: "a.b<1e-3", hold: [drill] }
