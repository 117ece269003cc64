name: paper-arrangements
description: 'The paper''s second experiment (Section 5.2, Tables 3 and 4): kmf9 with
  all nine joints, three arrangements of control points (1: the end effector; 2: the
  ends of links 5 and 9; 3: the ends of links 3, 6 and 9) on three reaching tasks
  of increasing dexterity. The paper shows its tasks'' poses only in a figure; here
  each task''s targets are the poses of its control points at a joint configuration
  given below, growing from a gentle bend (task 1) to a curled arch (task 3). Twenty
  seeds per cell where the paper reports one run. kmf-paper in both combining modes,
  the tuned kmf, broyden, oracle (inverse kinematics with the true model) and oracle-servo
  (damped least squares with the true Jacobian).

  '
notes: 'kmf (which plans on the screws of its discovery moves) reaches every target
  of every cell,

  task 3 in 15, 14 and 14 steps with arrangements 1, 2 and 3 (the paper: 185, 147
  and 92), in

  at most 15 steps everywhere, 9 of them the moves. Against the goal of half the paper''s
  steps

  with at least 95 % success in every cell, kmf-local (the local models, the default
  before

  kmf) meets all nine as well: every cell succeeds in all 20 episodes, and the closest
  to the

  bound is task 2 with arrangement 3 (a median 15 steps, 9 of them actuator discovery;

  half the paper''s 35 is 17.5). Task 3 takes 31, 30.5 and 32 steps with arrangements
  1, 2

  and 3, where the paper needed 185, 147 and 92. kmf-paper reaches half the paper''s
  steps

  only with one point.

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
- name: task1
  targets:
    config:
    - 0.2
    - 0.3
    - -0.2
    - 0.3
    - 0.2
    - -0.3
    - 0.2
    - 0.3
    - -0.2
- name: task2
  targets:
    config:
    - 0.5
    - -0.4
    - 0.5
    - -0.5
    - 0.4
    - 0.6
    - -0.4
    - 0.5
    - 0.5
- name: task3
  targets:
    config:
    - 0.9
    - 0.8
    - -0.7
    - 0.9
    - 0.8
    - -0.9
    - 0.7
    - 0.9
    - 0.8
seeds: 20
budget: 300
sigma: 0.03
noise:
  mm: 0.0
  deg: 0.0
limits: auto
sweep:
  arrangement:
    path: tasks[*].control_points
    values:
      '1':
      - link_9
      '2':
      - link_5
      - link_9
      '3':
      - link_3
      - link_6
      - link_9
reference:
- source: AlAttar, Cursi, Kormushev, Appl. Sci. 2021, Table 4
  metric: steps
  note: 'steps to reach, one run per task and arrangement; the paper''s budget was
    not stated (185 steps were used). The "improvements in convergence speed" its
    text gives for 3 control points against 1 (66, 38 and 50 % in tasks 1, 2 and 3)
    are the ratios of the step counts (46/70, 35/93 and 92/185); the step counts fell
    by 34, 62 and 50 %.

    '
  controllers:
  - kmf-paper
  - kmf
  values:
  - match:
      arrangement: '1'
      task: task1
    value: 70.0
  - match:
      arrangement: '1'
      task: task2
    value: 93.0
  - match:
      arrangement: '1'
      task: task3
    value: 185.0
  - match:
      arrangement: '2'
      task: task1
    value: 64.0
  - match:
      arrangement: '2'
      task: task2
    value: 59.0
  - match:
      arrangement: '2'
      task: task3
    value: 147.0
  - match:
      arrangement: '3'
      task: task1
    value: 46.0
  - match:
      arrangement: '3'
      task: task2
    value: 35.0
  - match:
      arrangement: '3'
      task: task3
    value: 92.0
device: auto
dtype: float64
traces: summary
shard_size: 1000
