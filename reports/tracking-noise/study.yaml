name: tracking-noise
description: 'How each controller degrades with Gaussian noise on the observed poses:
  0, 1, 3 and 10 mm per position axis, with the matching rotation noise (1 mm of translation
  and 1 mrad = 0.0573 degrees of rotation weigh the same in DQdist). kmf9, three control
  points (ends of links 3, 6 and 9), 100 random targets (joint vectors uniform in
  [-1, 1] rad), budget 150. An episode stops when the observed poses are within sigma;
  it succeeds if the true poses are.

  '
seed: 0
robots:
- kmf9
controllers:
- name: kmf
  params:
    k: 4
    k_over_actuators: null
    k_over_rank: 3
    combine: fused
    delta: 0.05
    explore_steps: rank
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
    position_first: 0.2
    position_patience: 4
    position_ridge: 1.0
    discovery: move
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    ridge_min: 0.0001
    ridge_good: 0.3
    ridge_bad: 0.6
    fused_loss: squares
    lbfgs_iters: 5
    lbfgs_tol: 1.0e-10
    proximal: 3.0
    action_damping: 0.01
    posture: 0.02
    posture_taper: 0.15
    damping_scale: rank
    limit_escape: 0.8
    escape_patience: 4
    max_escapes: 3
    model: screws
    screws_damping: 0.2
    plan: true
    plan_tolerance: 0.01
    restarts: 8
    reidentify: 1
    screws_miss: 0.3
    solver: batched
- name: kmf-local
  params:
    k: 4
    k_over_actuators: null
    k_over_rank: 3
    combine: fused
    delta: 0.05
    explore_steps: rank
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
    position_first: 0.2
    position_patience: 4
    position_ridge: 1.0
    discovery: auto
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    ridge_min: 0.0001
    ridge_good: 0.3
    ridge_bad: 0.6
    fused_loss: squares
    lbfgs_iters: 5
    lbfgs_tol: 1.0e-10
    proximal: 3.0
    action_damping: 0.01
    posture: 0.02
    posture_taper: 0.15
    damping_scale: rank
    limit_escape: 0.8
    escape_patience: 4
    max_escapes: 3
    model: local
    screws_damping: 0.2
    plan: false
    plan_tolerance: 0.01
    restarts: 8
    reidentify: 1
    screws_miss: 0.3
    solver: batched
- name: kmf-paper
  params:
    k: 4
    k_over_actuators: null
    k_over_rank: null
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
    position_first: null
    position_patience: 4
    position_ridge: 1.0
    discovery: move
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    ridge_min: null
    ridge_good: 0.3
    ridge_bad: 0.6
    fused_loss: distances
    lbfgs_iters: 20
    lbfgs_tol: 1.0e-10
    proximal: 0.0
    action_damping: 0.0
    posture: 0.0
    posture_taper: null
    damping_scale: actuators
    limit_escape: null
    escape_patience: 4
    max_escapes: 3
    model: local
    screws_damping: 0.2
    plan: false
    plan_tolerance: 0.01
    restarts: 8
    reidentify: 1
    screws_miss: 0.3
    solver: batched
- name: broyden
  params:
    probe: 0.02
    step: 0.15
    damping: 0.1
    max_action: 0.2
    alpha: 1.0
    interpolation: decoupled
    position_first: null
    position_patience: 4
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
    position_first: null
    position_patience: 4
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
sweep:
  noise_mm:
    path: noise
    values:
      '0':
        mm: 0.0
        deg: 0.0
      '1':
        mm: 1.0
        deg: 0.0573
      '3':
        mm: 3.0
        deg: 0.1719
      '10':
        mm: 10.0
        deg: 0.573
reference: []
device: auto
dtype: float64
traces: summary
shard_size: 1000
