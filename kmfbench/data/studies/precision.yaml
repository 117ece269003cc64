name: precision
description: >
  How close is close: the success radius sigma swept over 0.03, 0.01, 0.003 and 0.001
  (DQdist; about 60, 20, 6 and 2 mm, or 3.4, 1.1, 0.34 and 0.11 degrees) on kmf9 and
  panda, with the end effector alone and with three points along the chain, 100 random
  targets each (the poses at joint vectors uniform in [-1, 1] rad, within the limits),
  within 150 steps from home.
notes: |
  **screws.** screws makes the discovery moves (9 on kmf9; 7 and a retry on the Panda, whose
  panda_joint4 is at its limit at home), reads them as the robot's product of exponentials,
  solves inverse kinematics on it and moves along the straight line in joint space to the
  solution, then takes damped least-squares steps on the model's Jacobian if it arrived short:
  its model is exact, so sigma costs it no steps. At every sigma down to 0.001 (about 2 mm):
  kmf9 100 % [96, 100] with three points and with the end effector, in 14 steps; the Panda
  100 % [96, 100] with three points in 13, and 99 % [95, 100] with the end effector in 15 (100 %
  at 0.03). The goal of 95 % at sigma 0.003 is met on both robots with both arrangements.
  The paragraphs below measure kmf (the local models screws falls back on, the default
  before it).

  **The excite move's taper.** kmf adds a 0.02 rad move along the least explored actuator
  direction to every control actuation, to keep its local model excited. kmf-untapered
  keeps that move at full size to the end: with three points it reaches 41 % [32, 51]
  (kmf9) and 17 % [11, 26] (panda) at sigma 0.003 and none at 0.001, since near the target
  the move is larger than sigma. kmf shrinks it in proportion to the distance left
  within DQdist 0.15 of the target: then kmf reaches 100 % [96, 100] with three points at
  every sigma on both robots (median 31 and 23 steps at 0.003).

  **The end effector alone, and the action damping.** kmf adds the size of the actuation
  its weights give to DQreg's objective (0.01 relative), as damped least squares does with
  a Jacobian; kmf-undamped does not. With the end effector alone kmf explores 6 orthogonal
  steps instead of moving each of its 9 or 7 actuators once, and fits the latest 9
  observations (`reports/compare-controllers`). At sigma 0.003 kmf's end effector reaches
  100 % [96, 100] on kmf9 (37 steps; 90 % [83, 94] undamped) and 100 % [96, 100] on the
  Panda (30.5 steps; 99 % undamped, in 32); at 0.001, 100 % and 97 % (86 and 93 % undamped).
  On 200 other targets of each robot (one-off runs, sigma 0.003) kmf reaches 99 % (kmf9) and
  97 % (the Panda). kmf's damping is relative to the local model's gain over the 6
  directions that move an end effector, 9/6 (kmf9) and 7/6 (Panda) times what it is
  relative to the gain over all actuators (`reports/hyper-redundancy`); against this
  study's previous run (commit e4718a2, the damping over all actuators) the end effectors'
  medians moved by 2 steps at most and their success by 2 points at most, upward.

  The posture damping (`reports/hyper-redundancy`: where the actuation takes the robot,
  measured from where it started, damped beside its size, 0.02 times (m - r) / r, r = min(m,
  6 n), fading within DQdist 0.15 of the target) is 0 with three points on both robots
  (those cells are unchanged) and 0.5 and 1/6 of that for kmf9's and the Panda's end
  effectors. Against this study's previous run (commit e153928, without it): the Panda's end
  effector at sigma 0.003 96 -> 100 %, 33 -> 30.5 steps, at 0.001 96 -> 97 %; kmf9's at
  100 % throughout, its medians 2.5 to 4 steps higher at sigma 0.01 and below (37 against
  33 steps at 0.003); kmf-undamped's end effector at 0.003 81 -> 90 % (kmf9) and 94 -> 99 %
  (the Panda).

  What the undamped failures near the target do: `python benchmarks/near_target_steps.py`
  measures kmf's control steps that start within DQdist 0.03 of the target against the
  true kinematics, which kmf never sees. In kmf-undamped's 10 failed episodes on kmf9 the
  actuation it commands lies almost wholly in the null space of the end effector's true
  Jacobian (a median part of 0.94), against 0.74 in its successful ones (a direction drawn
  at random: 0.58), and 61 % of those steps take the end effector farther from its target
  (25 % in the successful ones); the Panda's one undamped failure does not show it (0.26,
  against 0.42 and 0.38 at random). Its local model, fitted to the recent moves, credits joint motions
  that barely move the end effector with displacements they do not make: it moves the arm
  along its self-motion, and the observed displacement is a small part of the predicted
  one. The damping makes such moves costly: kmf's commands near the target lie 0.71
  (kmf9) and 0.38 (Panda) in the null space in the median successful episode, about as
  much as a random direction, and neither end effector fails a target.

  **The Panda's elbow and the limit escape.** The Panda starts at its zero configuration
  brought within the limits, panda_joint4 at -0.0698 rad, on the stretched side of the
  elbow's fold: the shoulder-wrist distance is largest at panda_joint4 = -0.467 rad, and a
  target bent further than -0.868 rad needs a distance that the stretched side gives only
  beyond the limit (`reports/panda-start`, its notes). A controller that follows the
  distance downhill stalls there, pressed against the limit: in this study's previous run
  (commit 2a628fd, kmf without the escape) 10 of the end effector's 11 failures at 0.003
  ended with panda_joint4 within 2 mrad of its upper limit, 7 to 29 mm from the target. kmf
  now escapes such a stall: after 4 control steps without a 5 % gain, an actuator that a
  joint limit cut in the last step moves 0.8 rad away from that limit (1.6 and then 3.2 rad
  at later escapes, three at most), and kmf descends again from there; the posture damping
  then holds the arm near where the escape took it, not near its start. At 0.003, 26 of the
  100 episodes escape at least once and all 26 reach the target: 100 % [96, 100], against
  kmf-no-escape's 93 % [86, 97] (at 0.001, 97 against 87 %). In this study's previous run
  (commit e153928, without the posture damping) 22 of 26 reached it, 96 % [90, 98] against
  90 %: of its 4 failures, all after three escapes, 2 ended at panda_joint4's upper limit
  again and 2 with panda_joint6 at its upper limit, where the 3.2 rad escapes took them.
  With three points the escape changes no cell's median here. On 200 other targets (one-off
  runs, sigma 0.003) the Panda's end effector reaches 97 % with the escape and 91 % without;
  from franka_ros's start pose, on the bent side, 100 % of this study's targets
  (`reports/panda-start`). The
  escape's size and count were chosen on these targets, the 200 others and the start pose's,
  among 0.4 and 0.8 rad, one to three escapes or no limit, and a patience of 4 or 8 steps.
  The goal of 95 % at sigma 0.003 is met with three points on both robots and with both end
  effectors (100 % [96, 100] each).

  Re-exploring after a step whose prediction missed by more than 0.8 of its size (a one-off
  variant of an earlier kmf, with discovery moves and without the damping) raised kmf9's
  end effector from 90 % to 98 % on these targets, but only from 90.5 % to 92.5 % on the
  200 others.

seed: 0
robots: [kmf9, panda]
controllers:
  - {name: screws}
  - {name: kmf}
  - {name: kmf, label: kmf-untapered, params: {explore: {excite_taper: null}}}
  - {name: kmf, label: kmf-undamped, params: {damping: {action: 0.0}}}
  - {name: kmf, label: kmf-no-escape, params: {escape: {distance: null}}}
  - {name: broyden}
  - {name: oracle}
tasks:
  - name: random-targets
    targets: {random: {count: 100, low: -1.0, high: 1.0, seed: 0}}
budget: 150
traces: summary
sweep:
  sigma:
    path: sigma
    values: [0.03, 0.01, 0.003, 0.001]
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee: [1.0]
      3-points: [0.34, 0.67, 1.0]
