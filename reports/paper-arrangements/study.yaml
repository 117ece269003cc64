name: paper-arrangements
description: 'The paper''s second experiment (Section 5.2, Tables 3 and 4): kmf9 with
  all nine joints, three arrangements of control points (1: the end effector; 2: the
  ends of links 5 and 9; 3: the ends of links 3, 6 and 9) on three reaching tasks
  of increasing dexterity. The paper shows its tasks'' poses only in a figure; here
  each task''s targets are the poses of its control points at a joint configuration
  given below, growing from a gentle bend (task 1) to a curled arch (task 3). Twenty
  seeds per cell where the paper reports one run. kmf-paper in both combining modes,
  kmf (the local models at their best), screws (the model-learning planner), broyden,
  oracle (inverse kinematics with the true model) and oracle-servo (damped least squares
  with the true Jacobian).

  '
notes: 'screws reaches every target in at most 15 steps, 9 of them discovery moves,
  task 3 in 15, 14

  and 14 in arrangements 1 to 3 (paper: 185, 147, 92). kmf (the local models) meets
  half the

  paper''s steps with 20/20 in all nine cells, task 3 in 29, 30.5 and 31.5, closest
  task 2 with

  arrangement 3 (13.5; half of 35 is 17.5). kmf-paper meets it only in task 1 with
  one point

  (19 steps); elsewhere 5 to 90 %, all failures at the budget. Moved since the previous
  run

  (kmf''s servo step to 0.2, was 0.15; the kmf and screws cells rerun, the others
  kept;

  task/arrangement, median steps): kmf t1/1 9 -> 8 (the one paired interval that excludes
  0:

  -1 [-1, -0.5]), t1/2 11.5 -> 11, t2/1 15.5 -> 14.5, t2/2 16 -> 15, t2/3 15 -> 13.5,
  t3/1

  28 -> 29, t3/2 28.5 -> 30.5, t3/3 30 -> 31.5 (20/20 as before; t1/3 11 as before);
  screws

  nothing, every episode as before.

  '
seed: 0
robots:
- kmf9
controllers:
- name: kmf-paper
  label: kmf-paper-averaged
  params:
    step: 0.1
    interpolation: decoupled
    max_action: 0.2
    discovery: move
    model:
      k: 4
      k_over_actuators: null
      k_over_rank: null
      neighbours: pose
      kernel: null
      min_observations: null
      combine: averaged
      fused_loss: null
      averaging: null
    fit:
      lbfgs_iters: 20
      proximal: 0.0
      ridge: 0.01
      ridge_min: null
      ridge_good: 0.3
      ridge_bad: 0.6
    explore:
      delta: 0.02
      steps: 2
      kind: random
      reexplore_steps: 2
      reexplore_threshold: 0.005
      excite: 0.0
      excite_taper: null
      discovery_delta: null
    positions:
      first: null
      patience: 4
      ridge: 1.0
    damping:
      action: 0.0
      scale: actuators
      posture: 0.0
      posture_taper: null
    escape:
      distance: null
  sealed: false
- name: kmf-paper
  label: kmf-paper-fused
  params:
    step: 0.1
    interpolation: decoupled
    max_action: 0.2
    discovery: move
    model:
      k: 4
      k_over_actuators: null
      k_over_rank: null
      neighbours: pose
      kernel: null
      min_observations: null
      combine: fused
      fused_loss: null
      averaging: null
    fit:
      lbfgs_iters: 20
      proximal: 0.0
      ridge: 0.01
      ridge_min: null
      ridge_good: 0.3
      ridge_bad: 0.6
    explore:
      delta: 0.02
      steps: 2
      kind: random
      reexplore_steps: 2
      reexplore_threshold: 0.005
      excite: 0.0
      excite_taper: null
      discovery_delta: null
    positions:
      first: null
      patience: 4
      ridge: 1.0
    damping:
      action: 0.0
      scale: actuators
      posture: 0.0
      posture_taper: null
    escape:
      distance: null
  sealed: false
- name: screws
  params:
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    delta: 0.05
    plan: true
    reidentify: 1
  sealed: false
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
scaling: false
device: auto
dtype: float64
traces: summary
shard_size: 2500
resolved_control_points:
- task: task1
  robot: kmf9
  links:
  - link_9
  where:
  - arrangement = 1
- task: task1
  robot: kmf9
  links:
  - link_5
  - link_9
  where:
  - arrangement = 2
- task: task1
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
  where:
  - arrangement = 3
- task: task2
  robot: kmf9
  links:
  - link_9
  where:
  - arrangement = 1
- task: task2
  robot: kmf9
  links:
  - link_5
  - link_9
  where:
  - arrangement = 2
- task: task2
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
  where:
  - arrangement = 3
- task: task3
  robot: kmf9
  links:
  - link_9
  where:
  - arrangement = 1
- task: task3
  robot: kmf9
  links:
  - link_5
  - link_9
  where:
  - arrangement = 2
- task: task3
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
  where:
  - arrangement = 3
