name: paper-dof-sweep
description: 'The paper''s first experiment (Section 5.1, Table 2): one control point
  at the end effector of kmf9, the last 2 to 9 joints enabled, from home (all joints
  at zero) to the paper''s target pose, position (0.4218, 0.0240, 0.0605) m and ZYX
  Euler angles (0.6202, -0.6009, 2.7578) rad (the pose of q8 = 0.7, q9 = -0.5 rad).
  Twenty seeds per cell where the paper reports one run. With one control point the
  averaged and fused modes of kmf-paper are the same algorithm: their rows agree.
  Beside them kmf (the paper''s local models at their best), screws (a model-learning
  planner) and the baselines broyden (model-free), oracle (inverse kinematics with
  the true model) and oracle-servo (damped least squares with the true Jacobian).

  '
notes: '**Steps against the paper''s** (Table 2: 21, 40, 42, 35, 41, 76, 127 and 150
  steps with 2 to

  9 joints, one run each; here the median of 20 seeds). kmf-paper takes 15, 16, 17,
  19.5,

  19, 20, 22.5 and 22 steps, fewer than the paper''s at every number of joints; it
  reaches the

  target in all 20 seeds but with 5, 6 (19 of 20) and 9 joints (17 of 20), whose failures

  all spend the budget ending just outside sigma (DQdist 0.0304 to 0.0329 against
  0.03).

  kmf reaches every seed in 6, 9, 13, 12.5, 14, 12, 12.5 and 14 steps, broyden in
  6 to 16,

  screws in 6 to 12 (the m discovery moves and 3 to 4 planned steps, the same in every
  seed),

  oracle in 4, oracle-servo in 3 or 4.


  Moved since the previous run (kmf''s servo step to 0.2, was 0.15; the kmf and screws
  cells

  rerun, the others kept): kmf''s median steps with 4, 5 and 6 joints 11 -> 13, 10
  -> 12.5 and

  12 -> 14 (with 6 the one paired interval that excludes 0: +2 [+0.5, +5]), with 2,
  3 and 7 to

  9 joints as before (6, 9, 12, 12.5 and 14), every seed reached as before; screws
  nothing,

  every episode as before.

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
scaling: false
device: auto
dtype: float64
traces: summary
shard_size: 2500
resolved_control_points:
- task: paper-target
  robot: kmf9
  links:
  - link_9
