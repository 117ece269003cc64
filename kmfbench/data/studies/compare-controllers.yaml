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
    arrangement against 87 and 88 %), on the Panda (100 against 73 % with the end effector,
    100 against 92 % with three points), on iiwa14's end effector (100 against 92 %), and on
    snake20's end effector (100 % [96, 100] against 82 % [73, 88]) and with three points
    (92 % [85, 96] against 54 % [44, 63]). Every failure of either ends at the budget; kmf's
    one outside snake20, on iiwa14 with three points (target 40, 99 against broyden's 98 %),
    ends with the end effector 15 mm and 125 degrees off (DQdist 1.04 from 1.29).
  - Its median steps are at most 0.8 x broyden's on three of the twelve pairs:
    - the Panda's end effector: 21.5 against 40 (0.54 x);
    - snake20 with three points: 73 against 131.5 (0.56 x);
    - iiwa14's end effector: 23 against 32.5 (0.71 x).

    Elsewhere:
    - 0.85 to 0.93 x on kmf9's end effector (22 against 26) and three points (23 against
      25), and with three points on iiwa14 (18 against 20), the Panda (16 against 18) and
      ur5 (13 against 14);
    - equal on planar2 with either arrangement;
    - 1.03 x on ur5's end effector (17.5 against 17) and 1.04 x on snake20's (43 against
      41.5).
  - What the traces show (the phase columns of results.csv, medians): broyden probes each
    actuator once (m steps). kmf does so where its local model needs every actuator's
    direction (m <= 6 n: three points of these arms, planar2, ur5); where fewer suffice (an
    end effector of more than 6 joints, snake20 with three points) it explores min(m, 6 n)
    orthogonal steps instead, and it explores again after a prediction that missed. Where
    kmf takes more steps it takes more control steps or re-explores:
    - ur5's end effector: 6 probes, 1 exploration and 10 control steps, against 6 and 11;
    - snake20's end effector: 13 exploration (6 at the start) and 29.5 control steps,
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

  - snake20's end effector: 100 % in 43 steps against 98 % in 71.5;
  - snake20 with three points: 92 against 83 %, 73 against 73.5 steps;
  - kmf9's end effector 22 against 27 steps, the Panda's 21.5 against 22 (100 % both);
    iiwa14's 23 in both.

  Where m <= 6 n the two run the same episodes.

  **The action damping** (kmf-undamped: kmf without it). kmf adds the size of the actuation
  its weights give to DQreg's objective (0.01 relative), as damped least squares does with a
  Jacobian, relative to the local model's gain over the min(m, 6 n) directions that move the
  points (`reports/hyper-redundancy`, kmf-damped-over-all-actuators). Without it kmf reaches
  as many targets on every cell but three, where it reaches fewer: snake20 with three points
  85 % [77, 91] against 92 % (8 targets reached by kmf alone, 1 by kmf-undamped alone),
  kmf9 with three points 99 against 100 % (target 3), iiwa14 with three points 98 against
  99 % (targets 21 and 40; kmf misses 40 too). It takes more steps on seven cells: snake20 44
  against 43 (end effector) and 78 against 73; kmf9 24 against 22 (end effector) and 24
  against 23; the Panda 23 against 21.5 and 18.5 against 16; iiwa14's end effector 25
  against 23; as many on iiwa14's and ur5's three points and on planar2, half a step fewer
  on ur5's end effector (17 against 17.5). Near a target a local model credits moves along
  a redundant robot's self-motion with displacements they do not make (`reports/precision`,
  `benchmarks/near_target_steps.py`).

  **The posture damping** (`reports/hyper-redundancy`: kmf damps where the actuation takes
  the robot, measured from where it started, 0.02 times (m - r) / r, r = min(m, 6 n), fading
  within DQdist 0.15 of the target). It is 0 where the points take every direction (three
  points on every robot here but snake20, where it is 0.11; ur5's and planar2's end
  effectors) and 1/6, 0.5 and 2.33 for the end effectors of the 7-joint arms, kmf9 and
  snake20. `reports/hyper-redundancy` measures
  it: without it snake50 reaches 87 % [79, 92] of the targets with three points (kmf: 96 %).

  Moved since the previous run (kmf's servo step to 0.2, was 0.15; the kmf, kmf-undamped,
  kmf-with-discovery and screws cells rerun, the others kept; median steps, end effector then
  three points): kmf on the Panda 20 -> 21.5 (99 -> 100 %: target 54 reached in 93 steps)
  and 17 -> 16, on ur5 18 -> 17.5 and 14 -> 13, on snake20 47.5 -> 43 and 76 -> 73
  (89 -> 92 %), iiwa14's three points 100 -> 99 % (target 40; 18 steps as before), kmf9 22
  and 23 as before; kmf-undamped on iiwa14 24 -> 25 and 18.5 -> 18 (100 -> 98 %), on the
  Panda's three points 19 -> 18.5, on kmf9 23 -> 24 and 25 -> 24 (100 -> 99 %), on ur5
  18 -> 17 and 14 -> 13, on snake20 49 -> 44 (99 -> 100 %; the one cell whose paired interval
  excludes 0: -5 [-10, -1.5]) and 79 -> 78 (88 -> 85 %); kmf-with-discovery on iiwa14's end
  effector 24 -> 23 and its three points 100 -> 99 % (target 40), on the Panda 23 -> 22 and
  17 -> 16, on ur5 18 -> 17.5 and 14 -> 13, on snake20 99 -> 98 % (71.5 steps as before)
  and 79 -> 73.5 (80 -> 83 %), kmf9 as before; planar2 as before for all three; screws
  nothing, every episode as before.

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
