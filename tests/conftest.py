"""Known failures of engine-parametrised tests outside the contract suite, as strict xfails.

The data is each engine's `suite_xfail` in `tests/adapters/engine_expectations.py` (test id ->
the measured number and the physical reason); the contract suite marks its own tests there.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

_ADAPTER_TESTS = str(Path(__file__).parent / "adapters")


def _suite_xfails() -> dict[str, str]:
    if _ADAPTER_TESTS not in sys.path:  # where the contract tests import it from, too
        sys.path.insert(0, _ADAPTER_TESTS)
    from engine_expectations import EXPECTATIONS

    return {
        test_id: reason
        for entry in EXPECTATIONS.values()
        for test_id, reason in entry.suite_xfail.items()
    }


def pytest_collection_modifyitems(config, items):
    by_id = _suite_xfails()
    for item in items:
        reason = by_id.get(item.name)
        if reason is not None:
            item.add_marker(pytest.mark.xfail(strict=True, reason=reason))
