"""Episodes started together, stepped as the episode runner steps them.

A :class:`Cohort` holds one world (:func:`kmfbench.worlds.build`, uncalibrated: what a
model-free controller meets) for B episodes that start at the same time, and moves it as
:func:`kmfbench.episode.run` does: each step moves the episodes that have not stopped by
their commands (the others' commands zero, inactive), observes, counts the step and checks
the stopping rule, and a cohort whose episodes have all stopped or spent the budget is not
moved again. The same commands give the same states, step for step, as a controller's in the
runner (``tests/test_gym.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from kmfbench import dq, worlds
from kmfbench.controllers.observation import flat_observation
from kmfbench.worlds.episodes import Episodes

Tensor = torch.Tensor


@dataclass
class Outcome:
    """Per episode (B,): what one step (or the start) gave."""

    obs: Tensor  #: (B, 2 n 8) float32 on the CPU: the observed poses, then the targets as given (flat_observation)
    reward: Tensor  #: float64: the worst observed DQdist's decrease, plus the bonus where it succeeded now
    terminated: Tensor  #: bool: stopped (every observed point within sigma) or diverged
    truncated: Tensor  #: bool: every step of the budget spent, not stopped
    success: Tensor  #: bool: stopped with the true poses within sigma
    dist: Tensor  #: float64: the worst point's true DQdist
    pos_err_mm: Tensor  #: float64: the largest true position error
    rot_err_deg: Tensor  #: float64: the largest true rotation error
    steps: Tensor  #: long: actuations so far


class Cohort:
    """B episodes ``ep`` in one world, from their start."""

    def __init__(self, ep: Episodes, success_bonus: float = 1.0):
        self.world = worlds.build(ep)
        self.sigma, self.budget, self.bonus = ep.sigma, ep.budget, success_bonus
        q = self.world.state()
        self.device = q.device
        self.targets = ep.targets.to(q.dtype)
        self.seen = self.world.targets(self.targets)  # as the controller is given them
        B = len(ep.seeds)
        self.steps = torch.zeros(B, dtype=torch.long, device=self.device)
        self.done = torch.zeros(B, dtype=torch.bool, device=self.device)
        self.success = torch.zeros_like(self.done)
        self.told = torch.zeros_like(self.done)  # stopped, and said so by a step
        self.obs = self.world.observe()
        self.worst = dq.dist(self.obs, self.seen).amax(-1)
        self._check(torch.ones_like(self.done))

    def _check(self, active: Tensor) -> None:
        """The runner's stopping rule for the ``active`` episodes."""
        reached = (dq.dist(self.obs, self.seen) < self.sigma).all(-1) & active
        truly = (dq.dist(self.world.poses(), self.targets) < self.sigma).all(-1)
        self.success[reached] = truly[reached]
        self.done[reached] = True
        failed = self.world.diverged().to(self.device) & active
        self.success[failed] = False
        self.done[failed] = True

    def leave(self, row: int) -> None:
        """Episode ``row`` is given up (its sub-environment reset): it is not moved again."""
        self.done[row] = True
        self.told[row] = True

    def start(self) -> Outcome:
        """The episodes at their start (reward 0)."""
        return self._outcome(torch.zeros_like(self.worst), torch.zeros_like(self.done))

    def step(self, cmd: Tensor) -> Outcome:
        """Move the episodes that have not stopped by ``cmd`` (B, m), in actuator units; an
        episode that stopped at its start is not moved, and its first step says it stopped."""
        active = ~self.done & (self.steps < self.budget)
        reward = torch.zeros_like(self.worst)
        if active.any():  # (else the runner has left its loop)
            cmd = cmd.to(self.targets)
            self.world.actuate(torch.where(active.unsqueeze(-1), cmd, torch.zeros_like(cmd)), active)
            self.obs = self.world.observe()
            self.steps += active.long()
            self._check(active)
            worst = dq.dist(self.obs, self.seen).amax(-1)
            reward = torch.where(active, self.worst - worst, reward)
            self.worst = worst
        stopped_now = self.done & ~self.told
        self.told |= self.done
        return self._outcome(reward, stopped_now)

    def _outcome(self, reward: Tensor, stopped_now: Tensor) -> Outcome:
        true = self.world.poses()
        d = dq.dist(true, self.targets).amax(-1)
        pos, rot = dq.pose_error(true, self.targets)
        reward = reward + self.bonus * (self.success & stopped_now)
        return Outcome(obs=flat_observation(self.obs, self.seen), reward=reward.cpu(), terminated=self.done.cpu(),
                       truncated=((self.steps >= self.budget) & ~self.done).cpu(), success=self.success.cpu(),
                       dist=d.cpu(), pos_err_mm=pos.amax(-1).cpu(), rot_err_deg=rot.amax(-1).cpu(),
                       steps=self.steps.cpu())
