"""The RSRX hand's mechanics, once, for every engine: tendons, preloaded springs, closing servo.

Each finger has one tendon running over its three joints with moment arms r_j (Sec. II-A,
Fig. 3). The tendon is driven at a controlled speed so that the hand shuts in about 1 s
(Sec. IV-A); its tension T is that of a stiff excursion servo, clipped to [0, T_max] where
T_max gives the 5.5 N maximum pinch with straight fingers (Sec. II-A). Joint torque:

    tau_j = r_j T - (P_j + k_j (u_j - beta u_j^2 / (2 u_max))) - c_j qd_j
    u_j = q_j - q_open_j

i.e. a preloaded spring P_j holding the finger open against its lower stop q_open_j, whose
stiffness k_j (1 - beta u/u_max) falls as the joint curls (Sec. II-A), and a viscous damping
c_j kept here rather than in the engines (PyBullet's URDF damping is explicit and unstable).
The same torques go to every engine.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import yaml

from suctionbench.harness.model.hand_model import FINGERS, HAND_DIR
from suctionbench.harness.model.scene import HandSpec

MECHANICS_PATH = HAND_DIR / "mechanics.yaml"


@dataclass(frozen=True)
class HandMechanics:
    """Parameters of `hand_description/mechanics.yaml` (sources are listed there)."""

    moment_arms_m: tuple[float, ...]
    closing_time_s: float
    servo_gain_n_per_m: float
    servo_damping_ns_per_m: float
    max_pinch_force_n: float
    preload_nm: tuple[float, ...]
    stiffness_nm_per_rad: tuple[float, ...]
    stiffness_drop_at_full_curl: float
    damping_nms_per_rad: tuple[float, ...]

    @classmethod
    def load(cls, path: Path = MECHANICS_PATH, **overrides) -> HandMechanics:
        """Read the mechanics file; keyword overrides replace single fields (e.g. preload)."""
        data = yaml.safe_load(Path(path).read_text())
        t, s = data["tendon"], data["springs"]
        fields = dict(
            moment_arms_m=tuple(t["moment_arms_m"]),
            closing_time_s=t["closing_time_s"],
            servo_gain_n_per_m=t["servo_gain_n_per_m"],
            servo_damping_ns_per_m=t["servo_damping_ns_per_m"],
            max_pinch_force_n=t["max_pinch_force_n"],
            preload_nm=tuple(s["preload_nm"]),
            stiffness_nm_per_rad=tuple(s["stiffness_nm_per_rad"]),
            stiffness_drop_at_full_curl=s["stiffness_drop_at_full_curl"],
            damping_nms_per_rad=tuple(s["damping_nms_per_rad"]),
        )
        fields.update(overrides)
        return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in fields.items()})


@lru_cache(maxsize=8)
def max_tension_n(urdf_path: str, mechanics: HandMechanics) -> float:
    """Tendon tension cap giving `max_pinch_force_n` at a straight finger's orifice (J^T f = tau).

    The pad force is linear in T (f = a T - b, springs at their preload), so two evaluations
    of the Pinocchio reference give the cap exactly.
    """
    from suctionbench.harness.model.kinematics import ReferenceKinematics

    kin = ReferenceKinematics(urdf_path)
    finger = FINGERS[0]
    joints = [f"{finger}_j{i + 1}" for i in range(len(mechanics.moment_arms_m))]

    def pad_force(tension_n: float) -> float:
        tau = {
            j: r * tension_n - p
            for j, r, p in zip(joints, mechanics.moment_arms_m, mechanics.preload_nm, strict=True)
        }
        return kin.pad_normal_force({}, f"{finger}_orifice", tau)

    f0, f1 = pad_force(0.0), pad_force(1.0)
    return (mechanics.max_pinch_force_n - f0) / (f1 - f0)


class TendonHand:
    """Joint torques of the four tendon-driven fingers, vectorised over all 12 joints.

    `torques(t, q, qd)` is called every step; it does a handful of preallocated numpy
    operations (no Python loop over joints).
    """

    def __init__(
        self,
        hand: HandSpec,
        mechanics: HandMechanics | None = None,
        closing_time_s: float | None = None,
    ):
        self.mechanics = mechanics or HandMechanics.load()
        m = self.mechanics
        n = len(m.moment_arms_m)
        index = {name: i for i, name in enumerate(hand.joint_names)}
        n_joints = len(hand.joint_names)
        self.routing = np.zeros((len(FINGERS), n_joints))
        self.preload = np.zeros(n_joints)
        self.stiffness = np.zeros(n_joints)
        self.damping = np.zeros(n_joints)
        for f, finger in enumerate(FINGERS):
            for k in range(n):
                j = index[f"{finger}_j{k + 1}"]
                self.routing[f, j] = m.moment_arms_m[min(k, len(m.moment_arms_m) - 1)]
                self.preload[j] = m.preload_nm[k]
                self.stiffness[j] = m.stiffness_nm_per_rad[k]
                self.damping[j] = m.damping_nms_per_rad[k]
        self.q_open = np.asarray(hand.joint_lower_rad, dtype=float)
        self.u_max = np.asarray(hand.joint_upper_rad, dtype=float) - self.q_open
        self.beta = m.stiffness_drop_at_full_curl
        self.closing_time_s = m.closing_time_s if closing_time_s is None else closing_time_s
        self.full_excursion_m = self.routing @ self.u_max
        self._s_open = self.routing @ self.q_open
        self._rate_ms = self.full_excursion_m / self.closing_time_s
        self._zero_rate = np.zeros_like(self._rate_ms)
        self._spring_quadratic = self.stiffness * self.beta / (2.0 * self.u_max)
        self.max_tension_n = max_tension_n(hand.urdf_path, m)
        self.tension_n = np.zeros(len(FINGERS))
        self._tau = np.zeros(n_joints)

    def excursion_reference(self, t_s: float) -> tuple[np.ndarray, np.ndarray]:
        """Tendon excursion (m) from the open pose and its rate (m/s): a 1 s ramp, then hold."""
        if t_s < self.closing_time_s:
            return self._rate_ms * t_s, self._rate_ms
        return self.full_excursion_m, self._zero_rate

    def spring_torque(self, q: np.ndarray) -> np.ndarray:
        """Preloaded, softening spring torque opposing curl (N m), Sec. II-A."""
        u = q - self.q_open
        return self.preload + u * (self.stiffness - self._spring_quadratic * u)

    def torques(self, t_s: float, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Joint torques (N m) in `hand.joint_names` order for the state at time t."""
        s_ref, sd_ref = self.excursion_reference(t_s)
        s = self.routing @ q - self._s_open
        sd = self.routing @ qd
        tension = self.mechanics.servo_gain_n_per_m * (s_ref - s)
        tension += self.mechanics.servo_damping_ns_per_m * (sd_ref - sd)
        np.clip(tension, 0.0, self.max_tension_n, out=self.tension_n)
        tau = self._tau
        np.matmul(self.tension_n, self.routing, out=tau)
        tau -= self.spring_torque(q)
        tau -= self.damping * qd
        return tau
