study: rl-baselines
source: rl-baselines
algorithm: ppo
steps: 1000000
seed: 0
envs: 16
hyperparameters:
  policy: MlpPolicy
  n_steps: 128
  batch_size: 256
max_action: 0.2
actions: unit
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
commit: 16a880c73242d725f42648776c742bbde9e569b2
torch_threads: 1
wall_s: 3362.495
interactions: 2002944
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
  interactions: 1001472
  episodes: 6672
  successes: 0
  wall_s: 774.494
- robot: tdcr3
  task: random-targets
  world: kinematic
  sweep:
    case: tdcr3, end effector
  points:
  - seg_3
  policy: tdcr3-random-targets-tdcr3_end_effector.zip
  interactions: 1001472
  episodes: 9236
  successes: 3235
  wall_s: 2587.98
