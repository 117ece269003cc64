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
  limits met and moves along the straight line in joint space: 100 % [96, 100] of the targets
  from either start with either arrangement at sigma 0.03, and at 0.003 too but for the end
  effector from home, 99 % [95, 100]. It takes 13 (three points) and 15 (end effector) steps
  from home, 15 and 16 from franka_ros's start pose (16 at 0.003): the moves (8 or 7) and the
  plan's largest joint move at 0.2 rad per step. A plan knows only the limits met so far,
  so a plan through another limit is cut there and made anew. The paragraphs below measure
  kmf (the local models screws falls back on, the default before it).

  **Why the start matters.** kmfbench starts every robot at its zero configuration, brought
  within its limits. On the Panda that puts panda_joint4 at its upper limit, -0.0698 rad,
  with the elbow almost stretched. The distance from the shoulder (link_1's origin) to the
  wrist (link_5's) depends on panda_joint4 alone. It is largest, 0.719 m, at -0.467 rad, so
  home lies on the stretched side of that fold: there it is 0.705 m, as on the bent side at
  -0.868 rad. A target whose elbow is bent further than -0.868 rad needs a shoulder-wrist
  distance that the stretched side gives only beyond the joint limit. A controller that
  follows the distance downhill from home can end with panda_joint4 pressed against the
  limit, a few millimetres off.

  - Without its limit escape (this study's previous run, commit 2a628fd), kmf's end
    effector at sigma 0.003 reached 89 % [81, 94] of the targets from home. 10 of its 11
    failures ended with panda_joint4 within 2 mrad of its upper limit, 7 to 29 mm from the
    target; their targets' panda_joint4 lies between -0.72 and -1.0 rad, 8 of the 10 beyond
    -0.868 (17 of the 100 targets are). The eleventh ended with panda_joint6 at its lower
    limit.
  - kmf now moves a joint that a limit stopped 0.8 rad away from it once it has stalled
    there for 4 control steps (then 1.6 and 3.2 rad, three escapes at most:
    `reports/precision`, its notes): from home its end effector reaches 100 % [96, 100] at
    sigma 0.003 (96 % [90, 98] in this study's previous run, commit e153928, without the
    posture damping, which now holds the arm near where an escape took it).
  - With three points kmf reaches every target from home at both sigmas.

  **From franka_ros's start pose** (panda_joint4 at -3 pi / 4, on the bent side), kmf's end
  effector reaches 100 % [96, 100] of the targets at sigma 0.003, in a median 36 steps.
  kmf's posture damping (`reports/hyper-redundancy`) holds the end effector's 7 joints near
  where they started, here the start pose, away from the targets' joint vectors (drawn
  around zero): it reaches every target in 27 and 36 steps at sigma 0.03 and 0.003 (27.5
  and 37 without it, in the previous run).
  (In this study's previous run, commit e4718a2, with kmf's action damping relative to the
  gain over all 7 actuators rather than over the 6 directions that move the end effector,
  the limit escape threw one episode off here: 99 %.) broyden reaches
  83 % [74, 89] there, in 27. The precision goal (95 % at sigma 0.003) is met from both
  starts.

  **Steps from the start pose.** The targets lie farther from it: the oracle needs 9 steps,
  against 5 to 6 from home. kmf takes more steps than broyden there:

  | arrangement, sigma | kmf | broyden |
  |---|---|---|
  | end effector, 0.03 | 100 %, 27 | 96 %, 17 |
  | three points, 0.03 | 100 %, 26 | 97 %, 19 |
  | end effector, 0.003 | 100 %, 36 | 83 %, 27 |
  | three points, 0.003 | 100 %, 29.5 | 97 %, 22.5 |

  The median episode's phases (end effector, sigma 0.03):

  - kmf: 11 exploration steps (6 at the start, the others after predictions that missed)
    and 17 control steps;
  - broyden: 7 probes and 10 control steps.

  **Positions first, ended on a stall.** kmf fits the translations alone until every point is
  within 0.2 m of its target's position, or until that phase stalls. It stalls after 4
  control steps in a row in which the worst point's distance to its target's position stays
  above 0.95 times its smallest value so far, once the phase has brought that distance below
  0.95 times its first value. A step whose displacement kmf's local model mispredicted
  starts the count anew: there the model stalls, not the phase (`reports/adaptation`: a robot
  changed under kmf). kmf-positions-until-reach has no stall rule.

  - From the start pose with three points, its phase can stall with a point 0.25 to 0.3 m
    from its target's position for 10 to 20 steps (one-off traces of the first targets).
  - It takes 35 steps against kmf's 26 at sigma 0.03, and 38.5 against 29.5 at 0.003,
    reaching one target fewer (99 against 100 %).
  - From home the two differ by at most half a step but with the end effector at sigma
    0.003 (32.5 against 30.5 steps, both at 100 %), and by one target with three points (99
    against 100 %).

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
