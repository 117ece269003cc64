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
  - snake50: 100 % [96, 100], 54 [53, 57] against 100 % [96, 100], 54 [54, 55].

  The goal of 95 % is met on both snakes with both arrangements, every Wilson lower bound at
  96 %. The control steps after the moves number a median 3 to 4 (the oracle's 2 and 3), so
  the discovery moves are nearly all of it. Three points minus end effector (the difference of
  the medians with a percentile bootstrap 95 % interval, 2,000 resamples): snake20 -1 [-1, 0],
  snake50 0 [-1, +1]. More points do not take fewer steps, nor more: with a model of the
  whole robot, screws' steps are the moves and the largest joint move of the plan, whatever the
  points. The paragraphs below measure kmf (the local models screws falls back on).

  **Do more control points take fewer steps?** Success with its Wilson 95 % interval, then
  the median steps [quartiles] over all episodes, end effector against three points:

  - snake20, kmf: 100 % [96, 100], 21.5 [17.75, 26] against 100 % [96, 100], 38.5 [31, 45];
    broyden: 90 % [83, 94], 31 against 94 % [88, 97], 39.
  - snake50, kmf: 99 % [95, 100], 51.5 [39, 63] against 96 % [90, 98], 81.5 [72, 98.25];
    broyden 67 % [57, 75], 79.5 against 58 % [48, 67], 125.5.
  - kmf explores min(m, 6 n) orthogonal steps at the start (6 for the end effector, 18 for
    three points) and fits the latest min(m, 6 n) + 3 observations (9 or 21); it explores
    again where a prediction misses (a median 9 and 20 exploration steps in all on
    snake20, 11 and 34 on snake50).
  - The difference of the median steps, three points minus end effector, over all
    episodes (a failure counting 150), with a percentile bootstrap 95 % interval (2,000
    resamples, as `kmfbench compare`): snake20, kmf +17 [+12, +19.5] and broyden +8 [+4.5,
    +14]; snake50, kmf +30 [+23, +41] and broyden +46 [+23, +73]. Every interval lies
    above zero.
  - The paper's claim does not show here: three points take more steps than the end
    effector alone on both snakes, with both model-free controllers (kmf's local model of
    three points has 18 displacement dimensions to identify, the end effector's 6). The
    goal of 95 % for kmf is met on both snakes with both arrangements (snake50: 99 % and
    96 %, the Wilson lower bounds 95 and 90 %). kmf's 4 failures on snake50's three points
    all end at the budget, from targets farther than its successes' (start DQdist a median
    1.87 against 1.29), and so does its one with the end effector (1.98 against 1.29; it
    stalls at DQdist 0.06, 103 mm and 3.6 degrees off); `python benchmarks/model_miss.py
    --study hyper-redundancy --cell 28 --episodes 100` measures how far its local model
    misses its steps with three points.

  **The posture damping** (kmf-without-posture-damping: kmf without it). kmf damps, beside
  the actuation's size, where the actuation takes the robot, measured from where it started
  (`posture`: 0.02 times (m - r) / r, r = min(m, 6 n), relative as the action damping, and
  fading in proportion to the square of the distance left within DQdist 0.15 of the target).
  Without it snake50 reaches 87 % [79, 92] of the targets with three points, in 92 steps
  (kmf: 96 %, in 81.5), and 98 % [93, 99] with the end effector, in 44.5 steps (kmf: 99 %, in
  51.5: the damping costs the end effector 7 steps and buys one target net); of kmf's targets
  it misses 10 and 2 and reaches 1 and 1 that kmf misses. On snake20 the two are within 2
  steps of each other at 100 %. (m - r) / r makes the damping 0 where the points take every
  direction (kmf9, the Panda, iiwa14 and ur5 with three points, ur5's end effector), 1/6 for
  a 7-joint arm's end effector, 0.11 for snake20's three points, 1.78 for snake50's and 7.3
  for snake50's end effector. It holds the robot near where it started, not near the
  targets' joint vectors.

  **The damping relative to the directions that move the points** (kmf-damped-over-all-actuators:
  kmf with `damping: {scale: actuators}`, its action damping relative to the local model's
  mean squared gain over all m actuator directions, where kmf's is relative to the gain over
  the min(m, 6 n) directions that move the points, m / min(m, 6 n) times as large): on
  snake50 it reaches 97 % [92, 99] with the end effector and 93 % [86, 97] with three
  points, in 53 and 83.5 steps (kmf: 99 and 96 %, in 51.5 and 81.5). Over all actuators, a
  50-joint snake's end effector is damped 6/50 as much as a 6-joint arm's with the same
  gains. On snake20 both reach every target, it in 21 and 36 steps (kmf: 21.5 and 38.5).

  **Positions first, ended on a stall** (kmf-positions-until-reach: kmf whose positions-first
  phase lasts until every point is within 0.3 m of its target's position; kmf also ends it
  when it stalls, `reports/panda-start`): on snake50 it reaches 96 % [90, 98] with the end
  effector and 94 % [88, 97] with three points, in 60.5 and 86 steps (kmf: 99 and 96 %, in
  51.5 and 81.5); its 4 end-effector failures start nearer their targets than its successes
  (DQdist a median 0.63 against 1.38) and end at the budget at DQdist 0.08 to 0.74. On
  snake20 the two are within a step of each other, at 100 %.

  **Exploration instead of discovery** (kmf-with-discovery: kmf moving each actuator once,
  then fitting the latest m + 3 observations): on snake50 it reaches 25 % [18, 34] with the
  end effector and 46 % [37, 56] with three points, in 150 steps with either; on snake20 100
  and 100 %, in 47 and 40 steps. Its 50 discovery moves cost a third of the budget, and it fits
  53 observations to kmf's 9 or 21. kmf's fused fit needs S only to choose its point, and on
  a chain the last point moves with every actuator: where m > 6 n it makes no discovery
  moves.

  **The action damping** (kmf-undamped: kmf without it, with the posture damping): snake20
  100 % with either arrangement without it and with it, in 21.5 and 35 steps (kmf: 21.5 and
  38.5); snake50's end effector 98 % [93, 99] without it (its two failures end at the budget
  at DQdist 0.05 and 0.06), 99 % with it, in 54 and 51.5 steps; with three points 95 % [89,
  98] without it, 96 % with it, in 85 and 81.5 steps (`python
  benchmarks/near_target_steps.py --report reports/hyper-redundancy --sigma 0.03 --near 0.1`
  measures the actuation along the self-motion against the true Jacobian).

  Moved since the previous run (kmf's servo step to 0.2, was 0.15; the kmf, kmf-variant
  and screws cells rerun, the broyden and oracle cells kept; median steps, end effector then
  three points): paired intervals that exclude 0: kmf on snake50's end effector 57.5 -> 51.5
  steps (100 -> 99 %), kmf-positions-until-reach there 72 -> 60.5 (97 -> 96 %, 3 -> 4
  failures). Other quoted numbers: kmf on snake20 23 -> 21.5 and 37.5 -> 38.5, on snake50's
  three points 81.5 as before (the differences +14.5 -> +17 and +24 -> +30, exploration 8 ->
  9 and 21 -> 20 on snake20, 10 -> 11 and 32 -> 34 on snake50); kmf-without-posture-damping
  on snake50 94 -> 98 % (46 -> 44.5) and 81 -> 87 % (96.5 -> 92 steps);
  kmf-damped-over-all-actuators on snake50 100 -> 97 % (53 both) and 94 -> 93 % (85 ->
  83.5), on snake20 22 -> 21 and 37 -> 36; kmf-positions-until-reach on snake50's three
  points 91 -> 86 (94 % both); kmf-with-discovery on snake50's three points 47 -> 46 %,
  snake20's 39 -> 40; kmf-undamped on snake20 24 -> 21.5 and 36.5 -> 35, on snake50 99 ->
  98 % (55.5 -> 54) and 86 -> 85. No success rate's paired interval excludes 0. screws
  nothing, every episode as before.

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
