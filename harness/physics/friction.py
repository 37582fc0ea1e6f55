"""Fingertip friction coefficients, Table I of Stuart et al., T-RO 2019, Sec. V-A.

A bare (Visijet Crystal) fingertip on acrylic (slippery) and 1500-grit sandpaper
(high friction), in air, in water and in water with suction flow; mean of five trials
with the standard deviation given as a percentage of the mean. Static values apply until
the contact slips, dynamic values while it slides.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType

FRICTION_MATERIALS = ("acrylic", "sandpaper")
FRICTION_MEDIA = ("air", "water", "suction")
FRICTION_STATES = ("static", "dynamic")


@dataclass(frozen=True)
class FrictionEntry:
    """One cell of Table I.

    Attributes:
        mean: Mean friction coefficient [-].
        std_pct: Standard deviation as a percentage of the mean [%].
    """

    mean: float
    std_pct: float

    @property
    def std(self) -> float:
        """Absolute standard deviation, ``mean * std_pct / 100`` [-]."""
        return self.mean * self.std_pct / 100.0


def _row(static: tuple[float, float], dynamic: tuple[float, float]) -> dict[str, FrictionEntry]:
    return {"static": FrictionEntry(*static), "dynamic": FrictionEntry(*dynamic)}


# Table I, (mean, std %): one row per medium, static then dynamic.
_TABLE_I = {
    "acrylic": {
        "air": _row((0.51, 3.9), (0.21, 4.7)),
        "water": _row((0.34, 5.8), (0.20, 5.9)),
        "suction": _row((0.40, 8.1), (0.23, 4.2)),
    },
    "sandpaper": {
        "air": _row((0.85, 6.0), (0.56, 6.0)),
        "water": _row((0.76, 4.3), (0.58, 1.5)),
        "suction": _row((1.16, 14.9), (0.93, 19.9)),
    },
}

FRICTION_TABLE = MappingProxyType(
    {
        (material, medium, state): entry
        for material, media in _TABLE_I.items()
        for medium, states in media.items()
        for state, entry in states.items()
    }
)
"""Read-only Table I: ``(material, medium, state) -> FrictionEntry``."""


def _check(kind: str, name: str, valid: tuple[str, ...]) -> None:
    if name not in valid:
        raise ValueError(f"unknown {kind} {name!r}; valid: {', '.join(valid)}")


def _entry(material: str, medium: str, state: str) -> FrictionEntry:
    """Return the Table I cell, raising ``ValueError`` naming the valid names if unknown."""
    _check("material", material, FRICTION_MATERIALS)
    _check("medium", medium, FRICTION_MEDIA)
    _check("state", state, FRICTION_STATES)
    return FRICTION_TABLE[(material, medium, state)]


def friction_coefficient(material: str, medium: str, state: str) -> float:
    """Mean fingertip friction coefficient, Table I.

    Args:
        material: ``"acrylic"`` or ``"sandpaper"``.
        medium: ``"air"``, ``"water"`` or ``"suction"`` (water with suction flow).
        state: ``"static"`` (until slip) or ``"dynamic"`` (while sliding).

    Returns:
        The mean coefficient mu [-].

    Raises:
        ValueError: For an unknown name, e.g. ``unknown material 'glass'; valid: acrylic,
            sandpaper``.
    """
    return _entry(material, medium, state).mean


def friction_std(material: str, medium: str, state: str) -> float:
    """Return the absolute std of a Table I coefficient, mean * pct / 100.

    Takes the names of :func:`friction_coefficient` and raises the same ``ValueError``.
    """
    return _entry(material, medium, state).std


def friction_std_pct(material: str, medium: str, state: str) -> float:
    """Return the std of a Table I coefficient as a percentage of its mean.

    Takes the names of :func:`friction_coefficient` and raises the same ``ValueError``.
    """
    return _entry(material, medium, state).std_pct
