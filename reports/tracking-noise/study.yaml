name: tracking-noise
description: 'How each controller degrades with Gaussian noise on the observed poses:
  0, 1, 3 and 10 mm per position axis, with the matching rotation noise (1 mm of translation
  and 1 mrad = 0.0573 degrees of rotation weigh the same in DQdist). kmf9, three control
  points (ends of links 3, 6 and 9), 100 random targets (joint vectors uniform in
  [-1, 1] rad), budget 150. An episode stops when the observed poses are within sigma;
  it succeeds if the true poses are.

  '
notes: '**Without noise** screws, kmf and oracle reach all 100 targets (100 % [96.3,
  100]) in a

  median 14, 23 and 5 steps, oracle-servo 99 % in 7, broyden 88 % [80.2, 93.0] in
  25,

  kmf-paper 32 % [23.7, 41.7] (median 150; 118.5 for its successes). **1 mm** changes
  little

  (screws 100 % in 17, kmf 97 % in 26, broyden 90 % in 29). **3 mm**: screws 95 %
  [88.8, 97.8]

  in 35, kmf 90 % [82.6, 94.5] in 30, broyden 85 % in 39.5, kmf-paper 4 %. **10 mm**:
  screws

  59 % [49.2, 68.1] in 70, kmf 52 % [42.3, 61.5] in 72.5, broyden 24 % [16.7, 33.2]
  (median

  150), kmf-paper 0 %, while oracle (99 %) and oracle-servo (97 %), which plan on
  the true

  model, barely move.


  **Where they fail** (results.csv''s `end`): most of screws'' and kmf''s failures
  under noise

  are stops, observed poses within sigma whose true poses are just outside (a median
  true

  DQdist of 0.033 at 10 mm; screws 26 of its 41 failures there, kmf 32 of 48); broyden''s

  mostly run out of budget (53 of 76), kmf-paper''s almost all. Under noise screws
  makes its

  moves anew (a median 18 discovery steps at 3 and 10 mm instead of 9): the noise
  makes its

  model mispredict.


  Moved since the previous run (kmf''s servo step to 0.2, was 0.15; the screws and
  kmf cells

  rerun, the others kept): kmf''s success 98 -> 97 % at 1 mm, 93 -> 90 % at 3 mm and
  59 -> 52 %

  at 10 mm, its median steps 27 -> 26 at 1 mm and 69 -> 72.5 at 10 mm (23 without
  noise and 30

  at 3 mm as before); screws 93 -> 95 % at 3 mm and 61 -> 59 % at 10 mm, in 72.5 ->
  70 steps

  there (35 at 3 mm as before; it falls back on kmf where its model mispredicts; its
  rows

  without noise and at 1 mm came out the same); the stops among the failures at 10
  mm, screws

  26 of 39 -> 26 of 41, kmf 30 of 41 -> 32 of 48. No paired interval of a difference
  excludes 0.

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
scaling: false
device: auto
dtype: float64
traces: summary
shard_size: 2500
resolved_control_points:
- task: random-targets
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
