"""The closing profile of the tendon motors: spool speed as a function of spool excursion.

Sec. IV-A: "the finger tendons were given a controlled speed to close the fingers completely in
approximately 1 s"; Sec. III-A: "the fingertips move at a maximum speed of approximately 0.4 m/s
relative to the palm". With this hand both cannot hold for a constant tendon speed: the open
pose sweeps 2.95 rad of base joint, and while the base joint curls alone each millimetre of
tendon moves the orifice 16 mm, against 2.5 mm when only the distal joint curls. A constant
rate that shuts the hand in 1 s moves the orifice at 0.53 m/s quasi-statically (0.72 m/s
measured, with the fingers' own swing).

So the speed is shaped over the excursion, from mechanics alone: along the free hand's
quasi-static closing path (each joint where its preloaded spring balances r_j T, swept in T;
`quasi_static_path`) the spool runs at the speed that moves the orifice at one constant speed
v, bounded by the motor's no-load tendon speed; v is the one that completes the stroke in the
closing time. The profile is parametrised by the spool's own excursion, not by time, so a
stalled motor never falls behind a clock (no windup: `harness.model.tendon_drive`).
"""

from __future__ import annotations

from bisect import bisect_right
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from suctionbench.harness.model.hand_model import FINGERS
from suctionbench.harness.model.scene import HandSpec

_PATH_POINTS = 2001


@dataclass(frozen=True)
class QuasiStaticPath:
    """The free hand's closing path, finger 0 (the four fingers are alike).

    Attributes:
        excursion_m: tendon excursion from the open pose at each point (non-decreasing).
        orifice_m: orifice position (world, m) at each point, shape (N, 3).
        tension_n: the tension that holds the finger there against its springs.
    """

    excursion_m: np.ndarray
    orifice_m: np.ndarray
    tension_n: np.ndarray

    def length_m(self) -> float:
        """Length of the orifice's path from open to shut (m)."""
        return float(np.linalg.norm(np.diff(self.orifice_m, axis=0), axis=1).sum())


def _curl_at_torque(torque_nm, preload, stiffness, drop, u_max):
    """Joint curl u (rad) where the softening spring P + k u (1 - drop u / (2 u_max)) balances
    a torque (Sec. II-A's preloaded, softening extension springs), clipped to [0, u_max]."""
    a = stiffness * drop / (2.0 * u_max)
    excess = np.maximum(torque_nm - preload, 0.0)
    disc = stiffness * stiffness - 4.0 * a * excess
    u = np.where(disc > 0.0, (stiffness - np.sqrt(np.maximum(disc, 0.0))) / (2.0 * a), u_max)
    return np.clip(u, 0.0, u_max)


@lru_cache(maxsize=8)
def quasi_static_path(hand: HandSpec, mechanics) -> QuasiStaticPath:
    """The free closing path: tension swept from 0 to the value that curls every joint fully.

    Args:
        hand: the compiled hand.
        mechanics: its `harness.model.hand.HandMechanics` (moment arms, springs).
    """
    from suctionbench.harness.model.kinematics import ReferenceKinematics

    finger = FINGERS[0]
    joints = [f"{finger}_j{k + 1}" for k in range(len(mechanics.moment_arms_m))]
    index = {name: i for i, name in enumerate(hand.joint_names)}
    lower = np.array([hand.joint_lower_rad[index[j]] for j in joints])
    u_max = np.array([hand.joint_upper_rad[index[j]] for j in joints]) - lower
    r = np.asarray(mechanics.moment_arms_m, dtype=float)
    preload = np.asarray(mechanics.preload_nm, dtype=float)
    stiffness = np.asarray(mechanics.stiffness_nm_per_rad, dtype=float)
    drop = mechanics.stiffness_drop_at_full_curl
    full_torque = preload + stiffness * u_max * (1.0 - 0.5 * drop)
    tensions = np.linspace(0.0, float(np.max(full_torque / r)), _PATH_POINTS)
    curls = _curl_at_torque(np.outer(tensions, r), preload, stiffness, drop, u_max)
    kin = ReferenceKinematics(hand.urdf_path)
    frame = (f"{finger}_orifice",)
    orifice = np.array(
        [kin.frame_poses(dict(zip(joints, lower + u, strict=True)), frame)[0][0] for u in curls]
    )
    return QuasiStaticPath(excursion_m=curls @ r, orifice_m=orifice, tension_n=tensions)


class ClosingProfile:
    """Spool speed (m/s) as a function of spool excursion (m), one table for every finger.

    Args:
        path: the free hand's quasi-static closing path.
        closing_time_s: time the unloaded spool takes over the full stroke.
        no_load_speed_ms: the motor's no-load tendon speed, the bound on the spool speed.

    Attributes:
        fingertip_speed_ms: the fastest orifice speed along the quasi-static path: the one
            speed held wherever the spool-speed bound does not act, solved so that the free
            stroke takes `closing_time_s`.
        full_excursion_m: the stroke.
    """

    def __init__(self, path: QuasiStaticPath, closing_time_s: float, no_load_speed_ms: float):
        s = path.excursion_m
        ds = np.diff(s)
        dl = np.linalg.norm(np.diff(path.orifice_m, axis=0), axis=1)
        keep = ds > 1e-12
        self._knots_m = np.concatenate(([0.0], np.cumsum(ds[keep])))
        self._gain = dl[keep] / ds[keep]  # orifice metres per tendon metre
        self.full_excursion_m = float(self._knots_m[-1])
        self.closing_time_s = float(closing_time_s)
        self.no_load_speed_ms = float(no_load_speed_ms)
        if self.full_excursion_m / self.no_load_speed_ms > self.closing_time_s * (1.0 + 1e-9):
            raise ValueError(
                f"no-load speed {no_load_speed_ms:.4g} m/s cannot shut the hand "
                f"({self.full_excursion_m * 1e3:.1f} mm) in {closing_time_s} s"
            )
        self._rate = self._rates(self._solve_speed())
        self.fingertip_speed_ms = float(np.max(self._gain * self._rate))
        times = np.diff(self._knots_m) / self._rate
        self._times_s = np.concatenate(([0.0], np.cumsum(times)))
        self._knots_list = self._knots_m.tolist()
        self._rate_list = self._rate.tolist()

    def _rates(self, fingertip_speed_ms: float) -> np.ndarray:
        with np.errstate(divide="ignore"):
            rate = fingertip_speed_ms / self._gain
        return np.minimum(rate, self.no_load_speed_ms)

    def _solve_speed(self) -> float:
        """Bisection on the orifice speed for a free stroke of `closing_time_s`."""
        seg = np.diff(self._knots_m)
        low, high = 1e-6, 1e3
        for _ in range(200):
            mid = 0.5 * (low + high)
            if float(np.sum(seg / self._rates(mid))) > self.closing_time_s:
                low = mid
            else:
                high = mid
        return high

    def rate_ms(self, excursion_m: np.ndarray) -> np.ndarray:
        """Commanded spool speed at each spool excursion; 0 once the stroke is complete."""
        i = np.searchsorted(self._knots_m, excursion_m, side="right") - 1
        rate = self._rate[np.clip(i, 0, len(self._rate) - 1)]
        return np.where(excursion_m >= self.full_excursion_m, 0.0, rate)

    def rate_scalar(self, excursion_m: float) -> float:
        """`rate_ms` of one float excursion, as a float (the tendon motors' per-step path).

        `bisect_right` finds the knot `np.searchsorted(..., side="right")` finds, NaN included
        (both put it past the last knot).
        """
        if excursion_m >= self.full_excursion_m:
            return 0.0
        i = bisect_right(self._knots_list, excursion_m) - 1
        rates = self._rate_list
        return rates[0 if i < 0 else min(i, len(rates) - 1)]

    def knots_and_rates(self) -> tuple[list[float], list[float], float]:
        """The table `rate_scalar` reads, as float lists, and the stroke (for inlining it)."""
        return self._knots_list, self._rate_list, self.full_excursion_m

    def excursion_at(self, t_s: float) -> float:
        """Excursion of an unloaded spool t seconds after the start (m)."""
        return float(np.interp(t_s, self._times_s, self._knots_m))

    def max_rate_ms(self) -> float:
        """The fastest commanded spool speed of the profile."""
        return float(self._rate.max())
