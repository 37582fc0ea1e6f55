"""The sections of ``report.md``: tables and sentences, from the check report and the run.

Experiments run, the figure list, Table I, where the engines disagree and why (IoU of their
regions, spread of each metric, the solver settings they used), and the baseline comparison.
The verdict sections (headline, known disagreements, claims by evidence, calibration) are in
`harness.scoring.report.verdicts`.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

from suctionbench.harness.scoring.metrics import disagreement
from suctionbench.harness.scoring.report.common import FIGURES, FIGURES_DIR, _fmt, _table1_rows
from suctionbench.harness.scoring.rows import CheckReport
from suctionbench.harness.scoring.run_data import RunData


def _md_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    def clean(cell: str) -> str:
        return str(cell).replace("|", "\\|").replace("\n", " ")

    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(clean(c) for c in row) + " |" for row in rows]
    return out


def _runs_section(run: RunData, report: CheckReport) -> list[str]:
    out = ["## Experiments", ""]
    for name, data in run.experiments.items():
        if data.table is None:
            out.append(f"- `{name}`: not run")
            continue
        engines = ", ".join(sorted({str(e) for e in data.table.get("engine", [])})) or "-"
        line = f"- `{name}`: {len(data.table)} trials ({engines})"
        if name in report.errors:
            line += f"; {report.errors[name]}"
        out.append(line)
    return out + [""]


def _settings_by_engine(run: RunData) -> dict[str, list[dict[str, Any]]]:
    out: dict[str, list[dict[str, Any]]] = {}
    for data in run.experiments.values():
        df = data.table
        if df is None or "solver_settings_json" not in df.columns or "engine" not in df.columns:
            continue
        for engine, text in zip(df["engine"], df["solver_settings_json"], strict=True):
            if not isinstance(text, str):
                continue
            try:
                settings = json.loads(text)
            except json.JSONDecodeError:
                continue
            if settings and settings not in out.setdefault(str(engine), []):
                out[str(engine)].append(settings)
    return out


def _settings_text(s: Mapping[str, Any], *keys: tuple[str, str]) -> str:
    """``label value`` for each recorded key, comma separated (missing keys left out)."""
    return ", ".join(f"{label} {s[key]}" for key, label in keys if key in s)


def _why(engine: str, s: Mapping[str, Any]) -> str:
    """One sentence on how an engine's contact handling differs, from its recorded settings."""
    if engine == "mujoco":
        solver = _settings_text(
            s, ("solver", "solver"), ("iterations", "iterations"), ("integrator", "integrator")
        )
        soft = _settings_text(s, ("contact_solref", "solref"), ("contact_solimp", "solimp"))
        cone = _settings_text(
            s, ("cone", "cone"), ("impratio", "impratio"), ("noslip_iterations", "noslip")
        )
        return (
            f"MuJoCo: soft contacts from a convex optimisation ({solver or 'defaults'}); "
            f"contacts are springs-dampers ({soft or 'default solref / solimp'}), so they "
            f"penetrate slightly and static friction can creep; friction {cone or 'cone'}."
        )
    if engine == "pybullet":
        cone = "circular cone" if s.get("enable_cone_friction") else "linearised pyramid"
        solver = _settings_text(
            s,
            ("num_solver_iterations", "iterations"),
            ("solver_residual_threshold", "residual"),
            ("use_split_impulse", "split impulse"),
        )
        return (
            f"PyBullet: rigid contacts solved by Bullet's sequential-impulse (projected "
            f"Gauss-Seidel) LCP ({solver or 'defaults'}); friction {cone}; penetration "
            f"corrected by ERP."
        )
    if engine == "dart":
        cone = "circular cone (NSGS)" if s.get("lcp_solver") == "nsgs" else "pyramid (boxed LCP)"
        solver = _settings_text(
            s,
            ("lcp_solver", "LCP solver"),
            ("nsgs_max_sweeps", "NSGS sweeps"),
            ("nsgs_tolerance_ms", "NSGS tolerance (m/s)"),
            ("collision_detector", "collision detector"),
            ("split_impulse", "split impulse"),
        )
        return (
            f"DART: rigid contacts as a boxed LCP ({solver or 'defaults'}); friction {cone}, "
            f"so with a pyramid the breakaway force depends on the push direction; "
            f"penetration corrected by velocity bias."
        )
    if engine == "klampt":
        padding = s.get("collision_padding_m")
        layer = "padding"
        if isinstance(padding, int | float):
            layer = f"padding {padding * 1e3:g} mm per body"
        shrink = (
            "meshes inset by the padding (preshrink), so padded surfaces are the true ones"
            if s.get("preshrink")
            else "no preshrink, so bodies rest padding(a) + padding(b) apart"
        )
        solver = _settings_text(
            s,
            ("max_contacts", "max contacts"),
            ("error_reduction_parameter", "ERP"),
            ("adaptive_time_stepping", "adaptive stepping"),
        )
        return (
            f"Klamp't (the paper's engine): rigid contacts in ODE's dense LCP where padded "
            f"meshes meet ({layer}; {shrink}); friction 0.707 x harmonic mean of the bodies' "
            f"μ, solved so each pair gets its μ, on a pyramid ({solver or 'defaults'})."
        )
    return f"{engine}: settings {dict(s)}."


def _disagreement_section(run: RunData, report: CheckReport) -> list[str]:
    out = ["## Where the engines disagree", ""]
    out.append(
        "The paper reports one simulator (SimGrasp on Klamp't); this section measures what "
        "it cannot: how far engines given the same hand, forces and protocol are "
        "apart. IoU is the intersection over union of two engines' grasp regions "
        "(mirrored); spread is max − min over engines, CV the coefficient of variation "
        "(std / |mean|)."
    )
    out.append("")
    any_data = False
    for name, data in run.experiments.items():
        if data.table is None or name in report.errors:
            continue
        try:
            d = disagreement(name, data.table, data.params, metrics=report.metrics.get(name, {}))
        except (KeyError, ValueError) as exc:
            out.append(f"- `{name}`: not computed ({exc})")
            continue
        if not d["iou"] and not d["spread"]:
            continue
        any_data = True
        out.append(f"### {name}")
        out.append("")
        if d["iou"]:
            pairs = sorted({p for entry in d["iou"] for p in entry["pairs"]})
            out += _md_table(
                ("region", *[p.replace("|", " vs ") for p in pairs], "all engines"),
                [
                    (e["label"], *[_fmt(e["pairs"].get(p), 3) for p in pairs], _fmt(e["all"], 3))
                    for e in d["iou"]
                ],
            )
            out.append("")
        if d["spread"]:
            engines = d["engines"]
            out += _md_table(
                ("metric", *engines, "spread (max − min)", "CV"),
                [
                    (
                        metric,
                        *[_fmt(s["by_engine"].get(e)) for e in engines],
                        _fmt(s["spread"]),
                        _fmt(s["cv"], 3) if math.isfinite(s["cv"]) else "–",
                    )
                    for metric, s in d["spread"].items()
                ],
            )
            out.append("")
    if not any_data:
        out += ["No experiment was run by two or more engines.", ""]
    out += ["### Why they differ", ""]
    out.append(
        "Every force law (drag, suction, Table I friction switching) and every hand law "
        "is applied by the harness identically for all engines, so what differs is each "
        "engine's own contact handling: the solver, the friction cone and the contact "
        "softness, with these settings."
    )
    out.append("")
    settings = _settings_by_engine(run)
    if not settings:
        out += ["No solver settings were recorded (no engine trials).", ""]
    for engine, variants in sorted(settings.items()):
        out.append(f"- {_why(engine, variants[0])}")
    out.append("")
    if settings:
        out += ["### Settings used", ""]
        for engine, variants in sorted(settings.items()):
            out.append(
                f"`{engine}`" + (f" ({len(variants)} variants)" if len(variants) > 1 else "")
            )
            out.append("")
            out.append("```json")
            out += [json.dumps(v, sort_keys=True) for v in variants]
            out.append("```")
            out.append("")
    return out


def _table1_section(run: RunData, report: CheckReport) -> list[str]:
    rows = _table1_rows(run, report)
    engines = sorted(report.metrics.get("friction_table", {}))
    out = ["## Table I: friction coefficients", ""]
    out.append(
        "Each engine's measured μ (static: breakaway ratio; dynamic: sliding ratio) beside "
        "the paper's mean ± std (Sec. V-A, Table I). Figure: "
        "`figures/table1_friction.png`."
    )
    out.append("")
    if not engines:
        out.append("friction_table: not run.")
        out.append("")
    out += _md_table(
        ("material", "medium", "state", "paper", *engines),
        [
            (
                r["material"],
                r["medium"],
                r["state"],
                f"{r['paper']:.2f} ± {r['std']:.3f}",
                *[_fmt(r["engines"].get(e), 3) for e in engines],
            )
            for r in rows
        ],
    )
    return out + [""]


def _figures_section(notes: Mapping[str, str]) -> list[str]:
    out = ["## Figures", ""]
    for key, filename, caption in FIGURES:
        out.append(f"### {caption}")
        out.append("")
        out.append(f"![{caption}]({FIGURES_DIR}/{filename})")
        out.append("")
        out.append(
            f"File: `{FIGURES_DIR}/{filename}`." + (f" {notes[key]}." if notes.get(key) else "")
        )
        out.append("")
    return out


def _baseline_section(report: CheckReport) -> list[str]:
    rows = [r for r in report.rows if r.claim.startswith("baseline.")]
    if report.baseline is None and not report.notes:
        return []
    out = ["## Baseline", ""]
    if report.baseline is not None:
        bad = [r for r in rows if r.verdict != "pass"]
        out.append(
            f"Compared with `{report.baseline}`: {len(rows) - len(bad)} of {len(rows)} "
            "metrics within tolerance."
        )
        if bad:
            out.append("")
            out += _md_table(
                ("metric", "engine", "accepted", "now", "allowed change", "verdict", "note"),
                [
                    (
                        r.claim,
                        r.engine,
                        _fmt(r.published),
                        _fmt(r.simulated),
                        _fmt(r.tolerance),
                        r.verdict,
                        r.note,
                    )
                    for r in bad
                ],
            )
    out += [f"{n}." for n in report.notes]
    return out + [""]
