name: model-error-physics
description: 'Where model-free control pays on soft servos: the Panda and the iiwa14
  in MuJoCo (the physics world) with their servos'' stiffness swept from 2000 down
  to 100 N m/rad (kv = kp / 10), or an unknown payload of 1 or 3 kg at the end link
  (at kp 2000), the arm sagging under gravity below its setpoints, which the model-based
  references do not model (their model is the kinematic one, without gravity, servos
  or payload; no gravity compensation), end effector and three points along the chain,
  200 random targets per cell (the kinematic poses at joint vectors uniform in +-1
  rad within the limits: reachable where the servos can hold the arm there), sigma
  0.01, budget 150, from home. Model-free: kmf and broyden; references: oracle, oracle-latched,
  oracle-servo and oracle-broyden, as in `model-error`.

  '
notes: '**The answer on soft servos at sigma 0.01.** kmf reaches 97.5 to 100 % of
  every cell (99 to

  100 % but on the iiwa14''s end effector at kp 100, 97.5 %), in a median 18 to 29
  steps (24 to 40

  at kp 100). The references, handed the kinematic model without gravity, close the
  loop on the

  camera over the sag: from kp 2000 down to 500 and with an unknown payload of up
  to 3 kg they

  reach 96.5 to 100 % in 5 to 9.5 steps; at kp 200, 94 to 99.5 %; at kp 100 they fall,
  oracle

  and oracle-latched to 22.5 to 83 %, oracle-servo to 21 to 78.5 %, while the hybrid

  (oracle-broyden, the kinematic Jacobian corrected online) keeps 95 to 99 %. kmf''s
  success is

  above the references'' (a paired interval that excludes 0) from kp 100 on the Panda
  (by 11 to 29

  points) and from kp 200 on the iiwa14 (by 1 to 9 points); no payload up to 3 kg
  makes a

  crossover; the hybrid is nowhere below kmf by such an interval but with the iiwa14''s
  three

  points, 96.5 % against 99.5 % already at kp 2000. broyden: 44.5 to 98.5 %.


  **Where the references fail** (every failure spends the budget): at kp 100 the arm
  hangs far

  below its setpoints and the kinematic Jacobian no longer says how a setpoint moves
  it; the

  failures of oracle and oracle-servo end a median 0.40 and 0.24 DQdist (490 and 300
  mm) from

  the target, 27 and 17 % of them farther than they started. The hybrid''s correction
  learns the

  sagging arm''s response; its 18 failures at kp 100 stall a median 0.05 from far
  targets.


  **Measured elsewhere**: references that compensate gravity with the nominal masses
  (`model:

  {gravity: true}`), with mass errors and friction swept: `reports/model-error-gravity`.


  Regenerate: `kmfbench run model-error-physics` (28,800 episodes, about 25 minutes
  on 2 cores).

  '
seed: 0
robots:
- panda
- iiwa14
controllers:
- name: kmf
  params:
    step: 0.2
    interpolation: decoupled
    max_action: 0.2
    discovery: auto
    model:
      k: 4
      k_over_actuators: null
      k_over_rank: 3
      neighbours: recent
      kernel: null
      min_observations: 1
      combine: fused
      fused_loss: squares
      averaging: null
    fit:
      lbfgs_iters: 5
      proximal: 3.0
      ridge: 0.01
      ridge_min: 0.0001
      ridge_good: 0.3
      ridge_bad: 0.6
    explore:
      delta: 0.05
      steps: rank
      kind: orthogonal
      reexplore_steps: 1
      reexplore_threshold: 0.05
      excite: 0.02
      excite_taper: 0.15
      discovery_delta: null
    positions:
      first: 0.3
      patience: 4
      ridge: 1.0
    damping:
      action: 0.01
      scale: rank
      posture: 0.02
      posture_taper: 0.15
    escape:
      distance: 0.8
  sealed: false
- name: broyden
  params:
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    damping: 0.1
    position_first: null
    position_patience: 4
    probe: 0.02
    alpha: 1.0
  sealed: false
- name: oracle
  params:
    restarts: 8
    iterations: 30
    tolerance: 1.0e-06
    max_action: 0.2
    step: 0.15
    damping: 0.2
    latch: false
  sealed: false
- name: oracle
  label: oracle-latched
  params:
    restarts: 8
    iterations: 30
    tolerance: 1.0e-06
    max_action: 0.2
    step: 0.15
    damping: 0.2
    latch: true
  sealed: false
- name: oracle-servo
  params:
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    damping: 0.2
    position_first: null
    position_patience: 4
    feedback: camera
  sealed: false
- name: oracle-broyden
  params:
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    damping: 0.1
    position_first: null
    position_patience: 4
    probe: 0.02
    alpha: 1.0
  sealed: false
tasks:
- name: random-targets
  targets:
    random:
      count: 200
      seed: 0
seeds: 1
budget: 150
sigma: 0.01
noise:
  mm: 0.0
  deg: 0.0
world:
  name: physics
actuation:
  gain_error: 0.0
  noise: 0.0
  backlash: 0.0
model:
  kind: nominal
  link_length: 0.0
  joint_offset: 0.0
  axis: 0.0
  base_mm: 0.0
  base_deg: 0.0
  segment_length: 0.0
  tendon_radius: 0.0
  tendon_offset: 0.0
  flipped: 0
  swapped: 0
  gravity: false
  mass: 0.0
camera: world
actuators: listed
limits: auto
sweep:
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee:
      - 1.0
      3-points:
      - 0.34
      - 0.67
      - 1.0
  gap:
    values:
      none: {}
      kp 500:
        world.kp: 500
      kp 200:
        world.kp: 200
      kp 100:
        world.kp: 100
      payload 1:
        world.payload: 1.0
      payload 3:
        world.payload: 3.0
reference: []
scaling: false
device: auto
dtype: float64
traces: summary
shard_size: 2500
resolved_control_points:
- task: random-targets
  robot: panda
  links:
  - tool
  where:
  - arrangement = ee
- task: random-targets
  robot: panda
  links:
  - link_2
  - link_5
  - tool
  where:
  - arrangement = 3-points
- task: random-targets
  robot: iiwa14
  links:
  - link_7
  where:
  - arrangement = ee
- task: random-targets
  robot: iiwa14
  links:
  - link_2
  - link_5
  - link_7
  where:
  - arrangement = 3-points
