name: continuum
description: 'Tendon-driven continuum robots (constant curvature, Webster and Jones
  2010; tdcr2: two segments of four tendons, tdcr3: three segments of three tendons,
  the tendons of a segment routed through the segments below it; actuators in radians
  of bend, the pull that bends one segment by 1 rad) reaching random targets (pulls
  uniform in +-70 % of their limits) from straight, with the end effector, two points
  and every segment''s end; sigma 0.03 and 0.01; 1,000 targets per cell for kmf, broyden
  and oracle-servo (kmf-paper and oracle the first 200, screws, whose inverse kinematics
  is slow here, the first 20: the same targets); budget 150. A tendon bends its segment
  and bends the next one back, the common mode of a segment''s tendons does nothing
  (a null space), and a segment bends in any direction: no joint of a chain of lower
  pairs.

  '
notes: '**kmf reaches every target of every cell where it controls every segment''s
  end**: 100 %

  [99.6, 100] of 1,000 on tdcr2 and on tdcr3 at sigma 0.03 and 0.01, in a median 12
  (tdcr2)

  and 14 (tdcr3) steps, broyden''s 12 and 14: both goals (at least 99 %, at most broyden''s

  median) are met. With two points (tdcr3: the ends of its second and third segments)
  it

  reaches 100 % too, in 14 steps. Its fused fit acts on every actuator, not on eq.
  29''s mask

  (the actuators of the point the most actuators move): a tendon of the first segment,
  pulled

  alone, bends that segment and bends the second back, moving the ends of the second
  and

  third by less than the discovery''s threshold (a quarter of the move): S says no
  point

  moves, and a masked fit could not use the first segment.


  **The end effector alone** (a redundant robot: 9 tendons, 6 bends, the common mode
  of each

  segment''s tendons a null space): kmf 99.7 % [99.1, 99.9] of tdcr3''s targets at
  sigma 0.01

  (three episodes spent the budget, 0.012 to 0.037 away) and 100 % at 0.03; broyden
  29.7 %

  [26.9, 32.6] and 60.1 % [57.0, 63.1], kmf-paper 0 % [0, 1.9] and 8.5 % [5.4, 13.2],
  every

  failure on the budget. Traced (the first three episodes at 0.01, all failures):
  broyden''s

  distance moves under 0.001 from step 25 on while, in the first, its third segment''s
  tendons

  slide along their common mode (its first success rode it up to the limit, 1.57);
  kmf-paper''s

  first is stuck at 0.129 from step 25, the other two wander. oracle and oracle-servo,
  handed

  the closed form and its autograd Jacobian, reach 100 and 99.3 %.


  **screws** (the first 20 targets of each cell) reaches them all; where its model
  of screws

  mispredicts (a tendon is no screw) it makes its moves anew (18 discovery steps for
  9

  tendons) and then hands the episode to kmf: on tdcr3''s end effector in a median
  28.5 and

  33.5 steps, where kmf alone takes 16 and 20. Its inverse kinematics on a model that

  mispredicts makes it slow here (about a second per episode).


  Regenerate: `kmfbench run continuum` (its shards'' run times sum to about 9 minutes).


  Moved since the previous run (kmf''s servo step to 0.2, was 0.15; the kmf and screws
  cells

  rerun, the others kept): kmf on tdcr3''s end effector 99.9 -> 99.7 % at sigma 0.01
  (its one

  failure now reached, three others on the budget; the paired interval includes 0)
  and 15 -> 16

  median steps at 0.03; every other success rate, interval and median steps of kmf''s
  and

  screws'' as before. Yet 1,721 of kmf''s 12,000 episodes end in another number of
  steps: 415 on

  tdcr2 (1 or 2 steps apart with two points and every segment, up to 33 with the end
  effector)

  and 1,306 on tdcr3 (870 with the end effector, up to 105 steps sooner and 97 later);
  screws 9

  of its 240, all on tdcr3''s end effector.

  '
seed: 0
robots:
- tdcr2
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
  episodes: 200
  sealed: false
- name: screws
  params:
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    delta: 0.05
    plan: true
    reidentify: 1
  episodes: 20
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
  episodes: 200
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
      count: 1000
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
  arrangement:
    path: tasks[0].chain_fractions
    values:
      end effector:
      - 1.0
      two points:
      - 0.5
      - 1.0
      every segment:
      - 0.34
      - 0.67
      - 1.0
  sigma:
    path: sigma
    values:
    - 0.03
    - 0.01
reference: []
scaling: false
device: auto
dtype: float64
traces: summary
shard_size: 2500
resolved_control_points:
- task: random-targets
  robot: tdcr2
  links:
  - seg_2
  where:
  - arrangement = end effector
- task: random-targets
  robot: tdcr2
  links:
  - seg_1
  - seg_2
  where:
  - arrangement = two points
  - arrangement = every segment
- task: random-targets
  robot: tdcr3
  links:
  - seg_3
  where:
  - arrangement = end effector
- task: random-targets
  robot: tdcr3
  links:
  - seg_2
  - seg_3
  where:
  - arrangement = two points
- task: random-targets
  robot: tdcr3
  links:
  - seg_1
  - seg_2
  - seg_3
  where:
  - arrangement = every segment
