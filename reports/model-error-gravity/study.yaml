name: model-error-gravity
description: 'Where model-free control pays against a reference that compensates gravity:
  the Panda in MuJoCo (the physics world) on soft servos (kp 200 N m/rad, kv = kp
  / 10), whose model-based references'' servos add the torques that hold the arm at
  its setpoints with its nominal masses (`model: {gravity: true}`; the model-free
  controllers'' servos do not). Swept: the nominal masses off by a relative standard
  deviation (each moving body''s, drawn per episode from its sealed stream, the same
  directions at every level), an unknown payload at the end link (1 or 3 kg, which
  the compensation does not know), and dry friction in every joint (1 or 5 N m, which
  no controller models). End effector and three points along the chain, 200 random
  targets per cell (the kinematic poses at joint vectors uniform in +-1 rad within
  the limits), sigma 0.01, budget 150, from home. Model-free: kmf and broyden; references:
  oracle, oracle-servo and oracle-broyden, as in `model-error`.

  '
notes: '**The answer on soft servos with gravity compensation, at sigma 0.01.** Compensated
  with the

  Panda''s nominal masses, the references reach 97 to 100 % of every cell in a median
  5 to 9 steps,

  whatever the masses'' error (up to 60 %, relative standard deviation per body),
  an unknown payload

  of up to 3 kg, or dry friction of up to 5 N m in every joint: there is no crossover
  in this

  study. kmf reaches 98 to 100 % (24 to 26.5 steps with the end effector, 19 to 22
  with three

  points) but 88 and 90 % with 5 N m of friction (55 to 60 steps): stuck joints ignore
  its small

  moves, as they do broyden''s (22 and 81 % there, 56 to 94 % elsewhere). The model-free
  rows are

  the same at every level of the mass error (their servos do not compensate).


  So on an arm whose servos compensate gravity from a nominal model, the kinematic
  references are

  as good as on a stiff arm, and a model-free controller''s case is not its weight,
  however wrong

  the masses; friction costs the model-free controllers, not the references.


  Regenerate: `kmfbench run model-error-gravity` (16,000 episodes, about 12 minutes
  on 2 cores).

  '
seed: 0
robots:
- panda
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
  kp: 200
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
  gravity: true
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
      mass 0.1:
        model.mass: 0.1
      mass 0.3:
        model.mass: 0.3
      mass 0.6:
        model.mass: 0.6
      payload 1:
        world.payload: 1.0
      payload 3:
        world.payload: 3.0
      frictionloss 1:
        world.frictionloss: 1.0
      frictionloss 5:
        world.frictionloss: 5.0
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
