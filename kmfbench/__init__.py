"""kmfbench: a benchmark suite for kinematic-model-free robot reaching controllers."""

__version__ = "0.1.0"
