name: precision
description: >
  How close is close: the success radius sigma swept over 0.03, 0.01, 0.003 and 0.001
  (DQdist; about 60, 20, 6 and 2 mm, or 3.4, 1.1, 0.34 and 0.11 degrees) on kmf9 and
  panda, with the end effector alone and with three points along the chain, 40 random
  targets each (the poses at joint vectors uniform in [-1, 1] rad, within the limits),
  within 150 steps from home.
seed: 0
robots: [kmf9, panda]
controllers:
  - {name: kmf}
  - {name: kmf, label: kmf-untapered, params: {excite_taper: null}}
  - {name: broyden}
  - {name: oracle}
tasks:
  - name: random-targets
    targets: {random: {count: 40, low: -1.0, high: 1.0, seed: 0}}
budget: 150
traces: summary
sweep:
  sigma:
    path: sigma
    values: [0.03, 0.01, 0.003, 0.001]
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee: [1.0]
      3-points: [0.34, 0.67, 1.0]
