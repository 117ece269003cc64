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
  the median steps [quartiles] over all episodes, end effector against three points:

  - snake20, kmf: 100 % [96, 100], 40 [32.75, 50] against 100 % [96, 100], 38.5 [32.75,
    50]: the same success in steps that overlap; broyden: 90 % [83, 94], 31 against 94 %
    [88, 97], 39.
  - snake50, kmf: 50 % [40, 60], 148 against 38 % [29, 48], 150 (the budget); broyden 68 %
    [58, 76] against 55 % [45, 64]. 50 actuators cost 50 discovery steps, and kmf then
    re-explores (a median 44.5 exploration steps with the end effector, 34.5 with three
    points): its predictions of the displacements miss by more than the re-exploration
    threshold; with no re-exploration, a smaller discovery move, a larger ridge or a larger
    local model (m + 10 to m + 50 observations) its end effector reached 30 to 44 % of
    these targets in one-off runs without the action damping, no more.
  - The difference of the median steps, three points minus end effector, over all
    episodes (a failure counting 150), with a percentile bootstrap 95 % interval (2,000
    resamples, as `kmfbench compare`): snake20, kmf -1.5 [-5.5, +5.5] and broyden +8
    [+4.5, +14]; snake50, kmf +2 [0, +15] and broyden +50 [+24, +77]. No interval lies
    below zero.
  - The paper's claim does not show here: on snake20 three points reach as many targets in
    as many steps, on snake50 fewer. The goal of 95 % for kmf is met on snake20 with both
    arrangements (on 200 other targets of this kind, in one-off runs, its end effector
    reached 98.5 %, 88 % without the action damping), not on snake50.
  - **The action damping** (kmf-undamped: kmf without it): snake20's end effector 93 % [86,
    97] without it, 100 % with it; snake50's 38 % and 50 %; with three points 100 % and
    33 % without it (100 and 38 % with it). Where the undamped end effector's failures stall
    (`python benchmarks/near_target_steps.py --report reports/hyper-redundancy --sigma 0.03
    --near 0.1`): on snake20, 5 of its 7 failures come within DQdist 0.1 of the target;
    there, a median 54 % of their control steps take the end effector farther away (none
    in the successful episodes), and their actuation lies mostly in the null space of the
    true Jacobian (a median part of 0.96, against 0.78 in the successful episodes and 0.84
    for a direction drawn at random). On snake50, 52 of kmf-undamped's 62 failures and 43
    of kmf's 50 never come within 0.1 of the target.

seed: 0
robots: [snake20, snake50]
controllers:
  - {name: kmf}
  - {name: kmf, label: kmf-undamped, params: {action_damping: 0.0}}
  - {name: kmf, label: kmf-with-discovery, params: {discovery: move, explore_steps: 0, k_over_rank: null, k_over_actuators: 3}}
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
