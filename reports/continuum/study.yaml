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

  and 14 (tdcr3) steps, broyden''s 12 and 14 (the goal: at least 99 % and at most
  broyden''s

  median). With two points (tdcr3: the ends of its second and third segments) it reaches
  100

  % too, in 14 steps. Its fused fit acts on every actuator: with the mask of eq. 29
  (the

  actuators of the point the most actuators move) it reached 21.9 and 3.6 % of those
  two-point

  cells, because a tendon of the first segment, pulled alone, bends that segment and
  bends the

  second back (the bends are the least-squares solution for the pulls), so that it
  moves the

  ends of the second and third segments by a DQdist of 0.0017 per 0.05 of pull, below
  the

  discovery''s threshold (a quarter of the move, which a rigid joint''s move always
  exceeds):

  S said no point moved, and the fit could not use the first segment.


  **The end effector alone** (a redundant robot: 9 tendons, 6 bends, the common mode
  of each

  segment''s tendons a null space): kmf 99.9 % of tdcr3''s targets at sigma 0.01 (one
  episode

  spent the budget 0.135 away) and 100 % at 0.03; broyden 30 % and 60 %, kmf-paper
  0 and 8.5

  %. From the traces of the first 30 episodes of tdcr3''s end-effector cell at sigma
  0.01:

  every failed broyden episode has stopped moving by step 50 (its distance the same
  at steps

  50, 100 and 150, a median 0.04 off), none against a limit; kmf-paper''s failed episodes
  move

  on but do not close in (0.03 to 0.29 at step 150), their tendons'' common mode drifted
  up to

  the limit (1.57) in some. oracle and oracle-servo, handed the closed form and its
  autograd

  Jacobian, reach 100 and 99.3 %.


  **screws** (the first 20 targets of each cell) reaches them all; where its model
  of screws

  mispredicts (a tendon is no screw) it makes its moves anew and then hands the episode
  to

  kmf: on tdcr3''s end effector in a median 28.5 and 33.5 steps, where kmf alone takes
  15 and

  20. Its inverse kinematics on a model that mispredicts is what makes it slow here
  (about a

  second per episode).


  Regenerate: `kmfbench run continuum` (about 8 minutes on two cores with the process
  pool).

  '
seed: 0
robots:
- tdcr2
- tdcr3
controllers:
- name: kmf
  params:
    discovery: auto
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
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
    discovery: move
    step: 0.1
    interpolation: decoupled
    max_action: 0.2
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
    delta: 0.05
    step: 0.15
    max_action: 0.2
    interpolation: decoupled
    plan: true
    reidentify: 1
  episodes: 20
  sealed: false
- name: broyden
  params:
    probe: 0.02
    step: 0.15
    damping: 0.1
    max_action: 0.2
    alpha: 1.0
    interpolation: decoupled
    position_first: null
    position_patience: 4
  sealed: false
- name: oracle
  params:
    restarts: 8
    iterations: 30
    tolerance: 1.0e-06
    max_action: 0.2
    step: 0.15
    damping: 0.2
  episodes: 200
  sealed: false
- name: oracle-servo
  params:
    step: 0.15
    damping: 0.2
    max_action: 0.2
    interpolation: decoupled
    feedback: camera
    position_first: null
    position_patience: 4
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
device: auto
dtype: float64
traces: summary
shard_size: 1000
