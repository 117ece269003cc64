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
  \ the Panda (100 against 73 % with the end effector,\n  100 against 92 % with three\
  \ points), on iiwa14's end effector (100 against 92 %), and on\n  snake20's end\
  \ effector (100 % [96, 100] against 82 % [73, 88]) and with three points\n  (92\
  \ % [85, 96] against 54 % [44, 63]). Every failure of either ends at the budget;\
  \ kmf's\n  one outside snake20, on iiwa14 with three points (target 40, 99 against\
  \ broyden's 98 %),\n  ends with the end effector 15 mm and 125 degrees off (DQdist\
  \ 1.04 from 1.29).\n- Its median steps are at most 0.8 x broyden's on three of the\
  \ twelve pairs:\n  - the Panda's end effector: 21.5 against 40 (0.54 x);\n  - snake20\
  \ with three points: 73 against 131.5 (0.56 x);\n  - iiwa14's end effector: 23 against\
  \ 32.5 (0.71 x).\n\n  Elsewhere:\n  - 0.85 to 0.93 x on kmf9's end effector (22\
  \ against 26) and three points (23 against\n    25), and with three points on iiwa14\
  \ (18 against 20), the Panda (16 against 18) and\n    ur5 (13 against 14);\n  -\
  \ equal on planar2 with either arrangement;\n  - 1.03 x on ur5's end effector (17.5\
  \ against 17) and 1.04 x on snake20's (43 against\n    41.5).\n- What the traces\
  \ show (the phase columns of results.csv, medians): broyden probes each\n  actuator\
  \ once (m steps). kmf does so where its local model needs every actuator's\n  direction\
  \ (m <= 6 n: three points of these arms, planar2, ur5); where fewer suffice (an\n\
  \  end effector of more than 6 joints, snake20 with three points) it explores min(m,\
  \ 6 n)\n  orthogonal steps instead, and it explores again after a prediction that\
  \ missed. Where\n  kmf takes more steps it takes more control steps or re-explores:\n\
  \  - ur5's end effector: 6 probes, 1 exploration and 10 control steps, against 6\
  \ and 11;\n  - snake20's end effector: 13 exploration (6 at the start) and 29.5\
  \ control steps,\n    against 20 probes and 21.5 control steps.\n\n  The goal (kmf's\
  \ success at least broyden's and its median steps at most 0.8 x broyden's\n  on\
  \ every robot) is met for success, and for steps on three of the twelve robot and\n\
  \  arrangement pairs. On planar2 it cannot be: the oracle with the true model takes\
  \ 4\n  steps, 0.67 x broyden's 6, and kmf's 2 discovery moves leave it 2.8 for 0.8\
  \ x.\n\n**Positions first, ended on a stall.** kmf fits the translations alone until\
  \ every point\nis within 0.3 m of its target's position, or until that phase stalls\
  \ (its rule:\n`reports/panda-start`, its notes). `reports/panda-start` and `reports/hyper-redundancy`\n\
  (kmf-positions-until-reach) measure the choice side by side.\n\n**Exploration instead\
  \ of discovery** (kmf-with-discovery: kmf moving each actuator once to\nlearn S,\
  \ then fitting the latest m + 3 observations). kmf's fused fit needs S only to\n\
  choose the point whose actuators it moves, and on a chain the last point moves with\
  \ every\nactuator. Where m > 6 n kmf therefore makes no discovery moves but explores\
  \ min(m, 6 n)\northogonal steps (as many as a local model of n points' displacements\
  \ can use) and fits\nthe latest min(m, 6 n) + 3 observations. Against kmf-with-discovery:\n\
  \n- snake20's end effector: 100 % in 43 steps against 98 % in 71.5;\n- snake20 with\
  \ three points: 92 against 83 %, 73 against 73.5 steps;\n- kmf9's end effector 22\
  \ against 27 steps, the Panda's 21.5 against 22 (100 % both);\n  iiwa14's 23 in\
  \ both.\n\nWhere m <= 6 n the two run the same episodes.\n\n**The action damping**\
  \ (kmf-undamped: kmf without it). kmf adds the size of the actuation\nits weights\
  \ give to DQreg's objective (0.01 relative), as damped least squares does with a\n\
  Jacobian, relative to the local model's gain over the min(m, 6 n) directions that\
  \ move the\npoints (`reports/hyper-redundancy`, kmf-damped-over-all-actuators).\
  \ Without it kmf reaches\nas many targets on every cell but three, where it reaches\
  \ fewer: snake20 with three points\n85 % [77, 91] against 92 % (8 targets reached\
  \ by kmf alone, 1 by kmf-undamped alone),\nkmf9 with three points 99 against 100\
  \ % (target 3), iiwa14 with three points 98 against\n99 % (targets 21 and 40; kmf\
  \ misses 40 too). It takes more steps on seven cells: snake20 44\nagainst 43 (end\
  \ effector) and 78 against 73; kmf9 24 against 22 (end effector) and 24\nagainst\
  \ 23; the Panda 23 against 21.5 and 18.5 against 16; iiwa14's end effector 25\n\
  against 23; as many on iiwa14's and ur5's three points and on planar2, half a step\
  \ fewer\non ur5's end effector (17 against 17.5). Near a target a local model credits\
  \ moves along\na redundant robot's self-motion with displacements they do not make\
  \ (`reports/precision`,\n`benchmarks/near_target_steps.py`).\n\n**The posture damping**\
  \ (`reports/hyper-redundancy`: kmf damps where the actuation takes\nthe robot, measured\
  \ from where it started, 0.02 times (m - r) / r, r = min(m, 6 n), fading\nwithin\
  \ DQdist 0.15 of the target). It is 0 where the points take every direction (three\n\
  points on every robot here but snake20, where it is 0.11; ur5's and planar2's end\n\
  effectors) and 1/6, 0.5 and 2.33 for the end effectors of the 7-joint arms, kmf9\
  \ and\nsnake20. `reports/hyper-redundancy` measures\nit: without it snake50 reaches\
  \ 87 % [79, 92] of the targets with three points (kmf: 96 %).\n\nMoved since the\
  \ previous run (kmf's servo step to 0.2, was 0.15; the kmf, kmf-undamped,\nkmf-with-discovery\
  \ and screws cells rerun, the others kept; median steps, end effector then\nthree\
  \ points): kmf on the Panda 20 -> 21.5 (99 -> 100 %: target 54 reached in 93 steps)\n\
  and 17 -> 16, on ur5 18 -> 17.5 and 14 -> 13, on snake20 47.5 -> 43 and 76 -> 73\n\
  (89 -> 92 %), iiwa14's three points 100 -> 99 % (target 40; 18 steps as before),\
  \ kmf9 22\nand 23 as before; kmf-undamped on iiwa14 24 -> 25 and 18.5 -> 18 (100\
  \ -> 98 %), on the\nPanda's three points 19 -> 18.5, on kmf9 23 -> 24 and 25 ->\
  \ 24 (100 -> 99 %), on ur5\n18 -> 17 and 14 -> 13, on snake20 49 -> 44 (99 -> 100\
  \ %; the one cell whose paired interval\nexcludes 0: -5 [-10, -1.5]) and 79 -> 78\
  \ (88 -> 85 %); kmf-with-discovery on iiwa14's end\neffector 24 -> 23 and its three\
  \ points 100 -> 99 % (target 40), on the Panda 23 -> 22 and\n17 -> 16, on ur5 18\
  \ -> 17.5 and 14 -> 13, on snake20 99 -> 98 % (71.5 steps as before)\nand 79 ->\
  \ 73.5 (80 -> 83 %), kmf9 as before; planar2 as before for all three; screws\nnothing,\
  \ every episode as before.\n"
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
- name: kmf
  label: kmf-undamped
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
    step: 0.2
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
scaling: false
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
  robot: planar2
  links:
  - link_2
  where:
  - arrangement = ee
- task: random-targets
  robot: planar2
  links:
  - link_1
  - link_2
  where:
  - arrangement = 3-points
- task: random-targets
  robot: snake20
  links:
  - link_20
  where:
  - arrangement = ee
- task: random-targets
  robot: snake20
  links:
  - link_7
  - link_13
  - link_20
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
  robot: ur5
  links:
  - link_6
  where:
  - arrangement = ee
- task: random-targets
  robot: ur5
  links:
  - link_2
  - link_4
  - link_6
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
