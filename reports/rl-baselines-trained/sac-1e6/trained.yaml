study: rl-baselines
source: studies/rl-baselines.yaml
algorithm: sac
steps: 1000000
seed: 0
envs: 16
hyperparameters:
  policy: MlpPolicy
  buffer_size: 1000000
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
wall_s: 5477.147
interactions: 2000000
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
  interactions: 1000000
  episodes: 6656
  successes: 0
  wall_s: 2120.154
- robot: tdcr3
  task: random-targets
  world: kinematic
  sweep:
    case: tdcr3, end effector
  points:
  - seg_3
  policy: tdcr3-random-targets-tdcr3_end_effector.zip
  interactions: 1000000
  episodes: 6685
  successes: 34
  wall_s: 3356.98
