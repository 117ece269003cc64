name: model-error-continuum-loaded
description: 'Where model-free control pays on a loaded continuum robot: tdcr3 in
  the physics world, its backbone an elastic rod (nitinol, 1 mm radius, 0.05 kg/m)
  mounted across gravity (gravity [0, -9.81, 0] in its base frame) that sags under
  its own weight and a tip payload swept from 0 to 100 g; the references are handed
  the constant-curvature closed form, which knows no sag, and at the payload of 0
  also that closed form with its segment lengths or tendon radii off by a relative
  standard deviation (drawn per episode from its sealed stream, the same directions
  at every level). The end effector alone and every segment''s end, 200 random targets
  per cell (where the loaded rod settles at tendons uniform in +-70 % of their limits),
  sigma 0.01, budget 150, from straight. Model-free: kmf and broyden; references:
  oracle, oracle-servo and oracle-broyden, as in `model-error`.

  '
notes: '**The answer on a sagging tdcr3 at sigma 0.01.** kmf reaches 99.5 to 100 %
  of every cell, in a

  median 19 to 20 steps with the end effector and 14 with every segment''s end, the
  same with any

  payload; broyden 96 to 99.5 % (end effector) and 99.5 to 100 % (every segment).
  The plain

  oracle, which plans on the constant-curvature model and returns to its plan between
  servo

  steps, is the one reference the sag breaks: 100 % (end effector) and 95 % (every
  segment) under

  the rod''s own weight, 99 and 82 % with 10 g, 0 and 8 % from 20 g on, its failures
  stalled 0.08

  to 0.2 DQdist (32 to 86 mm) short; and 68 to 14 % with segment lengths or tendon
  radii off by

  20 to 40 %. The closed-loop references forgive the sag: oracle-servo keeps 96 to
  100 % up to

  100 g (kmf above it, by a paired interval that excludes 0, only at 100 g with the
  end effector:

  +2 to +7 points) and 94 to 100 % with the model''s dimensions off by up to 40 %
  (crossover at

  tendon radii off by 40 %); the hybrid (oracle-broyden) keeps 97 to 100 % everywhere,
  below kmf

  only with tendon radii off by 40 % and the end effector (+1 to +6 points). Where
  they succeed

  the references take 5 to 12 steps, kmf 14 to 20.


  So a rough constant-curvature model in a closed loop pays on this rod as far as
  it was swept:

  the model-free controllers'' case is the open-loop plan (the sag and the model''s
  dimensions move

  its fixed point) and, at the largest errors swept, a few points of success.


  Regenerate: `kmfbench run model-error-continuum-loaded` (18,000 episodes, about
  11 minutes on 2

  cores).

  '
seed: 0
robots:
- tdcr3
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
  gravity:
  - 0
  - -9.81
  - 0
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
      end effector:
      - 1.0
      every segment:
      - 0.34
      - 0.67
      - 1.0
  error:
    values:
      none: {}
      payload 0.01:
        world.payload: 0.01
      payload 0.02:
        world.payload: 0.02
      payload 0.05:
        world.payload: 0.05
      payload 0.1:
        world.payload: 0.1
      segment_length 0.2:
        model.segment_length: 0.2
      segment_length 0.4:
        model.segment_length: 0.4
      tendon_radius 0.2:
        model.tendon_radius: 0.2
      tendon_radius 0.4:
        model.tendon_radius: 0.4
reference: []
scaling: false
device: auto
dtype: float64
traces: summary
shard_size: 2500
resolved_control_points:
- task: random-targets
  robot: tdcr3
  links:
  - seg_3
  where:
  - arrangement = end effector
- task: random-targets
  robot: tdcr3
  links:
  - seg_1
  - seg_2
  - seg_3
  where:
  - arrangement = every segment
