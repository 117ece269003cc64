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
  screws; kmf (the paper's local models at their best); and the baselines broyden
  (model-free), oracle (inverse kinematics with the true model, then joint-space steps)
  and oracle-servo (damped least squares with the true Jacobian), on the same targets.
notes: |
  **Which reading of the paper reaches its 82 %** (Wilson 95 % intervals):

  - *The target range.* The paper's printed target (Section 5.1) starts about as far from
    home as the median +-0.5 rad target (`tests/test_kmf.py`; the start-distance table, end
    effector: 0.41; 0.76 at +-1 rad). As printed, kmf-paper reaches 93, 66 and 32 % at +-0.25,
    +-0.5 and +-1 rad.
  - *Eq. 26.* As printed, the joints that move only the end effector get a third of its
    actuation (`averaging: per_point`); dividing per actuator lifts kmf-paper to
    92 % [85, 96] at +-0.5 rad and 73 % [64, 81] at +-1 rad.
  - *Discovery.* S given by the simulator, as in the paper, moves the rate only within
    noise (77 % [68, 84] at +-0.5 rad, 28 % at +-1 rad), but saves steps (median 85
    against 106 at +-0.5 rad).

  The intervals that hold 82 % are kmf-paper-given's at +-0.5 rad and kmf-paper-reading's
  (both readings) at +-1 rad, 80 % [71, 87]; at +-0.5 rad kmf-paper-reading reaches
  94 % [88, 97]. The fused mode (eq. 29, one fit for all three points) stays far below:
  48, 22 and 5 %. Every failure runs out of the budget; kmf-paper's failures stall a median
  DQdist 0.08 from target; in the averaged modes nearly every prediction misses and
  re-explores, so two of three steps explore. screws and kmf reach 100 % at every range
  (median 11, 12, 14 and 11, 14, 23 steps), broyden 88 % at +-1 rad.

  Moved since the previous run (kmf's servo step to 0.2, was 0.15; the kmf and screws cells
  rerun, the others kept): no quoted number; kmf reaches 100 % at every range in a median 11,
  14 and 23 steps as before (36, 50 and 76 of its 100 episodes per range end in another
  number of steps, every paired interval of the median holds 0); screws nothing, every
  episode as before.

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
