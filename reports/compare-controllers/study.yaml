name: compare-controllers
description: 'KMF beside its two baselines on every bundled robot: kmf (the tuned
  default) and kmf-paper (the paper''s structure: k = 4, averaged), broyden (model-free
  Jacobian estimation, the strongest simple peer), and the model-based references
  oracle (inverse kinematics with the true model, then joint-space steps: the floor
  of the step counts) and oracle-servo (damped least squares with the true Jacobian).
  Two arrangements: the end effector alone, and three points along the chain (the
  links ending a third, two thirds and all of the joints; planar2 has two). 100 random
  reachable targets per robot: the poses at joint vectors drawn uniformly in [-1,
  1] rad per joint, within the joint limits, from the zero configuration (clamped
  into the limits). Budget 150 steps.

  '
seed: 0
robots:
- kmf9
- planar2
- snake20
- panda
- ur5
- iiwa14
controllers:
- name: kmf
  params:
    k: 4
    k_over_actuators: 3
    combine: fused
    delta: 0.05
    explore_steps: 0
    reexplore_steps: 1
    reexplore_threshold: 0.05
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    neighbours: recent
    kernel: null
    exploration: orthogonal
    dither: 0.0
    excite: 0.02
    excite_taper: 0.15
    min_observations: 1
    discovery: move
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    fused_loss: squares
    lbfgs_iters: 5
    lbfgs_tol: 1.0e-10
    proximal: 3.0
    solver: batched
- name: kmf-paper
  params:
    k: 4
    k_over_actuators: null
    combine: averaged
    delta: 0.02
    explore_steps: 2
    reexplore_steps: 2
    reexplore_threshold: 0.005
    step: 0.1
    interpolation: decoupled
    max_action: 0.2
    neighbours: pose
    kernel: null
    exploration: random
    dither: 0.0
    excite: 0.0
    excite_taper: null
    min_observations: null
    discovery: move
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    fused_loss: distances
    lbfgs_iters: 20
    lbfgs_tol: 1.0e-10
    proximal: 0.0
    solver: batched
- name: broyden
  params:
    probe: 0.02
    step: 0.15
    damping: 0.1
    max_action: 0.2
    alpha: 1.0
    interpolation: decoupled
- name: oracle
  params:
    restarts: 8
    iterations: 30
    tolerance: 1.0e-06
    max_action: 0.2
    step: 0.15
    damping: 0.2
- name: oracle-servo
  params:
    step: 0.15
    damping: 0.2
    max_action: 0.2
    interpolation: decoupled
    feedback: camera
tasks:
- name: random-targets
  targets:
    random:
      count: 100
      low: -1.0
      high: 1.0
      seed: 0
seeds: 1
budget: 150
sigma: 0.03
noise:
  mm: 0.0
  deg: 0.0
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
reference: []
device: auto
dtype: float64
traces: summary
shard_size: 1000
