"""Fingertip suction force, eqs. (2)-(6) of Stuart et al., T-RO 2019, Sec. III-B.

The flat-plate model (Fig. 4) treats the fingertip pad as a disc of width ``d2`` with a
suction orifice of diameter ``d1``, a gap ``delta`` away from a flat object surface.

All functions broadcast over numpy arrays; a 0-d (scalar) input gives an ``np.float64``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from suctionbench.harness.physics._util import as_float, result
from suctionbench.harness.physics.constants import WATER_DENSITY_KGM3

_M3S_PER_LPM = 1e-3 / 60.0  # 1 L/min in m^3/s

# RSRX pump, Sec. III-B / Fig. 5 caption: "maximum pump flow rate and maximum suction
# pulloff force - 2.6 L/min and 1.2 N"; Sec. V-A: blocked-orifice pull-off of 1.2 N.
_RSRX_MAX_FLOW_M3S = 2.6 * _M3S_PER_LPM
_RSRX_MAX_FORCE_N = 1.2

# RSRX orifice area 21 mm^2 (the text also speaks of a "5-mm-diameter fingertip orifice").
_RSRX_ORIFICE_AREA_M2 = 21e-6
_RSRX_ORIFICE_DIAMETER_M = math.sqrt(4.0 * _RSRX_ORIFICE_AREA_M2 / math.pi)  # ~5.171 mm

# The paper never gives the pad width d2 (Fig. 4 only names it). 16 mm is the fingertip
# width chosen for the hand description of this project, not a published value.
_RSRX_PAD_WIDTH_M = 0.016


def _check_non_negative(name: str, value: NDArray[np.float64]) -> None:
    """Raise ``ValueError`` unless ``value`` is finite and >= 0 everywhere."""
    if not np.all(np.isfinite(value) & (value >= 0.0)):
        raise ValueError(f"{name} must be finite and >= 0")


def _bernoulli_coefficient(
    flow_m3s: ArrayLike,
    orifice_diameter_m: ArrayLike,
    pad_width_m: ArrayLike,
    density_kgm3: ArrayLike,
) -> NDArray[np.float64]:
    """Return k = Q^2 rho ln(d2/d1) / (4 pi) of eq. (2), so that F_s1 = k / delta^2 [N m^2].

    Raises:
        ValueError: Unless 0 < d1 < d2 (ln(d2/d1) > 0) and rho > 0 everywhere.
    """
    q, rho = as_float(flow_m3s), as_float(density_kgm3)
    d1, d2 = as_float(orifice_diameter_m), as_float(pad_width_m)
    if not np.all(d1 > 0.0):
        raise ValueError("orifice_diameter_m must be > 0")
    if not np.all(np.isfinite(d2) & (d2 > d1)):
        raise ValueError("pad_width_m must be finite and larger than orifice_diameter_m")
    if not np.all(np.isfinite(rho) & (rho > 0.0)):
        raise ValueError("density_kgm3 must be finite and > 0")
    return q * q * rho * np.log(d2 / d1) / (4.0 * np.pi)


def _pump_inputs(
    q_max: ArrayLike, f_max: ArrayLike, d1: ArrayLike, d2: ArrayLike, rho: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The checked inputs of eqs. (5)-(6): (k of eq. (2) at Q_max [N m^2], F_max [N]).

    Raises:
        ValueError: On negative pump values, rho <= 0 or a geometry without 0 < d1 < d2.
    """
    q, f = as_float(q_max), as_float(f_max)
    _check_non_negative("max_flow_m3s", q)
    _check_non_negative("max_force_n", f)
    return _bernoulli_coefficient(q, d1, d2, rho), f


def bernoulli_force(
    flow_m3s: ArrayLike,
    gap_m: ArrayLike,
    orifice_diameter_m: ArrayLike,
    pad_width_m: ArrayLike,
    density_kgm3: ArrayLike = WATER_DENSITY_KGM3,
) -> np.float64 | NDArray[np.float64]:
    """Bernoulli suction force between pad and plate, eq. (2).

    ``F_s1(Q, delta) = Q^2 rho ln(d2/d1) / (4 pi delta^2)``, from inviscid radial flow
    between two flat plates integrated from ``r = d1/2`` to ``r = d2/2`` (Fig. 4).

    Args:
        flow_m3s: Volumetric flow rate Q through the orifice [m^3/s] (sign is irrelevant).
        gap_m: Pad-to-object distance delta [m]; must be > 0 (the force diverges at 0,
            which eq. (5) avoids by switching to a linear law below delta_t).
        orifice_diameter_m: Orifice diameter d1 [m], > 0.
        pad_width_m: Fingertip pad width d2 [m], > d1.
        density_kgm3: Fluid density rho [kg/m^3].

    Returns:
        Attractive force magnitude [N].

    Raises:
        ValueError: Unless 0 < d1 < d2 and rho > 0.
    """
    k = _bernoulli_coefficient(flow_m3s, orifice_diameter_m, pad_width_m, density_kgm3)
    gap = as_float(gap_m)
    return result(k / (gap * gap))


def orifice_force(
    pressure_pa: ArrayLike, orifice_diameter_m: ArrayLike
) -> np.float64 | NDArray[np.float64]:
    """Suction force from the pump pressure acting over the orifice, eq. (3).

    ``F_s2(P) = -(pi/4) d1^2 P``.

    Args:
        pressure_pa: Orifice gauge pressure P [Pa]; negative under suction, so the
            attractive force is positive.
        orifice_diameter_m: Orifice diameter d1 [m].

    Returns:
        Attractive force [N] (positive when ``pressure_pa`` < 0).
    """
    d1 = as_float(orifice_diameter_m)
    return result(-0.25 * np.pi * d1 * d1 * as_float(pressure_pa))


def transition_distance(
    max_flow_m3s: ArrayLike,
    max_force_n: ArrayLike,
    orifice_diameter_m: ArrayLike,
    pad_width_m: ArrayLike,
    density_kgm3: ArrayLike = WATER_DENSITY_KGM3,
) -> np.float64 | NDArray[np.float64]:
    """Gap where the simplified suction model switches branch, eq. (6).

    ``delta_t = sqrt(3 rho Q_max^2 ln(d2/d1) / (4 pi F_max))``. There eq. (2) at
    ``Q_max`` equals ``F_max / 3`` and is tangent to the line ``F_max (1 - 2 delta /
    (3 delta_t))`` of eq. (5): both have slope ``-2 F_max / (3 delta_t)``.

    Degenerate pumps (no suction): ``Q_max == 0`` gives 0; ``F_max == 0`` with
    ``Q_max > 0`` gives ``inf`` (the Bernoulli branch is never reached).

    Args:
        max_flow_m3s, max_force_n, orifice_diameter_m, pad_width_m, density_kgm3: the pump and
            pad inputs of :func:`suction_force` (the same units and ranges).

    Returns:
        Transition distance delta_t [m].

    Raises:
        ValueError: As :func:`suction_force`.
    """
    k, f_max = _pump_inputs(
        max_flow_m3s, max_force_n, orifice_diameter_m, pad_width_m, density_kgm3
    )
    return result(_transition_from_coefficient(k, f_max))


def _transition_from_coefficient(
    k: NDArray[np.float64], f_max: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Return delta_t = sqrt(3 k / F_max) (eq. (6)) without division warnings at F_max = 0."""
    has_force = f_max > 0.0
    delta_t = np.sqrt(3.0 * k / np.where(has_force, f_max, 1.0))
    return np.where(has_force, delta_t, np.where(k > 0.0, np.inf, 0.0))


def suction_force(
    gap_m: ArrayLike,
    max_flow_m3s: ArrayLike,
    max_force_n: ArrayLike,
    orifice_diameter_m: ArrayLike,
    pad_width_m: ArrayLike,
    density_kgm3: ArrayLike = WATER_DENSITY_KGM3,
) -> np.float64 | NDArray[np.float64]:
    """Simplified fingertip suction force, eq. (5) (``F_s,alt``, Fig. 5 black dashes).

    ``delta >= delta_t``: ``F_s1(Q_max, delta)`` (eq. (2));
    ``0 < delta < delta_t``: ``F_max (1 - 2 delta / (3 delta_t))``;
    ``delta <= 0``: ``F_max`` (blocked orifice). ``delta_t`` is eq. (6).

    The law is continuous and non-increasing in the gap. A pump without suction
    (``Q_max == 0`` or ``F_max == 0``) gives 0 N at every gap, contact included.
    No division warnings are raised at ``gap_m == 0`` or for such pumps.

    Args:
        gap_m: Distance delta from the orifice centre to the closest point of the object
            [m]; <= 0 means the orifice is sealed by the object.
        max_flow_m3s: Free-flow pump rate Q_max [m^3/s], >= 0.
        max_force_n: Blocked-orifice pull-off force F_max [N], >= 0.
        orifice_diameter_m: Orifice diameter d1 [m], > 0.
        pad_width_m: Fingertip pad width d2 [m], > d1.
        density_kgm3: Fluid density rho [kg/m^3].

    Returns:
        Attractive force magnitude [N], applied on the object towards the orifice and
        equal and opposite on the distal phalanx.

    Raises:
        ValueError: On negative pump values, rho <= 0 or a geometry without 0 < d1 < d2.
    """
    gap = as_float(gap_m)
    k, f_max = _pump_inputs(
        max_flow_m3s, max_force_n, orifice_diameter_m, pad_width_m, density_kgm3
    )
    active = (k > 0.0) & (f_max > 0.0)  # a pump without flow or pressure gives no suction
    delta_t = _transition_from_coefficient(k, f_max)
    far = gap >= delta_t
    # np.where evaluates every branch, so the denominators get the placeholder 1.0 wherever
    # their branch is not selected (gap <= 0, or a pump without suction, whose delta_t is
    # 0 or inf): no division warnings, and the placeholders never reach the result.
    safe_gap = np.where(active & far & (gap > 0.0), gap, 1.0)
    safe_delta_t = np.where(active, delta_t, 1.0)
    force = np.where(
        gap <= 0.0,
        f_max,
        np.where(
            far,
            k / (safe_gap * safe_gap),
            f_max * (1.0 - 2.0 * gap / (3.0 * safe_delta_t)),
        ),
    )
    return result(np.where(active, force, 0.0))


@dataclass(frozen=True)
class Pump:
    """Suction pump characterised by the two inputs of the simplified model, eq. (5).

    Defaults are the RSRX pump (Fig. 5 caption): Q_max = 2.6 L/min, F_max = 1.2 N.

    Attributes:
        max_flow_m3s: Free-flow rate Q_max [m^3/s].
        max_force_n: Blocked-orifice pull-off force F_max [N].
    """

    max_flow_m3s: float = _RSRX_MAX_FLOW_M3S
    max_force_n: float = _RSRX_MAX_FORCE_N

    def __post_init__(self) -> None:
        """Coerce to float and reject negative or non-finite values."""
        for name in ("max_flow_m3s", "max_force_n"):
            value = float(getattr(self, name))
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f"{name} must be finite and >= 0, got {value!r}")
            object.__setattr__(self, name, value)

    @classmethod
    def from_lpm(cls, max_flow_lpm: float, max_force_n: float = _RSRX_MAX_FORCE_N) -> Pump:
        """Build a pump from a free-flow rate in L/min (the paper's unit, Fig. 5)."""
        return cls(max_flow_m3s=float(max_flow_lpm) * _M3S_PER_LPM, max_force_n=max_force_n)

    @property
    def max_flow_lpm(self) -> float:
        """Free-flow rate Q_max in L/min."""
        return self.max_flow_m3s / _M3S_PER_LPM

    def scaled(self, factor: float) -> Pump:
        """Return a pump with Q_max and F_max both multiplied by ``factor`` (pump sweep, Fig. 10).

        Raises:
            ValueError: If ``factor`` is negative or not finite.
        """
        factor = float(factor)
        if not (math.isfinite(factor) and factor >= 0.0):
            raise ValueError(f"factor must be finite and >= 0, got {factor!r}")
        return Pump(max_flow_m3s=self.max_flow_m3s * factor, max_force_n=self.max_force_n * factor)


@dataclass(frozen=True)
class Orifice:
    """Fingertip pad geometry of the flat-plate model, Fig. 4 and eq. (2).

    Defaults: ``diameter_m`` from the RSRX 21 mm^2 orifice area,
    ``d1 = sqrt(4 * 21e-6 / pi) ~ 5.171 mm``; ``pad_width_m = 0.016``. The paper does not
    give d2; 16 mm is the fingertip width chosen from this project's hand geometry.

    Attributes:
        diameter_m: Orifice diameter d1 [m].
        pad_width_m: Fingertip pad width d2 [m], larger than d1.
    """

    diameter_m: float = _RSRX_ORIFICE_DIAMETER_M
    pad_width_m: float = _RSRX_PAD_WIDTH_M

    def __post_init__(self) -> None:
        """Coerce to float and require 0 < d1 < d2."""
        diameter, pad = float(self.diameter_m), float(self.pad_width_m)
        if not (math.isfinite(pad) and 0.0 < diameter < pad):
            raise ValueError(
                f"need 0 < diameter_m < pad_width_m, got diameter_m={diameter!r}, "
                f"pad_width_m={pad!r}"
            )
        object.__setattr__(self, "diameter_m", diameter)
        object.__setattr__(self, "pad_width_m", pad)

    @classmethod
    def from_area(cls, area_m2: float, pad_width_m: float = _RSRX_PAD_WIDTH_M) -> Orifice:
        """Build an orifice from its open area [m^2]: d1 = sqrt(4 A / pi)."""
        area = float(area_m2)
        if not area > 0.0:
            raise ValueError(f"area_m2 must be > 0, got {area!r}")
        return cls(diameter_m=math.sqrt(4.0 * area / math.pi), pad_width_m=pad_width_m)

    @property
    def area_m2(self) -> float:
        """Open orifice area pi d1^2 / 4 [m^2] (the area of eq. (3))."""
        return 0.25 * math.pi * self.diameter_m**2


@dataclass(frozen=True)
class SuctionModel:
    """One fingertip's suction law, eq. (5): a pump, an orifice and the fluid density.

    This is the object the rest of the harness passes around; it only forwards to
    :func:`suction_force` and :func:`transition_distance`.

    Attributes:
        pump: Pump inputs Q_max and F_max.
        orifice: Pad geometry d1, d2.
        density_kgm3: Fluid density rho [kg/m^3].
    """

    pump: Pump = field(default_factory=Pump)
    orifice: Orifice = field(default_factory=Orifice)
    density_kgm3: float = WATER_DENSITY_KGM3

    def __post_init__(self) -> None:
        """Coerce the density to float and require it finite and > 0."""
        density = float(self.density_kgm3)
        if not (math.isfinite(density) and density > 0.0):
            raise ValueError(f"density_kgm3 must be finite and > 0, got {density!r}")
        object.__setattr__(self, "density_kgm3", density)

    def inputs(self) -> dict[str, float]:
        """Q_max, F_max, d1, d2 and rho, as the keywords of eqs. (5) and (6)'s functions."""
        return {
            "max_flow_m3s": self.pump.max_flow_m3s,
            "max_force_n": self.pump.max_force_n,
            "orifice_diameter_m": self.orifice.diameter_m,
            "pad_width_m": self.orifice.pad_width_m,
            "density_kgm3": self.density_kgm3,
        }

    def force(self, gap_m: ArrayLike) -> np.float64 | NDArray[np.float64]:
        """Suction force [N] at gap ``gap_m`` [m], eq. (5)."""
        return suction_force(gap_m, **self.inputs())

    @property
    def transition_distance_m(self) -> float:
        """Transition gap delta_t [m], eq. (6)."""
        return float(transition_distance(**self.inputs()))

    def law(self) -> SuctionLaw:
        """Eq. (5) with its coefficients worked out once, for the per-step loop."""
        k = float(
            _bernoulli_coefficient(
                self.pump.max_flow_m3s,
                self.orifice.diameter_m,
                self.orifice.pad_width_m,
                self.density_kgm3,
            )
        )
        return SuctionLaw(k, self.pump.max_force_n, self.transition_distance_m)


@dataclass(frozen=True)
class SuctionLaw:
    """Eq. (5) with precomputed constants: the same law as `suction_force`, fewer operations.

    `suction_force` validates its inputs and broadcasts every argument; the simulation loop
    calls this one with the constants fixed, on a handful of gaps per step. Tested equal to
    `suction_force` to 1e-12 relative.

    Attributes:
        bernoulli_coefficient: k = Q_max^2 rho ln(d2/d1) / (4 pi) [N m^2], so F_s1 = k / delta^2.
        max_force_n: F_max [N].
        transition_distance_m: delta_t [m], eq. (6).
    """

    bernoulli_coefficient: float
    max_force_n: float
    transition_distance_m: float

    def __call__(self, gap_m: NDArray[np.float64]) -> NDArray[np.float64]:
        """Suction force [N] at an array of gaps [m]."""
        f_max, delta_t = self.max_force_n, self.transition_distance_m
        if f_max <= 0.0 or self.bernoulli_coefficient <= 0.0:
            return np.zeros_like(gap_m)
        near = f_max * (1.0 - (2.0 / 3.0) * np.maximum(gap_m, 0.0) / delta_t)
        far = self.bernoulli_coefficient / np.maximum(gap_m, delta_t) ** 2
        return np.where(gap_m >= delta_t, far, near)

    def scalar(self, gap_m: float) -> float:
        """Suction force [N] at one gap [m], in plain floats (the per-step loop's few gaps)."""
        f_max, delta_t = self.max_force_n, self.transition_distance_m
        if f_max <= 0.0 or self.bernoulli_coefficient <= 0.0:
            return 0.0
        if gap_m >= delta_t:
            return self.bernoulli_coefficient / (gap_m * gap_m)
        return f_max * (1.0 - (2.0 / 3.0) * max(gap_m, 0.0) / delta_t)
