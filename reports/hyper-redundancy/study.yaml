name: hyper-redundancy
description: 'The robots the paper is about: the 20- and 50-joint snakes (the kmf9
  pattern), reaching 100 random targets each (the poses at joint vectors uniform in
  [-0.5, 0.5] rad) with the end effector alone or with three points along the chain
  (the links ending a third, two thirds and all of it), within 150 steps from home.
  Do more control points take fewer steps (the paper''s claim)? The table "Against"
  compares each controller with the study''s first; the cells table gives each arrangement''s
  steps with their quartiles.

  '
notes: "**Do more control points take fewer steps?** Success with its Wilson 95 %\
  \ interval, then\nthe median steps [quartiles] over all episodes, end effector against\
  \ three points:\n\n- snake20, kmf: 100 % [96, 100], 22 [14.75, 32] against 100 %\
  \ [96, 100], 42 [31.5, 51];\n  broyden: 90 % [83, 94], 31 against 94 % [88, 97],\
  \ 39.\n- snake50, kmf: 90 % [83, 94], 57 [44, 85.25] against 68 % [58, 76], 120\
  \ [83.75, 150];\n  broyden 68 % [58, 76], 79.5 against 55 % [45, 64], 129.5.\n-\
  \ kmf explores min(m, 6 n) orthogonal steps at the start (6 for the end effector,\
  \ 18 for\n  three points) and fits the latest min(m, 6 n) + 3 observations (9 or\
  \ 21); it explores\n  again where a prediction misses (a median 9 and 21 exploration\
  \ steps in all on snake20,\n  14 and 36 on snake50).\n- The difference of the median\
  \ steps, three points minus end effector, over all\n  episodes (a failure counting\
  \ 150), with a percentile bootstrap 95 % interval (2,000\n  resamples, as `kmfbench\
  \ compare`): snake20, kmf +20 [+15, +23.5] and broyden +8 [+4.5,\n  +14]; snake50,\
  \ kmf +63 [+43, +77.5] and broyden +50 [+24, +77]. Every interval lies\n  above\
  \ zero.\n- The paper's claim does not show here: three points take more steps than\
  \ the end\n  effector alone on both snakes, with both model-free controllers (kmf's\
  \ local model of\n  three points has 18 displacement dimensions to identify, the\
  \ end effector's 6). The\n  goal of 95 % for kmf is met on snake20 with both arrangements,\
  \ not on snake50 (90 and\n  68 %). On 100 other targets of this kind (one-off runs)\
  \ snake50 reached 87 % with the\n  end effector and 66 % with three points.\n\n\
  **Exploration instead of discovery** (kmf-with-discovery: kmf as it was before,\
  \ which moved\neach actuator once and then fitted the latest m + 3 observations):\
  \ on snake50 it reaches\n50 % [40, 60] with the end effector and 38 % [29, 48] with\
  \ three points, in 148 and 150\nsteps; on snake20 100 % with both, in 40 and 38.5\
  \ steps. Its 50 discovery moves cost a\nthird of the budget, and its 53 neighbours\
  \ span a path too long for one linear model:\none-off runs with S given (no moves)\
  \ but the same 53 neighbours reached 70 and 57 % of\nsnake50's targets, with 20\
  \ neighbours 88 and 63 %. kmf's fused fit needs S only to choose\nits point, and\
  \ on a chain the last point moves with every actuator: where m > 6 n it makes\n\
  no discovery moves.\n\n**The action damping** (kmf-undamped: kmf without it): snake20's\
  \ end effector 95 % [89,\n98] without it, 100 % with it; snake50's 76 % [67, 83]\
  \ and 90 %; with three points 99 and\n57 % without it (100 and 68 % with it). Where\
  \ the undamped end effector's\nfailures stall (`python benchmarks/near_target_steps.py\
  \ --report reports/hyper-redundancy\n--sigma 0.03 --near 0.1`): on snake20, all\
  \ 5 of its failures come within DQdist 0.1 of the\ntarget; there, a median 68 %\
  \ of their control steps take the end effector farther away\n(25 % in the successful\
  \ episodes), and their actuation lies mostly in the null space of\nthe true Jacobian\
  \ (a median part of 0.99, against 0.89 in the successful episodes and 0.84\nfor\
  \ a direction drawn at random). On snake50, 16 of kmf-undamped's 24 failures and\
  \ 6 of\nkmf's 10 come within 0.1 of the target.\n"
seed: 0
robots:
- snake20
- snake50
controllers:
- name: kmf
  params:
    k: 4
    k_over_actuators: null
    k_over_rank: 3
    combine: fused
    delta: 0.05
    explore_steps: rank
    reexplore_steps: 1
    reexplore_threshold: 0.05
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    neighbours: recent
    kernel: null
    exploration: orthogonal
    dither: 0.0
    excite: 0.02
    excite_taper: 0.15
    min_observations: 1
    position_first: 0.2
    position_ridge: 1.0
    discovery: auto
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    ridge_min: 0.0001
    ridge_good: 0.3
    ridge_bad: 0.6
    fused_loss: squares
    lbfgs_iters: 5
    lbfgs_tol: 1.0e-10
    proximal: 3.0
    action_damping: 0.01
    solver: batched
- name: kmf
  label: kmf-undamped
  params:
    k: 4
    k_over_actuators: null
    k_over_rank: 3
    combine: fused
    delta: 0.05
    explore_steps: rank
    reexplore_steps: 1
    reexplore_threshold: 0.05
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    neighbours: recent
    kernel: null
    exploration: orthogonal
    dither: 0.0
    excite: 0.02
    excite_taper: 0.15
    min_observations: 1
    position_first: 0.2
    position_ridge: 1.0
    discovery: auto
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    ridge_min: 0.0001
    ridge_good: 0.3
    ridge_bad: 0.6
    fused_loss: squares
    lbfgs_iters: 5
    lbfgs_tol: 1.0e-10
    proximal: 3.0
    action_damping: 0.0
    solver: batched
- name: kmf
  label: kmf-with-discovery
  params:
    k: 4
    k_over_actuators: 3
    k_over_rank: null
    combine: fused
    delta: 0.05
    explore_steps: 0
    reexplore_steps: 1
    reexplore_threshold: 0.05
    step: 0.15
    interpolation: decoupled
    max_action: 0.2
    neighbours: recent
    kernel: null
    exploration: orthogonal
    dither: 0.0
    excite: 0.02
    excite_taper: 0.15
    min_observations: 1
    position_first: 0.2
    position_ridge: 1.0
    discovery: move
    discovery_delta: null
    discovery_threshold: null
    eta: null
    averaging: per_point
    ridge: 0.01
    ridge_min: 0.0001
    ridge_good: 0.3
    ridge_bad: 0.6
    fused_loss: squares
    lbfgs_iters: 5
    lbfgs_tol: 1.0e-10
    proximal: 3.0
    action_damping: 0.01
    solver: batched
- name: broyden
  params:
    probe: 0.02
    step: 0.15
    damping: 0.1
    max_action: 0.2
    alpha: 1.0
    interpolation: decoupled
    position_first: null
- name: oracle
  params:
    restarts: 8
    iterations: 30
    tolerance: 1.0e-06
    max_action: 0.2
    step: 0.15
    damping: 0.2
tasks:
- name: random-targets
  targets:
    random:
      count: 100
      low: -0.5
      high: 0.5
      seed: 0
seeds: 1
budget: 150
sigma: 0.03
noise:
  mm: 0.0
  deg: 0.0
limits: auto
sweep:
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee:
      - 1.0
      3-points:
      - 0.34
      - 0.67
      - 1.0
reference: []
device: auto
dtype: float64
traces: summary
shard_size: 1000
