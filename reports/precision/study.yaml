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

  keeps that move at full size to the end: with three points it reaches 44 % [35,
  54]

  (kmf9) and 18 % [12, 27] (panda) at sigma 0.003 and none at 0.001, since near the
  target

  the move is larger than sigma (its end effectors: 98 and 85 % at 0.003, 12 and 1
  % at

  0.001). kmf shrinks it in proportion to the distance left within DQdist 0.15 of
  the

  target: then kmf reaches 100 % [96, 100] with three points at every sigma on both
  robots

  (median 31 and 23 steps at 0.003).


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

  end effector reaches 100 % [96, 100] on kmf9 (33.5 steps; 87 % [79, 92] undamped,
  in 34)

  and 98 % [93, 99] on the Panda (32 steps; undamped the same 98 % [93, 99], in 35);
  at

  0.001, 100 % and 94 % [88, 97] (82 and 91 % undamped). kmf-undamped''s 13 failures
  on kmf9

  at 0.003 end at the budget near the target (2 to 26 mm, a median 10.5), re-exploring
  more

  (a median 18 exploration steps, against 10 in its successes);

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

  not near its start. With the end effector at 0.003, 27 of the 100 episodes escape
  (they

  alone differ from kmf-no-escape''s) and 25 of them reach the target, 20 without
  the

  escape: 98 % [93, 99] against kmf-no-escape''s 93 % [86, 97] (at 0.001, 94 against
  90 %).

  kmf-no-escape''s 7 failures end at the budget 7 to 15 mm off (the traced one with

  panda_joint6 at its lower limit); kmf''s 2 end at the budget 222 and 216 mm and
  160

  degrees off: on both, traced (seed 19 here, seed 54 at 0.03), kmf escapes panda_joint6''s

  lower limit three times (and panda_joint4''s upper once or twice) and ends with

  panda_joint6 at its upper limit. Seed 54 kmf fails so at every sigma (99 % at 0.03
  and

  0.01), where kmf-no-escape reaches it. With the Panda''s three points 7 episodes
  per sigma

  escape, all reach the target either way, and no median moves. The goal of 95 % at
  sigma

  0.003 is met with three points on both robots and with both end effectors (100 %
  [96, 100]

  each but the Panda''s end effector, 98 % [93, 99]).


  Moved since the previous run (kmf''s positions first until 0.3 m, was 0.2; the 80
  cells of

  kmf, its three variants and screws rerun): screws nothing (its rows came out the
  same).

  Median steps where the paired interval excludes 0: with the Panda''s three points
  kmf

  20 -> 17 at sigma 0.03, 22 -> 19.5 at 0.01 and 28 -> 24.5 at 0.001, kmf-no-escape
  20 -> 17

  and 22 -> 19.5 at 0.03 and 0.01, kmf-undamped 22 -> 19, 24 -> 21 and 26 -> 22 at
  0.03 to

  0.003, kmf-untapered 20 -> 17 at 0.03; on the Panda''s end effector at 0.03 kmf-untapered

  23 -> 21 and kmf-no-escape 23 -> 20; on kmf9''s end effector kmf-undamped 26 ->
  23,

  39.5 -> 34 and 44.5 -> 37 at 0.03, 0.003 and 0.001. No success rate''s paired interval

  excludes 0; of the quoted ones, on the Panda''s end effector kmf 100 -> 99 % at
  0.03 and

  0.01 and 97 -> 94 % at 0.001, kmf-no-escape 94 -> 93 % at 0.003 and 92 -> 90 % at
  0.001;

  kmf-undamped 85 -> 87 % (kmf9) and 97 -> 98 % (Panda) at 0.003, 83 -> 82 and 93
  -> 91 % at

  0.001; kmf-untapered with kmf9''s three points 34 -> 44 % at 0.003, its end effectors

  99 -> 98 and 87 -> 85 % at 0.003 and kmf9''s 8 -> 12 % at 0.001; kmf''s medians
  at 0.003 with

  three points 32 -> 31 (kmf9) and 25 -> 23 (Panda), with kmf9''s end effector 34
  -> 33.5;

  kmf-undamped''s on the Panda''s end effector at 0.003 34 -> 35.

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
    step: 0.15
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
    step: 0.15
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
    step: 0.15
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
    step: 0.15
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
device: auto
dtype: float64
traces: summary
shard_size: 2500
