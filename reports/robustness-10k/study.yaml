name: robustness-10k
description: 'The paper''s robustness setting at scale: kmf9 with three control points
  (the ends of links 3, 6 and 9) reaching 10,000 random targets (the poses at joint
  vectors uniform in [-1, 1] rad) within 150 steps, from home; screws (a model-learning
  planner), kmf and broyden (model-free), each of these two with and without the positions-first
  phase, and oracle (inverse kinematics with the true model, then joint-space steps).
  Success is reported with its Wilson interval; where the episodes start and where
  the failures stall are in the tables and figures.

  '
notes: '**screws plans on its screws.** screws makes the nine discovery moves, one
  joint at a time, and

  reads them as kmf9''s product of exponentials: the ordered product of powers of
  the moves''

  screw displacements is the pose of every point at any joint vector (`kmfbench/controllers/screws.py`;

  `tests/test_screws.py` checks it against pytorch-kinematics). It solves inverse
  kinematics on

  that model (the oracle''s Levenberg-Marquardt, point by point along the chain) and
  moves along

  the straight line in joint space to the solution, at most 0.2 rad per joint and
  step: all

  10,000 targets, 100 % [99.96, 100], in a median 14 steps (quartiles 14 and 14, 11
  to 15): 9

  discovery and a median 5 control steps (2 to 6), where the planning oracle, which
  has the

  model without moving, takes 5. Both goals are met: success at least 99 % (Wilson
  lower

  bound at least 98.7 %) and a median of at most 20 steps. No episode fails, so no
  failure

  traits to list. The paragraphs below measure kmf, the local models that screws falls
  back

  on where its model mispredicts: 99.88 % in 23 steps.


  **Positions first.** Each of kmf9''s segments (three joints) gives the link at its
  end the

  same rotation with the joint values (a + pi, -b, c + pi) as with (a, b, c), about
  0.2 m

  away (`tests/test_robots.py`): a second solution for the rotation, where the distance

  has a local minimum near DQdist 0.1. A controller that follows the pose distance

  downhill from the start can be led there when the rotation to make is large: without
  the

  positions-first phase (kmf-rotations-from-the-start) kmf fails 241 of the 10,000
  targets

  (97.59 % [97.27, 97.87], median 24 steps), every failure on the budget; 217 of them
  stall

  with the worst point 100 to 300 mm from its target''s position but within 10 degrees
  of its

  rotation (medians 180 mm, 1.9 degrees), as a segment in its other solution leaves
  it, and

  the traced failure (`joints.csv`) ends with its third segment there. 155 of the
  361

  targets whose worst point starts more than 165 degrees off fail, none of the 4,889
  that

  start within 90 degrees. kmf fits the translations alone, toward intermediate targets
  that

  keep the current rotations, until every point has come within 0.3 m of its target''s

  position (the positions choose the solution), then the whole pose: 12 failures,
  99.88 %

  [99.79, 99.93], in a median 23 steps [quartiles 19, 27] (medians: 9 discovery, 2

  exploration, 11 control). All 12 run out the budget, 10 stalled at DQdist 0.075
  to 0.098,

  150 to 196 mm and 1.1 to 2.5 degrees off, one at 0.125 (173 mm, 10 degrees), one
  at 1.05

  (221 mm, 126 degrees). 11 of the 12 end with a segment in its other solution (the
  third in

  10, the second in 1), the twelfth with its second and third segments in neither
  solution

  (`python benchmarks/failure_kinds.py --controllers kmf`); the traced one ends with
  its third

  segment in its other solution. 8 of the 12 start more than 165 degrees

  off, none within 90 degrees. For kmf the goal of 99 % (Wilson lower bound 98.7 %)
  is met;

  the median of 20 steps is not: kmf''s local model takes a median 11 control and
  2

  exploration steps, broyden 16 control steps, the oracle 5 steps in all. Where kmf''s
  steps

  go near the target and how well its model predicts them there: `python

  benchmarks/model_miss.py`.


  The same phase in broyden (broyden-positions-first, which also ends it on a stall
  as kmf

  does) lifts it from 90.35 % [89.76, 90.91] (965 failures) to 92.68 % [92.15, 93.17]
  (732),

  both in a median 25 steps (24 over the successes), every failure on the budget;
  732 and

  492 of the failures stall as above (100 to 300 mm, within 10 degrees), and the traced

  failure of each ends with its third segment in its other solution. Broyden fails
  even

  near starts (65 of the 4,889 within 90 degrees; 35 with the phase): the phase helps
  kmf

  more than broyden; why is not measured here. The planning oracle, which solves inverse

  kinematics before it moves, reaches every target (100 % [99.96, 100]).


  **The adaptive ridge and the action damping.** kmf''s ridge starts at 0.01 and is
  halved,

  down to 1e-4, after each control step whose displacement its local model predicted
  within

  30 % (and doubled, up to 0.01, after a miss beyond 60 %): the last steps to the
  target may

  then use the directions the neighbours span least. The action damping adds the

  actuation''s size to DQreg''s objective (0.01 relative). This study runs kmf only
  with both;

  what each is worth: `reports/kmf-ablation`.


  Moved since the previous run (kmf''s servo step to 0.2, was 0.15; the screws, kmf
  and

  kmf-rotations-from-the-start cells rerun, the broyden and oracle cells kept): kmf
  99.89 ->

  99.88 % (11 -> 12 failures: 4 targets newly missed, 3 newly reached; the paired
  interval

  of the difference includes 0), median steps 24 -> 23 (paired interval [-1, 0]),
  quartiles

  20, 28 -> 19, 27, phase medians 3 -> 2 exploration and 12 -> 11 control steps, failures

  starting within 90 degrees 2 -> 0 and beyond 165 degrees 5 -> 8;

  kmf-rotations-from-the-start 97.50 -> 97.59 % (250 -> 241 failures: 14 targets newly

  missed, 23 newly reached; the paired interval includes 0), 226 -> 217 of them stalled
  100

  to 300 mm off (median rotation 2.0 -> 1.9 degrees), failures starting beyond 165
  degrees

  157 -> 155 and within 90 degrees 2 -> 0, median steps 24 as before. screws nothing,
  every

  episode as before.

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
- name: kmf
  label: kmf-rotations-from-the-start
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
      first: null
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
- name: broyden
  label: broyden-positions-first
  params:
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    damping: 0.1
    position_first: 0.2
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
  control_points:
  - link_3
  - link_6
  - link_9
  targets:
    random:
      count: 10000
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
sweep: {}
reference: []
scaling: false
device: auto
dtype: float64
traces: summary
shard_size: 1000
resolved_control_points:
- task: random-targets
  robot: kmf9
  links:
  - link_3
  - link_6
  - link_9
