name: physics
description: >
  Arms in MuJoCo (the physics world): gravity, position servos of finite gain (kp 2000 N m/rad,
  kv 200), armature, and a payload of 0, 1 or 3 kg at the end link, or 3 kg picked up after 10
  steps; a command moves the servos' setpoints and the arm settles below them. The Panda
  (link masses from franka_description, the identified parameters of Gaz et al., RA-L 2019),
  the iiwa14 (Drake's model) and kmf9 (no masses in its URDF: the stated rod default, 2 kg/m),
  with the end effector and three points along the chain; 30 random targets per cell (joints
  uniform in +-1 rad within the limits; kmf-paper and screws the first 10), sigma 0.01,
  budget 150. The references plan on the kinematic model (nominal: no gravity, no payload).
seed: 0
robots: [panda, iiwa14, kmf9]
controllers:
  - {name: kmf}
  - {name: kmf-paper, episodes: 10}
  - {name: screws, episodes: 10}
  - {name: broyden}
  - {name: oracle}
  - {name: oracle-servo}
tasks:
  - name: random-targets
    targets: {random: {count: 30, seed: 0}}
world: {name: physics}
budget: 150
sigma: 0.01
sweep:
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
