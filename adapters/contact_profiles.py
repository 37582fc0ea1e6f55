"""Named contact-compliance profiles: per engine, the solver settings of each profile.

`default` is every adapter's `DEFAULT_SOLVER` (no override). `matched` makes the fingertip pad
rest at the same gap with the same stiffness in every engine (docs/contact_compliance.md):
derived from the contact probe only (`harness.trials.contact_probe`, the pad on the plate at
1 N), never from an acquisition result. `stiff` is the contact under the orifice's skin
(docs/skin.md): each engine's as stiff as its step allows, from the skinned probe only.
"""

from __future__ import annotations

from typing import Any

MATCHED_TARGET_STIFFNESS_N_PER_M = 1.0e5
"""The common stiffness of the pad on the plate at 1 N: a penetration of 10 µm, within the
0.05 mm gap tolerance of the rigid engine (DART, which has no contact knob in dartpy 6.20)."""
MATCHED_GAP_TOLERANCE_M = 5e-5
"""Every engine's resting gap at 1 N is within this of the target gap (-1 N / target)."""
MATCHED_STIFFNESS_TOLERANCE = 0.2
"""Every tunable engine's plate stiffness at 1 N is within this fraction of the target."""

MATCHED_TARGET_GAP_M = -1.0 / MATCHED_TARGET_STIFFNESS_N_PER_M
"""The target resting gap at 1 N on the plate: 10 µm into it."""

PROFILES: dict[str, dict[str, dict[str, Any]]] = {
    "default": {},
    "matched": {
        # Constant impedance 0.99 (solimp d0 = dwidth) and a 5.3 ms time constant: the probe at
        # defaults gave 2121 N/m (0.787 mm deep); tc 7 and 9 ms gave 5.71e4 and 3.46e4 N/m
        # (k ~ 1/tc^2), so tc = 7 ms x sqrt(5.71e4 / 1e5) = 5.3 ms: 9.97e4 N/m, gap -0.0100 mm.
        # MuJoCo's stiffness scales with the effective mass at the contact (the 7 g pad here)
        # and with the contact count: on the tube (one line) it is 4.98e4 N/m, gap -0.020 mm.
        "mujoco": {
            "contact_solref": (0.0053, 1.0),
            "contact_solimp": (0.99, 0.99, 0.001, 0.5, 2.0),
        },
        # Bullet's spring acts per contact point, four on the plate: 2.5e4 N/m per point gives
        # 9.85e4 N/m; the damping 53 N s/m is critical for the 7 g pad (2 sqrt(k m) at 1e5).
        # Bullet keeps a 10 µm slop at any stiffness (-0.0100 mm at defaults), so the pad rests
        # at -0.0200 mm (tube: -0.0210 mm, 9.28e4 N/m).
        "pybullet": {"contact_stiffness_n_per_m": 2.5e4, "contact_damping_ns_per_m": 53.0},
        # DART: dartpy 6.20 binds no contact ERP/CFM (only JointConstraint's): no knob; at its
        # defaults the pad rests at -0.0002 mm on the plate (3.4e6 N/m, a rigid contact).
        # Klamp't: kStiffness/kDamping (`contact_stiffness_n_per_m`) 1e5 N/m with 53 or 200 N s/m
        # left the pad moving (0.3-0.5 mm/s after 0.3 s) at 3.7e4 or 1.5e6 N/m: no linear
        # spring to match, so the rigid default stays; it rests at -0.0000 mm on the plate.
    },
    "stiff": {
        # Under the orifice's skin (harness.model.skin, docs/skin.md): every engine's contact
        # far stiffer than the skin, so that the skin is the compliance a grasp feels. MuJoCo:
        # a 1 ms time constant (MuJoCo keeps it >= 2 steps): the skinned probe at 7.9e3 N/m
        # reads 7855 N/m on the plate and 7811 on the tube (5.3 ms, the matched profile's,
        # gave 6810 and 5985). Klamp't: its boundary layer thinner than half the 2 mm skin
        # pad, so that preshrink keeps the pad whole (at its 2.5 mm default the pad's padded
        # face stood 3 mm proud of the true one). PyBullet and DART: their rigid defaults.
        "mujoco": {
            "contact_solref": (0.001, 1.0),
            "contact_solimp": (0.99, 0.99, 0.001, 0.5, 2.0),
        },
        "klampt": {"collision_padding_m": 0.0008},
    },
}


GRASP_SOLVER_DEFAULTS: dict[str, dict[str, Any]] = {
    # DART's own Dantzig solver holds only 0.8-0.9 of the set mu with two contacts on a free
    # body, so a grasp would slip early; NSGS holds it (docs/faithful_acquisition.md, sec. 6).
    "dart": {"lcp_solver": "nsgs"},
}
"""The solver every grasp trial (acquisition, pinch) of an engine runs on unless the
experiment's `solver:` or its contact profile says otherwise: the harness's choice for a
grasp, not the engine's default (``solver: {dart: {lcp_solver: dantzig}}`` asks for that)."""


def grasp_solver_defaults(engine: str) -> dict[str, Any]:
    """`GRASP_SOLVER_DEFAULTS` of `engine` (empty: the adapter's own defaults)."""
    return dict(GRASP_SOLVER_DEFAULTS.get(engine, {}))


def contact_settings(profile: str, engine: str) -> dict[str, Any]:
    """The solver overrides of `engine` under the contact `profile` (empty: the defaults)."""
    try:
        engines = PROFILES[profile]
    except KeyError:
        raise ValueError(
            f"unknown contact profile {profile!r}; valid: {', '.join(PROFILES)}"
        ) from None
    return dict(engines.get(engine, {}))
