name: redundancy-scaling
description: >
  How the steps to a pose grow with the number of actuators: kmf9 and the 20-, 50-, 100- and
  200-joint snakes of its pattern (0.45 to 10 m long), reaching 200 random targets each (the
  poses at joint vectors uniform in [-1, 1] or in [-0.5, 0.5] rad) with the end effector
  alone or with three points along the chain (the links ending a third, two thirds and all
  of it), within 150 steps from home (straight). Per controller, the figure `scaling.png`
  draws median steps and success against the actuators, and the table "Against the
  actuators" gives the slope of the median steps per actuator.
seed: 0
robots: [kmf9, snake20, snake50, snake100, snake200]
controllers:
  - {name: kmf}
  - {name: broyden}
  - {name: screws}
  - {name: oracle-servo}
tasks:
  - name: random-targets
    targets: {random: {count: 200, low: -1.0, high: 1.0, seed: 0}}
budget: 150
sigma: 0.03
traces: summary
scaling: true
sweep:
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee: [1.0]
      3-points: [0.34, 0.67, 1.0]
  range:
    values:
      1rad: {"tasks[0].targets.random.low": -1.0, "tasks[0].targets.random.high": 1.0}
      0.5rad: {"tasks[0].targets.random.low": -0.5, "tasks[0].targets.random.high": 0.5}
