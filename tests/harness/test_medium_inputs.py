"""The medium an experiment states reaches the water forces, and every row records it."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import yaml

from suctionbench.harness.model.scene import BodyState
from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.runs.experiments import expand
from suctionbench.harness.runs.schema import load_experiment
from suctionbench.harness.trials.acquisition import prepare
from suctionbench.harness.trials.records import record_columns


def _record(tmp_path, medium: dict):
    data = yaml.safe_load((EXPERIMENTS_DIR / "pvc_tube_grid.yaml").read_text())
    data["medium"] = medium
    path = tmp_path / "pvc.yaml"
    path.write_text(yaml.safe_dump(data))
    records = expand(load_experiment(path, "ci"), engines=["mujoco"])
    return next(r for r in records if r.condition == "drag")


def _peak_drag(record, speed_ms: float) -> float:
    adapter, hooks = prepare(record)
    state = adapter.body_state("object")
    moving = BodyState(
        state.position_m, state.quat_wxyz, np.array([speed_ms, 0.0, 0.0]), np.zeros(3)
    )
    adapter.set_body_state("object", moving)
    hooks(0.0)
    return hooks.peak_drag_n


def test_drag_coefficient_3_gives_3_over_1p17_times_the_drag(tmp_path):
    plain = _record(tmp_path, {"drag_coefficient": 1.17})
    rough = _record(tmp_path, {"drag_coefficient": 3.0})
    assert record_columns(rough)["drag_coefficient"] == 3.0
    assert record_columns(rough)["density_kgm3"] == 1000.0
    f_plain, f_rough = _peak_drag(plain, 0.3), _peak_drag(rough, 0.3)
    # eq. (1) broadside on the 48 mm x 100 mm tube
    assert f_plain == pytest.approx(0.5 * 1000.0 * 0.3**2 * 1.17 * 0.048 * 0.1, rel=1e-9)
    assert f_rough / f_plain == pytest.approx(3.0 / 1.17, rel=1e-12)


def test_density_reaches_drag_and_suction(tmp_path):
    sea = _record(tmp_path, {"density_kgm3": 1025.0})
    fresh = _record(tmp_path, {"density_kgm3": 1000.0})
    assert _peak_drag(sea, 0.3) / _peak_drag(fresh, 0.3) == pytest.approx(1.025, rel=1e-12)
    suction = replace(sea, condition="drag_suction")
    assert suction.suction_model().density_kgm3 == 1025.0
