# 2 s at the origin, then a 1 deg step of C (about the module's x), held 4 s.
pattern: 1
hold_s: 2.0
transition_s: 0.0
segments:
  - { abc_deg: [0, 0, 0] }
  - { abc_deg: [0, 0, 1], hold_s: 4.0 }
