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
    on the Panda's end effector (100 against 72 %) and iiwa14's (100 against 89 %), and on
    snake20's end effector (100 % [96, 100] against 82 % [73, 88]) and with three points
    (79 % [70, 86] against 54 % [44, 63]).
  - Its median steps are at most 0.8 x broyden's on the Panda's end effector (22.5 against
    40) and on snake20 with three points (91.5 against 123, 0.74 x); 0.88 x on kmf9's end
    effector (23 against 26) and 0.9 x on iiwa14's (30.5 against 34); equal on kmf9 and ur5
    with three points and on planar2's end effector; 1.06 to 1.17 x on the Panda with three
    points (19 against 18), on ur5's end effector (19 against 17) and on planar2 with three
    points (7 against 6); 1.25 x on snake20's end effector (52 against 41.5) and 1.3 x on
    iiwa14 with three points (26 against 20).
  - What the traces show (the phase columns of results.csv): broyden probes each actuator
    once (m steps). kmf does so where its local model needs every actuator's direction (m
    <= 6 n: three points of these arms, planar2, ur5); where fewer suffice (an end effector
    of more than 6 joints, snake20 with three points) it explores min(m, 6 n) orthogonal
    steps instead, and it explores again after a prediction that missed. Where kmf takes
    more steps it takes more control steps or re-explores: iiwa14 with three points, 7
    probes, 1 exploration and 19 control steps against broyden's 7 probes and 13 control
    steps; snake20's end effector, 14 exploration (6 at the start) and 38 control steps
    against 20 probes and 22 control steps. The goal (kmf's success at least broyden's and
    its median steps at most 0.8 x broyden's on every robot) is met for success, and for
    steps on two of the twelve robot and arrangement pairs.

  **Exploration instead of discovery** (kmf-with-discovery: kmf as it was before, moving
  each actuator once to learn S, then fitting the latest m + 3 observations; it reproduces
  that kmf's every episode). kmf's fused fit needs S only to choose the point whose
  actuators it moves, and on a chain the last point moves with every actuator: where m > 6 n
  kmf makes no discovery moves but explores min(m, 6 n) orthogonal steps (as many as a local
  model of n points' displacements can use) and fits the latest min(m, 6 n) + 3
  observations. On snake20's end effector this lifts success from 94 % [88, 97] to 100 % and
  cuts the median steps from 67.5 to 52; with three points 75 to 79 % and 96 to 91.5 steps;
  kmf9's end effector 26 to 23 steps, the Panda's 24 to 22.5; iiwa14's end effector takes 30.5
  steps against 29. Where m <= 6 n nothing changes.

  **The action damping** (kmf-undamped: kmf without it). kmf adds the size of the actuation
  its weights give to DQreg's objective (0.01 relative), as damped least squares does with
  a Jacobian. Without it kmf reaches 92 % [85, 96] of snake20's targets with the end
  effector and 72 % [63, 80] with three points (100 and 79 % with it), and 98 % on iiwa14's
  end effector (100 % with it); on the other cells the two are within a target of each
  other, the undamped one taking up to 3 steps more (kmf9's end effector: 26 against 23; on planar2 with three points half a step fewer).
  Near a target, a local model fitted to the recent moves credits moves along a redundant
  robot's self-motion with displacements they do not make; the damping keeps such moves
  small (`reports/precision`, `benchmarks/near_target_steps.py`).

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
