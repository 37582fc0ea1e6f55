"""The published claims file (results/published/stuart2019.yaml) and claim scoring."""

from __future__ import annotations

import copy
import math
import re
from pathlib import Path

import pytest
import yaml
from pydantic import ValidationError

from suctionbench.harness.scoring.claims import (
    DEFAULT_PATH,
    EXPERIMENTS,
    METRICS,
    Claim,
    PublishedResults,
    Verdict,
    evaluate_claim,
    load_published,
)

PAPER_TEXT = Path(__file__).resolve().parents[2] / "shared/seed/000_7111cae8f6fea67c.txt"

# Table I: (material, medium, state) -> (mean, std in % of the mean).
TABLE_I = {
    ("acrylic", "air", "static"): (0.51, 3.9),
    ("acrylic", "air", "dynamic"): (0.21, 4.7),
    ("sandpaper", "air", "static"): (0.85, 6.0),
    ("sandpaper", "air", "dynamic"): (0.56, 6.0),
    ("acrylic", "water", "static"): (0.34, 5.8),
    ("acrylic", "water", "dynamic"): (0.20, 5.9),
    ("sandpaper", "water", "static"): (0.76, 4.3),
    ("sandpaper", "water", "dynamic"): (0.58, 1.5),
    ("acrylic", "suction", "static"): (0.40, 8.1),
    ("acrylic", "suction", "dynamic"): (0.23, 4.2),
    ("sandpaper", "suction", "static"): (1.16, 14.9),
    ("sandpaper", "suction", "dynamic"): (0.93, 19.9),
}


@pytest.fixture(scope="module")
def published() -> PublishedResults:
    return load_published()


def _claim(**overrides: object) -> Claim:
    """A valid value claim with some fields overridden (None removes a field)."""
    data: dict[str, object] = {
        "id": "pvc_tube_grid.test",
        "experiment": "pvc_tube_grid",
        "metric": "suction_gain_pct",
        "source": "Sec. IV-A",
        "quote": "Suction increases the grasp region area by 34%.",
        "kind": "value",
        "value": 34.0,
        "unit": "%",
        "tolerance": 20.0,
        "tolerance_reason": "grid",
        "evidence": "model_input",
        "required": True,
        "ci": True,
        "calibrated": False,
    }
    data.update(overrides)
    return Claim.model_validate({k: v for k, v in data.items() if v is not None})


def _value_fields_off() -> dict[str, object]:
    return {"value": None, "tolerance": None, "tolerance_reason": None}


# ----------------------------------------------------------------------------- the shipped file


def test_default_path_is_the_repository_file() -> None:
    assert DEFAULT_PATH == Path(__file__).resolve().parents[1] / (
        "results/published/stuart2019.yaml"
    )
    assert DEFAULT_PATH.is_file()


def test_shipped_file_loads_and_validates(published: PublishedResults) -> None:
    assert published.schema_version == 1
    assert published.paper.doi == "10.1109/TRO.2018.2880094"
    assert published.paper.year == 2019
    assert len(published.claims) > 40
    assert load_published(DEFAULT_PATH) == published
    assert load_published(str(DEFAULT_PATH)) == published


def test_ids_are_unique(published: PublishedResults) -> None:
    ids = [c.id for c in published.claims]
    assert len(ids) == len(set(ids))


def test_every_experiment_has_claims(published: PublishedResults) -> None:
    for name in EXPERIMENTS:
        assert published.for_experiment(name), name


def test_table_i_entries(published: PublishedResults) -> None:
    for (material, medium, state), (mean, pct) in TABLE_I.items():
        claim = published.by_id(f"friction_table.{material}.{medium}.{state}")
        assert claim.experiment == "friction_table"
        assert claim.metric == f"mu_{state}"
        assert claim.condition == {"material": material, "medium": medium}
        assert claim.kind == "value"
        assert claim.source == "Table I"
        assert claim.value == pytest.approx(mean, rel=1e-12)
        # Engine fidelity (issue 10): the harness sets Table I's μ and measures it back, so the
        # tolerance is engine physics, 5 % of the set μ, not twice Table I's scatter (pct).
        assert claim.evidence == "engine_fidelity"
        assert claim.tolerance == pytest.approx(0.05 * mean, rel=1e-9)
        assert pct > 0.0 and "scatter" in (claim.tolerance_reason or "")
    table_claims = [c for c in published.for_experiment("friction_table") if c.metric[:3] == "mu_"]
    assert len(table_claims) == 12


def test_suction_increase_claims_match_the_text(published: PublishedResults) -> None:
    quoted = {
        ("sandpaper", "static"): 53.0,
        ("sandpaper", "dynamic"): 60.0,
        ("acrylic", "static"): 17.0,
        ("acrylic", "dynamic"): 15.0,
    }
    for (material, state), pct in quoted.items():
        claim = published.by_id(f"friction_table.suction_increase_pct.{material}.{state}")
        assert claim.metric == "suction_increase_pct"
        assert claim.value == pct
        assert claim.condition == {"material": material, "state": state}
        # The quoted increase agrees with Table I's means to within the text's rounding.
        suction, water = (
            TABLE_I[(material, "suction", state)][0],
            TABLE_I[(material, "water", state)][0],
        )
        assert 100.0 * (suction / water - 1.0) == pytest.approx(pct, abs=1.0)


def test_exactly_the_pvc_suction_gain_is_calibrated(published: PublishedResults) -> None:
    assert [c.id for c in published.calibrated()] == ["pvc_tube_grid.suction_gain_pct"]
    claim = published.by_id("pvc_tube_grid.suction_gain_pct")
    assert claim.value == 34.0 and claim.required and claim.note


def test_transition_distance_matches_eq_6(published: PublishedResults) -> None:
    claim = published.by_id("suction_force_curve.transition_distance_m")
    q_max, f_max, rho = 2.6e-3 / 60.0, 1.2, 1000.0
    d1, d2 = math.sqrt(4.0 * 21e-6 / math.pi), 16e-3
    delta_t = math.sqrt(3.0 * rho * q_max**2 * math.log(d2 / d1) / (4.0 * math.pi * f_max))
    assert claim.value == pytest.approx(delta_t, rel=1e-3)
    assert claim.tolerance == pytest.approx(0.01 * delta_t, rel=1e-2)


def test_critical_angle_claims_are_atan_mu(published: PublishedResults) -> None:
    claims = [c for c in published.for_experiment("pinch_map") if c.metric == "critical_angle_deg"]
    assert len(claims) >= 2
    for claim in claims:
        assert claim.condition is not None
        mu = claim.condition["mu"]
        assert isinstance(mu, float)
        assert claim.value == pytest.approx(math.degrees(math.atan(mu)), abs=1e-3)
        material, medium, state = (claim.condition[k] for k in ("material", "medium", "state"))
        assert mu == TABLE_I[(material, medium, state)][0]


def test_limit_angle_range_is_between_dynamic_and_static_critical_angles(
    published: PublishedResults,
) -> None:
    claim = published.by_id("triangle_pinch.limit_angle_no_suction_deg")
    assert claim.kind == "range"
    assert claim.low == pytest.approx(math.degrees(math.atan(0.20)), abs=0.01)
    assert claim.high == pytest.approx(math.degrees(math.atan(0.34)), abs=0.01)


def test_brief_claims_present(published: PublishedResults) -> None:
    expected = {
        "suction_force_curve.engine_force_rel_error": ("engine_force_rel_error", "threshold"),
        "pvc_tube_grid.drag_gain_pct": ("drag_gain_pct", "trend"),
        "pvc_tube_grid.area_drag_suction_ge_drag": ("area_drag_suction_m2", "ordering"),
        "pvc_tube_grid.closing_time_s": ("closing_time_s", "value"),
        "mass_sweep.suction_gain_pct_at_10kg": ("suction_gain_pct_at_10kg", "value"),
        "pump_sweep.most_sensitive_mass_kg": ("most_sensitive_mass_kg", "range"),
        "tilt_5deg.gain_reduced_by_tilt": ("suction_gain_pct_tilted", "ordering"),
        "triangle_pinch.max_pinch_force_n": ("max_pinch_force_n", "threshold"),
        "pulloff.smooth_force_n": ("smooth_force_n", "value"),
    }
    for claim_id, (metric, kind) in expected.items():
        claim = published.by_id(claim_id)
        assert (claim.metric, claim.kind) == (metric, kind), claim_id
    assert all(not c.required for c in published.for_experiment("pulloff"))


def test_not_required_and_calibrated_claims_say_why(published: PublishedResults) -> None:
    for claim in published.claims:
        if not claim.required or claim.calibrated:
            assert claim.note, claim.id


def test_selections(published: PublishedResults) -> None:
    required = published.required()
    ci = published.for_ci()
    assert required and all(c.required for c in required)
    assert ci and all(c.ci for c in ci)
    assert len(required) < len(published.claims)
    assert len(ci) < len(published.claims)
    with pytest.raises(KeyError):
        published.by_id("no.such_claim")
    with pytest.raises(ValueError, match="unknown experiment"):
        published.for_experiment("no_such_experiment")


def test_metric_vocabulary_is_documented() -> None:
    doc = load_published.__doc__ or ""
    assert set(METRICS) == set(EXPERIMENTS)
    for experiment, names in METRICS.items():
        for name in names:
            assert re.search(rf"\b{re.escape(name)}\b", doc), (experiment, name)


@pytest.mark.skipif(not PAPER_TEXT.is_file(), reason="paper text not available")
def test_quotes_are_verbatim(published: PublishedResults) -> None:
    text = " ".join(PAPER_TEXT.read_text(encoding="utf-8").split())
    for claim in published.claims:
        position = 0
        for piece in claim.quote.split("…"):
            piece = " ".join(piece.split())
            found = text.find(piece, position)
            assert found >= 0, (claim.id, piece)
            position = found + len(piece)


# ----------------------------------------------------------------------------- evaluate_claim


def test_value_claims() -> None:
    claim = _claim()
    v = evaluate_claim(claim, 40.0)
    assert isinstance(v, Verdict)
    assert (v.verdict, v.published, v.simulated, v.error, v.tolerance) == (
        "pass",
        34.0,
        40.0,
        6.0,
        20.0,
    )
    assert (v.calibrated, v.required, v.claim_id) == (False, True, "pvc_tube_grid.test")
    v = evaluate_claim(claim, 10.0)
    assert v.verdict == "fail" and v.error == pytest.approx(-24.0)
    assert evaluate_claim(claim, 54.0).verdict == "pass"  # on the boundary
    assert evaluate_claim(_claim(value=1.2, tolerance=0.05), 1.25).verdict == "pass"
    v = evaluate_claim(claim, None)
    assert (v.verdict, v.simulated, v.error, v.published) == ("not_run", None, None, 34.0)
    v = evaluate_claim(claim, float("nan"))
    assert v.verdict == "fail" and math.isnan(v.error)
    assert evaluate_claim(claim, float("inf")).verdict == "fail"


def test_verdict_is_frozen() -> None:
    v = evaluate_claim(_claim(), 34.0)
    with pytest.raises(AttributeError):
        v.verdict = "fail"  # type: ignore[misc]


def test_threshold_claims() -> None:
    le = _claim(kind="threshold", op="<=", bound=10.0, **_value_fields_off())
    v = evaluate_claim(le, 4.0)
    assert (v.verdict, v.published, v.error) == ("pass", 10.0, 6.0)
    v = evaluate_claim(le, 12.0)
    assert (v.verdict, v.error) == ("fail", -2.0)
    assert evaluate_claim(le, 10.0).verdict == "pass"
    lt = _claim(kind="threshold", op="<", bound=10.0, **_value_fields_off())
    assert evaluate_claim(lt, 10.0).verdict == "fail"
    assert evaluate_claim(lt, 9.9).verdict == "pass"
    ge = _claim(kind="threshold", op=">=", bound=1.0, **_value_fields_off())
    v = evaluate_claim(ge, 3.0)
    assert (v.verdict, v.error) == ("pass", 2.0)
    assert evaluate_claim(ge, 0.5).verdict == "fail"
    gt = _claim(kind="threshold", op=">", bound=0.0, **_value_fields_off())
    assert evaluate_claim(gt, 0.0).verdict == "fail"
    assert evaluate_claim(gt, 1e-9).verdict == "pass"
    # A tolerance relaxes the bound: <= 5.5 with 0.3 accepts up to 5.8.
    relaxed = _claim(kind="threshold", op="<=", bound=5.5, tolerance=0.3, value=None)
    v = evaluate_claim(relaxed, 5.7)
    assert v.verdict == "pass" and v.error == pytest.approx(0.1)
    assert evaluate_claim(relaxed, 5.9).verdict == "fail"
    assert evaluate_claim(le, float("nan")).verdict == "fail"
    assert evaluate_claim(le, float("-inf")).verdict == "fail"
    assert evaluate_claim(le, None).verdict == "not_run"


def test_trend_claims() -> None:
    def trend(direction: str, tolerance: float | None = None) -> Claim:
        fields = _value_fields_off()
        if tolerance is not None:
            fields.update(tolerance=tolerance, tolerance_reason="noise")
        return _claim(kind="trend", direction=direction, **fields)

    v = evaluate_claim(trend("positive"), 5.0)
    assert (v.verdict, v.error, v.published) == ("pass", 5.0, None)
    assert evaluate_claim(trend("positive"), 0.0).verdict == "fail"
    assert evaluate_claim(trend("positive"), -1.0).verdict == "fail"
    assert evaluate_claim(trend("positive", 2.0), 1.0).verdict == "fail"  # below the noise floor
    assert evaluate_claim(trend("negative"), -0.5).verdict == "pass"
    assert evaluate_claim(trend("negative"), 0.5).verdict == "fail"
    # Monotonic: the scorer passes the worst successive step.
    assert evaluate_claim(trend("increasing"), 0.1).verdict == "pass"
    assert evaluate_claim(trend("increasing"), 0.0).verdict == "fail"
    assert evaluate_claim(trend("decreasing"), -0.1).verdict == "pass"
    assert evaluate_claim(trend("decreasing"), 0.1).verdict == "fail"
    v = evaluate_claim(trend("non_increasing", 2e-4), 1e-4)
    assert v.verdict == "pass" and v.error == pytest.approx(1e-4)
    v = evaluate_claim(trend("non_increasing", 2e-4), 3e-4)
    assert v.verdict == "fail" and v.error == pytest.approx(-1e-4)
    assert evaluate_claim(trend("non_increasing"), 0.0).verdict == "pass"
    assert evaluate_claim(trend("non_decreasing"), 0.0).verdict == "pass"
    assert evaluate_claim(trend("non_decreasing"), -0.1).verdict == "fail"
    v = evaluate_claim(trend("zero", 5.0), -3.0)
    assert v.verdict == "pass" and v.error == pytest.approx(2.0)
    assert evaluate_claim(trend("zero", 5.0), 6.0).verdict == "fail"
    assert evaluate_claim(trend("positive"), float("nan")).verdict == "fail"
    assert evaluate_claim(trend("positive"), None).verdict == "not_run"


def test_ordering_claims() -> None:
    ge = _claim(
        kind="ordering",
        metric="area_drag_suction_m2",
        op=">=",
        other_metric="area_drag_m2",
        **_value_fields_off(),
    )
    v = evaluate_claim(ge, 0.012, {"area_drag_m2": 0.010})
    assert (v.verdict, v.published, v.simulated) == ("pass", 0.010, 0.012)
    assert v.error == pytest.approx(0.002)
    v = evaluate_claim(ge, 0.008, {"area_drag_m2": 0.010})
    assert v.verdict == "fail" and v.error == pytest.approx(-0.002)
    assert evaluate_claim(ge, 0.010, {"area_drag_m2": 0.010}).verdict == "pass"
    v = evaluate_claim(ge, 0.012)
    assert (v.verdict, v.error, v.simulated) == ("not_run", None, 0.012)
    assert evaluate_claim(ge, 0.012, {"other": 1.0}).verdict == "not_run"
    assert evaluate_claim(ge, 0.012, {"area_drag_m2": None}).verdict == "not_run"
    assert evaluate_claim(ge, None, {"area_drag_m2": 0.01}).verdict == "not_run"
    assert evaluate_claim(ge, float("nan"), {"area_drag_m2": 0.01}).verdict == "fail"
    assert evaluate_claim(ge, 0.01, {"area_drag_m2": float("nan")}).verdict == "fail"
    gt = _claim(
        kind="ordering",
        metric="area_drag_suction_m2",
        op=">",
        other_metric="area_drag_m2",
        **_value_fields_off(),
    )
    assert evaluate_claim(gt, 0.01, {"area_drag_m2": 0.01}).verdict == "fail"
    le = _claim(
        kind="ordering",
        metric="area_drag_suction_m2",
        op="<=",
        other_metric="area_drag_m2",
        **_value_fields_off(),
    )
    v = evaluate_claim(le, 0.008, {"area_drag_m2": 0.010})
    assert v.verdict == "pass" and v.error == pytest.approx(0.002)
    assert evaluate_claim(le, 0.012, {"area_drag_m2": 0.010}).verdict == "fail"


def test_range_claims() -> None:
    claim = _claim(
        kind="range",
        metric="closing_time_s",
        low=0.5,
        high=2.0,
        **_value_fields_off(),
    )
    v = evaluate_claim(claim, 1.0)
    assert (v.verdict, v.published) == ("pass", None)
    assert v.error == pytest.approx(0.5)
    v = evaluate_claim(claim, 2.5)
    assert v.verdict == "fail" and v.error == pytest.approx(-0.5)
    assert evaluate_claim(claim, 0.4).verdict == "fail"
    assert evaluate_claim(claim, 0.5).verdict == "pass"
    widened = _claim(kind="range", low=0.5, high=2.0, value=None, tolerance=1.0)
    assert evaluate_claim(widened, 2.9).verdict == "pass"
    assert evaluate_claim(claim, float("nan")).verdict == "fail"


def test_shipped_claims_evaluate(published: PublishedResults) -> None:
    v = evaluate_claim(published.by_id("mass_sweep.suction_gain_pct_at_10kg"), 3.0)
    assert (v.verdict, v.error) == ("pass", 3.0)
    v = evaluate_claim(published.by_id("pvc_tube_grid.suction_gain_pct"), 34.0)
    assert v.verdict == "pass" and v.calibrated
    v = evaluate_claim(
        published.by_id("tilt_5deg.gain_reduced_by_tilt"),
        20.0,
        {"suction_gain_pct_aligned": 30.0},
    )
    assert (v.verdict, v.error) == ("pass", 10.0)
    v = evaluate_claim(published.by_id("triangle_pinch.limit_angle_no_suction_deg"), 25.0)
    assert v.verdict == "fail"


def test_non_numbers_are_rejected() -> None:
    with pytest.raises(TypeError):
        evaluate_claim(_claim(), "34")  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        evaluate_claim(_claim(), True)  # type: ignore[arg-type]


# ----------------------------------------------------------------------------- malformed claims


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        ({"tolerance": None, "tolerance_reason": None}, "needs tolerance"),
        ({"value": None}, "needs value"),
        ({"kind": "guess"}, "kind"),
        ({"colour": "red"}, "Extra inputs"),
        ({"kind": "threshold", "op": "<="}, "needs bound"),
        ({"kind": "threshold", "bound": 1.0, "op": "=="}, "op"),
        ({"kind": "trend"}, "needs direction"),
        ({"kind": "ordering", "op": ">="}, "needs other_metric"),
        ({"kind": "range", "low": 1.0}, "needs high"),
        ({"op": "<="}, "must not set op"),
        ({"id": "mass_sweep.test"}, "must start with"),
        ({"id": "pvc_tube_grid.Bad-Id"}, "id"),
        ({"metric": "no_such_metric"}, "not a pvc_tube_grid metric"),
        ({"experiment": "no_such_experiment"}, "experiment"),
        ({"tolerance_reason": None}, "tolerance_reason"),
        ({"tolerance": -1.0}, "greater than or equal"),
        ({"value": float("nan")}, "finite"),
        ({"value": "34"}, "value"),
        ({"required": "yes"}, "required"),
        ({"required": False}, "note"),
        ({"calibrated": True}, "note"),
        ({"source": "somewhere"}, "source"),
        ({"quote": "  "}, "quote"),
    ],
)
def test_malformed_claims_are_rejected(overrides: dict[str, object], message: str) -> None:
    with pytest.raises(ValidationError, match=message):
        _claim(**overrides)


def test_ordering_other_metric_must_exist_and_differ() -> None:
    base = {"kind": "ordering", "op": ">=", **_value_fields_off()}
    with pytest.raises(ValidationError, match="other_metric"):
        _claim(other_metric="no_such_metric", **base)
    with pytest.raises(ValidationError, match="differ"):
        _claim(other_metric="suction_gain_pct", **base)


def test_range_low_must_not_exceed_high() -> None:
    with pytest.raises(ValidationError, match="must not exceed"):
        _claim(kind="range", low=2.0, high=1.0, **_value_fields_off())


def _shipped_data() -> dict:
    return yaml.safe_load(DEFAULT_PATH.read_text(encoding="utf-8"))


def test_malformed_files_are_rejected(tmp_path: Path) -> None:
    data = _shipped_data()
    duplicate = copy.deepcopy(data)
    duplicate["claims"].append(copy.deepcopy(duplicate["claims"][0]))
    with pytest.raises(ValidationError, match="duplicate claim ids"):
        PublishedResults.model_validate(duplicate)

    wrong_version = copy.deepcopy(data)
    wrong_version["schema_version"] = 2
    with pytest.raises(ValidationError, match="schema_version"):
        PublishedResults.model_validate(wrong_version)

    unknown_top = copy.deepcopy(data)
    unknown_top["extra"] = 1
    with pytest.raises(ValidationError, match="Extra inputs"):
        PublishedResults.model_validate(unknown_top)

    no_tolerance = copy.deepcopy(data)
    entry = next(c for c in no_tolerance["claims"] if c["kind"] == "value")
    del entry["tolerance"]
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(no_tolerance, allow_unicode=True), encoding="utf-8")
    with pytest.raises(ValidationError, match="needs tolerance"):
        load_published(path)

    with pytest.raises(FileNotFoundError):
        load_published(tmp_path / "missing.yaml")
