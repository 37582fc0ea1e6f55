"""`write_report` on a hand-made reproduce run: every figure file, and report.md mentions each."""

from __future__ import annotations

import itertools
import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from suctionbench.harness.physics import (
    FRICTION_MATERIALS,
    FRICTION_MEDIA,
    friction_coefficient,
    pinch_max_pullout,
    pinch_squeeze_limit,
    suction_force,
)
from suctionbench.harness.scoring.report import (
    DETAILS_FILE,
    FIGURES,
    FIGURES_DIR,
    REPORT_FILE,
    write_report,
)

ENGINES = ("mujoco", "dart")
STEP = 0.04
GRID = {"grid_step_m": STEP, "grid_step_y_m": STEP, "mirror_x": True, "engines": list(ENGINES)}
SETTINGS = {
    "mujoco": {"solver": "newton", "cone": "elliptic", "iterations": 100},
    "dart": {"lcp_solver": "dantzig", "collision_detector": "ode"},
}


def _common(engine: str, i: int) -> dict:
    return {
        "engine": engine,
        "engine_version": f"{engine} 9.9",
        "solver_settings_json": json.dumps(SETTINGS.get(engine, {})),
        "trial_key": f"k{engine}{i}",
        "trial_order": i,
    }


def acquisition(cells_of, masses=(0.11,), tilts=(0.0,), scales=(1.0,), conditions=None):
    """Acquisition rows on a 4 x 3 mirrored grid; `cells_of(engine, cond, m, t, s)` -> n cells."""
    rows = []
    xs, ys = [0.0, 0.04, 0.08, 0.12], [0.0, 0.04, 0.08]
    order = list(itertools.product(xs, ys))
    for engine, condition in itertools.product(ENGINES, conditions or ("drag", "drag_suction")):
        for m, t, s in itertools.product(
            masses, tilts, scales if condition == "drag_suction" else (1.0,)
        ):
            n = cells_of(engine, condition, m, t, s)
            for k, (x, y) in enumerate(order):
                ok = k < n
                outcome = (
                    "power_grasp" if ok else ("missed" if k == len(order) - 1 else "pushed_away")
                )
                if ok and t > 0 and k == n - 1:
                    outcome = "two_finger_grasp"
                rows.append(
                    {
                        **_common(engine, len(rows)),
                        "condition": condition,
                        "x_m": x,
                        "y_m": y,
                        "object_mass_kg": m,
                        "tilt_deg": t,
                        "pump_scale": s,
                        "success": ok,
                        "outcome": outcome,
                        "peak_drag_n": 0.02,
                        "peak_suction_n": 0.5 if condition == "drag_suction" else 0.0,
                        "closing_time_s": 1.0,
                        "final_x_m": x,
                        "final_y_m": y,
                        "final_z_m": 0.0,
                    }
                )
    return pd.DataFrame(rows)


def tables() -> dict[str, tuple[pd.DataFrame, dict]]:
    out: dict[str, tuple[pd.DataFrame, dict]] = {}
    base = {"no_hydro": 3, "drag": 4, "drag_suction": 6}
    out["pvc_tube_grid"] = (
        acquisition(
            lambda e, c, m, t, s: base[c] + (e == "dart" and c == "drag"),
            conditions=("no_hydro", "drag", "drag_suction"),
        ),
        GRID,
    )
    drag_n = {0.1: 8, 1.0: 6, 10.0: 2}
    out["mass_sweep"] = (
        acquisition(
            lambda e, c, m, t, s: drag_n[m] + (c == "drag_suction") * (m < 5) * 2,
            masses=(0.1, 1.0, 10.0),
        ),
        GRID,
    )
    out["pump_sweep"] = (
        acquisition(
            lambda e, c, m, t, s: drag_n[m] + (c == "drag_suction") * int(s),
            masses=(0.1, 1.0),
            scales=(1.0, 2.0, 3.0),
        ),
        GRID,
    )
    out["tilt_5deg"] = (
        acquisition(
            lambda e, c, m, t, s: 6 + (c == "drag_suction") * (3 - int(t > 0)), tilts=(0.0, 5.0)
        ),
        GRID,
    )
    gaps = np.linspace(0.0, 0.01, 5)
    rows = []
    for engine, gap in itertools.product(ENGINES, gaps):
        f = float(suction_force(gap, 2.6e-3 / 60, 1.2, math.sqrt(4 * 21e-6 / math.pi), 0.016))
        rows.append(
            {
                **_common(engine, len(rows)),
                "gap_m": gap,
                "model_force_n": f,
                "intended_force_n": f,
                "applied_force_n": f,
                "rel_error": 0.0,
                "outcome": "ok",
            }
        )
    out["suction_force_curve"] = (pd.DataFrame(rows), {"engines": list(ENGINES)})
    rows = []
    for engine, material, medium in itertools.product(ENGINES, FRICTION_MATERIALS, FRICTION_MEDIA):
        rows.append(
            {
                **_common(engine, len(rows)),
                "material": material,
                "medium": medium,
                "breakaway_ratio": friction_coefficient(material, medium, "static"),
                "sliding_ratio": friction_coefficient(material, medium, "dynamic"),
                "mu_static_set": friction_coefficient(material, medium, "static"),
                "mu_dynamic_set": friction_coefficient(material, medium, "dynamic"),
                "outcome": "slid",
            }
        )
    out["friction_table"] = (pd.DataFrame(rows), {"engines": list(ENGINES)})
    rows = []
    for engine, state, alpha in itertools.product(ENGINES, ("static", "dynamic"), (8, 16, 30, 60)):
        mu = friction_coefficient("acrylic", "suction", state)
        limit = float(pinch_squeeze_limit(math.radians(alpha), mu, 1.2))
        for condition in ("no_suction", "suction"):
            held = alpha <= (12 if condition == "no_suction" else 16)
            squeeze = 5.5 if held else (1.0 if condition == "no_suction" else min(limit, 5.5))
            outcome = (
                "held" if held else ("ejected_initial" if condition == "no_suction" else "ejected")
            )
            rows.append(
                {
                    **_common(engine, len(rows)),
                    "vertex_angle_deg": float(alpha),
                    "condition": condition,
                    "friction_state": state,
                    "mu": mu,
                    "max_squeeze_n": squeeze,
                    "ejected": not held,
                    "outcome": outcome,
                    "predicted_limit_n": limit,
                }
            )
    out["triangle_pinch"] = (pd.DataFrame(rows), {"engines": list(ENGINES), "max_force_n": 1.2})
    rows = []
    # the pinch by the hand: squeezes read from the contacts (held below, ejected above)
    for engine, alpha, condition in itertools.product(
        ENGINES, (8, 11, 12, 16, 18), ("no_suction", "suction")
    ):
        medium = "suction" if condition == "suction" else "water"
        mu = friction_coefficient("acrylic", medium, "dynamic")
        f_s = 1.2 if condition == "suction" else 0.0
        limit = float(pinch_squeeze_limit(math.radians(alpha), mu, f_s))
        held = alpha <= (11 if condition == "no_suction" else 16)
        rows.append(
            {
                **_common(engine, len(rows)),
                "vertex_angle_deg": float(alpha),
                "condition": condition,
                "friction_state": "dynamic",
                "mu": mu,
                "outcome": "held" if held else "ejected",
                "ejected": not held,
                "held_squeeze_n": 5.0 + f_s if held else math.nan,
                "ejection_squeeze_n": math.nan if held else min(limit, 5.0 + f_s),
                "max_squeeze_n": 5.0 + f_s if held else min(limit, 5.0 + f_s),
                "predicted_limit_n": limit,
            }
        )
    out["triangle_pinch_hand"] = (pd.DataFrame(rows), {"engines": list(ENGINES)})
    rows = []
    for alpha, mu in itertools.product(range(1, 90, 2), (0.2, 0.34, 0.4, 0.76, 1.2)):
        a = math.radians(alpha)
        rows.append(
            {
                **_common("analytic", len(rows)),
                "vertex_angle_deg": float(alpha),
                "mu": mu,
                "pullout_no_suction_n": float(pinch_max_pullout(a, mu, 0.0, 5.5)),
                "pullout_suction_n": float(pinch_max_pullout(a, mu, 1.2, 5.5)),
                "critical_angle_deg": math.degrees(math.atan(mu)),
                "outcome": "analytic",
            }
        )
    out["pinch_map"] = (pd.DataFrame(rows), {"max_force_n": 1.2, "max_squeeze_n": 5.5})
    return out


def make_reproduce_run(root: Path, skip=()) -> Path:
    root.mkdir(parents=True)
    experiments = {}
    for name, (table, params) in tables().items():
        if name in skip:
            continue
        sub = root / name
        sub.mkdir()
        table.to_parquet(sub / "trials.parquet")
        info = {"schema_version": 1, "experiment": name, "experiment_hash": "h", "params": params}
        (sub / "run.json").write_text(json.dumps(info))
        experiments[name] = name
    info = {"schema_version": 1, "kind": "reproduce", "profile": "ci", "experiments": experiments}
    (root / "run.json").write_text(json.dumps(info))
    return root


def _assert_every_figure(run: Path, text: str) -> None:
    for _key, filename, _caption in FIGURES:
        path = run / FIGURES_DIR / filename
        assert path.is_file(), filename
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f"{FIGURES_DIR}/{filename}" in text


def test_report_writes_every_figure_and_mentions_each(tmp_path):
    run = make_reproduce_run(tmp_path / "run")
    path = write_report(run)
    assert path == run / REPORT_FILE
    text = path.read_text()
    details = (run / DETAILS_FILE).read_text()
    _assert_every_figure(run, text)
    for heading in ("## Calibrated and held-out claims", "## Table I", "## Details"):
        assert heading in text
    assert f"[{DETAILS_FILE}]({DETAILS_FILE})" in text
    for heading in (
        "## Claims",
        "## Where the engines disagree",
        "### Why they differ",
        "### Settings used",
    ):
        assert heading in details and heading not in text
    assert "`pvc_tube_grid.suction_gain_pct`" in text  # the calibration target is named
    assert "pvc_tube_grid.suction_gain_pct | mujoco" in details  # a claims-table row
    assert "dart vs mujoco" in details  # region IoU between engines
    assert '"lcp_solver": "dantzig"' in details  # the settings used
    assert "elliptic" in details
    assert "`: not run" not in text  # every experiment ran


def test_missing_experiments_are_not_run_lines_and_figures_still_written(tmp_path):
    run = make_reproduce_run(tmp_path / "run", skip=("mass_sweep", "pvc_tube_grid"))
    text = write_report(run).read_text()
    _assert_every_figure(run, text)
    assert "- `mass_sweep`: not run" in text
    assert "- `pvc_tube_grid`: not run" in text
    assert "not run" in text.split("## Figures")[1]  # the figures say so too


def test_report_on_a_foreign_directory_raises(tmp_path):
    from suctionbench.harness.scoring.check import RunDirError

    with pytest.raises(RunDirError):
        write_report(tmp_path)


def test_the_report_names_each_engines_time_step_and_the_contact(tmp_path):
    run = make_reproduce_run(tmp_path / "run")
    table_path = run / "pvc_tube_grid" / "trials.parquet"
    table = pd.read_parquet(table_path)
    table["timestep_s"] = [5e-4 if e == "dart" else 1e-3 for e in table["engine"]]
    table.to_parquet(table_path)
    head = write_report(run).read_text().split("**Headline", 1)[0]
    steps = {
        line.split(":")[0][2:]: line.rsplit("; time step ", 1)[1]
        for line in head.splitlines()
        if "; time step " in line
    }
    assert steps == {"dart": "0.5 ms", "mujoco": "1 ms"}
    assert "- contact: default (" in head


def test_the_report_names_the_orifice_skin(tmp_path):
    run = make_reproduce_run(tmp_path / "run")
    assert "- orifice skin: none (" in write_report(run).read_text()
    info_path = run / "pvc_tube_grid" / "run.json"
    info = json.loads(info_path.read_text())
    skin = {"skin": True, "mechanics": {"skin_stiffness_n_per_m": 2e4}}
    info["metadata"] = {"experiment": {"kind": "acquisition", "contact": "stiff", "hand": skin}}
    info_path.write_text(json.dumps(info))
    head = write_report(run).read_text().split("**Headline", 1)[0]
    assert "- orifice skin: 20000 N/m, damping ratio 0.1 (" in head
    assert "- contact: stiff (" in head
