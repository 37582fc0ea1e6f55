"""The paper's published claims and how one simulated number is scored against one claim.

`results/published/stuart2019.yaml` lists every claim of Stuart et al. (IEEE T-RO 2019) that a
simulation experiment can check. This module holds its schema (`Claim`, `PublishedResults`),
its loader (`load_published`), the metric vocabulary each experiment's scorer must compute
(`METRICS`), and the pure scoring function `evaluate_claim`.

Each claim says what kind of evidence its verdict is (``evidence``, `EVIDENCE`):

- ``paper_result``: something the paper found that the harness reproduces by simulation
  (region gains, the mass, pump and tilt trends). Only these make the headline score.
- ``model_input``: a number the harness takes from the paper (pump, orifice, δ_t, the
  analytic pinch map, the actuator limit): a check of the harness's own inputs.
- ``engine_fidelity``: an engine honouring an input the harness sets (the measured μ against
  the set Table I μ, the applied suction against eq. 5, the fixture pinch against eq. 7). Its
  tolerance comes from engine physics, stated in ``tolerance_reason``, never from the
  paper's experimental scatter.

Where a ``paper_result`` quote says that something increases, enlarges, is larger or higher,
or reduces (`STRICT_WORDS`), the comparison must fail when nothing changes: a strict operator,
a strict trend direction, or a threshold whose bound excludes no change (``>= 10`` for a
gain). A claim whose word is said of something else (the swept variable) says so in
``non_strict_reason``.

A ``ci: false`` claim may name, in ``ci_decided_by``, the ``ci`` claims that decide its
effect at the CI profile instead, with the argument in its note (``Resolution: ...``).

Kinds of claim, and how `evaluate_claim` decides them (``s`` is the simulated value of
``claim.metric``, ``tol`` is ``claim.tolerance`` or 0):

- ``value``: pass iff ``|s - value| <= tol``. ``error = s - value``.
- ``threshold``: ``s op bound``. ``tol`` relaxes the bound (``<=``/``<``: ``bound + tol``;
  ``>=``/``>``: ``bound - tol``).
- ``trend``: ``s`` is a scalar that the scorer reduces the series to. For ``positive`` /
  ``negative`` / ``zero`` it is the quantity itself. For monotonic directions it is the
  worst successive step along the swept variable: the smallest step for ``increasing`` /
  ``non_decreasing``, the largest step for ``decreasing`` / ``non_increasing``. Strict
  directions (``increasing``, ``decreasing``, ``positive``, ``negative``) need a margin beyond
  ``tol``, which acts as a noise floor. Non-strict ones (``non_increasing``,
  ``non_decreasing``, ``zero``) allow a violation up to ``tol``.
- ``ordering``: ``s op metrics[other_metric]``. ``tol`` relaxes the comparison.
- ``range``: ``low - tol <= s <= high + tol``.

For every kind except ``value``, ``Verdict.error`` is the signed margin: positive when the
claim holds with room to spare, zero on the boundary, negative when it is violated. Strict
operators (``<``, ``>`` and the strict trend directions) need a margin > 0; the others need a
margin >= 0. Non-strict comparisons get a slack of ``1e-12 * max(1, |reference|)`` so that
floating-point rounding exactly on a boundary does not flip a verdict.
"""

from __future__ import annotations

import math
import os
import re
from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, StringConstraints, model_validator

from suctionbench.harness._text import an as _an
from suctionbench.harness.paths import PUBLISHED_PATH
from suctionbench.harness.runs.catalogue import EXPERIMENT_NAMES, ExperimentName
from suctionbench.harness.scoring.vocabulary import METRICS

__all__ = [
    "DEFAULT_PATH",
    "EVIDENCE",
    "EXPERIMENTS",
    "METRICS",
    "RESOLUTION_MARK",
    "STRICT_WORDS",
    "Claim",
    "Paper",
    "PublishedResults",
    "Verdict",
    "asserts_effect",
    "evaluate_claim",
    "load_published",
]

DEFAULT_PATH: Path = PUBLISHED_PATH

Experiment = ExperimentName
Kind = Literal["value", "threshold", "trend", "ordering", "range"]
Op = Literal["<=", ">=", "<", ">"]
Direction = Literal[
    "increasing",
    "decreasing",
    "non_increasing",
    "non_decreasing",
    "positive",
    "negative",
    "zero",
]
VerdictName = Literal["pass", "fail", "not_run"]
Evidence = Literal["paper_result", "model_input", "engine_fidelity"]
ControlName = Literal["suction_off", "suction_x10", "drag_off", "tilt_off", "mass_reversed"]

EVIDENCE: tuple[str, ...] = ("paper_result", "model_input", "engine_fidelity")
"""The kinds of evidence, in the order the report and ``check`` show their tables."""

STRICT_WORDS = re.compile(r"\b(increas\w*|enlarg\w*|larger|higher|reduc\w*)\b", re.IGNORECASE)
"""Words of a quote that make a ``paper_result`` comparison strict (no change must fail)."""

RESOLUTION_MARK = "Resolution:"
"""How a note starts the argument why the CI profile cannot decide a ``ci: false`` claim."""

EXPERIMENTS: tuple[str, ...] = EXPERIMENT_NAMES

_STRICT_OPS = frozenset({"<", ">"})
_STRICT_DIRECTIONS = frozenset({"increasing", "decreasing", "positive", "negative"})
_KIND_FIELDS: dict[str, tuple[frozenset[str], frozenset[str]]] = {
    # kind: (required fields, fields that must be absent)
    "value": (
        frozenset({"value", "tolerance"}),
        frozenset({"op", "bound", "direction", "other_metric", "low", "high"}),
    ),
    "threshold": (
        frozenset({"op", "bound"}),
        frozenset({"value", "direction", "other_metric", "low", "high"}),
    ),
    "trend": (
        frozenset({"direction"}),
        frozenset({"value", "op", "bound", "other_metric", "low", "high"}),
    ),
    "ordering": (
        frozenset({"op", "other_metric"}),
        frozenset({"value", "bound", "direction", "low", "high"}),
    ),
    "range": (
        frozenset({"low", "high"}),
        frozenset({"value", "op", "bound", "direction", "other_metric"}),
    ),
}

FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]
NonEmptyStr = Annotated[str, StringConstraints(min_length=1, strip_whitespace=True)]
ClaimId = Annotated[str, StringConstraints(pattern=r"^[a-z][a-z0-9_]*(\.[a-z0-9][a-z0-9_]*)+$")]
MetricName = Annotated[str, StringConstraints(pattern=r"^[a-z][a-z0-9_]*$")]
Source = Annotated[str, StringConstraints(pattern=r"^(Sec\.|Table|Figs?\.|Eq\.) \S")]


class Claim(BaseModel):
    """One checkable claim of the paper.

    Attributes:
        id: Unique dotted snake_case id, prefixed by the experiment name.
        experiment: The experiment whose results decide the claim.
        metric: The metric (of that experiment, see `METRICS`) the claim is about.
        source: Where in the paper, e.g. ``Sec. IV-A``, ``Table I``, ``Fig. 9``.
        quote: The sentence, verbatim (`` … `` where a figure caption interrupts it).
        kind: ``value``, ``threshold``, ``trend``, ``ordering`` or ``range``.
        value: Published value (``value`` claims).
        unit: Unit of the metric (and of value, bound, low, high and tolerance).
        tolerance: Absolute tolerance, in the metric's unit. It is required for ``value``
            claims and optional for the other kinds, where it relaxes the comparison.
        tolerance_reason: Why that tolerance (or bound). Required whenever a tolerance is given.
        op: Comparison operator (``threshold`` and ``ordering`` claims).
        bound: Bound of a ``threshold`` claim.
        direction: Direction of a ``trend`` claim.
        other_metric: The metric on the right-hand side of an ``ordering`` claim.
        low: Lower end of a ``range`` claim.
        high: Upper end of a ``range`` claim.
        condition: Which slice of the experiment's results the metric is taken on (e.g.
            ``{material: acrylic, medium: water}``). The scorer resolves it.
        evidence: ``paper_result``, ``model_input`` or ``engine_fidelity`` (module docstring).
        required: Whether ``check`` must fail when this claim fails (or is not run).
        ci: Whether the coarse CI profile scores this claim.
        calibrated: Whether the hand model's free parameters were fitted on this claim.
        note: Free text. Required for claims that are not required or are calibrated.
        non_strict_reason: Why a ``paper_result`` whose quote has a word of `STRICT_WORDS`
            compares non-strictly (the word is said of something else).
        ci_decided_by: For a ``ci: false`` claim, the ``ci`` claims that decide its effect at
            the CI profile; the note then gives the argument (`RESOLUTION_MARK`).
        control: For a ``paper_result``: the one change to the model under which the claim
            must not hold (`harness.scoring.controls`). A pass counts as evidence only when
            the claim fails under its control.
        control_reason: Why the claim must fail under that control: the physics the control
            removes or exaggerates, and so what in the simulation could make the claim fail.
    """

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)

    id: ClaimId
    experiment: Experiment
    metric: MetricName
    source: Source
    quote: NonEmptyStr
    kind: Kind
    value: FiniteFloat | None = None
    unit: NonEmptyStr | None = None
    tolerance: Annotated[FiniteFloat, Field(ge=0.0)] | None = None
    tolerance_reason: NonEmptyStr | None = None
    op: Op | None = None
    bound: FiniteFloat | None = None
    direction: Direction | None = None
    other_metric: MetricName | None = None
    low: FiniteFloat | None = None
    high: FiniteFloat | None = None
    condition: dict[str, str | float] | None = None
    evidence: Evidence
    required: bool
    ci: bool
    calibrated: bool
    note: NonEmptyStr | None = None
    non_strict_reason: NonEmptyStr | None = None
    ci_decided_by: Annotated[list[ClaimId], Field(min_length=1)] | None = None
    control: ControlName | None = None
    control_reason: NonEmptyStr | None = None

    @model_validator(mode="after")
    def _check_consistency(self) -> Claim:
        if not self.id.startswith(f"{self.experiment}."):
            raise ValueError(f"id {self.id!r} must start with {self.experiment + '.'!r}")
        vocabulary = METRICS[self.experiment]
        if self.metric not in vocabulary:
            raise ValueError(
                f"metric {self.metric!r} is not a {self.experiment} metric; "
                f"known: {', '.join(sorted(vocabulary))}"
            )
        needed, forbidden = _KIND_FIELDS[self.kind]
        missing = sorted(f for f in needed if getattr(self, f) is None)
        if missing:
            raise ValueError(f"{_an(self.kind)} claim needs {', '.join(missing)}")
        extra = sorted(f for f in forbidden if getattr(self, f) is not None)
        if extra:
            raise ValueError(f"{_an(self.kind)} claim must not set {', '.join(extra)}")
        if self.other_metric is not None:
            if self.other_metric not in vocabulary:
                raise ValueError(
                    f"other_metric {self.other_metric!r} is not a {self.experiment} metric"
                )
            if self.other_metric == self.metric:
                raise ValueError("other_metric must differ from metric")
        if self.low is not None and self.high is not None and self.low > self.high:
            raise ValueError(f"low ({self.low}) must not exceed high ({self.high})")
        if self.tolerance is not None and self.tolerance_reason is None:
            raise ValueError("a tolerance needs a tolerance_reason")
        if not self.required and self.note is None:
            raise ValueError("a claim that is not required needs a note saying why")
        if self.calibrated and self.note is None:
            raise ValueError("a calibrated claim needs a note saying what was fitted on it")
        if self.evidence == "engine_fidelity" and self.tolerance_reason is None:
            raise ValueError(
                "an engine_fidelity claim needs a tolerance_reason: the engine physics its "
                "tolerance or bound comes from"
            )
        self._check_strict()
        if self.evidence == "paper_result" and (self.control is None or not self.control_reason):
            raise ValueError(
                "a paper_result needs a control (the model change under which it must fail) "
                "and a control_reason"
            )
        if self.evidence != "paper_result" and self.control is not None:
            raise ValueError("control is for a paper_result only")
        if self.control_reason is not None and self.control is None:
            raise ValueError("control_reason needs a control")
        if self.ci_decided_by is not None:
            if self.ci:
                raise ValueError("ci_decided_by is for a claim that CI does not score (ci: false)")
            if self.note is None or RESOLUTION_MARK not in self.note:
                raise ValueError(
                    f"a claim with ci_decided_by needs its argument in the note "
                    f"({RESOLUTION_MARK!r} ...)"
                )
        return self

    def _check_strict(self) -> None:
        """A ``paper_result`` that says "increases" (`STRICT_WORDS`) must fail on no change."""
        if self.evidence != "paper_result":
            return
        word = STRICT_WORDS.search(self.quote)
        if word is None:
            return
        loose = ""
        if self.kind == "ordering" and self.op in ("<=", ">="):
            loose = f"op {self.op!r} passes when both sides are equal"
        elif self.kind == "trend" and self.direction not in _STRICT_DIRECTIONS:
            loose = f"direction {self.direction!r} passes when nothing changes"
        elif self.kind == "threshold" and self.bound is not None:
            if (self.op == ">=" and self.bound <= 0.0) or (self.op == "<=" and self.bound >= 0.0):
                loose = f"'{self.op} {self.bound:g}' passes when nothing changes"
        if loose and self.non_strict_reason is None:
            raise ValueError(
                f"the quote says {word.group(0)!r}, so a paper_result must compare strictly: "
                f"{loose} (use '>' / '<', a strict trend, or a bound that excludes no change; "
                "or say in non_strict_reason what the word is said of)"
            )
        if not loose and self.non_strict_reason is not None:
            raise ValueError("non_strict_reason is only for a non-strict comparison")


class Paper(BaseModel):
    """Bibliographic record of the paper the claims come from."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)

    title: NonEmptyStr
    authors: Annotated[list[NonEmptyStr], Field(min_length=1)]
    venue: NonEmptyStr
    year: Annotated[int, Field(ge=1900, le=2100)]
    doi: Annotated[str, StringConstraints(pattern=r"^10\.\d{4,9}/\S+$")]


class PublishedResults(BaseModel):
    """The whole published-claims file: schema version, paper and claims."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)

    schema_version: Literal[1]
    paper: Paper
    claims: Annotated[list[Claim], Field(min_length=1)]

    @model_validator(mode="after")
    def _unique_ids(self) -> PublishedResults:
        duplicates = sorted(i for i, n in Counter(c.id for c in self.claims).items() if n > 1)
        if duplicates:
            raise ValueError(f"duplicate claim ids: {', '.join(duplicates)}")
        by_id = {c.id: c for c in self.claims}
        for claim in self.claims:
            for other in claim.ci_decided_by or []:
                if other not in by_id:
                    raise ValueError(f"{claim.id}: ci_decided_by names no claim {other!r}")
                if not by_id[other].ci:
                    raise ValueError(f"{claim.id}: ci_decided_by {other!r} is not a ci claim")
        return self

    def for_experiment(self, name: str) -> list[Claim]:
        """Returns the claims of one experiment, in file order.

        Args:
            name: An experiment name, one of `EXPERIMENTS`.

        Returns:
            The claims whose ``experiment`` is ``name`` (possibly none).

        Raises:
            ValueError: If ``name`` is not a known experiment.
        """
        if name not in EXPERIMENTS:
            raise ValueError(f"unknown experiment {name!r}; known: {', '.join(EXPERIMENTS)}")
        return [c for c in self.claims if c.experiment == name]

    def by_id(self, claim_id: str) -> Claim:
        """Returns the claim with the given id.

        Args:
            claim_id: The claim's id.

        Returns:
            The claim.

        Raises:
            KeyError: If no claim has that id.
        """
        for claim in self.claims:
            if claim.id == claim_id:
                return claim
        raise KeyError(claim_id)

    def required(self) -> list[Claim]:
        """Returns the claims whose failure makes ``check`` fail."""
        return [c for c in self.claims if c.required]

    def for_ci(self) -> list[Claim]:
        """Returns the claims that the coarse CI profile scores."""
        return [c for c in self.claims if c.ci]

    def calibrated(self) -> list[Claim]:
        """Returns the claims that the hand model was fitted on (not validation)."""
        return [c for c in self.claims if c.calibrated]

    def of_evidence(self, evidence: str) -> list[Claim]:
        """Returns the claims of one kind of evidence (`EVIDENCE`), in file order."""
        if evidence not in EVIDENCE:
            raise ValueError(f"unknown evidence {evidence!r}; known: {', '.join(EVIDENCE)}")
        return [c for c in self.claims if c.evidence == evidence]


def load_published(path: str | os.PathLike[str] | None = None) -> PublishedResults:
    """Loads and validates the published-claims file.

    Each claim names one metric, which the scorer of its experiment computes from that
    experiment's results. The vocabulary (also in `METRICS`, with meanings and units):

    - suction_force_curve: max_flow_lpm, blocked_force_n, orifice_area_mm2,
      orifice_diameter_mm, transition_distance_m, force_at_transition_n,
      tangent_slope_rel_error, engine_force_rel_error.
    - pvc_tube_grid: area_none_m2, area_drag_m2, area_drag_suction_m2, suction_gain_pct,
      drag_gain_pct, closing_time_s, max_fingertip_speed_ms, max_object_reynolds,
      ray_reach_drag_12deg_m, ray_reach_drag_suction_12deg_m, ray_reach_drag_30deg_m,
      ray_reach_drag_suction_30deg_m, ray_reach_none_12deg_m, ray_reach_none_30deg_m.
    - mass_sweep: area_no_suction_m2_vs_mass, area_suction_m2_vs_mass,
      suction_gain_pct_vs_mass, suction_gain_pct_at_10kg, suction_gain_pct_at_1kg,
      max_suction_gain_pct_above_2kg, min_suction_gain_pct_below_1kg, area_ratio_50g_to_100g,
      suction_gain_pct_diff_50g_to_100g,
      ray_reach_drag_12deg_at_10kg_m, ray_reach_drag_suction_12deg_at_10kg_m,
      ray_reach_drag_30deg_at_10kg_m, ray_reach_drag_suction_30deg_at_10kg_m,
      ray_reach_suction_change_12deg_at_10kg_m, ray_reach_suction_change_30deg_at_10kg_m.
    - pump_sweep: suction_gain_pct_vs_pump_scale, sensitivity_vs_mass_linear_r2,
      most_sensitive_mass_kg, suction_gain_pct_at_10kg_max_scale.
    - tilt_5deg: suction_gain_pct_aligned, suction_gain_pct_tilted,
      two_finger_grasp_count_tilted, two_finger_grasp_mean_edge_distance_cells.
    - triangle_pinch: limit_angle_no_suction_deg, limit_angle_suction_deg,
      limit_angle_increase_deg, squeeze_limit_rmse_dynamic_n, squeeze_limit_rmse_static_n,
      frac_limits_at_or_above_dynamic_prediction, max_pinch_force_n.
    - triangle_pinch_hand: limit_angle_no_suction_deg, limit_angle_suction_deg,
      limit_angle_increase_deg, max_pinch_force_n, ejection_squeeze_rmse_n.
    - pinch_map: critical_angle_deg, max_pullout_above_critical_no_suction_n,
      min_pullout_with_suction_outside_slippery_corner_n, pullout_mu_spread_large_angle_n.
    - friction_table: mu_static, mu_dynamic, suction_increase_pct, water_change_pct.
    - pulloff: smooth_force_n, sponge_force_n, perforated_force_n.

    Metrics ending in ``_vs_<variable>`` are series that the scorer reduces to their worst
    successive step (see the module docstring). Gains are percentages:
    ``100 (A_with / A_without - 1)``.

    Args:
        path: The YAML file. Defaults to the repository's
            ``results/published/stuart2019.yaml``.

    Returns:
        The validated claims.

    Raises:
        FileNotFoundError: If the file does not exist.
        yaml.YAMLError: If it is not valid YAML.
        pydantic.ValidationError: If it does not match the schema.
    """
    file = Path(path) if path is not None else DEFAULT_PATH
    with file.open(encoding="utf-8") as handle:
        data = yaml.safe_load(handle)
    return PublishedResults.model_validate(data)


@dataclass(frozen=True)
class Verdict:
    """The outcome of scoring one claim.

    Attributes:
        claim_id: The claim's id.
        verdict: ``pass``, ``fail`` or ``not_run`` (no simulated value, or an ordering
            claim's other metric is missing).
        published: The reference the simulated value is compared with. This is the value
            (``value``), the bound (``threshold``), or the simulated other metric
            (``ordering``). It is None for ``trend`` and ``range`` claims and for a
            not-run ordering.
        simulated: The simulated value of ``claim.metric``, or None.
        error: ``simulated - published`` for ``value`` claims. For every other kind it is
            the signed margin (> 0 holds with room, < 0 violated). None when not run.
        tolerance: The claim's tolerance, or None.
        calibrated: Whether the claim was a calibration target (not validation).
        required: Whether its failure makes ``check`` fail.
        resolution: The resolution the verdict was decided at (`evaluate_claim`), or None.
    """

    claim_id: str
    verdict: VerdictName
    published: float | None
    simulated: float | None
    error: float | None
    tolerance: float | None
    calibrated: bool
    required: bool
    resolution: float | None = None


def _slack(*references: float) -> float:
    return 1e-12 * max([1.0, *(abs(r) for r in references if math.isfinite(r))])


def _as_float(x: object, what: str) -> float:
    """Converts a real number (int, float, numpy scalar) to float; rejects bools and strings."""
    if isinstance(x, bool | str | bytes) or not hasattr(x, "__float__"):
        raise TypeError(f"{what} must be a number, got {type(x).__name__}")
    return float(x)  # type: ignore[arg-type]


_AT_RESOLUTION = 1.0 + 1e-9
"""A change of exactly one resolution step, up to rounding, is no change."""


def asserts_effect(claim: Claim) -> bool | None:
    """Whether a claim says that something changes (True), that nothing does (False), or
    neither (None: a value or range away from zero).

    A change is asserted by a strict ordering or trend (``>``, ``positive``, ``increasing``
    ...) and by a lower bound (``>= 10`` % gain). No change is asserted by a value of 0 ± tol,
    an upper bound (``<= 2 mm``) and a non-strict trend (``non_increasing``). This decides
    how a measured resolution enters the verdict (`evaluate_claim`).
    """
    if claim.kind == "ordering":
        return True if claim.op in _STRICT_OPS else None
    if claim.kind == "trend":
        return claim.direction in _STRICT_DIRECTIONS
    if claim.kind == "threshold":
        return claim.op in (">", ">=")
    if claim.kind == "value":
        return False if claim.value == 0.0 else None
    return None


def _margin(
    claim: Claim, s: float, other: float | None, resolution: float = 0.0
) -> tuple[float, bool, float | None]:
    """Returns (signed margin, strict, published reference) for a non-value claim.

    ``resolution`` (>= 0) is what the sampling resolves: a claimed change must exceed it (the
    margin shrinks by it), and a claimed absence of change allows it (the band widens to it).
    """
    tol = claim.tolerance or 0.0
    effect = asserts_effect(claim) if resolution > 0.0 else None
    if claim.kind == "threshold":
        assert claim.op is not None and claim.bound is not None
        if claim.op in ("<=", "<"):
            band = claim.bound + tol
            if resolution > 0.0:
                band = max(band, resolution)
            margin = band - s
        else:
            margin = s - (claim.bound - tol)
        if effect:
            margin -= resolution * _AT_RESOLUTION
        return margin, claim.op in _STRICT_OPS, claim.bound
    if claim.kind == "ordering":
        assert claim.op is not None and other is not None
        diff = s - other if claim.op in (">=", ">") else other - s
        margin = diff + tol
        if effect:
            margin -= resolution * _AT_RESOLUTION
        return margin, claim.op in _STRICT_OPS, other
    if claim.kind == "range":
        assert claim.low is not None and claim.high is not None
        return min(s - (claim.low - tol), claim.high + tol - s), False, None
    direction = claim.direction
    if direction in ("positive", "increasing"):
        margin = s - tol - (resolution * _AT_RESOLUTION if effect else 0.0)
    elif direction in ("negative", "decreasing"):
        margin = -s - tol - (resolution * _AT_RESOLUTION if effect else 0.0)
    elif direction == "non_increasing":
        margin = max(tol, resolution) - s
    elif direction == "non_decreasing":
        margin = s + max(tol, resolution)
    else:  # zero
        margin = max(tol, resolution) - abs(s)
    return margin, direction in _STRICT_DIRECTIONS, None


def evaluate_claim(
    claim: Claim,
    simulated: float | None,
    metrics: Mapping[str, float | None] | None = None,
    resolution: float | None = None,
) -> Verdict:
    """Scores one simulated number against one claim. This function is pure.

    Args:
        claim: The claim.
        simulated: The simulated value of ``claim.metric`` (for a ``trend`` claim, the series
            reduced as the module docstring says), or None if it was not computed.
        metrics: Metric name -> simulated value, used to look up an ``ordering`` claim's
            ``other_metric``. Other kinds ignore it.
        resolution: What the sampling resolves of the compared quantity, in the metric's
            unit (one mirrored cell pair of a region, one bisection step of a ray, the gain
            of one cell pair), or None. A claimed change (`asserts_effect` True) must exceed
            it; a claimed absence of change (False) holds within it: the tolerance becomes
            ``max(tolerance, resolution)``; other claims ignore it. An infinite resolution
            (a gain over an empty region) fails every claimed change.

    Returns:
        The verdict. A missing value (``simulated`` is None, or an ordering claim's other
        metric is missing or None) gives ``not_run``. A non-finite simulated or other value
        (NaN, ±inf) gives ``fail``.

    Raises:
        TypeError: If ``simulated`` or the other metric is not a number (e.g. a bool or str).
    """

    def verdict(
        name: VerdictName, published: float | None, s: float | None, error: float | None
    ) -> Verdict:
        return Verdict(
            claim_id=claim.id,
            verdict=name,
            published=published,
            simulated=s,
            error=error,
            tolerance=claim.tolerance,
            calibrated=claim.calibrated,
            required=claim.required,
            resolution=resolution,
        )

    res = 0.0 if resolution is None or math.isnan(resolution) else max(0.0, resolution)
    reference: float | None = claim.value if claim.kind == "value" else claim.bound
    if simulated is None:
        return verdict("not_run", reference, None, None)
    s = _as_float(simulated, f"simulated value of {claim.metric}")

    other: float | None = None
    if claim.kind == "ordering":
        assert claim.other_metric is not None
        raw = (metrics or {}).get(claim.other_metric)
        if raw is None:
            return verdict("not_run", None, s, None)
        other = _as_float(raw, f"simulated value of {claim.other_metric}")

    if claim.kind == "value":
        assert claim.value is not None and claim.tolerance is not None
        error = s - claim.value
        band = claim.tolerance
        if res > 0.0 and asserts_effect(claim) is False:
            band = max(band, res)
        ok = math.isfinite(s) and abs(error) <= band + _slack(claim.value, s)
        return verdict("pass" if ok else "fail", claim.value, s, error)

    margin, strict, published = _margin(claim, s, other, res)
    finite = math.isfinite(s) and (other is None or math.isfinite(other))
    if not finite or math.isnan(margin):
        return verdict("fail", published, s, margin)
    refs = [s, *(x for x in (other, claim.bound, claim.low, claim.high) if x is not None)]
    ok = margin > 0.0 if strict else margin >= -_slack(*refs)
    return verdict("pass" if ok else "fail", published, s, margin)
