name: paper-robustness
description: 'The paper''s robustness experiment (Section 5.3): kmf9 with three control
  points (the ends of links 3, 6 and 9) reaching 100 random reachable targets within
  150 steps, from home. Each target is the pose of the three points at a joint vector
  drawn uniformly in [-range, range] rad per joint; the paper says only "within its
  configuration space", so the range is swept (0.25, 0.5 and 1 rad: the same 100 draws,
  scaled). The paper reached 82 of its 100. kmf-paper as printed in both combining
  modes; kmf-paper with each of the two other readings the paper leaves open (eq.
  26 divided per actuator; S given by the simulator, as the paper''s simulation did)
  and with both (kmf-paper-reading); the tuned screws; kmf (the paper''s local models
  at their best); and the baselines broyden (model-free), oracle (inverse kinematics
  with the true model, then joint-space steps) and oracle-servo (damped least squares
  with the true Jacobian), on the same targets.

  '
notes: "**Which reading of the paper reaches its 82 %** (Wilson 95 % intervals):\n\
  \n- *The target range.* The paper's printed target (Section 5.1) starts about as\
  \ far from\n  home as the median +-0.5 rad target (`tests/test_kmf.py`; the start-distance\
  \ table, end\n  effector: 0.41; 0.76 at +-1 rad). As printed, kmf-paper reaches\
  \ 93, 66 and 32 % at +-0.25,\n  +-0.5 and +-1 rad.\n- *Eq. 26.* As printed, the\
  \ joints that move only the end effector get a third of its\n  actuation (`averaging:\
  \ per_point`); dividing per actuator lifts kmf-paper to\n  92 % [85, 96] at +-0.5\
  \ rad and 73 % [64, 81] at +-1 rad.\n- *Discovery.* S given by the simulator, as\
  \ in the paper, moves the rate only within\n  noise (77 % [68, 84] at +-0.5 rad,\
  \ 28 % at +-1 rad), but saves steps (median 85\n  against 106 at +-0.5 rad).\n\n\
  The intervals that hold 82 % are kmf-paper-given's at +-0.5 rad and kmf-paper-reading's\n\
  (both readings) at +-1 rad, 80 % [71, 87]; at +-0.5 rad kmf-paper-reading reaches\n\
  94 % [88, 97]. The fused mode (eq. 29, one fit for all three points) stays far below:\n\
  48, 22 and 5 %. Every failure runs out of the budget; kmf-paper's failures stall\
  \ a median\nDQdist 0.08 from target; in the averaged modes nearly every prediction\
  \ misses and\nre-explores, so two of three steps explore. screws and kmf reach 100\
  \ % at every range\n(median 11, 12, 14 and 11, 14, 23 steps), broyden 88 % at +-1\
  \ rad.\n\nMoved since the previous run (kmf's servo step to 0.2, was 0.15; the kmf\
  \ and screws cells\nrerun, the others kept): no quoted number; kmf reaches 100 %\
  \ at every range in a median 11,\n14 and 23 steps as before (36, 50 and 76 of its\
  \ 100 episodes per range end in another\nnumber of steps, every paired interval\
  \ of the median holds 0); screws nothing, every\nepisode as before.\n"
seed: 0
robots:
- kmf9
controllers:
- name: kmf-paper
  label: kmf-paper-averaged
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
- name: kmf-paper
  label: kmf-paper-fused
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
      combine: fused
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
- name: kmf-paper
  label: kmf-paper-per-actuator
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
      averaging: per_actuator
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
- name: kmf-paper
  label: kmf-paper-given
  params:
    step: 0.1
    interpolation: decoupled
    max_action: 0.2
    discovery: given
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
- name: kmf-paper
  label: kmf-paper-reading
  params:
    step: 0.1
    interpolation: decoupled
    max_action: 0.2
    discovery: given
    model:
      k: 4
      k_over_actuators: null
      k_over_rank: null
      neighbours: pose
      kernel: null
      min_observations: null
      combine: averaged
      fused_loss: null
      averaging: per_actuator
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
  control_points:
  - link_3
  - link_6
  - link_9
  targets:
    random:
      count: 100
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
sweep:
  range:
    path: tasks[0].targets.random
    values:
      '0.25':
        count: 100
        low: -0.25
        high: 0.25
        seed: 0
      '0.5':
        count: 100
        low: -0.5
        high: 0.5
        seed: 0
      '1.0':
        count: 100
        low: -1.0
        high: 1.0
        seed: 0
reference:
- source: AlAttar, Cursi, Kormushev, Appl. Sci. 2021, Section 5.3
  metric: success_rate
  note: 82 of 100 random targets reached within 150 steps, one run
  controllers:
  - kmf-paper
  - kmf
  values:
  - match: {}
    value: 0.82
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
