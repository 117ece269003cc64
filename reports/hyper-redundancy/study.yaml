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
  \ interval, then\nthe median steps [quartiles], end effector against three points:\n\
  \n- snake20, kmf: 93 % [86, 97], 37 [31, 54] against 100 % [96, 100], 40 [31, 55]:\n\
  \  three points reach more targets, in steps that overlap; broyden: 90 % [83, 94],\
  \ 31\n  against 94 % [88, 97], 39.\n- snake50, kmf: 38 % [29, 48] against 33 % [25,\
  \ 43], both at the 150-step budget in the\n  median; broyden 68 % [58, 76] against\
  \ 55 % [45, 64]. 50 actuators cost 50 discovery\n  steps, and kmf then re-explores\
  \ (a median 47 exploration steps with the end effector,\n  36.5 with three points):\
  \ its predictions of the displacements miss by more than the\n  re-exploration threshold;\
  \ with no re-exploration, a smaller discovery move, a larger\n  ridge or a larger\
  \ local model (m + 10 to m + 50 observations) its end effector reached\n  30 to\
  \ 44 % of these targets in one-off runs, no more.\n- The difference of the median\
  \ steps, three points minus end effector, over all\n  episodes (a failure counting\
  \ 150), with a percentile bootstrap 95 % interval (2,000\n  resamples, as `kmfbench\
  \ compare`): snake20, kmf +3 [-2.5, +8] and broyden +8\n  [+4.5, +14]; snake50,\
  \ kmf 0 [0, 0] (both at the budget) and broyden +50 [+24, +77].\n  No interval lies\
  \ below zero.\n- The paper's claim does not show here: on snake20 three points reach\
  \ more targets (100\n  against 93 %) in as many steps, on snake50 no more. The goal\
  \ of 95 % for kmf is met on\n  snake20 with three points, not with its end effector\
  \ (93 %; on 200 other targets of\n  this kind, in one-off runs, 88 % with the adaptive\
  \ ridge and 89.5 % with the fixed\n  one), and not on snake50.\n- Where the end\
  \ effector's failures stall (`python benchmarks/near_target_steps.py\n  --report\
  \ reports/hyper-redundancy --sigma 0.03 --near 0.1`): on snake20, 5 of kmf's 7\n\
  \  failures come within DQdist 0.1 of the target; there, a median 54 % of their\
  \ control\n  steps take the end effector farther away (none in the successful episodes),\
  \ and their\n  actuation lies mostly in the null space of the true Jacobian (a median\
  \ part of 0.96,\n  against 0.78 in the successful episodes and 0.84 for a direction\
  \ drawn at random). On\n  snake50, 52 of the 62 failures never come within 0.1 of\
  \ the target.\n"
seed: 0
robots:
- snake20
- snake50
controllers:
- name: kmf
  params:
    k: 4
    k_over_actuators: 3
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
- name: kmf
  label: kmf-undamped
  params:
    k: 4
    k_over_actuators: 3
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
    action_damping: 0.0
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
