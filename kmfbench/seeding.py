"""Seeds: every random choice of a study flows from its one seed through these."""

from __future__ import annotations

import hashlib

import torch


def derive(*parts: object) -> int:
    """A 63-bit seed determined by ``parts`` (the study seed, names, indices)."""
    h = hashlib.blake2b(repr(parts).encode(), digest_size=8).digest()
    return int.from_bytes(h, "little") >> 1


def generator(*parts: object) -> torch.Generator:
    """A CPU torch generator seeded by :func:`derive`."""
    return torch.Generator().manual_seed(derive(*parts))
