"""Harness overhead per step: bare engine stepping vs a full harness step, per engine.

The same hand-and-tube model (the centred 48 mm, 110 g tube of Sec. IV-A, drag and suction on)
is stepped twice in one run: once with the full per-step hooks (joint state, tendon and spring
torques, object state, four analytic suction gaps and forces, drag; buoyancy is the engine's
own switch), once bare (`adapter.step()` replaying the joint torques the first pass recorded
and the forces it applied, so the engine sees exactly the same inputs and follows the same
trajectory). Reported: microseconds per step and their ratio.

    .venv/bin/python bench/step_overhead.py [--json] [--engines mujoco,pybullet,dart,klampt]

Targets: ratio <= 1.5 for MuJoCo, <= 1.35 for PyBullet and DART (an earlier aim was 2.0 and
1.5), DART measured on its default Dantzig solver. A second DART row,
`dart (nsgs)`, steps it on NSGS, as the four acquisition experiments run their grasp trials
(`docs/faithful_acquisition.md`, sec. 6): there the engine's step dwarfs the same hooks.
Klamp't has no target: its step in contact costs 1-4 ms, so the harness's share is
small. The hooks read the engine once per step (`read_state`) and do their per-finger and
per-orifice arithmetic in plain floats; the forces are those of the array code to the bit
(`tests/harness/test_step_identity.py`). On a shared machine the ratio moves with the load
(Python and engine code slow down unequally): compare runs made back to back.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

from suctionbench.adapters import ENGINES
from suctionbench.harness.trials.acquisition import AcquisitionTrial, prepare

STEPS = 1500
REPEATS = 3


def _timed_harness_pass(trial) -> float:
    adapter, hooks = prepare(trial)
    t0 = time.perf_counter()
    for step in range(STEPS):
        hooks(step * trial.timestep_s)
        adapter.step()
    return (time.perf_counter() - t0) / STEPS * 1e6


def _recording_pass(trial):
    """The harness's inputs to the engine, step by step (untimed: recording costs)."""
    adapter, hooks = prepare(trial)
    inputs = []
    engine_apply_force = adapter.apply_force
    forces = []

    def recording_apply_force(target, force_n, point_m, torque_nm=None):
        forces.append((target, force_n, point_m, torque_nm))
        engine_apply_force(target, force_n, point_m, torque_nm)

    adapter.apply_force = recording_apply_force
    for step in range(STEPS):
        hooks(step * trial.timestep_s)
        inputs.append((hooks.tendon._tau.copy(), forces[:]))
        forces.clear()
        adapter.step()
    return inputs


def _bare_pass(trial, inputs):
    adapter, _ = prepare(trial)
    t0 = time.perf_counter()
    for tau, forces in inputs:
        adapter.set_joint_torques(tau)
        for force in forces:
            adapter.apply_force(*force)
        adapter.step()
    return (time.perf_counter() - t0) / STEPS * 1e6


SOLVERS = {"dart": [(), (("lcp_solver", "nsgs"),)]}
"""Solver settings measured per engine (default: the engine's own only)."""


def measure(engine: str, solver: tuple = ()) -> dict:
    """Median over repeats of µs/step, harness and bare, in this process."""
    trial = AcquisitionTrial(
        engine=engine, condition="drag_suction", x_m=0.0, y_m=0.02, solver=solver
    )
    inputs = _recording_pass(trial)
    harness, bare = [], []
    for _ in range(REPEATS):
        harness.append(_timed_harness_pass(trial))
        bare.append(_bare_pass(trial, inputs))
    h, b = statistics.median(harness), statistics.median(bare)
    return {
        "engine": engine,
        "solver": dict(solver),
        "bare_us_per_step": b,
        "harness_us_per_step": h,
        "ratio": h / b,
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--engines", default=",".join(ENGINES))
    args = parser.parse_args()
    rows = [measure(e, solver) for e in args.engines.split(",") for solver in SOLVERS.get(e, [()])]
    if args.json:
        print(json.dumps({"steps": STEPS, "repeats": REPEATS, "results": rows}))
    else:
        print(f"{'engine':12s} {'bare us/step':>13s} {'harness us/step':>16s} {'ratio':>6s}")
        for r in rows:
            label = r["engine"] + "".join(f" ({v})" for v in r["solver"].values())
            print(
                f"{label:12s} {r['bare_us_per_step']:13.1f} "
                f"{r['harness_us_per_step']:16.1f} {r['ratio']:6.2f}"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
