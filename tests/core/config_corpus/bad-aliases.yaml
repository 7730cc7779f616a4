mint: 1
limits: &l { max_step_rotation_deg: 0.1 }
robot: *l
modules: *l
