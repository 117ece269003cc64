name: redundancy-scaling
description: >
  How the steps to a pose grow with the number of actuators: kmf9 and the 20-, 50-, 100- and
  200-joint snakes of its pattern (0.45 to 10 m long), reaching 200 random targets each (the
  poses at joint vectors uniform in [-1, 1] or in [-0.5, 0.5] rad) with the end effector
  alone or with three points along the chain (the links ending a third, two thirds and all
  of it), within 150 steps from home (straight). Per controller, the figure `scaling.png`
  draws median steps and success against the actuators, and the table "Against the
  actuators" gives the slope of the median steps per actuator.
notes: |
  **No model-free controller here takes steps that grow with the task rather than the robot.**
  Median steps over 200 targets (a failure at the budget), then success, at m = 9, 20, 50,
  100 and 200 actuators (kmf9, snake20 to snake200):

  | controller | end effector, +-0.5 rad | end effector, +-1 rad | 3 points, +-0.5 rad | 3 points, +-1 rad |
  |---|---|---|---|---|
  | kmf | 13, 21, 52, 111, 150; 100, 100, 98, 78, 0 % | 22, 42, 73.5, 150, 150; 100, 100, 96.5, 45.5, 0 % | 13, 39, 81, 149, 150; 100, 100, 94, 52, 0 % | 24, 71, 150, 150, 150; 100, 91.5, 26, 3, 0 % |
  | screws | 12, 24, 54, 103, 150; 100, 100, 100, 100, 0 % | 14, 26, 56, 103, 150; 99.5, 100, 100, 100, 0 % | 12, 23, 54, 111, 150; 100, 100, 100, 93, 0 % | 14, 26, 59, 114, 150; 100, 99.5, 98, 100, 0 % |
  | broyden | 14, 30, 84.5, 150, 150; 92, 91.5, 67.5, 33.5, 0 % | 26, 41, 150, 150, 150; 86.5, 80, 40, 10, 0 % | 14, 38, 136, 150, 150; 100, 92, 53, 9, 0 % | 26, 118, 150, 150, 150; 87.5, 57, 14, 0, 0 % |
  | oracle-servo (model) | 3, 5, 10, 17, 26; 100 % each | 7, 8, 12, 18, 23; 100 % each | 3.5, 5, 12, 19, 33; 100, 100, 95, 99, 100 % | 7, 12, 16, 20, 33; 97.5, 82.5, 95.5, 100, 100 % |

  screws and broyden pay one move per actuator before they control (snake200's 200 exceed the
  budget: 0 %); screws then plans on the screws it read and arrives within a few steps, so
  that its steps are m plus a few. kmf makes no such moves where m > 6 n (it explores min(m, 6
  n) = 6 or 18 primitives), yet its median steps grow as fast: 0.53 to 0.74 steps per actuator
  (screws 0.71 to 0.74, broyden 0.42 to 0.72; the table "Against the actuators", its slopes
  censored at the budget from snake100 on). oracle-servo, with the model, grows by 0.085 to
  0.154 steps per actuator.

  **Why kmf's steps grow with m** (`python benchmarks/bench_redundancy.py`,
  `benchmarks/results/redundancy-cpu.json`): kmf's actuation is a combination of its latest
  k = 6 n + 3 primitives (9 for the end effector, 21 for three points), so that every step
  lies in a k-dimensional subspace of the m actuators. On the true Jacobian at 20
  configurations (+-0.5 rad), the least-norm actuation for the same task-space step inside
  a random subspace of that size moves the joints 1.98, 3.57, 5.38 and 7.48 times as far as
  the least-norm one over all actuators (the oracle's) on snake20, 50, 100 and 200 with the
  end effector, 1.0 (k >= m), 2.97, 4.77 and 7.17 times with three points. The farther the
  joints move for a step, the farther the local model's linear prediction misses, the more
  steps re-explore (a miss above 0.05 DQdist): kmf's episodes on snake200's end effector
  spend 52 to 53 of their 150 steps exploring (snake20's: 9 to 14, on average), and end at
  a DQdist of 3.2 to 4.6 (medians) from targets 5.0 away. A model-free controller that spans more directions pays one step
  per direction; one that spans fewer pays in joint motion. The issue's goal (95 % on every
  snake within 6 n + 30 median steps) is not met here.

  **Compute.** kmf's controller costs, per step of 1,000 episodes in one batch, 141 and 147
  ms on snake100 and snake200 with the end effector against 122 ms on snake20 (three points:
  292 and 289 against 232 ms); the whole step (with the forward kinematics of 200 joints)
  2.84 times snake20's with the end effector and 2.17 times with three points
  (`benchmarks/results/redundancy-cpu.json`; this machine's timings vary by a third from run
  to run). From 64 actuators kmf finds the least spanned direction of its primitives from
  their k x k Gram matrix (k^2 m) instead of the m x m eigendecomposition (m^3: 2.9 s a step
  on snake200 before); below 64 (snake50: 308 ms, the slowest here) the robots keep their
  results bit for bit.

seed: 0
robots: [kmf9, snake20, snake50, snake100, snake200]
controllers:
  - {name: kmf}
  - {name: broyden}
  - {name: screws}
  - {name: oracle-servo}
tasks:
  - name: random-targets
    targets: {random: {count: 200, low: -1.0, high: 1.0, seed: 0}}
budget: 150
sigma: 0.03
traces: summary
scaling: true
sweep:
  arrangement:
    path: tasks[0].chain_fractions
    values:
      ee: [1.0]
      3-points: [0.34, 0.67, 1.0]
  range:
    values:
      1rad: {"tasks[0].targets.random.low": -1.0, "tasks[0].targets.random.high": 1.0}
      0.5rad: {"tasks[0].targets.random.low": -0.5, "tasks[0].targets.random.high": 0.5}
