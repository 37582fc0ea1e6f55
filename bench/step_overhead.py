"""Harness overhead per step: bare engine stepping vs a full harness step, per engine.

The same hand-and-tube model (the centred 48 mm, 110 g tube of Sec. IV-A, drag and suction on)
is built twice in one process and the two are stepped in pairs, A B A B ...: one with the full
per-step hooks (joint state, tendon and spring torques, object state, four analytic suction
gaps and forces, drag; buoyancy is the engine's own switch), one bare (`adapter.step()`
replaying the joint torques and forces an untimed first pass recorded, so the engine sees
exactly the same inputs and both follow the same trajectory, contacts included). Each step of
each is timed alone; the ratio is taken per block of 100 steps and reported as the median over
the blocks of three runs with its quartiles, beside the mean microseconds per step. A last
pass times each part of the harness step (`sections`): what the overhead is made of.

    .venv/bin/python bench/step_overhead.py [--json] [--engines mujoco,pybullet,dart,klampt]

Targets: ratio <= 1.5 for MuJoCo, <= 1.35 for PyBullet and DART (an earlier aim was 2.0 and
1.5), DART measured on its default Dantzig solver. A second DART row,
`dart (nsgs)`, steps it on NSGS, as the four acquisition experiments run their grasp trials
(`docs/faithful_acquisition.md`, sec. 6): there the engine's step dwarfs the same hooks.
Klamp't has no target: its step in contact costs 1-4 ms, so the harness's share is
small. The hooks read the engine once per step (`read_state`) and do their per-finger and
per-orifice arithmetic in plain floats; the forces are those of the array code to the bit
(`tests/harness/test_step_identity.py`). Interleaving makes the ratio insensitive to a load
that comes and goes: both sides of a pair see the same machine.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

from suctionbench.adapters import ENGINES
from suctionbench.harness.model.geometry import quat_to_matrix
from suctionbench.harness.trials.acquisition import AcquisitionTrial, prepare

STEPS = 1500
REPEATS = 3
BLOCK_STEPS = 100
"""Steps per timed block: a ratio per 0.1 s of the trial (closing, contact, hold alike)."""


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


def _interleaved_pass(trial, inputs) -> tuple[list[float], list[float]]:
    """One harness engine and one bare engine stepped in pairs; seconds per block of each.

    Step k of both, one right after the other (A B at even k, B A at odd k, so that neither
    always runs on the cache the other left), each timed alone: the two engines hold the same
    model in the same state with the same contacts at every step, and a load that slows the
    machine slows both alike.
    """
    harness_adapter, hooks = prepare(trial)
    bare_adapter, _ = prepare(trial)
    dt, clock = trial.timestep_s, time.perf_counter
    n_blocks = -(-len(inputs) // BLOCK_STEPS)
    harness_s, bare_s = [0.0] * n_blocks, [0.0] * n_blocks
    for step, (tau, forces) in enumerate(inputs):
        block = step // BLOCK_STEPS
        for part in (0, 1) if step % 2 == 0 else (1, 0):
            t0 = clock()
            if part == 0:
                hooks(step * dt)
                harness_adapter.step()
                harness_s[block] += clock() - t0
            else:
                bare_adapter.set_joint_torques(tau)
                for force in forces:
                    bare_adapter.apply_force(*force)
                bare_adapter.step()
                bare_s[block] += clock() - t0
    return harness_s, bare_s


def sections(trial) -> dict[str, float]:
    """Mean microseconds per step of each part of a harness step (the hooks' body, timed).

    The hooks of this trial (drag and suction, no finger drag, no friction switch) are, in
    order: one engine read, the tendon law, the joint torques written, the object's water
    forces (drag, four suction gaps and forces, each applied); then the engine's step.
    """
    adapter, hooks = prepare(trial)
    # the parts below are `HarnessHooks.__call__` for exactly these hooks
    assert hooks.finger_water is None and not hooks.switch_friction and hooks.water is not None
    clock, dt = time.perf_counter, trial.timestep_s
    names = ("read_state", "tendon_torques", "set_joint_torques", "water_forces", "engine_step")
    spent = dict.fromkeys(names, 0.0)
    water = hooks.water
    for step in range(STEPS):
        t0 = clock()
        q, qd, state, positions, normals = adapter.read_state("object", hooks.suction)
        t1 = clock()
        tau = hooks.tendon.torques(step * dt, q, qd)
        t2 = clock()
        adapter.set_joint_torques(tau)
        t3 = clock()
        water.apply_at(adapter, state, quat_to_matrix(state.quat_wxyz), positions, normals)
        t4 = clock()
        adapter.step()
        t5 = clock()
        for name, (a, b) in zip(
            names, ((t0, t1), (t1, t2), (t2, t3), (t3, t4), (t4, t5)), strict=True
        ):
            spent[name] += b - a
    return {name: value / STEPS * 1e6 for name, value in spent.items()}


SOLVERS = {"dart": [(), (("lcp_solver", "nsgs"),)]}
"""Solver settings measured per engine (default: the engine's own only)."""


def measure(engine: str, solver: tuple = ()) -> dict:
    """Ratios of harness to bare step time per block of `BLOCK_STEPS`, over `REPEATS` runs."""
    trial = AcquisitionTrial(
        engine=engine, condition="drag_suction", x_m=0.0, y_m=0.02, solver=solver
    )
    inputs = _recording_pass(trial)
    ratios, harness, bare = [], [], []
    for _ in range(REPEATS):
        h, b = _interleaved_pass(trial, inputs)
        ratios += [hs / bs for hs, bs in zip(h, b, strict=True)]
        harness += h
        bare += b
    q1, median, q3 = statistics.quantiles(ratios, n=4)
    return {
        "engine": engine,
        "solver": dict(solver),
        "bare_us_per_step": sum(bare) / (REPEATS * STEPS) * 1e6,
        "harness_us_per_step": sum(harness) / (REPEATS * STEPS) * 1e6,
        "ratio": median,
        "ratio_q1": q1,
        "ratio_q3": q3,
        "blocks": len(ratios),
        "sections_us_per_step": sections(trial),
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
        print(
            f"{'engine':12s} {'bare us/step':>13s} {'harness us/step':>16s} "
            f"{'ratio (median of blocks)':>25s} {'quartiles':>12s}"
        )
        for r in rows:
            label = r["engine"] + "".join(f" ({v})" for v in r["solver"].values())
            print(
                f"{label:12s} {r['bare_us_per_step']:13.1f} "
                f"{r['harness_us_per_step']:16.1f} {r['ratio']:25.2f} "
                f"{r['ratio_q1']:6.2f}-{r['ratio_q3']:.2f}"
            )
        print("\nharness step by part, us/step (one more, non-interleaved pass):")
        names = list(rows[0]["sections_us_per_step"])
        print(f"{'engine':12s} " + " ".join(f"{n:>17s}" for n in names))
        for r in rows:
            label = r["engine"] + "".join(f" ({v})" for v in r["solver"].values())
            parts = r["sections_us_per_step"]
            print(f"{label:12s} " + " ".join(f"{parts[n]:17.1f}" for n in names))
    return 0


if __name__ == "__main__":
    sys.exit(main())
