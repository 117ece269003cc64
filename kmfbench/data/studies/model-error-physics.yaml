name: model-error-physics
description: >
  Where model-free control pays on soft servos: the Panda and the iiwa14 in MuJoCo (the physics
  world) with their servos' stiffness swept from 2000 down to 100 N m/rad (kv = kp / 10), or an
  unknown payload of 1 or 3 kg at the end link (at kp 2000), the arm sagging under gravity below
  its setpoints, which the model-based references do not model
  (their model is the kinematic one, without gravity, servos or payload; no gravity
  compensation), end effector and three points along the chain, 200 random targets per cell
  (the kinematic poses at joint vectors uniform in +-1 rad within the limits: reachable where
  the servos can hold the arm there),
  sigma 0.01, budget 150, from home. Model-free: kmf and broyden; references: oracle,
  oracle-latched, oracle-servo and oracle-broyden, as in `model-error`.
seed: 0
robots: [panda, iiwa14]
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
world: {name: physics}
budget: 150
sigma: 0.01
traces: summary
sweep:
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee: [1.0]
      3-points: [0.34, 0.67, 1.0]
  gap:
    values:
      none: {}
      kp 500: {world.kp: 500}
      kp 200: {world.kp: 200}
      kp 100: {world.kp: 100}
      payload 1: {world.payload: 1.0}
      payload 3: {world.payload: 3.0}
