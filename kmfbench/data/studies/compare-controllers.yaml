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
    on snake20's end effector (94 % [88, 97] against 82 % [73, 88]) and with three points
    (75 against 54 %), on the Panda's end effector (100 against 72 %) and iiwa14's (100
    against 89 %).
  - Its median steps are at most 0.8 x broyden's on the Panda's end effector (24 against
    40) and on snake20 with three points (96 against 123, 0.78 x); elsewhere they are 0.85
    x (iiwa14's end effector: 29 against 34) to 1.3 x (iiwa14, three points: 26 against
    20), equal on kmf9, on planar2's end effector and on ur5 with three points, and 1.6 x
    on snake20's end effector (67.5 against 41.5).
  - What the traces show (the phase columns of results.csv): both spend the same discovery
    steps, one per actuator. Where kmf takes more steps it takes more control steps (iiwa14
    with three points 19 against 13, the Panda with three points 11 against 10) or
    explores (kmf9: 3 exploration steps and 13 or 14 control steps against broyden's 16 or
    17, in the median), and on snake20 it re-explores: a median 17 exploration steps with
    the end effector and 16 with three points, where its predictions for 20 actuators
    miss. The goal (kmf's success at least broyden's and its median steps at most 0.8 x
    broyden's on every robot) is met for success, and for steps on two of the twelve
    robot and arrangement pairs.

  **The action damping** (kmf-undamped: kmf without it). kmf adds the size of the actuation
  its weights give to DQreg's objective (0.01 relative), as damped least squares does with
  a Jacobian. Without it kmf reaches 80 % [71, 87] of snake20's targets with the end
  effector and 70 % [60, 78] with three points (94 and 75 % with it), and 99 % on kmf9's,
  the Panda's and iiwa14's end effector (100 % with it); on the other cells the two are
  within one target and 2.5 steps of each other. Near a target, a local model fitted to the
  recent moves credits moves along a redundant robot's self-motion with displacements they
  do not make; the damping keeps such moves small (`reports/precision`,
  `benchmarks/near_target_steps.py`).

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
