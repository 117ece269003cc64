name: adaptation
description: >
  The KMF selling point, measured: the robot is not the one its model describes, or
  changes in the middle of an episode. kmf9, three control points (ends of links 3, 6 and
  9), 100 random targets (joint vectors uniform in [-1, 1] rad). The change: link 5 grows
  by 100 % (0.05 to 0.10 m), joint 4 gains a fixed offset of 0.3 rad, or both; it happens
  after 4 steps (the middle of an oracle episode), after 15 (the middle of a screws or
  broyden episode), or before the start (step 0: the model is wrong from the outset). The
  targets of a changed task are poses of the changed robot; the three tasks with both
  changes share their targets, `nominal` has the unchanged robot's. The oracles keep the
  original model: oracle solves inverse kinematics with it at the start and steps there
  (then servos with the camera); oracle-servo, with `feedback: camera`, measures the error
  from the camera and only its Jacobian is stale; with `feedback: model` (oracle-model) it
  also computes the current poses from its model, as a controller without a camera does. screws and
  broyden see only poses.
seed: 0
robots: [kmf9]
controllers:
  - {name: screws}
  - {name: kmf}
  - {name: broyden}
  - {name: oracle}
  - {name: oracle-servo}
  - {name: oracle-servo, label: oracle-model, params: {feedback: model}}
tasks:
  - name: nominal
    control_points: [link_3, link_6, link_9]
    targets: {random: {count: 100, low: -1.0, high: 1.0, seed: 0}}
  - name: link5-x2-at-4
    control_points: [link_3, link_6, link_9]
    targets: {random: {count: 100, low: -1.0, high: 1.0, seed: 0}}
    change: {step: 4, scale: {link_5: 2.0}}
  - name: joint4-offset-at-4
    control_points: [link_3, link_6, link_9]
    targets: {random: {count: 100, low: -1.0, high: 1.0, seed: 0}}
    change: {step: 4, offset: {joint_4: 0.3}}
  - name: both-from-start
    control_points: [link_3, link_6, link_9]
    targets: {random: {count: 100, low: -1.0, high: 1.0, seed: 0}}
    change: {step: 0, scale: {link_5: 2.0}, offset: {joint_4: 0.3}}
  - name: both-at-4
    control_points: [link_3, link_6, link_9]
    targets: {random: {count: 100, low: -1.0, high: 1.0, seed: 0}}
    change: {step: 4, scale: {link_5: 2.0}, offset: {joint_4: 0.3}}
  - name: both-at-15
    control_points: [link_3, link_6, link_9]
    targets: {random: {count: 100, low: -1.0, high: 1.0, seed: 0}}
    change: {step: 15, scale: {link_5: 2.0}, offset: {joint_4: 0.3}}
budget: 150
traces: summary  # per-step quartiles per cell, full steps of three episodes per cell
sigma: 0.03
