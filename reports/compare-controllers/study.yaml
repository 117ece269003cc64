name: compare-controllers
description: 'KMF beside its two baselines on every bundled robot: kmf (the tuned
  default) and kmf-paper (the paper''s structure: k = 4, averaged), broyden (model-free
  Jacobian estimation, the strongest simple peer), and the model-based references
  oracle (inverse kinematics with the true model, then joint-space steps: the floor
  of the step counts) and oracle-servo (damped least squares with the true Jacobian).
  Two arrangements: the end effector alone, and three points along the chain (the
  links ending a third, two thirds and all of the joints; planar2 has two). 100 random
  reachable targets per robot: the poses at joint vectors drawn uniformly in [-1,
  1] rad per joint, within the joint limits, from the zero configuration (clamped
  into the limits). Budget 150 steps.

  '
notes: "**kmf against broyden** (success with its Wilson 95 % interval; median steps\
  \ over all\nepisodes, a failure counting 150):\n\n- kmf succeeds at least as often\
  \ as broyden on every robot and arrangement, and more\n  often beyond the intervals\
  \ on kmf9 (100 % with either arrangement against 87 and 88 %),\n  on the Panda's\
  \ end effector (100 against 72 %) and iiwa14's (100 against 89 %), and on\n  snake20's\
  \ end effector (100 % [96, 100] against 82 % [73, 88]) and with three points\n \
  \ (79 % [70, 86] against 54 % [44, 63]).\n- Its median steps are at most 0.8 x broyden's\
  \ on the Panda's end effector (22.5 against\n  40) and on snake20 with three points\
  \ (91.5 against 123, 0.74 x); 0.88 x on kmf9's end\n  effector (23 against 26) and\
  \ 0.9 x on iiwa14's (30.5 against 34); equal on kmf9 and ur5\n  with three points\
  \ and on planar2's end effector; 1.06 to 1.17 x on the Panda with three\n  points\
  \ (19 against 18), on ur5's end effector (19 against 17) and on planar2 with three\n\
  \  points (7 against 6); 1.25 x on snake20's end effector (52 against 41.5) and\
  \ 1.3 x on\n  iiwa14 with three points (26 against 20).\n- What the traces show\
  \ (the phase columns of results.csv): broyden probes each actuator\n  once (m steps).\
  \ kmf does so where its local model needs every actuator's direction (m\n  <= 6\
  \ n: three points of these arms, planar2, ur5); where fewer suffice (an end effector\n\
  \  of more than 6 joints, snake20 with three points) it explores min(m, 6 n) orthogonal\n\
  \  steps instead, and it explores again after a prediction that missed. Where kmf\
  \ takes\n  more steps it takes more control steps or re-explores: iiwa14 with three\
  \ points, 7\n  probes, 1 exploration and 19 control steps against broyden's 7 probes\
  \ and 13 control\n  steps; snake20's end effector, 14 exploration (6 at the start)\
  \ and 38 control steps\n  against 20 probes and 22 control steps. The goal (kmf's\
  \ success at least broyden's and\n  its median steps at most 0.8 x broyden's on\
  \ every robot) is met for success, and for\n  steps on two of the twelve robot and\
  \ arrangement pairs.\n\n**Exploration instead of discovery** (kmf-with-discovery:\
  \ kmf as it was before, moving\neach actuator once to learn S, then fitting the\
  \ latest m + 3 observations; it reproduces\nthat kmf's every episode). kmf's fused\
  \ fit needs S only to choose the point whose\nactuators it moves, and on a chain\
  \ the last point moves with every actuator: where m > 6 n\nkmf makes no discovery\
  \ moves but explores min(m, 6 n) orthogonal steps (as many as a local\nmodel of\
  \ n points' displacements can use) and fits the latest min(m, 6 n) + 3\nobservations.\
  \ On snake20's end effector this lifts success from 94 % [88, 97] to 100 % and\n\
  cuts the median steps from 67.5 to 52; with three points 75 to 79 % and 96 to 91.5\
  \ steps;\nkmf9's end effector 26 to 23 steps, the Panda's 24 to 22.5; iiwa14's end\
  \ effector takes 30.5\nsteps against 29. Where m <= 6 n nothing changes.\n\n**The\
  \ action damping** (kmf-undamped: kmf without it). kmf adds the size of the actuation\n\
  its weights give to DQreg's objective (0.01 relative), as damped least squares does\
  \ with\na Jacobian. Without it kmf reaches 92 % [85, 96] of snake20's targets with\
  \ the end\neffector and 72 % [63, 80] with three points (100 and 79 % with it),\
  \ and 98 % on iiwa14's\nend effector (100 % with it); on the other cells the two\
  \ are within a target of each\nother, the undamped one taking up to 3 steps more\
  \ (kmf9's end effector: 26 against 23; on planar2 with three points half a step\
  \ fewer).\nNear a target, a local model fitted to the recent moves credits moves\
  \ along a redundant\nrobot's self-motion with displacements they do not make; the\
  \ damping keeps such moves\nsmall (`reports/precision`, `benchmarks/near_target_steps.py`).\n"
seed: 0
robots:
- kmf9
- planar2
- snake20
- panda
- ur5
- iiwa14
controllers:
- name: kmf
  params:
    k: 4
    k_over_actuators: null
    k_over_rank: 3
    combine: fused
    delta: 0.05
    explore_steps: rank
    reexplore_steps: 1
    reexplore_threshold: 0.05
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    neighbours: recent
    kernel: null
    exploration: orthogonal
    dither: 0.0
    excite: 0.02
    excite_taper: 0.15
    min_observations: 1
    position_first: 0.2
    position_ridge: 1.0
    discovery: auto
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    ridge_min: 0.0001
    ridge_good: 0.3
    ridge_bad: 0.6
    fused_loss: squares
    lbfgs_iters: 5
    lbfgs_tol: 1.0e-10
    proximal: 3.0
    action_damping: 0.01
    solver: batched
- name: kmf
  label: kmf-undamped
  params:
    k: 4
    k_over_actuators: null
    k_over_rank: 3
    combine: fused
    delta: 0.05
    explore_steps: rank
    reexplore_steps: 1
    reexplore_threshold: 0.05
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    neighbours: recent
    kernel: null
    exploration: orthogonal
    dither: 0.0
    excite: 0.02
    excite_taper: 0.15
    min_observations: 1
    position_first: 0.2
    position_ridge: 1.0
    discovery: auto
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    ridge_min: 0.0001
    ridge_good: 0.3
    ridge_bad: 0.6
    fused_loss: squares
    lbfgs_iters: 5
    lbfgs_tol: 1.0e-10
    proximal: 3.0
    action_damping: 0.0
    solver: batched
- name: kmf
  label: kmf-with-discovery
  params:
    k: 4
    k_over_actuators: 3
    k_over_rank: null
    combine: fused
    delta: 0.05
    explore_steps: 0
    reexplore_steps: 1
    reexplore_threshold: 0.05
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    neighbours: recent
    kernel: null
    exploration: orthogonal
    dither: 0.0
    excite: 0.02
    excite_taper: 0.15
    min_observations: 1
    position_first: 0.2
    position_ridge: 1.0
    discovery: move
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    ridge_min: 0.0001
    ridge_good: 0.3
    ridge_bad: 0.6
    fused_loss: squares
    lbfgs_iters: 5
    lbfgs_tol: 1.0e-10
    proximal: 3.0
    action_damping: 0.01
    solver: batched
- name: kmf-paper
  params:
    k: 4
    k_over_actuators: null
    k_over_rank: null
    combine: averaged
    delta: 0.02
    explore_steps: 2
    reexplore_steps: 2
    reexplore_threshold: 0.005
    step: 0.1
    interpolation: decoupled
    max_action: 0.2
    neighbours: pose
    kernel: null
    exploration: random
    dither: 0.0
    excite: 0.0
    excite_taper: null
    min_observations: null
    position_first: null
    position_ridge: 1.0
    discovery: move
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    ridge_min: null
    ridge_good: 0.3
    ridge_bad: 0.6
    fused_loss: distances
    lbfgs_iters: 20
    lbfgs_tol: 1.0e-10
    proximal: 0.0
    action_damping: 0.0
    solver: batched
- name: broyden
  params:
    probe: 0.02
    step: 0.15
    damping: 0.1
    max_action: 0.2
    alpha: 1.0
    interpolation: decoupled
    position_first: null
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
tasks:
- name: random-targets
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
reference: []
device: auto
dtype: float64
traces: summary
shard_size: 1000
