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

  - kmf succeeds at least as often as broyden on every robot and arrangement but snake20's
    end effector (80 % [71, 87] against 82 % [73, 88], inside the intervals), and more
    often beyond the intervals on kmf9 (99 and 100 % against 87 and 88 %), on the Panda's
    end effector (99 against 72 %), iiwa14's (99 against 89 %) and snake20 with three
    points (70 against 54 %).
  - Its median steps are at most 0.8 x broyden's only on the Panda's end effector (26
    against 40); elsewhere they are 0.83 x (snake20, three points: 102 against 123) to
    1.3 x (iiwa14, three points: 26 against 20), equal on kmf9 with three points and on
    planar2's end effector, and 1.9 x on snake20's end effector (79 against 41.5).
  - What the traces show (the phase columns of results.csv): both spend the same discovery
    steps, one per actuator. Where kmf takes more steps it takes more control steps (the
    Panda with three points 12 against 10, iiwa14 with three points 19 against 13) or
    explores (kmf9: 2 or 3 exploration steps and 13 or 15 control steps against broyden's
    16 or 17, in the median), and on snake20 it re-explores: a median 21
    exploration steps with the end effector and 14.5 with three points, where its
    predictions for 20 actuators miss. The goal (kmf's success at least broyden's and its
    median steps at most 0.8 x broyden's on every robot) is not met.

seed: 0
robots: [kmf9, planar2, snake20, panda, ur5, iiwa14]
controllers:
  - {name: kmf}
  - {name: kmf, label: kmf-undamped, params: {action_damping: 0.0}}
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
