"""The RSRX hand's mechanics, once, for every engine: tendons, preloaded springs, tendon motors.

Each finger has one tendon running over its three joints with moment arms r_j (Sec. II-A,
Fig. 3). The tendon is driven at a controlled speed so that the hand shuts in about 1 s
(Sec. IV-A), by a motor with a bounded spool speed whose tension T is clipped to [0, T_max],
T_max giving the 5.5 N maximum pinch with straight fingers (Sec. II-A); the motor and its
closing profile are `harness.model.tendon_drive` and `harness.model.closing_profile`. Joint
torque:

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

from suctionbench.harness.model.closing_profile import ClosingProfile, quasi_static_path
from suctionbench.harness.model.hand_model import FINGERS, HAND_DIR
from suctionbench.harness.model.scene import HandSpec
from suctionbench.harness.model.tendon_drive import TendonDrive, tendon_mass_kg

MECHANICS_PATH = HAND_DIR / "mechanics.yaml"


@dataclass(frozen=True)
class HandMechanics:
    """Parameters of `hand_description/mechanics.yaml` (sources are listed there)."""

    moment_arms_m: tuple[float, ...]
    closing_time_s: float
    no_load_speed_ratio: float
    motor_time_constant_s: float
    tendon_stiffness_n_per_m: float
    tendon_damping_ratio: float
    max_pinch_force_n: float
    preload_nm: tuple[float, ...]
    stiffness_nm_per_rad: tuple[float, ...]
    stiffness_drop_at_full_curl: float
    damping_nms_per_rad: tuple[float, ...]
    skin_stiffness_n_per_m: float
    skin_damping_ratio: float

    @classmethod
    def load(cls, path: Path = MECHANICS_PATH, **overrides) -> HandMechanics:
        """Read the mechanics file; keyword overrides replace single fields (e.g. preload)."""
        data = yaml.safe_load(Path(path).read_text())
        t, s, skin = data["tendon"], data["springs"], data["skin"]
        fields = dict(
            moment_arms_m=tuple(t["moment_arms_m"]),
            closing_time_s=t["closing_time_s"],
            no_load_speed_ratio=t["no_load_speed_ratio"],
            motor_time_constant_s=t["motor_time_constant_s"],
            tendon_stiffness_n_per_m=t["tendon_stiffness_n_per_m"],
            tendon_damping_ratio=t["tendon_damping_ratio"],
            max_pinch_force_n=t["max_pinch_force_n"],
            preload_nm=tuple(s["preload_nm"]),
            stiffness_nm_per_rad=tuple(s["stiffness_nm_per_rad"]),
            stiffness_drop_at_full_curl=s["stiffness_drop_at_full_curl"],
            damping_nms_per_rad=tuple(s["damping_nms_per_rad"]),
            skin_stiffness_n_per_m=skin["stiffness_n_per_m"],
            skin_damping_ratio=skin["damping_ratio"],
        )
        fields.update(overrides)
        return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in fields.items()})


def recorded_skin(hand) -> HandMechanics | None:
    """The mechanics of the skin a recorded experiment's hand carried (`hand` is the
    experiment's ``hand`` mapping as a run records it: ``skin``, ``mechanics`` overrides),
    or None when it had no skin."""
    if not isinstance(hand, dict) or not hand.get("skin"):
        return None
    mechanics = hand.get("mechanics")
    return HandMechanics.load(**(mechanics if isinstance(mechanics, dict) else {}))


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

    `torques(t, q, qd)` is called once per step (the tendon motors advance one `timestep_s`
    at each call); it does a handful of preallocated numpy operations (no Python loop over
    joints).
    """

    def __init__(
        self,
        hand: HandSpec,
        mechanics: HandMechanics | None = None,
        closing_time_s: float | None = None,
        timestep_s: float = 1e-3,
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
        self._s_open_list = self._s_open.tolist()
        self._spring_quadratic = self.stiffness * self.beta / (2.0 * self.u_max)
        self.max_tension_n = max_tension_n(hand.urdf_path, m)
        self.nominal_rate_ms = float(self.full_excursion_m.max()) / self.closing_time_s
        self.profile = ClosingProfile(
            quasi_static_path(hand, m),
            self.closing_time_s,
            no_load_speed_ms=m.no_load_speed_ratio * self.nominal_rate_ms,
        )
        mass = tendon_mass_kg(hand, tuple(m.moment_arms_m))
        # one explicit step resolves the lightest tendon mode: omega dt <= 1
        stiffness = min(m.tendon_stiffness_n_per_m, mass / timestep_s**2)
        damping = 2.0 * m.tendon_damping_ratio * np.sqrt(stiffness * mass)
        self.drive = TendonDrive(
            self.profile,
            stiffness,
            damping,
            self.max_tension_n,
            timestep_s,
            time_constant_s=m.motor_time_constant_s,
        )
        self.tension_n = self.drive.tension_n
        self._tau = np.zeros(n_joints)
        self._joint_terms = self._per_joint_terms()

    def _per_joint_terms(self) -> list[tuple[int, float, float, float, float, float, float]]:
        """Per joint: its finger's index, moment arm, q_open, preload, stiffness, softening
        coefficient k beta / (2 u_max) and damping, as floats for `torques`.

        A joint on no tendon has moment arm 0 (its finger index is then 0: 0 x T adds 0).
        """
        fingers = [int(np.flatnonzero(col)[0]) if col.any() else 0 for col in self.routing.T]
        arms = [float(self.routing[f, j]) for j, f in enumerate(fingers)]
        return list(
            zip(
                fingers,
                arms,
                self.q_open.tolist(),
                self.preload.tolist(),
                self.stiffness.tolist(),
                self._spring_quadratic.tolist(),
                self.damping.tolist(),
                strict=True,
            )
        )

    def excursion_reference(self, t_s: float) -> np.ndarray:
        """Tendon excursion (m) of an unloaded spool t seconds after the start, per finger."""
        return np.full(len(FINGERS), self.profile.excursion_at(t_s))

    def spring_torque(self, q: np.ndarray) -> np.ndarray:
        """Preloaded, softening spring torque opposing curl (N m), Sec. II-A."""
        u = q - self.q_open
        return self.preload + u * (self.stiffness - self._spring_quadratic * u)

    def torques(self, t_s: float, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Joint torques (N m) in `hand.joint_names` order for the state at time t.

        The state of the tendon motors advances one step per call; `t_s` is kept for the
        callers' records (the motors need no clock: their profile runs on their excursion).
        The result is a buffer reused at every call.

        The excursions are the routing products of numpy (so they round as they always did);
        the rest is plain floats over the 12 joints, rounding exactly as the array expression
        r T - (P + u (k - k beta u / (2 u_max))) - c qd (`spring_torque`) does element-wise.
        """
        s = [x - x0 for x, x0 in zip((self.routing @ q).tolist(), self._s_open_list, strict=True)]
        tension = self.drive.advance(s, (self.routing @ qd).tolist())
        total = sum(tension)
        if total != total:  # a NaN tension: r T sums it into every joint
            self._tau[:] = np.nan
            return self._tau
        self._tau[:] = [
            tension[f] * r - (p + (u := x - x0) * (k - a * u)) - c * v
            for (f, r, x0, p, k, a, c), x, v in zip(
                self._joint_terms, q.tolist(), qd.tolist(), strict=True
            )
        ]
        return self._tau
