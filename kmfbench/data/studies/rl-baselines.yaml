name: rl-baselines
description: >
  Reinforcement learning beside KMF: PPO and SAC (Stable-Baselines3 2.x, its defaults but
  PPO's rollouts of 128 steps and minibatches of 256, docs/rl.md), each trained by `kmfbench
  train` for 10^4, 10^5 and 10^6 environment interactions (16 sub-environments, seed 0) on the
  episodes of seeds 10^9 and up, then run on 500 held-out random targets (seeds 0 to 499, none
  of them met in training) beside kmf, broyden and oracle, which train on nothing: kmf9 with
  three points (joints uniform in +-1 rad) and tdcr3 with the end effector (pulls uniform in
  +-70 % of their limits), the kinematic world, sigma 0.03, budget 150.
notes: |
  **Trained for a million interactions, PPO and SAC reach next to none of the held-out targets
  that kmf, which trains on nothing, reaches all of.** 500 held-out targets per case, success
  with its Wilson 95 % interval (median steps 150, the budget, for every trained policy):

  | controller | training interactions | kmf9, three points | tdcr3, end effector |
  |---|---|---|---|
  | kmf | 0 | 100 % [99.2, 100], 24 steps | 100 % [99.2, 100], 15 steps |
  | broyden | 0 | 90.0 % [87.1, 92.3], 26 | 61.8 % [57.5, 66.0], 59.5 |
  | oracle (the model) | 0 | 100 %, 5 | 100 %, 5 |
  | PPO | 10^4 / 10^5 / 10^6 | 0 / 0 / 0 % [0, 0.8] | 0.4 / 2.0 / 10.6 % [8.2, 13.6] |
  | SAC | 10^4 / 10^5 / 10^6 | 0 / 0 / 0 % [0, 0.8] | 0.8 / 0.4 / 1.0 % [0.4, 2.3] |

  (Interactions per policy; PPO's are whole rollouts of 2,048: 10,240, 100,352 and 1,001,472.)
  Only PPO on tdcr3 learns with more interactions; its training episodes (its stochastic
  policy, all of training) reached 1,691 of 7,700, the deterministic policy 53 of the 500
  held-out targets. The failures, from the traces (Where the failures are): on kmf9 every
  policy ends farther from its targets than it started, the worst point at a DQdist of 1.20
  to 1.34 (146 to 167 degrees off) against 0.80 at the start; on tdcr3 PPO's 10^6 policy stalls
  at 0.097 (70 mm, 10 degrees), SAC's at 0.22. kmf learns its local model within each
  episode, from the episode's own 6 to 10 exploratory steps; a policy must learn the map from
  every observation and target to an increment, for the whole workspace at once.

  What a practitioner would add and these baselines do not: PPO's Gaussian (a standard
  deviation of 1 at the start) is clipped to the action box of +-0.2, not rescaled from
  [-1, 1] as Stable-Baselines3 advises, so that its early exploration is saturated (SAC
  squashes into the box and is not affected); no observation normalisation, no goal
  relabelling (HER), no hyperparameter search, one training seed. They are Stable-Baselines3's
  defaults, as `kmfbench train` runs them (docs/rl.md); a stronger agent is a study of its own.

  Training cost, one torch thread each (two trainings at once on 2 cores): PPO 10^6, both
  cases, 3,422 s; SAC 10^6, 5,477 s; SAC makes a gradient step per step of the 16
  sub-environments. The policies are not committed (SAC's are 3.3 to 3.6 MB each); each
  `trained.yaml` under `reports/rl-baselines-trained/` records the commit, the seeds, torch's
  threads and the interactions. Regenerate, from the repository's folder, with one torch thread
  as they were trained (`export OMP_NUM_THREADS=1`; about 2.5 hours on 2 cores, two at once):
  `for a in ppo sac; do for n in 4 5 6; do kmfbench train rl-baselines --algo $a --steps
  $((10**n)) --out reports/rl-baselines-trained/$a-1e$n; done; done`, then `kmfbench run
  rl-baselines` (9,000 episodes, 2 minutes).
seed: 0
robots: [kmf9, tdcr3]
controllers:
  - {name: kmf}
  - {name: broyden}
  - {name: oracle}
  - {name: sb3, label: ppo-1e4, trained: reports/rl-baselines-trained/ppo-1e4/trained.yaml}
  - {name: sb3, label: ppo-1e5, trained: reports/rl-baselines-trained/ppo-1e5/trained.yaml}
  - {name: sb3, label: ppo-1e6, trained: reports/rl-baselines-trained/ppo-1e6/trained.yaml}
  - {name: sb3, label: sac-1e4, trained: reports/rl-baselines-trained/sac-1e4/trained.yaml}
  - {name: sb3, label: sac-1e5, trained: reports/rl-baselines-trained/sac-1e5/trained.yaml}
  - {name: sb3, label: sac-1e6, trained: reports/rl-baselines-trained/sac-1e6/trained.yaml}
tasks:
  - name: random-targets
    targets: {random: {count: 500, seed: 0}}
budget: 150
sigma: 0.03
traces: summary
scaling: false
sweep:
  case:
    values:
      kmf9, three points: {robots: [kmf9], "tasks[0].chain_fractions": [0.34, 0.67, 1.0]}
      tdcr3, end effector: {robots: [tdcr3], "tasks[0].chain_fractions": [1.0]}
