name: robustness-10k
description: >
  The paper's robustness setting at scale: kmf9 with three control points (the ends of
  links 3, 6 and 9) reaching 10,000 random targets (the poses at joint vectors uniform in
  [-1, 1] rad) within 150 steps, from home; kmf and broyden (model-free), each with and
  without the positions-first phase, and oracle (inverse kinematics with the true model,
  then joint-space steps). Success is reported with its Wilson interval; where the
  episodes start and where the failures stall are in the tables and figures.
notes: |
  **Positions first.** Each of kmf9's segments (three joints) gives the link at its end the
  same rotation with the joint values (a + pi, -b, c + pi) as with (a, b, c), about 0.2 m
  away (`tests/test_robots.py`): a second solution for the rotation, where the distance
  has a local minimum near DQdist 0.1. A controller that follows the pose distance
  downhill from the start is led there when the rotation to make is large: without the
  positions-first phase (kmf-rotations-from-the-start) kmf fails 383 of the 10,000
  targets, and `python benchmarks/failure_kinds.py` finds 338 of them (88 %) ending with a
  segment in its other solution; 179 of the 361 targets whose worst point starts more than
  165 degrees off fail, 8 of the 4,889 that start within 90 degrees. The default kmf fits
  the translations alone, toward intermediate targets that keep the current rotations,
  until every point has come within 0.2 m of its target's position (the positions choose
  the solution), then the whole pose: 8 failures, 99.92 % [99.84, 99.96], in a median 28
  steps against 27 (9 discovery, 1 exploration, 17 control in the median episode). The
  goal of 99 % (Wilson lower bound 98.7 %) is met; the median of 20 steps is not: the
  servo with the true Jacobian toward the same intermediate targets needs 7 steps, kmf's
  local model 17 control steps and broyden's 16.
  The same phase in broyden (broyden-positions-first) lifts it from 90.4 % to 92.8 %: 536
  of its 717 failures still end in a segment's other solution (the phase helps kmf more than
  broyden; why is not measured here). The planning oracle, which solves inverse kinematics before it moves, reaches every target.
seed: 0
robots: [kmf9]
controllers:
  - {name: kmf}
  - {name: kmf, label: kmf-rotations-from-the-start, params: {position_first: null}}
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
