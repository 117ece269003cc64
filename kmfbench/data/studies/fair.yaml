name: fair
description: >
  The fair comparison in the kinematic world: kmf, broyden, screws and kmf-paper, each tuned by
  `kmfbench tune fair` with the same budget (the same number of trials of Optuna's seeded TPE
  sampler, each trial the same 120 episodes: kmf9, the Panda and tdcr2, end effector and three
  points, 20 random targets each, seed 1), then run on the test split: the tuning robots and two
  held out, iiwa14 (a rigid chain) and tdcr3 (a continuum robot), with other targets and streams
  (seed 2), 100 per cell. Beside each tuned controller its untuned preset, and the references
  oracle and oracle-servo (untuned: they have the true model). Sigma 0.03, budget 150; the tuned
  parameters are kmfbench/data/tuned/fair.yaml (docs/tuning.md).
notes: |
  **Tuned with equal budgets, measured on held-out robots and targets** (the test split: other
  targets and streams, seed 2; iiwa14 and tdcr3 never seen by the tune). Success with its Wilson
  95 % interval, median steps over all episodes (a failure counting 150):

  | controller | tuning robots, new targets | held-out robots (iiwa14, tdcr3) |
  |---|---|---|
  | kmf, tuned | 99.8 % [99.1, 100], 16 | 100 % [99.0, 100], 17 |
  | kmf, preset | 100 % [99.4, 100], 17 | 100 % [99.0, 100], 17 |
  | broyden, tuned | 92.8 % [90.5, 94.6], 17 | 85.0 % [81.2, 88.2], 17 |
  | broyden, preset | 92.7 % [90.3, 94.5], 17 | 88.2 % [84.7, 91.0], 18 |
  | screws, tuned | 100 % [99.4, 100], 11 | 100 % [99.0, 100], 11 |
  | screws, preset | 100 % [99.4, 100], 14 | 100 % [99.0, 100], 14 |
  | kmf-paper, tuned | 64.3 % [60.4, 68.1], 76.5 | 63.5 % [58.7, 68.1], 75.5 |
  | kmf-paper, preset | 61.5 % [57.5, 65.3], 96 | 60.0 % [55.1, 64.7], 98 |
  | oracle (true model) | 100 %, 5 | 100 %, 5 |
  | oracle-servo (true model) | 99.5 %, 5 | 99.8 %, 6 |

  What 40 trials of tuning bought (the objective on the tuning split, the preset's first): kmf
  17.45 -> 16.91 (its preset was already tuned on the bundled studies: on held-out robots the
  same success and steps); broyden 40.69 -> 34.61, which does not carry over: on the held-out
  robots it reaches fewer targets than its preset (85.0 against 88.2 %; tdcr3 78 against
  85.5 %); screws 15.62 -> 11.04, which does (11 steps against 14, every target); kmf-paper
  162.4 -> 130.1 (63.5 against 60 % held out, 75.5 against 98 steps). So kmf's lead over broyden
  is not its tuning: tuned as much, broyden stays 7 to 15 points below it; screws, tuned,
  takes fewer steps than kmf (the probability that kmf needs fewer steps: 0.22 [0.21, 0.23]).

  Not measured here: the nuisances and the physics world (a tune per world and one for all),
  which this study's protocol runs the same way.

  Regenerate: `kmfbench tune fair --trials 40` (about 15 minutes on 2 cores), the tuned file
  copied to kmfbench/data/tuned/fair.yaml, then `kmfbench run fair` (10,000 episodes, about 3
  minutes).
seed: 2
robots: [kmf9, panda, tdcr2, iiwa14, tdcr3]
split:
  tune: {robots: [kmf9, panda, tdcr2], seed: 1, count: 20}
  test: {robots: [kmf9, panda, tdcr2, iiwa14, tdcr3], seed: 2, count: 100}
controllers:
  - {name: kmf, label: kmf-tuned, tuned: ../tuned/fair.yaml}
  - {name: broyden, label: broyden-tuned, tuned: ../tuned/fair.yaml}
  - {name: screws, label: screws-tuned, tuned: ../tuned/fair.yaml}
  - {name: kmf-paper, label: kmf-paper-tuned, tuned: ../tuned/fair.yaml}
  - {name: kmf}
  - {name: broyden}
  - {name: screws}
  - {name: kmf-paper}
  - {name: oracle}
  - {name: oracle-servo}
model: true
tasks:
  - name: random-targets
    targets: {random: {count: 100, seed: 0}}
budget: 150
sigma: 0.03
traces: summary
sweep:
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee: [1.0]
      3-points: [0.34, 0.67, 1.0]
