# 2 s at the origin, then 1 deg of B and C together, held 4 s.
pattern: 1
hold_s: 2.0
transition_s: 0.0
segments:
  - { abc_deg: [0, 0, 0] }
  - { abc_deg: [0, 1, 1], hold_s: 4.0 }
