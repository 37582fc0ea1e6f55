"""Kinds of evidence, strict comparisons and the CI gate of the published claims (issue 10)."""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import pytest
from pydantic import ValidationError

from suctionbench.harness.paths import BASELINES_DIR
from suctionbench.harness.scoring.claims import (
    EVIDENCE,
    RESOLUTION_MARK,
    Claim,
    PublishedResults,
    load_published,
)
from suctionbench.harness.scoring.metrics.acquisition import ACQUISITION_EXPERIMENTS

CI_BASELINE = BASELINES_DIR / "ci.json"

# The ci flags switched off in the commits where the claims failed (git log -p of the claims
# file: 1ddb681 and c4e91d4), which issue 10 restores.
SWITCHED_OFF_WHEN_FAILING = (
    "pvc_tube_grid.suction_gain_pct",
    "mass_sweep.min_suction_gain_pct_below_1kg",
    "pump_sweep.suction_gain_vs_pump_scale",
    "tilt_5deg.suction_gain_pct_aligned",
    "mass_sweep.suction_gain_pct_at_10kg",
)


@pytest.fixture(scope="module")
def published() -> PublishedResults:
    return load_published()


def _paper_claim(**overrides: object) -> Claim:
    data: dict[str, object] = {
        "id": "pvc_tube_grid.test",
        "experiment": "pvc_tube_grid",
        "metric": "area_drag_suction_m2",
        "source": "Sec. IV-A",
        "quote": "Drag enlarges the grasp region.",
        "kind": "ordering",
        "op": ">",
        "other_metric": "area_drag_m2",
        "unit": "m^2",
        "evidence": "paper_result",
        "control": "suction_off",
        "control_reason": "Suction off gives equal areas, which the strict ordering fails.",
        "required": True,
        "ci": True,
        "calibrated": False,
    }
    data.update(overrides)
    return Claim.model_validate({k: v for k, v in data.items() if v is not None})


# ----------------------------------------------------------------------------- the shipped file


def test_every_claim_has_a_kind_of_evidence(published: PublishedResults) -> None:
    assert EVIDENCE == ("paper_result", "model_input", "engine_fidelity")
    for claim in published.claims:
        assert claim.evidence in EVIDENCE, claim.id
    assert sum(len(published.of_evidence(e)) for e in EVIDENCE) == len(published.claims)
    with pytest.raises(ValueError, match="unknown evidence"):
        published.of_evidence("hearsay")


def test_readbacks_are_not_paper_results(published: PublishedResults) -> None:
    # Numbers the harness takes from the paper, and engines honouring them, are not findings.
    inputs = ("suction_force_curve", "pinch_map")
    for claim in published.claims:
        if claim.experiment in inputs and claim.id != "suction_force_curve.engine_force_rel_error":
            assert claim.evidence == "model_input", claim.id
        if claim.experiment == "friction_table":
            assert claim.evidence == "engine_fidelity", claim.id
    assert published.by_id("suction_force_curve.engine_force_rel_error").evidence == (
        "engine_fidelity"
    )
    assert published.by_id("pvc_tube_grid.closing_time_s").evidence == "model_input"
    assert published.by_id("triangle_pinch.max_pinch_force_n").evidence == "model_input"
    for claim in published.for_experiment("triangle_pinch"):
        assert claim.evidence != "paper_result", claim.id  # the fixture pinch, not the hand
    for name in ACQUISITION_EXPERIMENTS:
        for claim in published.for_experiment(name):
            if claim.metric not in (
                "closing_time_s",
                "max_fingertip_speed_ms",
                "max_object_reynolds",
            ):
                assert claim.evidence == "paper_result", claim.id
    # The hand pinch's no-suction limit is atan of the mu the harness sets, and its maximum
    # squeeze is bounded by the motor cap sized on 5.5 N: neither is a finding.
    assert published.by_id("triangle_pinch_hand.limit_angle_no_suction_deg").evidence == (
        "engine_fidelity"
    )
    assert published.by_id("triangle_pinch_hand.max_pinch_force_n").evidence == "model_input"


def test_every_paper_result_names_a_control_it_must_fail_under(published) -> None:
    for claim in published.of_evidence("paper_result"):
        assert claim.control is not None and claim.control_reason, claim.id
    with pytest.raises(ValidationError, match="needs a control"):
        _paper_claim(control=None)
    with pytest.raises(ValidationError, match="control is for a paper_result only"):
        _paper_claim(evidence="model_input")


def test_engine_fidelity_tolerances_state_their_engine_physics(
    published: PublishedResults,
) -> None:
    for claim in published.of_evidence("engine_fidelity"):
        assert claim.tolerance_reason, claim.id
        assert "2 × std" not in claim.tolerance_reason, claim.id  # not the paper's scatter


def test_increase_claims_are_strict(published: PublishedResults) -> None:
    gain = published.by_id("pvc_tube_grid.area_drag_suction_ge_drag")
    assert (gain.kind, gain.op) == ("ordering", ">")
    assert published.by_id("tilt_5deg.gain_reduced_by_tilt").op == "<"


def test_flags_switched_off_when_failing_are_restored(published: PublishedResults) -> None:
    for claim_id in SWITCHED_OFF_WHEN_FAILING:
        claim = published.by_id(claim_id)
        assert claim.ci and claim.required, claim_id
        assert claim.note and "Scored in CI" in claim.note, claim_id


def ci_gate_problems(published: PublishedResults, ci_baseline: Mapping[str, Any]) -> list[str]:
    """Why the CI gate does not decide every acquisition paper result ([] when it does).

    A ``paper_result`` claim of an acquisition experiment is ``ci: true``, or its note gives the
    resolution argument (`RESOLUTION_MARK`) and ``ci_decided_by`` names the claims that decide
    its effect in CI instead. Those must be ``ci``, ``required`` paper results whose metrics
    (and ordering's other metric) the accepted CI run measured in every engine of their
    experiment: a CI measurement that can decide it.
    """
    problems: list[str] = []
    measured = ci_baseline.get("metrics", {})
    for name in ACQUISITION_EXPERIMENTS:
        for claim in published.for_experiment(name):
            if claim.evidence != "paper_result" or claim.ci:
                continue
            if not claim.note or RESOLUTION_MARK not in claim.note:
                problems.append(f"{claim.id}: ci false without a resolution argument")
                continue
            if not claim.ci_decided_by:
                problems.append(f"{claim.id}: resolution argument names no deciding CI claim")
                continue
            for other_id in claim.ci_decided_by:
                other = published.by_id(other_id)
                if not (other.ci and other.required and other.evidence == "paper_result"):
                    problems.append(f"{claim.id}: {other_id} is not a required CI paper result")
                    continue
                per_engine = measured.get(other.experiment, {})
                if not per_engine:
                    problems.append(f"{claim.id}: CI does not run {other.experiment}")
                for engine, values in per_engine.items():
                    for metric in (other.metric, other.other_metric):
                        if metric is not None and values.get(metric) is None:
                            problems.append(
                                f"{claim.id}: {other_id} needs {metric}, which the CI run "
                                f"did not measure in {engine}"
                            )
    return problems


def test_every_acquisition_paper_result_is_decided_in_ci(published: PublishedResults) -> None:
    baseline = json.loads(CI_BASELINE.read_text(encoding="utf-8"))
    assert ci_gate_problems(published, baseline) == []


def _with_claims(published: PublishedResults, *changed: Claim) -> PublishedResults:
    by_id = {c.id: c for c in changed}
    claims = [by_id.pop(c.id, c) for c in published.claims] + list(by_id.values())
    return PublishedResults(schema_version=1, paper=published.paper, claims=claims)


def test_the_ci_gate_check_rejects_an_unbacked_resolution_argument(
    published: PublishedResults,
) -> None:
    # The ray claims are the measurement that decides the region gain in CI (issue 10.3).
    gain = published.by_id("pvc_tube_grid.suction_gain_pct")
    ray = published.by_id("pvc_tube_grid.ray_12deg_suction_reach")
    ray_metrics = {"ray_reach_drag_suction_12deg_m": 0.12, "ray_reach_drag_12deg_m": 0.08}
    measured = {"metrics": {"pvc_tube_grid": {"mujoco": ray_metrics, "dart": ray_metrics}}}

    def off(claim: Claim, **extra: object) -> Claim:
        return Claim.model_validate({**claim.model_dump(exclude_none=True), **extra})

    silent = off(gain, ci=False)
    assert (
        "ci false without a resolution argument"
        in ci_gate_problems(_with_claims(published, silent), measured)[0]
    )
    argued = off(
        gain,
        ci=False,
        note=f"{RESOLUTION_MARK} the CI grid is too coarse; the 12 deg ray decides it.",
        ci_decided_by=[ray.id],
    )
    required_ray = off(ray, required=True)
    backed = _with_claims(published, argued, required_ray)
    assert [p for p in ci_gate_problems(backed, measured) if p.startswith(gain.id)] == []
    unmeasured = {"metrics": {"pvc_tube_grid": {"mujoco": {"ray_reach_drag_12deg_m": 0.08}}}}
    problems = ci_gate_problems(backed, unmeasured)
    assert any("ray_reach_drag_suction_12deg_m" in p for p in problems)
    optional_ray = _with_claims(published, argued, off(ray, required=False))
    assert any(
        "not a required CI paper result" in p for p in ci_gate_problems(optional_ray, measured)
    )


# ----------------------------------------------------------------------------- the validator


def test_a_paper_result_with_ge_semantics_for_enlarges_is_rejected() -> None:
    with pytest.raises(ValidationError, match="must compare strictly"):
        _paper_claim(op=">=")
    with pytest.raises(ValidationError, match="must compare strictly"):
        _paper_claim(
            quote="Suction increases the grasp region area by 34%.",
            metric="suction_gain_pct",
            kind="trend",
            direction="non_decreasing",
            op=None,
            other_metric=None,
            unit="%",
        )
    with pytest.raises(ValidationError, match="must compare strictly"):
        _paper_claim(
            metric="suction_gain_pct", kind="threshold", op=">=", bound=0.0, other_metric=None
        )
    assert _paper_claim().op == ">"
    assert (
        _paper_claim(
            metric="suction_gain_pct", kind="threshold", op=">=", bound=10.0, other_metric=None
        ).bound
        == 10.0
    )  # a positive bound already excludes no change
    fidelity = {"evidence": "engine_fidelity", "tolerance_reason": "solver"}
    fidelity |= {"control": None, "control_reason": None}
    assert _paper_claim(op=">=", **fidelity).op == ">="
    assert _paper_claim(op=">=", quote="Two rays were chosen.").op == ">="  # no such word


def test_a_non_strict_reason_says_what_the_word_is_said_of() -> None:
    claim = _paper_claim(
        op=">=", non_strict_reason="'enlarges' is said of the swept variable, not the area"
    )
    assert claim.op == ">="
    with pytest.raises(ValidationError, match="only for a non-strict"):
        _paper_claim(non_strict_reason="not needed")


def test_engine_fidelity_needs_a_tolerance_reason() -> None:
    with pytest.raises(ValidationError, match="engine physics"):
        _paper_claim(evidence="engine_fidelity")
    with pytest.raises(ValidationError, match="evidence"):
        _paper_claim(evidence="hearsay")
    with pytest.raises(ValidationError, match="evidence"):
        _paper_claim(evidence=None)


def test_ci_decided_by_needs_ci_false_and_an_argument(published: PublishedResults) -> None:
    with pytest.raises(ValidationError, match="ci: false"):
        _paper_claim(ci_decided_by=["pvc_tube_grid.ray_12deg_suction_reach"])
    with pytest.raises(ValidationError, match="argument"):
        _paper_claim(ci=False, ci_decided_by=["pvc_tube_grid.ray_12deg_suction_reach"])
    data = published.model_dump(exclude_none=True)
    data["claims"].append(
        _paper_claim(
            ci=False,
            note=f"{RESOLUTION_MARK} decided by a claim that does not exist.",
            ci_decided_by=["pvc_tube_grid.no_such_claim"],
        ).model_dump(exclude_none=True)
    )
    with pytest.raises(ValidationError, match="names no claim"):
        PublishedResults.model_validate(data)


def test_shipped_file_round_trips(published: PublishedResults, tmp_path: Path) -> None:
    data = published.model_dump(exclude_none=True)
    assert PublishedResults.model_validate(data) == published
