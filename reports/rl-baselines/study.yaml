name: rl-baselines
description: 'Reinforcement learning beside KMF: PPO and SAC (Stable-Baselines3 2.x,
  its defaults but PPO''s rollouts of 128 steps and minibatches of 256 and actions
  in [-1, 1] scaled by the bound, docs/rl.md), each trained by `kmfbench train` for
  10^4, 10^5 and 10^6 environment interactions (16 sub-environments, seed 0) on the
  episodes of seeds 10^9 and up, then run on 500 held-out random targets (seeds 0
  to 499, none of them met in training) beside kmf, broyden and oracle, which train
  on nothing: kmf9 with three points (joints uniform in +-1 rad) and tdcr3 with the
  end effector (pulls uniform in +-70 % of their limits), the kinematic world, sigma
  0.03, budget 150.

  '
notes: '**Trained for a million interactions, PPO reaches about half of the held-out
  targets of

  tdcr3''s end effector and none of kmf9''s three points; kmf, which trains on nothing,
  reaches

  all of both.** 500 held-out targets per case, success with its Wilson 95 % interval
  and the

  median steps of the successes:


  | controller | training interactions | kmf9, three points | tdcr3, end effector
  |

  |---|---|---|---|

  | kmf | 0 | 100 % [99.2, 100], 24 steps | 100 % [99.2, 100], 15 steps |

  | broyden | 0 | 90.0 % [87.1, 92.3], 25 | 61.8 % [57.5, 66.0], 14 |

  | oracle (the model) | 0 | 100 %, 5 | 100 %, 5 |

  | PPO | 10^4 / 10^5 / 10^6 | 0 / 0 / 0 % [0, 0.8] | 0.8 / 24.0 / 46.8 % [42.5, 51.2],
  5 |

  | SAC | 10^4 / 10^5 / 10^6 | 0 / 0 / 0 % [0, 0.8] | 0.8 / 0.4 / 1.0 % [0.4, 2.3]
  |


  (Interactions per policy; PPO''s are whole rollouts of 2,048: 10,240, 100,352 and
  1,001,472.)

  PPO acts in [-1, 1], scaled by the bound of 0.2 (`kmfbench train`''s `--actions
  unit`, as

  Stable-Baselines3 advises); with its actions clipped to the bound instead, as this
  study

  first trained it, it reached 0.4 / 2.0 / 10.6 % of tdcr3''s targets. Where PPO''s
  policy

  reaches, it does so in a median 5 steps, as the oracle does: it has learned a map
  from the

  observation to the increment where kmf spends 6 to 10 exploratory steps of each
  episode.

  Its failures start farther (the worst point at a DQdist of 0.36 against 0.30 for
  its

  successes) and stall at 0.068 (105 mm, 4.6 degrees). Its training episodes (its
  stochastic

  policy, all of training) reached 3,235 of 9,236. On kmf9 every policy ends farther
  from its

  targets than it started, the worst point at a DQdist of 1.20 to 1.31 (146 to 163
  degrees

  off) against 0.80 at the start: a policy must learn the map for the whole workspace
  at once,

  three 6-dimensional poses from nine joints, and a million interactions do not buy
  it.


  What a practitioner would still add: observation normalisation, goal relabelling
  (HER), a

  hyperparameter search, more than one training seed. Beyond the action scaling these
  are

  Stable-Baselines3''s defaults, as `kmfbench train` runs them (docs/rl.md); a stronger
  agent

  is a study of its own.


  Training cost, one torch thread each (two trainings at once on 2 cores): PPO 10^6,
  both

  cases, 3,362 s; SAC 10^6, 5,477 s; SAC makes a gradient step per step of the 16

  sub-environments. The policies are not committed (SAC''s are 3.3 to 3.6 MB each);
  each

  `trained.yaml` under `reports/rl-baselines-trained/` records the commit, the seeds,
  torch''s

  threads, how the actions scale and the interactions (SAC''s, trained before `actions`
  was

  recorded, acted in the box: for SAC the same, it squashes into either). Regenerate,
  from the

  repository''s folder, with one torch thread as they were trained (`export

  OMP_NUM_THREADS=1`; about 2.5 hours on 2 cores, two at once): `for a in ppo sac;
  do for n in

  4 5 6; do kmfbench train rl-baselines --algo $a --steps $((10**n)) --out

  reports/rl-baselines-trained/$a-1e$n; done; done`, then `kmfbench run rl-baselines`
  (9,000

  episodes, 2 minutes).

  '
seed: 0
robots:
- kmf9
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
- name: sb3
  label: ppo-1e4
  params:
    policy: null
    algo: ppo
    max_action: 0.2
    actions: unit
    batched: false
    trained_steps: 20480
  sealed: false
  trained: reports/rl-baselines-trained/ppo-1e4/trained.yaml
- name: sb3
  label: ppo-1e5
  params:
    policy: null
    algo: ppo
    max_action: 0.2
    actions: unit
    batched: false
    trained_steps: 200704
  sealed: false
  trained: reports/rl-baselines-trained/ppo-1e5/trained.yaml
- name: sb3
  label: ppo-1e6
  params:
    policy: null
    algo: ppo
    max_action: 0.2
    actions: unit
    batched: false
    trained_steps: 2002944
  sealed: false
  trained: reports/rl-baselines-trained/ppo-1e6/trained.yaml
- name: sb3
  label: sac-1e4
  params:
    policy: null
    algo: sac
    max_action: 0.2
    actions: box
    batched: false
    trained_steps: 20000
  sealed: false
  trained: reports/rl-baselines-trained/sac-1e4/trained.yaml
- name: sb3
  label: sac-1e5
  params:
    policy: null
    algo: sac
    max_action: 0.2
    actions: box
    batched: false
    trained_steps: 200000
  sealed: false
  trained: reports/rl-baselines-trained/sac-1e5/trained.yaml
- name: sb3
  label: sac-1e6
  params:
    policy: null
    algo: sac
    max_action: 0.2
    actions: box
    batched: false
    trained_steps: 2000000
  sealed: false
  trained: reports/rl-baselines-trained/sac-1e6/trained.yaml
tasks:
- name: random-targets
  targets:
    random:
      count: 500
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
  case:
    values:
      kmf9, three points:
        robots:
        - kmf9
        tasks[0].chain_fractions:
        - 0.34
        - 0.67
        - 1.0
      tdcr3, end effector:
        robots:
        - tdcr3
        tasks[0].chain_fractions:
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
  - link_3
  - link_6
  - link_9
- task: random-targets
  robot: tdcr3
  links:
  - seg_3
