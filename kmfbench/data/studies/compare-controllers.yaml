name: compare-controllers
description: >
  KMF beside its two baselines on every bundled robot: screws (the tuned default) and
  kmf-paper (the paper's structure: k = 4, averaged), broyden (model-free Jacobian
  estimation, the strongest simple peer), and the model-based references oracle (inverse
  kinematics with the true model, then joint-space steps: the floor of the step counts) and
  oracle-servo (damped least squares with the true Jacobian). Two arrangements: the end effector alone, and
  three points along the chain (the links ending a third, two thirds and all of the
  joints; planar2 has two). 100 random reachable targets per robot: the poses at joint
  vectors drawn uniformly in [-1, 1] rad per joint, within the joint limits, from the zero
  configuration (clamped into the limits). Budget 150 steps.
notes: |
  **screws against broyden.** screws makes the discovery moves on every robot, reads them as the
  robot's product of exponentials, solves inverse kinematics on it and moves along the
  straight line in joint space to the solution (`kmfbench/controllers/screws.py`, its docstring).
  Success with its Wilson 95 % interval, median steps over all episodes (a failure counting 150):

  - screws reaches 100 % [96, 100] of the targets on every robot and arrangement but snake20 with
    three points, 98 % [93, 99] (broyden 54 % [44, 63]): at least broyden's everywhere.
  - Its median steps are at most 0.8 x broyden's on ten of the twelve pairs: kmf9 14 against
    25 (three points) and 14 against 26 (end effector); the Panda 13 against 18 (0.72 x) and 15
    against 40; ur5 11 against 14 (0.79 x) and 11 against 17; iiwa14 12 against 20 and 13
    against 34; snake20 26 against 123.5 and 27 against 41.5 (0.65 x).
  - The other two are planar2's, 6 against 6: both make the 2 discovery moves and then take
    the planning oracle's 4 steps; 0.8 x broyden's is 4.8, fewer steps than the oracle's after
    the two moves. The goal is met on every pair but planar2's, where no controller that
    moves each actuator once before it knows the robot can meet it.
  - Where screws' steps go: m discovery moves (one more where a limit stops one), then a median
    5 control steps on kmf9, the Panda's three points, ur5 and iiwa14 with three points, 6 or
    7 on iiwa14's, the Panda's and snake20's end effectors and snake20's three points: the
    largest joint move of the plan at 0.2 rad per step, as the oracle's 5.

  **kmf against broyden** (the local models that screws falls back on, the default before
  it; success with its Wilson 95 % interval; median steps over all episodes, a failure
  counting 150):

  - kmf succeeds at least as often as broyden on every robot and arrangement, and more
    often beyond the intervals on kmf9 (100 % with either arrangement against 87 and 88 %),
    on the Panda's end effector (100 against 72 %) and iiwa14's (100 against 92 %), and on
    snake20's end effector (100 % [96, 100] against 83 % [74, 89]) and with three points
    (87 % [79, 92] against 54 % [44, 63]).
  - Its median steps are at most 0.8 x broyden's on two of the twelve pairs:
    - the Panda's end effector: 22 against 40 (0.55 x);
    - snake20 with three points: 77 against 123.5 (0.62 x).

    Elsewhere:
    - 0.88 x on iiwa14's end effector (30 against 34; 26.5, 0.78 x, in this study's previous
      run, commit e153928, without the posture damping);
    - 0.92 x on kmf9's end effector (24 against 26);
    - equal on kmf9 and ur5 with three points and on planar2's end effector;
    - 1.06 to 1.17 x on the Panda with three points (19 against 18), snake20's end effector
      (48 against 41.5), iiwa14 with three points (22 against 20), ur5's end effector (19
      against 17) and planar2 with three points (7 against 6).
  - What the traces show (the phase columns of results.csv): broyden probes each actuator
    once (m steps). kmf does so where its local model needs every actuator's direction (m
    <= 6 n: three points of these arms, planar2, ur5); where fewer suffice (an end effector
    of more than 6 joints, snake20 with three points) it explores min(m, 6 n) orthogonal
    steps instead, and it explores again after a prediction that missed. Where kmf takes
    more steps it takes more control steps or re-explores:
    - iiwa14 with three points: 7 probes, 1 exploration and 14.5 control steps, against
      broyden's 7 probes and 13 control steps;
    - ur5's end effector: 6 probes, 2 exploration and 11 control steps, against 6 and 11;
    - snake20's end effector: 12 exploration (6 at the start) and 35 control steps,
      against 20 probes and 21.5 control steps;
    - iiwa14's end effector: 9 exploration (6 at the start) and 20 control steps, against 7
      probes and 27 control steps.

    The goal (kmf's success at least broyden's and its median steps at most 0.8 x broyden's
    on every robot) is met for success, and for steps on two of the twelve robot and
    arrangement pairs. On planar2 it cannot be: the oracle with the true model takes 4
    steps, 0.67 x broyden's 6, and kmf's 2 discovery moves leave it 2.8 for 0.8 x.

  **Positions first, ended on a stall.** kmf fits the translations alone until every point
  is within 0.2 m of its target's position, or until that phase stalls (its rule:
  `reports/panda-start`, its notes). In this study's previous run (commit ca5704b, the phase
  without that end), kmf took:

  - on iiwa14, 30.5 steps with the end effector and 26 with three points (26.5 and 22 in
    the run before this one, commit e153928; now, with the posture damping, 30 and 22);
  - on snake20, 52 with the end effector (at 100 %; 44 in commit e153928, now 48) and 91.5
    with three points (at 79 %; 79 steps at 79 % in commit e153928, now 77 at 87 %).

  Elsewhere it moved by at most half a step. `reports/panda-start` and `reports/hyper-redundancy`
  (kmf-positions-until-reach) measure the same choice side by side.

  **Exploration instead of discovery** (kmf-with-discovery: kmf moving each actuator once to
  learn S, then fitting the latest m + 3 observations). kmf's fused fit needs S only to
  choose the point whose actuators it moves, and on a chain the last point moves with every
  actuator. Where m > 6 n kmf therefore makes no discovery moves but explores min(m, 6 n)
  orthogonal steps (as many as a local model of n points' displacements can use) and fits
  the latest min(m, 6 n) + 3 observations. Against kmf-with-discovery:

  - snake20's end effector: 100 % in 48 steps against 99 % in 72.5;
  - snake20 with three points: 87 against 82 %, 77 against 80 steps;
  - kmf9's end effector 24 against 28 steps, the Panda's 22 against 24, iiwa14's 30 against
    27.

  Where m <= 6 n nothing changes.

  **The action damping** (kmf-undamped: kmf without it). kmf adds the size of the actuation
  its weights give to DQreg's objective (0.01 relative), as damped least squares does with a
  Jacobian. Without it kmf reaches 99 % [95, 100] of snake20's targets with the end effector
  and 84 % [76, 90] with three points (100 and 87 % with it; in this study's previous run,
  commit e153928, without the posture damping, 90 and 78 % against 100 and 79 %). On the
  other cells the two reach the same targets, within 1.5 steps of each other (the Panda's end
  effector: 23 against 22; iiwa14's: 28.5 against 30). Near a
  target, a local model fitted to the recent moves credits moves along a redundant robot's
  self-motion with displacements they do not make; the damping keeps such moves small
  (`reports/precision`, `benchmarks/near_target_steps.py`). kmf makes it relative to the
  local model's gain over the min(m, 6 n) directions that move the points, m / min(m, 6 n)
  times what it is relative to the gain over all m actuators (`reports/hyper-redundancy`,
  kmf-damped-over-all-actuators). Against this study's previous run (commit e4718a2, the
  damping over all actuators) the end effectors of kmf9, snake20 and iiwa14 moved by a
  step at most (24 against 23, 44 against 45, 26.5 against 27) and snake20 with three
  points (20 / 18 times the damping) reached 79 % where it reached 84 %; on 100 other
  targets of that cell (one-off runs, seed 11) both reach 85 %.

  **The posture damping** (`reports/hyper-redundancy`: kmf damps where the actuation takes
  the robot, measured from where it started, 0.02 times (m - r) / r, r = min(m, 6 n), fading
  within DQdist 0.15 of the target). It is 0 where the points take every direction (three
  points on every arm here, ur5's and planar2's end effectors: those cells are unchanged) and
  1/6, 0.5 and 2.33 for the end effectors of the 7-joint arms, kmf9 and snake20. Against this
  study's previous run (commit e153928, without it): snake20 with three points 79 -> 87 %,
  79 -> 77 steps; snake20's end effector 44 -> 48 steps, iiwa14's 26.5 -> 30, kmf9's and the
  Panda's the same medians (24, 22), all at 100 %. On 100 other targets (one-off runs, seed
  11) with and without it: snake20's end effector 100 % in 55 steps against 96 % in 47,
  with three points 86 % in 78 against 85 % in 85; kmf9's, the Panda's and iiwa14's end
  effectors 25, 22 and 26 steps against 23, 22 and 25, all at 100 %. It costs the end
  effectors of redundant arms up to 3.5 steps here, and buys the snakes' targets
  (`reports/hyper-redundancy`: snake50 with three points 82 -> 98 %).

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
