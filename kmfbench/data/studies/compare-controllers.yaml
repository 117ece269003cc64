name: compare-controllers
description: >
  KMF beside its peers on every bundled robot: kmf (the paper's local dual-quaternion
  models at their best) and kmf-paper (the paper as printed: k = 4, averaged), screws (a
  model-learning planner: the product of exponentials from one move per actuator, inverse
  kinematics on it, kmf where it fails), broyden (model-free Jacobian estimation, the
  strongest simple peer), and the model-based references oracle (inverse kinematics with
  the true model, then joint-space steps: the floor of the step counts) and oracle-servo
  (damped least squares with the true Jacobian). Two arrangements: the end effector alone,
  and three points along the chain (the links ending a third, two thirds and all of the
  joints; planar2 has two). 100 random reachable targets per robot: the poses at joint
  vectors drawn uniformly in [-1, 1] rad per joint, within the joint limits, from the zero
  configuration (clamped into the limits). Budget 150 steps.
notes: |
  **screws against broyden.** screws makes the discovery moves on every robot, reads them as the
  robot's product of exponentials, solves inverse kinematics on it and moves along the
  straight line in joint space to the solution (`kmfbench/controllers/screws.py`, its docstring).
  Success with its Wilson 95 % interval, median steps over all episodes (a failure counting 150):

  - screws reaches 100 % [96, 100] of the targets on every robot and arrangement but two, 99 %
    [95, 100] each: the Panda's end effector (broyden 73 % [64, 81]) and snake20 with three
    points (broyden 54 % [44, 63]); at least broyden's everywhere. Each of the two misses one
    target at the budget; the Panda's ends farther from it than it started (DQdist 0.35
    from 0.27).
  - Its median steps are at most 0.8 x broyden's on ten of the twelve pairs: kmf9 14 against
    25 (three points) and 14 against 26 (end effector); the Panda 13 against 18 (0.72 x) and 14
    against 40; ur5 11 against 14 (0.79 x) and 11 against 17; iiwa14 12 against 20 and 13
    against 32.5; snake20 26 against 131.5 and 26.5 against 41.5 (0.64 x).
  - The other two are planar2's, 6 against 6: both make the 2 discovery moves and then take
    the planning oracle's 4 steps; 0.8 x broyden's is 4.8, fewer steps than the oracle's after
    the two moves. The goal is met on every pair but planar2's, where no controller that
    moves each actuator once before it knows the robot can meet it.
  - Where screws' steps go: m discovery moves, then a median 5 control steps on kmf9, ur5 and
    the three points of the Panda and iiwa14, 6 on the Panda's and iiwa14's end effectors and
    snake20's three points, 6.5 on snake20's end effector: the largest joint move of the plan
    at 0.2 rad per step, as the oracle's 5 (6 on the Panda's end effector).

  **kmf against broyden** (the local models that screws falls back on; success with its
  Wilson 95 % interval; median steps over all episodes, a failure counting 150):

  - kmf succeeds at least as often as broyden on every robot and arrangement, and more
    often beyond the interval of the difference (Newcombe) on kmf9 (100 % with either
    arrangement against 87 and 88 %), on the Panda (99 against 73 % with the end effector,
    100 against 92 % with three points), on iiwa14's end effector (100 against 92 %), and on
    snake20's end effector (100 % [96, 100] against 82 % [73, 88]) and with three points
    (89 % [81, 94] against 54 % [44, 63]). Every failure of either ends at the budget; kmf's
    one on the Panda's end effector (target 54) 216 mm and 160 degrees off, panda_joint6 at
    its upper limit (`reports/panda-start`: the same episode, from home at sigma 0.03).
  - Its median steps are at most 0.8 x broyden's on three of the twelve pairs:
    - the Panda's end effector: 20 against 40 (0.50 x);
    - snake20 with three points: 76 against 131.5 (0.58 x);
    - iiwa14's end effector: 23 against 32.5 (0.71 x).

    Elsewhere:
    - 0.85 to 0.94 x on kmf9's end effector (22 against 26) and three points (23 against
      25), iiwa14 with three points (18 against 20) and the Panda with three points (17
      against 18);
    - equal on ur5 with three points and on planar2 with either arrangement;
    - 1.06 x on ur5's end effector (18 against 17) and 1.14 x on snake20's (47.5 against
      41.5).
  - What the traces show (the phase columns of results.csv, medians): broyden probes each
    actuator once (m steps). kmf does so where its local model needs every actuator's
    direction (m <= 6 n: three points of these arms, planar2, ur5); where fewer suffice (an
    end effector of more than 6 joints, snake20 with three points) it explores min(m, 6 n)
    orthogonal steps instead, and it explores again after a prediction that missed. Where
    kmf takes more steps it takes more control steps or re-explores:
    - ur5's end effector: 6 probes, 2 exploration and 10 control steps, against 6 and 11;
    - snake20's end effector: 14 exploration (6 at the start) and 32.5 control steps,
      against 20 probes and 21.5 control steps.

    The goal (kmf's success at least broyden's and its median steps at most 0.8 x broyden's
    on every robot) is met for success, and for steps on three of the twelve robot and
    arrangement pairs. On planar2 it cannot be: the oracle with the true model takes 4
    steps, 0.67 x broyden's 6, and kmf's 2 discovery moves leave it 2.8 for 0.8 x.

  **Positions first, ended on a stall.** kmf fits the translations alone until every point
  is within 0.3 m of its target's position, or until that phase stalls (its rule:
  `reports/panda-start`, its notes). `reports/panda-start` and `reports/hyper-redundancy`
  (kmf-positions-until-reach) measure the choice side by side.

  **Exploration instead of discovery** (kmf-with-discovery: kmf moving each actuator once to
  learn S, then fitting the latest m + 3 observations). kmf's fused fit needs S only to
  choose the point whose actuators it moves, and on a chain the last point moves with every
  actuator. Where m > 6 n kmf therefore makes no discovery moves but explores min(m, 6 n)
  orthogonal steps (as many as a local model of n points' displacements can use) and fits
  the latest min(m, 6 n) + 3 observations. Against kmf-with-discovery:

  - snake20's end effector: 100 % in 47.5 steps against 99 % in 71.5;
  - snake20 with three points: 89 against 80 %, 76 against 79 steps;
  - kmf9's end effector 22 against 27 steps, the Panda's 20 against 23 (99 against 100 %:
    target 54), iiwa14's 23 against 24.

  Where m <= 6 n the two run the same episodes.

  **The action damping** (kmf-undamped: kmf without it). kmf adds the size of the actuation
  its weights give to DQreg's objective (0.01 relative), as damped least squares does with a
  Jacobian, relative to the local model's gain over the min(m, 6 n) directions that move the
  points (`reports/hyper-redundancy`, kmf-damped-over-all-actuators). Without it kmf reaches
  as many targets on every cell but three: on snake20 99 against 100 % with the end effector
  and 88 % [80, 93] against 89 % with three points (3 targets reached by kmf alone, 2 by
  kmf-undamped alone), on the Panda's end effector 100 against 99 % (target 54). It takes as
  many steps or more: snake20 49 against 47.5 (end effector) and 79 against 76; kmf9 23
  against 22 (end effector) and 25 against 23; the Panda 23 against 20 and 19 against 17;
  iiwa14's end effector 24 against 23; within half a step elsewhere. Near a target a local
  model credits moves along a redundant robot's self-motion with displacements they do not
  make (`reports/precision`, `benchmarks/near_target_steps.py`).

  **The posture damping** (`reports/hyper-redundancy`: kmf damps where the actuation takes
  the robot, measured from where it started, 0.02 times (m - r) / r, r = min(m, 6 n), fading
  within DQdist 0.15 of the target). It is 0 where the points take every direction (three
  points on every robot here but snake20, where it is 0.11; ur5's and planar2's end
  effectors) and 1/6, 0.5 and 2.33 for the end effectors of the 7-joint arms, kmf9 and
  snake20. `reports/hyper-redundancy` measures
  it: without it snake50 reaches 81 % [72, 87] of the targets with three points (kmf: 96 %).

  Moved since the previous run (kmf's positions first to 0.3 m, was 0.2; the kmf,
  kmf-undamped, kmf-with-discovery and screws cells rerun; median steps, end effector then
  three points): kmf on iiwa14 27 -> 23 and 22 -> 18, on the Panda 22 -> 20 (100 -> 99 %)
  and 20 -> 17, on kmf9 23 -> 22 and 25 -> 23, on ur5's three points 15 -> 14, on snake20
  46.5 -> 47.5 and 79 -> 76 (90 -> 89 %); kmf-undamped on iiwa14 27.5 -> 24 and 22 -> 18.5,
  on the Panda 24 -> 23 and 22 -> 19, on kmf9's end effector 26 -> 23, on snake20 49.5 -> 49
  (100 -> 99 %) and 84.5 -> 79 (90 -> 88 %); kmf-with-discovery on iiwa14 27 -> 24 and
  22 -> 18, on the Panda's three points 20 -> 17, on kmf9's end effector 28 -> 27, on
  snake20's three points 81.5 -> 79 (80 % in both); screws nothing, every episode as before.

seed: 0
robots: [kmf9, planar2, snake20, panda, ur5, iiwa14]
controllers:
  - {name: screws}
  - {name: kmf}
  - {name: kmf, label: kmf-undamped, params: {damping: {action: 0.0}}}
  - {name: kmf, label: kmf-with-discovery, params: {discovery: move, explore: {steps: 0}, model: {k_over_rank: null, k_over_actuators: 3}}}
  - {name: kmf-paper}
  - {name: broyden}
  - {name: oracle}
  - {name: oracle-servo}
tasks:
  - name: random-targets
    targets: {random: {count: 100, low: -1.0, high: 1.0, seed: 0}}
budget: 150
traces: summary  # per-step quartiles per cell, full steps of three episodes per cell
sigma: 0.03
sweep:
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee: [1.0]
      3-points: [0.34, 0.67, 1.0]
