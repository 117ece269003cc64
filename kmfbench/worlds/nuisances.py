"""The nuisances of real hardware, around any world.

Each is drawn per episode from the plant's own streams (hashes of the episode's seed with
their labels, :mod:`kmfbench.seeding`), which no controller is handed:

- **actuation** ``{gain_error: G, noise: N, backlash: D}``: each actuator executes its
  command times a fixed factor drawn uniform in ``1 +- G`` (an uncalibrated transmission),
  with relative Gaussian noise of standard deviation N per step, through a dead band of
  width D (actuator units: after a reversal the first D of the command moves nothing; the
  play starts centred, so the first move loses D / 2). The controller is told its command
  as clamped at the limits, not the motion made.
- **noise** ``{mm, deg}``: Gaussian tracking noise on each position and rotation axis of
  every observed pose.
- **camera** ``world | random``: with ``random``, every pose, observed and target, is given
  in a camera frame drawn per episode (a rotation uniform on SO(3), a translation of
  0.5 m standard deviation per axis).
- **actuators** ``listed | shuffled``: with ``shuffled``, the controller's actuator i is the
  world's actuator ``perm[i]`` of a permutation drawn per episode.

The model-based references are handed the camera's frame and the actuators' order (a
calibrated setup: ``calibrated``); the actuation errors and the tracking noise they meet as
every controller does.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch

from kmfbench import dq, seeding
from kmfbench.worlds.base import World

Tensor = torch.Tensor


@dataclass(frozen=True)
class Nuisances:
    gain_error: float = 0.0
    actuation_noise: float = 0.0
    backlash: float = 0.0
    noise_mm: float = 0.0
    noise_deg: float = 0.0
    camera: str = "world"  #: world | random
    actuators: str = "listed"  #: listed | shuffled

    @property
    def actuation(self) -> bool:
        return self.gain_error > 0 or self.actuation_noise > 0 or self.backlash > 0


def _draws(seeds: list[int], label: str, shape: tuple[int, ...], dtype: torch.dtype, normal: bool = False) -> Tensor:
    """(B, *shape) draws of each episode's own stream ``label``."""
    f = torch.randn if normal else torch.rand
    return torch.stack([f(*shape, generator=seeding.generator(s, label), dtype=dtype, device="cpu") for s in seeds])


class NuisancedWorld(World):
    """``inner`` with the nuisances ``nz`` of the episodes ``seeds`` (limits ``lo``, ``hi``
    (m,) of the actuators, infinite where none; ``start`` (B, m) their values at the start;
    ``budget`` steps)."""

    def __init__(self, inner: World, nz: Nuisances, seeds: list[int], budget: int, lo: Tensor, hi: Tensor,
                 start: Tensor, calibrated: bool = False):
        self.inner, self.nz = inner, nz
        self.model_kind = inner.model_kind
        true = inner.poses()
        B, n, _ = true.shape
        m = start.shape[1]
        dtype, device = true.dtype, true.device
        self.t = 0
        self.noise = None
        if nz.noise_mm > 0 or nz.noise_deg > 0:
            scale = torch.tensor([nz.noise_mm / 1000] * 3 + [math.radians(nz.noise_deg)] * 3, dtype=dtype)
            self.noise = (_draws(seeds, "noise", (budget + 1, n, 6), dtype, normal=True) * scale).to(device)
        self.camera = None
        if nz.camera == "random" and not calibrated:
            r = _draws(seeds, "camera", (4,), dtype, normal=True)
            t = 0.5 * _draws(seeds, "camera-position", (3,), dtype, normal=True)
            self.camera = dq.from_pose(t, r / r.norm(dim=-1, keepdim=True)).to(device).unsqueeze(1)  # (B, 1, 8)
        self.perm = None
        if nz.actuators == "shuffled" and not calibrated:
            self.perm = torch.stack([torch.randperm(m, generator=seeding.generator(s, "shuffle")) for s in seeds])
        self.gain = (1 + nz.gain_error * (2 * _draws(seeds, "gain", (m,), dtype) - 1)).to(device)
        self.jitter = (nz.actuation_noise * _draws(seeds, "actuation-noise", (budget + 1, m), dtype,
                                                   normal=True)).to(device)
        self.play = torch.zeros(B, m, dtype=dtype, device=device)  # input minus output, within +-backlash / 2
        self.lo, self.hi = lo.to(device), hi.to(device)
        self.commanded = start.clone()  # the actuators' positions as commanded (clamped)

    @property
    def actuator_names(self) -> list[str]:
        return self.inner.actuator_names

    @property
    def units(self) -> list[str]:
        return self.inner.units

    def _in_camera(self, poses: Tensor) -> Tensor:
        return poses if self.camera is None else dq.mul(self.camera, poses)

    def observe(self) -> Tensor:
        seen = self._in_camera(self.inner.observe())
        if self.noise is None:
            return seen
        e = self.noise[:, self.t]  # (B, n, 6)
        return dq.apply_rel(seen, dq.from_pose(e[..., :3], dq.from_rotvec(e[..., 3:])))

    def targets(self, targets: Tensor) -> Tensor:
        return self._in_camera(self.inner.targets(targets))

    def actuate(self, cmd: Tensor, active: Tensor) -> Tensor:
        if self.perm is not None:  # the controller's actuator i is the world's perm[i]
            cmd = torch.zeros_like(cmd).scatter(1, self.perm.to(cmd.device), cmd)
        if not self.nz.actuation:
            told = self.inner.actuate(cmd, active)
        else:
            target = torch.maximum(torch.minimum(self.commanded + cmd, self.hi), self.lo)
            told = torch.where(active.unsqueeze(-1), target - self.commanded, 0.0)
            self.commanded = self.commanded + told
            motion = told * self.gain * (1 + self.jitter[:, self.t])
            half = 0.5 * self.nz.backlash  # the dead band: the play takes up what it can
            play = (self.play + motion).clamp(-half, half)
            moved = motion - (play - self.play)
            self.play = torch.where(active.unsqueeze(-1), play, self.play)
            self.inner.actuate(moved, active)
        self.t += 1
        if self.perm is not None:
            told = told.gather(1, self.perm.to(told.device))
        return told

    def poses(self) -> Tensor:
        return self.inner.poses()

    def state(self) -> Tensor:
        return self.inner.state()

    def model(self):
        return self.inner.model()

    def structure(self) -> Tensor:
        """(n, m) bool, or (B, n, m) where each episode's actuators are shuffled."""
        S = self.inner.structure()
        if self.perm is None:
            return S
        B, m = self.perm.shape
        return S.unsqueeze(0).expand(B, -1, -1).gather(2, self.perm.unsqueeze(1).expand(B, S.shape[0], m))

    def diverged(self) -> Tensor:
        return self.inner.diverged()

    def why_diverged(self) -> list[str | None] | None:
        return self.inner.why_diverged()
