name: physics
description: >
  Arms in MuJoCo (the physics world): gravity, position servos of finite gain (kp 2000 N m/rad,
  kv 200), armature, and a payload of 0, 1 or 3 kg at the end link, or 3 kg picked up after 10
  steps; a command moves the servos' setpoints and the arm settles below them. The Panda
  (link masses from franka_description, the identified parameters of Gaz et al., RA-L 2019),
  the iiwa14 (Drake's model) and kmf9 (no masses in its URDF: the stated rod default, 2 kg/m),
  with the end effector and three points along the chain; 200 random targets per cell (joints
  uniform in +-1 rad within the limits), sigma 0.03 and 0.01, budget 150. The references plan on
  the kinematic model (nominal: no gravity, no payload).
notes: |
  **kmf reaches 98 to 100 % of the targets of every cell at sigma 0.01** (about 2 cm or 1.1
  degrees; the goal: at least 95 %), 4,790 of 4,800 in all (99.8 % [99.6, 99.9]), and 4,798 of
  4,800 at sigma 0.03: on the Panda, the iiwa14 and kmf9, with the end effector and with three
  points, with no payload, 1 and 3 kg and 3 kg picked up after 10 steps. The lowest cell is the
  Panda's end effector with 1 kg, 196 of 200 (98.0 % [95.0, 99.2]). Eight of kmf's ten failures at
  sigma 0.01 are the Panda's end effector; all ten spend the budget after 20 to 64 exploration
  steps (the mean over its successes: 5.7). Five end just outside sigma (DQdist 0.010 to 0.020,
  5 to 30 mm off: the Panda's target 126 with no payload and 1 kg, its target 140 with 1 kg, kmf9's
  target 109 with 3 kg, the iiwa14's three points' target 60 with 1 kg); five are held at a wrong
  orientation, 106 to 410 mm and 19 to 163 degrees off (the Panda's targets 9, 19, 121, 198 and
  126 with 3 kg picked up; 19 and 126 fail so at sigma 0.03 too). Their targets start nearer
  than the successes' (median DQdist 0.58 against 0.71).

  **Steps against broyden's**: kmf's median (over every episode, a failure at the budget) is at
  most broyden's in 23 of the 24 cells at sigma 0.01: with the end effector on the Panda (24 to
  25 against 38 to 42), the iiwa14 (28 to 29 against 36 to 38.5) and kmf9 (27 to 29 against 31
  to 33), with three points on kmf9 (28 to 29 against 29), the Panda (18 to 19 against 19) and
  the iiwa14 with no payload, 1 and 3 kg (20 against 20). The goal is missed in one cell by one
  step: the iiwa14's three points with 3 kg picked up at step 10, 21 against 20. Paired on the
  same 200 targets, kmf's median minus broyden's is +1 [-1, +2] there (2,000 resamples of the
  pairs), and kmf's mean is the lower (22.7 against 25.7 steps). The pickup does not cost kmf
  steps: against 3 kg from the start, on the same targets, it takes a mean 0.2 steps fewer (63
  targets more, 48 fewer, 89 the same). With three points on the iiwa14 kmf takes more steps
  than broyden on 96 to 106 of the 200 targets of each payload and fewer on 80 to 85: both make
  the same 7 discovery moves; then kmf explores a median 1 step after a prediction that missed
  (broyden never explores) and takes 12 control steps against broyden's 13 (medians at sigma
  0.01). Those steps pay for themselves: with no re-exploration (`explore: {reexplore_steps:
  0}`) or with it at a threshold of 0.1, kmf's median in that cell stays 21, its control steps
  rise to 14 (`python benchmarks/kmf_candidates.py --only physics-all`,
  `benchmarks/results/kmf-candidates-reexplore-cpu.json`, whose kmf and broyden episodes are
  this report's). Most of kmf's earlier gap came from its positions-first distance, 0.2 m until this run,
  chosen on kmf9 alone (`reports/kmf-ablation`); measured one value at a time on every world
  with `python benchmarks/kmf_candidates.py` (`benchmarks/results/kmf-candidates-single-cpu.json`
  and `kmf-candidates-physics-all-cpu.json`, made with 0.2 as the preset), 0.3 met the median in
  23 cells against 16, took no more steps on any other world and lost one or two targets in
  end-effector cells (here the Panda's: 98 and 99 % with 1 kg and none, against 99 and 100 %).
  No value from 0.3 to 0.4 met all 24 cells (0.35: 22, 0.4: 23, each missing a three-point cell
  with 3 kg picked up by one step). The step of 0.2 or a re-exploration threshold of 0.1 alone
  left the three-point medians above broyden's. broyden reaches 84.5 % [83.5, 85.5] at sigma
  0.01 (89.7 % at 0.03), 63 to 64.5 % of the Panda's end-effector targets with every payload; its
  742 failures spend the budget a median 56 mm and 2.8 degrees off (DQdist 0.056), from targets
  that start farther (median DQdist 0.80 against 0.69 for its successes).

  **The nominal references do not fall**: oracle plans on the kinematic model (no gravity, no
  payload) and reaches all 4,800 targets at each sigma (100 % [99.9, 100]) in a median 5 steps
  (6 in one cell): on its way to where the nominal model puts the target it commands the
  joints' remaining gap to that solution at each step (the setpoints step past it by the sag)
  and ends a median 0.6 mm off; the sag under 2000 N m/rad servos (a few millimetres to
  centimetres) is within those steps' reach, and the nominal model's error costs steps, not
  targets. oracle-servo reaches 99.2 % [98.9, 99.4] at sigma 0.01 (40 failures, half of them with
  three points on kmf9, starting far: median DQdist 1.35 against 0.70, ending 92 mm off).

  **screws** reaches 95.2 % [94.6, 95.8] at sigma 0.01 (95.6 % at 0.03) in a median 15 steps.
  224 of its 229 failures at sigma 0.01 are with three points: the iiwa14's 144 of 800 (79 to 84 %
  per cell), the Panda's 41 and kmf9's 39; after its moves and plans they spend the budget a
  median 49 mm and 129 degrees off: held at an orientation far from the target's. With the end
  effector two targets fail: the Panda's target 63 with 1 kg, 3 kg and 3 kg picked up (105 to 129
  mm and 39 to 51 degrees off; reached with no payload) and kmf9's target 138 with no payload and
  with 3 kg picked up (111 mm and 14 degrees off; reached with 1 and 3 kg). **kmf-paper** (the
  paper as printed) reaches 31.5 % [30.2, 32.9] at sigma 0.01 (65.4 % at 0.03), from 3.5 to 4 % of
  kmf9's three-point targets to 54 % in its best cell (the iiwa14's three points with 3 kg); its
  failures spend the budget just outside sigma (median DQdist 0.036) after a mean 58 exploration
  steps.

  kmf9's URDF has no masses: it got the stated rod default (2 kg/m, radius 0.03 m) on every
  link; the Panda's masses are franka_description's (Gaz et al., RA-L 2019), the iiwa14's Drake's.

  Regenerate: `kmfbench run physics` (61 minutes on two cores: 57,600 episodes).

  Moved since the previous run: kmf's positions first to 0.3 m (was 0.2); the kmf and screws
  cells were rerun, the others kept (their parameters did not change). kmf at sigma 0.01: 99.9 %
  [99.8, 100] -> 99.8 % [99.6, 99.9] (4,795 -> 4,790 targets), median steps of its successes 27
  -> 25; at 0.03 4,800 -> 4,798; per cell (median steps over every episode, sigma 0.01) three
  points on the Panda 22.5 to 23 -> 18 to 19, on the iiwa14 23.5 to 24 -> 20 to 21, on kmf9 29 ->
  28 to 29, end effector on the Panda 26 -> 24 to 25, the iiwa14 30.5 to 32 -> 28 to 29, kmf9
  29.5 to 31 -> 27 to 29; cells at most broyden's median 16 -> 23 of 24; the Panda's end
  effector with no payload 100 -> 99 % and with 1 kg 99 -> 98 %, the iiwa14's three points with
  1 kg 100 -> 99.5 %, the Panda's end effector with 3 kg 99.5 -> 99.5 % (target 140 now reached,
  198 not). screws: every episode as before.
seed: 0
robots: [panda, iiwa14, kmf9]
controllers:
  - {name: kmf}
  - {name: kmf-paper}
  - {name: screws}
  - {name: broyden}
  - {name: oracle}
  - {name: oracle-servo}
tasks:
  - name: random-targets
    targets: {random: {count: 200, seed: 0}}
world: {name: physics}
budget: 150
traces: summary  # per-step quartiles per cell, full steps of three episodes per cell
sweep:
  sigma:
    path: sigma
    values: [0.03, 0.01]
  arrangement:
    path: tasks[0].chain_fractions
    values:
      end effector: [1.0]
      three points: [0.34, 0.67, 1.0]
  payload:
    values:
      0 kg: {}
      1 kg: {world.payload: 1.0}
      3 kg: {world.payload: 3.0}
      3 kg picked up at step 10: {world.pickup: {step: 10, payload: 3.0}}
