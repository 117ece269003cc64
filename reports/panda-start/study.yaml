name: panda-start
description: 'Where the Panda starts: kmfbench''s home (the zero configuration within
  the limits, with panda_joint4 at its upper limit of -0.0698 rad, the elbow stretched)
  against the start pose of franka_ros (its move_to_start: [0, -pi/4, 0, -3 pi/4,
  0, pi/2, pi/4]), on the 100 random targets of the precision study (the poses at
  joint vectors uniform in [-1, 1] rad, within the limits), with the end effector
  alone and with three points along the chain, at sigma 0.03 and 0.003 (about 60 and
  6 mm), within 150 steps.

  '
notes: "**screws.** screws moves each joint once (from home a retry at panda_joint4's\
  \ limit, whose value\nit learns), reads the moves as the Panda's product of exponentials,\
  \ plans on it within the\nlimits met and moves along the straight line in joint\
  \ space: 100 % [96, 100] of the targets\nfrom either start with either arrangement\
  \ at sigma 0.03, and at 0.003 too but for the end\neffector from home, 99 % [95,\
  \ 100]. It takes 13 (three points) and 15 (end effector) steps\nfrom home, 15 and\
  \ 16 from franka_ros's start pose (16 at 0.003): the moves (8 or 7) and the\nplan's\
  \ largest joint move at 0.2 rad per step. A plan knows only the limits met so far,\n\
  so a plan through another limit is cut there and made anew. The paragraphs below\
  \ measure\nkmf (the local models screws falls back on, the default before it).\n\
  \n**Why the start matters.** kmfbench starts every robot at its zero configuration,\
  \ brought\nwithin its limits. On the Panda that puts panda_joint4 at its upper limit,\
  \ -0.0698 rad,\nwith the elbow almost stretched. The distance from the shoulder\
  \ (link_1's origin) to the\nwrist (link_5's) depends on panda_joint4 alone. It is\
  \ largest, 0.719 m, at -0.467 rad, so\nhome lies on the stretched side of that fold:\
  \ there it is 0.705 m, as on the bent side at\n-0.868 rad. A target whose elbow\
  \ is bent further than -0.868 rad needs a shoulder-wrist\ndistance that the stretched\
  \ side gives only beyond the joint limit. A controller that\nfollows the distance\
  \ downhill from home can end with panda_joint4 pressed against the\nlimit, a few\
  \ millimetres off.\n\n- Without its limit escape (this study's previous run, commit\
  \ 2a628fd), kmf's end\n  effector at sigma 0.003 reached 89 % [81, 94] of the targets\
  \ from home. 10 of its 11\n  failures ended with panda_joint4 within 2 mrad of its\
  \ upper limit, 7 to 29 mm from the\n  target; their targets' panda_joint4 lies between\
  \ -0.72 and -1.0 rad, 8 of the 10 beyond\n  -0.868 (17 of the 100 targets are).\
  \ The eleventh ended with panda_joint6 at its lower\n  limit.\n- kmf now moves a\
  \ joint that a limit stopped 0.8 rad away from it once it has stalled\n  there for\
  \ 4 control steps (then 1.6 and 3.2 rad, three escapes at most:\n  `reports/precision`,\
  \ its notes): from home its end effector reaches 100 % [96, 100] at\n  sigma 0.003\
  \ (96 % [90, 98] in this study's previous run, commit e153928, without the\n  posture\
  \ damping, which now holds the arm near where an escape took it).\n- With three\
  \ points kmf reaches every target from home at both sigmas.\n\n**From franka_ros's\
  \ start pose** (panda_joint4 at -3 pi / 4, on the bent side), kmf's end\neffector\
  \ reaches 100 % [96, 100] of the targets at sigma 0.003, in a median 36 steps.\n\
  kmf's posture damping (`reports/hyper-redundancy`) holds the end effector's 7 joints\
  \ near\nwhere they started, here the start pose, away from the targets' joint vectors\
  \ (drawn\naround zero): it reaches every target in 27 and 36 steps at sigma 0.03\
  \ and 0.003 (27.5\nand 37 without it, in the previous run).\n(In this study's previous\
  \ run, commit e4718a2, with kmf's action damping relative to the\ngain over all\
  \ 7 actuators rather than over the 6 directions that move the end effector,\nthe\
  \ limit escape threw one episode off here: 99 %.) broyden reaches\n83 % [74, 89]\
  \ there, in 27. The precision goal (95 % at sigma 0.003) is met from both\nstarts.\n\
  \n**Steps from the start pose.** The targets lie farther from it: the oracle needs\
  \ 9 steps,\nagainst 5 to 6 from home. kmf takes more steps than broyden there:\n\
  \n| arrangement, sigma | kmf | broyden |\n|---|---|---|\n| end effector, 0.03 |\
  \ 100 %, 27 | 96 %, 17 |\n| three points, 0.03 | 100 %, 26 | 97 %, 19 |\n| end effector,\
  \ 0.003 | 100 %, 36 | 83 %, 27 |\n| three points, 0.003 | 100 %, 29.5 | 97 %, 22.5\
  \ |\n\nThe median episode's phases (end effector, sigma 0.03):\n\n- kmf: 11 exploration\
  \ steps (6 at the start, the others after predictions that missed)\n  and 17 control\
  \ steps;\n- broyden: 7 probes and 10 control steps.\n\n**Positions first, ended\
  \ on a stall.** kmf fits the translations alone until every point is\nwithin 0.2\
  \ m of its target's position, or until that phase stalls. It stalls after 4\ncontrol\
  \ steps in a row in which the worst point's distance to its target's position stays\n\
  above 0.95 times its smallest value so far, once the phase has brought that distance\
  \ below\n0.95 times its first value. A step whose displacement kmf's local model\
  \ mispredicted\nstarts the count anew: there the model stalls, not the phase (`reports/adaptation`:\
  \ a robot\nchanged under kmf). kmf-positions-until-reach has no stall rule.\n\n\
  - From the start pose with three points, its phase can stall with a point 0.25 to\
  \ 0.3 m\n  from its target's position for 10 to 20 steps (one-off traces of the\
  \ first targets).\n- It takes 35 steps against kmf's 26 at sigma 0.03, and 38.5\
  \ against 29.5 at 0.003,\n  reaching one target fewer (99 against 100 %).\n- From\
  \ home the two differ by at most half a step but with the end effector at sigma\n\
  \  0.003 (32.5 against 30.5 steps, both at 100 %), and by one target with three\
  \ points (99\n  against 100 %).\n"
seed: 0
robots:
- panda
controllers:
- name: screws
  params:
    delta: 0.05
    step: 0.15
    max_action: 0.2
    interpolation: decoupled
    plan: true
    reidentify: 1
  sealed: false
- name: kmf
  params:
    discovery: auto
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    model:
      k: 4
      k_over_actuators: null
      k_over_rank: 3
      neighbours: recent
      kernel: null
      min_observations: 1
      combine: fused
      fused_loss: squares
      averaging: null
    fit:
      lbfgs_iters: 5
      proximal: 3.0
      ridge: 0.01
      ridge_min: 0.0001
      ridge_good: 0.3
      ridge_bad: 0.6
    explore:
      delta: 0.05
      steps: rank
      kind: orthogonal
      reexplore_steps: 1
      reexplore_threshold: 0.05
      excite: 0.02
      excite_taper: 0.15
      discovery_delta: null
    positions:
      first: 0.2
      patience: 4
      ridge: 1.0
    damping:
      action: 0.01
      scale: rank
      posture: 0.02
      posture_taper: 0.15
    escape:
      distance: 0.8
  sealed: false
- name: kmf
  label: kmf-positions-until-reach
  params:
    discovery: auto
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    model:
      k: 4
      k_over_actuators: null
      k_over_rank: 3
      neighbours: recent
      kernel: null
      min_observations: 1
      combine: fused
      fused_loss: squares
      averaging: null
    fit:
      lbfgs_iters: 5
      proximal: 3.0
      ridge: 0.01
      ridge_min: 0.0001
      ridge_good: 0.3
      ridge_bad: 0.6
    explore:
      delta: 0.05
      steps: rank
      kind: orthogonal
      reexplore_steps: 1
      reexplore_threshold: 0.05
      excite: 0.02
      excite_taper: 0.15
      discovery_delta: null
    positions:
      first: 0.2
      patience: null
      ridge: 1.0
    damping:
      action: 0.01
      scale: rank
      posture: 0.02
      posture_taper: 0.15
    escape:
      distance: 0.8
  sealed: false
- name: broyden
  params:
    probe: 0.02
    step: 0.15
    damping: 0.1
    max_action: 0.2
    alpha: 1.0
    interpolation: decoupled
    position_first: null
    position_patience: 4
  sealed: false
- name: oracle
  params:
    restarts: 8
    iterations: 30
    tolerance: 1.0e-06
    max_action: 0.2
    step: 0.15
    damping: 0.2
  sealed: false
tasks:
- name: random-targets
  targets:
    random:
      count: 100
      low: -1.0
      high: 1.0
      seed: 0
seeds: 1
budget: 150
sigma: 0.03
noise:
  mm: 0.0
  deg: 0.0
world:
  name: kinematic
actuation:
  gain_error: 0.0
  noise: 0.0
  backlash: 0.0
camera: world
actuators: listed
limits: auto
sweep:
  start:
    path: tasks[0].start
    values:
      home: null
      franka-ready:
      - 0.0
      - -0.7853981633974483
      - 0.0
      - -2.356194490192345
      - 0.0
      - 1.5707963267948966
      - 0.7853981633974483
  sigma:
    path: sigma
    values:
    - 0.03
    - 0.003
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee:
      - 1.0
      3-points:
      - 0.34
      - 0.67
      - 1.0
reference: []
device: auto
dtype: float64
traces: summary
shard_size: 1000
