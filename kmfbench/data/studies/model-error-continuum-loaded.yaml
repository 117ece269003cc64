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
