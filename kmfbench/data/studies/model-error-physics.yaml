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
notes: |
  **The answer on soft servos at sigma 0.01.** kmf reaches 97.5 to 100 % of every cell (99 to
  100 % but on the iiwa14's end effector at kp 100, 97.5 %), in a median 18 to 29 steps (24 to 40
  at kp 100). The references, handed the kinematic model without gravity, close the loop on the
  camera over the sag: from kp 2000 down to 500 and with an unknown payload of up to 3 kg they
  reach 96.5 to 100 % in 5 to 9.5 steps; at kp 200, 94 to 99.5 %; at kp 100 they fall, oracle
  and oracle-latched to 22.5 to 83 %, oracle-servo to 21 to 78.5 %, while the hybrid
  (oracle-broyden, the kinematic Jacobian corrected online) keeps 95 to 99 %. kmf's success is
  above the references' (a paired interval that excludes 0) from kp 100 on the Panda (by 11 to 29
  points) and from kp 200 on the iiwa14 (by 1 to 9 points); no payload up to 3 kg makes a
  crossover; the hybrid is nowhere below kmf by such an interval but with the iiwa14's three
  points, 96.5 % against 99.5 % already at kp 2000. broyden: 44.5 to 98.5 %.

  **Where the references fail** (every failure spends the budget): at kp 100 the arm hangs far
  below its setpoints and the kinematic Jacobian no longer says how a setpoint moves it; the
  failures of oracle and oracle-servo end a median 0.40 and 0.24 DQdist (490 and 300 mm) from
  the target, 27 and 17 % of them farther than they started. The hybrid's correction learns the
  sagging arm's response; its 18 failures at kp 100 stall a median 0.05 from far targets.

  **Measured elsewhere**: references that compensate gravity with the nominal masses (`model:
  {gravity: true}`), with mass errors and friction swept: `reports/model-error-gravity`.

  Regenerate: `kmfbench run model-error-physics` (28,800 episodes, about 25 minutes on 2 cores).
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
