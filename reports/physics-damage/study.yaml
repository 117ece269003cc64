name: physics-damage
description: 'Damage in the physics world: a link grows by 20 % in the middle of an
  episode, after 10 steps, or before the first: the Panda''s forearm (the origin of
  link_5: 0.384 m along, 0.0825 m across), the iiwa14''s (link_5_q: 0.4 m) and kmf9''s
  link_5 (0.05 m). The arm, in MuJoCo under gravity on position servos of finite gain
  (the physics world''s defaults, no payload), settles again under its new geometry
  at its setpoints; the camera sees the changed arm. The Panda, the iiwa14 and kmf9
  with three points along the chain; 100 random targets per cell (joints uniform in
  +-1 rad within the limits, poses of the changed arm where it changes; kmf-paper
  and screws the first 30), sigma 0.01, budget 150. The references plan on the kinematic
  model of the intact arm (nominal).

  '
notes: '**kmf reaches every target, damaged or not**: 900 of 900 (the 600 of the changed
  arms: 100 %

  [99.4, 100]), in a median 18 to 23 steps on the Panda and the iiwa14 and 26 to 27
  on kmf9.

  After the link grows at step 10 it reaches all 300 episodes still running in a median
  14

  more steps; from the start it takes 18, 22 and 27 steps (Panda, iiwa14, kmf9) against
  the

  intact arm''s 22, 21.5 and 26 (the difference of the medians with a percentile bootstrap
  95 %

  interval, 2,000 resamples: -4 [-5.5, -1.5], +0.5 [-1, +2.5], +1 [-1, +2.5]; none
  lies

  above 0): it learns the arm it has, from its own moves.


  **The nominal oracle servos its way there**: it plans on the intact arm''s kinematic
  model,

  moves the joints to that model''s solution, where the longer link leaves the points
  off (on

  the iiwa14, whose forearm grows by 8 cm, 10 to 11 mm and 1.6 to 1.8 degrees: DQdist
  0.014 to

  0.016, outside sigma), and from there servos on the camera''s poses: 599 of the
  600

  changed-arm targets (99.8 % [99.1, 100]) in a median 5 steps, the iiwa14''s 6 from
  the start and

  12 with the change at step 10 (the Panda''s 10: before the change its three points
  are no pose

  of the intact arm). Its one failure (the iiwa14, change at step 10) ends 1.5 mm
  and 1.7

  degrees off (DQdist 0.015). oracle-servo, the same nominal model in a servo at every
  step,

  reaches 593 of 600 (98.8 % [97.6, 99.4]); its failures are

  kmf9''s, 3 to 4 per cell (3 on the intact arm), stalled 173 to 181 mm off (DQdist
  0.09 to 0.10).


  **broyden** reaches 95.0 % [93.0, 96.5] of the changed arms'' targets (95.7 % of
  the intact

  ones). Its failures spend the budget from targets that start farther (median DQdist
  0.88 to

  1.27 against 0.68 to 0.79 for its successes), stalled at DQdist 0.29 on the changed
  Panda

  (129 to 142 mm, 32 degrees off), 0.06 to 0.17 on the iiwa14 and 0.09 on kmf9 (about
  180 mm,

  2 to 3 degrees).


  **screws** (30 targets per cell) reaches 91.1 % [86.0, 94.5] of the changed arms''
  targets

  (93.3 % intact); its failures (the iiwa14''s 6 to 7 per cell, 6 intact, one on the
  Panda

  changed at step 10, two on the Panda changed from the start) spend the budget, most
  held at

  a wrong orientation: a median 159 to 171 degrees off on the two arms changed at
  step 10 (the

  intact iiwa14''s 141), the iiwa14''s from the start 40 degrees; of the Panda''s
  two from the

  start one ends 166 degrees off, the other just outside sigma (DQdist 0.013: 6 mm,
  1.4

  degrees). **kmf-paper** reaches 37.8 % (45.6 % intact), its failures just outside
  sigma

  (DQdist 0.02 to 0.07) after a mean 86 to 94 exploration steps.


  Regenerate: `kmfbench run physics-damage` (about 6 minutes on two cores: 4,140 episodes).


  Moved since the previous run (kmf''s servo step to 0.2, was 0.15; the kmf and screws
  cells

  rerun, the others kept; kmf''s median steps, intact, lengthened at step 10, lengthened
  from

  the start): the Panda 22 as before, 20 -> 20.5 and 18.5 -> 18, the iiwa14 22 ->
  21.5, 23 as

  before and 23 -> 22, kmf9 26 and 27 as before and 28 -> 27 (no paired interval excludes
  0);

  after the change at step 10, 15 -> 14 more steps; the from-start differences -3.5
  -> -4,

  +1 -> +0.5 and +2 -> +1; 100 % in every cell as before. screws: one target of the
  Panda

  changed from the start newly missed (29 -> 28 of 30; the paired interval includes
  0), the

  changed arms 91.7 -> 91.1 %; the failures'' median orientation error 132 -> 141
  degrees on

  the intact iiwa14 and 162 -> 159 on the iiwa14 changed at step 10; every other screws

  episode reaches or fails as before, in the same steps but for one (134 -> 137).

  '
seed: 0
robots:
- panda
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
- name: kmf-paper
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
  episodes: 30
  sealed: false
- name: screws
  params:
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    delta: 0.05
    plan: true
    reidentify: 1
  episodes: 30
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
- name: intact
  chain_fractions:
  - 0.34
  - 0.67
  - 1.0
  targets:
    random:
      count: 100
      seed: 0
- name: lengthened-at-10
  chain_fractions:
  - 0.34
  - 0.67
  - 1.0
  targets:
    random:
      count: 100
      seed: 0
  change:
    step: 10
    scale:
      link_5: 1.2
    offset: {}
- name: lengthened-from-start
  chain_fractions:
  - 0.34
  - 0.67
  - 1.0
  targets:
    random:
      count: 100
      seed: 0
  change:
    step: 0
    scale:
      link_5: 1.2
    offset: {}
seeds: 1
budget: 150
sigma: 0.01
noise:
  mm: 0.0
  deg: 0.0
world:
  name: physics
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
  arm:
    values:
      panda: {}
      iiwa14:
        robots:
        - iiwa14
        tasks[1].change.scale:
          link_5_q: 1.2
        tasks[2].change.scale:
          link_5_q: 1.2
      kmf9:
        robots:
        - kmf9
reference: []
scaling: false
device: auto
dtype: float64
traces: summary
shard_size: 2500
resolved_control_points:
- task: intact
  robot: panda
  links:
  - link_2
  - link_5
  - tool
- task: lengthened-at-10
  robot: panda
  links:
  - link_2
  - link_5
  - tool
- task: lengthened-from-start
  robot: panda
  links:
  - link_2
  - link_5
  - tool
- task: intact
  robot: iiwa14
  links:
  - link_2
  - link_5
  - link_7
- task: lengthened-at-10
  robot: iiwa14
  links:
  - link_2
  - link_5
  - link_7
- task: lengthened-from-start
  robot: iiwa14
  links:
  - link_2
  - link_5
  - link_7
- task: intact
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
- task: lengthened-at-10
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
- task: lengthened-from-start
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
