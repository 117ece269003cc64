name: model-error
description: 'Where model-free control pays: the model-based references are handed
  a nominal model that is wrong by a stated, swept amount (the plant is the catalogue
  robot; the nominal model is that robot with calibration errors drawn per episode
  from the episode''s own sealed stream, the same directions at every level), on kmf9,
  the Panda and the iiwa14, end effector and three points along the chain, 200 random
  targets per cell (the poses at joint vectors uniform in +-1 rad within the limits),
  sigma 0.01, budget 150, from home. Each error kind alone: every joint origin''s
  length (relative standard deviation), every revolute joint''s zero (rad), the base
  frame''s orientation (degrees, about a random axis) and position (mm, along a random
  direction) that the references are told. Model-free: kmf, broyden, screws (they
  see no model: their rows are the same at every level). References: oracle (inverse
  kinematics on the model, then a servo where it arrives short; `oracle-latched`:
  the same, servoing from there on instead of returning to its solution between servo
  steps), oracle-servo (damped least squares on the model''s Jacobian, errors from
  the camera) and oracle-broyden (the model''s Jacobian plus a correction learned
  online by Broyden updates: a rough model with online correction).

  '
notes: '**The answer, for these rigid chains at sigma 0.01.** kmf reaches 99.5 to
  100 % of the targets in

  every cell (a median 18 to 28 steps), whatever the references'' model; screws 99.5
  to 100 % in

  12 to 14. The model-based references win on steps wherever they succeed (5 to 12
  steps) and,

  closed on the camera''s poses, forgive a wrong model far beyond any calibration:
  oracle-servo

  keeps 97 to 100 % with link lengths off by 40 % (relative standard deviation) or
  the base

  moved by 300 mm, 91 to 100 % with the base frame turned by 30 degrees and 52 to
  99.5 % at 60

  (0 % at 90); oracle-broyden, the model''s Jacobian corrected online, 65 to 98 %
  at 90 degrees

  and 52 to 96 % at 180. The crossover table gives each reference''s level per robot:
  kmf''s

  success is above oracle-servo''s (a paired interval that excludes 0) from joint
  zeros off by

  0.05 to 0.4 rad (standard deviation; by 1 to 5 points at the least of these) or
  a base turned

  by 60 to 90 degrees, and above the hybrid''s mostly only where the hybrid already
  misses targets

  with the exact model (the table''s "0, none swept": 92 to 100 % at sigma 0.01, its
  servo step and damping

  broyden''s, untuned). For a robot calibrated to a few mm and a degree, the closed-loop

  references are the better choice here: as reliable within a few targets in 200,
  three to five

  times fewer steps.


  **Where each reference fails** (every failure spends the budget: `end: budget`).
  oracle, which

  goes back to its inverse-kinematics solution after each servo step, oscillates between
  the two

  from the least error: 0.5 to 22 % at a 15-degree base error, 29 to 54 % at joint
  zeros off by

  0.1 rad, its failures ending a median 0.08 DQdist from the target (from 0.7 at the
  start);

  oracle-latched, which servos on once arrived, keeps 77 to 100 % at 30 degrees and
  98 to 100 %

  at 0.2 rad. At 90 degrees

  the Jacobian servos (oracle-latched, oracle-servo) reach nothing: a third of their
  failures

  end farther from the target than they started, the others stall (a fixed point of
  a descent

  along a direction turned by 90 degrees); at 180 degrees 99 % end farther than they
  started

  (the servo drives away from the target). oracle-broyden''s correction learns the
  turned frame;

  its failures (29 with the exact model, 278 of 1,200 at 180 degrees) stall a median
  0.09 to 0.16

  from far targets (started 0.7 to 1.2 away), as broyden''s own do. Link-length errors
  barely

  matter to the servos: kmf9''s links are 0.05 m, the Panda''s and the iiwa14''s reach
  is what the

  camera corrects.


  **Not measured here**: the continuum robots'' model errors (segment lengths, tendon
  radii and

  offsets) and the loaded continuum plant; the physics world''s servo stiffness is
  in

  `reports/model-error-physics`.


  Regenerate: `kmfbench run model-error` (126,000 episodes, about 18 minutes on 2
  cores).

  '
seed: 0
robots:
- kmf9
- panda
- iiwa14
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
- name: screws
  params:
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    delta: 0.05
    plan: true
    reidentify: 1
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
      ee:
      - 1.0
      3-points:
      - 0.34
      - 0.67
      - 1.0
  error:
    values:
      none: {}
      link_length 0.05:
        model.link_length: 0.05
      link_length 0.2:
        model.link_length: 0.2
      link_length 0.4:
        model.link_length: 0.4
      joint_offset 0.05:
        model.joint_offset: 0.05
      joint_offset 0.1:
        model.joint_offset: 0.1
      joint_offset 0.2:
        model.joint_offset: 0.2
      joint_offset 0.4:
        model.joint_offset: 0.4
      base_deg 15:
        model.base_deg: 15
      base_deg 30:
        model.base_deg: 30
      base_deg 60:
        model.base_deg: 60
      base_deg 90:
        model.base_deg: 90
      base_deg 180:
        model.base_deg: 180
      base_mm 50:
        model.base_mm: 50
      base_mm 300:
        model.base_mm: 300
reference: []
scaling: false
device: auto
dtype: float64
traces: summary
shard_size: 2500
resolved_control_points:
- task: random-targets
  robot: kmf9
  links:
  - link_9
  where:
  - arrangement = ee
- task: random-targets
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
  where:
  - arrangement = 3-points
- task: random-targets
  robot: panda
  links:
  - tool
  where:
  - arrangement = ee
- task: random-targets
  robot: panda
  links:
  - link_2
  - link_5
  - tool
  where:
  - arrangement = 3-points
- task: random-targets
  robot: iiwa14
  links:
  - link_7
  where:
  - arrangement = ee
- task: random-targets
  robot: iiwa14
  links:
  - link_2
  - link_5
  - link_7
  where:
  - arrangement = 3-points
