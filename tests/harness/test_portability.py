"""The CI baseline's tolerances hold another machine's numbers.

`results/baselines/other_machines/ci-intel-xeon.json` holds the CI metrics an Intel Xeon
runner produced with the same engine versions and the same trials (the fixture pinch, whose
sweep changed since, left out). With 1 % tolerances eight of them fail against the baseline
accepted on an AMD EPYC (DART's PVC drag and suction gains, its 1 kg pump-sweep gains,
PyBullet's fingertip speeds). The baseline's tolerances (its resolutions, and the spread of
runs 1 µm apart on the accepting machine, never these numbers) must hold all of them.
"""

from __future__ import annotations

import json

import pytest

from suctionbench.harness.paths import BASELINES_DIR
from suctionbench.harness.scoring.baseline import _decode, metric_row

OTHER = BASELINES_DIR / "other_machines" / "ci-intel-xeon.json"


def _compared():
    baseline = json.loads((BASELINES_DIR / "ci.json").read_text(encoding="utf-8"))
    other = json.loads(OTHER.read_text(encoding="utf-8"))
    rows = []
    for experiment, per_engine in other["metrics"].items():
        for engine, values in per_engine.items():
            accepted = baseline["metrics"].get(experiment, {}).get(engine, {})
            for metric, raw in values.items():
                if metric in accepted:
                    rows.append(metric_row(baseline, experiment, engine, metric, _decode(raw)))
    return baseline, other, rows


def test_the_other_machine_ran_the_same_engine_versions():
    baseline, other, _ = _compared()
    assert other["engine_versions"] == baseline["engine_versions"]


def test_the_baseline_was_accepted_with_a_sensitivity_ensemble():
    baseline, _, _ = _compared()
    assert baseline["sensitivity"]["runs"] >= 4


def test_every_metric_of_another_machine_is_within_the_baselines_tolerance():
    _, _, rows = _compared()
    assert len(rows) > 200
    failing = [
        f"{r.experiment}.{r.metric}@{r.engine}: {r.simulated} vs {r.published}"
        for r in rows
        if r.verdict != "pass"
    ]
    assert failing == []


@pytest.mark.parametrize(
    "experiment, engine, metric",
    [
        ("pvc_tube_grid", "dart", "drag_gain_pct"),
        ("pump_sweep", "dart", "suction_gain_pct_vs_pump_scale@1"),
        ("pvc_tube_grid", "pybullet", "fingertip_speed_max_ms"),
        ("pvc_tube_grid", "pybullet", "fingertip_speed_p95_ms"),
    ],
)
def test_a_row_that_fails_at_one_percent_passes_within_its_resolution_or_spread(
    experiment, engine, metric
):
    baseline, other, _ = _compared()
    raw = _decode(other["metrics"][experiment][engine][metric])
    one_percent = {k: v for k, v in baseline.items() if k not in ("sensitivity", "resolutions")}
    assert metric_row(one_percent, experiment, engine, metric, raw).verdict == "fail"
    row = metric_row(baseline, experiment, engine, metric, raw)
    assert row.verdict == "pass"
    assert "largest deviation" in row.note or "what the sampling resolves" in row.note
