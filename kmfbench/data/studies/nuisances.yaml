name: nuisances
description: >
  The nuisances of real hardware, each alone, on kmf9 (three points: link_3, link_6, link_9;
  joints uniform in +-1 rad) and on the three-segment continuum robot tdcr3 (every segment's
  end; pulls uniform in +-70 % of their limits): an uncalibrated transmission (each
  actuator's gain uniform in 1 +- 5, 10, 20 %), backlash (a dead band of 0.005 and 0.02 at
  each reversal, in the actuators' units), the actuators in an order drawn per episode, a
  camera frame drawn per episode, and tracking noise (1 and 3 mm per axis). 200 random
  targets per cell for kmf, broyden and oracle-servo (kmf-paper and oracle the first 100,
  screws the first 20: the same targets), sigma 0.03, budget 150. The references are handed the camera's frame
  and the actuators' order (a calibrated setup); the other nuisances they meet as everyone.
seed: 0
robots: [kmf9, tdcr3]
controllers:
  - {name: kmf}
  - {name: kmf-paper, episodes: 100}
  - {name: screws, episodes: 20}
  - {name: broyden}
  - {name: oracle, episodes: 100}
  - {name: oracle-servo}
tasks:
  - name: random-targets
    chain_fractions: [0.34, 0.67, 1.0]
    targets: {random: {count: 200, seed: 0}}
budget: 150
traces: summary
sweep:
  nuisance:
    values:
      none: {}
      gain error 5 %: {actuation.gain_error: 0.05}
      gain error 10 %: {actuation.gain_error: 0.1}
      gain error 20 %: {actuation.gain_error: 0.2}
      backlash 0.005: {actuation.backlash: 0.005}
      backlash 0.02: {actuation.backlash: 0.02}
      shuffled: {actuators: shuffled}
      camera random: {camera: random}
      noise 1 mm: {noise.mm: 1.0}
      noise 3 mm: {noise.mm: 3.0}
