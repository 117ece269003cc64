# A three-segment tendon-driven continuum robot: kmfbench's reference geometry, with the
# constant-curvature kinematics of Webster and Jones 2010. Each segment has three tendons
# 120 degrees apart; the tendon sets of the segments are turned by 20 degrees one from the
# next (offsets 0, 20 and 40 degrees). A pull of 0.0157 m at the tendon radius of 0.01 m is
# pi/2 rad of bend (1.57 rad, the actuator limits).
name: tdcr3
source: "kmfbench's reference geometry after Webster and Jones 2010's constant-curvature model (Int. J. Robotics Research 29(13), 2010)"
segments:
  - {length: 0.1, tendon_radius: 0.01, tendons: 3, offset: 0.0, max_pull: 0.0157}
  - {length: 0.1, tendon_radius: 0.01, tendons: 3, offset: 0.3490658503988659, max_pull: 0.0157}
  - {length: 0.1, tendon_radius: 0.01, tendons: 3, offset: 0.6981317007977318, max_pull: 0.0157}
# The backbone, for the physics world's elastic rod: a superelastic nitinol rod of 1 mm
# radius (Young's modulus 60 GPa, within the 40 to 75 GPa of austenitic nitinol; E I =
# 0.047 N m^2), 0.05 kg/m with its spacer disks and tendons. Straight and horizontal, its
# 0.3 m sag 10.5 mm at the tip under their own weight (w L^4 / 8 E I) and 18.7 mm more
# under a 10 g payload (P L^3 / 3 E I).
backbone: {youngs_modulus: 60.0e+9, backbone_radius: 0.001, linear_density: 0.05}
