"""DART's step cost in a held grasp per LCP solver setting, and what NSGS does with its sweeps.

The quick-profile acquisition trial of the centred 48 mm PVC tube (drag_suction, x 0, y 2 cm,
1 s closing + 0.5 s hold) is run once per setting through the harness hooks. Reported over
the last 0.5 s (the held grasp): the CPU time of `world.step()` per step (thread time, so
other processes on the 2 shared cores count less than in wall time), NSGS sweeps per step and
the per-step law violation NSGS reports (`FrictionSolveStats.maxViolation`, m/s), and the
contacts of the last step. The friction fidelity of each setting is not measured here: it is
asserted by tests/adapters/test_dart.py (breakaway at 0° and 45°) and
tests/harness/test_pinch_trial.py (pinch ejection vs eq. 7, the critical angle).

    .venv/bin/python bench/dart_solver_cost.py [--json] [--sweeps 100,50,30,20,10]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

from suctionbench.harness.trials.acquisition import AcquisitionTrial, prepare

HOLD_FROM_STEP = 1000


def measure(solver: dict) -> dict:
    """One trial with `solver`: CPU µs per step in the hold, NSGS sweeps and violation."""
    trial = AcquisitionTrial(
        engine="dart", condition="drag_suction", x_m=0.0, y_m=0.02, solver=tuple(solver.items())
    )
    adapter, hooks = prepare(trial)
    lcp = adapter._world.getConstraintSolver().getBoxedLcpSolver()
    stats = lcp.getStats if hasattr(lcp, "getStats") else None
    n_steps = int(round((trial.close_time_s + trial.hold_time_s) / trial.timestep_s))
    cpu_us, sweeps, violation = [], [], []
    for step in range(n_steps):
        hooks(step * trial.timestep_s)
        if stats is not None:
            lcp.resetStats()
        t0 = time.thread_time()
        adapter.step()
        if step >= HOLD_FROM_STEP:
            cpu_us.append((time.thread_time() - t0) * 1e6)
            if stats is not None:
                sweeps.append(stats().numIterations)
                violation.append(stats().maxViolation)
    row = {
        "solver": solver,
        "hold_cpu_us_per_step_mean": statistics.fmean(cpu_us),
        "hold_cpu_us_per_step_median": statistics.median(cpu_us),
        "object_contacts_last_step": len(adapter.contacts()),
    }
    if stats is not None:
        violation.sort()
        row["hold_sweeps_per_step_mean"] = statistics.fmean(sweeps)
        row["hold_violation_ms_median"] = violation[len(violation) // 2]
        row["hold_violation_ms_p95"] = violation[int(0.95 * (len(violation) - 1))]
    return row


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--sweeps", default="100,50,30,20,10", help="NSGS sweep caps to run")
    args = parser.parse_args()
    settings = [{"lcp_solver": "dantzig"}, {"lcp_solver": "nsgs"}]
    settings += [
        {"lcp_solver": "nsgs", "nsgs_max_sweeps": int(n)}
        for n in args.sweeps.split(",")
        if int(n) != 100
    ]
    rows = [measure(s) for s in settings]
    if args.json:
        print(json.dumps({"results": rows}))
        return 0
    print(f"{'solver':44s} {'cpu us/step':>11s} {'sweeps':>6s} {'viol med':>9s} {'p95 m/s':>8s}")
    for r in rows:
        print(
            f"{json.dumps(r['solver']):44s} {r['hold_cpu_us_per_step_mean']:11.0f} "
            f"{r.get('hold_sweeps_per_step_mean', float('nan')):6.0f} "
            f"{r.get('hold_violation_ms_median', float('nan')):9.1e} "
            f"{r.get('hold_violation_ms_p95', float('nan')):8.1e}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
