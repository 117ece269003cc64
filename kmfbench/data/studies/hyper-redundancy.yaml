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

  - snake20, kmf: 100 % [96, 100], 23 [17, 29.75] against 100 % [96, 100], 42 [32.75, 50];
    broyden: 90 % [83, 94], 31 against 94 % [88, 97], 39.
  - snake50, kmf: 99 % [95, 100], 48 [36, 66.25] against 82 % [73, 88], 91.5 [73.75, 129.75];
    broyden 68 % [58, 76], 79.5 against 57 % [47, 66], 127.5.
  - kmf explores min(m, 6 n) orthogonal steps at the start (6 for the end effector, 18 for
    three points) and fits the latest min(m, 6 n) + 3 observations (9 or 21); it explores
    again where a prediction misses (a median 9 and 21 exploration steps in all on snake20,
    12 and 37.5 on snake50).
  - The difference of the median steps, three points minus end effector, over all
    episodes (a failure counting 150), with a percentile bootstrap 95 % interval (2,000
    resamples, as `kmfbench compare`): snake20, kmf +19 [+16.5, +22.5] and broyden +8 [+4.5,
    +14]; snake50, kmf +43.5 [+36, +52.5] and broyden +48 [+24, +75.5]. Every interval lies
    above zero.
  - The paper's claim does not show here: three points take more steps than the end
    effector alone on both snakes, with both model-free controllers (kmf's local model of
    three points has 18 displacement dimensions to identify, the end effector's 6). The
    goal of 95 % for kmf is met on snake20 with both arrangements and on snake50 with the
    end effector (99 %), not with three points (82 %). On 100 other targets of this kind
    (one-off runs, seed 11) snake50 reached 98 % with the end effector and 74 % with three
    points.
  - Where snake50's three-point steps go (`python benchmarks/model_miss.py --study
    hyper-redundancy --cell 21 --episodes 100`, its first 100 targets, grouped by the worst
    point's DQdist before a step): kmf spends 58.7 steps per episode beyond 0.3, 19.8 between
    0.1 and 0.3 and 21.9 within 0.1, the servo with the true Jacobian 10.9, 1.6 and 9.9 (93 %
    reached). kmf's local model misses a control step's displacement by a median 0.52 of it
    beyond 0.3 and 1.69 within 0.1; a least-squares Jacobian on the same 21 neighbours
    misses as much (0.51 and 1.62), the true Jacobian's first order 0.05: 21 observations
    of 50 actuators do not hold the directions its steps take.

  **The damping relative to the directions that move the points** (kmf-damped-over-all-actuators:
  kmf with `damping_scale: actuators`, its action damping relative to the local model's mean
  squared gain over all m actuator directions, where kmf's is relative to the gain over the
  min(m, 6 n) directions that move the points, m / min(m, 6 n) times as large): on snake50
  it reaches 91 % [84, 95] with the end effector and 75 % [66, 82] with three points, in 52
  and 95 steps (kmf: 99 and 82 %, in 48 and 91.5). Over all actuators, a 50-joint snake's end
  effector is damped 6/50 as much as a 6-joint arm's with the same gains. On snake20 the
  two are within a step of each other at the same success. On the 100 other targets
  (seed 11) snake50 reached 92 and 75 % with the damping over all actuators, 98 and 74 %
  with kmf's.

  **Positions first, ended on a stall** (kmf-positions-until-reach: kmf whose positions-first
  phase lasts until every point is within 0.2 m of its target's position; kmf also ends it
  when it stalls, `reports/panda-start`): on snake50 it reaches 97 % [92, 99] with the end
  effector and 72 % [63, 80] with three points, in 54.5 and 112 steps (kmf: 99 and 82 %, in
  48 and 91.5). On snake20 the two are within a step of each other at the same success.

  **Exploration instead of discovery** (kmf-with-discovery: kmf moving each actuator once,
  then fitting the latest m + 3 observations): on snake50 it reaches 43 % [34, 53] with the
  end effector and 53 % [43, 62] with three points, in 150 and 144 steps; on snake20 99 and
  100 %, in 43 and 41 steps. Its 50 discovery moves cost a third of the budget, and its 53
  neighbours span a path too long for one linear model: one-off runs of an earlier kmf (its
  positions-first phase without the stall rule) with S given (no moves) but the same 53
  neighbours reached 70 and 57 % of snake50's targets, with 20 neighbours 88 and 63 %. kmf's
  fused fit needs S only to choose its point, and on a chain the last point moves with every
  actuator: where m > 6 n it makes no discovery moves.

  **The action damping** (kmf-undamped: kmf without it): snake20's end effector 96 % [90,
  98] without it, 100 % with it; snake50's 78 % [69, 85] and 99 %; with three points 98 and
  55 % without it (100 and 82 % with it). Where the undamped end effector's failures stall
  (`python benchmarks/near_target_steps.py --report reports/hyper-redundancy --sigma 0.03
  --near 0.1`): on snake20, all 4 of its failures come within DQdist 0.1 of the target;
  there, a median 64 % of their control steps take the end effector farther away (22 % in
  the successful episodes), and their actuation lies mostly in the null space of the true
  Jacobian (a median part of 0.99, against 0.89 in the successful episodes and 0.84 for a
  direction drawn at random). On snake50, 14 of kmf-undamped's 22 failures and kmf's one
  failure come within 0.1 of the target.

seed: 0
robots: [snake20, snake50]
controllers:
  - {name: kmf}
  - {name: kmf, label: kmf-undamped, params: {action_damping: 0.0}}
  - {name: kmf, label: kmf-damped-over-all-actuators, params: {damping_scale: actuators}}
  - {name: kmf, label: kmf-without-posture-damping, params: {posture: 0.0}}
  - {name: kmf, label: kmf-positions-until-reach, params: {position_patience: null}}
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
