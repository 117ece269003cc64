name: hyper-redundancy
description: >
  The robots the paper is about: the 20- and 50-joint snakes (the kmf9 pattern), reaching
  50 random targets each (the poses at joint vectors uniform in [-0.5, 0.5] rad) with the
  end effector alone or with three points along the chain (the links ending a third, two
  thirds and all of it), within 150 steps from home. Do more control points take fewer
  steps (the paper's claim)? The table "Against" compares each controller with the study's
  first; the cells table gives each arrangement's steps with their quartiles.
notes: |
  **Do more control points take fewer steps?** Success with its Wilson 95 % interval, then
  the median steps [quartiles], end effector against three points:

  - snake20, kmf: 92 % [81, 97], 41.5 [34, 74] against 100 % [93, 100], 39.5 [32, 52.5]:
    three points reach at least as many targets, in steps that overlap; broyden: 96 %
    [87, 99], 30.5 against 92 % [81, 97], 37: no gain.
  - snake50, kmf: 40 % [28, 54] against 16 % [8, 29], both at the 150-step budget in the
    median: 50 actuators cost 50 discovery steps, and the local model of m + 3 observations
    is still being gathered when the budget runs out; broyden 68 % against 54 %.
  - The paper's claim holds for kmf on snake20 in success, not in steps; on snake50 the
    budget, not the arrangement, decides. The goal of 95 % for kmf on both robots and
    both arrangements is met only by snake20 with three points (and within the interval
    with the end effector).

seed: 0
robots: [snake20, snake50]
controllers:
  - {name: kmf}
  - {name: broyden}
  - {name: oracle}
tasks:
  - name: random-targets
    targets: {random: {count: 50, low: -0.5, high: 0.5, seed: 0}}
budget: 150
sigma: 0.03
traces: summary
sweep:
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee: [1.0]
      3-points: [0.34, 0.67, 1.0]
