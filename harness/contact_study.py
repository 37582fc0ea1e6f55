"""`suctionbench contact-study`: the contact finding in a report.

Runs, each into its own run directory under ``--out`` and resuming as `reproduce` does (the
same command again skips the trials already done):

- ``contact_compliance-default`` and ``contact_compliance-matched``: the contact probe
  (`harness.trials.contact_probe`) at the profile, with the engines' default contact and with
  the matched profile (`adapters.contact_profiles`);
- ``pvc_tube_grid-default`` and ``pvc_tube_grid-matched``: the PVC tube grid (Sec. IV-A,
  Figs. 6-7) with each;

then writes ``contact_report.md`` and its figures under ``figures/``: the PVC suction gain
against the pad's resting gap on the tube under 1 N (eq. 5's gap, Sec. III-B), the table of
gains, gaps and stiffnesses with each setting, the sentence of how much of the engines'
spread of the gain matching removes (`harness.scoring.report.contact`), and the region
outlines per condition (`harness.scoring.report.fig_contact`). ``study.json`` names the runs.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from suctionbench.adapters.contact_profiles import PROFILES
from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.reproduce import run_experiment, with_contact
from suctionbench.harness.runs.schema import SCHEMA_VERSION, load_experiment
from suctionbench.harness.runs.store import atomic_write
from suctionbench.harness.scoring.report import contact as finding
from suctionbench.harness.scoring.report.canvas import _DPI
from suctionbench.harness.scoring.report.common import FIGURES_DIR
from suctionbench.harness.scoring.report.fig_contact import draw_gain_vs_gap, draw_outlines
from suctionbench.harness.scoring.run_data import load_run

PROBE = "contact_compliance"
GRID = "pvc_tube_grid"
REPORT_FILE = "contact_report.md"
GAIN_FIGURE = "contact_gain_vs_gap.png"
OUTLINE_FIGURE = "contact_region_outlines.png"
STUDY_ENGINES = ("mujoco", "pybullet", "dart", "klampt")


def run_dir_name(experiment: str, setting: str) -> str:
    """The sub-directory of one experiment under one contact setting."""
    return f"{experiment}-{setting}"


def run_study(
    profile: str = "quick",
    engines=STUDY_ENGINES,
    out=None,
    workers=None,
    executor="local",
    scheduler=None,
) -> int:
    """Run the probe and the PVC grid with default and matched contact, then the report.

    Returns:
        0 when every run finished (the report is written either way), 3 when one did not.
    """
    out_dir = Path(out) if out else Path("results/runs") / f"contact-study-{profile}"
    out_dir.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    runs: dict[str, str] = {}
    failed = False
    for name in (PROBE, GRID):
        base = load_experiment(EXPERIMENTS_DIR / f"{name}.yaml", profile)
        for setting in finding.SETTINGS:
            experiment = with_contact(base, setting)
            sub = run_dir_name(name, setting)
            began = time.perf_counter()
            print(f"[{sub}] {experiment.paper}", file=sys.stderr)
            table = run_experiment(
                experiment, out_dir / sub, engines=engines, workers=workers,
                executor=executor, scheduler=scheduler, profile=profile,
            )  # fmt: skip
            failed |= table is None
            print(f"[{sub}] {time.perf_counter() - began:.0f} s", file=sys.stderr)
            runs[f"{name}/{setting}"] = sub
    index = {
        "schema_version": SCHEMA_VERSION,
        "kind": "contact_study",
        "profile": profile,
        "engines": list(engines),
        "runs": runs,
    }
    text = json.dumps(index, indent=2) + "\n"
    atomic_write(out_dir / "study.json", lambda tmp: tmp.write_text(text, encoding="utf-8"))
    report = write_study_report(out_dir, profile=profile, engines=list(engines))
    print(f"contact study in {time.perf_counter() - start:.0f} s", file=sys.stderr)
    print(f"report: {report}")
    return 3 if failed else 0


def _load(out_dir: Path, name: str, setting: str):
    """(table, params) of one run of the study; (None, {}) when it has no table."""
    path = out_dir / run_dir_name(name, setting)
    if not (path / "run.json").is_file():
        return None, {}
    data = load_run(path).experiments.get(name)
    if data is None:
        return None, {}
    return data.table, dict(data.params)


def study_data(out_dir: Path):
    """The study table, the probe rows and the PVC grids (setting -> (table, params))."""
    probes, gains, grids = {}, {}, {}
    for setting in finding.SETTINGS:
        probe, _ = _load(out_dir, PROBE, setting)
        probes[setting] = finding.probe_at(probe)
        table, params = _load(out_dir, GRID, setting)
        grids[setting] = (table, params)
        gains[setting] = finding.pvc_suction_gains(table, params)
    return finding.study_table(probes, gains), probes, grids


def write_study_report(out_dir: Path, profile: str | None = None, engines=None) -> Path:
    """Write ``contact_report.md`` and its two figures from the study's run directories."""
    out_dir = Path(out_dir)
    table, probes, grids = study_data(out_dir)
    figures = out_dir / FIGURES_DIR
    figures.mkdir(parents=True, exist_ok=True)
    fig, gain_note = draw_gain_vs_gap(table, finding.STUDY_SURFACE)
    fig.savefig(figures / GAIN_FIGURE, dpi=_DPI)
    fig, outline_note = draw_outlines(grids)
    fig.savefig(figures / OUTLINE_FIGURE, dpi=_DPI)
    same = finding.engines_with_same_settings(list(table["engine"]), PROFILES["matched"])
    forces = sorted({float(f) for p in probes.values() for f in p["normal_force_n"]})
    lines = [
        "# Contact finding: PVC suction gain vs the pad's resting gap",
        "",
        f"Profile `{profile}`; engines {', '.join(engines or table['engine'])}. Runs: "
        + ", ".join(f"`{run_dir_name(n, s)}`" for n in (PROBE, GRID) for s in finding.SETTINGS)
        + ".",
        "",
        f"Gap and stiffness: the contact probe on the **{finding.STUDY_SURFACE}** (the 48 mm "
        "PVC tube the fingertip presses in the grid, Sec. IV-A) at "
        + (", ".join(f"{f:g} N" for f in forces) or "1 N")
        + " (`resting_gap_m`, eq. (5)'s gap, Sec. III-B; `normal_stiffness_n_per_m`). Gain: "
        "`suction_gain_pct` of `pvc_tube_grid` as the claims score it, "
        "100 (A_drag+suction - A_drag) / A_drag (Sec. IV-A, paper: +34 %).",
        "",
        *finding.table_markdown(table),
        "",
        finding.spread_sentence(table),
        "",
    ]
    if same:
        lines += [
            f"The matched profile sets nothing for {', '.join(same)} "
            "(`adapters/contact_profiles.py`): their matched rows run their defaults, so any "
            "difference there is the run's own, not the contact's.",
            "",
        ]
    lines += [f"- {note}" for note in finding.unsettled_notes(probes)]
    lines += [
        "",
        f"![PVC suction gain vs resting gap]({FIGURES_DIR}/{GAIN_FIGURE})"
        + (f" ({gain_note})" if gain_note else ""),
        "",
        f"![Region outlines, default (solid) vs matched (dashed)]({FIGURES_DIR}/{OUTLINE_FIGURE})"
        + (f" ({outline_note})" if outline_note else ""),
        "",
    ]
    path = out_dir / REPORT_FILE
    path.write_text("\n".join(lines))
    return path
