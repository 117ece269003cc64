name: fair
description: 'The fair comparison in the kinematic world: kmf, broyden, screws and
  kmf-paper, each tuned by `kmfbench tune fair` with the same budget (the same number
  of trials of Optuna''s seeded TPE sampler, each trial the same 120 episodes: kmf9,
  the Panda and tdcr2, end effector and three points, 20 random targets each, seed
  1), then run on the test split: the tuning robots and two held out, iiwa14 (a rigid
  chain) and tdcr3 (a continuum robot), with other targets and streams (seed 2), 100
  per cell. Beside each tuned controller its untuned preset, and the references oracle
  and oracle-servo (untuned: they have the true model). Sigma 0.03, budget 150; the
  tuned parameters are kmfbench/data/tuned/fair.yaml (docs/tuning.md).

  '
notes: '**Tuned with equal budgets, measured on held-out robots and targets** (the
  test split: other

  targets and streams, seed 2; iiwa14 and tdcr3 never seen by the tune). Success with
  its Wilson

  95 % interval, median steps over all episodes (a failure counting 150):


  | controller | tuning robots, new targets | held-out robots (iiwa14, tdcr3) |

  |---|---|---|

  | kmf, tuned | 99.8 % [99.1, 100], 16 | 100 % [99.0, 100], 17 |

  | kmf, preset | 100 % [99.4, 100], 17 | 100 % [99.0, 100], 17 |

  | broyden, tuned | 92.8 % [90.5, 94.6], 17 | 85.0 % [81.2, 88.2], 17 |

  | broyden, preset | 92.7 % [90.3, 94.5], 17 | 88.2 % [84.7, 91.0], 18 |

  | screws, tuned | 100 % [99.4, 100], 11 | 100 % [99.0, 100], 11 |

  | screws, preset | 100 % [99.4, 100], 14 | 100 % [99.0, 100], 14 |

  | kmf-paper, tuned | 64.3 % [60.4, 68.1], 76.5 | 63.5 % [58.7, 68.1], 75.5 |

  | kmf-paper, preset | 61.5 % [57.5, 65.3], 96 | 60.0 % [55.1, 64.7], 98 |

  | oracle (true model) | 100 %, 5 | 100 %, 5 |

  | oracle-servo (true model) | 99.5 %, 5 | 99.8 %, 6 |


  What 40 trials of tuning bought (the objective on the tuning split, the preset''s
  first): kmf

  17.45 -> 16.91 (its preset was already tuned on the bundled studies: on held-out
  robots the

  same success and steps); broyden 40.69 -> 34.61, which does not carry over: on the
  held-out

  robots it reaches fewer targets than its preset (85.0 against 88.2 %; tdcr3 78 against

  85.5 %); screws 15.62 -> 11.04, which does (11 steps against 14, every target);
  kmf-paper

  162.4 -> 130.1 (63.5 against 60 % held out, 75.5 against 98 steps). So kmf''s lead
  over broyden

  is not its tuning: tuned as much, broyden stays 7 to 15 points below it; screws,
  tuned,

  takes fewer steps than kmf (the probability that kmf needs fewer steps: 0.22 [0.21,
  0.23]).


  Not measured here: the nuisances and the physics world (a tune per world and one
  for all),

  which this study''s protocol runs the same way.


  Regenerate: `kmfbench tune fair --trials 40` (about 15 minutes on 2 cores), the
  tuned file

  copied to kmfbench/data/tuned/fair.yaml, then `kmfbench run fair` (10,000 episodes,
  about 3

  minutes).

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
    step: 0.22516030206345222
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
      proximal: 14.895411804951358
      ridge: 0.01
      ridge_min: 0.0001
      ridge_good: 0.3
      ridge_bad: 0.6
    explore:
      delta: 0.10401019507149661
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
      action: 0.01437192868876163
      scale: rank
      posture: 0.005203052539993941
      posture_taper: 0.15
    escape:
      distance: 0.8
  sealed: false
  tuned: ../tuned/fair.yaml
- name: broyden
  label: broyden-tuned
  params:
    step: 0.2688477467961658
    interpolation: decoupled
    max_action: 0.2
    damping: 0.12896635941458393
    position_first: null
    position_patience: 4
    probe: 0.015715490437213212
    alpha: 0.6853717748363568
  sealed: false
  tuned: ../tuned/fair.yaml
- name: screws
  label: screws-tuned
  params:
    step: 0.16241248536127617
    interpolation: decoupled
    max_action: 0.4909191963332944
    delta: 0.010651187503748367
    plan: true
    reidentify: 1
  sealed: false
  tuned: ../tuned/fair.yaml
- name: kmf-paper
  label: kmf-paper-tuned
  params:
    step: 0.27070887286121453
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
      delta: 0.014700175623686628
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
  tuned: ../tuned/fair.yaml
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
- name: screws
  params:
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    delta: 0.05
    plan: true
    reidentify: 1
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
      count: 100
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
  kind: 'true'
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
    count: 20
  test:
    robots:
    - kmf9
    - panda
    - tdcr2
    - iiwa14
    - tdcr3
    seed: 2
    count: 100
reference: []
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
