"""The skin's mechanism in the articulated hand, per engine: which integration of the pad's
spring-damper keeps its statics exact, and what a grasp does with the shipped one.

`bench/skin_spring_stability.py` probes a lone pad on a prismatic joint; this bench puts the
skin where it works, in the hand (`hand.skin: true`, `harness.model.skin`), two ways:

* `press`: the hand open with every finger held on its stops (the preload torques doubled),
  the object out of reach, the pads free for 0.2 s, then 1 N along each pad's inward normal
  for 0.4 s. Reported: the pads' largest excursion while free (a mechanism that needs no load
  to move is wrong) and the mean deflection over the last 0.1 s against F / k.
* `grasp`: the centred 48 mm PVC tube of Sec. IV-A (drag and suction), full hold, contact
  `stiff`: the outcome, the tendon tension and each pad's final deflection.
* `probe`: the contact probe with the skin (`harness.trials.skin_probe`) on the plate and on
  the tube at 0.5, 1 and 2 N, contact `stiff`: the orifice's resting gap and the fingertip's
  stiffness (skin and contact in series).

Mechanisms (`press` only; `grasp` runs the shipped one):

* `harness`: the shipped one: -k q - c qd added to the joint torques, explicit, at the skin's
  step (`harness.model.skin.skin_timestep_s`);
* `native`: the engine's own joint spring and damper at 1 ms, where it has one: MuJoCo's joint
  `stiffness` / `damping` (damping implicit under implicitfast), DART's `setSpringStiffness` /
  `setDampingCoefficient` (both implicit), PyBullet's POSITION_CONTROL motor with
  kp = k h^2 / (m + c h), kd = c h / (m + c h) (bench/skin_spring_stability.py); Klamp't has
  none.

    .venv/bin/python bench/skin_mechanism.py [--engines mujoco,pybullet,dart,klampt]
        [--stiffness-n-per-m 7900] [--json OUT.json]

The defaults take about 3 CPU-minutes (DART's and Klamp't's grasps are most of it).
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import json
import math
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

from suctionbench.harness.model.hand import HandMechanics
from suctionbench.harness.model.scene import BodyState
from suctionbench.harness.model.skin import pad_masses_kg
from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.runs.experiments import expand
from suctionbench.harness.runs.schema import load_experiment
from suctionbench.harness.trials import acquisition

ENGINES = ("mujoco", "pybullet", "dart", "klampt")
PRESS_N = 1.0
FREE_S = 0.2
PRESSED_S = 0.4
AVERAGE_S = 0.1
NATIVE_STEP_S = 1e-3
NATIVE = ("mujoco", "pybullet", "dart")
NATIVE_STABLE_DAMPING_RATIO = 1.0
"""The native mechanisms again at critical damping, where MuJoCo's and PyBullet's hold at
1 ms (implicit damping, explicit stiffness: omega h < 2 zeta + 2 sqrt(zeta^2 + 1) = 4.83)."""


@contextlib.contextmanager
def _quiet_stdout():
    """Klamp't prints while loading: file descriptor 1 goes to stderr meanwhile."""
    sys.stdout.flush()
    saved = os.dup(1)
    os.dup2(2, 1)
    try:
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)


def _experiment(stiffness_n_per_m: float, full_hold=False, damping_ratio=None):
    data = yaml.safe_load((EXPERIMENTS_DIR / "pvc_tube_grid.yaml").read_text())
    data.pop("profiles", None)
    data["hand"] = {"skin": True, "mechanics": {"skin_stiffness_n_per_m": stiffness_n_per_m}}
    if damping_ratio is not None:
        data["hand"]["mechanics"]["skin_damping_ratio"] = damping_ratio
    data["contact"] = "stiff"
    if full_hold:
        data["timing"]["end_when_settled"] = False
    path = Path(tempfile.mkdtemp()) / "skin_bench.yaml"
    path.write_text(yaml.safe_dump(data))
    return load_experiment(path)


def _centred(exp, engine: str, condition: str):
    return next(
        t
        for t in expand(exp)
        if t.engine == engine and t.condition == condition and t.x_m == 0.0 and t.y_m == 0.0
    )


def _make_native(adapter, hooks, trial) -> None:
    """Hand the skin to the engine's own joint spring-damper; the harness adds nothing."""
    hand = hooks.scene.hand
    skin = hooks.skin
    k, h = skin.stiffness_n_per_m, trial.timestep_s
    for name, c, mass in zip(
        hand.skin_joint_names, skin.damping_ns_per_m, pad_masses_kg(hand), strict=True
    ):
        if trial.engine == "mujoco":
            m = adapter.model
            jid = m.joint(name).id
            m.jnt_stiffness[jid] = k
            m.qpos_spring[m.jnt_qposadr[jid]] = 0.0
            m.dof_damping[m.jnt_dofadr[jid]] = c
        elif trial.engine == "dart":
            joint = adapter._hand.getJoint(name)
            joint.setSpringStiffness(0, k)
            joint.setRestPosition(0, 0.0)
            joint.setDampingCoefficient(0, c)
        elif trial.engine == "pybullet":
            import pybullet as pb

            row = hand.joint_names.index(name)
            j = adapter._joint_index[row]
            pb.setJointMotorControl2(
                adapter._hand,
                j,
                pb.POSITION_CONTROL,
                targetPosition=0.0,
                targetVelocity=0.0,
                positionGain=k * h * h / (mass + c * h),
                velocityGain=c * h / (mass + c * h),
                force=1e3,
                physicsClientId=adapter._cid,
            )
    if trial.engine == "pybullet":
        _restrict_pybullet_torques(adapter, hand)  # the motors stay on the skins
    hooks.skin = None


def press(
    engine: str, mechanism: str, stiffness_n_per_m: float, damping_ratio: float | None = None
) -> dict:
    """The `press` case (module docstring) of one engine and mechanism; `damping_ratio`
    replaces the skin's (None: the shipped one)."""
    exp = _experiment(stiffness_n_per_m, damping_ratio=damping_ratio)
    trial = _centred(exp, engine, "no_hydro")
    if mechanism == "native":  # the engine's own mechanism, at the step it is meant to hold
        trial = dataclasses.replace(trial, timestep_s=NATIVE_STEP_S)
    with _quiet_stdout():
        adapter, hooks = acquisition.prepare(trial)
    skin = hooks.skin
    mechanics = HandMechanics.load(**exp.hand.mechanics)
    hand = hooks.scene.hand
    if mechanism == "native":
        _make_native(adapter, hooks, trial)
    state = adapter.body_state("object")
    far = BodyState(np.array([0.0, 0.5, 0.0]), state.quat_wxyz, np.zeros(3), np.zeros(3))
    adapter.set_body_state("object", far)
    idx = [hand.joint_names.index(n) for n in hand.skin_joint_names]
    pads = [hand.distal_link_names[i] for i in range(len(hand.frame_names))]
    dt = trial.timestep_s
    free_steps, pressed_steps = round(FREE_S / dt), round(PRESSED_S / dt)
    average_steps = round(AVERAGE_S / dt)
    tendon = hooks.tendon
    qs = []
    t0 = time.process_time()
    for step_i in range(free_steps + pressed_steps):
        q, qd = adapter.joint_state()
        tau = -2.0 * tendon.spring_torque(q)
        tau[idx] = 0.0
        if skin is not None and hooks.skin is not None:
            skin.add_to(tau, q, qd)
        adapter.set_joint_torques(tau)
        if step_i >= free_steps:
            positions, rotations = adapter.frame_poses()
            for p, r, pad in zip(positions, rotations, pads, strict=True):
                adapter.apply_force(pad, -PRESS_N * r[:, 2], p)
        adapter.step()
        qs.append(adapter.joint_state()[0][idx])
    q = np.array(qs)
    expected = -PRESS_N / mechanics.skin_stiffness_n_per_m
    deflection = float(np.mean(q[-average_steps:]))
    return {
        "case": "press",
        "engine": engine,
        "mechanism": mechanism,
        "stiffness_n_per_m": stiffness_n_per_m,
        "damping_ratio": mechanics.skin_damping_ratio,
        "timestep_s": dt,
        "free_excursion_um": float(np.abs(q[:free_steps]).max() * 1e6),
        "deflection_um": deflection * 1e6,
        "expected_um": expected * 1e6,
        "ratio": deflection / expected,
        "finite": bool(np.isfinite(q).all()),
        "cpu_s": time.process_time() - t0,
    }


def _restrict_pybullet_torques(adapter, hand) -> None:
    """Torque control on every joint but the skins (their motors stay)."""
    from functools import partial

    import pybullet as pb

    skin_rows = {hand.joint_names.index(n) for n in hand.skin_joint_names}
    rows = [i for i in range(len(hand.joint_names)) if i not in skin_rows]
    call = partial(
        pb.setJointMotorControlArray,
        adapter._hand,
        [adapter._joint_index[i] for i in rows],
        pb.TORQUE_CONTROL,
        physicsClientId=adapter._cid,
    )

    def set_torques(tau):
        call(forces=[float(tau[i]) for i in rows])

    adapter.set_joint_torques = set_torques


def grasp(engine: str, stiffness_n_per_m: float) -> dict:
    """The `grasp` case (module docstring) with the shipped mechanism."""
    exp = _experiment(stiffness_n_per_m, full_hold=True)
    trial = _centred(exp, engine, "drag_suction")
    finals = {}
    original = acquisition.HarnessHooks.__call__

    def watched(self, t_s):
        out = original(self, t_s)
        finals["hooks"] = self
        return out

    acquisition.HarnessHooks.__call__ = watched
    t0 = time.process_time()
    try:
        with _quiet_stdout():
            result = acquisition.run_acquisition(trial)
    finally:
        acquisition.HarnessHooks.__call__ = original
    hooks = finals["hooks"]
    hand = hooks.scene.hand
    q, _ = hooks.adapter.joint_state()
    deflections = [float(q[hand.joint_names.index(n)]) for n in hand.skin_joint_names]
    k = hooks.skin.stiffness_n_per_m
    return {
        "case": "grasp",
        "engine": engine,
        "mechanism": "harness",
        "stiffness_n_per_m": stiffness_n_per_m,
        "timestep_s": trial.timestep_s,
        "outcome": result.outcome,
        "tension_n": [round(float(t), 2) for t in hooks.tendon.tension_n],
        "pad_deflection_mm": [round(d * 1e3, 4) for d in deflections],
        "pad_force_n": [round(-k * d, 3) for d in deflections],
        "cpu_s": time.process_time() - t0,
    }


def probe(engine: str, surface: str, force_n: float, stiffness_n_per_m: float) -> dict:
    """The contact probe with the skin (`harness.trials.skin_probe`) on the stiff contact."""
    from suctionbench.adapters.contact_profiles import contact_settings
    from suctionbench.harness.trials.contact_probe import ContactProbeTrial, run_contact_probe

    exp = _experiment(stiffness_n_per_m)
    mechanics = HandMechanics.load(**exp.hand.mechanics)
    trial = ContactProbeTrial(
        engine=engine,
        surface=surface,
        normal_force_n=force_n,
        timestep_s=_centred(exp, engine, "no_hydro").timestep_s,
        solver=tuple(sorted(contact_settings("stiff", engine).items())),
        skin_stiffness_n_per_m=mechanics.skin_stiffness_n_per_m,
        skin_damping_ratio=mechanics.skin_damping_ratio,
    )
    t0 = time.process_time()
    with _quiet_stdout():
        result = run_contact_probe(trial)
    return {
        "case": "probe",
        "engine": engine,
        "surface": surface,
        "normal_force_n": force_n,
        "stiffness_n_per_m": stiffness_n_per_m,
        "timestep_s": trial.timestep_s,
        "outcome": result.outcome,
        "resting_gap_mm": result.resting_gap_m * 1e3,
        "probe_stiffness_n_per_m": result.normal_stiffness_n_per_m,
        "cpu_s": time.process_time() - t0,
    }


PROBE_SURFACES = ("plate", "tube")
PROBE_FORCES_N = (0.5, 1.0, 2.0)


def run(engines, stiffness_n_per_m: float) -> list[dict]:
    rows = []
    for engine in engines:
        rows.append(press(engine, "harness", stiffness_n_per_m))
        if engine in NATIVE:
            rows.append(press(engine, "native", stiffness_n_per_m))
            rows.append(press(engine, "native", stiffness_n_per_m, NATIVE_STABLE_DAMPING_RATIO))
    for engine in engines:
        rows.append(grasp(engine, stiffness_n_per_m))
    for engine in engines:
        for surface in PROBE_SURFACES:
            for force in PROBE_FORCES_N:
                rows.append(probe(engine, surface, force, stiffness_n_per_m))
    return rows


def _num(value: float, fmt: str) -> str:
    """A number, or "diverged" where the pad ran away (non-finite or beyond 1 m)."""
    return format(value, fmt) if math.isfinite(value) and abs(value) < 1e6 else "diverged"


def render(rows: list[dict]) -> str:
    """The two tables, Markdown."""
    out = [
        "| engine | mechanism | zeta | step (ms) | free excursion (um) | deflection (um) | "
        "F / k (um) | ratio |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in (r for r in rows if r["case"] == "press"):
        out.append(
            f"| {r['engine']} | {r['mechanism']} | {r['damping_ratio']:g} | "
            f"{r['timestep_s'] * 1e3:g} | {_num(r['free_excursion_um'], '.1f')} | "
            f"{_num(r['deflection_um'], '.1f')} | {r['expected_um']:.1f} | "
            f"{_num(r['ratio'], '.3f')} |"
        )
    out += [
        "",
        "| engine | step (ms) | outcome | tension (N) | pad force (N) |",
        "|---|---|---|---|---|",
    ]
    for r in (r for r in rows if r["case"] == "grasp"):
        forces = ", ".join(f"{f:.2f}" for f in r["pad_force_n"])
        tension = ", ".join(f"{t:g}" for t in r["tension_n"])
        out.append(
            f"| {r['engine']} | {r['timestep_s'] * 1e3:g} | {r['outcome']} | {tension} | {forces} |"
        )
    out += [
        "",
        "| engine | surface | press (N) | step (ms) | outcome | resting gap (mm) | "
        "stiffness (N/m) |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in (r for r in rows if r["case"] == "probe"):
        out.append(
            f"| {r['engine']} | {r['surface']} | {r['normal_force_n']:g} | "
            f"{r['timestep_s'] * 1e3:g} | {r['outcome']} | {_num(r['resting_gap_mm'], '+.4f')} | "
            f"{_num(r['probe_stiffness_n_per_m'], '.0f')} |"
        )
    return "\n".join(out)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--engines", default=",".join(ENGINES))
    parser.add_argument("--stiffness-n-per-m", type=float, default=None)
    parser.add_argument("--json", type=Path, default=None, help="write the rows here")
    args = parser.parse_args(argv)
    k = args.stiffness_n_per_m or HandMechanics.load().skin_stiffness_n_per_m
    if not (k > 0 and math.isfinite(k)):
        parser.error("--stiffness-n-per-m must be a positive number")
    out = args.json.resolve() if args.json else None
    # MuJoCo writes MUJOCO_LOG.TXT into the working folder when the native case diverges
    with contextlib.chdir(tempfile.mkdtemp()):
        rows = run([e for e in args.engines.split(",") if e], k)
    print(render(rows))
    if out:
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps({"rows": rows}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
