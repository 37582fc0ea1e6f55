"""Could the skin run at the shipped 1 ms step on a heavier pad? Outcomes of the two, compared.

The skin's force is explicit, so its step is bounded by the pad's mass: omega h < 2 sqrt(zeta^2
+ 1) - 2 zeta with omega = sqrt(k / m) (`harness.model.skin`). The silicone pad (2 mm, 1100
kg/m^3, 1.06 g) holds the default 7.9e3 N/m at 0.5 ms; 1 ms needs a pad 3.6 times heavier
(3950 kg/m^3, 3.8 g), the "mass scaling" of explicit finite elements. This runs the CI PVC
grid (4 cm grid and the bisected rays) with the default skin on stiff contact twice, the
silicone pad at 0.5 ms and the heavy pad at 1 ms, in MuJoCo, PyBullet and DART, and counts
the trials whose outcome differs. The heavier pad adds its mass to the finger (the phalanx
keeps its own); the outcomes it moves are to be read against the skin's time-step noise
(`bench/timestep_convergence.py --skin`, docs/skin.md).

    .venv/bin/python bench/skin_pad_mass.py [--out DIR] [--json FILE] [--workers N]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from variant_runs import flips, run_ci, variant_file

ENGINES = ["mujoco", "pybullet", "dart"]
SILICONE_DENSITY_KGM3 = 1100.0
"""The xacro's skin_density_kgm3: a soft silicone."""
HEAVY_DENSITY_KGM3 = 3950.0
"""The least density (to 50 kg/m^3) at which the default skin holds 1 ms: 3.8 g pads."""


def _variant(density_kgm3: float, step_s: float):
    def edit(doc: dict) -> None:
        doc["engines"] = ENGINES
        doc["contact"] = "stiff"
        hand = {"skin": True}
        if density_kgm3 != SILICONE_DENSITY_KGM3:
            hand["args"] = {"skin_density_kgm3": density_kgm3}
        doc["hand"] = hand
        doc["timing"] = {**doc["timing"], "timestep_s": {e: step_s for e in ENGINES}}

    return edit


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("results/runs/bench-skin-pad-mass"))
    parser.add_argument("--json", type=Path, help="write the counts here")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    runs = {}
    for tag, density, step in (
        ("silicone_500us", SILICONE_DENSITY_KGM3, 5e-4),
        ("heavy_1ms", HEAVY_DENSITY_KGM3, 1e-3),
    ):
        path = variant_file("pvc_tube_grid", f"skin_{tag}", _variant(density, step), args.out)
        runs[tag] = run_ci(path, ENGINES, args.workers, args.out / tag)
    silicone, heavy = runs["silicone_500us"], runs["heavy_1ms"]
    rows = []
    for engine in ENGINES:
        a, b = silicone[silicone["engine"] == engine], heavy[heavy["engine"] == engine]
        both, success, outcome = flips(a, b)
        rows.append(
            {
                "engine": engine,
                "trials": int(len(a)),
                "in_both": both,
                "success_flips": success,
                "outcome_flips": outcome,
                "wall_s_silicone_500us": round(float(a["wall_time_s"].sum()), 1),
                "wall_s_heavy_1ms": round(float(b["wall_time_s"].sum()), 1),
            }
        )
    result = {
        "densities_kgm3": [SILICONE_DENSITY_KGM3, HEAVY_DENSITY_KGM3],
        "steps_s": [5e-4, 1e-3],
        "results": rows,
    }
    text = json.dumps(result, indent=1) + "\n"
    if args.json:
        args.json.write_text(text, encoding="utf-8")
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
