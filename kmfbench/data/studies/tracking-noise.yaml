name: tracking-noise
description: >
  How each controller degrades with Gaussian noise on the observed poses: 0, 1, 3 and 10
  mm per position axis, with the matching rotation noise (1 mm of translation and 1 mrad
  = 0.0573 degrees of rotation weigh the same in DQdist). kmf9, three control points
  (ends of links 3, 6 and 9), 100 random targets (joint vectors uniform in [-1, 1] rad),
  budget 150. An episode stops when the observed poses are within sigma; it succeeds if
  the true poses are.
notes: |
  **Without noise** screws, kmf and oracle reach all 100 targets (100 % [96.3, 100]) in a
  median 14, 23 and 5 steps, oracle-servo 99 % in 7, broyden 88 % [80.2, 93.0] in 25,
  kmf-paper 32 % [23.7, 41.7] (median 150; 118.5 for its successes). **1 mm** changes little
  (screws 100 % in 17, kmf 98 % in 27, broyden 90 % in 29). **3 mm**: screws 93 % [86.3, 96.6]
  in 35, kmf 93 % [86.3, 96.6] in 30, broyden 85 % in 39.5, kmf-paper 4 %. **10 mm**: screws
  61 % [51.2, 70.0] in 72.5, kmf 59 % [49.2, 68.1] in 69, broyden 24 % [16.7, 33.2] (median
  150), kmf-paper 0 %, while oracle (99 %) and oracle-servo (97 %), which plan on the true
  model, barely move.

  **Where they fail** (results.csv's `end`): most of screws' and kmf's failures under noise
  are stops, observed poses within sigma whose true poses are just outside (a median true
  DQdist of 0.033 at 10 mm; screws 26 of its 39 failures there, kmf 30 of 41); broyden's
  mostly run out of budget (53 of 76), kmf-paper's almost all. Under noise screws makes its
  moves anew (a median 18 discovery steps at 3 and 10 mm instead of 9): the noise makes its
  model mispredict.

  Moved since the previous run (kmf's positions first until 0.3 m, was 0.2; the screws and
  kmf cells rerun): kmf's median steps 25 -> 23 without noise, 26 -> 27 at 1 mm, 31 -> 30 at
  3 mm and 76 -> 69 at 10 mm, its success 99 -> 98 % at 1 mm and 55 -> 59 % at 10 mm;
  screws 92 -> 93 % at 3 mm and 64 -> 61 % at 10 mm, in 74 -> 72.5 steps there (it falls
  back on kmf where its model mispredicts; its rows without noise and at 1 mm came out the
  same); the stops among the failures at 10 mm, screws 24 of 36 -> 26 of 39, kmf 30 of 45
  -> 30 of 41. No paired interval of a difference excludes 0.

seed: 0
robots: [kmf9]
controllers:
  - {name: screws}
  - {name: kmf}
  - {name: kmf-paper}
  - {name: broyden}
  - {name: oracle}
  - {name: oracle-servo}
tasks:
  - name: random-targets
    control_points: [link_3, link_6, link_9]
    targets: {random: {count: 100, low: -1.0, high: 1.0, seed: 0}}
budget: 150
traces: summary  # per-step quartiles per cell, full steps of three episodes per cell
sigma: 0.03
sweep:
  noise_mm:
    path: noise
    values:
      "0": {mm: 0.0, deg: 0.0}
      "1": {mm: 1.0, deg: 0.0573}
      "3": {mm: 3.0, deg: 0.1719}
      "10": {mm: 10.0, deg: 0.573}
