name: robustness-10k
description: >
  The paper's robustness setting at scale: kmf9 with three control points (the ends of
  links 3, 6 and 9) reaching 10,000 random targets (the poses at joint vectors uniform in
  [-1, 1] rad) within 150 steps, from home; screws and broyden (model-free), each with and
  without the positions-first phase, and oracle (inverse kinematics with the true model,
  then joint-space steps). Success is reported with its Wilson interval; where the
  episodes start and where the failures stall are in the tables and figures.
notes: |
  **screws plans on its screws.** screws makes the nine discovery moves, one joint at a time, and
  reads them as kmf9's product of exponentials: the ordered product of powers of the moves'
  screw displacements is the pose of every point at any joint vector (`kmfbench/controllers/screws.py`;
  `tests/test_screws.py` checks it against pytorch-kinematics). It solves inverse kinematics on
  that model (the oracle's Levenberg-Marquardt, point by point along the chain) and moves along
  the straight line in joint space to the solution, at most 0.2 rad per joint and step: all
  10,000 targets, 100 % [99.96, 100], in a median 14 steps (quartiles 14 and 14, 11 to 15): 9
  discovery and a median 5 control steps (2 to 6), where the planning oracle, which has the
  model without moving, takes 5. Both goals are met: success at least 99 % (Wilson lower
  bound at least 98.7 %) and a median of at most 20 steps. No episode fails, so no failure
  traits to list; positions first, which screws keeps, plays no part on the plan's straight line.
  The paragraphs below measure kmf, the local models that screws falls back on where its
  model mispredicts (and the default before it): 99.91 % in 25 steps.

  **Positions first.** Each of kmf9's segments (three joints) gives the link at its end the
  same rotation with the joint values (a + pi, -b, c + pi) as with (a, b, c), about 0.2 m
  away (`tests/test_robots.py`): a second solution for the rotation, where the distance
  has a local minimum near DQdist 0.1. A controller that follows the pose distance
  downhill from the start is led there when the rotation to make is large: without the
  positions-first phase (kmf-rotations-from-the-start) kmf fails 234 of the 10,000
  targets, and `python benchmarks/failure_kinds.py` finds 216 of them (92 %) ending with a
  segment in its other solution; 151 of the 361 targets whose worst point starts more than
  165 degrees off fail, none of the 4,889 that start within 90 degrees. kmf fits
  the translations alone, toward intermediate targets that keep the current rotations,
  until every point has come within 0.2 m of its target's position (the positions choose
  the solution), then the whole pose: 9 failures, 99.91 % [99.83, 99.95], in a median 25
  steps [quartiles 20, 29] (9 discovery, 2 exploration, 13 control in the median episode);
  7 of the 9 end with a segment in its other solution, 6 of them start more than 165
  degrees off. For kmf the goal of 99 % (Wilson lower bound 98.7 %) is met; the median of 20 steps
  is not: the servo with the true Jacobian toward the same intermediate targets needs 7
  steps, kmf's local model 13 control steps and 2 exploration steps, broyden's 16 control
  steps.

  **Where the steps go** (`python benchmarks/model_miss.py`, the first 300 targets): grouped
  by the worst point's DQdist to its target before a step, kmf spends 17.9 steps per
  episode beyond 0.3 (9 of them discovery), 4.35 between 0.1 and 0.3 and 3.55 within 0.1;
  the servo with the true Jacobian 4.5, 1.9 and 1.2. Within 0.1 kmf's local model predicts
  a control step's displacement with a median relative miss of 0.77 (0.51 between 0.1 and
  0.3, 0.19 beyond), the true Jacobian's first order with 0.036: the steps are linear
  enough, the model is not. A least-squares Jacobian fitted to the same 12 neighbours
  misses by 0.52 there: the latest moves, made on the way to the target, hold too little of
  the directions the last steps need. A one-off variant that took the steps within 0.3 by
  damped least squares on such a Jacobian (the latest 18 observations, older ones weighed
  less) took a median 24 steps against 25 on 500 targets.

  The same phase in broyden (broyden-positions-first, which also ends it on a stall as kmf
  does) lifts it from 90.4 % to 92.7 % (728 failures; in the previous run, commit fbd347a, whose
  damped least squares differed in the last bits, 90.3 % and 729 failures, 543 of them ending in
  a segment's other solution; the phase helps kmf more than
  broyden; why is not measured here). The planning oracle, which solves inverse kinematics
  before it moves, reaches every target.

  **The adaptive ridge and the action damping.** kmf's ridge starts at 0.01 and is halved,
  down to 1e-4, after each control step whose displacement its local model predicted within
  30 % (and doubled after a miss beyond 60 %): the last steps to the target may then use
  the directions the neighbours span least. With the fixed ridge of 0.01 and no action
  damping, the same study gave 8 failures (99.92 % [99.84, 99.96]) in a median 28 steps;
  with the adaptive ridge alone, 17 failures (99.83 % [99.73, 99.89]) in 25. The action
  damping (the actuation's size added to DQreg's objective, 0.01 relative) brings the
  failures back to 9 at the same 25 steps, and kmf-rotations-from-the-start from 462
  failures to 257 (234 in this run, whose last digits differ: see the README).
seed: 0
robots: [kmf9]
controllers:
  - {name: screws}
  - {name: kmf}
  - {name: kmf, label: kmf-rotations-from-the-start, params: {positions: {first: null}}}
  - {name: broyden}
  - {name: broyden, label: broyden-positions-first, params: {position_first: 0.2}}
  - {name: oracle}
tasks:
  - name: random-targets
    control_points: [link_3, link_6, link_9]
    targets: {random: {count: 10000, low: -1.0, high: 1.0, seed: 0}}
budget: 150
sigma: 0.03
traces: summary
shard_size: 1000
