name: paper-robustness
description: 'The paper''s robustness experiment (Section 5.3): kmf9 with three control
  points (the ends of links 3, 6 and 9) reaching 100 random reachable targets within
  150 steps, from home. Each target is the pose of the three points at a joint vector
  drawn uniformly in [-1, 1] rad per joint (the paper says only "within its configuration
  space"). The paper reached 82 of its 100. kmf-paper in both combining modes, the
  tuned kmf, and the baselines broyden (model-free) and oracle (true Jacobian) on
  the same targets.

  '
seed: 0
robots:
- kmf9
controllers:
- name: kmf-paper
  label: kmf-paper-averaged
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
    min_observations: null
    discovery: move
    discovery_delta: null
    discovery_threshold: null
    eta: null
    ridge: 0.01
    fused_loss: distances
    lbfgs_iters: 20
    lbfgs_tol: 1.0e-10
    solver: batched
- name: kmf-paper
  label: kmf-paper-fused
  params:
    k: 4
    k_over_actuators: null
    combine: fused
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
    min_observations: null
    discovery: move
    discovery_delta: null
    discovery_threshold: null
    eta: null
    ridge: 0.01
    fused_loss: distances
    lbfgs_iters: 20
    lbfgs_tol: 1.0e-10
    solver: batched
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
    min_observations: 1
    discovery: move
    discovery_delta: null
    discovery_threshold: null
    eta: null
    ridge: 0.01
    fused_loss: squares
    lbfgs_iters: 0
    lbfgs_tol: 1.0e-10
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
    step: 0.15
    damping: 0.2
    max_action: 0.2
    interpolation: decoupled
    feedback: camera
tasks:
- name: random-targets
  control_points:
  - link_3
  - link_6
  - link_9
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
sweep: {}
reference:
- source: AlAttar, Cursi, Kormushev, Appl. Sci. 2021, Section 5.3
  metric: success_rate
  note: 82 of 100 random targets reached within 150 steps, one run
  values:
  - match: {}
    value: 0.82
