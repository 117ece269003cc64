name: precision
description: 'How close is close: the success radius sigma swept over 0.03, 0.01,
  0.003 and 0.001 (DQdist; about 60, 20, 6 and 2 mm, or 3.4, 1.1, 0.34 and 0.11 degrees)
  on kmf9 and panda, with the end effector alone and with three points along the chain,
  100 random targets each (the poses at joint vectors uniform in [-1, 1] rad, within
  the limits), within 150 steps from home.

  '
notes: '**The excite move''s taper.** kmf adds a 0.02 rad move along the least explored
  actuator

  direction to every control actuation, to keep its local model excited. kmf-untapered

  keeps that move at full size to the end: with three points it reaches 27 % [19,
  36]

  (kmf9) and 13 % [8, 21] (panda) at sigma 0.003 and none at 0.001, since near the
  target

  the move is larger than sigma. The default shrinks it in proportion to the distance
  left

  within DQdist 0.15 of the target: then kmf reaches 100 % [96, 100] with three points
  at

  every sigma on both robots (median 31 and 25.5 steps at 0.003). With the end effector

  alone it reaches 90 % [83, 94] (kmf9) and 92 % [85, 96] (panda) at 0.003; its failures

  there use up the budget, the Panda''s 7 of 8 close to the target (final DQdist 0.005
  to

  0.014, 7 to 22 mm). Each of those 8 ends with a joint at its limit (within 0.002
  rad, in

  a one-off rerun of the episodes): kmf knows no joint limits, and its local model,
  fitted

  to moves that the limit cut short, does not lead the joint off it. kmf9''s limits
  (+-pi)

  are not reached there. With the end effector alone the untapered move does better
  on kmf9

  (95 % [89, 98] at 0.003, in a median 58.5 steps against 37.5), not on the Panda
  (77 %).

  The goal of 95 % at sigma 0.003 is met with three points on both robots, not with
  the

  end effector alone. On 200 other targets of kmf9 (one-off runs) its end effector
  reached

  90.5 % at 0.003 with the adaptive ridge and 79 % with the fixed ridge of 0.01.


  **What the failures near the target do.** `python benchmarks/near_target_steps.py`

  measures kmf''s control steps that start within DQdist 0.03 of the target against
  the

  true kinematics, which kmf never sees. In the failed episodes the actuation kmf
  commands

  lies almost wholly in the null space of the end effector''s true Jacobian (a median
  part

  of 0.94 on kmf9, 0.99 on the Panda), against 0.60 and 0.43 in the successful ones
  (a

  direction drawn at random: 0.58 and 0.38), and 61 % (kmf9) and 50 % (Panda) of those

  steps take the end effector farther from its target (14 % and 20 % in the successful

  ones). kmf''s local model, fitted to its recent moves, predicts that joint motions
  which

  barely move the end effector will carry it to the target: it moves the arm along
  its

  self-motion, which on the Panda runs a joint into its limit. On the failing steps
  the

  observed displacement is a small part of the predicted one. Re-exploring after such
  a

  step (a one-off variant: the prediction missed by more than 0.8 of its size) raised

  kmf9''s end effector at 0.003 from 90 % to 98 % on these targets, but only from
  90.5 %

  to 92.5 % on 200 other targets (the Panda: 94 % to 93.5 %), so it is not the default.

  '
seed: 0
robots:
- kmf9
- panda
controllers:
- name: kmf
  params:
    k: 4
    k_over_actuators: 3
    combine: fused
    delta: 0.05
    explore_steps: 0
    reexplore_steps: 1
    reexplore_threshold: 0.05
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    neighbours: recent
    kernel: null
    exploration: orthogonal
    dither: 0.0
    excite: 0.02
    excite_taper: 0.15
    min_observations: 1
    position_first: 0.2
    position_ridge: 1.0
    discovery: move
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    ridge_min: 0.0001
    ridge_good: 0.3
    ridge_bad: 0.6
    fused_loss: squares
    lbfgs_iters: 5
    lbfgs_tol: 1.0e-10
    proximal: 3.0
    action_damping: 0.01
    solver: batched
- name: kmf
  label: kmf-untapered
  params:
    k: 4
    k_over_actuators: 3
    combine: fused
    delta: 0.05
    explore_steps: 0
    reexplore_steps: 1
    reexplore_threshold: 0.05
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    neighbours: recent
    kernel: null
    exploration: orthogonal
    dither: 0.0
    excite: 0.02
    excite_taper: null
    min_observations: 1
    position_first: 0.2
    position_ridge: 1.0
    discovery: move
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    ridge_min: 0.0001
    ridge_good: 0.3
    ridge_bad: 0.6
    fused_loss: squares
    lbfgs_iters: 5
    lbfgs_tol: 1.0e-10
    proximal: 3.0
    action_damping: 0.01
    solver: batched
- name: kmf
  label: kmf-undamped
  params:
    k: 4
    k_over_actuators: 3
    combine: fused
    delta: 0.05
    explore_steps: 0
    reexplore_steps: 1
    reexplore_threshold: 0.05
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    neighbours: recent
    kernel: null
    exploration: orthogonal
    dither: 0.0
    excite: 0.02
    excite_taper: 0.15
    min_observations: 1
    position_first: 0.2
    position_ridge: 1.0
    discovery: move
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    ridge_min: 0.0001
    ridge_good: 0.3
    ridge_bad: 0.6
    fused_loss: squares
    lbfgs_iters: 5
    lbfgs_tol: 1.0e-10
    proximal: 3.0
    action_damping: 0.0
    solver: batched
- name: broyden
  params:
    probe: 0.02
    step: 0.15
    damping: 0.1
    max_action: 0.2
    alpha: 1.0
    interpolation: decoupled
    position_first: null
- name: oracle
  params:
    restarts: 8
    iterations: 30
    tolerance: 1.0e-06
    max_action: 0.2
    step: 0.15
    damping: 0.2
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
shard_size: 1000
