name: model-error-continuum
description: 'Where model-free control pays on a continuum robot: tdcr3 (three constant-curvature
  segments of three tendons) whose references are handed a constant-curvature model
  built otherwise than the robot: each segment''s length and tendon radius off by
  a relative standard deviation, its tendons turned about the backbone (rad), or the
  base frame turned (degrees), drawn per episode from its sealed stream, the same
  directions at every level; the end effector alone and every segment''s end, 200
  random targets per cell (pulls uniform in +-70 % of their limits), sigma 0.01, budget
  150, from straight. The plant is the constant-curvature closed form of the file.
  Model-free: kmf and broyden; references: oracle, oracle-latched, oracle-servo and
  oracle-broyden, as in `model-error`.

  '
notes: '**The answer on tdcr3 at sigma 0.01.** kmf reaches every target of every cell
  (a median 20

  steps with the end effector, 14 with every segment''s end); broyden all with every
  segment''s

  end but 34 % with the end effector alone (a redundant task: `reports/continuum`).
  The

  closed-loop references forgive a wrong constant-curvature model almost as far as
  the rigid

  chains'' did: oracle-servo keeps 93.5 to 100 % with segment lengths or tendon radii
  off by 40 %

  (relative standard deviation) and tendons turned by 0.3 rad, 99.5 to 100 % with
  the base turned

  by 30 degrees, but 44 to 51 % with the tendons turned by 1 rad and 0 to 15.5 % from
  90 degrees

  of base error. The hybrid (oracle-broyden) keeps 97 to 100 % in every cell, 180
  degrees

  included. kmf''s success is above oracle-servo''s (a paired interval that excludes
  0) from tendon

  radii off by 40 % (by 1 to 10 points), segment lengths off by 40 % (the end effector
  only, by 1

  to 4 points), tendons turned by 0.3 rad (end effector) or 1 rad (every segment),
  or the base

  turned by 90 degrees; above the hybrid''s only with the end effector, at 40 % tendon
  radii and

  at 180 degrees, by 1 to 6 points. The references take 5 to 10 steps where

  they succeed, kmf 14 to 20.


  **Where they fail**: the plain oracle, which returns to its inverse-kinematics solution
  between

  servo steps, from the least error (tendons turned by 0.1 rad: 79.5 to 90 %; a 30-degree
  base

  error: 0 %); the Jacobian servos at 90 degrees and beyond (their failures spend
  the budget).


  **Not measured here**: a loaded plant (the backbone sagging under gravity and a
  payload); the

  plant is the constant-curvature closed form of the robot''s file, its model that
  closed form with

  other dimensions.


  Regenerate: `kmfbench run model-error-continuum` (31,200 episodes, about 9 minutes
  on 2 cores).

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
- name: oracle
  label: oracle-latched
  params:
    restarts: 8
    iterations: 30
    tolerance: 1.0e-06
    max_action: 0.2
    step: 0.15
    damping: 0.2
    latch: true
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
      segment_length 0.05:
        model.segment_length: 0.05
      segment_length 0.2:
        model.segment_length: 0.2
      segment_length 0.4:
        model.segment_length: 0.4
      tendon_radius 0.05:
        model.tendon_radius: 0.05
      tendon_radius 0.2:
        model.tendon_radius: 0.2
      tendon_radius 0.4:
        model.tendon_radius: 0.4
      tendon_offset 0.1:
        model.tendon_offset: 0.1
      tendon_offset 0.3:
        model.tendon_offset: 0.3
      tendon_offset 1.0:
        model.tendon_offset: 1.0
      base_deg 30:
        model.base_deg: 30
      base_deg 90:
        model.base_deg: 90
      base_deg 180:
        model.base_deg: 180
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
