"""Robots: DH tables to URDF, URDF to batched kinematics, and the registry."""

from kmfbench.robots.model import Robot
from kmfbench.robots.registry import load, resolve, robot_files

__all__ = ["Robot", "load", "resolve", "robot_files"]
