name: rl-baselines
description: >
  Reinforcement learning beside KMF: PPO and SAC (Stable-Baselines3 2.x, its defaults but
  PPO's rollouts of 128 steps and minibatches of 256, docs/rl.md), each trained by `kmfbench
  train` for 10^4, 10^5 and 10^6 environment interactions (16 sub-environments, seed 0) on the
  episodes of seeds 10^9 and up, then run on 500 held-out random targets (seeds 0 to 499, none
  of them met in training) beside kmf, broyden and oracle, which train on nothing: kmf9 with
  three points (joints uniform in +-1 rad) and tdcr3 with the end effector (pulls uniform in
  +-70 % of their limits), the kinematic world, sigma 0.03, budget 150.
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
