"""`suctionbench skin-study`: the PVC tube's suction and drag gains against the skin's stiffness.

Runs the PVC tube grid (Sec. IV-A, Figs. 6-7) once per skin stiffness (`hand.skin: true`,
`harness.model.skin`, contact `stiff`) and once without the skin (contact `stiff`), each
into its own run directory under ``--out`` and resuming as `reproduce` does; then writes
``skin_report.md`` with the table of gains, the engines' spread at each stiffness, where each
engine reaches the paper's 34 %, and the figure ``figures/skin_gain_vs_stiffness.png``.
``study.json`` names the runs. An engine given its own grid step (`grid_steps_m`, e.g. Klamp't
at 1 cm where the paper profile searches to 5 mm, for its cost) runs in runs of its own, and
the report names the step of every engine. A skin's trials run at the step it holds
(`harness.model.skin.skin_timestep_s`: 1 ms at 700 N/m, 0.125 ms at 1e5 N/m), so the stiff
end costs several times the soft one.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import pandas as pd

from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.reproduce import run_experiment, with_skin
from suctionbench.harness.runs.schema import SCHEMA_VERSION, Experiment, load_experiment
from suctionbench.harness.runs.store import atomic_write
from suctionbench.harness.scoring.report import skin as finding
from suctionbench.harness.scoring.report.canvas import _DPI
from suctionbench.harness.scoring.report.common import FIGURES_DIR
from suctionbench.harness.scoring.report.fig_skin import draw_gains_vs_stiffness
from suctionbench.harness.scoring.run_data import load_run

GRID = "pvc_tube_grid"
REPORT_FILE = "skin_report.md"
FIGURE_FILE = "skin_gain_vs_stiffness.png"
STIFFNESSES_N_PER_M = (700.0, 2000.0, 7900.0, 20000.0, 100000.0)
"""From about MuJoCo's default softness on the tube (700 N/m) through the default skin
(7.9e3 N/m, hand_description/mechanics.yaml) to nearly rigid (1e5 N/m)."""
STUDY_ENGINES = ("mujoco", "pybullet", "dart", "klampt")


def with_grid_step(experiment: Experiment, step_m: float) -> Experiment:
    """The experiment with its PVC grid sampled (or, with `refine`, searched) down to `step_m`."""
    data = experiment.model_dump()
    grid = dict(data["sweep"]["grid"])
    grid["x_m"] = {**grid["x_m"], "step": float(step_m)}
    grid["y_m"] = {**grid["y_m"], "step": float(step_m)}
    data["sweep"] = {**data["sweep"], "grid": grid}
    return Experiment.model_validate(data)


def grid_step_m(experiment: Experiment) -> float:
    """The step of the experiment's grid [m] (its final step when it searches)."""
    return float(experiment.sweep.grid.x_m.step)


def _settings(stiffnesses) -> list[float | None]:
    return [*sorted(float(k) for k in stiffnesses), None]


def _engine_groups(engines, grid_steps_m: dict[str, float]) -> list[tuple[float | None, list]]:
    """(grid step or None for the profile's, engines) groups, the profile's first."""
    unknown = sorted(set(grid_steps_m) - set(engines))
    if unknown:
        raise ValueError(f"grid step for {', '.join(unknown)}, not among the engines run")
    groups = [(None, [e for e in engines if e not in grid_steps_m])]
    for step in sorted(set(grid_steps_m.values())):
        groups.append((step, [e for e in engines if grid_steps_m.get(e) == step]))
    return [(step, group) for step, group in groups if group]


def run_study(
    profile: str = "quick",
    engines=STUDY_ENGINES,
    stiffnesses=STIFFNESSES_N_PER_M,
    out=None,
    workers=None,
    executor="local",
    scheduler=None,
    grid_steps_m: dict[str, float] | None = None,
) -> int:
    """Run the PVC grid per skin setting, then the report.

    Args:
        grid_steps_m: engine -> its own grid step [m] (`with_grid_step`); the others run at
            the profile's.

    Returns:
        0 when every run finished (the report is written either way), 3 when one did not.
    """
    out_dir = Path(out) if out else Path("results/runs") / f"skin-study-{profile}"
    grid_steps_m = {e: float(v) for e, v in (grid_steps_m or {}).items()}
    groups = _engine_groups(list(engines), grid_steps_m)
    base = load_experiment(EXPERIMENTS_DIR / f"{GRID}.yaml", profile)
    bases = {step: base if step is None else with_grid_step(base, step) for step, _ in groups}
    out_dir.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    runs: dict[str, list[str]] = {}
    failed = False
    for stiffness in _settings(stiffnesses):
        setting = finding.setting_name(stiffness)
        runs[setting] = []
        for step, group in groups:
            sub = f"{GRID}-{setting}" + ("" if step is None else f"-grid{step * 1e3:g}mm")
            began = time.perf_counter()
            print(f"[{sub}] {base.paper}; {', '.join(group)}", file=sys.stderr)
            table = run_experiment(
                with_skin(bases[step], stiffness), out_dir / sub, engines=group,
                workers=workers, executor=executor, scheduler=scheduler, profile=profile,
            )  # fmt: skip
            failed |= table is None
            print(f"[{sub}] {time.perf_counter() - began:.0f} s", file=sys.stderr)
            runs[setting].append(sub)
    index = {
        "schema_version": SCHEMA_VERSION,
        "kind": "skin_study",
        "profile": profile,
        "engines": list(engines),
        "stiffnesses_n_per_m": sorted(float(k) for k in stiffnesses),
        "grid_steps_m": {e: grid_steps_m.get(e, grid_step_m(base)) for e in engines},
        "runs": runs,
    }
    text = json.dumps(index, indent=2) + "\n"
    atomic_write(out_dir / "study.json", lambda tmp: tmp.write_text(text, encoding="utf-8"))
    report = write_study_report(out_dir)
    print(f"skin study in {time.perf_counter() - start:.0f} s", file=sys.stderr)
    print(f"report: {report}")
    return 3 if failed else 0


def scored_run(path: Path, setting: str):
    """A finished run of the study (its `run.json` written): the PVC grid's `RunData`, the
    setting's skin stiffness [N/m] (None: `finding.RIGID`) and the grid's final step [m];
    None while the run has not finished."""
    if not (path / "run.json").is_file():
        return None
    data = load_run(path).experiments.get(GRID)
    if data is None:
        return None
    stiffness = None if setting == finding.RIGID else float(setting.split("-", 1)[1])
    step_m = float(data.info["metadata"]["experiment"]["sweep"]["grid"]["x_m"]["step"])
    return data, stiffness, step_m


def study_rows(out_dir: Path) -> pd.DataFrame:
    """`finding.COLUMNS`, one row per engine x setting the study's runs have scored."""
    index = json.loads((Path(out_dir) / "study.json").read_text(encoding="utf-8"))
    rows = []
    for setting, subs in index["runs"].items():
        for sub in [subs] if isinstance(subs, str) else subs:
            scored = scored_run(Path(out_dir) / sub, setting)
            if scored is None:
                continue
            data, stiffness, step_m = scored
            rows += finding.gains_of(setting, stiffness, data.table, dict(data.params), step_m)
    return pd.DataFrame(rows, columns=list(finding.COLUMNS))


def write_study_report(out_dir: Path) -> Path:
    """Write ``skin_report.md`` and its figure from the study's run directories."""
    out_dir = Path(out_dir)
    index = json.loads((out_dir / "study.json").read_text(encoding="utf-8"))
    rows = study_rows(out_dir)
    figures = out_dir / FIGURES_DIR
    figures.mkdir(parents=True, exist_ok=True)
    fig, note = draw_gains_vs_stiffness(rows)
    fig.savefig(figures / FIGURE_FILE, dpi=_DPI)
    lines = [
        "# Skin finding: PVC suction and drag gains against the orifice's skin",
        "",
        f"Profile `{index['profile']}`; engines {', '.join(index['engines'])}; contact "
        "`stiff` in every run (the engines' own contacts stiff under the skin, docs/skin.md). "
        "Gains as the claims score them: `suction_gain_pct` = "
        "100 (A_drag+suction - A_drag) / A_drag (paper: +34 %, Sec. IV-A) and "
        "`drag_gain_pct` = 100 (A_drag - A_none) / A_none. "
        "Runs: " + ", ".join(f"`{sub}`" for subs in index["runs"].values() for sub in subs) + ".",
        "",
        "Suction gain / drag gain [%] per engine and skin stiffness:",
        "",
        *finding.table_markdown(rows),
        "",
        *(f"- {s}" for s in finding.spread_sentences(rows)),
        *(f"- {s}" for s in finding.paper_crossings(rows)),
        "",
        f"![PVC suction gain vs skin stiffness]({FIGURES_DIR}/{FIGURE_FILE})"
        + (f" ({note})" if note else ""),
        "",
    ]
    path = out_dir / REPORT_FILE
    path.write_text("\n".join(lines), encoding="utf-8")
    return path
