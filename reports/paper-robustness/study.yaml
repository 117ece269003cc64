name: paper-robustness
description: 'The paper''s robustness experiment (Section 5.3): kmf9 with three control
  points (the ends of links 3, 6 and 9) reaching 100 random reachable targets within
  150 steps, from home. Each target is the pose of the three points at a joint vector
  drawn uniformly in [-range, range] rad per joint; the paper says only "within its
  configuration space", so the range is swept (0.25, 0.5 and 1 rad: the same 100 draws,
  scaled). The paper reached 82 of its 100. kmf-paper as printed in both combining
  modes; kmf-paper with each of the two other readings the paper leaves open (eq.
  26 divided per actuator; S given by the simulator, as the paper''s simulation did)
  and with both (kmf-paper-reading); the tuned screws; and the baselines broyden (model-free),
  oracle (inverse kinematics with the true model, then joint-space steps) and oracle-servo
  (damped least squares with the true Jacobian), on the same targets.

  '
notes: "**Which reading of the paper reaches its 82 %.** Three choices the paper leaves\
  \ open\ndecide kmf-paper's success rate (the tables above; Wilson 95 % intervals):\n\
  \n- *The target range.* The paper's one printed target (Section 5.1) lies DQdist\
  \ 0.425\n  from home (`tests/test_kmf.py`); joints uniform in +-0.5 rad start a\
  \ median 0.41 away\n  (the start-distance table), +-1 rad a median 0.76. At +-1\
  \ rad no reading of kmf-paper\n  comes near 82 %.\n- *Eq. 26.* As printed, each\
  \ point's actuation is zero-padded and the sum divided by the\n  total eta, so the\
  \ joints that move only the end effector get a third of its actuation\n  (`averaging:\
  \ per_point`); dividing each actuator's sum by the eta of the points it\n  moves\
  \ (`per_actuator`) lifts kmf-paper at +-0.5 rad from 73 % [64, 81] to 92 % [85,\
  \ 96].\n- *Discovery.* The paper's simulation was given S (`discovery: given`);\
  \ with eq. 26 as\n  printed that gives 78 % [69, 85] at +-0.5 rad, an interval that\
  \ contains 82 %.\n\nkmf-paper-reading (targets +-0.5 rad, eq. 26 per actuator, S\
  \ given, every other choice\nas kmf-paper) reaches 94 % [88, 97], above the paper's\
  \ 82 %; kmf-paper-given at +-0.5 rad\nis the reading whose interval holds the paper's\
  \ number. The fused mode (eq. 29) stays\nfar below in every reading: one weight\
  \ vector over 4 neighbours cannot fit three points.\nscrews (100 % at every range:\
  \ 11, 12 and 14 steps at +-0.25, +-0.5 and +-1 rad), kmf and the baselines do not\
  \ depend on these readings (they are the same\nrows at every range but for the targets).\n"
seed: 0
robots:
- kmf9
controllers:
- name: kmf-paper
  label: kmf-paper-averaged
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
- name: kmf-paper
  label: kmf-paper-fused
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
- name: kmf-paper
  label: kmf-paper-per-actuator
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
- name: kmf-paper
  label: kmf-paper-given
  params:
    discovery: given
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
- name: kmf-paper
  label: kmf-paper-reading
  params:
    discovery: given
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
- name: screws
  params:
    delta: 0.05
    step: 0.15
    max_action: 0.2
    interpolation: decoupled
    plan: true
    reidentify: 1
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
- name: oracle
  params:
    restarts: 8
    iterations: 30
    tolerance: 1.0e-06
    max_action: 0.2
    step: 0.15
    damping: 0.2
- name: oracle-servo
  params:
    step: 0.15
    damping: 0.2
    max_action: 0.2
    interpolation: decoupled
    feedback: camera
    position_first: null
    position_patience: 4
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
device: auto
dtype: float64
traces: summary
shard_size: 1000
