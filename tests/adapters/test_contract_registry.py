"""The contract for what an adapter says about itself, and the expectations data that drive it.

Every engine in `ENGINES` is an `EngineAdapter` under its own name, refuses unknown or invalid
solver settings, merges overrides and reports the pinned engine version; its entry in
`engine_expectations.py` holds that engine's settings data. Those entries are checked here too.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest
from adapter_scenes import cylinder
from engine_expectations import DEFAULT_TOLERANCES, EXPECTATIONS, entry, over_engines

from suctionbench.adapters import ENGINES, make_adapter
from suctionbench.adapters.base import EngineAdapter
from suctionbench.harness.model.scene import Scene

_HERE = Path(__file__).parent


def _contract_test_names() -> set[str]:
    names = set()
    for path in _HERE.glob("test_contract*.py"):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        names |= {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
    return {n for n in names if n.startswith("test_")}


def test_every_registered_engine_has_exactly_one_expectations_entry():
    assert set(EXPECTATIONS) == set(ENGINES)


def test_expectations_name_real_tolerances_and_contract_tests_with_reasons():
    tests = _contract_test_names()
    for engine, spec in EXPECTATIONS.items():
        assert set(spec.tolerances) <= set(DEFAULT_TOLERANCES), engine
        assert set(spec.xfail) <= tests, (engine, set(spec.xfail) - tests)
        assert all("measured" in reason for reason in spec.xfail.values()), engine
        for tol in (*spec.tolerances.values(), *DEFAULT_TOLERANCES.values()):
            assert tol.why and tol.value >= 0.0, (engine, tol)


@over_engines
def test_adapter_is_an_engine_adapter_registered_under_its_name(engine):
    adapter = make_adapter(engine)
    assert type(adapter).name == engine
    adapter.build(Scene(bodies=(cylinder(),)))
    assert isinstance(adapter, EngineAdapter)


@over_engines
def test_adapter_is_an_engine_adapter_before_build(engine):
    assert isinstance(make_adapter(engine), EngineAdapter)  # every member readable, time_s too


@over_engines
def test_solver_overrides_merge_and_bad_settings_are_refused(engine):
    spec = entry(engine)
    with pytest.raises(ValueError, match=spec.unknown_solver_key_names):  # names the valid keys
        make_adapter(engine, {"no_such_setting": 3})
    if spec.invalid_solver is not None:
        bad, match = spec.invalid_solver
        with pytest.raises(ValueError, match=match):
            make_adapter(engine, bad)
    adapter = make_adapter(engine, spec.solver_override)
    expected = {**spec.solver_override, **spec.solver_untouched}
    settings = adapter.solver_settings()
    assert {k: settings[k] for k in expected} == expected  # before build, too
    adapter.build(Scene(bodies=(cylinder(),), timestep_s=2e-3))
    settings = adapter.solver_settings()
    assert {k: settings[k] for k in expected} == expected
    assert settings["timestep_s"] == 2e-3
    adapter.step()
    assert adapter.time_s == 2e-3


@over_engines
def test_engine_version_and_capabilities_are_the_pinned_engines(engine):
    adapter = make_adapter(engine)
    assert re.fullmatch(entry(engine).engine_version, adapter.engine_version())
    capabilities = adapter.capabilities()
    assert capabilities.float64_kinematics  # the kinematics contract relies on it
    for field, value in entry(engine).capabilities.items():
        assert getattr(capabilities, field) == value, field
