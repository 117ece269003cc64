name: rl-quickstart
description: >
  A reinforcement-learning agent beside kmf in two commands: `kmfbench train rl-quickstart
  --algo ppo --steps 100000` trains a PPO policy (Stable-Baselines3, docs/rl.md) on kmf9's
  end effector, episodes of seeds 10^9 and up, into reports/rl-quickstart-trained/ (the
  current folder's); `kmfbench run rl-quickstart` runs it on 100 held-out random targets
  (joints uniform in +-1 rad) beside kmf, which trains on nothing. Sigma 0.03, budget 150.
  `reports/rl-baselines` is the full comparison (PPO and SAC, 10^4 to 10^6 interactions).
seed: 0
robots: [kmf9]
controllers:
  - {name: kmf}
  - {name: sb3, label: ppo, trained: reports/rl-quickstart-trained/trained.yaml}
tasks:
  - name: random-targets
    targets: {random: {count: 100, seed: 0}}
budget: 150
sigma: 0.03
traces: summary
scaling: false
