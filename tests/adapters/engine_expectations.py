"""What the contract suite expects of each engine: tolerances, known failures, settings data.

The contract tests (`test_contract_*.py`) are written once and run for every engine in
`suctionbench.adapters.ENGINES`. Where engines legitimately differ, the difference is data
here, never a copy of a test: a tolerance (`Tol`, with its physical reason), a strict
expected failure (the measured number and why), or the engine's own solver keys and version.
Adding an engine is one `EngineExpectations` entry in `EXPECTATIONS`;
`test_contract_registry.py` checks that the entries and `ENGINES` agree and that every name
below is a real tolerance or contract test.

Numbers quoted as "measured" were seen with the pinned engines (mujoco 4.0.1, pybullet 3.2.7,
dartpy 6.20.0, klampt 0.10.1.post1 at its adapter defaults: padding 2.5 mm, preshrink,
maxContacts 20), dt = 1 ms. Engine-parametrised tests outside the contract suite (trials) take
their known failures from `suite_xfail` by test id; `tests/conftest.py` applies them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, NamedTuple

import pytest

from suctionbench.adapters import ENGINES


class Tol(NamedTuple):
    """A tolerance and the physical reason it has that size."""

    value: float
    why: str


# Tolerances every engine meets unless its entry overrides one (rigid contacts, exact Coulomb).
DEFAULT_TOLERANCES: dict[str, Tol] = {
    "resting_normal_force_rtol": Tol(
        1e-6, "a resting box's contact forces sum to m g once the contact solver has converged"
    ),
    "cylinder_on_plate_normal_force_rtol": Tol(
        1e-4, "a cylinder's rim shares its weight over several contact points (DART: 5e-6)"
    ),
    "next_step_velocity_change_ms": Tol(
        0.0, "the force acted for one step only: nothing else acts on a buoyant body"
    ),
    "hold_travel_m": Tol(5e-5, "5 % below μ N static friction holds a box: < 0.05 mm in 0.3 s"),
    "hold_speed_ms": Tol(1e-6, "0.8 of μ N holds a box at rest 0.2 s after the push starts"),
    "sliding_deceleration_rtol": Tol(
        1e-6, "a sliding box feels exactly μ_k N (Coulomb), so it accelerates by (F/N - μ_k) g"
    ),
}


def _xfail(measured: str, why: str) -> str:
    return f"{why} ({measured}, measured)"


_NO_TIME_BEFORE_BUILD = _xfail(
    "AttributeError",
    "time_s reads the engine's state (MjData, DART's World), which only build creates",
)
_MUJOCO_FLINGS = (
    "MuJoCo soft contacts: 0.02 N m on every joint drives the pads into the cylinder at "
    "~60 rad/s and their penetration springs fling it out along +y at 1.96 m/s"
)


@dataclass(frozen=True)
class EngineExpectations:
    """One engine's data for the contract suite (field names are what the tests read)."""

    engine_version: str  # a regex the whole `engine_version()` string matches: the pinned one
    capabilities: dict[str, Any]  # `Capabilities` fields and their values
    solver_override: dict[str, Any]  # a valid non-default setting, merged over the defaults
    solver_untouched: dict[str, Any]  # defaults that override must leave alone
    unknown_solver_key_names: str  # a valid key the error for an unknown key names
    invalid_solver: tuple[dict[str, Any], str] | None  # a bad value and its error's words
    unknown_friction_partner: tuple[type[Exception], str]  # error type and words
    tolerances: dict[str, Tol] = field(default_factory=dict)  # overrides of DEFAULT_TOLERANCES
    xfail: dict[str, str] = field(default_factory=dict)  # contract test name -> reason
    solver_variants: dict[str, dict[str, Any]] = field(default_factory=dict)  # run as well
    suite_xfail: dict[str, str] = field(default_factory=dict)  # other test id -> reason


EXPECTATIONS: dict[str, EngineExpectations] = {
    "mujoco": EngineExpectations(
        engine_version=r"4\.0\.1",
        capabilities={"friction_cone": "elliptic", "native_tendons": True},
        solver_override={"iterations": 30},
        solver_untouched={"cone": "elliptic"},
        unknown_solver_key_names="iterations",
        invalid_solver=({"cone": "round"}, "elliptic"),
        unknown_friction_partner=(KeyError, "no contact pair"),
        tolerances={
            "resting_normal_force_rtol": Tol(
                1e-5, "soft contacts still settle at 0.3 s: 1.0e-6 (pyramidal), 1.6e-7 (elliptic)"
            ),
            "cylinder_on_plate_normal_force_rtol": Tol(
                1e-3, "soft contacts still settle at 0.3 s: 5.6e-4 below m g"
            ),
            "next_step_velocity_change_ms": Tol(
                1e-15, "the weight cancellation rounds through the mass matrix: 1.7e-18 m/s"
            ),
            "hold_travel_m": Tol(1e-4, "soft contacts settle elastically under a step load: 79 µm"),
            "hold_speed_ms": Tol(1e-5, "soft contacts still settle 0.2 s after the push: 2.2 µm/s"),
            "sliding_deceleration_rtol": Tol(
                0.02, "soft contacts regularise Coulomb friction: 1.6 % off (0.4 - 0.2) g"
            ),
        },
        xfail={
            "test_adapter_is_an_engine_adapter_before_build": _NO_TIME_BEFORE_BUILD,
            "test_closed_fingers_hold_the_cylinder_against_the_palm": _xfail(
                "1.94 m from the palm after 1 s, no contact left", _MUJOCO_FLINGS
            ),
            "test_fingers_close_on_a_cylinder_resting_on_a_plate": _xfail(
                "1.66 m from the plate after 0.7 s, no contact left", _MUJOCO_FLINGS
            ),
            "test_box_starts_to_slip_at_the_pair_mu": _xfail(
                "above 1 µm/s at F/N = 0.001",
                "MuJoCo soft contacts creep from the first push, long before μ N",
            ),
        },
        solver_variants={"pyramidal": {"cone": "pyramidal"}},
    ),
    "pybullet": EngineExpectations(
        engine_version=r"pybullet 3\.2\.7 \(API \d+\)",
        capabilities={"friction_cone": "cone", "native_tendons": False},
        solver_override={"num_solver_iterations": 80},
        solver_untouched={"enable_cone_friction": True},
        unknown_solver_key_names="num_solver_iterations",
        invalid_solver=None,  # the adapter checks keys only; values go to Bullet as given
        unknown_friction_partner=(ValueError, "unknown friction partner"),
        xfail={
            "test_box_starts_to_slip_at_the_pair_mu": _xfail(
                "above 1 µm/s at F/N = 0.439, 12 % early",
                "Bullet's iterative friction solve lets a pushed box creep below μ N",
            ),
        },
    ),
    "dart": EngineExpectations(
        engine_version=r"6\.20\.0",
        capabilities={"friction_combination": "min", "native_tendons": False},
        solver_override={"lcp_solver": "nsgs"},
        solver_untouched={"collision_detector": "ode"},
        unknown_solver_key_names="collision_detector",
        invalid_solver=({"lcp_solver": "lemke"}, "valid"),
        unknown_friction_partner=(KeyError, "no body"),
        xfail={"test_adapter_is_an_engine_adapter_before_build": _NO_TIME_BEFORE_BUILD},
    ),
    "klampt": EngineExpectations(
        engine_version=r"klampt 0\.10\.1\.post1",
        capabilities={"friction_cone": "pyramid (ODE dContactApprox1)"},
        solver_override={"max_contacts": 30},
        solver_untouched={"preshrink": True},
        unknown_solver_key_names="collision_padding_m",
        invalid_solver=({"collision_padding_m": -1.0}, ">= 0"),
        unknown_friction_partner=(ValueError, "unknown friction partner"),
        tolerances={
            "resting_normal_force_rtol": Tol(
                1e-4, "padded mesh-box contacts still settle at 0.3 s: 2.7e-5 above m g"
            ),
        },
        xfail={
            "test_frames_and_links_match_pinocchio_at_40_random_configurations": _xfail(
                "joint_state reads back a set q 8.9e-16 rad off",
                "Klamp't keeps the configuration in its own (driver-mapped) vector, so a set q "
                "does not read back to the bit",
            ),
            "test_force_on_a_hand_link_equals_its_jacobian_transpose_torque": _xfail(
                "joint speeds 2.6e-6 rad/s apart on a 0.45 rad/s scale, atol 4.5e-10",
                "a link force and its J^T torque do not give the same step in Klamp't's "
                "simulator; cause not isolated yet",
            ),
            "test_joints_slammed_into_their_stops_come_back_to_them": _xfail(
                "1.624 rad after step 200, stop 1.6 + 0.02",
                "Klamp't's joint stops let slammed fingers past the stop by more than v dt; "
                "cause not isolated yet",
            ),
            "test_closing_fingers_touch_the_cylinder_first_with_every_distal_pad": _xfail(
                "a pad contact of 8.4e-18 N with its normal pointing into the cylinder",
                "padded mesh-mesh contacts report near-zero-force points whose normal is "
                "not from body_a to body_b",
            ),
            "test_box_breaks_away_at_the_pair_mu": _xfail(
                "0.1 mm at F/N = 0.159 for pair μ 0.5 (onset 0.0007, 1 mm 0.228)",
                "the box creeps on its flickering mesh-box contact set long before μ N",
            ),
            "test_box_starts_to_slip_at_the_pair_mu": _xfail(
                "above 1 µm/s at F/N = 0.0007",
                "the box creeps on its flickering mesh-box contact set from the first push",
            ),
            "test_box_does_not_creep_below_breakaway": _xfail(
                "1.6 mm in 0.5 s at 0.9 μ N, limit 0.1 mm",
                "the box creeps on its flickering mesh-box contact set below μ N",
            ),
            "test_pair_friction_is_exact_per_pair_with_a_shared_partner": _xfail(
                "ValueError for the table a-b 1.0, a-plate 0.3, b-plate 0.7",
                "Klamp't combines per-body μ by 0.707 x harmonic mean: three pairs over three "
                "bodies with these values have no positive per-body solution",
            ),
            "test_centred_tube_held_for_the_full_hold_is_still_grasped": _xfail(
                "unsettled: in the palm, held by all four fingers, at 0.128 m/s",
                "contact-set flicker kicks a held tube to 0.2 m/s in 1.2 % of the hold's steps, "
                "and the last step is one (the tube at y 0 is grasped)",
            ),
        },
        suite_xfail={
            "test_acrylic_in_water_reproduces_table_i[klampt]": _xfail(
                "breakaway 0.021 (Table I 0.34), sliding 0.150 (0.20)",
                "the 7 g pad's mesh-mesh contact set flickers and its speed rings past the "
                "1 mm/s slip threshold at F_t = 0.02 N",
            ),
            **{
                f"test_every_table_i_cell[klampt-{cell}]": _xfail(
                    f"breakaway {b}, set μ_s {mu}",
                    "the 7 g pad rings past the 1 mm/s slip threshold at F_t = 0.02 N "
                    "(flickering mesh-mesh contacts)",
                )
                for cell, b, mu in (
                    ("acrylic-air", 0.024, 0.51),
                    ("acrylic-water", 0.021, 0.34),
                    ("acrylic-suction", 0.024, 0.40),
                    ("sandpaper-air", 0.024, 0.85),
                    ("sandpaper-water", 0.024, 0.76),
                    ("sandpaper-suction", 0.024, 1.16),
                )
            },
            "test_below_the_critical_angle_the_pinch_holds_at_full_squeeze[klampt]": _xfail(
                "ejected at F_a = 1.288 N; eq. 7 holds to 5.5 N at 8 deg, μ 0.20",
                "the pads' mesh-mesh contacts creep below μ",
            ),
            "test_with_suction_25_deg_holds_up_to_eq_7[klampt-pads]": _xfail(
                "ejected during the initial 1 N hold; eq. 7: 1.168 N",
                "the pads' mesh-mesh contacts creep below μ",
            ),
            "test_with_suction_25_deg_holds_up_to_eq_7[klampt-ground]": _xfail(
                "ejected at F_a = 1.832 N; eq. 7: 2.368 N",
                "the pads' mesh-mesh contacts creep below μ",
            ),
        },
    ),
}


def entry(engine: str) -> EngineExpectations:
    """The engine's entry; a registered engine without one is named with the fix."""
    if engine not in EXPECTATIONS:
        raise KeyError(f"engine {engine!r} is in ENGINES but has no entry in {__name__}.py")
    return EXPECTATIONS[engine]


def tolerance(engine: str, key: str) -> float:
    """The engine's value for a tolerance: its own override, else the contract's default."""
    return entry(engine).tolerances.get(key, DEFAULT_TOLERANCES[key]).value


def engine_params(check: str, solver_variants: bool = False) -> list:
    """One `pytest.param` per engine, strict-xfail where the engine's entry names `check`.

    With `solver_variants`, params are (engine, solver overrides): the defaults (None) and then
    every variant the engine's entry lists, with ids like `mujoco-pyramidal`.
    """
    params = []
    for engine in ENGINES:
        reason = entry(engine).xfail.get(check)
        marks = pytest.mark.xfail(strict=True, reason=reason) if reason else ()
        if not solver_variants:
            params.append(pytest.param(engine, marks=marks, id=engine))
            continue
        params.append(pytest.param(engine, None, marks=marks, id=engine))
        for name, solver in entry(engine).solver_variants.items():
            params.append(pytest.param(engine, solver, marks=marks, id=f"{engine}-{name}"))
    return params


def over_engines(test):
    """Parametrise a contract test over `ENGINES` (argument `engine`), with its known failures."""
    return pytest.mark.parametrize("engine", engine_params(test.__name__))(test)


def over_engines_and_solver_variants(test):
    """Parametrise over (`engine`, `solver`): each engine's defaults and its listed variants."""
    params = engine_params(test.__name__, solver_variants=True)
    return pytest.mark.parametrize("engine,solver", params)(test)
