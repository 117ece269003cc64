name: model-error-wiring
description: 'The errors a Jacobian servo does not forgive: the references'' model
  has the actuators wired otherwise than the robot, one or two actuators'' directions
  reversed, or one or two pairs of actuators exchanged (drawn per episode among the
  enabled ones from the episode''s sealed stream), on kmf9, the Panda and the iiwa14,
  end effector and three points along the chain, 200 random targets per cell (joints
  uniform in +-1 rad within the limits), sigma 0.01, budget 150, from home. Model-free:
  kmf and broyden (they see no model: their rows are the same at every level); references:
  oracle, oracle-latched, oracle-servo and oracle-broyden, as in `model-error`.

  '
notes: '**One actuator wired wrong breaks the references.** With a single actuator''s
  direction

  reversed in their model, oracle reaches 0 to 1.5 % of the targets, oracle-latched
  and

  oracle-servo 0 to 21.5 % (three points: 0 to 1.5 %); with one pair of actuators
  exchanged 0 to

  29 %; with two of either at most 5.5 %. Two thirds to nine tenths of the Jacobian
  servos''

  failures end farther from the target than they started (the servo drives the wrong
  joint the

  wrong way). The hybrid (oracle-broyden) learns the wiring from the motion it sees:
  90.5 to 97 %

  on kmf9 and the iiwa14, 63 to 87 % on the Panda. kmf reaches 99.5 to 100 % of every
  cell, as

  without a model it must: the crossover of every reference is the least error swept,
  one

  actuator.


  Regenerate: `kmfbench run model-error-wiring` (36,000 episodes, about 4 minutes
  on 2 cores).

  '
seed: 0
robots:
- kmf9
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
  name: kinematic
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
  error:
    values:
      none: {}
      flipped 1:
        model.flipped: 1
      flipped 2:
        model.flipped: 2
      swapped 1:
        model.swapped: 1
      swapped 2:
        model.swapped: 2
reference: []
scaling: false
device: auto
dtype: float64
traces: summary
shard_size: 2500
resolved_control_points:
- task: random-targets
  robot: kmf9
  links:
  - link_9
  where:
  - arrangement = ee
- task: random-targets
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
  where:
  - arrangement = 3-points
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
