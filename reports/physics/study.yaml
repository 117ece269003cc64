name: physics
description: 'Arms in MuJoCo (the physics world): gravity, position servos of finite
  gain (kp 2000 N m/rad, kv 200), armature, and a payload of 0, 1 or 3 kg at the end
  link, or 3 kg picked up after 10 steps; a command moves the servos'' setpoints and
  the arm settles below them. The Panda (link masses from franka_description, the
  identified parameters of Gaz et al., RA-L 2019), the iiwa14 (Drake''s model) and
  kmf9 (no masses in its URDF: the stated rod default, 2 kg/m), with the end effector
  and three points along the chain; 200 random targets per cell (joints uniform in
  +-1 rad within the limits), sigma 0.03 and 0.01, budget 150. The references plan
  on the kinematic model (nominal: no gravity, no payload).

  '
notes: '**kmf reaches 99 to 100 % of the targets of every cell at sigma 0.01** (about
  2 cm or 1.1

  degrees; the goal: at least 95 %), 4,795 of 4,800 in all, and every one at sigma
  0.03: on the

  Panda, the iiwa14 and kmf9, with the end effector and with three points, with no
  payload, 1 and

  3 kg and 3 kg picked up after 10 steps. The lowest cell is the Panda''s end effector
  with 1 kg,

  198 of 200 (99.0 % [96.4, 99.7]). Its five failures (Panda end effector: two with
  1 kg, target

  140 with 3 kg and with 3 kg picked up; kmf9 with 3 kg) all spend the budget after
  20 to 56

  exploration steps (the mean over its successes: 5.6); two end just outside sigma
  (DQdist 0.014

  and 0.010, 28 and 20 mm off), the Panda''s target 140 with 3 kg 225 and 242 mm and
  144 to 168

  degrees off, held at a wrong orientation; their targets start farther (median DQdist
  0.79

  against 0.71).


  **Steps against broyden''s**: with the end effector kmf''s median (over every episode,
  a failure

  at the budget) is at most broyden''s in every cell at sigma 0.01 (Panda 26 against
  38 to 42,

  iiwa14 30.5 to 32 against 36 to 38.5, kmf9 29.5 to 31 against 31 to 33), with three
  points on

  kmf9 too (29 and 29), but not on the Panda (22.5 to 23 against 19) and the iiwa14
  (23.5 to 24

  against 20): there the goal of at most broyden''s median is not met. Both make the
  same discovery

  moves (a median 7 to 9); after them kmf explores 1 to 3 steps more and its local
  model takes 2

  more control steps than broyden''s rank-one updates (the medians of the phases at
  sigma 0.03:

  Panda 8 + 1 + 11 against 8 + 0 + 9). Most of those steps come from one of kmf''s
  values, chosen

  on kmf9 alone (`reports/kmf-ablation`): positions first until every point is within
  0.2 m of its

  target''s position. Measured one value at a time with `python benchmarks/kmf_candidates.py`

  (`benchmarks/results/kmf-candidates-single-cpu.json` and `kmf-candidates-physics-all-cpu.json`;

  their kmf and broyden episodes are this report''s): with `positions: {first: 0.3}`
  kmf''s median

  is at most broyden''s in 23 of the 24 cells at sigma 0.01 (three points: the Panda
  18 to 19

  against 19, the iiwa14 20 against 20, and 21 against 20 with 3 kg picked up), and
  it reaches

  4,790 of the 4,800 targets (the Panda''s end effector 98 and 99 % with 1 kg and
  none, against 99

  and 100 %, the iiwa14''s three points 99.5 % with 1 kg). No value from 0.3 to 0.4
  meets all 24:

  with three points and 3 kg picked up at step 10, just after the discovery moves,
  an arm stays

  above broyden''s (0.35: the Panda 20 against 19 and the iiwa14 20.5 against 20;
  0.4: the

  Panda 20 against 19, 4,793 targets reached). The step of 0.2 or a re-exploration
  threshold of

  0.1 alone leave the three-point medians above broyden''s (the Panda 21.5 to 22,
  the iiwa14 23 to

  24, no payload and 3 kg). On the benchmark''s other worlds (the kinematic arms,
  an unbundled DH

  arm, the robustness setting, the snakes, sigma 0.003, the continuum robots, four
  nuisances)

  positions first to 0.3 takes no more steps in any cell, fewer in 21 of 27, and loses
  one target

  of 150 in two end-effector cells (the kinematic Panda''s and the unbundled arm''s);
  with three

  points on the kinematic Panda and iiwa14 its median (21 and 22) stays above broyden''s
  (19 and

  19.5). The earlier candidates (`benchmarks/results/kmf-candidates-cpu.json`): with
  `positions:

  {first: 0.4}` and `step: 0.2` the Panda''s end effector falls to 98 %, and a re-exploration

  threshold of 0.1 as well takes snake50''s three points from 96 to 93 %

  (`reports/hyper-redundancy`''s targets). The preset is unchanged. broyden reaches
  84.5 % [83.5,

  85.5] at sigma 0.01 (89.7 % at 0.03), 63 to 64.5 % of the Panda''s end-effector
  targets with

  every payload; its 742 failures spend the budget a median 56 mm and 2.8 degrees
  off (DQdist

  0.056), from targets that start farther (median DQdist 0.80 against 0.69 for its
  successes).


  **The nominal references do not fall**: oracle plans on the kinematic model (no
  gravity, no

  payload) and reaches all 4,800 targets at each sigma (100 % [99.9, 100]) in a median
  5 steps

  (6 in one cell): on its way to where the nominal model puts the target it commands
  the

  joints'' remaining gap to that solution at each step (the setpoints step past it
  by the sag)

  and ends a median 0.6 mm off; the sag under 2000 N m/rad servos (a few millimetres
  to

  centimetres) is within those steps'' reach, and the nominal model''s error costs
  steps, not

  targets. oracle-servo reaches 99.2 % [98.9, 99.4] at sigma 0.01 (40 failures, half
  of them with

  three points on kmf9, starting far: median DQdist 1.35 against 0.70, ending 92 mm
  off).


  **screws** reaches 95.2 % [94.6, 95.8] at sigma 0.01 (95.6 % at 0.03) in a median
  15 steps.

  224 of its 229 failures at sigma 0.01 are with three points: the iiwa14''s 144 of
  800 (79 to 84 %

  per cell), the Panda''s 41 and kmf9''s 39; after its moves and plans they spend
  the budget a

  median 49 mm and 129 degrees off: held at an orientation far from the target''s.
  With the end

  effector two targets fail: the Panda''s target 63 with 1 kg, 3 kg and 3 kg picked
  up (105 to 129

  mm and 39 to 51 degrees off; reached with no payload) and kmf9''s target 138 with
  no payload and

  with 3 kg picked up (111 mm and 14 degrees off; reached with 1 and 3 kg). **kmf-paper**
  (the

  paper as printed) reaches 31.5 % [30.2, 32.9] at sigma 0.01 (65.4 % at 0.03), from
  3.5 to 4 % of

  kmf9''s three-point targets to 54 % in its best cell (the iiwa14''s three points
  with 3 kg); its

  failures spend the budget just outside sigma (median DQdist 0.036) after a mean
  58 exploration

  steps.


  kmf9''s URDF has no masses: it got the stated rod default (2 kg/m, radius 0.03 m)
  on every

  link; the Panda''s masses are franka_description''s (Gaz et al., RA-L 2019), the
  iiwa14''s Drake''s.


  Regenerate: `kmfbench run physics` (61 minutes on two cores: 57,600 episodes).


  Moved since the previous run: kmf-paper and screws ran on all 200 targets per cell
  (the first

  30 before), 16,320 episodes more. Each of the previous run''s 41,280 episodes came
  out again with

  the same steps, success and end; in 13 of kmf-paper''s a final rotation error moved
  by one unit

  in its last place (a place-in-batch seam of torch''s vectorised atan2: docs/studies.md).
  screws at sigma

  0.01 went from 94.6 % [92.7, 96.0] to 95.2 % [94.6, 95.8], kmf-paper from 33.1 %
  [29.7, 36.6] to

  31.5 % [30.2, 32.9].

  '
seed: 0
robots:
- panda
- iiwa14
- kmf9
controllers:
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
- name: screws
  params:
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    delta: 0.05
    plan: true
    reidentify: 1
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
  targets:
    random:
      count: 200
      seed: 0
seeds: 1
budget: 150
sigma: 0.03
noise:
  mm: 0.0
  deg: 0.0
world:
  name: physics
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
  arrangement:
    path: tasks[0].chain_fractions
    values:
      end effector:
      - 1.0
      three points:
      - 0.34
      - 0.67
      - 1.0
  payload:
    values:
      0 kg: {}
      1 kg:
        world.payload: 1.0
      3 kg:
        world.payload: 3.0
      3 kg picked up at step 10:
        world.pickup:
          step: 10
          payload: 3.0
reference: []
device: auto
dtype: float64
traces: summary
shard_size: 2500
