name: panda-start
description: >
  Where the Panda starts: kmfbench's home (the zero configuration within the limits, with
  panda_joint4 at its upper limit of -0.0698 rad, the elbow stretched) against the start
  pose of franka_ros (its move_to_start: [0, -pi/4, 0, -3 pi/4, 0, pi/2, pi/4]), on the
  100 random targets of the precision study (the poses at joint vectors uniform in [-1, 1]
  rad, within the limits), with the end effector alone and with three points along the
  chain, at sigma 0.03 and 0.003 (about 60 and 6 mm), within 150 steps.
notes: |
  **screws.** screws moves each joint once (from home a retry at panda_joint4's limit, whose value
  it learns), reads the moves as the Panda's product of exponentials, plans on it within the
  limits met and moves along the straight line in joint space. With three points it reaches
  100 % [96, 100] of the targets from either start at both sigmas, in 13 steps from home and
  16 from franka_ros's start pose; with the end effector 99 % [95, 100] (sigma 0.03) and
  93 % [86, 97] (0.003) from home, in 14 and 15 steps, and 100 and 99 % from the start pose:
  the moves (8 from home, 7 from the start pose) and the plan's largest joint move at 0.2 rad
  per step. A plan knows only the limits met so far, so a plan through another limit is cut
  there and made anew. Its 9 failures end at the budget without new moves (kmf never takes
  over), 6 to 16 mm off but for one target from home missed at both sigmas (105 mm). The
  paragraphs below measure kmf (the local models screws falls back on).

  **Why the start matters.** kmfbench starts every robot at its zero configuration, brought
  within its limits. On the Panda that puts panda_joint4 at its upper limit, -0.0698 rad,
  with the elbow almost stretched. The distance from the shoulder (link_1's origin) to the
  wrist (link_5's) depends on panda_joint4 alone. It is largest, 0.719 m, at -0.467 rad, so
  home lies on the stretched side of that fold: there it is 0.705 m, as on the bent side at
  -0.864 rad. A target whose elbow is bent further than -0.864 rad (17 of the 100 are) needs
  a shoulder-wrist distance that the stretched side gives only beyond the joint limit. A
  controller that follows the distance downhill from home can end with panda_joint4 pressed
  against the limit, a few millimetres off.

  - kmf moves a joint that a limit stopped 0.8 rad away from it once it has stalled there
    for 4 control steps (then 1.6 and 3.2 rad, three escapes at most: `reports/precision`,
    its notes, measures kmf without it): from home its end effector reaches 99 % [95, 100]
    at sigma 0.003; its one failure (target 72) ends at the budget 165 mm (113 degrees) off,
    panda_joint6 at its upper limit, 3.75 rad (the target's: 0.37). At sigma 0.03 it reaches
    every target, 100 % [96, 100]. screws' 7 failures at 0.003 have targets with
    panda_joint4 between -0.72 and -1.0 rad, 4 beyond -0.864.
  - With three points kmf reaches every target from home at both sigmas.
  - broyden's end effector reaches 73 % [64, 81] and 47 % [38, 57] from home (sigma 0.03,
    0.003).

  **From franka_ros's start pose** (panda_joint4 at -3 pi / 4, on the bent side), kmf's end
  effector reaches 100 % [96, 100] of the targets at sigma 0.03 in a median 24 steps and
  99 % [95, 100] at 0.003 in 33 (its one failure ends at the budget 6 mm off). kmf's
  posture damping (`reports/hyper-redundancy`) holds the arm near where it started, here the
  start pose, away from the targets' joint vectors (drawn around zero). broyden reaches
  83 % [74, 89] there at 0.003, in 27. kmf meets the precision goal (95 % at sigma 0.003)
  from both starts (99 % from each); screws' end effector only from the start pose.

  **Steps from the start pose.** The targets lie farther from it in joint space: the oracle
  needs 9 steps (10 with three points at 0.003), against 5 to 6 from home. kmf takes more
  steps than broyden there, screws fewer:

  | arrangement, sigma | screws | kmf | broyden |
  |---|---|---|---|
  | end effector, 0.03 | 100 %, 15 | 100 %, 24 | 96 %, 17 |
  | three points, 0.03 | 100 %, 16 | 100 %, 22 | 97 %, 19 |
  | end effector, 0.003 | 99 %, 16 | 99 %, 33 | 83 %, 27 |
  | three points, 0.003 | 100 %, 16 | 100 %, 26 | 97 %, 22.5 |

  The median episode's phases (end effector, sigma 0.03):

  - kmf: 11 exploration steps (6 at the start, the others after predictions that missed)
    and 13 control steps (4 of the 7 episodes of 24 steps, the median; the phases' own
    medians are 10.5 and 13);
  - broyden: 7 probes and 10 control steps.

  **Positions first, ended on a stall.** kmf fits the translations alone until every point is
  within 0.3 m of its target's position, or until that phase stalls. It stalls after 4
  control steps in a row in which the worst point's distance to its target's position stays
  above 0.95 times its smallest value so far, once the phase has brought that distance below
  0.95 times its first value. A step whose displacement kmf's local model mispredicted
  starts the count anew: there the model stalls, not the phase (`reports/adaptation`: a robot
  changed under kmf). kmf-positions-until-reach has no stall rule.

  - From the start pose it reaches one target fewer than kmf with the end effector at
    sigma 0.003 (98 against 99 %; target 64, ended 115 mm off) and every target at 0.03
    and with three points, as kmf; its medians are kmf's: with three points 22 at sigma
    0.03 and 26 at 0.003, with the end effector 24 and 33.
  - From home the two reach the same targets, kmf-positions-until-reach 0 to 1 step
    slower (32 against 31 with the end effector at 0.003, the same medians elsewhere).
  - With positions first to 0.3 m the stall rule changes fewer episodes: the two differ in
    6 to 13 of the 100 episodes of a cell (18 to 72 with 0.2 m).

  Moved since the previous run (kmf's servo step to 0.2, was 0.15; the kmf,
  kmf-positions-until-reach and screws cells rerun, the others kept; median steps): kmf from
  the start pose 25 -> 24 (end effector, sigma 0.03), 33.5 -> 33 (0.003), 22.5 -> 22 and
  27 -> 26 (three points), its one failure there at 0.003 another target (10 -> 6 mm off); from
  home its end effector 99 -> 100 % at 0.03 (20 -> 21.5 steps) and 98 -> 99 % at 0.003
  (32 -> 31; targets 19 and 54 now reached, target 72 failed), three points 17 -> 16 and
  23 -> 22; kmf-positions-until-reach from the start pose 99 -> 100 % with the end effector at
  0.03, its medians 25 -> 24 and 34 -> 33 (end effector, sigma 0.03 and 0.003), 23 -> 22 and
  27 -> 26 (three points), from home 99 -> 100 % and 20 -> 21.5 (end effector, 0.03),
  98 -> 99 % and 33 -> 32 (0.003), 17 -> 16 and 23 -> 22 (three points); no paired interval of
  a difference excludes 0; screws nothing, every episode as before.

seed: 0
robots: [panda]
controllers:
  - {name: screws}
  - {name: kmf}
  - {name: kmf, label: kmf-positions-until-reach, params: {positions: {patience: null}}}
  - {name: broyden}
  - {name: oracle}
tasks:
  - name: random-targets
    targets: {random: {count: 100, low: -1.0, high: 1.0, seed: 0}}
budget: 150
traces: summary
sweep:
  start:
    path: tasks[0].start
    values:
      home: null
      franka-ready: [0.0, -0.7853981633974483, 0.0, -2.356194490192345, 0.0, 1.5707963267948966, 0.7853981633974483]
  sigma:
    path: sigma
    values: [0.03, 0.003]
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee: [1.0]
      3-points: [0.34, 0.67, 1.0]
