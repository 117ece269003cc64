name: hyper-redundancy
description: >
  The robots the paper is about: the 20- and 50-joint snakes (the kmf9 pattern), reaching
  100 random targets each (the poses at joint vectors uniform in [-0.5, 0.5] rad) with the
  end effector alone or with three points along the chain (the links ending a third, two
  thirds and all of it), within 150 steps from home. Do more control points take fewer
  steps (the paper's claim)? The table "Against" compares each controller with the study's
  first; the cells table gives each arrangement's steps with their quartiles.
notes: |
  **screws: the screws of its discovery moves.** screws moves each of the snake's joints once (20 or
  50 steps), reads the moves as the snake's product of exponentials, solves inverse
  kinematics on it and moves along the straight line in joint space to the solution. Success
  with its Wilson 95 % interval, median steps [quartiles], end effector against three points:

  - snake20: 100 % [96, 100], 24 [23, 25] against 100 % [96, 100], 23 [23, 23];
  - snake50: 100 % [96, 100], 54 [53, 57.25] against 100 % [96, 100], 54 [54, 56].

  The goal of 95 % is met on both snakes with both arrangements, every Wilson lower bound at
  96 %. The control steps after the moves number a median 3 to 4 (the oracle's 2 and 3), so
  the discovery moves are nearly all of it. Three points minus end effector (the difference of
  the medians with a percentile bootstrap 95 % interval, 2,000 resamples): snake20 -1 [-1, 0],
  snake50 0 [-1, +1]. More points do not take fewer steps, nor more: with a model of the
  whole robot, screws' steps are the moves and the largest joint move of the plan, whatever the
  points. The paragraphs below measure kmf (the local models screws falls back on, the
  default before it).

  **Do more control points take fewer steps?** Success with its Wilson 95 % interval, then
  the median steps [quartiles] over all episodes, end effector against three points:

  - snake20, kmf: 100 % [96, 100], 23.5 [19, 31.25] against 100 % [96, 100], 42.5 [30.75,
    50.25]; broyden: 90 % [83, 94], 31 against 95 % [89, 98], 39.
  - snake50, kmf: 99 % [95, 100], 58 [48.75, 73] against 98 % [93, 99], 81 [72.75, 95];
    broyden 67 % [57, 75], 79.5 against 56 % [46, 65], 130.5.
  - kmf explores min(m, 6 n) orthogonal steps at the start (6 for the end effector, 18 for
    three points) and fits the latest min(m, 6 n) + 3 observations (9 or 21); it explores
    again where a prediction misses (a median 8 and 21 exploration steps in all on snake20,
    10 and 30 on snake50).
  - The difference of the median steps, three points minus end effector, over all
    episodes (a failure counting 150), with a percentile bootstrap 95 % interval (2,000
    resamples, as `kmfbench compare`): snake20, kmf +19 [+15, +22] and broyden +8 [+4.5,
    +14]; snake50, kmf +23 [+18, +31] and broyden +51 [+24, +75.5]. Every interval lies
    above zero.
  - The paper's claim does not show here: three points take more steps than the end
    effector alone on both snakes, with both model-free controllers (kmf's local model of
    three points has 18 displacement dimensions to identify, the end effector's 6). The
    goal of 95 % for kmf is met on both snakes with both arrangements (snake50: 99 % and
    98 %). On other targets of this kind (one-off runs) snake50 reached 98 % with the end
    effector and 93 % with three points (100 targets, seed 11; 98 and 74 % without the
    posture damping below), and 98.5 and 95.5 % (200 targets, seed 13; 99 and 82 % without
    it).
  - Where snake50's three-point steps go (`python benchmarks/model_miss.py --study
    hyper-redundancy --cell 28 --episodes 100`, its first 100 targets, grouped by the worst
    point's DQdist before a step): kmf spends 51.1 steps per episode beyond 0.3, 14.9 between
    0.1 and 0.3 and 19.9 within 0.1, the servo with the true Jacobian 10.9, 1.6 and 9.9 (93 %
    reached). kmf's local model misses a control step's displacement by a median 0.48 of it
    beyond 0.3 and 1.60 within 0.1; a least-squares Jacobian on the same 21 neighbours
    misses as much (0.46 and 1.49), the true Jacobian's first order 0.03 and 0.05: 21
    observations of 50 actuators do not hold the directions its steps take.

  **The posture damping** (kmf-without-posture-damping: kmf without it). kmf damps, beside
  the actuation's size, where the actuation takes the robot, measured from where it started
  (`posture`: 0.02 times (m - r) / r, r = min(m, 6 n), relative as the action damping, and
  fading in proportion to the square of the distance left within DQdist 0.15 of the target).
  Without it snake50 reaches 82 % [73, 88] of the targets with three points, in 91.5 steps
  (kmf: 98 %, in 81), and 99 % with the end effector, in 48 steps (kmf: 99 %, in 58: the
  damping costs the end effector 10 steps). On snake20 the two are within a step of each
  other at the same success. kmf's local model, fitted to 21 recent moves of 50 actuators,
  credits self-motion with displacements it does not make, and without the damping the snake
  drifts, step by small step, into coils far from the targets' joint vectors (within 0.5
  rad): 40 of the 100 three-point episodes end with a joint beyond 1 rad, the 18 failures at
  a median largest joint of 1.72 rad; with it 14 do, at a median largest joint of 0.79 rad
  over all episodes (one-off runs of these cells). (m - r) / r makes the damping 0 where the
  points take every direction (kmf9, the Panda, iiwa14 and ur5 with three points, ur5's end
  effector: those episodes are unchanged), 1/6 for a 7-joint arm's end effector, 0.11 for
  snake20's three points, 1.78 for snake50's and 7.3 for snake50's end effector. Its weight
  and taper were chosen on snake50's three points, here and on the seed-11 targets, with
  kmf9's, the Panda's and snake20's end effectors (`reports/compare-controllers`,
  `reports/precision`) as the check that no other cell loses targets. The damping holds the
  robot near where it started, not near the targets' joint vectors: from a start pose drawn
  as the targets are (joints uniform in [-0.5, 0.5] rad, seed 5; one-off runs, 100 targets of
  seed 3), with and without it, snake50 reached 97 and 93 % with the end effector and 78 and
  55 % with three points, snake20 100 and 95 %, 100 and 99 % (targets farther from the start
  in joint space are harder for both).

  **The damping relative to the directions that move the points** (kmf-damped-over-all-actuators:
  kmf with `damping_scale: actuators`, its action damping relative to the local model's mean
  squared gain over all m actuator directions, where kmf's is relative to the gain over the
  min(m, 6 n) directions that move the points, m / min(m, 6 n) times as large): on snake50
  it reaches 99 % [95, 100] with the end effector and 96 % [90, 98] with three points, in
  57.5 and 86 steps (kmf: 99 and 98 %, in 58 and 81). Over all actuators, a 50-joint snake's
  end effector is damped 6/50 as much as a 6-joint arm's with the same gains. In this study's
  previous run (commit e153928, without the posture damping) it reached 91 and 75 %, kmf 99
  and 82 %: with the posture damping, which holds the snake near its start, the action
  damping's scale matters less. On snake20 the two are within a step of each other at the
  same success.

  **Positions first, ended on a stall** (kmf-positions-until-reach: kmf whose positions-first
  phase lasts until every point is within 0.2 m of its target's position; kmf also ends it
  when it stalls, `reports/panda-start`): on snake50 it reaches 95 % [89, 98] with the end
  effector and 91 % [84, 95] with three points, in 80.5 and 97.5 steps (kmf: 99 and 98 %, in
  58 and 81). On snake20 the two are within a step of each other, at 99 and 100 %.

  **Exploration instead of discovery** (kmf-with-discovery: kmf moving each actuator once,
  then fitting the latest m + 3 observations): on snake50 it reaches 23 % [16, 32] with the
  end effector and 50 % [40, 60] with three points, in 150 and 150 steps; on snake20 100 and
  100 %, in 47 and 40 steps. Its 50 discovery moves cost a third of the budget, and its 53
  neighbours span a path too long for one linear model: one-off runs of an earlier kmf (its
  positions-first phase without the stall rule) with S given (no moves) but the same 53
  neighbours reached 70 and 57 % of snake50's targets, with 20 neighbours 88 and 63 %. kmf's
  fused fit needs S only to choose its point, and on a chain the last point moves with every
  actuator: where m > 6 n it makes no discovery moves.

  **The action damping** (kmf-undamped: kmf without it, with the posture damping):
  snake20's end effector 100 % without it and with it; snake50's 98 % [93, 99] and 99 %;
  with three points 100 and 93 % [86, 97] without it (100 and 98 % with it). In this study's
  previous run (commit e153928, without the posture damping) the undamped end effector
  reached 96 % on snake20 and 78 % on snake50, with three points 98 and 55 %: its failures
  then stalled near the target, moving the snake along its self-motion (`python
  benchmarks/near_target_steps.py --report reports/hyper-redundancy --sigma 0.03 --near 0.1`
  measures that part of the actuation against the true Jacobian). The posture damping keeps
  such moves small as well: kmf-undamped's end effector now fails 2 of snake50's targets,
  one of them within 0.1 of it.

seed: 0
robots: [snake20, snake50]
controllers:
  - {name: screws}
  - {name: kmf}
  - {name: kmf, label: kmf-undamped, params: {damping: {action: 0.0}}}
  - {name: kmf, label: kmf-damped-over-all-actuators, params: {damping: {scale: actuators}}}
  - {name: kmf, label: kmf-without-posture-damping, params: {damping: {posture: 0.0, posture_taper: null}}}
  - {name: kmf, label: kmf-positions-until-reach, params: {positions: {patience: null}}}
  - {name: kmf, label: kmf-with-discovery, params: {discovery: move, explore: {steps: 0}, model: {k_over_rank: null, k_over_actuators: 3}}}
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
