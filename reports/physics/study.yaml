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
notes: '**kmf reaches 99.5 to 100 % of the targets of every cell at sigma 0.01** (about
  2 cm or 1.1

  degrees; the goal: at least 95 %), 4,792 of 4,800 in all (99.8 % [99.7, 99.9]),
  and 4,798 of

  4,800 at sigma 0.03: on the Panda, the iiwa14 and kmf9, with the end effector and
  with three

  points, with no payload, 1 and 3 kg and 3 kg picked up after 10 steps. The lowest
  cells hold

  199 of 200 (99.5 % [97.2, 99.9]). Four of kmf''s eight failures at sigma 0.01 are
  the Panda''s

  end effector, three the iiwa14''s three points'' target 40; all eight spend the
  budget after 13

  to 63 exploration steps (the mean over its successes: 5.8). Four end just outside
  sigma (DQdist

  0.012 to 0.044, 6 to 23 mm off: the Panda''s target 126 with no payload and its
  target 109 with

  3 kg picked up, kmf9''s target 109 with 1 kg, the iiwa14''s three points'' target
  40 with no

  payload); four are held at a wrong orientation, 35 to 259 mm and 33 to 164 degrees
  off (the

  Panda''s target 140 with 1 and 3 kg, the iiwa14''s target 40 with 3 kg and with
  3 kg picked up;

  the last two fail so at sigma 0.03 too). Their targets start farther than the successes''

  (median DQdist 0.94 against 0.71).


  **Steps against broyden''s**: kmf''s median (over every episode, a failure at the
  budget) is at

  most broyden''s in all 24 cells at sigma 0.01: with the end effector on the Panda
  (24 to 25

  against 38 to 42), the iiwa14 (28.5 to 30 against 36 to 38.5) and kmf9 (29 against
  31 to 33),

  with three points on kmf9 (27 to 28 against 29), the Panda (18 to 19 against 19)
  and the

  iiwa14 (20 against 20 with every payload). The three-point cells of the iiwa14 are
  ties:

  paired on the same 200 targets, kmf''s median minus broyden''s is 0 with intervals
  from [-1, +2]

  to [-1.5, +2] (2,000 resamples of the pairs); kmf''s mean is the lower (22.0 to
  22.4 against

  24.5 to 26.3 steps), and it takes more steps than broyden on 95 to 98 of the 200
  targets and

  fewer on 86 to 89: both make the same 7 discovery moves; then kmf explores a median
  1 step

  after a prediction that missed (broyden never explores) and takes 12 control steps
  against

  broyden''s 13 (medians at sigma 0.01). The pickup costs kmf little: against 3 kg
  from the

  start, on the same targets, it takes a mean 0.4 steps more (60 targets more, 45
  fewer, 95 the

  same). broyden''s servo step is its preset''s 0.15, not tuned here: this study''s
  cells run with

  broyden at `params: {step: 0.2}` (not committed) give 19 to 19.5 in those four cells,
  half a

  step to a step below kmf''s, with the same success there within one target (84.5
  % over all

  24 cells, as at 0.15).


  kmf''s preset came to this by measurement on every world, one value at a time

  (`python benchmarks/kmf_candidates.py`): positions first until 0.3 m instead of
  0.2

  (`benchmarks/results/kmf-candidates-single-cpu.json` and `kmf-candidates-physics-all-cpu.json`,

  made with 0.2) brought the cells at most broyden''s from 16 to 23; with it, re-exploration
  off

  or at a threshold of 0.1 left the iiwa14''s three points with 3 kg picked up at
  21 against 20

  (`kmf-candidates-reexplore-cpu.json`); a servo step of 0.2 instead of 0.15

  (`kmf-candidates-step-cpu.json`, made with 0.15) met the last cell and took as many
  steps or

  fewer in 33 of its 35 cells (one more in the snake20''s three points and here in
  the iiwa14''s

  end effector with no payload), with one target fewer in 7 cells and more in 3. broyden

  reaches 84.5 % [83.5, 85.5] at sigma 0.01 (89.7 % at 0.03), 63 to 64.5 % of the
  Panda''s

  end-effector targets with every payload; its 742 failures spend the budget a median
  56 mm and

  2.8 degrees off (DQdist 0.056), from targets that start farther (median DQdist 0.80
  against

  0.69 for its successes).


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

  223 of its 228 failures at sigma 0.01 are with three points: the iiwa14''s 143 of
  800 (79 to 84 %

  per cell), the Panda''s 41 and kmf9''s 39; after its moves and plans they spend
  the budget a

  median 49 mm and 130 degrees off: held at an orientation far from the target''s.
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


  Regenerate: `kmfbench run physics` (62 minutes on two cores: 57,600 episodes).


  Moved since the previous run: kmf''s servo step to 0.2 (was 0.15); the kmf and screws
  cells were

  rerun, the others kept (their parameters did not change). kmf at sigma 0.01: 4,790
  -> 4,792

  targets (99.8 %, [99.6, 99.9] -> [99.7, 99.9]), median steps of its successes 25
  as before; at

  0.03 4,798 as before; per cell (median steps over every episode, sigma 0.01) three
  points on

  the iiwa14 20 to 21 -> 20 (with 3 kg picked up 21 -> 20), on kmf9 28 to 29 -> 27
  to 28, on the

  Panda 18 to 19 as before; the end effector on the Panda 24 to 25 as before, on the
  iiwa14 28 to

  29 -> 28.5 to 30, on kmf9 27 to 29 -> 29 (with 3 kg 27 -> 29); cells at most broyden''s
  median

  23 -> 24 of 24; the lowest cell 98.0 -> 99.5 % (the Panda''s end effector with 1
  kg: 196 -> 199

  of 200). The iiwa14''s three points now miss target 40 with no payload, 3 kg and
  3 kg picked up

  (199 of 200 each) and reach target 60 with 1 kg (200). screws: 4,571 -> 4,572 at
  sigma 0.01

  (103 of its 9,600 episodes moved: those its kmf fallback finishes).

  '
seed: 0
robots:
- panda
- iiwa14
- kmf9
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
scaling: false
device: auto
dtype: float64
traces: summary
shard_size: 2500
resolved_control_points:
- task: random-targets
  robot: panda
  links:
  - tool
  where:
  - arrangement = end effector
- task: random-targets
  robot: panda
  links:
  - link_2
  - link_5
  - tool
  where:
  - arrangement = three points
- task: random-targets
  robot: iiwa14
  links:
  - link_7
  where:
  - arrangement = end effector
- task: random-targets
  robot: iiwa14
  links:
  - link_2
  - link_5
  - link_7
  where:
  - arrangement = three points
- task: random-targets
  robot: kmf9
  links:
  - link_9
  where:
  - arrangement = end effector
- task: random-targets
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
  where:
  - arrangement = three points
