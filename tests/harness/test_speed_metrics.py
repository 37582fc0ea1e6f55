"""Fingertip speed metrics: the empty hand's peak (the claim) and the grid's spread."""

from __future__ import annotations

import pandas as pd
import pytest

from suctionbench.harness.scoring.metrics import experiment_metrics


def test_claimed_speed_is_the_empty_hands_and_the_grid_reports_p95_and_max():
    speeds = [0.43, 0.43, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.3]
    outcomes = ["missed", "missed"] + ["power_grasp"] * 4 + ["pushed_away"] * 4
    df = pd.DataFrame(
        {
            "engine": "mujoco",
            "condition": "drag",
            "x_m": [0.02 * i for i in range(10)],
            "y_m": 0.0,
            "outcome": outcomes,
            "success": [o == "power_grasp" for o in outcomes],
            "peak_fingertip_speed_ms": speeds,
        }
    )
    m = experiment_metrics("pvc_tube_grid", df, {"grid_step_m": 0.02})["mujoco"]
    assert m["max_fingertip_speed_ms"] == pytest.approx(0.43)
    assert m["fingertip_speed_max_ms"] == pytest.approx(1.3)
    assert m["fingertip_speed_p95_ms"] == pytest.approx(1.21)
