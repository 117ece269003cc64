name: adaptation
description: 'The KMF selling point, measured: the robot changes in the middle of
  each episode. kmf9, three control points (ends of links 3, 6 and 9), 100 random
  targets that the changed robot can reach (joint vectors uniform in [-1, 1] rad).
  After 10 steps, link 5 grows by 100 % (0.05 to 0.10 m), or joint 4 gains a fixed
  offset of 0.3 rad, or both; the `nominal` task has no change. The oracle keeps its
  original model: with `feedback: camera` (oracle) it measures the error from the
  camera and only its Jacobian is stale; with `feedback: model` (oracle-model) it
  also computes the current poses from its model, as a controller without a camera
  does. kmf and broyden see only poses. Compare each task''s success and steps with
  the nominal row of the same controller.

  '
seed: 0
robots:
- kmf9
controllers:
- name: kmf
  params: {}
- name: broyden
  params: {}
- name: oracle
  params: {}
- name: oracle
  label: oracle-model
  params:
    feedback: model
tasks:
- name: nominal
  control_points:
  - link_3
  - link_6
  - link_9
  targets:
    random:
      count: 100
      low: -1.0
      high: 1.0
      seed: 0
- name: link5-x2
  control_points:
  - link_3
  - link_6
  - link_9
  targets:
    random:
      count: 100
      low: -1.0
      high: 1.0
      seed: 0
  change:
    step: 10
    scale:
      link_5: 2.0
    offset: {}
- name: joint4-offset
  control_points:
  - link_3
  - link_6
  - link_9
  targets:
    random:
      count: 100
      low: -1.0
      high: 1.0
      seed: 0
  change:
    step: 10
    scale: {}
    offset:
      joint_4: 0.3
- name: both
  control_points:
  - link_3
  - link_6
  - link_9
  targets:
    random:
      count: 100
      low: -1.0
      high: 1.0
      seed: 0
  change:
    step: 10
    scale:
      link_5: 2.0
    offset:
      joint_4: 0.3
seeds: 1
budget: 150
sigma: 0.03
noise:
  mm: 0.0
  deg: 0.0
limits: auto
sweep: {}
reference: []
