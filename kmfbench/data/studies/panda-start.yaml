name: panda-start
description: >
  Where the Panda starts: kmfbench's home (the zero configuration within the limits, with
  panda_joint4 at its upper limit of -0.0698 rad, the elbow stretched) against the start
  pose of franka_ros (its move_to_start: [0, -pi/4, 0, -3 pi/4, 0, pi/2, pi/4]), on the
  100 random targets of the precision study (the poses at joint vectors uniform in [-1, 1]
  rad, within the limits), with the end effector alone and with three points along the
  chain, at sigma 0.03 and 0.003 (about 60 and 6 mm), within 150 steps.
notes: |
  Pending.
seed: 0
robots: [panda]
controllers:
  - {name: kmf}
  - {name: kmf, label: kmf-positions-until-reach, params: {position_patience: null}}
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
