# A two-segment tendon-driven continuum robot: kmfbench's reference geometry, with the
# constant-curvature kinematics of Webster and Jones 2010. Each segment has four tendons
# 90 degrees apart; the second segment's are turned by 45 degrees (offsets 0 and 45
# degrees). A pull of 0.0157 m at the tendon radius of 0.01 m is pi/2 rad of bend
# (1.57 rad, the actuator limits).
name: tdcr2
source: "kmfbench's reference geometry after Webster and Jones 2010's constant-curvature model (Int. J. Robotics Research 29(13), 2010)"
segments:
  - {length: 0.1, tendon_radius: 0.01, tendons: 4, offset: 0.0, max_pull: 0.0157}
  - {length: 0.1, tendon_radius: 0.01, tendons: 4, offset: 0.7853981633974483, max_pull: 0.0157}
# The backbone, for the physics world's elastic rod: a superelastic nitinol rod of 1 mm
# radius (Young's modulus 60 GPa, within the 40 to 75 GPa of austenitic nitinol; E I =
# 0.047 N m^2), 0.05 kg/m with its spacer disks and tendons. Straight and horizontal, its
# 0.2 m sag 2.1 mm at the tip under their own weight (w L^4 / 8 E I) and 5.6 mm more
# under a 10 g payload (P L^3 / 3 E I).
backbone: {youngs_modulus: 60.0e+9, backbone_radius: 0.001, linear_density: 0.05}
