name: model-error-gravity
description: >
  Where model-free control pays against a reference that compensates gravity: the Panda in MuJoCo
  (the physics world) on soft servos (kp 200 N m/rad, kv = kp / 10), whose model-based
  references' servos add the torques that hold the arm at its setpoints with its nominal masses
  (`model: {gravity: true}`; the model-free controllers' servos do not). Swept: the nominal masses
  off by a relative standard deviation (each moving body's, drawn per episode from its sealed
  stream, the same directions at every level), an unknown payload at the end link (1 or 3 kg,
  which the compensation does not know), and dry friction in every joint (1 or 5 N m, which no
  controller models). End effector and three points along the chain, 200 random targets per
  cell (the kinematic poses at joint vectors uniform in +-1 rad within the limits), sigma 0.01,
  budget 150, from home. Model-free: kmf and broyden; references: oracle, oracle-servo and
  oracle-broyden, as in `model-error`.
notes: |
  **The answer on soft servos with gravity compensation, at sigma 0.01.** Compensated with the
  Panda's nominal masses, the references reach 97 to 100 % of every cell in a median 5 to 9 steps,
  whatever the masses' error (up to 60 %, relative standard deviation per body), an unknown payload
  of up to 3 kg, or dry friction of up to 5 N m in every joint: there is no crossover in this
  study. kmf reaches 98 to 100 % (24 to 26.5 steps with the end effector, 19 to 22 with three
  points) but 88 and 90 % with 5 N m of friction (55 to 60 steps): stuck joints ignore its small
  moves, as they do broyden's (22 and 81 % there, 56 to 94 % elsewhere). The model-free rows are
  the same at every level of the mass error (their servos do not compensate).

  So on an arm whose servos compensate gravity from a nominal model, the kinematic references are
  as good as on a stiff arm, and a model-free controller's case is not its weight, however wrong
  the masses; friction costs the model-free controllers, not the references.

  Regenerate: `kmfbench run model-error-gravity` (16,000 episodes, about 12 minutes on 2 cores).
seed: 0
robots: [panda]
model: {gravity: true}
world: {name: physics, kp: 200}
controllers:
  - {name: kmf}
  - {name: broyden}
  - {name: oracle}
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
      mass 0.1: {model.mass: 0.1}
      mass 0.3: {model.mass: 0.3}
      mass 0.6: {model.mass: 0.6}
      payload 1: {world.payload: 1.0}
      payload 3: {world.payload: 3.0}
      frictionloss 1: {world.frictionloss: 1.0}
      frictionloss 5: {world.frictionloss: 5.0}
