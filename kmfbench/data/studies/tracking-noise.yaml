name: tracking-noise
description: >
  How each controller degrades with Gaussian noise on the observed poses: 0, 1, 3 and 10
  mm per position axis, with the matching rotation noise (1 mm of translation and 1 mrad
  = 0.0573 degrees of rotation weigh the same in DQdist). kmf9, three control points
  (ends of links 3, 6 and 9), 100 random targets (joint vectors uniform in [-1, 1] rad),
  budget 150. An episode stops when the observed poses are within sigma; it succeeds if
  the true poses are.
seed: 0
robots: [kmf9]
controllers:
  - {name: screws}
  - {name: kmf}
  - {name: kmf-paper}
  - {name: broyden}
  - {name: oracle}
  - {name: oracle-servo}
tasks:
  - name: random-targets
    control_points: [link_3, link_6, link_9]
    targets: {random: {count: 100, low: -1.0, high: 1.0, seed: 0}}
budget: 150
traces: summary  # per-step quartiles per cell, full steps of three episodes per cell
sigma: 0.03
sweep:
  noise_mm:
    path: noise
    values:
      "0": {mm: 0.0, deg: 0.0}
      "1": {mm: 1.0, deg: 0.0573}
      "3": {mm: 3.0, deg: 0.1719}
      "10": {mm: 10.0, deg: 0.573}
