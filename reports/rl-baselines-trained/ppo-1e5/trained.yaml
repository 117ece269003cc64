study: rl-baselines
source: studies/rl-baselines.yaml
algorithm: ppo
steps: 100000
seed: 0
envs: 16
hyperparameters:
  policy: MlpPolicy
  n_steps: 128
  batch_size: 256
max_action: 0.2
reward: the decrease of the worst control point's observed DQdist to its target at
  each step, plus 1 at the step where an episode succeeds (kmfbench/Reach-v0)
objective: the expected discounted return of that reward (gamma 0.99), as the algorithm
  maximises it
split:
  part: study
  robots:
  - kmf9
  - tdcr3
  seed: 0
  first_episode_seed: 1000000000
commit: 95289c4769997ae56ff97526b91a69e888d73084
torch_threads: 1
wall_s: 149.941
interactions: 200704
policies:
- robot: kmf9
  task: random-targets
  world: kinematic
  sweep:
    case: kmf9, three points
  points:
  - link_3
  - link_6
  - link_9
  policy: kmf9-random-targets-kmf9_three_points.zip
  interactions: 100352
  episodes: 656
  successes: 0
  wall_s: 42.661
- robot: tdcr3
  task: random-targets
  world: kinematic
  sweep:
    case: tdcr3, end effector
  points:
  - seg_3
  policy: tdcr3-random-targets-tdcr3_end_effector.zip
  interactions: 100352
  episodes: 666
  successes: 15
  wall_s: 107.271
