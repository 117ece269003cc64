name: hyper-redundancy
description: 'The robots the paper is about: the 20- and 50-joint snakes (the kmf9
  pattern), reaching 100 random targets each (the poses at joint vectors uniform in
  [-0.5, 0.5] rad) with the end effector alone or with three points along the chain
  (the links ending a third, two thirds and all of it), within 150 steps from home.
  Do more control points take fewer steps (the paper''s claim)? The table "Against"
  compares each controller with the study''s first; the cells table gives each arrangement''s
  steps with their quartiles.

  '
notes: "**screws: the screws of its discovery moves.** screws moves each of the snake's\
  \ joints once (20 or\n50 steps), reads the moves as the snake's product of exponentials,\
  \ solves inverse\nkinematics on it and moves along the straight line in joint space\
  \ to the solution. Success\nwith its Wilson 95 % interval, median steps [quartiles],\
  \ end effector against three points:\n\n- snake20: 100 % [96, 100], 24 [23, 25]\
  \ against 100 % [96, 100], 23 [23, 23];\n- snake50: 100 % [96, 100], 54 [53, 57]\
  \ against 100 % [96, 100], 54 [54, 55].\n\nThe goal of 95 % is met on both snakes\
  \ with both arrangements, every Wilson lower bound at\n96 %. The control steps after\
  \ the moves number a median 3 to 4 (the oracle's 2 and 3), so\nthe discovery moves\
  \ are nearly all of it. Three points minus end effector (the difference of\nthe\
  \ medians with a percentile bootstrap 95 % interval, 2,000 resamples): snake20 -1\
  \ [-1, 0],\nsnake50 0 [-1, +1]. More points do not take fewer steps, nor more: with\
  \ a model of the\nwhole robot, screws' steps are the moves and the largest joint\
  \ move of the plan, whatever the\npoints. The paragraphs below measure kmf (the\
  \ local models screws falls back on).\n\n**Do more control points take fewer steps?**\
  \ Success with its Wilson 95 % interval, then\nthe median steps [quartiles] over\
  \ all episodes, end effector against three points:\n\n- snake20, kmf: 100 % [96,\
  \ 100], 21.5 [17.75, 26] against 100 % [96, 100], 38.5 [31, 45];\n  broyden: 90\
  \ % [83, 94], 31 against 94 % [88, 97], 39.\n- snake50, kmf: 99 % [95, 100], 51.5\
  \ [39, 63] against 96 % [90, 98], 81.5 [72, 98.25];\n  broyden 67 % [57, 75], 79.5\
  \ against 58 % [48, 67], 125.5.\n- kmf explores min(m, 6 n) orthogonal steps at\
  \ the start (6 for the end effector, 18 for\n  three points) and fits the latest\
  \ min(m, 6 n) + 3 observations (9 or 21); it explores\n  again where a prediction\
  \ misses (a median 9 and 20 exploration steps in all on\n  snake20, 11 and 34 on\
  \ snake50).\n- The difference of the median steps, three points minus end effector,\
  \ over all\n  episodes (a failure counting 150), with a percentile bootstrap 95\
  \ % interval (2,000\n  resamples, as `kmfbench compare`): snake20, kmf +17 [+12,\
  \ +19.5] and broyden +8 [+4.5,\n  +14]; snake50, kmf +30 [+23, +41] and broyden\
  \ +46 [+23, +73]. Every interval lies\n  above zero.\n- The paper's claim does not\
  \ show here: three points take more steps than the end\n  effector alone on both\
  \ snakes, with both model-free controllers (kmf's local model of\n  three points\
  \ has 18 displacement dimensions to identify, the end effector's 6). The\n  goal\
  \ of 95 % for kmf is met on both snakes with both arrangements (snake50: 99 % and\n\
  \  96 %, the Wilson lower bounds 95 and 90 %). kmf's 4 failures on snake50's three\
  \ points\n  all end at the budget, from targets farther than its successes' (start\
  \ DQdist a median\n  1.87 against 1.29), and so does its one with the end effector\
  \ (1.98 against 1.29; it\n  stalls at DQdist 0.06, 103 mm and 3.6 degrees off);\
  \ `python benchmarks/model_miss.py\n  --study hyper-redundancy --cell 28 --episodes\
  \ 100` measures how far its local model\n  misses its steps with three points.\n\
  \n**The posture damping** (kmf-without-posture-damping: kmf without it). kmf damps,\
  \ beside\nthe actuation's size, where the actuation takes the robot, measured from\
  \ where it started\n(`posture`: 0.02 times (m - r) / r, r = min(m, 6 n), relative\
  \ as the action damping, and\nfading in proportion to the square of the distance\
  \ left within DQdist 0.15 of the target).\nWithout it snake50 reaches 87 % [79,\
  \ 92] of the targets with three points, in 92 steps\n(kmf: 96 %, in 81.5), and 98\
  \ % [93, 99] with the end effector, in 44.5 steps (kmf: 99 %, in\n51.5: the damping\
  \ costs the end effector 7 steps and buys one target net); of kmf's targets\nit\
  \ misses 10 and 2 and reaches 1 and 1 that kmf misses. On snake20 the two are within\
  \ 2\nsteps of each other at 100 %. (m - r) / r makes the damping 0 where the points\
  \ take every\ndirection (kmf9, the Panda, iiwa14 and ur5 with three points, ur5's\
  \ end effector), 1/6 for\na 7-joint arm's end effector, 0.11 for snake20's three\
  \ points, 1.78 for snake50's and 7.3\nfor snake50's end effector. It holds the robot\
  \ near where it started, not near the\ntargets' joint vectors.\n\n**The damping\
  \ relative to the directions that move the points** (kmf-damped-over-all-actuators:\n\
  kmf with `damping: {scale: actuators}`, its action damping relative to the local\
  \ model's\nmean squared gain over all m actuator directions, where kmf's is relative\
  \ to the gain over\nthe min(m, 6 n) directions that move the points, m / min(m,\
  \ 6 n) times as large): on\nsnake50 it reaches 97 % [92, 99] with the end effector\
  \ and 93 % [86, 97] with three\npoints, in 53 and 83.5 steps (kmf: 99 and 96 %,\
  \ in 51.5 and 81.5). Over all actuators, a\n50-joint snake's end effector is damped\
  \ 6/50 as much as a 6-joint arm's with the same\ngains. On snake20 both reach every\
  \ target, it in 21 and 36 steps (kmf: 21.5 and 38.5).\n\n**Positions first, ended\
  \ on a stall** (kmf-positions-until-reach: kmf whose positions-first\nphase lasts\
  \ until every point is within 0.3 m of its target's position; kmf also ends it\n\
  when it stalls, `reports/panda-start`): on snake50 it reaches 96 % [90, 98] with\
  \ the end\neffector and 94 % [88, 97] with three points, in 60.5 and 86 steps (kmf:\
  \ 99 and 96 %, in\n51.5 and 81.5); its 4 end-effector failures start nearer their\
  \ targets than its successes\n(DQdist a median 0.63 against 1.38) and end at the\
  \ budget at DQdist 0.08 to 0.74. On\nsnake20 the two are within a step of each other,\
  \ at 100 %.\n\n**Exploration instead of discovery** (kmf-with-discovery: kmf moving\
  \ each actuator once,\nthen fitting the latest m + 3 observations): on snake50 it\
  \ reaches 25 % [18, 34] with the\nend effector and 46 % [37, 56] with three points,\
  \ in 150 steps with either; on snake20 100\nand 100 %, in 47 and 40 steps. Its 50\
  \ discovery moves cost a third of the budget, and it fits\n53 observations to kmf's\
  \ 9 or 21. kmf's fused fit needs S only to choose its point, and on\na chain the\
  \ last point moves with every actuator: where m > 6 n it makes no discovery\nmoves.\n\
  \n**The action damping** (kmf-undamped: kmf without it, with the posture damping):\
  \ snake20\n100 % with either arrangement without it and with it, in 21.5 and 35\
  \ steps (kmf: 21.5 and\n38.5); snake50's end effector 98 % [93, 99] without it (its\
  \ two failures end at the budget\nat DQdist 0.05 and 0.06), 99 % with it, in 54\
  \ and 51.5 steps; with three points 95 % [89,\n98] without it, 96 % with it, in\
  \ 85 and 81.5 steps (`python\nbenchmarks/near_target_steps.py --report reports/hyper-redundancy\
  \ --sigma 0.03 --near 0.1`\nmeasures the actuation along the self-motion against\
  \ the true Jacobian).\n\nMoved since the previous run (kmf's servo step to 0.2,\
  \ was 0.15; the kmf, kmf-variant\nand screws cells rerun, the broyden and oracle\
  \ cells kept; median steps, end effector then\nthree points): paired intervals that\
  \ exclude 0: kmf on snake50's end effector 57.5 -> 51.5\nsteps (100 -> 99 %), kmf-positions-until-reach\
  \ there 72 -> 60.5 (97 -> 96 %, 3 -> 4\nfailures). Other quoted numbers: kmf on\
  \ snake20 23 -> 21.5 and 37.5 -> 38.5, on snake50's\nthree points 81.5 as before\
  \ (the differences +14.5 -> +17 and +24 -> +30, exploration 8 ->\n9 and 21 -> 20\
  \ on snake20, 10 -> 11 and 32 -> 34 on snake50); kmf-without-posture-damping\non\
  \ snake50 94 -> 98 % (46 -> 44.5) and 81 -> 87 % (96.5 -> 92 steps);\nkmf-damped-over-all-actuators\
  \ on snake50 100 -> 97 % (53 both) and 94 -> 93 % (85 ->\n83.5), on snake20 22 ->\
  \ 21 and 37 -> 36; kmf-positions-until-reach on snake50's three\npoints 91 -> 86\
  \ (94 % both); kmf-with-discovery on snake50's three points 47 -> 46 %,\nsnake20's\
  \ 39 -> 40; kmf-undamped on snake20 24 -> 21.5 and 36.5 -> 35, on snake50 99 ->\n\
  98 % (55.5 -> 54) and 86 -> 85. No success rate's paired interval excludes 0. screws\n\
  nothing, every episode as before.\n"
seed: 0
robots:
- snake20
- snake50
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
  label: kmf-damped-over-all-actuators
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
      scale: actuators
      posture: 0.02
      posture_taper: 0.15
    escape:
      distance: 0.8
  sealed: false
- name: kmf
  label: kmf-without-posture-damping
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
      posture: 0.0
      posture_taper: null
    escape:
      distance: 0.8
  sealed: false
- name: kmf
  label: kmf-positions-until-reach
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
      patience: null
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
tasks:
- name: random-targets
  targets:
    random:
      count: 100
      low: -0.5
      high: 0.5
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
  robot: snake50
  links:
  - link_50
  where:
  - arrangement = ee
- task: random-targets
  robot: snake50
  links:
  - link_17
  - link_34
  - link_50
  where:
  - arrangement = 3-points
