mint: 1
limits: { max_step_rotation_deg: 1e400, max_step_translation_mm: -1, max_total_rotation_deg: x, max_total_translation_mm: [1], max_step_change_rotation_deg: .nan, max_step_change_translation_mm: {} }
robot: { plugin: sim_kuka }
