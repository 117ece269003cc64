name: kmf-ablation
description: >
  What each choice of the kmf preset is worth: kmf itself, then kmf with one of its choices
  undone at a time (the others kept); screws and three variants of it; kmf-paper
  (all of the paper's choices), and kmf-paper with the two choices that matter most
  (k = m + 3 neighbours, one fused fit) added one at a time and together.
  Three tasks on kmf9, with targets other than the paper studies use: 100 random targets
  for three control points (joint vectors uniform in [-1, 1] rad, target seed 1), the
  paper's single-point target with all nine joints, and the curled arch of
  paper-arrangements (task 3) with three control points; 20 seeds for the fixed targets.
notes: |
  **screws and its screws model.** screws makes the discovery moves on every robot and reads them
  as the robot's product of exponentials (`kmfbench/controllers/screws.py`); with `plan` it
  solves inverse kinematics on that model and moves along the straight line in joint space to
  the solution. Median steps on the random / 9-DoF target / arch tasks (every row here 100 %):

  - screws: 14 / 12 / 14 (9 of them the discovery moves; the 9-DoF target is near, 3 steps from
    where the moves leave the robot);
  - screws-servo (`plan: false`: damped least squares on the model's Jacobian toward the
    intermediate targets, as oracle-servo with the true Jacobian): 16 / 12 / 17;
  - screws-without-new-moves (`reidentify: 0`): the same episodes as screws, since the model
    never mispredicts a robot that stays put (`reports/adaptation` measures one that changes);
  - screws-discovery-delta=0.15 (moves of 0.15 rad instead of 0.05): 14 / 13 / 15, a step more
    here.
  - kmf, the local models (below): 24 / 12 / 30.

  screws' local models, which it falls back on where its model mispredicts twice (in no
  episode of screws here; in one of screws-servo, random target 23), are kmf's, whose DQreg
  L-BFGS solves with the proximal term (the ablation rows below).

  What the traces show for kmf and the paper's controller (the phase columns of
  results.csv, the distance figure and the failures table):

  - **kmf-paper spends its budget exploring.** On the random and arch tasks its median
    episode is 94 exploration steps of 150: its local models of 4 observations span 4 of
    the 9 actuator directions, eq. 26 averages the points' actuations, the predictions miss,
    and every miss re-explores. Fused (paper+fused), it explores less (22 and 28 steps) but
    stalls: one weight vector over 4 neighbours cannot fit 18 pose equations, the fitted
    weights shrink toward zero, the predicted "no motion" comes true, and nothing triggers
    exploration; no random or arch episode reaches (median final DQdist 0.15 and 0.24).
  - **Two choices carry the success rate**: a local model of min(m, 6 n) + 3 observations
    (12 with kmf9's three points) instead of 4 (k=4: 74 % [64.6, 81.6] of the random targets
    and 50 % [29.9, 70.1] of the arch, the failures at the budget) and one fit for all points
    instead of averaged per-point fits (averaged reaches 98 and 100 % but takes 42 and 47
    steps against 24 and 30). Added to the
    paper's controller together they lift it from 21 % [14.2, 30.0] to 96 % [90.2, 98.4] on
    the random targets and from 5 % [0.9, 23.6] to 85 % [64.0, 94.8] on the arch
    (paper+k=m+3+fused).
  - **The rest shaves steps**: paper+k=m+3+fused needs a median 49 steps on the random
    targets, 27 of them exploring; kmf needs 24, 2 exploring. No single other choice costs
    more than 2 points of success here (98 % of the random targets without positions first
    and with its ridge at 0.01, below; 99 % with k=m).
  - **Positions first** (the translations alone fitted until every point is within 0.3 m of
    its target's position, with a ridge of 1 meanwhile): without it
    (rotations-from-the-start) kmf reaches 98 % of the random targets in 24.5 steps, with it
    100 % in 24; with the ordinary ridge (position-ridge=0.01) 98 % in 23.5, its 2 failures
    at the budget with the worst point 171 and 180 mm off, on targets that start 1.33 and
    1.27 away (DQdist; kmf reaches them in 21 and 37 steps); its radius costs steps when
    small (positions-to-0.1: 29.5 on the random targets, 49 on the arch, against 24 and
    30). Its worth is measured at scale in `reports/robustness-10k`
    (kmf-rotations-from-the-start). The phase also ends when it stalls (4 control steps in a
    row in which the worst point's distance to its target's position stays above 0.95 times
    its smallest value so far, once the phase has gained 5 %, counting only steps the local
    model predicted): without that end (positions-until-reach) the 140 episodes are the
    same as kmf's; it matters on the Panda from franka_ros's start pose, on iiwa14 and on
    the snakes (`reports/panda-start`, `reports/compare-controllers`,
    `reports/hyper-redundancy`).
  - **DQreg by L-BFGS**: the default refines the linearised fit with five L-BFGS iterations
    and a proximal term mu * s * |w - w_lin|^2 (mu = 3). With the linearised fit alone
    (linearised-fit-only: 24 / 13 / 30), with mu from 1 to 10 or 20 iterations, success
    and median steps are kmf's within a step. Without the term (lbfgs-without-proximal:
    25.5 / 12 / 33) every target is reached, in 1.5 more steps on the random targets and 3
    more on the arch.
  - **The excite move's taper** (untapered-excitation: 24 / 13 / 30) changes nothing here
    beyond a step, at sigma 0.03: it is for precision, where the full 0.02 rad move pushes
    the robot off a target it is about to reach (`reports/precision`: kmf against
    kmf-untapered at sigma 0.003).
  - **The adaptive ridge** (from 0.01 down to 1e-4 while the local model predicts its
    displacements within 30 %, doubled back after a miss beyond 60 %): with the fixed ridge
    of 0.01 (fixed-ridge) kmf takes 27 steps on the random targets against 24, 31 on the
    arch against 30. A fixed small ridge (fixed-ridge=0.001) is as fast here (23 / 13 /
    30). Starting the adaptive ridge at 0.1 (adaptive-ridge-from-0.1) costs 4 steps on the
    random targets, 6.5 on the 9-DoF target and 6 on the arch (28 / 18.5 / 36).
  - **The action damping** (the size of the actuation that the weights give, 0.01
    relative, added to DQreg's objective, as damped least squares) changes little here
    (no-action-damping: 24 / 12.5 / 30.5, all targets reached; within half a step of kmf):
    kmf9 with three points has no self-motion to damp, and on the 9-DoF target it saves half
    a step.
    kmf makes it relative to the local model's gain over the min(m, 6 n) directions that
    move the points (`damping_scale: rank`): over all actuators
    (action-damping-over-all-actuators) the 9-DoF target takes 12 steps, as with kmf, the
    three-point tasks are the same episodes (m = min(m, 6 n)); on snake50 it reaches 97 and
    93 % (end effector, three points) where kmf reaches 99 and 96 %
    (`reports/hyper-redundancy`). Its worth shows for precision with the end effector
    (`reports/precision`, kmf-undamped beside kmf); on the snakes of `hyper-redundancy` it
    moves success by at most a point, on snake20 with three points in `compare-controllers`
    by 7 (85 % without it against 92 %).
  - **Discovery or exploration.** With three points kmf9's local model needs all 9 actuator
    directions (m <= 6 n), and kmf moves each actuator once (9 of a median 24 steps on the
    random targets, as broyden probes the same 9): one joint at a time,
    each move is a screw whose powers DQLC reproduces exactly. The same number of orthogonal
    exploration steps in random directions instead (no-discovery) costs half a step on the
    random targets and 5.5 on the arch (24.5 and 35.5 against 24 and 30). With the end
    effector alone (the 9-DoF target, m = 9 > 6) the local model can use 6 directions: kmf
    explores 6 orthogonal steps and fits the latest 9 observations, in a median 12 steps,
    where the 9 moves take 18 (discovery-moves) and, with m + 3 = 12 neighbours, 19
    (discovery-moves+k=m+3); 12 neighbours after the 6 exploration steps (k=m+3) take 12 as
    well.
  - **The posture damping** (where the actuation takes the robot, measured from where it
    started, damped beside its size: 0.02 times (m - r) / r, r = min(m, 6 n), fading in
    proportion to the square of the distance left within DQdist 0.15 of the target) is 0
    with kmf9's three points (m <= 6 n: no self-motion), so those tasks are the same
    without it (no-posture-damping). On the 9-DoF target (the end effector, 0.5 of it) it
    saves half a step: 12 against 12.5 without it, and 14.5 untapered
    (untapered-posture-damping: at full weight up to the target, which it then holds the end
    effector off). Its worth is on the snakes (`reports/hyper-redundancy`: snake50 with
    three points, 87 -> 96 %).

  Moved since the previous run (kmf's servo step to 0.2, was 0.15; every kmf-variant cell
  whose parameters changed and the screws cells rerun; step=0.1, step=0.25 and the
  kmf-paper rows kept). The old kmf row is the preset with step 0.15, so kmf's line in the
  comparison measures that change on these targets: 100 % both, median steps 24 -> 24 on
  the random targets (paired difference +0 [-2, +1]), 13 -> 12 on the 9-DoF target
  (-1 [-2, +2.5]), 30.5 -> 30 on the arch (-0.5 [-2, +1.5]); step=0.25 takes 23.5 /
  12.5 / 30. Cells whose paired interval excludes 0 (median steps, arch): no-excitation
  33 -> 30.5, delta=0.02 32 -> 34.5. Other quoted numbers: k=4 72 -> 74 % (random),
  60 -> 50 % (arch); averaged 44 -> 42 (random), 48.5 -> 47 (arch); position-ridge=0.01
  96 -> 98 % (random; 4 -> 2 failures), 24 -> 23.5 steps, so that the positions-first ridge
  no longer costs more than 2 points; rotations-from-the-start 24 -> 24.5 and
  positions-to-0.1 30 -> 29.5 (random); lbfgs-without-proximal 26 / 36 -> 25.5 / 33,
  fixed-ridge 27 / 32 -> 27 / 31, fixed-ridge=0.001 23 / 29 -> 23 / 30, no-discovery
  26 / 37 -> 24.5 / 35.5, no-action-damping 25.5 / 31 -> 24 / 30.5 (random / arch);
  adaptive-ridge-from-0.1 15.5 / 35 -> 18.5 / 36 (9-DoF / arch); on the 9-DoF target
  discovery-moves 17.5 -> 18, k=m+3 12.5 -> 12, no-posture-damping 12 -> 12.5 and
  untapered-posture-damping 14 -> 14.5 (the posture damping there now saves half a step
  where it cost one); k=m on the random targets 100 -> 99 %. positions-until-reach the same
  episodes as kmf, 140 of 140, as before. screws and its variants nothing but the one
  screws-servo episode that falls back on kmf's local models (random target 23: 69 -> 65
  steps), every median as before.

seed: 1
robots: [kmf9]
controllers:
  - {name: screws}
  - {name: kmf}
  - {name: screws, label: screws-servo, params: {plan: false}}
  - {name: screws, label: screws-without-new-moves, params: {reidentify: 0}}
  - {name: screws, label: screws-discovery-delta=0.15, params: {delta: 0.15}}
  - {name: kmf, label: k=4, params: {model: {k: 4, k_over_rank: null}}}
  - {name: kmf, label: k=m, params: {model: {k_over_rank: null, k_over_actuators: 0}}}
  - {name: kmf, label: k=m+3, params: {model: {k_over_rank: null, k_over_actuators: 3}}}
  - {name: kmf, label: neighbours-by-pose, params: {model: {neighbours: pose}}}
  - {name: kmf, label: averaged, params: {model: {combine: averaged, fused_loss: null}}}
  - {name: kmf, label: linearised-fit-only, params: {fit: {lbfgs_iters: 0, proximal: 0.0}}}
  - {name: kmf, label: lbfgs-without-proximal, params: {fit: {proximal: 0.0}}}
  - {name: kmf, label: proximal=1, params: {fit: {proximal: 1.0}}}
  - {name: kmf, label: proximal=10, params: {fit: {proximal: 10.0}}}
  - {name: kmf, label: lbfgs-20-iterations, params: {fit: {lbfgs_iters: 20}}}
  - {name: kmf, label: random-exploration, params: {explore: {kind: random}}}
  - {name: kmf, label: no-excitation, params: {explore: {excite: 0.0, excite_taper: null}}}
  - {name: kmf, label: untapered-excitation, params: {explore: {excite_taper: null}}}
  - {name: kmf, label: rotations-from-the-start, params: {positions: {first: null}}}
  - {name: kmf, label: positions-to-0.1, params: {positions: {first: 0.1}}}
  - {name: kmf, label: positions-until-reach, params: {positions: {patience: null}}}
  - {name: kmf, label: position-ridge=0.01, params: {positions: {ridge: 0.01}}}
  - {name: kmf, label: wait-for-k, params: {model: {min_observations: null}}}
  - {name: kmf, label: explore-2-first, params: {explore: {steps: 2}}}
  - {name: kmf, label: no-discovery, params: {discovery: none}}
  - {name: kmf, label: discovery-moves, params: {discovery: move}}
  - {name: kmf, label: discovery-moves+k=m+3, params: {discovery: move, explore: {steps: 0}, model: {k_over_rank: null, k_over_actuators: 3}}}
  - {name: kmf, label: no-reexploration, params: {explore: {reexplore_threshold: 1.0}}}
  - {name: kmf, label: reexplore-2-steps, params: {explore: {reexplore_steps: 2}}}
  - {name: kmf, label: reexplore-at-0.005, params: {explore: {reexplore_threshold: 0.005}}}
  - {name: kmf, label: delta=0.02, params: {explore: {delta: 0.02}}}
  - {name: kmf, label: step=0.1, params: {step: 0.1}}
  - {name: kmf, label: step=0.25, params: {step: 0.25}}
  - {name: kmf, label: fixed-ridge, params: {fit: {ridge_min: null}}}
  - {name: kmf, label: fixed-ridge=0.001, params: {fit: {ridge: 0.001, ridge_min: null}}}
  - {name: kmf, label: adaptive-ridge-from-0.1, params: {fit: {ridge: 0.1}}}
  - {name: kmf, label: no-action-damping, params: {damping: {action: 0.0}}}
  - {name: kmf, label: action-damping-over-all-actuators, params: {damping: {scale: actuators}}}
  - {name: kmf, label: no-posture-damping, params: {damping: {posture: 0.0, posture_taper: null}}}
  - {name: kmf, label: untapered-posture-damping, params: {damping: {posture_taper: null}}}
  - {name: kmf-paper}
  - {name: kmf-paper, label: paper+k=m+3, params: {model: {k_over_actuators: 3}}}
  - {name: kmf-paper, label: paper+fused, params: {model: {combine: fused, fused_loss: squares}}}
  - {name: kmf-paper, label: paper+k=m+3+fused, params: {model: {k_over_actuators: 3, combine: fused, fused_loss: squares}}}
tasks:
  - name: random-3-points
    control_points: [link_3, link_6, link_9]
    targets: {random: {count: 100, low: -1.0, high: 1.0, seed: 1}}
  - name: paper-target-9-dof
    control_points: [link_9]
    targets:
      poses:
        link_9: {xyz: [0.4218, 0.0240, 0.0605], euler_zyx: [0.6202, -0.6009, 2.7578]}
  - name: arch-3-points
    control_points: [link_3, link_6, link_9]
    targets: {config: [0.9, 0.8, -0.7, 0.9, 0.8, -0.9, 0.7, 0.9, 0.8]}
seeds: 20
budget: 150
traces: summary  # per-step quartiles per cell, full steps of three episodes per cell
sigma: 0.03
