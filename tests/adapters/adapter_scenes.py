"""The bodies and scenes the adapter tests build, each defined once (contract and per-engine).

Built from `harness.model.geometry.make_body` and the hand's one xacro; no engine is imported
here (`built` goes through the `ENGINES` registry).
"""

from __future__ import annotations

import numpy as np

from suctionbench.adapters import make_adapter
from suctionbench.harness.model.geometry import make_body
from suctionbench.harness.model.scene import BodySpec, HandSpec, PairFriction, Scene

DT_S = 1e-3
G_MS2 = 9.81
CLOSE_TORQUE_NM = 0.02  # an undamped distal link closes at up to ~140 rad/s under it
CYLINDER_MASS_KG = 0.110


def cylinder(position_m=(0.0, 0.044, 0.0), **kw) -> BodySpec:
    """The acrylic tube (24 mm radius, 0.1 m long, 110 g), by default between the open fingers."""
    return make_body(
        "object",
        "cylinder",
        {"radius_m": 0.024, "length_m": 0.1},
        CYLINDER_MASS_KG,
        position_m=position_m,
        **kw,
    )


def cube(name: str, mass_kg: float, position_m, **kw) -> BodySpec:
    """A 5 cm cube with weight (not neutrally buoyant), for friction on a plate."""
    return make_body(
        name,
        "box",
        {"half_extents_m": (0.025,) * 3},
        mass_kg,
        position_m=position_m,
        neutrally_buoyant=False,
        **kw,
    )


def plate(half_extents_m=(0.2, 0.2, 0.01), position_m=(0.0, 0.0, -0.01)) -> BodySpec:
    """A fixed plate, by default with its top face at z = 0."""
    return make_body(
        "plate", "box", {"half_extents_m": half_extents_m}, 1.0, position_m=position_m, fixed=True
    )


def box_on_plate(mass_kg: float = 0.1, mu: float = 0.5) -> Scene:
    """A cube resting on the plate, the pair's μ given."""
    return Scene(
        bodies=(cube("box", mass_kg, (0.0, 0.0, 0.025)), plate()),
        friction=(PairFriction("box", "plate", mu),),
    )


def two_cubes_on_plate(mu_a: float, mu_b: float) -> Scene:
    """Cubes "a" and "b" (0.1 kg) side by side on one plate, each pair with its own μ."""
    return Scene(
        bodies=(cube("a", 0.1, (-0.1, 0.0, 0.025)), cube("b", 0.1, (0.1, 0.0, 0.025)), plate()),
        friction=(PairFriction("a", "plate", mu_a), PairFriction("plate", "b", mu_b)),
    )


def cylinder_on_plate(hand: HandSpec) -> Scene:
    """The cylinder with weight lying on a small plate inside the open hand (three groups)."""
    under = plate(half_extents_m=(0.1, 0.1, 0.005), position_m=(0.0, 0.044, -0.055))
    return Scene(
        bodies=(cylinder(neutrally_buoyant=False), under),
        hand=hand,
        friction=(PairFriction("hand", "object", 0.6), PairFriction("object", "plate", 0.4)),
    )


def grasp_scene(hand: HandSpec, mu: float = 0.7) -> Scene:
    """The open hand around the neutrally buoyant cylinder, hand–object μ given."""
    return Scene(bodies=(cylinder(),), hand=hand, friction=(PairFriction("hand", "object", mu),))


def built(engine: str, scene: Scene, solver=None):
    """A fresh adapter for `engine` with `scene` built."""
    adapter = make_adapter(engine, solver)
    adapter.build(scene)
    return adapter


def push(adapter, name: str, force_n) -> None:
    """A world force through the body's COM for the next step (no torque)."""
    adapter.apply_force(name, np.asarray(force_n, dtype=float), adapter.body_state(name).position_m)


def contact_names(contacts) -> set[str]:
    """Every body or hand link named in a list of contacts."""
    return {c.body_a for c in contacts} | {c.body_b for c in contacts}


def breakaway_ratios(
    adapter, mass_kg: float, rate_per_s: float = 0.1, direction_deg: float = 0.0
) -> dict[str, float]:
    """F/N at slip onset (speed > 1 µm/s), once slid 0.1 mm and 1 mm, F ramped from 0 at COM.

    The push is horizontal, `direction_deg` from +x towards +y (45°: between DART's two
    friction directions, where a pyramidal cone holds √2 μ N). The ramp (0.1 N/N per second,
    the fastest the per-engine tests used) keeps growing while the box accelerates away, so the
    1 mm ratio reads high: seen 0.518 in every engine.
    """
    weight = mass_kg * G_MS2
    angle = np.radians(direction_deg)
    direction = np.array([np.cos(angle), np.sin(angle), 0.0])
    start = adapter.body_state("box").position_m.copy()
    ratios: dict[str, float] = {}
    for k in range(1, 8001):
        ratio = rate_per_s * k * DT_S
        push(adapter, "box", ratio * weight * direction)
        adapter.step()
        s = adapter.body_state("box")
        travel = np.linalg.norm(s.position_m[:2] - start[:2])
        if abs(s.linear_velocity_ms @ direction) > 1e-6:
            ratios.setdefault("onset", ratio)
        if travel > 1e-4:
            ratios.setdefault("0.1 mm", ratio)
        if travel > 1e-3:
            ratios["1 mm"] = ratio
            return ratios
    raise AssertionError(f"the box never slid 1 mm: {ratios}")
