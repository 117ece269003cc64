name: model-error-continuum
description: >
  Where model-free control pays on a continuum robot: tdcr3 (three constant-curvature segments
  of three tendons) whose references are handed a constant-curvature model built otherwise than
  the robot: each segment's length and tendon radius off by a relative standard deviation, its
  tendons turned about the backbone (rad), or the base frame turned (degrees), drawn per episode
  from its sealed stream, the same directions at every level; the end effector alone and every
  segment's end, 200 random targets per cell (pulls uniform in +-70 % of their limits), sigma
  0.01, budget 150, from straight. The plant is the constant-curvature closed form of the file.
  Model-free: kmf and broyden; references: oracle, oracle-latched, oracle-servo and
  oracle-broyden, as in `model-error`.
seed: 0
robots: [tdcr3]
controllers:
  - {name: kmf}
  - {name: broyden}
  - {name: oracle}
  - {name: oracle, label: oracle-latched, params: {latch: true}}
  - {name: oracle-servo}
  - {name: oracle-broyden}
tasks:
  - name: random-targets
    targets: {random: {count: 200, seed: 0}}
budget: 150
sigma: 0.01
traces: summary
sweep:
  arrangement:
    path: tasks[0].chain_fractions
    values:
      end effector: [1.0]
      every segment: [0.34, 0.67, 1.0]
  error:
    values:
      none: {}
      segment_length 0.05: {model.segment_length: 0.05}
      segment_length 0.2: {model.segment_length: 0.2}
      segment_length 0.4: {model.segment_length: 0.4}
      tendon_radius 0.05: {model.tendon_radius: 0.05}
      tendon_radius 0.2: {model.tendon_radius: 0.2}
      tendon_radius 0.4: {model.tendon_radius: 0.4}
      tendon_offset 0.1: {model.tendon_offset: 0.1}
      tendon_offset 0.3: {model.tendon_offset: 0.3}
      tendon_offset 1.0: {model.tendon_offset: 1.0}
      base_deg 30: {model.base_deg: 30}
      base_deg 90: {model.base_deg: 90}
      base_deg 180: {model.base_deg: 180}
