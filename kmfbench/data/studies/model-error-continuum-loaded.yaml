name: model-error-continuum-loaded
description: >
  Where model-free control pays on a loaded continuum robot: tdcr3 in the physics world, its
  backbone an elastic rod (nitinol, 1 mm radius, 0.05 kg/m) mounted across gravity (gravity
  [0, -9.81, 0] in its base frame) that sags under its own weight and a tip payload swept from
  0 to 100 g; the references are handed the constant-curvature closed form, which knows no sag,
  and at the payload of 0 also that closed form with its segment lengths or tendon radii off by a
  relative standard deviation (drawn per episode from its sealed stream, the same directions at
  every level). The end effector alone and every segment's end, 200 random targets per cell
  (where the loaded rod settles at tendons uniform in +-70 % of their limits), sigma 0.01, budget
  150, from straight. Model-free: kmf and broyden; references: oracle, oracle-servo and
  oracle-broyden, as in `model-error`.
notes: |
  **The answer on a sagging tdcr3 at sigma 0.01.** kmf reaches 99.5 to 100 % of every cell, in a
  median 19 to 20 steps with the end effector and 14 with every segment's end, the same with any
  payload; broyden 96 to 99.5 % (end effector) and 99.5 to 100 % (every segment). The plain
  oracle, which plans on the constant-curvature model and returns to its plan between servo
  steps, is the one reference the sag breaks: 100 % (end effector) and 95 % (every segment) under
  the rod's own weight, 99 and 82 % with 10 g, 0 and 8 % from 20 g on, its failures stalled 0.08
  to 0.2 DQdist (32 to 86 mm) short; and 68 to 14 % with segment lengths or tendon radii off by
  20 to 40 %. The closed-loop references forgive the sag: oracle-servo keeps 96 to 100 % up to
  100 g (kmf above it, by a paired interval that excludes 0, only at 100 g with the end effector:
  +2 to +7 points) and 94 to 100 % with the model's dimensions off by up to 40 % (crossover at
  tendon radii off by 40 %); the hybrid (oracle-broyden) keeps 97 to 100 % everywhere, below kmf
  only with tendon radii off by 40 % and the end effector (+1 to +6 points). Where they succeed
  the references take 5 to 12 steps, kmf 14 to 20.

  So a rough constant-curvature model in a closed loop pays on this rod as far as it was swept:
  the model-free controllers' case is the open-loop plan (the sag and the model's dimensions move
  its fixed point) and, at the largest errors swept, a few points of success.

  Regenerate: `kmfbench run model-error-continuum-loaded` (18,000 episodes, about 11 minutes on 2
  cores).
seed: 0
robots: [tdcr3]
world: {name: physics, gravity: [0, -9.81, 0]}
controllers:
  - {name: kmf}
  - {name: broyden}
  - {name: oracle}
  - {name: oracle-servo}
  - {name: oracle-broyden}
tasks:
  - name: random-targets
    targets: {random: {count: 200, seed: 0}}
budget: 150
sigma: 0.01
traces: summary
sweep:
  arrangement:
    path: tasks[0].chain_fractions
    values:
      end effector: [1.0]
      every segment: [0.34, 0.67, 1.0]
  error:
    values:
      none: {}
      payload 0.01: {world.payload: 0.01}
      payload 0.02: {world.payload: 0.02}
      payload 0.05: {world.payload: 0.05}
      payload 0.1: {world.payload: 0.1}
      segment_length 0.2: {model.segment_length: 0.2}
      segment_length 0.4: {model.segment_length: 0.4}
      tendon_radius 0.2: {model.tendon_radius: 0.2}
      tendon_radius 0.4: {model.tendon_radius: 0.4}
