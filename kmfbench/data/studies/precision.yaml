name: precision
description: >
  How close is close: the success radius sigma swept over 0.03, 0.01, 0.003 and 0.001
  (DQdist; about 60, 20, 6 and 2 mm, or 3.4, 1.1, 0.34 and 0.11 degrees) on kmf9 and
  panda, with the end effector alone and with three points along the chain, 100 random
  targets each (the poses at joint vectors uniform in [-1, 1] rad, within the limits),
  within 150 steps from home.
notes: |
  **The excite move's taper.** kmf adds a 0.02 rad move along the least explored actuator
  direction to every control actuation, to keep its local model excited. kmf-untapered
  keeps that move at full size to the end: with three points it reaches 20 % [10, 35]
  (kmf9) and 25 % [14, 40] (panda) at sigma 0.003 and at most 2.5 % at 0.001, since near
  the target the move is larger than sigma. The default shrinks it in proportion to the
  distance left within DQdist 0.15 of the target: then kmf reaches 100 % [91, 100] with
  three points at every sigma on both robots (median 31 and 23 steps at 0.003). With the
  end effector alone it reaches 90 % [77, 96] (kmf9) and 95 % [83, 99] (panda) at 0.003;
  3 of kmf9's 4 failures there run out of budget close to the target (final DQdist 0.016
  to 0.051, 4 to 10 mm), the fourth stalls at 0.14. With the end effector alone the
  untapered move does better on kmf9 (97.5 % [87, 100] at 0.003), not on the Panda (82.5 %).
  The goal of 95 % at sigma 0.003 is met with three points on both robots and with the
  end effector on the Panda, not with kmf9's end effector. On 200 other targets of kmf9
  (one-off runs), its end effector reached 90.5 % at 0.003 with the adaptive ridge and
  79 % with the fixed ridge of 0.01 of kmf before it: the 40 targets here are few.
seed: 0
robots: [kmf9, panda]
controllers:
  - {name: kmf}
  - {name: kmf, label: kmf-untapered, params: {excite_taper: null}}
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
