"""The CI baseline's tolerances hold another machine's numbers.

`results/baselines/other_machines/ci-intel-xeon.json` holds the CI metrics an Intel Xeon
runner produced with the same engine versions and the same trials (the fixture pinch, whose
sweep changed since, left out). Its acquisition experiments ran with the starts inside the open
hand stepped as trials, which the harness no longer does (`starts_inside_hand`): their areas,
gains and Reynolds numbers are another model's, so only the other experiments are compared
(suction curve, hand pinch, pinch map, friction table). The baseline's tolerances (its
resolutions, and the spread of runs 1 µm apart on the accepting machine, never these numbers)
must hold all of them.
"""

from __future__ import annotations

import json

from suctionbench.harness.paths import BASELINES_DIR
from suctionbench.harness.scoring.baseline import _decode, metric_row

OTHER = BASELINES_DIR / "other_machines" / "ci-intel-xeon.json"
STEPPED_STARTS_INSIDE_THE_HAND = ("pvc_tube_grid", "mass_sweep", "pump_sweep", "tilt_5deg")
"""The other machine's experiments that ran starts the harness now records as
`starts_inside_hand` without stepping them."""


def _compared():
    baseline = json.loads((BASELINES_DIR / "ci.json").read_text(encoding="utf-8"))
    other = json.loads(OTHER.read_text(encoding="utf-8"))
    rows = []
    for experiment, per_engine in other["metrics"].items():
        if experiment in STEPPED_STARTS_INSIDE_THE_HAND:
            continue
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
    readme = " ".join((BASELINES_DIR / "README.md").read_text(encoding="utf-8").split())
    assert f"all {len(rows)} of those values are within the baseline's tolerances" in readme
    assert len(rows) > 100
    failing = [
        f"{r.experiment}.{r.metric}@{r.engine}: {r.simulated} vs {r.published}"
        for r in rows
        if r.verdict != "pass"
    ]
    assert failing == []
