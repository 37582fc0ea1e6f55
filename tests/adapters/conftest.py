"""Fixtures shared by the adapter tests (contract and per-engine)."""

from __future__ import annotations

import pytest

from suctionbench.harness.model.hand_model import hand_spec


@pytest.fixture(scope="session")
def hand():
    """The RSRX hand compiled from its xacro (cached)."""
    return hand_spec()
