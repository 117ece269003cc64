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
  \ on kmf9 (100 % with either arrangement against 87 and 88 %),\n  on snake20's end\
  \ effector (94 % [88, 97] against 82 % [73, 88]) and with three points\n  (75 against\
  \ 54 %), on the Panda's end effector (100 against 72 %) and iiwa14's (100\n  against\
  \ 89 %).\n- Its median steps are at most 0.8 x broyden's on the Panda's end effector\
  \ (24 against\n  40) and on snake20 with three points (96 against 123, 0.78 x);\
  \ elsewhere they are 0.85\n  x (iiwa14's end effector: 29 against 34) to 1.3 x (iiwa14,\
  \ three points: 26 against\n  20), equal on kmf9, on planar2's end effector and\
  \ on ur5 with three points, and 1.6 x\n  on snake20's end effector (67.5 against\
  \ 41.5).\n- What the traces show (the phase columns of results.csv): both spend\
  \ the same discovery\n  steps, one per actuator. Where kmf takes more steps it takes\
  \ more control steps (iiwa14\n  with three points 19 against 13, the Panda with\
  \ three points 11 against 10) or\n  explores (kmf9: 3 exploration steps and 13 or\
  \ 14 control steps against broyden's 16 or\n  17, in the median), and on snake20\
  \ it re-explores: a median 17 exploration steps with\n  the end effector and 16\
  \ with three points, where its predictions for 20 actuators\n  miss. The goal (kmf's\
  \ success at least broyden's and its median steps at most 0.8 x\n  broyden's on\
  \ every robot) is met for success, and for steps on two of the twelve\n  robot and\
  \ arrangement pairs.\n\n**The action damping** (kmf-undamped: kmf without it). kmf\
  \ adds the size of the actuation\nits weights give to DQreg's objective (0.01 relative),\
  \ as damped least squares does with\na Jacobian. Without it kmf reaches 80 % [71,\
  \ 87] of snake20's targets with the end\neffector and 70 % [60, 78] with three points\
  \ (94 and 75 % with it), and 99 % on kmf9's,\nthe Panda's and iiwa14's end effector\
  \ (100 % with it); on the other cells the two are\nwithin one target and 2.5 steps\
  \ of each other. Near a target, a local model fitted to the\nrecent moves credits\
  \ moves along a redundant robot's self-motion with displacements they\ndo not make;\
  \ the damping keeps such moves small (`reports/precision`,\n`benchmarks/near_target_steps.py`).\n"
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
    k_over_actuators: 3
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
- name: kmf
  label: kmf-undamped
  params:
    k: 4
    k_over_actuators: 3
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
    action_damping: 0.0
    solver: batched
- name: kmf-paper
  params:
    k: 4
    k_over_actuators: null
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
