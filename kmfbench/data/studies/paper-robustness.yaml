name: paper-robustness
description: >
  The paper's robustness experiment (Section 5.3): kmf9 with three control points (the
  ends of links 3, 6 and 9) reaching 100 random reachable targets within 150 steps, from
  home. Each target is the pose of the three points at a joint vector drawn uniformly in
  [-range, range] rad per joint; the paper says only "within its configuration space", so
  the range is swept (0.25, 0.5 and 1 rad: the same 100 draws, scaled). The paper reached
  82 of its 100. kmf-paper as printed in both combining modes; kmf-paper with each of the
  two other readings the paper leaves open (eq. 26 divided per actuator; S given by the
  simulator, as the paper's simulation did) and with both (kmf-paper-reading); the tuned
  screws; and the baselines broyden (model-free), oracle (inverse kinematics with the true
  model, then joint-space steps) and oracle-servo (damped least squares with the true
  Jacobian), on the same targets.
notes: |
  **Which reading of the paper reaches its 82 %.** Three choices the paper leaves open
  decide kmf-paper's success rate (the tables above; Wilson 95 % intervals):

  - *The target range.* The paper's one printed target (Section 5.1) lies DQdist 0.425
    from home (`tests/test_kmf.py`); joints uniform in +-0.5 rad start a median 0.41 away
    (the start-distance table), +-1 rad a median 0.76. At +-1 rad no reading of kmf-paper
    comes near 82 %.
  - *Eq. 26.* As printed, each point's actuation is zero-padded and the sum divided by the
    total eta, so the joints that move only the end effector get a third of its actuation
    (`averaging: per_point`); dividing each actuator's sum by the eta of the points it
    moves (`per_actuator`) lifts kmf-paper at +-0.5 rad from 73 % [64, 81] to 92 % [85, 96].
  - *Discovery.* The paper's simulation was given S (`discovery: given`); with eq. 26 as
    printed that gives 78 % [69, 85] at +-0.5 rad, an interval that contains 82 %.

  kmf-paper-reading (targets +-0.5 rad, eq. 26 per actuator, S given, every other choice
  as kmf-paper) reaches 94 % [88, 97], above the paper's 82 %; kmf-paper-given at +-0.5 rad
  is the reading whose interval holds the paper's number. The fused mode (eq. 29) stays
  far below in every reading: one weight vector over 4 neighbours cannot fit three points.
  screws (100 % at every range: 11, 12 and 14 steps at +-0.25, +-0.5 and +-1 rad), kmf and the baselines do not depend on these readings (they are the same
  rows at every range but for the targets).

seed: 0
robots: [kmf9]
controllers:
  - {name: kmf-paper, label: kmf-paper-averaged, params: {model: {combine: averaged}}}
  - {name: kmf-paper, label: kmf-paper-fused, params: {model: {combine: fused}}}
  - {name: kmf-paper, label: kmf-paper-per-actuator, params: {model: {combine: averaged, averaging: per_actuator}}}
  - {name: kmf-paper, label: kmf-paper-given, params: {model: {combine: averaged}, discovery: given}}
  - name: kmf-paper
    label: kmf-paper-reading
    params: {model: {combine: averaged, averaging: per_actuator}, discovery: given}
  - {name: screws}
  - {name: kmf}
  - {name: broyden}
  - {name: oracle}
  - {name: oracle-servo}
tasks:
  - name: random-targets
    control_points: [link_3, link_6, link_9]
    targets: {random: {count: 100, low: -1.0, high: 1.0, seed: 0}}
budget: 150
sigma: 0.03
traces: summary  # per-step quartiles per cell, full steps of three episodes per cell
sweep:
  range:
    path: "tasks[0].targets.random"
    values:
      "0.25": {count: 100, low: -0.25, high: 0.25, seed: 0}
      "0.5": {count: 100, low: -0.5, high: 0.5, seed: 0}
      "1.0": {count: 100, low: -1.0, high: 1.0, seed: 0}
reference:
  - source: "AlAttar, Cursi, Kormushev, Appl. Sci. 2021, Section 5.3"
    note: 82 of 100 random targets reached within 150 steps, one run
    metric: success_rate
    controllers: [kmf-paper, kmf]
    values:
      - {match: {}, value: 0.82}
