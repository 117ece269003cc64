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
  \ the Panda (99 against 73 % with the end effector,\n  100 against 92 % with three\
  \ points), on iiwa14's end effector (100 against 92 %), and on\n  snake20's end\
  \ effector (100 % [96, 100] against 82 % [73, 88]) and with three points\n  (89\
  \ % [81, 94] against 54 % [44, 63]). Every failure of either ends at the budget;\
  \ kmf's\n  one on the Panda's end effector (target 54) 216 mm and 160 degrees off,\
  \ panda_joint6 at\n  its upper limit (`reports/panda-start`: the same episode, from\
  \ home at sigma 0.03).\n- Its median steps are at most 0.8 x broyden's on three\
  \ of the twelve pairs:\n  - the Panda's end effector: 20 against 40 (0.50 x);\n\
  \  - snake20 with three points: 76 against 131.5 (0.58 x);\n  - iiwa14's end effector:\
  \ 23 against 32.5 (0.71 x).\n\n  Elsewhere:\n  - 0.85 to 0.94 x on kmf9's end effector\
  \ (22 against 26) and three points (23 against\n    25), iiwa14 with three points\
  \ (18 against 20) and the Panda with three points (17\n    against 18);\n  - equal\
  \ on ur5 with three points and on planar2 with either arrangement;\n  - 1.06 x on\
  \ ur5's end effector (18 against 17) and 1.14 x on snake20's (47.5 against\n   \
  \ 41.5).\n- What the traces show (the phase columns of results.csv, medians): broyden\
  \ probes each\n  actuator once (m steps). kmf does so where its local model needs\
  \ every actuator's\n  direction (m <= 6 n: three points of these arms, planar2,\
  \ ur5); where fewer suffice (an\n  end effector of more than 6 joints, snake20 with\
  \ three points) it explores min(m, 6 n)\n  orthogonal steps instead, and it explores\
  \ again after a prediction that missed. Where\n  kmf takes more steps it takes more\
  \ control steps or re-explores:\n  - ur5's end effector: 6 probes, 2 exploration\
  \ and 10 control steps, against 6 and 11;\n  - snake20's end effector: 14 exploration\
  \ (6 at the start) and 32.5 control steps,\n    against 20 probes and 21.5 control\
  \ steps.\n\n  The goal (kmf's success at least broyden's and its median steps at\
  \ most 0.8 x broyden's\n  on every robot) is met for success, and for steps on three\
  \ of the twelve robot and\n  arrangement pairs. On planar2 it cannot be: the oracle\
  \ with the true model takes 4\n  steps, 0.67 x broyden's 6, and kmf's 2 discovery\
  \ moves leave it 2.8 for 0.8 x.\n\n**Positions first, ended on a stall.** kmf fits\
  \ the translations alone until every point\nis within 0.3 m of its target's position,\
  \ or until that phase stalls (its rule:\n`reports/panda-start`, its notes). `reports/panda-start`\
  \ and `reports/hyper-redundancy`\n(kmf-positions-until-reach) measure the choice\
  \ side by side.\n\n**Exploration instead of discovery** (kmf-with-discovery: kmf\
  \ moving each actuator once to\nlearn S, then fitting the latest m + 3 observations).\
  \ kmf's fused fit needs S only to\nchoose the point whose actuators it moves, and\
  \ on a chain the last point moves with every\nactuator. Where m > 6 n kmf therefore\
  \ makes no discovery moves but explores min(m, 6 n)\northogonal steps (as many as\
  \ a local model of n points' displacements can use) and fits\nthe latest min(m,\
  \ 6 n) + 3 observations. Against kmf-with-discovery:\n\n- snake20's end effector:\
  \ 100 % in 47.5 steps against 99 % in 71.5;\n- snake20 with three points: 89 against\
  \ 80 %, 76 against 79 steps;\n- kmf9's end effector 22 against 27 steps, the Panda's\
  \ 20 against 23 (99 against 100 %:\n  target 54), iiwa14's 23 against 24.\n\nWhere\
  \ m <= 6 n the two run the same episodes.\n\n**The action damping** (kmf-undamped:\
  \ kmf without it). kmf adds the size of the actuation\nits weights give to DQreg's\
  \ objective (0.01 relative), as damped least squares does with a\nJacobian, relative\
  \ to the local model's gain over the min(m, 6 n) directions that move the\npoints\
  \ (`reports/hyper-redundancy`, kmf-damped-over-all-actuators). Without it kmf reaches\n\
  as many targets on every cell but three: on snake20 99 against 100 % with the end\
  \ effector\nand 88 % [80, 93] against 89 % with three points (3 targets reached\
  \ by kmf alone, 2 by\nkmf-undamped alone), on the Panda's end effector 100 against\
  \ 99 % (target 54). It takes as\nmany steps or more: snake20 49 against 47.5 (end\
  \ effector) and 79 against 76; kmf9 23\nagainst 22 (end effector) and 25 against\
  \ 23; the Panda 23 against 20 and 19 against 17;\niiwa14's end effector 24 against\
  \ 23; within half a step elsewhere. Near a target a local\nmodel credits moves along\
  \ a redundant robot's self-motion with displacements they do not\nmake (`reports/precision`,\
  \ `benchmarks/near_target_steps.py`).\n\n**The posture damping** (`reports/hyper-redundancy`:\
  \ kmf damps where the actuation takes\nthe robot, measured from where it started,\
  \ 0.02 times (m - r) / r, r = min(m, 6 n), fading\nwithin DQdist 0.15 of the target).\
  \ It is 0 where the points take every direction (three\npoints on every robot here\
  \ but snake20, where it is 0.11; ur5's and planar2's end\neffectors) and 1/6, 0.5\
  \ and 2.33 for the end effectors of the 7-joint arms, kmf9 and\nsnake20. `reports/hyper-redundancy`\
  \ measures\nit: without it snake50 reaches 81 % [72, 87] of the targets with three\
  \ points (kmf: 96 %).\n\nMoved since the previous run (kmf's positions first to\
  \ 0.3 m, was 0.2; the kmf,\nkmf-undamped, kmf-with-discovery and screws cells rerun;\
  \ median steps, end effector then\nthree points): kmf on iiwa14 27 -> 23 and 22\
  \ -> 18, on the Panda 22 -> 20 (100 -> 99 %)\nand 20 -> 17, on kmf9 23 -> 22 and\
  \ 25 -> 23, on ur5's three points 15 -> 14, on snake20\n46.5 -> 47.5 and 79 -> 76\
  \ (90 -> 89 %); kmf-undamped on iiwa14 27.5 -> 24 and 22 -> 18.5,\non the Panda\
  \ 24 -> 23 and 22 -> 19, on kmf9's end effector 26 -> 23, on snake20 49.5 -> 49\n\
  (100 -> 99 %) and 84.5 -> 79 (90 -> 88 %); kmf-with-discovery on iiwa14 27 -> 24\
  \ and\n22 -> 18, on the Panda's three points 20 -> 17, on kmf9's end effector 28\
  \ -> 27, on\nsnake20's three points 81.5 -> 79 (80 % in both); screws nothing, every\
  \ episode as before.\n"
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
      first: 0.3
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
