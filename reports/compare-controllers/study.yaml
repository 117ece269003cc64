name: compare-controllers
description: 'KMF beside its peers on every bundled robot: kmf (the paper''s local
  dual-quaternion models at their best) and kmf-paper (the paper as printed: k = 4,
  averaged), screws (a model-learning planner: the product of exponentials from one
  move per actuator, inverse kinematics on it, kmf where it fails), broyden (model-free
  Jacobian estimation, the strongest simple peer), and the model-based references
  oracle (inverse kinematics with the true model, then joint-space steps: the floor
  of the step counts) and oracle-servo (damped least squares with the true Jacobian).
  Two arrangements: the end effector alone, and three points along the chain (the
  links ending a third, two thirds and all of the joints; planar2 has two). 100 random
  reachable targets per robot: the poses at joint vectors drawn uniformly in [-1,
  1] rad per joint, within the joint limits, from the zero configuration (clamped
  into the limits). Budget 150 steps.

  '
notes: "**screws against broyden.** screws makes the discovery moves on every robot,\
  \ reads them as the\nrobot's product of exponentials, solves inverse kinematics\
  \ on it and moves along the\nstraight line in joint space to the solution (`kmfbench/controllers/screws.py`,\
  \ its docstring).\nSuccess with its Wilson 95 % interval, median steps over all\
  \ episodes (a failure counting 150):\n\n- screws reaches 100 % [96, 100] of the\
  \ targets on every robot and arrangement but two, 99 %\n  [95, 100] each: the Panda's\
  \ end effector (broyden 73 % [64, 81]) and snake20 with three\n  points (broyden\
  \ 54 % [44, 63]); at least broyden's everywhere. Each of the two misses one\n  target\
  \ at the budget; the Panda's ends farther from it than it started (DQdist 0.35\n\
  \  from 0.27).\n- Its median steps are at most 0.8 x broyden's on ten of the twelve\
  \ pairs: kmf9 14 against\n  25 (three points) and 14 against 26 (end effector);\
  \ the Panda 13 against 18 (0.72 x) and 14\n  against 40; ur5 11 against 14 (0.79\
  \ x) and 11 against 17; iiwa14 12 against 20 and 13\n  against 32.5; snake20 26\
  \ against 131.5 and 26.5 against 41.5 (0.64 x).\n- The other two are planar2's,\
  \ 6 against 6: both make the 2 discovery moves and then take\n  the planning oracle's\
  \ 4 steps; 0.8 x broyden's is 4.8, fewer steps than the oracle's after\n  the two\
  \ moves. The goal is met on every pair but planar2's, where no controller that\n\
  \  moves each actuator once before it knows the robot can meet it.\n- Where screws'\
  \ steps go: m discovery moves, then a median 5 control steps on kmf9, ur5 and\n\
  \  the three points of the Panda and iiwa14, 6 on the Panda's and iiwa14's end effectors\
  \ and\n  snake20's three points, 6.5 on snake20's end effector: the largest joint\
  \ move of the plan\n  at 0.2 rad per step, as the oracle's 5 (6 on the Panda's end\
  \ effector).\n\n**kmf against broyden** (the local models that screws falls back\
  \ on; success with its\nWilson 95 % interval; median steps over all episodes, a\
  \ failure counting 150):\n\n- kmf succeeds at least as often as broyden on every\
  \ robot and arrangement, and more\n  often beyond the interval of the difference\
  \ (Newcombe) on kmf9 (100 % with either\n  arrangement against 87 and 88 %), on\
  \ the Panda (100 against 73 % with the end effector,\n  against 92 % with three\
  \ points), on iiwa14's end effector (100 against 92 %), and on\n  snake20's end\
  \ effector (100 % [96, 100] against 82 % [73, 88]) and with three points\n  (90\
  \ % [83, 94] against 54 % [44, 63]). Every failure of either ends at the budget.\n\
  - Its median steps are at most 0.8 x broyden's on two of the twelve pairs:\n  -\
  \ the Panda's end effector: 22 against 40 (0.55 x);\n  - snake20 with three points:\
  \ 79 against 131.5 (0.60 x).\n\n  Elsewhere:\n  - 0.83 x on iiwa14's end effector\
  \ (27 against 32.5);\n  - 0.88 x on kmf9's end effector (23 against 26);\n  - equal\
  \ on kmf9 with three points and on planar2 with either arrangement;\n  - 1.06 to\
  \ 1.12 x on ur5's end effector (18 against 17) and three points (15 against 14),\n\
  \    iiwa14 with three points (22 against 20), the Panda with three points (20 against\
  \ 18)\n    and snake20's end effector (46.5 against 41.5).\n- What the traces show\
  \ (the phase columns of results.csv, medians): broyden probes each\n  actuator once\
  \ (m steps). kmf does so where its local model needs every actuator's\n  direction\
  \ (m <= 6 n: three points of these arms, planar2, ur5); where fewer suffice (an\n\
  \  end effector of more than 6 joints, snake20 with three points) it explores min(m,\
  \ 6 n)\n  orthogonal steps instead, and it explores again after a prediction that\
  \ missed. Where\n  kmf takes more steps it takes more control steps or re-explores:\n\
  \  - ur5's end effector: 6 probes, 1.5 exploration and 11 control steps, against\
  \ 6 and 11;\n  - ur5 with three points: 6 probes and 9 control steps, against 6\
  \ and 8;\n  - iiwa14 with three points: 7 probes, 1 exploration and 13.5 control\
  \ steps, against 7\n    and 13;\n  - the Panda with three points: 8 probes, 1 exploration\
  \ and 11.5 control steps, against\n    8 and 10;\n  - snake20's end effector: 13\
  \ exploration (6 at the start) and 33 control steps,\n    against 20 probes and\
  \ 21.5 control steps.\n\n  The goal (kmf's success at least broyden's and its median\
  \ steps at most 0.8 x broyden's\n  on every robot) is met for success, and for steps\
  \ on two of the twelve robot and\n  arrangement pairs. On planar2 it cannot be:\
  \ the oracle with the true model takes 4\n  steps, 0.67 x broyden's 6, and kmf's\
  \ 2 discovery moves leave it 2.8 for 0.8 x.\n\n**Positions first, ended on a stall.**\
  \ kmf fits the translations alone until every point\nis within 0.2 m of its target's\
  \ position, or until that phase stalls (its rule:\n`reports/panda-start`, its notes).\
  \ `reports/panda-start` and `reports/hyper-redundancy`\n(kmf-positions-until-reach)\
  \ measure the choice side by side.\n\n**Exploration instead of discovery** (kmf-with-discovery:\
  \ kmf moving each actuator once to\nlearn S, then fitting the latest m + 3 observations).\
  \ kmf's fused fit needs S only to\nchoose the point whose actuators it moves, and\
  \ on a chain the last point moves with every\nactuator. Where m > 6 n kmf therefore\
  \ makes no discovery moves but explores min(m, 6 n)\northogonal steps (as many as\
  \ a local model of n points' displacements can use) and fits\nthe latest min(m,\
  \ 6 n) + 3 observations. Against kmf-with-discovery:\n\n- snake20's end effector:\
  \ 100 % in 46.5 steps against 99 % in 71.5;\n- snake20 with three points: 90 against\
  \ 80 %, 79 against 81.5 steps;\n- kmf9's end effector 23 against 28 steps, the Panda's\
  \ 22 against 23, iiwa14's 27 against\n  27.\n\nWhere m <= 6 n the two run the same\
  \ episodes.\n\n**The action damping** (kmf-undamped: kmf without it). kmf adds the\
  \ size of the actuation\nits weights give to DQreg's objective (0.01 relative),\
  \ as damped least squares does with a\nJacobian, relative to the local model's gain\
  \ over the min(m, 6 n) directions that move the\npoints (`reports/hyper-redundancy`,\
  \ kmf-damped-over-all-actuators). Without it kmf reaches\nas many targets on every\
  \ cell (snake20: 100 % with the end effector, 90 % [83, 94] with\nthree points,\
  \ where each reaches 1 target the other misses) in as many steps or more:\nsnake20\
  \ 49.5 against 46.5 (end effector) and 84.5 against 79; kmf9's end effector 26\n\
  against 23; the Panda 24 against 22 and 22 against 20; within half a step elsewhere.\
  \ Near a\ntarget a local model credits moves along a redundant robot's self-motion\
  \ with\ndisplacements they do not make (`reports/precision`, `benchmarks/near_target_steps.py`).\n\
  \n**The posture damping** (`reports/hyper-redundancy`: kmf damps where the actuation\
  \ takes\nthe robot, measured from where it started, 0.02 times (m - r) / r, r =\
  \ min(m, 6 n), fading\nwithin DQdist 0.15 of the target). It is 0 where the points\
  \ take every direction (three\npoints on every robot here but snake20, where it\
  \ is 0.11; ur5's and planar2's end\neffectors) and 1/6, 0.5 and 2.33 for the end\
  \ effectors of the 7-joint arms, kmf9 and\nsnake20. `reports/hyper-redundancy` measures\n\
  it: without it snake50 reaches 79 % [70, 86] of the targets with three points (kmf:\
  \ 96 %).\n\nMoved since the previous run: kmf on iiwa14's end effector 30 -> 27\
  \ steps and on snake20\nwith three points 77 -> 79 (87 -> 90 %); kmf-undamped on\
  \ kmf9's end effector 24 -> 26 steps\nand on snake20 99 -> 100 % (end effector)\
  \ and 84 -> 90 % (three points); kmf-paper on kmf9's\nend effector 70 -> 60 % (54\
  \ -> 67 steps), iiwa14's 56 -> 46 % (59.5 -> 150 steps), the\nPanda's 52 -> 54 steps\
  \ and its three points 96.5 -> 102; broyden on snake20 with three\npoints 123.5\
  \ -> 131.5 steps (54 % in both).\n"
seed: 0
robots:
- kmf9
- planar2
- snake20
- panda
- ur5
- iiwa14
controllers:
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
    step: 0.15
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
- name: kmf
  label: kmf-undamped
  params:
    step: 0.15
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
      first: 0.2
      patience: 4
      ridge: 1.0
    damping:
      action: 0.0
      scale: rank
      posture: 0.02
      posture_taper: 0.15
    escape:
      distance: 0.8
  sealed: false
- name: kmf
  label: kmf-with-discovery
  params:
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    discovery: move
    model:
      k: 4
      k_over_actuators: 3
      k_over_rank: null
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
      steps: 0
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
shard_size: 2500
