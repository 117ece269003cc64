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
  \ three points:\n\n- snake20, kmf: 100 % [96, 100], 23 [17, 29.75] against 100 %\
  \ [96, 100], 42 [32.75, 50];\n  broyden: 90 % [83, 94], 31 against 94 % [88, 97],\
  \ 39.\n- snake50, kmf: 99 % [95, 100], 48 [36, 66.25] against 82 % [73, 88], 91.5\
  \ [73.75, 129.75];\n  broyden 68 % [58, 76], 79.5 against 57 % [47, 66], 127.5.\n\
  - kmf explores min(m, 6 n) orthogonal steps at the start (6 for the end effector,\
  \ 18 for\n  three points) and fits the latest min(m, 6 n) + 3 observations (9 or\
  \ 21); it explores\n  again where a prediction misses (a median 9 and 21 exploration\
  \ steps in all on snake20,\n  12 and 37.5 on snake50).\n- The difference of the\
  \ median steps, three points minus end effector, over all\n  episodes (a failure\
  \ counting 150), with a percentile bootstrap 95 % interval (2,000\n  resamples,\
  \ as `kmfbench compare`): snake20, kmf +19 [+16.5, +22.5] and broyden +8 [+4.5,\n\
  \  +14]; snake50, kmf +43.5 [+36, +52.5] and broyden +48 [+24, +75.5]. Every interval\
  \ lies\n  above zero.\n- The paper's claim does not show here: three points take\
  \ more steps than the end\n  effector alone on both snakes, with both model-free\
  \ controllers (kmf's local model of\n  three points has 18 displacement dimensions\
  \ to identify, the end effector's 6). The\n  goal of 95 % for kmf is met on snake20\
  \ with both arrangements and on snake50 with the\n  end effector (99 %), not with\
  \ three points (82 %). On 100 other targets of this kind\n  (one-off runs, seed\
  \ 11) snake50 reached 98 % with the end effector and 74 % with three\n  points.\n\
  - Where snake50's three-point steps go (`python benchmarks/model_miss.py --study\n\
  \  hyper-redundancy --cell 21 --episodes 100`, its first 100 targets, grouped by\
  \ the worst\n  point's DQdist before a step): kmf spends 58.7 steps per episode\
  \ beyond 0.3, 19.8 between\n  0.1 and 0.3 and 21.9 within 0.1, the servo with the\
  \ true Jacobian 10.9, 1.6 and 9.9 (93 %\n  reached). kmf's local model misses a\
  \ control step's displacement by a median 0.52 of it\n  beyond 0.3 and 1.69 within\
  \ 0.1; a least-squares Jacobian on the same 21 neighbours\n  misses as much (0.51\
  \ and 1.62), the true Jacobian's first order 0.05: 21 observations\n  of 50 actuators\
  \ do not hold the directions its steps take.\n\n**The damping relative to the directions\
  \ that move the points** (kmf-damped-over-all-actuators:\nkmf with `damping_scale:\
  \ actuators`, its action damping relative to the local model's mean\nsquared gain\
  \ over all m actuator directions, where kmf's is relative to the gain over the\n\
  min(m, 6 n) directions that move the points, m / min(m, 6 n) times as large): on\
  \ snake50\nit reaches 91 % [84, 95] with the end effector and 75 % [66, 82] with\
  \ three points, in 52\nand 95 steps (kmf: 99 and 82 %, in 48 and 91.5). Over all\
  \ actuators, a 50-joint snake's end\neffector is damped 6/50 as much as a 6-joint\
  \ arm's with the same gains. On snake20 the\ntwo are within a step of each other\
  \ at the same success. On the 100 other targets\n(seed 11) snake50 reached 92 and\
  \ 75 % with the damping over all actuators, 98 and 74 %\nwith kmf's.\n\n**Positions\
  \ first, ended on a stall** (kmf-positions-until-reach: kmf whose positions-first\n\
  phase lasts until every point is within 0.2 m of its target's position; kmf also\
  \ ends it\nwhen it stalls, `reports/panda-start`): on snake50 it reaches 97 % [92,\
  \ 99] with the end\neffector and 72 % [63, 80] with three points, in 54.5 and 112\
  \ steps (kmf: 99 and 82 %, in\n48 and 91.5). On snake20 the two are within a step\
  \ of each other at the same success.\n\n**Exploration instead of discovery** (kmf-with-discovery:\
  \ kmf moving each actuator once,\nthen fitting the latest m + 3 observations): on\
  \ snake50 it reaches 43 % [34, 53] with the\nend effector and 53 % [43, 62] with\
  \ three points, in 150 and 144 steps; on snake20 99 and\n100 %, in 43 and 41 steps.\
  \ Its 50 discovery moves cost a third of the budget, and its 53\nneighbours span\
  \ a path too long for one linear model: one-off runs of an earlier kmf (its\npositions-first\
  \ phase without the stall rule) with S given (no moves) but the same 53\nneighbours\
  \ reached 70 and 57 % of snake50's targets, with 20 neighbours 88 and 63 %. kmf's\n\
  fused fit needs S only to choose its point, and on a chain the last point moves\
  \ with every\nactuator: where m > 6 n it makes no discovery moves.\n\n**The action\
  \ damping** (kmf-undamped: kmf without it): snake20's end effector 96 % [90,\n98]\
  \ without it, 100 % with it; snake50's 78 % [69, 85] and 99 %; with three points\
  \ 98 and\n55 % without it (100 and 82 % with it). Where the undamped end effector's\
  \ failures stall\n(`python benchmarks/near_target_steps.py --report reports/hyper-redundancy\
  \ --sigma 0.03\n--near 0.1`): on snake20, all 4 of its failures come within DQdist\
  \ 0.1 of the target;\nthere, a median 64 % of their control steps take the end effector\
  \ farther away (22 % in\nthe successful episodes), and their actuation lies mostly\
  \ in the null space of the true\nJacobian (a median part of 0.99, against 0.89 in\
  \ the successful episodes and 0.84 for a\ndirection drawn at random). On snake50,\
  \ 14 of kmf-undamped's 22 failures and kmf's one\nfailure come within 0.1 of the\
  \ target.\n"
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
    position_patience: 4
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
    damping_scale: rank
    limit_escape: 0.8
    escape_patience: 4
    max_escapes: 3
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
    position_patience: 4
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
    damping_scale: rank
    limit_escape: 0.8
    escape_patience: 4
    max_escapes: 3
    solver: batched
- name: kmf
  label: kmf-damped-over-all-actuators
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
    position_patience: 4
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
    damping_scale: actuators
    limit_escape: 0.8
    escape_patience: 4
    max_escapes: 3
    solver: batched
- name: kmf
  label: kmf-positions-until-reach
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
    position_patience: null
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
    damping_scale: rank
    limit_escape: 0.8
    escape_patience: 4
    max_escapes: 3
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
    position_patience: 4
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
    damping_scale: rank
    limit_escape: 0.8
    escape_patience: 4
    max_escapes: 3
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
    position_patience: 4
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
