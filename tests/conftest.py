"""Engine expectations (`tests/adapters/test_contract.py: ENGINE_EXPECTATIONS`) as test marks.

A test whose id is listed for its engine gets a strict xfail with the measured number and the
physical reason; one table for the whole suite, wherever the engine-parametrised test lives.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

_CONTRACT = Path(__file__).parent / "adapters" / "test_contract.py"


def _expectations() -> dict[str, dict[str, dict]]:
    spec = importlib.util.spec_from_file_location("_contract_expectations", _CONTRACT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.ENGINE_EXPECTATIONS


def pytest_collection_modifyitems(config, items):
    by_id = {
        test_id: entry for entries in _expectations().values() for test_id, entry in entries.items()
    }
    for item in items:
        entry = by_id.get(item.name)
        if entry is not None and "xfail" in entry:
            item.add_marker(pytest.mark.xfail(strict=True, reason=entry["xfail"]))
