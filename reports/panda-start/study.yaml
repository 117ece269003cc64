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
  \ space. With three points it reaches\n100 % [96, 100] of the targets from either\
  \ start at both sigmas, in 13 steps from home and\n16 from franka_ros's start pose;\
  \ with the end effector 99 % [95, 100] (sigma 0.03) and\n93 % [86, 97] (0.003) from\
  \ home, in 14 and 15 steps, and 100 and 99 % from the start pose:\nthe moves (8\
  \ from home, 7 from the start pose) and the plan's largest joint move at 0.2 rad\n\
  per step. A plan knows only the limits met so far, so a plan through another limit\
  \ is cut\nthere and made anew. Its 9 failures end at the budget without new moves\
  \ (kmf never takes\nover), 6 to 16 mm off but for one target from home missed at\
  \ both sigmas (105 mm). The\nparagraphs below measure kmf (the local models screws\
  \ falls back on).\n\n**Why the start matters.** kmfbench starts every robot at its\
  \ zero configuration, brought\nwithin its limits. On the Panda that puts panda_joint4\
  \ at its upper limit, -0.0698 rad,\nwith the elbow almost stretched. The distance\
  \ from the shoulder (link_1's origin) to the\nwrist (link_5's) depends on panda_joint4\
  \ alone. It is largest, 0.719 m, at -0.467 rad, so\nhome lies on the stretched side\
  \ of that fold: there it is 0.705 m, as on the bent side at\n-0.864 rad. A target\
  \ whose elbow is bent further than -0.864 rad (17 of the 100 are) needs\na shoulder-wrist\
  \ distance that the stretched side gives only beyond the joint limit. A\ncontroller\
  \ that follows the distance downhill from home can end with panda_joint4 pressed\n\
  against the limit, a few millimetres off.\n\n- kmf moves a joint that a limit stopped\
  \ 0.8 rad away from it once it has stalled there\n  for 4 control steps (then 1.6\
  \ and 3.2 rad, three escapes at most: `reports/precision`,\n  its notes, measures\
  \ kmf without it): from home its end effector reaches 99 % [95, 100]\n  at sigma\
  \ 0.003; its one failure (target 72) ends at the budget 165 mm (113 degrees) off,\n\
  \  panda_joint6 at its upper limit, 3.75 rad (the target's: 0.37). At sigma 0.03\
  \ it reaches\n  every target, 100 % [96, 100]. screws' 7 failures at 0.003 have\
  \ targets with\n  panda_joint4 between -0.72 and -1.0 rad, 4 beyond -0.864.\n- With\
  \ three points kmf reaches every target from home at both sigmas.\n- broyden's end\
  \ effector reaches 73 % [64, 81] and 47 % [38, 57] from home (sigma 0.03,\n  0.003).\n\
  \n**From franka_ros's start pose** (panda_joint4 at -3 pi / 4, on the bent side),\
  \ kmf's end\neffector reaches 100 % [96, 100] of the targets at sigma 0.03 in a\
  \ median 24 steps and\n99 % [95, 100] at 0.003 in 33 (its one failure ends at the\
  \ budget 6 mm off). kmf's\nposture damping (`reports/hyper-redundancy`) holds the\
  \ arm near where it started, here the\nstart pose, away from the targets' joint\
  \ vectors (drawn around zero). broyden reaches\n83 % [74, 89] there at 0.003, in\
  \ 27. kmf meets the precision goal (95 % at sigma 0.003)\nfrom both starts (99 %\
  \ from each); screws' end effector only from the start pose.\n\n**Steps from the\
  \ start pose.** The targets lie farther from it in joint space: the oracle\nneeds\
  \ 9 steps (10 with three points at 0.003), against 5 to 6 from home. kmf takes more\n\
  steps than broyden there, screws fewer:\n\n| arrangement, sigma | screws | kmf |\
  \ broyden |\n|---|---|---|---|\n| end effector, 0.03 | 100 %, 15 | 100 %, 24 | 96\
  \ %, 17 |\n| three points, 0.03 | 100 %, 16 | 100 %, 22 | 97 %, 19 |\n| end effector,\
  \ 0.003 | 99 %, 16 | 99 %, 33 | 83 %, 27 |\n| three points, 0.003 | 100 %, 16 |\
  \ 100 %, 26 | 97 %, 22.5 |\n\nThe median episode's phases (end effector, sigma 0.03):\n\
  \n- kmf: 11 exploration steps (6 at the start, the others after predictions that\
  \ missed)\n  and 13 control steps (4 of the 7 episodes of 24 steps, the median;\
  \ the phases' own\n  medians are 10.5 and 13);\n- broyden: 7 probes and 10 control\
  \ steps.\n\n**Positions first, ended on a stall.** kmf fits the translations alone\
  \ until every point is\nwithin 0.3 m of its target's position, or until that phase\
  \ stalls. It stalls after 4\ncontrol steps in a row in which the worst point's distance\
  \ to its target's position stays\nabove 0.95 times its smallest value so far, once\
  \ the phase has brought that distance below\n0.95 times its first value. A step\
  \ whose displacement kmf's local model mispredicted\nstarts the count anew: there\
  \ the model stalls, not the phase (`reports/adaptation`: a robot\nchanged under\
  \ kmf). kmf-positions-until-reach has no stall rule.\n\n- From the start pose it\
  \ reaches one target fewer than kmf with the end effector at\n  sigma 0.003 (98\
  \ against 99 %; target 64, ended 115 mm off) and every target at 0.03\n  and with\
  \ three points, as kmf; its medians are kmf's: with three points 22 at sigma\n \
  \ 0.03 and 26 at 0.003, with the end effector 24 and 33.\n- From home the two reach\
  \ the same targets, kmf-positions-until-reach 0 to 1 step\n  slower (32 against\
  \ 31 with the end effector at 0.003, the same medians elsewhere).\n- With positions\
  \ first to 0.3 m the stall rule changes fewer episodes: the two differ in\n  6 to\
  \ 13 of the 100 episodes of a cell (18 to 72 with 0.2 m).\n\nMoved since the previous\
  \ run (kmf's servo step to 0.2, was 0.15; the kmf,\nkmf-positions-until-reach and\
  \ screws cells rerun, the others kept; median steps): kmf from\nthe start pose 25\
  \ -> 24 (end effector, sigma 0.03), 33.5 -> 33 (0.003), 22.5 -> 22 and\n27 -> 26\
  \ (three points), its one failure there at 0.003 another target (10 -> 6 mm off);\
  \ from\nhome its end effector 99 -> 100 % at 0.03 (20 -> 21.5 steps) and 98 -> 99\
  \ % at 0.003\n(32 -> 31; targets 19 and 54 now reached, target 72 failed), three\
  \ points 17 -> 16 and\n23 -> 22; kmf-positions-until-reach from the start pose 99\
  \ -> 100 % with the end effector at\n0.03, its medians 25 -> 24 and 34 -> 33 (end\
  \ effector, sigma 0.03 and 0.003), 23 -> 22 and\n27 -> 26 (three points), from home\
  \ 99 -> 100 % and 20 -> 21.5 (end effector, 0.03),\n98 -> 99 % and 33 -> 32 (0.003),\
  \ 17 -> 16 and 23 -> 22 (three points); no paired interval of\na difference excludes\
  \ 0; screws nothing, every episode as before.\n"
seed: 0
robots:
- panda
controllers:
- name: screws
  params:
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    delta: 0.05
    plan: true
    reidentify: 1
  sealed: false
- name: kmf
  params:
    step: 0.2
    interpolation: decoupled
    max_action: 0.2
    discovery: auto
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
      first: 0.3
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
    step: 0.2
    interpolation: decoupled
    max_action: 0.2
    discovery: auto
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
      first: 0.3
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
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    damping: 0.1
    position_first: null
    position_patience: 4
    probe: 0.02
    alpha: 1.0
  sealed: false
- name: oracle
  params:
    restarts: 8
    iterations: 30
    tolerance: 1.0e-06
    max_action: 0.2
    step: 0.15
    damping: 0.2
    latch: false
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
model:
  kind: nominal
  link_length: 0.0
  joint_offset: 0.0
  axis: 0.0
  base_mm: 0.0
  base_deg: 0.0
  segment_length: 0.0
  tendon_radius: 0.0
  tendon_offset: 0.0
  flipped: 0
  swapped: 0
  gravity: false
  mass: 0.0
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
scaling: false
device: auto
dtype: float64
traces: summary
shard_size: 2500
resolved_control_points:
- task: random-targets
  robot: panda
  links:
  - tool
  where:
  - arrangement = ee
- task: random-targets
  robot: panda
  links:
  - link_2
  - link_5
  - tool
  where:
  - arrangement = 3-points
