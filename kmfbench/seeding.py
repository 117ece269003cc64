"""Seeds: every random choice of a study flows from its one seed through these."""

from __future__ import annotations

import hashlib

import torch


def derive(*parts: object) -> int:
    """A 63-bit seed determined by ``parts`` (the study seed, names, indices)."""
    h = hashlib.blake2b(repr(parts).encode(), digest_size=8).digest()
    return int.from_bytes(h, "little") >> 1


def controller_seed(episode_seed: int) -> int:
    """The seed of a controller's own random stream in an episode: a one-way (BLAKE2b) hash
    of the episode's seed with the label ``"controller"``. The plant's streams (tracking
    noise, actuation errors, camera frames) are hashes of the episode's seed with their own
    labels; the episode's seed cannot be recovered from this one, so no plant stream can be
    derived from what a controller is handed."""
    return derive(episode_seed, "controller")


def generator(*parts: object) -> torch.Generator:
    """A CPU torch generator seeded by :func:`derive`."""
    return torch.Generator().manual_seed(derive(*parts))
