"""The contract every engine adapter meets for contacts and friction (Table I's pair μ).

Written once for every engine in `ENGINES`; soft-contact tolerances and known failures are data
in `engine_expectations.py`. A contact's friction is the pair's μ exactly, whatever the engine's
combination rule (MuJoCo: explicit pairs, PyBullet: solved per-body values, DART: min rule).
"""

from __future__ import annotations

import numpy as np
import pytest
from adapter_scenes import (
    CLOSE_TORQUE_NM,
    CYLINDER_MASS_KG,
    DT_S,
    G_MS2,
    box_on_plate,
    breakaway_ratios,
    built,
    contact_names,
    cylinder_on_plate,
    push,
    two_cubes_on_plate,
)
from engine_expectations import entry, over_engines, over_engines_and_solver_variants, tolerance


def _settle(adapter, steps: int = 300) -> None:
    for _ in range(steps):
        adapter.step()


def _normals_point_up_from_the_plate(contacts, atol: float) -> None:
    for c in contacts:  # normal from body_a to body_b: +z when the plate is body_a
        sign = 1.0 if c.body_a == "plate" else -1.0
        np.testing.assert_allclose(c.normal * sign, [0.0, 0.0, 1.0], rtol=0, atol=atol)


# -- resting contacts ---------------------------------------------------------------------------


@over_engines_and_solver_variants
def test_resting_box_carries_its_weight_along_the_plate_normal(engine, solver):
    adapter = built(engine, box_on_plate(mass_kg=0.1), solver)
    _settle(adapter)
    contacts = adapter.contacts()
    assert contacts and all({c.body_a, c.body_b} == {"box", "plate"} for c in contacts)
    total = sum(c.normal_force_n for c in contacts)
    assert total == pytest.approx(0.1 * G_MS2, rel=tolerance(engine, "resting_normal_force_rtol"))
    _normals_point_up_from_the_plate(contacts, atol=1e-9)


@over_engines
def test_hand_object_plate_contacts_are_single_and_named_by_body(engine, hand):
    """Three groups (hand, cylinder, plate): the open hand touches nothing, no contact doubled."""
    adapter = built(engine, cylinder_on_plate(hand))
    _settle(adapter)  # the cylinder settles on the plate, the open hand does not touch it
    contacts = adapter.contacts()
    assert {frozenset((c.body_a, c.body_b)) for c in contacts} == {frozenset(("object", "plate"))}
    _normals_point_up_from_the_plate(contacts, atol=1e-6)  # seen: ≤ 9e-7 (PyBullet)
    rtol = tolerance(engine, "cylinder_on_plate_normal_force_rtol")
    total = sum(c.normal_force_n for c in contacts)
    assert total == pytest.approx(CYLINDER_MASS_KG * G_MS2, rel=rtol)
    assert adapter.link_names() == hand.link_names


@over_engines
def test_fingers_close_on_a_cylinder_resting_on_a_plate(engine, hand):
    adapter = built(engine, cylinder_on_plate(hand))
    _settle(adapter)
    for _ in range(700):
        adapter.set_joint_torques(np.full(12, CLOSE_TORQUE_NM))
        adapter.step()
    contacts = adapter.contacts()
    names = contact_names(contacts)
    assert {"object", "plate"} <= names
    assert names <= {"object", "plate"} | set(hand.link_names)
    assert len(names) > 2  # the fingers reached the object
    assert not adapter.diverged()


# -- breakaway under a ramped push --------------------------------------------------------------


@over_engines
def test_box_breaks_away_at_the_pair_mu(engine):
    adapter = built(engine, box_on_plate(mass_kg=0.1, mu=0.5))
    _settle(adapter)
    ratios = breakaway_ratios(adapter, 0.1)
    print(f"{engine} breakaway F/N for pair μ 0.5: {ratios}")
    assert ratios["0.1 mm"] == pytest.approx(0.5, rel=0.05)  # seen: 0.507-0.508
    assert ratios["1 mm"] == pytest.approx(0.5, rel=0.05)  # seen: 0.518


@over_engines
def test_box_starts_to_slip_at_the_pair_mu(engine):
    adapter = built(engine, box_on_plate(mass_kg=0.1, mu=0.5))
    _settle(adapter)
    assert breakaway_ratios(adapter, 0.1)["onset"] == pytest.approx(0.5, rel=0.01)  # DART 0.5001


@over_engines
def test_box_does_not_creep_below_breakaway(engine):
    """Soft contacts creep: MuJoCo 160 µm/s at 0.9 μ without noslip, 0.4 µm/s with its defaults."""
    adapter = built(engine, box_on_plate(mass_kg=0.1, mu=0.5))
    _settle(adapter, 200)
    x = [adapter.body_state("box").position_m[0]]
    for k in range(1500):
        push(adapter, "box", [0.9 * 0.5 * 0.1 * G_MS2, 0.0, 0.0])
        adapter.step()
        if k in (499, 1499):
            x.append(adapter.body_state("box").position_m[0])
    assert abs(x[1] - x[0]) < 1e-4, x  # the step load's settling (MuJoCo: 52 µm)
    assert abs(x[2] - x[1]) < 5e-6, x  # then creep over 1 s (PyBullet 1.1 µm, MuJoCo 0.4 µm)


# -- pair μ, set at build and at run time ---------------------------------------------------------


@over_engines
def test_runtime_friction_switch_sets_the_sliding_acceleration(engine):
    """Static μ 0.5 holds F/N = 0.4; switched to 0.2 the box accelerates at (0.4 − 0.2) g."""
    mass = 0.5
    adapter = built(engine, box_on_plate(mass_kg=mass, mu=0.5))
    _settle(adapter, 200)

    def pushed(steps: int) -> float:
        for _ in range(steps):
            push(adapter, "box", [0.4 * mass * G_MS2, 0.0, 0.0])
            adapter.step()
        return adapter.body_state("box").linear_velocity_ms[0]

    assert abs(pushed(200)) < tolerance(engine, "hold_speed_ms")
    adapter.set_pair_friction("box", "plate", 0.2)
    v1 = pushed(100)
    v2 = pushed(100)
    rtol = tolerance(engine, "sliding_deceleration_rtol")
    assert (v2 - v1) / (100 * DT_S) == pytest.approx(0.2 * G_MS2, rel=rtol)


@over_engines
def test_pair_friction_is_exact_per_pair_with_a_shared_partner(engine):
    """The plate touches two cubes with different μ: no per-body rule alone could give both."""
    adapter = built(engine, two_cubes_on_plate(mu_a=0.3, mu_b=0.7))
    normal_n = 0.1 * G_MS2
    hold = tolerance(engine, "hold_travel_m")

    def slides(factor: float, mu_a: float, mu_b: float, runtime_mu_a: float | None = None):
        adapter.reset()
        if runtime_mu_a is not None:
            adapter.set_pair_friction("plate", "a", runtime_mu_a)
        _settle(adapter, 100)
        start = np.array([adapter.body_state(k).position_m[0] for k in "ab"])
        for _ in range(300):
            for k, mu in (("a", mu_a), ("b", mu_b)):
                push(adapter, k, [factor * mu * normal_n, 0.0, 0.0])
            adapter.step()
        return np.array([adapter.body_state(k).position_m[0] for k in "ab"]) - start

    # 5 % below the pair's μ·N both hold (< 0.05 mm in 0.3 s); 5 % above both slide (> 1 mm).
    assert (slides(0.95, 0.3, 0.7) < hold).all()
    assert (slides(1.05, 0.3, 0.7) > 1e-3).all()
    # Runtime change of one pair (a–plate to 0.1) leaves the other pair alone.
    assert (slides(0.95, 0.1, 0.7, runtime_mu_a=0.1) < hold).all()
    assert (slides(1.05, 0.1, 0.7, runtime_mu_a=0.1) > 1e-3).all()
    # reset() restores the build-time μ: 1.05 × 0.1 N no longer moves a.
    assert slides(1.05, 0.1, 0.7)[0] < hold
    error, match = entry(engine).unknown_friction_partner
    with pytest.raises(error, match=match):
        adapter.set_pair_friction("a", "nobody", 0.5)
