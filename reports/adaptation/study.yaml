name: adaptation
description: 'The KMF selling point, measured: the robot is not the one its model
  describes, or changes in the middle of an episode. kmf9, three control points (ends
  of links 3, 6 and 9), 100 random targets (joint vectors uniform in [-1, 1] rad).
  The change: link 5 grows by 100 % (0.05 to 0.10 m), joint 4 gains a fixed offset
  of 0.3 rad, or both; it happens after 4 steps (the middle of an oracle episode),
  after 15 (the middle of a screws or broyden episode), or before the start (step
  0: the model is wrong from the outset). The targets of a changed task are poses
  of the changed robot; the three tasks with both changes share their targets, `nominal`
  has the unchanged robot''s. The oracles keep the original model: oracle solves inverse
  kinematics with it at the start and steps there (then servos with the camera); oracle-servo,
  with `feedback: camera`, measures the error from the camera and only its Jacobian
  is stale; with `feedback: model` (oracle-model) it also computes the current poses
  from its model, as a controller without a camera does. screws and broyden see only
  poses.

  '
seed: 0
robots:
- kmf9
controllers:
- name: screws
  params:
    delta: 0.05
    step: 0.15
    max_action: 0.2
    interpolation: decoupled
    plan: true
    reidentify: 1
  sealed: false
- name: kmf
  params:
    discovery: auto
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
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
      first: 0.2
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
    probe: 0.02
    step: 0.15
    damping: 0.1
    max_action: 0.2
    alpha: 1.0
    interpolation: decoupled
    position_first: null
    position_patience: 4
  sealed: false
- name: oracle
  params:
    restarts: 8
    iterations: 30
    tolerance: 1.0e-06
    max_action: 0.2
    step: 0.15
    damping: 0.2
  sealed: false
- name: oracle-servo
  params:
    step: 0.15
    damping: 0.2
    max_action: 0.2
    interpolation: decoupled
    feedback: camera
    position_first: null
    position_patience: 4
  sealed: false
- name: oracle-servo
  label: oracle-model
  params:
    step: 0.15
    damping: 0.2
    max_action: 0.2
    interpolation: decoupled
    feedback: model
    position_first: null
    position_patience: 4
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
camera: world
actuators: listed
limits: auto
sweep: {}
reference: []
device: auto
dtype: float64
traces: summary
shard_size: 1000
