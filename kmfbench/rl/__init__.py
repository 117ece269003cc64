"""Reinforcement-learning baselines beside KMF (docs/rl.md): Stable-Baselines3 policies trained
on a study's episodes (``kmfbench train``, :mod:`kmfbench.rl.train`) through an adapter of the
vector environment to SB3's ``VecEnv`` (:mod:`kmfbench.rl.vec_env`), run by the ``sb3``
controller (:mod:`kmfbench.controllers.sb3`) from a study's ``trained:`` file.

stable-baselines3 is an optional extra (``pip install 'kmfbench[rl]'``): importing this
package imports neither it nor torch; its modules import it.
"""

from __future__ import annotations

ALGOS = ("ppo", "sac")  #: the algorithms kmfbench train runs
#: a training episode's seed is this plus the training seed (the tuning split's, else the
#: study's) plus its index: above any study's own seeds, so that no training episode is an
#: episode of the study (its target, start and streams)
TRAIN_SEED_OFFSET = 1_000_000_000
