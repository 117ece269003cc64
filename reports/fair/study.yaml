name: fair
description: 'The fair comparison in three worlds: kmf, broyden and kmf-paper, each
  tuned by `kmfbench tune` with the same budget (40 trials of Optuna''s seeded TPE
  sampler for every controller, each trial the same episodes: kmf9, the Panda and
  tdcr2, end effector and three points, 8 random targets each, seed 1) in two ways:
  one parameter set for every world (tuned on the union of the three worlds'' tuning
  cells, `kmfbench tune fair`) and a set per world (`kmfbench tune fair --per world`,
  40 trials in each world). Then run on the test split: the tuning robots and two
  held out, iiwa14 (a rigid chain) and tdcr3 (a continuum robot), with other targets
  and streams (seed 2), 50 per cell, in the kinematic world, the nuisances world (every
  nuisance at its middle level at once: a 10 % gain error, 0.005 of backlash, the
  actuators shuffled, a camera frame drawn per episode, 1 mm of tracking noise) and
  the physics world (MuJoCo arms on kp 2000 servos under gravity; the continuum robots
  as loaded elastic rods). Beside the tuned rows each controller''s untuned preset,
  and the references oracle and oracle-servo (untuned: they have the model, the true
  one in the kinematic and nuisances worlds and the nominal kinematics in physics).
  Sigma 0.03, budget 150; the tuned parameters are kmfbench/data/tuned/fair.yaml and
  fair-per-world.yaml (docs/tuning.md).

  '
notes: '**Tuned with equal budgets, measured on held-out robots and targets** (the
  test split: other

  targets and streams, seed 2; iiwa14 and tdcr3 never seen by a tune). Held-out robots,
  end

  effector and three points together, 200 episodes per world: success with its Wilson
  95 %

  interval, median steps over all episodes (a failure counting 150):


  | controller | kinematic | nuisances | physics |

  |---|---|---|---|

  | kmf, one set for every world | 100 % [98.1, 100], 17 | 98.0 % [95.0, 99.2], 17
  | 100 % [98.1, 100], 17 |

  | kmf, a set per world | 100 % [98.1, 100], 17 | 98.5 % [95.7, 99.5], 17 | 100 %
  [98.1, 100], 16.5 |

  | kmf, preset | 100 % [98.1, 100], 16.5 | 97.0 % [93.6, 98.6], 18 | 100 % [98.1,
  100], 16.5 |

  | broyden, one set | 90.0 % [85.1, 93.4], 17 | 97.5 % [94.3, 98.9], 17 | 88.0 %
  [82.8, 91.8], 17 |

  | broyden, per world | 90.5 % [85.6, 93.8], 22 | 96.5 % [93.0, 98.3], 17.5 | 88.5
  % [83.3, 92.2], 16 |

  | broyden, preset | 90.5 % [85.6, 93.8], 17 | 94.5 % [90.4, 96.9], 18 | 91.0 % [86.2,
  94.2], 17 |

  | kmf-paper, one set | 57.5 % [50.6, 64.1], 99 | 70.5 % [63.8, 76.4], 65 | 59.0
  % [52.1, 65.6], 95.5 |

  | kmf-paper, per world | 62.0 % [55.1, 68.4], 78.5 | 71.5 % [64.9, 77.3], 69 | 59.5
  % [52.6, 66.1], 89 |

  | kmf-paper, preset | 60.0 % [53.1, 66.5], 98.5 | 70.0 % [63.3, 75.9], 84.5 | 58.5
  % [51.6, 65.1], 96 |

  | oracle (the model) | 100 %, 5 | 100 %, 5 | 100 %, 5 |

  | oracle-servo (the model) | 100 %, 6 | 99.5 %, 6 | 100 %, 6 |


  What 40 trials bought on the tuning split (its objective, the preset''s first):
  one set for

  every world (144 episodes a trial): kmf 18.28 -> 17.19, broyden 44.60 -> 36.05,
  kmf-paper

  169.06 -> 147.09; a set per world (48 episodes a trial; kinematic / nuisances /
  physics): kmf

  17.65 -> 16.67 / 19.46 -> 17.35 / 17.73 -> 16.60, broyden 47.02 -> 32.19 / 43.54
  -> 31.40 /

  43.25 -> 36.42, kmf-paper 172.71 -> 139.33 / 180.21 -> 164.58 / 154.27 -> 125.23.
  Little of it

  carries to the held-out robots: each tuned row''s success lies inside its preset''s
  interval but

  broyden''s one set in the nuisances world (97.5 against 94.5 % [90.4, 96.9]).

  kmf''s preset was already tuned on the bundled studies; broyden''s gain on its split
  does not

  carry over (physics: 88.0 % tuned against 91.0 % for its preset); kmf-paper''s shows
  as fewer

  steps (78.5 against 98.5 held out, kinematic, per world), not as more targets. **A
  set per world

  is worth no more than one set for every world** for any of the three: one tune on
  the union

  of the worlds is what a controller costs to set up here.


  Tuned as much as kmf, broyden stays 9.5 to 12 points below it on the held-out robots
  in the

  kinematic and physics worlds; in the nuisances world the two meet (98.0 against
  97.5 %). Over

  the 30 cells (all robots), the IQM of the steps (failures at the budget) is 17.3
  [17.0, 17.6]

  for kmf with one set against 18.2 [17.7, 18.8] for broyden with one set, and the
  probability

  that kmf needs fewer steps 0.57 [0.56, 0.58] (the Aggregate statistics). broyden''s
  failures

  are three quarters end-effector cells (255 of 338; 7 to 9 actuators for 6 dimensions),
  each run

  to the budget stalled at a DQdist of 0.06 to 0.16 (Where the failures are); kmf-paper
  fails

  half its end-effector episodes and 29 % of its three-point ones.


  Not here: screws. Its trials took 145 s (the nuisances world, 48 episodes) and 244
  s (the

  union, 144 episodes) against kmf''s 5.5 and 15 s, forty per world beyond this study''s
  compute;

  its 40-trial kinematic tune found 10.77 against its preset''s 15.31 (the kinematic-only
  run of

  this protocol, an earlier version of this study, had it at 100 % on the held-out
  robots).


  Regenerate: `kmfbench tune fair --trials 40` and `kmfbench tune fair --trials 40
  --per world`

  (the two in parallel, about 70 minutes on 2 cores), their tuned.yaml copied to

  kmfbench/data/tuned/fair.yaml and fair-per-world.yaml, then `kmfbench run fair`
  (16,500

  episodes, about 8 minutes).

  '
seed: 2
robots:
- kmf9
- panda
- tdcr2
- iiwa14
- tdcr3
controllers:
- name: kmf
  label: kmf-tuned
  params:
    step: 0.22034565166457726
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
      proximal: 1.1898820033170547
      ridge: 0.01
      ridge_min: 0.0001
      ridge_good: 0.3
      ridge_bad: 0.6
    explore:
      delta: 0.10036287353896495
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
      action: 0.020049571545648202
      scale: rank
      posture: 0.0033902352820465603
      posture_taper: 0.15
    escape:
      distance: 0.8
  sealed: false
  tuned: fair
- name: broyden
  label: broyden-tuned
  params:
    step: 0.3680196200665664
    interpolation: decoupled
    max_action: 0.2
    damping: 0.0926232445180097
    position_first: null
    position_patience: 4
    probe: 0.09293517588961571
    alpha: 0.9057250094478239
  sealed: false
  tuned: fair
- name: kmf-paper
  label: kmf-paper-tuned
  params:
    step: 0.2980320682278205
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
      delta: 0.026871388717614558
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
  tuned: fair
- name: kmf
  label: kmf-per-world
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
  tuned: fair-per-world
- name: broyden
  label: broyden-per-world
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
  tuned: fair-per-world
- name: kmf-paper
  label: kmf-paper-per-world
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
  tuned: fair-per-world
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
      count: 50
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
  world:
    values:
      kinematic:
        model: true
      nuisances:
        model: true
        actuation.gain_error: 0.1
        actuation.backlash: 0.005
        actuators: shuffled
        camera: random
        noise.mm: 1.0
      physics:
        world:
          name: physics
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee:
      - 1.0
      3-points:
      - 0.34
      - 0.67
      - 1.0
split:
  tune:
    robots:
    - kmf9
    - panda
    - tdcr2
    seed: 1
    count: 8
  test:
    robots:
    - kmf9
    - panda
    - tdcr2
    - iiwa14
    - tdcr3
    seed: 2
    count: 50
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
- task: random-targets
  robot: tdcr2
  links:
  - seg_2
  where:
  - arrangement = ee
- task: random-targets
  robot: tdcr2
  links:
  - seg_1
  - seg_2
  where:
  - arrangement = 3-points
- task: random-targets
  robot: iiwa14
  links:
  - link_7
  where:
  - arrangement = ee
- task: random-targets
  robot: iiwa14
  links:
  - link_2
  - link_5
  - link_7
  where:
  - arrangement = 3-points
- task: random-targets
  robot: tdcr3
  links:
  - seg_3
  where:
  - arrangement = ee
- task: random-targets
  robot: tdcr3
  links:
  - seg_1
  - seg_2
  - seg_3
  where:
  - arrangement = 3-points
