name: paper-dof-sweep
description: 'The paper''s first experiment (Section 5.1, Table 2): one control point
  at the end effector of kmf9, the last 2 to 9 joints enabled, from home (all joints
  at zero) to the paper''s target pose, position (0.4218, 0.0240, 0.0605) m and ZYX
  Euler angles (0.6202, -0.6009, 2.7578) rad (the pose of q8 = 0.7, q9 = -0.5 rad).
  Twenty seeds per cell where the paper reports one run. With one control point the
  averaged and fused modes of kmf-paper are the same algorithm: their rows agree.
  Beside them the tuned kmf and the baselines broyden (model-free), oracle (inverse
  kinematics with the true model) and oracle-servo (damped least squares with the
  true Jacobian).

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
- name: kmf-paper
  label: kmf-paper-fused
  params:
    k: 4
    k_over_actuators: null
    k_over_rank: null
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
- name: paper-target
  control_points:
  - link_9
  enabled:
    last: 2
  targets:
    poses:
      link_9:
        xyz:
        - 0.4218
        - 0.024
        - 0.0605
        euler_zyx:
        - 0.6202
        - -0.6009
        - 2.7578
seeds: 20
budget: 150
sigma: 0.03
noise:
  mm: 0.0
  deg: 0.0
limits: auto
sweep:
  dof:
    path: tasks[0].enabled.last
    values:
    - 2
    - 3
    - 4
    - 5
    - 6
    - 7
    - 8
    - 9
reference:
- source: AlAttar, Cursi, Kormushev, Appl. Sci. 2021, Table 2
  metric: steps
  note: steps to reach, one run per number of enabled joints
  controllers:
  - kmf-paper
  - kmf
  values:
  - match:
      dof: 2
    value: 21.0
  - match:
      dof: 3
    value: 40.0
  - match:
      dof: 4
    value: 42.0
  - match:
      dof: 5
    value: 35.0
  - match:
      dof: 6
    value: 41.0
  - match:
      dof: 7
    value: 76.0
  - match:
      dof: 8
    value: 127.0
  - match:
      dof: 9
    value: 150.0
device: auto
dtype: float64
traces: summary
shard_size: 1000
