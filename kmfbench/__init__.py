"""kmfbench: a benchmark suite for kinematic-model-free robot reaching controllers."""

import os

# Without MKL's conditional numerical reproducibility, a batched matrix product or
# eigendecomposition gives a matrix at a 16-byte-misaligned place in its batch other last
# digits than the same matrix alone, and an episode's result would depend on its batch.
# MKL reads this at its first call: kmfbench is imported before torch computes anything
# (the CLI, the tests' conftest); a user's own setting is kept.
os.environ.setdefault("MKL_CBWR", "AUTO,STRICT")

__version__ = "0.1.0"
