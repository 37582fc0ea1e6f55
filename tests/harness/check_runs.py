"""Hand-made run directories for the `check` tests: a pvc_tube_grid table and its run.json."""

from __future__ import annotations

import itertools
import json
import math
from pathlib import Path

import pandas as pd

STEP = 0.01
PARAMS = {"grid_step_m": STEP, "mirror_x": True, "engines": ["mujoco", "dart"]}
# The one claim the hand-made tables cannot score (they record no fingertip speed): accepting
# such a run needs its one-line reason.
NO_SPEED = {"pvc_tube_grid.max_fingertip_speed_ms": "the hand-made table has no fingertip speed"}


def pvc_table(engine="mujoco", suction_rows=4, version="1.0", n=6, no_hydro_rows=3):
    """A pvc_tube_grid table: no_hydro 2 x 3 block, drag 3 x 3, drag+suction 3 x `suction_rows`.

    Mirrored areas: 9, 15 and 5 x suction_rows cells; gain 100 (5 r - 15) / 15 %. The far
    corner cell is a miss; the hand closes empty (missed, pushed away) in 1.0 s. Ray samples
    on top (not grid cells): reach 2, 3 and 4 cm along both rays.
    """
    blocks = {"no_hydro": (2, no_hydro_rows), "drag": (3, 3), "drag_suction": (3, suction_rows)}
    rows = []
    for condition, (nx, ny) in blocks.items():
        for i, j in itertools.product(range(n), range(n)):
            ok = i < nx and j < ny
            outcome = "power_grasp" if ok else "pushed_away"
            if (i, j) == (n - 1, n - 1):
                outcome = "missed"
            rows.append(
                {
                    "engine": engine,
                    "condition": condition,
                    "x_m": round(i * STEP, 9),
                    "y_m": round(j * STEP, 9),
                    "object_mass_kg": 0.11,
                    "tilt_deg": 0.0,
                    "pump_scale": 1.0,
                    "success": ok,
                    "outcome": outcome,
                    "closing_time_s": 0.7 if ok else 1.0,
                    "peak_drag_n": 0.01,
                    "engine_version": version,
                    "solver_settings_json": json.dumps({"solver": "x"}),
                    "trial_key": f"{engine}{condition}{i}{j}",
                    "trial_order": len(rows),
                }
            )
    # Bisection samples along the 12 and 30 degree rays (sweep.rays): the reach grows from no
    # hydrodynamics (2 cm) to drag (3 cm) to drag + suction (4 cm).
    reach = {"no_hydro": 0.02, "drag": 0.03, "drag_suction": 0.04}
    for condition, angle in itertools.product(blocks, (12.0, 30.0)):
        for radius in (0.01, reach[condition], reach[condition] + 0.005):
            ok = radius <= reach[condition]
            rows.append(
                {
                    "engine": engine,
                    "condition": condition,
                    "x_m": round(radius * math.cos(math.radians(angle)), 9),
                    "y_m": round(radius * math.sin(math.radians(angle)), 9),
                    "object_mass_kg": 0.11,
                    "tilt_deg": 0.0,
                    "pump_scale": 1.0,
                    "success": ok,
                    "outcome": "power_grasp" if ok else "pushed_away",
                    "closing_time_s": 0.7 if ok else 1.0,
                    "peak_drag_n": 0.01,
                    "engine_version": version,
                    "solver_settings_json": json.dumps({"solver": "x"}),
                    "trial_key": f"{engine}{condition}ray{angle:g}_{radius:g}",
                    "trial_order": len(rows),
                    "ray_angle_deg": angle,
                    "ray_radius_m": radius,
                }
            )
    return pd.DataFrame(rows)


def write_single(run_dir: Path, table: pd.DataFrame, params=PARAMS, experiment="pvc_tube_grid"):
    run_dir.mkdir(parents=True, exist_ok=True)
    table.to_parquet(run_dir / "trials.parquet")
    info = {
        "schema_version": 1,
        "experiment": experiment,
        "experiment_hash": "h0",
        "params": params,
    }
    (run_dir / "run.json").write_text(json.dumps(info))
    return run_dir


def two_engine_table(suction_rows=4, dart_version="1.0", no_hydro_rows=3):
    return pd.concat(
        [
            pvc_table("mujoco", suction_rows, no_hydro_rows=no_hydro_rows),
            pvc_table("dart", suction_rows, dart_version, no_hydro_rows=no_hydro_rows),
        ],
        ignore_index=True,
    )


def rows_of(report, claim_id):
    return {r.engine: r for r in report.rows if r.claim == claim_id}
