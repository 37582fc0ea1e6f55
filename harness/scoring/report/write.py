"""The report of a run: ``report.md`` and one PNG per paper figure, in the run directory.

`write_report(run_dir)` scores the run (`harness.scoring.check.check_run`) and writes

- ``figures/fig05_suction_force.png``: eq. (5)'s curve (Fig. 5) and the force each engine
  applied at each gap;
- ``figures/fig07_pvc_grid.png``: the grid outcomes per engine and condition with the 12° and
  30° rays (Sec. IV-A, Fig. 7);
- ``figures/fig09_area_vs_mass.png``: region area vs mass, with and without suction, per
  engine (Sec. IV-B, Fig. 9);
- ``figures/fig10_pump_gain.png``: suction gain vs mass per pump scale (Sec. IV-C, Fig. 10);
- ``figures/fig11_tilt_regions.png``: aligned vs 5° tilted regions, two-finger grasps marked
  (Sec. IV-D, Fig. 11);
- ``figures/fig14_pinch_map.png``: the eq. (7)-(8) pull-out map over α and μ with the α_c line
  (Sec. V-B, Fig. 14), purely from `harness.physics.pinch_max_pullout`;
- ``figures/fig15_squeeze_limit.png``: eq. (7)'s squeeze limit vs α for the static and dynamic
  μ against each engine's measured squeeze at ejection (Sec. V-B, Fig. 15);
- ``figures/table1_friction.png``: each engine's measured μ beside Table I (Sec. V-A);

and ``report.md`` with the headline (paper results only), the known disagreements first (the
accepted baseline's expected failures, each with its number and reason, and any paper result
an engine fails), the unstable verdicts, which claims were calibration and which held-out
validation, the figures, Table I, the baseline comparison and a line per experiment that was
not run; ``report_details.md`` beside it holds one claims table per kind of evidence and where
the engines disagree and why (IoU of their regions, spread of each metric, the solver
settings they used). Every figure is always written: one whose data is missing says "not run" on it.
Matplotlib draws with the Agg canvas directly (no pyplot, no global backend switch).
"""

from __future__ import annotations

from pathlib import Path

from suctionbench.harness.scoring.check import check_run
from suctionbench.harness.scoring.claims import PublishedResults, load_published
from suctionbench.harness.scoring.report.common import DETAILS_FILE, FIGURES_DIR, REPORT_FILE
from suctionbench.harness.scoring.report.figures import _draw_all
from suctionbench.harness.scoring.report.text import (
    _baseline_section,
    _disagreement_section,
    _figures_section,
    _runs_section,
    _table1_section,
)
from suctionbench.harness.scoring.report.verdicts import (
    _calibration_section,
    _claims_section,
    _headline_section,
    _known_section,
    _unstable_section,
)
from suctionbench.harness.scoring.rows import CheckReport
from suctionbench.harness.scoring.run_data import RunData, load_run

__all__ = ["write_report"]


def write_report(
    run_dir: str | Path,
    published: PublishedResults | None = None,
    baselines_dir: str | Path | None = None,
    report: CheckReport | None = None,
    ci_only: bool | None = None,
) -> Path:
    """Writes ``report.md`` and ``figures/*.png`` into the run directory (module docstring).

    Args:
        run_dir: A reproduce run or a single-experiment run (`harness.scoring.check`).
        published: The claims; default ``results/published/stuart2019.yaml``.
        baselines_dir: Also compare with the baseline of the run's profile there.
        report: A `harness.scoring.check.CheckReport` already computed for this run (saves a
        rescore).
        ci_only: Score only the ``ci`` claims, as ``check --ci`` does; None: when the run's
            profile is ``ci``.

    Returns:
        The path of ``report.md``.

    Raises:
        suctionbench.harness.scoring.check.RunDirError: The directory is not a run directory.
    """
    published = published or load_published()
    if report is None:
        if ci_only is None:
            ci_only = load_run(run_dir).profile == "ci"
        report = check_run(
            run_dir, ci_only=ci_only, baselines_dir=baselines_dir, published=published
        )
    run = report.run
    notes = _draw_all(run, report, run.path / FIGURES_DIR)
    versions = _versions(run)
    lines = [f"# suctionbench report: {run.path.name}", ""]
    lines.append(
        f'Stuart et al., "{published.paper.title}", {published.paper.venue} '
        f"{published.paper.year} (doi {published.paper.doi}), replayed in "
        f"{', '.join(sorted(e for e in versions if e != 'analytic')) or 'no engine'}."
    )
    lines.append("")
    lines.append(f"- run directory: `{run.path}` ({run.kind} run)")
    lines.append(f"- profile: {run.profile or '-'}")
    steps = _steps(run)
    contacts = ", ".join(_contacts(run)) or "default"
    for engine, version in sorted(versions.items()):
        step = steps.get(engine)
        lines.append(f"- {engine}: {version}" + (f"; time step {step}" if step else ""))
    lines.append(
        f"- contact: {contacts} (`default`: each engine's own contact softness; `matched`: "
        "the probe-matched settings of `adapters/contact_profiles.py`; `stiff`: the stiff "
        "contact under the skin)"
    )
    lines.append(
        f"- orifice skin: {', '.join(_skins(run)) or 'none'} (`none`: the pad is the distal "
        "phalanx's face; a stiffness: the harness's skin, docs/skin.md)"
    )
    lines.append("")
    lines += _headline_section(report)
    lines += _known_section(report, published)
    lines += _unstable_section(report)
    lines += _runs_section(run, report)
    lines += _calibration_section(report, published)
    lines += _figures_section(notes)
    lines += _table1_section(run, report)
    lines += _baseline_section(report)
    lines += [
        "## Details",
        "",
        f"Every claim × engine row and where the engines disagree (region IoU, each metric's "
        f"spread, why they differ, the solver settings used): [{DETAILS_FILE}]({DETAILS_FILE}). "
        f"The plain-text claims table is `check.txt` after `reproduce`, or "
        f"`suctionbench check {run.path}`.",
        "",
    ]
    details = [f"# suctionbench report details: {run.path.name}", ""]
    details += _claims_section(report)
    details += _disagreement_section(run, report)
    (run.path / DETAILS_FILE).write_text("\n".join(details).rstrip() + "\n", encoding="utf-8")
    path = run.path / REPORT_FILE
    path.write_text("\n".join(lines).rstrip() + "\n", encoding="utf-8")
    return path


def _per_engine(run: RunData, column: str, keep) -> dict[str, set]:
    """Engine -> the distinct values of `column` over its rows in every experiment (those for
    which `keep(value)` holds)."""
    out: dict[str, set] = {}
    for data in run.experiments.values():
        df = data.table
        if df is None or column not in df.columns:
            continue
        for engine, value in zip(df["engine"], df[column], strict=True):
            if keep(value):
                out.setdefault(str(engine), set()).add(value)
    return out


def _steps(run: RunData) -> dict[str, str]:
    """Engine -> the time steps its trials ran at, e.g. ``1 ms`` (every row records its own)."""
    steps = _per_engine(run, "timestep_s", lambda v: isinstance(v, float) and v > 0.0)
    return {e: ", ".join(f"{v * 1e3:g}" for v in sorted(s)) + " ms" for e, s in steps.items()}


def _contacts(run: RunData) -> list[str]:
    """The contact settings (`contact:`) of the run's experiments."""
    found = set()
    for data in run.experiments.values():
        meta = (data.info or {}).get("metadata")
        experiment = meta.get("experiment") if isinstance(meta, dict) else None
        if isinstance(experiment, dict):
            found.add(str(experiment.get("contact", "default")))
    return sorted(found)


def _skins(run: RunData) -> list[str]:
    """The orifice skins (`hand.skin`, its stiffness) of the run's acquisition experiments."""
    from suctionbench.harness.model.hand import recorded_skin

    found = set()
    for data in run.experiments.values():
        meta = (data.info or {}).get("metadata")
        experiment = meta.get("experiment") if isinstance(meta, dict) else None
        if not isinstance(experiment, dict) or experiment.get("kind") != "acquisition":
            continue
        mechanics = recorded_skin(experiment.get("hand"))
        if mechanics is None:
            found.add("none")
            continue
        found.add(
            f"{mechanics.skin_stiffness_n_per_m:g} N/m, damping ratio "
            f"{mechanics.skin_damping_ratio:g}"
        )
    return sorted(found)


def _versions(run: RunData) -> dict[str, str]:
    versions = _per_engine(run, "engine_version", lambda v: isinstance(v, str))
    return {e: ", ".join(sorted(v)) for e, v in versions.items()}
