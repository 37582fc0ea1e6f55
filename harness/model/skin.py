"""The orifice's rubber skin: one spring-damper per distal pad, the same in every engine.

The paper's orifice is "surrounded by a soft rubber skin" that complies with surfaces and damps
bouncing (Stuart et al., T-RO 2019, Sec. II-B, Fig. 3c). With `hand.skin: true` each distal
pad rides on a prismatic joint `<finger>_skin` along its outward normal
(`hand_description/rsrx_hand.urdf.xacro`) and the harness applies, with the joint torques,

    F = -k q - c qd,    c = 2 zeta sqrt(k m_pad)

(k, zeta: `hand_description/mechanics.yaml`, `skin`; m_pad: the pad link's mass in the URDF),
q > 0 the skin stretched (the pad moved out), q < 0 compressed. The engines' own contacts are
stiff under it (`contact: stiff`), so the compliance a grasp feels is this one.

Why the harness's force, explicit, in every engine: it is the one mechanism that is the same
everywhere and exact in statics (a pad at rest under a load N sits N / k in). The engines' own
joint springs are not (docs/skin.md, bench/skin_mechanism.py: a finger on its stop, 1 N on each
pad, F / k = 127 um at 7.9e3 N/m): at the shipped damping MuJoCo's and PyBullet's diverge at
1 ms; critically damped, MuJoCo's is exact, PyBullet's motor deflects 79 % of F / k, and DART's
implicit spring and damper 3.2-4.5 times F / k (a lone pad on either holds F / k exactly: the
finger's stop constraints acting through the pad are what breaks them).
Klamp't has none.

The price is the step: the pad weighs about a gram, and semi-implicit Euler with both terms
explicit holds only while omega h < 2 sqrt(zeta^2 + 1) - 2 zeta (omega = sqrt(k / m_pad);
bench/skin_spring_stability.py derives it). So a trial with the skin runs at the longest step
of 1 ms / n within `STEP_SAFETY` of that limit (`skin_timestep_s`): 0.5 ms at the default skin
(7.9e3 N/m, zeta 0.1, the 1.06 g pad), 0.125 ms at 1e5 N/m.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

from suctionbench.harness.model.scene import HandSpec

STEP_SAFETY = 0.8
"""A trial's step with the skin is at most this fraction of the longest stable one."""
STEP_DIVISORS = (1, 2, 4, 5, 8, 10, 16, 20, 25, 40, 50, 100)
"""A skin step is 1 ms divided by one of these, so that the 10 ms sampling stays whole."""


def pad_masses_kg(hand: HandSpec) -> tuple[float, ...]:
    """The mass of the link each skin joint carries, in `hand.skin_joint_names` order [kg]."""
    root = ET.parse(hand.urdf_path).getroot()
    child = {el.get("name"): el.find("child").get("link") for el in root.findall("joint")}
    mass = {
        el.get("name"): float(el.find("inertial/mass").get("value"))
        for el in root.findall("link")
        if el.find("inertial/mass") is not None
    }
    return tuple(mass[child[name]] for name in hand.skin_joint_names)


def _checked(mechanics) -> tuple[float, float]:
    k = float(mechanics.skin_stiffness_n_per_m)
    zeta = float(mechanics.skin_damping_ratio)
    if not (k > 0.0 and math.isfinite(k)):
        raise ValueError(f"skin stiffness must be > 0 N/m, got {k!r}")
    if not (zeta >= 0.0 and math.isfinite(zeta)):
        raise ValueError(f"skin damping ratio must be >= 0, got {zeta!r}")
    return k, zeta


class Skin:
    """The skin of every pad: the force the harness adds to the joint torques each step.

    Args:
        hand: the compiled hand, with its skin joints.
        mechanics: its `harness.model.hand.HandMechanics` (skin stiffness, damping ratio).
    """

    def __init__(self, hand: HandSpec, mechanics):
        k, zeta = _checked(mechanics)
        index = {name: i for i, name in enumerate(hand.joint_names)}
        self.stiffness_n_per_m = k
        self.damping_ns_per_m = tuple(
            2.0 * zeta * math.sqrt(k * mass) for mass in pad_masses_kg(hand)
        )
        self._terms = tuple(
            zip((index[n] for n in hand.skin_joint_names), self.damping_ns_per_m, strict=True)
        )

    def add_to(self, tau, q, qd) -> None:
        """Add -k q - c qd [N] to `tau` at each skin joint (q, qd: every joint)."""
        k = self.stiffness_n_per_m
        for i, c in self._terms:
            tau[i] -= k * q[i] + c * qd[i]


def stable_timestep_s(stiffness_n_per_m: float, damping_ratio: float, mass_kg: float) -> float:
    """The longest step at which an explicit spring k with damping ratio zeta holds on
    `mass_kg` under semi-implicit Euler [s]: k h^2 + 2 c h < 4 m, i.e.
    omega h < 2 sqrt(zeta^2 + 1) - 2 zeta (bench/skin_spring_stability.py)."""
    root = math.sqrt(damping_ratio * damping_ratio + 1.0)
    return 2.0 * (root - damping_ratio) * math.sqrt(mass_kg / stiffness_n_per_m)


def skin_timestep_s(hand: HandSpec, mechanics) -> float:
    """The longest step of 1 ms / n (`STEP_DIVISORS`) at most `STEP_SAFETY` of the stable one
    for the lightest pad of `hand` [s]."""
    k, zeta = _checked(mechanics)
    limit = STEP_SAFETY * stable_timestep_s(k, zeta, min(pad_masses_kg(hand)))
    for n in STEP_DIVISORS:
        if 1e-3 / n <= limit:
            return 1e-3 / n
    raise ValueError(
        f"the skin at {k:g} N/m needs a step below {limit:.3g} s, "
        f"shorter than 1 ms / {STEP_DIVISORS[-1]}"
    )
