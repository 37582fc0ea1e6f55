"""PyBullet-only checks: the import banner and the per-body μ solved for Bullet's product rule.

These tests check what only PyBullet has: the module prints "pybullet build time: ..." on
stderr when imported (once in every sweep worker), which the adapter hides; and Bullet
multiplies two per-body friction values, so the adapter solves per-body values whose products
are the pairs' μ (`pair_friction` reads them back) and refuses a table no product can give.
Everything every engine must do is in the contract suite (`test_contract*.py`).
"""

from __future__ import annotations

import subprocess
import sys

import pytest
from adapter_scenes import built, cylinder, plate

from suctionbench.harness.model.geometry import make_body
from suctionbench.harness.model.scene import PairFriction, Scene

pytest.importorskip("pybullet")


def _stderr_of_import(module: str) -> str:
    run = subprocess.run(
        [sys.executable, "-c", f"import {module}"], capture_output=True, text=True, check=True
    )
    return run.stderr


def test_importing_the_adapter_hides_the_build_time_banner():
    assert "pybullet build time" in _stderr_of_import("pybullet")  # the banner is real
    assert _stderr_of_import("suctionbench.adapters.pybullet") == ""


def test_pair_friction_is_exact_under_product_rule(hand):
    wall = plate(half_extents_m=(0.2, 0.01, 0.2), position_m=(0.0, -0.1, 0.0))
    friction = (PairFriction("hand", "object", 0.8), PairFriction("object", "plate", 0.3))
    adapter = built("pybullet", Scene(bodies=(cylinder(), wall), hand=hand, friction=friction))
    assert adapter.pair_friction("hand", "object") == pytest.approx(0.8, rel=1e-12)
    assert adapter.pair_friction("object", "plate") == pytest.approx(0.3, rel=1e-12)
    assert adapter.pair_friction("hand", "plate") == pytest.approx(1.0, rel=1e-12)
    adapter.set_pair_friction("object", "hand", 0.55)  # static -> dynamic on slip
    assert adapter.pair_friction("hand", "object") == pytest.approx(0.55, rel=1e-12)
    assert adapter.pair_friction("object", "plate") == pytest.approx(0.3, rel=1e-12)
    with pytest.raises(ValueError, match="unknown friction partner"):
        adapter.set_pair_friction("hand", "table", 0.5)
    # Four partners whose table no per-body values can multiply out to: refused, named.
    pad = make_body(
        "pad",
        "box",
        {"half_extents_m": (0.01, 0.01, 0.01)},
        0.1,
        position_m=(0.2, 0.2, 0.0),
        fixed=True,
    )
    table = friction + (PairFriction("object", "pad", 0.6),)
    with pytest.raises(ValueError, match="multiplies per-body friction"):
        adapter.build(Scene(bodies=(cylinder(), wall, pad), hand=hand, friction=table))
    # Hand + one body: partner 1.0, the body carries the pair μ exactly.
    adapter.build(Scene(bodies=(cylinder(),), hand=hand, friction=friction[:1]))
    assert adapter.pair_friction("hand", "object") == 0.8
