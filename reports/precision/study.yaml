name: precision
description: 'How close is close: the success radius sigma swept over 0.03, 0.01,
  0.003 and 0.001 (DQdist; about 60, 20, 6 and 2 mm, or 3.4, 1.1, 0.34 and 0.11 degrees)
  on kmf9 and panda, with the end effector alone and with three points along the chain,
  100 random targets each (the poses at joint vectors uniform in [-1, 1] rad, within
  the limits), within 150 steps from home.

  '
notes: '**screws.** screws makes the discovery moves (9 on kmf9; 7 and a retry on
  the Panda, whose

  panda_joint4 is at its limit at home), reads them as the robot''s product of exponentials,

  solves inverse kinematics on it and moves along the straight line in joint space
  to the

  solution, then takes damped least-squares steps on the model''s Jacobian if it arrived
  short:

  its model is exact, so sigma costs it no steps. kmf9: 100 % [96, 100] at every sigma
  with

  three points and with the end effector, in 14 steps; the Panda with three points
  100 %

  [96, 100] in 13. The Panda''s end effector: 99 % [95, 100] at 0.03 and 0.01 (14
  steps), 93 %

  [86, 97] at 0.003 and 87 % [79, 92] at 0.001 (15). Its failures end at the budget
  without

  new moves, so kmf never takes over: 1 to 17 mm off, but for one target missed at
  every

  sigma (105 mm); the traced ones end pressed against a joint limit (panda_joint6''s
  lower at

  0.003, panda_joint4''s upper at 0.001), where its stall test calls for no new moves.
  The goal

  of 95 % at sigma 0.003 is met on kmf9 with both arrangements and on the Panda with
  three

  points, not with its end effector. The paragraphs below measure kmf (the local models

  screws falls back on).


  **The excite move''s taper.** kmf adds a 0.02 rad move along the least explored
  actuator

  direction to every control actuation, to keep its local model excited. kmf-untapered

  keeps that move at full size to the end: with three points it reaches 36 % [27,
  46]

  (kmf9) and 14 % [9, 22] (panda) at sigma 0.003 and none at 0.001, since near the
  target

  the move is larger than sigma (its end effectors: 97 and 88 % at 0.003, 13 and 5
  % at

  0.001). kmf shrinks it in proportion to the distance left within DQdist 0.15 of
  the

  target: then kmf reaches 100 % [96, 100] with three points at every sigma on both
  robots

  (median 31 and 22 steps at 0.003).


  **The end effector alone, and the action damping.** kmf adds the size of the actuation

  its weights give to DQreg''s objective (0.01 relative to the local model''s gain
  over the

  directions that move the points, `reports/hyper-redundancy`), as damped least squares

  does with a Jacobian; kmf-undamped does not. With the end effector alone kmf makes
  no

  discovery moves: it explores along 6 orthogonal directions and again after a step
  it

  mispredicts (a median 9 exploration steps on kmf9, 10 on the Panda). At sigma 0.003
  kmf''s

  end effector reaches 100 % [96, 100] on kmf9 (33 steps; 90 % [83, 94] undamped,
  in 36)

  and 99 % [95, 100] on the Panda (31 steps; 95 % [89, 98] undamped, in 34.5); at
  0.001,

  100 % and 99 % [95, 100] (87 and 88 % undamped). kmf-undamped''s 10 failures on
  kmf9 at

  0.003 end at the budget near the target (3 to 27 mm, a median 9), re-exploring more
  (a

  median 16 exploration steps, against 10 in its successes);

  `python benchmarks/near_target_steps.py` measures how much of the actuation commanded
  near

  the target lies in the null space of the end effector''s true Jacobian, which kmf
  never

  sees.


  The posture damping (`reports/hyper-redundancy`: where the actuation takes the robot,

  measured from where it started or last escaped, damped beside its size, 0.02 times

  (m - r) / r, r = min(m, 6 n), fading within DQdist 0.15 of the target) is 0 with
  three

  points on both robots and 0.5 and 1/6 of that for kmf9''s and the Panda''s end effectors.


  **The Panda''s elbow and the limit escape.** The Panda starts at its zero configuration

  brought within the limits, panda_joint4 at -0.0698 rad, on the stretched side of
  the

  elbow''s fold: a target whose elbow is bent further than that side reaches within
  the

  limit can draw a controller that follows the distance downhill against the limit

  (`reports/panda-start`, its notes). kmf escapes such a stall: after 4 control steps

  without a 5 % gain, an actuator that a joint limit cut in the last step moves 0.8
  rad away

  from that limit (1.6 and then 3.2 rad at later escapes, three at most), and kmf
  descends

  again from there; the posture damping then holds the arm near where the escape took
  it,

  not near its start. With the end effector at 0.003, 25 of the 100 episodes escape
  (they

  alone differ from kmf-no-escape''s) and 24 of them reach the target, 17 without
  the

  escape: 99 % [95, 100] against kmf-no-escape''s 92 % [85, 96] (at 0.001, 99 against
  91 %).

  kmf-no-escape''s 8 failures end at the budget 7 to 29 mm off (the traced one with

  panda_joint4 at its upper limit); kmf''s one (seed 72, at 0.003 and at 0.001) ends
  at the

  budget 165 mm and 113 degrees off: traced, kmf escapes panda_joint6''s lower limit
  three

  times and ends with panda_joint6 at its upper limit, on a target kmf-no-escape reaches.
  At

  0.03 and 0.01 kmf reaches every target; kmf-no-escape misses one at 0.01 (seed 54,
  29 mm

  off at the budget, as at 0.003 and 0.001), which kmf reaches with the escape. With
  the

  Panda''s three points 6 to 8 episodes per sigma escape, all reach the target either
  way,

  and no median moves. The goal of 95 % at sigma 0.003 is met with three points on
  both

  robots and with both end effectors (100 % [96, 100] each but the Panda''s end effector,

  99 % [95, 100]).


  Moved since the previous run (kmf''s servo step to 0.2, was 0.15; the 80 cells of
  kmf, its

  three variants and screws rerun, the broyden and oracle cells kept): screws nothing,
  every

  episode as before. No median steps'' paired interval excludes 0; of the success
  rates only

  kmf-untapered''s on the Panda''s end effector at 0.001 does, 1 -> 5 %. Of the quoted

  numbers: on the Panda''s end effector kmf 99 -> 100 % at 0.03 and 0.01 (seed 54
  newly

  reached), 98 -> 99 % at 0.003 (seeds 19 and 54 newly reached, seed 72 newly missed)
  and

  94 -> 99 % at 0.001 (6 newly reached, seed 72 newly missed), the escaping episodes
  at

  0.003 27 -> 25; kmf-no-escape 100 -> 99 % at 0.01, 93 -> 92 % at 0.003 (7 -> 8 failures,

  7 to 15 -> 7 to 29 mm off) and 90 -> 91 % at 0.001; kmf-undamped 87 -> 90 % (kmf9)
  and

  98 -> 95 % (Panda) at 0.003, 82 -> 87 and 91 -> 88 % at 0.001, its failures on kmf9
  at

  0.003 13 -> 10; kmf-untapered with three points 44 -> 36 % (kmf9) and 18 -> 14 %
  (Panda)

  at 0.003, its end effectors 98 -> 97 and 85 -> 88 % at 0.003 and kmf9''s 12 -> 13
  % at

  0.001; kmf''s medians at 0.003 with the Panda''s three points 23 -> 22, with the
  end

  effectors 33.5 -> 33 (kmf9) and 32 -> 31 (Panda); kmf-undamped''s at 0.003 34 ->
  36 (kmf9)

  and 35 -> 34.5 (Panda); the escaping episodes with the Panda''s three points 7 ->
  6 to 8

  per sigma.

  '
seed: 0
robots:
- kmf9
- panda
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
- name: kmf
  label: kmf-untapered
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
      excite_taper: null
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
- name: kmf
  label: kmf-undamped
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
      action: 0.0
      scale: rank
      posture: 0.02
      posture_taper: 0.15
    escape:
      distance: 0.8
  sealed: false
- name: kmf
  label: kmf-no-escape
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
tasks:
- name: random-targets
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
  sigma:
    path: sigma
    values:
    - 0.03
    - 0.01
    - 0.003
    - 0.001
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee:
      - 1.0
      3-points:
      - 0.34
      - 0.67
      - 1.0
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
