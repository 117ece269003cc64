"""A continuum robot's structure (:class:`ContinuumStructure`), read from its ``NAME.tdcr.yaml``
file (:class:`ContinuumFile`; the kinematics: :mod:`kmfbench.robots.continuum`) without torch:
the tendons ``t<j>_<i>``, the points ``base``, ``seg_1`` .. ``seg_S``, and the backbone's
material where the file gives one (the physics world's elastic rod)."""

from __future__ import annotations

import math
from pathlib import Path

from pydantic import BaseModel, ConfigDict, Field, model_validator

from kmfbench import inputs
from kmfbench.errors import KmfbenchError
from kmfbench.inputs import did_you_mean
from kmfbench.robots.structure import EndEffector, Structure

SUFFIX = ".tdcr.yaml"  #: a continuum robot file's name ends so
UNIT = "rad of bend"  #: a tendon's unit (:mod:`kmfbench.robots.continuum`)
_STRICT = ConfigDict(extra="forbid", allow_inf_nan=False)


class Segment(BaseModel):
    """One constant-curvature segment and its tendons (metres, radians)."""

    model_config = _STRICT
    length: float = Field(gt=0, strict=True)
    tendon_radius: float = Field(gt=0, strict=True)
    tendons: int = Field(ge=2, strict=True)
    offset: float = Field(0.0, strict=True)
    max_pull: float = Field(gt=0, strict=True)


class Backbone(BaseModel):
    """The backbone as an elastic rod (the physics world's loaded plant,
    :mod:`kmfbench.robots.rod`): its bending stiffness ``bending_stiffness`` (E I, N m^2), or
    ``youngs_modulus`` (Pa) and ``backbone_radius`` (m) of a solid round rod (E pi r^4 / 4);
    ``torsional_stiffness`` (G J, N m^2; default E I / 1.3, a round rod of Poisson's ratio
    0.3); ``linear_density`` (kg/m: the rod, its spacer disks and tendons)."""

    model_config = _STRICT
    bending_stiffness: float | None = Field(None, gt=0, le=1e6, strict=True)
    youngs_modulus: float | None = Field(None, gt=0, le=1e13, strict=True)
    backbone_radius: float | None = Field(None, gt=0, le=1, strict=True)
    torsional_stiffness: float | None = Field(None, gt=0, le=1e6, strict=True)
    linear_density: float = Field(gt=0, le=1e4, strict=True)

    @model_validator(mode="after")
    def _one_stiffness(self):
        material = (self.youngs_modulus, self.backbone_radius)
        if self.bending_stiffness is not None and any(x is not None for x in material):
            raise ValueError("give bending_stiffness or youngs_modulus and backbone_radius, not both")
        if self.bending_stiffness is None and any(x is None for x in material):
            raise ValueError("the backbone needs bending_stiffness, or youngs_modulus and backbone_radius")
        return self

    @property
    def EI(self) -> float:
        """Bending stiffness, N m^2."""
        if self.bending_stiffness is not None:
            return self.bending_stiffness
        return self.youngs_modulus * math.pi * self.backbone_radius ** 4 / 4.0

    @property
    def GJ(self) -> float:
        """Torsional stiffness, N m^2."""
        return self.torsional_stiffness if self.torsional_stiffness is not None else self.EI / 1.3


class ContinuumFile(BaseModel):
    """A ``NAME.tdcr.yaml`` file."""

    model_config = _STRICT
    name: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")
    source: str | None = None
    segments: list[Segment] = Field(min_length=1)
    backbone: Backbone | None = None


def is_continuum_file(path: str | Path) -> bool:
    """Whether ``path`` names a continuum robot file (``*.tdcr.yaml``)."""
    return str(path).lower().endswith(SUFFIX)


def load_file(path: str | Path) -> ContinuumFile:
    """Read and validate a continuum robot file (errors name the file and the field)."""
    return inputs.load(ContinuumFile, path)


class ContinuumStructure(Structure):
    """The structure of a continuum robot file (``spec``: the file as validated). ``unit``:
    every tendon's (``"rad of bend"``); ``radii``: each tendon's radius in m (``pull = u *
    radius``); ``limits``: ``+-max_pull / tendon_radius``."""

    continuum = True

    def __init__(self, path: str | Path, name: str | None = None, spec: ContinuumFile | None = None):
        self.path = Path(path)
        self.spec = load_file(self.path) if spec is None else spec
        self.name = name or self.spec.name
        self.source = self.spec.source
        self.notes = []
        self.mimics = {}
        segs = self.spec.segments
        self.joint_names = [f"t{j}_{i}" for j, seg in enumerate(segs, start=1) for i in range(1, seg.tendons + 1)]
        self.unit = UNIT
        self.units = [UNIT] * len(self.joint_names)
        self.radii = [seg.tendon_radius for seg in segs for _ in range(seg.tendons)]
        self.limits = [(-seg.max_pull / seg.tendon_radius, seg.max_pull / seg.tendon_radius)
                       for seg in segs for _ in range(seg.tendons)]
        self.link_names = ["base", *(f"seg_{k}" for k in range(1, len(segs) + 1))]
        self.end_effector = EndEffector(self.link_names[-1], f"the end of the last of {len(segs)} segments")

    @property
    def n_segments(self) -> int:
        return len(self.spec.segments)

    def describe_links(self) -> str:
        """A short list of the point names, the segment ends folded (``base, seg_1..seg_3``)."""
        S = self.n_segments
        segs = f"seg_1..seg_{S}" if S > 2 else ", ".join(self.link_names[1:])
        return f"base, {segs}"

    def parent(self, link: str) -> str:
        i = self.link_index(link)
        return self.link_names[i - 1] if i > 0 else ""

    def chain_point(self, fraction: float) -> str:
        """The end of the first ``round(fraction * S)`` segments (at least one)."""
        S = self.n_segments
        return self.link_names[max(1, min(S, round(fraction * S)))]

    def check_change(self, scale: dict[str, float] | None, offset: dict[str, float] | None) -> None:
        """``scale["seg_k"]`` a positive factor of a segment's length; no ``offset``."""
        if offset:
            raise KmfbenchError(f"continuum robots have no joint offsets ({self.name}: "
                                f"{', '.join(offset)})", field="offset")
        names = self.link_names[1:]
        for link, factor in (scale or {}).items():
            if link not in names:
                raise KmfbenchError(f"unknown link '{link}' ({self.name} has segments "
                                    f"{self.describe_links().removeprefix('base, ')})"
                                    + did_you_mean(link, names), field="scale")
            if not (math.isfinite(factor) and factor > 0):
                raise KmfbenchError(f"the scale of a segment's length must be positive, got {factor}",
                                    field=f"scale.{link}")
