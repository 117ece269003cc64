name: nuisances
description: 'The nuisances of real hardware, each alone, on kmf9 (three points: link_3,
  link_6, link_9; joints uniform in +-1 rad) and on the three-segment continuum robot
  tdcr3 (every segment''s end; pulls uniform in +-70 % of their limits): an uncalibrated
  transmission (each actuator''s gain uniform in 1 +- 5, 10, 20 %), backlash (a dead
  band of 0.005 and 0.02 at each reversal, in the actuators'' units), the actuators
  in an order drawn per episode, a camera frame drawn per episode, and tracking noise
  (1 and 3 mm per axis). 200 random targets per cell for kmf, broyden and oracle-servo
  (kmf-paper and oracle the first 100, screws the first 20: the same targets), sigma
  0.03, budget 150. The references are handed the camera''s frame and the actuators''
  order (a calibrated setup); the other nuisances they meet as everyone.

  '
notes: '**kmf at every nuisance''s middle level** (the goal: at least 95 %): on kmf9
  100 % [98.1, 100]

  with a 10 % gain error, with 0.005 backlash, shuffled and with the camera frame
  drawn per

  episode, and 98 % [95.0, 99.2] with 1 mm of tracking noise; on tdcr3 100 % under
  every

  nuisance, in the 14 steps it takes without one. Its steps barely move (kmf9: 25
  without a

  nuisance, 25 to 26 with a middle one, 31 with 0.02 of backlash, 28.5 with 3 mm of
  noise). The

  camera frame changes no episode''s steps of kmf''s on kmf9 (its model is of displacements,
  whose

  DQdist is the same in any frame).


  **Where kmf fails** (kmf9, from results.csv''s `end`): with 1 and 3 mm of tracking
  noise, 3 and

  5 episodes stopped on an observation within sigma whose true poses were not (`stopped`),
  and

  one ran out of budget; with 20 % gain error and with 0.02 backlash one episode each
  spent the

  budget.


  **The others.** broyden holds its 86 to 92 % on kmf9 under every nuisance (its failures
  on

  kmf9 are those of `reports/robustness-10k`: a segment in its other solution for
  the rotation),

  100 % on tdcr3. kmf-paper is hurt most by backlash: on tdcr3 100 % at 0.005 but
  none of 100

  at 0.02, on kmf9 4 % at 0.02 (22 % at 0.005, 32 % without): its exploration primitives
  are

  +-0.02, the size of the dead band, so that a primitive after a reversal can be taken
  up by

  the dead band whole and record no motion. The

  references are handed the camera''s frame and the actuators'' order; oracle plans
  through the

  actuation errors (100 %), oracle-servo''s 97.5 % on kmf9 are the same five episodes
  with and

  without a nuisance. screws, on the first 20 targets, reaches all of them, its model
  made anew

  where the moves mismeasure (kmf9 shuffled: 26 steps; 3 mm of noise: 24.5).


  Regenerate: `kmfbench run nuisances` (about 15 minutes on two cores with the process
  pool).

  '
seed: 0
robots:
- kmf9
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
  episodes: 100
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
  episodes: 100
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
  chain_fractions:
  - 0.34
  - 0.67
  - 1.0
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
  name: kinematic
actuation:
  gain_error: 0.0
  noise: 0.0
  backlash: 0.0
camera: world
actuators: listed
limits: auto
sweep:
  nuisance:
    values:
      none: {}
      gain error 5 %:
        actuation.gain_error: 0.05
      gain error 10 %:
        actuation.gain_error: 0.1
      gain error 20 %:
        actuation.gain_error: 0.2
      backlash 0.005:
        actuation.backlash: 0.005
      backlash 0.02:
        actuation.backlash: 0.02
      shuffled:
        actuators: shuffled
      camera random:
        camera: random
      noise 1 mm:
        noise.mm: 1.0
      noise 3 mm:
        noise.mm: 3.0
reference: []
device: auto
dtype: float64
traces: summary
shard_size: 1000
