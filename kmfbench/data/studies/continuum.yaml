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
notes: |
  **kmf reaches every target of every cell where it controls every segment's end**: 100 %
  [99.6, 100] of 1,000 on tdcr2 and on tdcr3 at sigma 0.03 and 0.01, in a median 12 (tdcr2)
  and 14 (tdcr3) steps, broyden's 12 and 14 (the goal: at least 99 % and at most broyden's
  median). With two points (tdcr3: the ends of its second and third segments) it reaches 100
  % too, in 14 steps. Its fused fit acts on every actuator: with the mask of eq. 29 (the
  actuators of the point the most actuators move) it reached 21.9 and 3.6 % of those two-point
  cells, because a tendon of the first segment, pulled alone, bends that segment and bends the
  second back (the bends are the least-squares solution for the pulls), so that it moves the
  ends of the second and third segments by a DQdist of 0.0017 per 0.05 of pull, below the
  discovery's threshold (a quarter of the move, which a rigid joint's move always exceeds):
  S said no point moved, and the fit could not use the first segment.

  **The end effector alone** (a redundant robot: 9 tendons, 6 bends, the common mode of each
  segment's tendons a null space): kmf 99.9 % of tdcr3's targets at sigma 0.01 (one episode
  spent the budget 0.135 away) and 100 % at 0.03; broyden 30 % and 60 %, kmf-paper 0 and 8.5
  %. From the traces of the first 30 episodes of tdcr3's end-effector cell at sigma 0.01:
  every failed broyden episode has stopped moving by step 50 (its distance the same at steps
  50, 100 and 150, a median 0.04 off), none against a limit; kmf-paper's failed episodes move
  on but do not close in (0.03 to 0.29 at step 150), their tendons' common mode drifted up to
  the limit (1.57) in some. oracle and oracle-servo, handed the closed form and its autograd
  Jacobian, reach 100 and 99.3 %.

  **screws** (the first 20 targets of each cell) reaches them all; where its model of screws
  mispredicts (a tendon is no screw) it makes its moves anew and then hands the episode to
  kmf: on tdcr3's end effector in a median 28.5 and 33.5 steps, where kmf alone takes 15 and
  20. Its inverse kinematics on a model that mispredicts is what makes it slow here (about a
  second per episode).

  Regenerate: `kmfbench run continuum` (about 8 minutes on two cores with the process pool).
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
