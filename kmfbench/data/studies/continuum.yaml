name: continuum
description: >
  Tendon-driven continuum robots (constant curvature, Webster and Jones 2010; tdcr2: two
  segments of four tendons, tdcr3: three segments of three tendons, the tendons of a segment
  routed through the segments below it; actuators in radians of bend, the pull that bends one
  segment by 1 rad) reaching random targets (pulls uniform in +-70 % of their limits) from
  straight, with the end effector, two points and every segment's end; sigma 0.03 and 0.01;
  1,000 targets per cell for kmf, broyden and oracle-servo (kmf-paper and oracle the first 200,
  screws, whose inverse kinematics is slow here, the first 20: the same targets);
  budget 150. A tendon bends its segment and bends the next one back, the common mode of a
  segment's tendons does nothing (a null space), and a segment bends in any direction: no
  joint of a chain of lower pairs.
seed: 0
robots: [tdcr2, tdcr3]
controllers:
  - {name: kmf}
  - {name: kmf-paper, episodes: 200}
  - {name: screws, episodes: 20}
  - {name: broyden}
  - {name: oracle, episodes: 200}
  - {name: oracle-servo}
tasks:
  - name: random-targets
    targets: {random: {count: 1000, seed: 0}}
budget: 150
traces: summary
sweep:
  arrangement:
    path: tasks[0].chain_fractions
    values:
      end effector: [1.0]
      two points: [0.5, 1.0]
      every segment: [0.34, 0.67, 1.0]
  sigma:
    path: sigma
    values: [0.03, 0.01]
