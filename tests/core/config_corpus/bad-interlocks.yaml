mint: 1
limits: { max_step_rotation_deg: 0.1, max_step_translation_mm: 0.5, max_total_rotation_deg: 10, max_total_translation_mm: 20, max_step_change_rotation_deg: 0.2, max_step_change_translation_mm: 1 }
robot: { plugin: sim_kuka }
modules: [ { name: perp, plugin: x } ]
interlocks:
  - { when: "drill.in_material = 1", hold: [perp] }
  - { when: "== and", hold: [] }
  - { when: "x.y == nan", hold: [nobody] }
  - { when: [1, 2], hold: perp }
  - "when"
  - { when: "a.b == 1 and", hold: [perp], extra: 1 }
