name: compare-controllers
description: >
  KMF beside its two baselines on every bundled robot: kmf (the tuned default) and
  kmf-paper (the paper's structure: k = 4, averaged), broyden (model-free Jacobian
  estimation, the strongest simple peer), and the model-based references oracle (inverse
  kinematics with the true model, then joint-space steps: the floor of the step counts) and
  oracle-servo (damped least squares with the true Jacobian). Two arrangements: the end effector alone, and
  three points along the chain (the links ending a third, two thirds and all of the
  joints; planar2 has two). 100 random reachable targets per robot: the poses at joint
  vectors drawn uniformly in [-1, 1] rad per joint, within the joint limits, from the zero
  configuration (clamped into the limits). Budget 150 steps.
notes: |
  **kmf against broyden** (success with its Wilson 95 % interval; median steps over all
  episodes, a failure counting 150):

  - kmf succeeds at least as often as broyden on every robot and arrangement, and more
    often beyond the intervals on kmf9 (100 % with either arrangement against 87 and 88 %),
    on the Panda's end effector (100 against 72 %) and iiwa14's (100 against 90 %), and on
    snake20's end effector (100 % [96, 100] against 82 % [73, 88]) and with three points
    (79 % [70, 86] against 55 % [45, 64]).
  - Its median steps are at most 0.8 x broyden's on three of the twelve pairs:
    - the Panda's end effector: 22 against 40 (0.55 x);
    - snake20 with three points: 79 against 122 (0.65 x);
    - iiwa14's end effector: 26.5 against 34 (0.78 x).

    Elsewhere:
    - 0.92 x on kmf9's end effector (24 against 26);
    - equal on kmf9 and ur5 with three points and on planar2's end effector;
    - 1.06 to 1.17 x on the Panda with three points (19 against 18), snake20's end effector
      (44 against 41.5), iiwa14 with three points (22 against 20), ur5's end effector (19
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
    - snake20's end effector: 13 exploration (6 at the start) and 30 control steps,
      against 20 probes and 21.5 control steps.

    The goal (kmf's success at least broyden's and its median steps at most 0.8 x broyden's
    on every robot) is met for success, and for steps on three of the twelve robot and
    arrangement pairs.

  **Positions first, ended on a stall.** kmf fits the translations alone until every point
  is within 0.2 m of its target's position, or until that phase stalls (its rule:
  `reports/panda-start`, its notes). In this study's previous run (commit ca5704b, the phase
  without that end), kmf took:

  - on iiwa14, 30.5 steps with the end effector and 26 with three points (now 26.5 and 22);
  - on snake20, 52 with the end effector (at 100 %, as now: 44) and 91.5 with three points
    (at 79 %; now 79 steps at 79 %).

  Elsewhere it moved by at most half a step. `reports/panda-start` and `reports/hyper-redundancy`
  (kmf-positions-until-reach) measure the same choice side by side.

  **Exploration instead of discovery** (kmf-with-discovery: kmf moving each actuator once to
  learn S, then fitting the latest m + 3 observations). kmf's fused fit needs S only to
  choose the point whose actuators it moves, and on a chain the last point moves with every
  actuator. Where m > 6 n kmf therefore makes no discovery moves but explores min(m, 6 n)
  orthogonal steps (as many as a local model of n points' displacements can use) and fits
  the latest min(m, 6 n) + 3 observations. Against kmf-with-discovery:

  - snake20's end effector: 100 % in 44 steps against 98 % in 70;
  - snake20 with three points: 79 against 79 %, 79 against 87 steps;
  - kmf9's end effector 24 against 27 steps, the Panda's 22 against 24, iiwa14's 26.5 against
    26.5.

  Where m <= 6 n nothing changes.

  **The action damping** (kmf-undamped: kmf without it). kmf adds the size of the actuation
  its weights give to DQreg's objective (0.01 relative), as damped least squares does with a
  Jacobian. Without it kmf reaches 90 % [83, 95] of snake20's targets with the end effector
  and 78 % [69, 85] with three points (100 and 79 % with it). On the other cells the two
  reach the same targets but one (iiwa14's end effector: 99 %), the undamped one taking up
  to 3.5 steps more (kmf9's, the Panda's and iiwa14's end effector: 26 against 24, 25 against
  22, 30 against 26.5); on planar2 with three points it takes half a step fewer. Near a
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

seed: 0
robots: [kmf9, planar2, snake20, panda, ur5, iiwa14]
controllers:
  - {name: kmf}
  - {name: kmf, label: kmf-undamped, params: {action_damping: 0.0}}
  - {name: kmf, label: kmf-with-discovery, params: {discovery: move, explore_steps: 0, k_over_rank: null, k_over_actuators: 3}}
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
