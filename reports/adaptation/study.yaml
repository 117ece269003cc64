name: adaptation
description: 'The KMF selling point, measured: the robot is not the one its model
  describes, or changes in the middle of an episode. kmf9, three control points (ends
  of links 3, 6 and 9), 100 random targets (joint vectors uniform in [-1, 1] rad).
  The change: link 5 grows by 100 % (0.05 to 0.10 m), joint 4 gains a fixed offset
  of 0.3 rad, or both; it happens after 4 steps (during the first moves of screws,
  kmf and broyden, near an oracle episode''s end), after 15 (once those moves are
  made), or before the start (step 0: the model is wrong from the outset). The targets
  of a changed task are poses of the changed robot, `nominal`''s of the unchanged
  one; each task draws its own (the draw is seeded with the task''s name). The oracles
  keep the original model: oracle solves inverse kinematics with it at the start and
  steps there (then servos with the camera); oracle-servo, with `feedback: camera`,
  measures the error from the camera and only its Jacobian is stale; with `feedback:
  model` (oracle-model) it also computes the current poses from its model, as a controller
  without a camera does. screws and broyden see only poses.

  '
notes: 'Every failure ends at the budget. **screws**: 100 % [96, 100] in every task;
  14 steps on `nominal`

  and `both-from-start` (it learns the robot it has), 24 with a change at step 4,
  which it

  mispredicts and makes its moves anew (18 discovery steps), 26 at 15. **kmf**: 99
  to 100 %; 24

  steps on `nominal`, 23 from the start, 27 to 31 with a change at 4 (it re-explores
  after the

  mispredicted steps: up to 6 exploration and 14 to 17 control steps, against 3 and
  12), 28

  at 15.

  **broyden**: 93 % [86, 97] in 23 on `nominal`; a change at 4 costs it 2 to 10 points
  and 13 to 19

  steps (joint 4: 83 % [74, 89] in 36), from the start or at 15 little (93, 95 %).
  Its failures,

  like oracle-servo''s 1 to 5 per task (95 to 99 %, 7 to 8 steps everywhere), start
  far (median

  DQdist 1.16 and 1.26; successes 0.77, 0.79) and stall about 180 mm off, as on `nominal`.
  The other

  oracles keep the original model: link 5 alone costs them nothing (oracle 100 %,
  oracle-model 98 %

  as on `nominal`), joint 4 turned before they arrive defeats them. oracle: 51, 35
  and 41 % (offset

  at 4, both from the start, both at 4); at its stale solution (DQdist about 0.15)
  one servo step

  (to about 0.04) and its straight line back alternate to the budget (the traced episodes).

  oracle-model: 0 % [0, 4], held where its model''s poses meet the targets, 72 to
  84 mm and 17

  degrees (the 0.3 rad) off. By step 15 the oracles'' successes are done (within 14
  steps):

  `both-at-15` tests screws, kmf and broyden only. The table before and after the
  change counts

  an episode that ends at the change''s step as ended after it (its last pose is the
  changed

  robot''s). Moved since the previous run (kmf''s servo step to 0.2, was 0.15; the
  kmf and

  screws cells rerun, the others kept): kmf''s median steps `nominal` 23 -> 24, `both-at-4`

  32 -> 31, the others as before (`link5-x2-at-4` 27, `joint4-offset-at-4` 31, `both-from-start`

  23, `both-at-15` 28); its control steps on `nominal` 11.5 -> 12, with a change at
  4 14 to 17

  as before; its success on `link5-x2-at-4` 100 -> 99 % (one episode spent the budget,
  174 mm

  off), the others as before, its failure on `nominal` the same target (204 mm off,
  was 183). No

  paired interval of a difference excludes 0. screws: nothing (the same episodes).

  '
seed: 0
robots:
- kmf9
controllers:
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
- name: oracle-servo
  label: oracle-model
  params:
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    damping: 0.2
    position_first: null
    position_patience: 4
    feedback: model
  sealed: false
tasks:
- name: nominal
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
- name: link5-x2-at-4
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
  change:
    step: 4
    scale:
      link_5: 2.0
    offset: {}
- name: joint4-offset-at-4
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
  change:
    step: 4
    scale: {}
    offset:
      joint_4: 0.3
- name: both-from-start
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
  change:
    step: 0
    scale:
      link_5: 2.0
    offset:
      joint_4: 0.3
- name: both-at-4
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
  change:
    step: 4
    scale:
      link_5: 2.0
    offset:
      joint_4: 0.3
- name: both-at-15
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
  change:
    step: 15
    scale:
      link_5: 2.0
    offset:
      joint_4: 0.3
seeds: 1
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
sweep: {}
reference: []
scaling: false
device: auto
dtype: float64
traces: summary
shard_size: 2500
resolved_control_points:
- task: nominal
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
- task: link5-x2-at-4
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
- task: joint4-offset-at-4
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
- task: both-from-start
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
- task: both-at-4
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
- task: both-at-15
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
