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
  \ 100], 23 [18, 27] against 100 % [96, 100], 37.5 [31, 43.25];\n  broyden: 90 %\
  \ [83, 94], 31 against 94 % [88, 97], 39.\n- snake50, kmf: 100 % [96, 100], 57.5\
  \ [45, 70] against 96 % [90, 98], 81.5 [68, 100.25];\n  broyden 67 % [57, 75], 79.5\
  \ against 58 % [48, 67], 125.5.\n- kmf explores min(m, 6 n) orthogonal steps at\
  \ the start (6 for the end effector, 18 for\n  three points) and fits the latest\
  \ min(m, 6 n) + 3 observations (9 or 21); it explores\n  again where a prediction\
  \ misses (a median 8 and 21 exploration steps in all on\n  snake20, 10 and 32 on\
  \ snake50).\n- The difference of the median steps, three points minus end effector,\
  \ over all\n  episodes (a failure counting 150), with a percentile bootstrap 95\
  \ % interval (2,000\n  resamples, as `kmfbench compare`): snake20, kmf +14.5 [+12,\
  \ +18] and broyden +8 [+4.5,\n  +14]; snake50, kmf +24 [+15, +32] and broyden +46\
  \ [+23, +73]. Every interval lies\n  above zero.\n- The paper's claim does not show\
  \ here: three points take more steps than the end\n  effector alone on both snakes,\
  \ with both model-free controllers (kmf's local model of\n  three points has 18\
  \ displacement dimensions to identify, the end effector's 6). The\n  goal of 95\
  \ % for kmf is met on both snakes with both arrangements (snake50: 100 % and\n \
  \ 96 %, the latter's lower bound 90 %). kmf's 4 failures on snake50's three points\
  \ all end\n  at the budget, from targets farther than its successes' (start DQdist\
  \ a median 1.87\n  against 1.29); `python benchmarks/model_miss.py --study hyper-redundancy\
  \ --cell 28\n  --episodes 100` measures how far its local model misses its steps\
  \ there.\n\n**The posture damping** (kmf-without-posture-damping: kmf without it).\
  \ kmf damps, beside\nthe actuation's size, where the actuation takes the robot,\
  \ measured from where it started\n(`posture`: 0.02 times (m - r) / r, r = min(m,\
  \ 6 n), relative as the action damping, and\nfading in proportion to the square\
  \ of the distance left within DQdist 0.15 of the target).\nWithout it snake50 reaches\
  \ 81 % [72, 87] of the targets with three points, in 96.5 steps\n(kmf: 96 %, in\
  \ 81.5), and 94 % [88, 97] with the end effector, in 46 steps (kmf: 100 %, in\n\
  57.5: the damping costs the end effector 11.5 steps and buys 6 targets); of kmf's\
  \ targets\nit misses 15 and 6 and reaches none that kmf misses. On snake20 the two\
  \ are within 2 steps\nof each other at 100 %. (m - r) / r makes the damping 0 where\
  \ the points take every\ndirection (kmf9, the Panda, iiwa14 and ur5 with three points,\
  \ ur5's end effector), 1/6 for\na 7-joint arm's end effector, 0.11 for snake20's\
  \ three points, 1.78 for snake50's and 7.3\nfor snake50's end effector. It holds\
  \ the robot near where it started, not near the\ntargets' joint vectors.\n\n**The\
  \ damping relative to the directions that move the points** (kmf-damped-over-all-actuators:\n\
  kmf with `damping: {scale: actuators}`, its action damping relative to the local\
  \ model's\nmean squared gain over all m actuator directions, where kmf's is relative\
  \ to the gain over\nthe min(m, 6 n) directions that move the points, m / min(m,\
  \ 6 n) times as large): on\nsnake50 it reaches 100 % [96, 100] with the end effector\
  \ and 94 % [88, 97] with three\npoints, in 53 and 85 steps (kmf: 100 and 96 %, in\
  \ 57.5 and 81.5). Over all actuators, a\n50-joint snake's end effector is damped\
  \ 6/50 as much as a 6-joint arm's with the same\ngains. On snake20 the two are within\
  \ a step of each other at the same success.\n\n**Positions first, ended on a stall**\
  \ (kmf-positions-until-reach: kmf whose positions-first\nphase lasts until every\
  \ point is within 0.3 m of its target's position; kmf also ends it\nwhen it stalls,\
  \ `reports/panda-start`): on snake50 it reaches 97 % [92, 99] with the end\neffector\
  \ and 94 % [88, 97] with three points, in 72 and 91 steps (kmf: 100 and 96 %, in\n\
  57.5 and 81.5); its 3 end-effector failures start nearer their targets than its\
  \ successes\n(DQdist a median 0.52 against 1.35) and end at the budget at DQdist\
  \ 0.49 to 0.76. On\nsnake20 the two are within a step of each other, at 100 %.\n\
  \n**Exploration instead of discovery** (kmf-with-discovery: kmf moving each actuator\
  \ once,\nthen fitting the latest m + 3 observations): on snake50 it reaches 25 %\
  \ [18, 34] with the\nend effector and 47 % [38, 57] with three points, in 150 steps\
  \ with either; on snake20 100\nand 100 %, in 47 and 39 steps. Its 50 discovery moves\
  \ cost a third of the budget, and it fits\n53 observations to kmf's 9 or 21. kmf's\
  \ fused fit needs S only to choose its point, and on\na chain the last point moves\
  \ with every actuator: where m > 6 n it makes no discovery\nmoves.\n\n**The action\
  \ damping** (kmf-undamped: kmf without it, with the posture damping): snake20\n\
  100 % with either arrangement without it and with it, in 24 and 36.5 steps (kmf:\
  \ 23 and\n37.5); snake50's end effector 99 % [95, 100] without it (its one failure\
  \ ends at the budget\nat DQdist 0.10), 100 % with it, in 55.5 and 57.5 steps; with\
  \ three points 95 % [89, 98]\nwithout it, 96 % with it, in 86 and 81.5 steps (`python\n\
  benchmarks/near_target_steps.py --report reports/hyper-redundancy --sigma 0.03 --near\
  \ 0.1`\nmeasures the actuation along the self-motion against the true Jacobian).\n\
  \nMoved since the previous run (kmf's positions first to 0.3 m, was 0.2; the kmf,\
  \ kmf-variant\nand screws cells rerun; median steps, end effector then three points):\
  \ paired intervals\nthat exclude 0: kmf-positions-until-reach on snake50 81 -> 72\
  \ steps (95 -> 97 %) and\n85 -> 94 % (104 -> 91 steps), kmf-with-discovery on snake50's\
  \ end effector 19 -> 25 %,\nkmf-damped-over-all-actuators on snake20's end effector\
  \ 24 -> 22. Other quoted numbers:\nkmf on snake20 24 -> 23 and 39 -> 37.5, on snake50\
  \ 60 -> 57.5 and 83 -> 81.5 (the\ndifferences +15 -> +14.5 and +23 -> +24, exploration\
  \ 20.5 -> 21 and 31 -> 32 on the three\npoints); kmf-without-posture-damping on\
  \ snake50 47.5 -> 46 and 79 -> 81 % (100 -> 96.5\nsteps); kmf-damped-over-all-actuators\
  \ on snake50 99 -> 100 % (56.5 -> 53) and 87.5 -> 85;\nkmf-with-discovery on snake50's\
  \ three points 52 -> 47 % (149 -> 150), snake20's\n40 -> 39; kmf-undamped on snake20's\
  \ three points 41 -> 36.5, on snake50 100 -> 99 % (55.5\nboth) and 87.5 -> 86. screws\
  \ nothing, every episode as before.\n"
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
  label: kmf-damped-over-all-actuators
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
      scale: actuators
      posture: 0.02
      posture_taper: 0.15
    escape:
      distance: 0.8
  sealed: false
- name: kmf
  label: kmf-without-posture-damping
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
      posture: 0.0
      posture_taper: null
    escape:
      distance: 0.8
  sealed: false
- name: kmf
  label: kmf-positions-until-reach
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
