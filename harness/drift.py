"""`suctionbench drift`: a profile under other releases of one engine, into the history.

For each version it makes an isolated environment from PyPI (``python -m venv``, the
project's pinned dependencies with the engine's pin replaced by that version) that imports
this very working tree, so every version runs the same harness commit. It runs ``reproduce``
at the profile with that engine only, and appends the run's claim × engine rows to the history
of verdicts (`harness.scoring.history`). A version that does not install, or whose API the
adapter does not support, is one line and an ``unsupported`` row, never a traceback. At the
end it writes what moved between adjacent versions (`harness.scoring.history.what_moved`) to
``<out>/<engine>_moved.csv`` and a figure of every gated metric against the version.

Layout under ``--out`` (default ``results/drift``): ``envs/<engine>-<version>/`` (the
environments), ``runs/<engine>-<version>/`` (the runs, resumable), ``pkg/suctionbench`` (a
link to the working tree, on each environment's path).
"""

from __future__ import annotations

import os
import subprocess
import sys
import tomllib
from dataclasses import dataclass
from pathlib import Path

from suctionbench.adapters import DISTRIBUTIONS
from suctionbench.harness.paths import REPO_DIR

__all__ = ["DriftResult", "drift", "drift_figure", "pinned_requirements", "run_version"]


@dataclass(frozen=True)
class DriftResult:
    """One version's outcome: ``ok`` with its run directory, or ``unsupported`` and why."""

    engine: str
    version: str
    status: str
    run_dir: Path | None
    note: str = ""


def _dependencies() -> list[str]:
    """The pinned dependencies: from `pyproject.toml` in a source tree, else from the installed
    package's metadata (its extras left out)."""
    pyproject = REPO_DIR / "pyproject.toml"
    if pyproject.is_file():
        return tomllib.loads(pyproject.read_text(encoding="utf-8"))["project"]["dependencies"]
    from importlib.metadata import requires

    return [r for r in requires("suctionbench") or [] if ";" not in r]


def pinned_requirements(engine: str, version: str) -> list[str]:
    """The project's pinned dependencies with `engine`'s distribution at `version`."""
    dist = DISTRIBUTIONS[engine].lower()
    out = []
    for requirement in _dependencies():
        name = requirement.split("==")[0].split(">")[0].split("<")[0].strip().lower()
        out.append(f"{DISTRIBUTIONS[engine]}=={version}" if name == dist else requirement)
    return out


def _last_line(text: str) -> str:
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    return lines[-1][:300] if lines else ""


def _environment(engine: str, version: str, out: Path) -> tuple[Path | None, str]:
    """The environment's python (made once, marked ``.installed``), or None and why not."""
    env = out / "envs" / f"{engine}-{version}"
    python = env / "bin" / "python"
    if (env / ".installed").is_file():
        return python, ""
    subprocess.run([sys.executable, "-m", "venv", "--clear", str(env)], check=True)
    pip = [str(python), "-m", "pip", "install", "--quiet", "--disable-pip-version-check"]
    done = subprocess.run(
        [*pip, *pinned_requirements(engine, version)], capture_output=True, text=True
    )
    if done.returncode != 0:
        return None, f"does not install: {_last_line(done.stderr)}"
    (env / ".installed").write_text(version + "\n", encoding="utf-8")
    return python, ""


def _package_link(out: Path) -> Path:
    pkg = out / "pkg"
    link = pkg / "suctionbench"
    pkg.mkdir(parents=True, exist_ok=True)
    if not link.is_symlink():
        link.symlink_to(REPO_DIR, target_is_directory=True)
    return pkg


_PREFLIGHT = (
    "import sys; from suctionbench.adapters import make_adapter; "
    "print(make_adapter(sys.argv[1]).engine_version())"
)


def _adapter_loads(python: Path, engine: str, env: dict[str, str]) -> str:
    """Empty when the environment's engine imports and the adapter reads its version; else why
    not, in one line (pybullet 3.2.6's wheel, built against numpy 1.x, does not import under
    the pinned numpy 2: "ImportError: numpy.core.multiarray failed to import")."""
    done = subprocess.run(
        [str(python), "-c", _PREFLIGHT, engine], capture_output=True, text=True, env=env
    )
    if done.returncode == 0:
        return ""
    return f"the adapter does not load: {_last_line(done.stderr)}"


def run_version(
    engine: str, version: str, profile: str, out: Path, workers: int | None = None
) -> DriftResult:
    """One version: its environment, then ``reproduce --profile PROFILE --engines ENGINE``."""
    python, why = _environment(engine, version, out)
    if python is None:
        return DriftResult(engine, version, "unsupported", None, why)
    run_dir = out / "runs" / f"{engine}-{version}"
    env = {**os.environ, "PYTHONPATH": str(_package_link(out))}
    why = _adapter_loads(python, engine, env)
    if why:
        return DriftResult(engine, version, "unsupported", None, why)
    cmd = [
        str(python), "-m", "suctionbench.harness.cli", "reproduce", "--profile", profile,
        "--engines", engine, "--out", str(run_dir),
    ]  # fmt: skip
    if workers:
        cmd += ["--workers", str(workers)]
    done = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if done.returncode not in (0, 1):  # 1: a verdict differs from the baseline, a result
        return DriftResult(engine, version, "unsupported", run_dir, _last_line(done.stderr))
    return DriftResult(engine, version, "ok", run_dir)


def _record(result: DriftResult, profile: str, history: Path) -> int:
    """Appends the version's rows (or its one ``unsupported`` row) to the history."""
    import pandas as pd

    from suctionbench.harness.scoring.baseline import machine_description
    from suctionbench.harness.scoring.check import check_run
    from suctionbench.harness.scoring.history import COLUMNS, append_history, history_rows

    if result.status == "ok":
        rows = history_rows(
            check_run(result.run_dir, ci_only=profile == "ci"), machine_description()
        )
        rows = rows[rows["engine"] == result.engine]
    else:
        rows = pd.DataFrame(
            [{c: "" for c in COLUMNS} | {
                "profile": profile, "engine": result.engine, "engine_version": result.version,
                "claim": "*", "verdict": "unsupported", "machine": machine_description(),
                "note": result.note,
            }],
            columns=list(COLUMNS),
        )  # fmt: skip
    append_history(rows, history)
    return len(rows)


def drift(
    engine: str,
    versions: list[str],
    profile: str = "ci",
    out: Path = Path("results/drift"),
    history: Path | None = None,
    workers: int | None = None,
) -> list[DriftResult]:
    """Runs `profile` under each version of `engine` (module docstring); returns the outcomes."""
    from suctionbench.harness.scoring.history import HISTORY_PATH, read_history, what_moved

    history = history or HISTORY_PATH
    results = []
    for version in versions:
        print(f"[drift] {engine} {version}", file=sys.stderr, flush=True)
        result = run_version(engine, version, profile, out, workers)
        rows = _record(result, profile, history)
        what = f"{rows} rows" if result.status == "ok" else f"unsupported: {result.note}"
        print(f"{engine} {version}: {what}")
        results.append(result)
    baseline = _pinned_baseline(profile)
    moved = what_moved(read_history(history), engine, profile, baseline)
    path = out / f"{engine}_moved.csv"
    moved.to_csv(path, index=False)
    print(f"what moved between adjacent {engine} versions: {path} ({len(moved)} rows)")
    figure = drift_figure(read_history(history), engine, profile, out / f"{engine}_claims.png")
    print(f"figure: {figure}")
    return results


def _pinned_baseline(profile: str) -> dict | None:
    """The profile's accepted baseline (its ensemble's noise), None when there is none."""
    from suctionbench.harness.scoring.baseline import (
        DEFAULT_BASELINES_DIR,
        baseline_path,
        load_baseline,
    )

    path = baseline_path(DEFAULT_BASELINES_DIR, profile)
    return load_baseline(path) if path.is_file() else None


def drift_figure(history, engine: str, profile: str, path: Path) -> Path:
    """Every claim's simulated value against `engine`'s version (pass filled, fail open), the
    published value ± tolerance or the threshold drawn in; written to `path`."""
    import math

    from matplotlib.figure import Figure

    from suctionbench.harness.scoring.claims import load_published
    from suctionbench.harness.scoring.history import version_order

    df = history[
        (history["engine"] == engine) & (history["profile"] == profile) & (history["claim"] != "*")
    ]
    df = df[df["simulated"].notna()]
    versions = version_order(df["engine_version"].unique())
    claims = sorted(df["claim"].unique())
    published = {c.id: c for c in load_published().claims}
    cols = 4
    rows = max(1, math.ceil(len(claims) / cols))
    fig = Figure(figsize=(4.0 * cols, 2.4 * rows))
    for i, claim in enumerate(claims):
        ax = fig.add_subplot(rows, cols, i + 1)
        mine = (
            df[df["claim"] == claim].sort_values("accepted_utc").groupby("engine_version").tail(1)
        )
        x = [versions.index(v) for v in mine["engine_version"]]
        held = (mine["verdict"] == "pass").to_numpy()
        y = mine["simulated"].astype(float).to_numpy()
        ax.scatter([a for a, h in zip(x, held, strict=True) if h], y[held], c="tab:blue", s=18)
        ax.scatter(
            [a for a, h in zip(x, held, strict=True) if not h], y[~held],
            facecolors="none", edgecolors="tab:red", s=18,
        )  # fmt: skip
        c = published.get(claim)
        if c is not None and c.kind == "value" and c.value is not None and c.tolerance:
            ax.axhspan(c.value - c.tolerance, c.value + c.tolerance, color="0.85", zorder=0)
        elif c is not None and c.kind == "threshold" and c.bound is not None:
            ax.axhline(c.bound, color="0.5", lw=0.8, ls="--")
        ax.set_xticks(range(len(versions)), versions, fontsize=6, rotation=30)
        ax.set_title(claim, fontsize=7)
        ax.tick_params(labelsize=6)
    fig.suptitle(
        f"{engine}: every claim against the engine version ({profile} profile; filled: holds, "
        "open: fails; grey: published value ± tolerance, dashed: threshold)",
        fontsize=9,
    )
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    return path
