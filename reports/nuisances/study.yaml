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
notes: '**kmf at every nuisance''s middle level** (the goal, at least 95 %, is met
  on both robots): on

  kmf9 100 % [98.1, 100] under each (a 10 % gain error, 0.005 backlash, the actuators
  shuffled,

  the camera frame drawn per episode, 1 mm of tracking noise); on tdcr3 100 % under
  every

  nuisance, in 14 steps as without one (15 with 3 mm of noise). On kmf9 its steps
  barely move:

  24 without a nuisance, 24 to 25 with a middle one, 29 with 0.02 of backlash, 27
  with 3 mm of

  noise. The camera frame changes no episode''s steps of kmf''s on kmf9 (its model
  is of

  displacements, whose DQdist is the same in any frame).


  **Where kmf fails** (kmf9, from `end`): only with 3 mm of noise, 96.5 % [93.0, 98.3]:
  6

  episodes stopped on an observation within sigma whose true poses were not (`stopped`),
  and

  one spent the budget, 164 mm and 4.6 degrees off. Every other cell of kmf''s reaches
  all 200.


  **The others.** broyden holds 85.5 to 91.5 % on kmf9 (cause: `reports/robustness-10k`),
  100 %

  on tdcr3 but 99.5 % with 1 mm. kmf-paper is hurt most by backlash: on tdcr3 100
  % at 0.005

  but none of 100 at 0.02, on kmf9 4 % at 0.02 (22 % at 0.005, 32 % without): its
  exploration

  primitives are +-0.02, the dead band''s size, so one after a reversal can record
  no motion.

  oracle reaches all; oracle-servo''s 97.5 % on kmf9 are the same five targets under
  every

  nuisance (3 mm adds one stopped). screws reaches all of its 20; shuffled on kmf9
  in 15 steps

  (14 without), the chain''s order found from its own steps; with 3 mm of noise its
  model is

  made anew (18 discovery steps; 25 steps on kmf9, 23 on tdcr3).


  Regenerate: `kmfbench run nuisances`. Moved since the previous run (kmf''s servo
  step to 0.2,

  was 0.15; the kmf and screws cells rerun, the others kept): kmf on kmf9 shuffled
  99.5 ->

  100 %, with 1 mm of noise 98.5 -> 100 % (its 3 stops gone), with 3 mm 98.5 -> 96.5
  % (stops

  2 -> 6; no paired interval of a difference excludes 0); its median steps with 0.02
  backlash

  30 -> 29, with 0.005 backlash 24 -> 25, with a 10 % gain error 24 -> 24.5, shuffled
  25 -> 24,

  elsewhere as before (24 without a nuisance, 27 over the successes with 3 mm of noise);
  kmf on

  tdcr3 no rate or median (210 of its 2,000 episodes changed steps); screws every
  rate and

  median as before but 24.5 -> 25 steps with 3 mm of noise on kmf9 (3 of its 400 episodes

  changed steps, by 1 or 2).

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
  episodes: 100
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
  episodes: 100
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
  - seg_1
  - seg_2
  - seg_3
