# A small target-plane pattern for the sim tests (format: docs/architecture.md).
# Timeline: [0, 1) s hold at 0; [1, 1.5) s slerp to B = 2 deg; [1.5, 2.5) s hold;
# at 2.5 s a step to (B, C) = (2, -3) deg, held until 3.0 s (the end).
pattern: 1
hold_s: 1.0
transition_s: 0.0
segments:
  - { abc_deg: [0, 0, 0], label: origin }
  - { abc_deg: [0, 2, 0], transition_s: 0.5 }
  - { abc_deg: [0, 2, -3], hold_s: 0.5 }
