"""The tendon motors: one per finger, a spool a real motor could drive (Sec. II-A, IV-A).

Each spool runs the closing profile (`harness.model.closing_profile`): its speed is the
profile's speed at the spool's own excursion, at most the motor's no-load tendon speed. The
tendon joins spool and finger as a stiff spring-damper,

    T = clip(k (s_spool - s) + c (v_spool - ds/dt), 0, T_max),

with T_max the tension of the 5.5 N pinch (Sec. II-A). A motor cannot pull harder than T_max:
when the finger is blocked the spool stops where the tendon carries T_max (s_spool <= s +
T_max / k) and is back-driven if the finger is pushed open. Nothing runs ahead while it is
stalled (no windup): the profile is indexed by the spool's excursion, not by a clock, so a
released finger closes at the spool's speed, after at most the tendon's stretch T_max / k.

The stiffness is that of the tendon itself, bounded so that one explicit time step resolves
the stiffest tendon mode (omega dt <= 1 for the finger's lightest tendon-space mass; else the
torques, applied explicitly in every engine, would pump energy in). The damping is a stated
fraction of critical for that mode.
"""

from __future__ import annotations

from bisect import bisect_right
from functools import lru_cache

import numpy as np

from suctionbench.harness.model.closing_profile import ClosingProfile
from suctionbench.harness.model.hand_model import FINGERS
from suctionbench.harness.model.scene import HandSpec


@lru_cache(maxsize=8)
def tendon_mass_kg(hand: HandSpec, moment_arms_m: tuple[float, ...]) -> float:
    """Tendon-space inertia of a straight, free finger, 1 / (r M^-1 r^T) (kg).

    The finger's three joints all free is its lightest tendon mode (a joint on a stop, or a
    contact, only adds inertia), so it bounds the tendon stiffness an explicit step can hold.
    """
    import pinocchio as pin

    model = pin.buildModelFromUrdf(hand.urdf_path)
    data = model.createData()
    finger = FINGERS[0]
    dofs = [
        model.joints[model.getJointId(f"{finger}_j{k + 1}")].idx_v
        for k in range(len(moment_arms_m))
    ]
    mass = pin.crba(model, data, pin.neutral(model))
    block = np.triu(mass) + np.triu(mass, 1).T
    r = np.asarray(moment_arms_m, dtype=float)
    return float(1.0 / (r @ np.linalg.solve(block[np.ix_(dofs, dofs)], r)))


class TendonDrive:
    """The four spools: state, and the tendon tension of each step.

    Args:
        profile: the closing profile (spool speed against spool excursion).
        stiffness_n_per_m: the tendon's stiffness as simulated (already bounded for the step).
        damping_ns_per_m: the tendon's damping.
        max_tension_n: the motor's tension cap.
        timestep_s: the step the spool advances by at each call of `tension`.
        time_constant_s: the motor's mechanical time constant: its speed follows the profile's
            command as a first-order lag (a stalled motor restarts from rest).
        n_fingers: how many spools.
    """

    def __init__(
        self,
        profile: ClosingProfile,
        stiffness_n_per_m: float,
        damping_ns_per_m: float,
        max_tension_n: float,
        timestep_s: float,
        time_constant_s: float = 0.0,
        n_fingers: int = len(FINGERS),
    ):
        self.profile = profile
        self.stiffness_n_per_m = float(stiffness_n_per_m)
        self.damping_ns_per_m = float(damping_ns_per_m)
        self.max_tension_n = float(max_tension_n)
        self.timestep_s = float(timestep_s)
        self.max_stretch_m = self.max_tension_n / self.stiffness_n_per_m
        self.time_constant_s = float(time_constant_s)
        self._lag = float(
            1.0 - np.exp(-self.timestep_s / self.time_constant_s) if time_constant_s > 0 else 1.0
        )
        self.spool_m = np.zeros(n_fingers)
        self.spool_speed_ms = np.zeros(n_fingers)
        self.tension_n = np.zeros(n_fingers)
        self._started = False

    def reset(self, excursion_m: np.ndarray) -> None:
        """Put every spool where its tendon is, at rest."""
        self.spool_m[:] = excursion_m
        self.spool_speed_ms[:] = 0.0
        self._started = True

    def tension(self, excursion_m: np.ndarray, rate_ms: np.ndarray) -> np.ndarray:
        """This step's tendon tensions (N); then every spool advances one step.

        Args:
            excursion_m: each finger's tendon excursion from the open pose, r . (q - q_open).
            rate_ms: its rate, r . qd.
        """
        self.advance(np.asarray(excursion_m, dtype=float).tolist(), np.asarray(rate_ms).tolist())
        return self.tension_n

    def advance(self, excursion_m: list[float], rate_ms: list[float]) -> list[float]:
        """`tension` on plain floats (the per-step path): the tensions (N) as a list.

        Four spools: float arithmetic here is several times cheaper than the dozen numpy
        calls on 4-element arrays it replaces, and rounds the same (element-wise IEEE
        operations; NaN propagates as `np.minimum`/`np.clip` propagate it). The state stays
        in `spool_m`, `spool_speed_ms` and `tension_n`, read and written once per call.
        """
        if not self._started:
            self.reset(np.asarray(excursion_m, dtype=float))
        stretch, k, c = self.max_stretch_m, self.stiffness_n_per_m, self.damping_ns_per_m
        cap, dt, lag = self.max_tension_n, self.timestep_s, self._lag
        # the profile's `rate_scalar`, inlined: four lookups a step
        knots, rates, full = self.profile.knots_and_rates()
        last = len(rates) - 1
        spools, speeds, tensions = [], [], []
        for spool, speed, e, rate in zip(
            self.spool_m.tolist(), self.spool_speed_ms.tolist(), excursion_m, rate_ms, strict=True
        ):
            # stalled at the cap, or back-driven: never more than the cap's stretch ahead, and
            # a motor held there is at rest
            limit = e + stretch
            if spool >= limit:
                speed = 0.0
            if spool > limit or limit != limit:  # np.minimum(spool, limit), NaN propagating
                spool = limit
            if spool >= full:
                command = 0.0
            else:
                i = bisect_right(knots, spool) - 1
                command = rates[0 if i < 0 else (i if i < last else last)]
            speed += (command - speed) * lag
            t = k * (spool - e)
            t += c * (speed - rate)
            if t < 0.0:  # np.clip(t, 0, cap): NaN stays NaN
                t = 0.0
            elif t > cap:
                t = cap
            spool += speed * dt
            spools.append(full if spool > full else spool)  # np.minimum (full is finite)
            speeds.append(speed)
            tensions.append(t)
        self.spool_m[:] = spools
        self.spool_speed_ms[:] = speeds
        self.tension_n[:] = tensions
        return tensions
