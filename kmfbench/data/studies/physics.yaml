name: physics
description: >
  Arms in MuJoCo (the physics world): gravity, position servos of finite gain (kp 2000 N m/rad,
  kv 200), armature, and a payload of 0, 1 or 3 kg at the end link, or 3 kg picked up after 10
  steps; a command moves the servos' setpoints and the arm settles below them. The Panda
  (link masses from franka_description, the identified parameters of Gaz et al., RA-L 2019),
  the iiwa14 (Drake's model) and kmf9 (no masses in its URDF: the stated rod default, 2 kg/m),
  with the end effector and three points along the chain; 200 random targets per cell (joints
  uniform in +-1 rad within the limits; kmf-paper and screws the first 30), sigma 0.03 and 0.01,
  budget 150. The references plan on the kinematic model (nominal: no gravity, no payload).
notes: |
  **kmf reaches every target of every cell** at sigma 0.01 (about 2 cm or 1.1 degrees): 30 of 30
  [88.6, 100] per cell on the Panda, the iiwa14 and kmf9, with the end effector and with three
  points, with no payload, 1 and 3 kg, and with 3 kg picked up after 10 steps (the goal: at
  least 95 %). With the end effector it takes fewer steps than broyden (Panda 24.5 to 26 against
  27.5 to 30, iiwa14 29.5 to 31.5 against 34.5 to 40, kmf9 28 to 32 against 27 to 31), with three
  points a few more (Panda 20.5 to 21 against 18 to 19, iiwa14 22 to 23 against 20.5 to 21,
  kmf9 27.5 to 29.5 against 24 to 26): the goal of at most broyden's median is not met there.
  (Medians over the successes.) broyden fails 37 to 40 % of the Panda's end-effector targets
  with every payload and up to 20 % elsewhere, every failure by spending the budget.

  **The nominal references do not fall at sigma 0.01**: oracle plans on the kinematic model (no
  gravity, no payload) and reaches every target in a median 5 to 6 steps, oracle-servo 99.4 % in
  8: both, arrived where the nominal model puts the target, take damped least-squares steps on the
  camera's poses, and the sag of a few millimetres to centimetres (2000 N m/rad servos) is within
  those steps' reach. The nominal model's error shows as steps, not as failures.

  kmf9's URDF has no masses: it got the stated rod default (2 kg/m, radius 0.03 m) on every
  link; the Panda's masses are franka_description's (Gaz et al., RA-L 2019), the iiwa14's Drake's.

  Regenerate: `kmfbench run physics` (8 minutes on two cores with other work beside it).

  Moved since the previous run: nothing; every episode's steps and success are as before.
seed: 0
robots: [panda, iiwa14, kmf9]
controllers:
  - {name: kmf}
  - {name: kmf-paper, episodes: 30}
  - {name: screws, episodes: 30}
  - {name: broyden}
  - {name: oracle}
  - {name: oracle-servo}
tasks:
  - name: random-targets
    targets: {random: {count: 200, seed: 0}}
world: {name: physics}
budget: 150
traces: summary  # per-step quartiles per cell, full steps of three episodes per cell
sweep:
  sigma:
    path: sigma
    values: [0.03, 0.01]
  arrangement:
    path: tasks[0].chain_fractions
    values:
      end effector: [1.0]
      three points: [0.34, 0.67, 1.0]
  payload:
    values:
      0 kg: {}
      1 kg: {world.payload: 1.0}
      3 kg: {world.payload: 3.0}
      3 kg picked up at step 10: {world.pickup: {step: 10, payload: 3.0}}
