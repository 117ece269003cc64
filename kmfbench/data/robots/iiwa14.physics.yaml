# KUKA LBR iiwa 14 R820: inertial parameters of the seven moving links.
#
# The values of Drake's model of the arm: RobotLocomotion/drake,
# manipulation/models/iiwa_description/urdf/iiwa14_no_collision.urdf (commit 007f5fc9),
# the <inertial> of iiwa_link_1 .. iiwa_link_7 (diagonal inertias, `origin rpy` 0 0 0).
# They are Drake's modelling values, not identified ones: that file notes KUKA's CAD
# masses beside some of them (link 2: 3.95 kg, link 3: 3.18, link 4: 2.74, link 5: 1.69,
# link 6: 1.8, link 7: 0.31; Drake uses 6.35, 3.5, 3.5, 3.5, 1.8, 1.2).
#
# Drake's link frames are not those of iiwa14.urdf (which has the DH frames of
# iiwa14.dh.yaml): each Drake link i is rigidly attached to link_i here by a constant
# transform (a signed permutation of the axes and an offset along one of them; found as
# inv(FK of link_i) @ (Drake's FK of iiwa_link_i), the same at any joint vector to
# 1e-15). The numbers below are Drake's centres of mass and inertias carried into link_i's
# frame by those transforms (the inertias stay diagonal, their entries permuted).
#
# mass in kg; com: the centre of mass in the link frame (m); inertia (kg m^2) about the
# centre of mass, in the axes of the link frame.
source: "Drake's iiwa14_no_collision.urdf (RobotLocomotion/drake), carried into the DH link frames of iiwa14.urdf"
links:
  link_1:
    mass: 5.76
    com: [0.0, 0.0825, -0.03]
    inertia: {xx: 0.033, yy: 0.0123, zz: 0.0333, xy: 0.0, xz: 0.0, yz: 0.0}
  link_2:
    mass: 6.35
    com: [-0.0003, 0.042, 0.059]
    inertia: {xx: 0.0305, yy: 0.011, zz: 0.0304, xy: 0.0, xz: 0.0, yz: 0.0}
  link_3:
    mass: 3.5
    com: [0.0, -0.0855, -0.03]
    inertia: {xx: 0.025, yy: 0.0076, zz: 0.0238, xy: 0.0, xz: 0.0, yz: 0.0}
  link_4:
    mass: 3.5
    com: [0.0, -0.034, 0.067]
    inertia: {xx: 0.017, yy: 0.006, zz: 0.0164, xy: 0.0, xz: 0.0, yz: 0.0}
  link_5:
    mass: 3.5
    com: [-0.0001, 0.1395, -0.021]
    inertia: {xx: 0.01, yy: 0.00449, zz: 0.0087, xy: 0.0, xz: 0.0, yz: 0.0}
  link_6:
    mass: 1.8
    com: [0.0, 0.0004, 0.0006]
    inertia: {xx: 0.0049, yy: 0.0036, zz: 0.0047, xy: 0.0, xz: 0.0, yz: 0.0}
  link_7:
    mass: 1.2
    com: [0.0, 0.0, -0.025]
    inertia: {xx: 0.001, yy: 0.001, zz: 0.001, xy: 0.0, xz: 0.0, yz: 0.0}
