name: paper-dof-sweep
description: >
  The paper's first experiment (Section 5.1, Table 2): one control point at the end
  effector of kmf9, the last 2 to 9 joints enabled, from home (all joints at zero) to the
  paper's target pose, position (0.4218, 0.0240, 0.0605) m and ZYX Euler angles
  (0.6202, -0.6009, 2.7578) rad (the pose of q8 = 0.7, q9 = -0.5 rad). Twenty seeds per
  cell where the paper reports one run. With one control point the averaged and fused
  modes of kmf-paper are the same algorithm: their rows agree. Beside them kmf (the paper's
  local models at their best), screws (a model-learning planner) and the baselines broyden
  (model-free), oracle (inverse kinematics with the true model) and oracle-servo (damped
  least squares with the true Jacobian).
notes: |
  **Steps against the paper's** (Table 2: 21, 40, 42, 35, 41, 76, 127 and 150 steps with 2 to
  9 joints, one run each; here the median of 20 seeds). kmf-paper takes 15, 16, 17, 19.5,
  19, 20, 22.5 and 22 steps, fewer than the paper's at every number of joints; it reaches the
  target in all 20 seeds but with 5, 6 (19 of 20) and 9 joints (17 of 20), whose failures
  all spend the budget ending just outside sigma (DQdist 0.0304 to 0.0329 against 0.03).
  kmf reaches every seed in 6, 9, 13, 12.5, 14, 12, 12.5 and 14 steps, broyden in 6 to 16,
  screws in 6 to 12 (the m discovery moves and 3 to 4 planned steps, the same in every seed),
  oracle in 4, oracle-servo in 3 or 4.

  Moved since the previous run (kmf's servo step to 0.2, was 0.15; the kmf and screws cells
  rerun, the others kept): kmf's median steps with 4, 5 and 6 joints 11 -> 13, 10 -> 12.5 and
  12 -> 14 (with 6 the one paired interval that excludes 0: +2 [+0.5, +5]), with 2, 3 and 7 to
  9 joints as before (6, 9, 12, 12.5 and 14), every seed reached as before; screws nothing,
  every episode as before.
seed: 0
robots: [kmf9]
controllers:
  - {name: kmf-paper, label: kmf-paper-averaged, params: {model: {combine: averaged}}}
  - {name: kmf-paper, label: kmf-paper-fused, params: {model: {combine: fused}}}
  - {name: screws}
  - {name: kmf}
  - {name: broyden}
  - {name: oracle}
  - {name: oracle-servo}
tasks:
  - name: paper-target
    control_points: [link_9]
    enabled: {last: 2}
    targets:
      poses:
        link_9: {xyz: [0.4218, 0.0240, 0.0605], euler_zyx: [0.6202, -0.6009, 2.7578]}
seeds: 20
budget: 150
traces: summary  # per-step quartiles per cell, full steps of three episodes per cell
sigma: 0.03
sweep:
  dof:
    path: tasks[0].enabled.last
    values: [2, 3, 4, 5, 6, 7, 8, 9]
reference:
  - source: "AlAttar, Cursi, Kormushev, Appl. Sci. 2021, Table 2"
    note: steps to reach, one run per number of enabled joints
    metric: steps
    controllers: [kmf-paper, kmf]
    values:
      - {match: {dof: 2}, value: 21}
      - {match: {dof: 3}, value: 40}
      - {match: {dof: 4}, value: 42}
      - {match: {dof: 5}, value: 35}
      - {match: {dof: 6}, value: 41}
      - {match: {dof: 7}, value: 76}
      - {match: {dof: 8}, value: 127}
      - {match: {dof: 9}, value: 150}
