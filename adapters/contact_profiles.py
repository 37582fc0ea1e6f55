"""Named contact-compliance profiles: per engine, the solver settings of each profile.

`default` is every adapter's `DEFAULT_SOLVER` (no override). `matched` makes the fingertip pad
rest at the same gap with the same stiffness in every engine (docs/contact_compliance.md):
derived from the contact probe only (`harness.trials.contact_probe`, the pad on the plate at
1 N), never from an acquisition result.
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

PROFILES: dict[str, dict[str, dict[str, Any]]] = {
    "default": {},
    "matched": {
        "mujoco": {},
        "pybullet": {},
        "klampt": {},
    },
}


def contact_settings(profile: str, engine: str) -> dict[str, Any]:
    """The solver overrides of `engine` under the contact `profile` (empty: the defaults)."""
    try:
        engines = PROFILES[profile]
    except KeyError:
        raise ValueError(f"unknown contact profile {profile!r}; valid: {', '.join(PROFILES)}")
    return dict(engines.get(engine, {}))
