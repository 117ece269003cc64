name: hyper-redundancy
description: >
  The robots the paper is about: the 20- and 50-joint snakes (the kmf9 pattern), reaching
  100 random targets each (the poses at joint vectors uniform in [-0.5, 0.5] rad) with the
  end effector alone or with three points along the chain (the links ending a third, two
  thirds and all of it), within 150 steps from home. Do more control points take fewer
  steps (the paper's claim)? The table "Against" compares each controller with the study's
  first; the cells table gives each arrangement's steps with their quartiles.
notes: |
  **Do more control points take fewer steps?** Success with its Wilson 95 % interval, then
  the median steps [quartiles], end effector against three points:

  - snake20, kmf: 94 % [84, 98], 37 [32, 54] against 100 % [93, 100], 40 [31, 53.5]:
    three points reach at least as many targets, in steps that overlap; broyden: 96 %
    [87, 99], 30.5 against 92 % [81, 97], 37: no gain either.
  - snake50, kmf: 42 % [29, 56] against 28 % [17, 42], both at the 150-step budget in the
    median; broyden 68 % [54, 79] against 54 % [40, 67]. 50 actuators cost 50 discovery
    steps, and kmf then re-explores (a median 48 exploration steps with the end effector,
    38 with three points): its predictions of the displacements miss by more than the
    re-exploration threshold; with no re-exploration, a smaller discovery move, a larger
    ridge or a larger local model (m + 10 to m + 50 observations) its end effector reached
    30 to 44 % of these targets in one-off runs, no more.
  - The difference of the median steps, three points minus end effector, over all
    episodes (a failure counting 150), with a percentile bootstrap 95 % interval (2,000
    resamples, as `kmfbench compare`): snake20, kmf +3 [-5, +10] and broyden +6.5
    [+2.5, +22.5]; snake50, kmf 0 [0, +12.5] (both at the budget) and broyden +56
    [+11.5, +77]. No interval lies below zero.
  - The paper's claim does not show here: on snake20 three points reach as many targets in
    as many steps, on snake50 fewer. The goal of 95 % for kmf is met on snake20 with three
    points, missed by one episode of 50 with the end effector (94 %; 96 % with the fixed
    ridge of kmf before its adaptive ridge; on 200 other targets of this kind, in one-off
    runs, both reached 88 to 90 %), and not met on snake50.

seed: 0
robots: [snake20, snake50]
controllers:
  - {name: kmf}
  - {name: broyden}
  - {name: oracle}
tasks:
  - name: random-targets
    targets: {random: {count: 100, low: -0.5, high: 0.5, seed: 0}}
budget: 150
sigma: 0.03
traces: summary
sweep:
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee: [1.0]
      3-points: [0.34, 0.67, 1.0]
