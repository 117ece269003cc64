# Franka Emika Panda: inertial parameters of the seven moving links.
#
# The values of frankaemika/franka_ros, franka_description/robots/common/inertial.yaml
# (commit c11f000c; copied unchanged into frankarobotics/franka_description,
# robots/fer/inertials.yaml), links link1 .. link7, every `origin rpy` there 0 0 0. That
# file says that they are not official inertial properties of the robot but the
# identification results of C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano and
# A. De Luca, "Dynamic Identification of the Franka Emika Panda Robot With Retrieval of
# Feasible Parameters Using Penalty-Based Optimization", IEEE RA-L 4(4), 2019.
# The link frames of franka_description are those of panda.urdf (Craig's modified DH
# frames of the maker's table): panda_link1 .. panda_link7 are link_1 .. link_7 here.
# Link 0 is the fixed base (no dynamics); the hand is not part of this robot (a payload
# stands in for a tool).
#
# mass in kg; com: the centre of mass in the link frame (m); inertia (kg m^2) about the
# centre of mass, in the axes of the link frame.
source: "franka_ros franka_description/robots/common/inertial.yaml (attributed there to Gaz et al., RA-L 2019)"
links:
  link_1:
    mass: 4.970684
    com: [0.003875, 0.002081, -0.04762]
    inertia: {xx: 0.70337, yy: 0.70661, zz: 0.0091170, xy: -0.00013900, xz: 0.0067720, yz: 0.019169}
  link_2:
    mass: 0.646926
    com: [-0.003141, -0.02872, 0.003495]
    inertia: {xx: 0.0079620, yy: 2.8110e-02, zz: 2.5995e-02, xy: -3.9250e-3, xz: 1.0254e-02, yz: 7.0400e-04}
  link_3:
    mass: 3.228604
    com: [2.7518e-02, 3.9252e-02, -6.6502e-02]
    inertia: {xx: 3.7242e-02, yy: 3.6155e-02, zz: 1.0830e-02, xy: -4.7610e-03, xz: -1.1396e-02, yz: -1.2805e-02}
  link_4:
    mass: 3.587895
    com: [-5.317e-02, 1.04419e-01, 2.7454e-02]
    inertia: {xx: 2.5853e-02, yy: 1.9552e-02, zz: 2.8323e-02, xy: 7.7960e-03, xz: -1.3320e-03, yz: 8.6410e-03}
  link_5:
    mass: 1.225946
    com: [-1.1953e-02, 4.1065e-02, -3.8437e-02]
    inertia: {xx: 3.5549e-02, yy: 2.9474e-02, zz: 8.6270e-03, xy: -2.1170e-03, xz: -4.0370e-03, yz: 2.2900e-04}
  link_6:
    mass: 1.666555
    com: [6.0149e-02, -1.4117e-02, -1.0517e-02]
    inertia: {xx: 1.9640e-03, yy: 4.3540e-03, zz: 5.4330e-03, xy: 1.0900e-04, xz: -1.1580e-03, yz: 3.4100e-04}
  link_7:
    mass: 7.35522e-01
    com: [1.0517e-02, -4.252e-03, 6.1597e-02]
    inertia: {xx: 1.2516e-02, yy: 1.0027e-02, zz: 4.8150e-03, xy: -4.2800e-04, xz: -1.1960e-03, yz: -7.4100e-04}
