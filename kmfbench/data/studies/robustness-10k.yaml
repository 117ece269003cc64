name: robustness-10k
description: >
  The paper's robustness setting at scale: kmf9 with three control points (the ends of
  links 3, 6 and 9) reaching 10,000 random targets (the poses at joint vectors uniform in
  [-1, 1] rad) within 150 steps, from home; kmf, broyden (model-free) and oracle (inverse
  kinematics with the true model, then joint-space steps). Success is reported with its Wilson interval; where the
  episodes start and where the failures stall are in the tables and figures.
notes: |
  **Where kmf's failures end.** Each of kmf9's segments (three joints) gives the link at
  its end the same rotation with the joint values (a + pi, -b, c + pi) as with (a, b, c),
  about 0.2 m away (`tests/test_robots.py`): a second solution for the rotation where the
  distance has a local minimum near DQdist 0.1. `python benchmarks/failure_kinds.py` runs
  the failed episodes again and classes each segment's final joints against the target's:
  338 of kmf's 383 failures (88 %) end with at least one segment in its other solution
  (238 with the last one), and 793 of broyden's 963 (82 %). They stall there, at a worst
  point's DQdist of 0.09 (about 180 mm, the table below): a controller that follows the
  distance downhill from a local model does not climb out (broyden no more than kmf), and
  kmf's failures start far (worst-point DQdist 1.34 against 0.77 for the successes), where
  the rotation to make is largest. The goal of 99 % is not met; the planning oracle, which
  solves inverse kinematics before it moves, reaches every target.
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
