name: model-error-wiring
description: >
  The errors a Jacobian servo does not forgive: the references' model has the actuators wired
  otherwise than the robot, one or two actuators' directions reversed, or one or two pairs of
  actuators exchanged (drawn per episode among the enabled ones from the episode's sealed
  stream), on kmf9, the Panda and the iiwa14, end effector and three points along the chain,
  200 random targets per cell (joints uniform in +-1 rad within the limits), sigma 0.01, budget
  150, from home. Model-free: kmf and broyden (they see no model: their rows are the same at
  every level); references: oracle, oracle-latched, oracle-servo and oracle-broyden, as in
  `model-error`.
notes: |
  **One actuator wired wrong breaks the references.** With a single actuator's direction
  reversed in their model, oracle reaches 0 to 1.5 % of the targets, oracle-latched and
  oracle-servo 0 to 21.5 % (three points: 0 to 1.5 %); with one pair of actuators exchanged 0 to
  29 %; with two of either at most 5.5 %. Two thirds to nine tenths of the Jacobian servos'
  failures end farther from the target than they started (the servo drives the wrong joint the
  wrong way). The hybrid (oracle-broyden) learns the wiring from the motion it sees: 90.5 to 97 %
  on kmf9 and the iiwa14, 63 to 87 % on the Panda. kmf reaches 99.5 to 100 % of every cell, as
  without a model it must: the crossover of every reference is the least error swept, one
  actuator.

  Regenerate: `kmfbench run model-error-wiring` (36,000 episodes, about 4 minutes on 2 cores).
seed: 0
robots: [kmf9, panda, iiwa14]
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
      ee: [1.0]
      3-points: [0.34, 0.67, 1.0]
  error:
    values:
      none: {}
      flipped 1: {model.flipped: 1}
      flipped 2: {model.flipped: 2}
      swapped 1: {model.swapped: 1}
      swapped 2: {model.swapped: 2}
