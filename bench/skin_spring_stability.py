"""Can each engine hold a stiff fingertip-skin spring on a 2 g pad? A 1-DOF probe per mechanism.

The paper's orifice is "surrounded by a soft rubber skin" that complies with surfaces and damps
bouncing (Sec. II-B, Fig. 3c). Modelled as a prismatic joint between a fingertip pad (about 2 g)
and its distal link, along the pad normal, with a spring k (700 to 1e5 N/m: from MuJoCo's
default contact softness on the tube to rigid) and a damper c, it must hold at the shipped 1 ms
step in every engine, where an explicit spring on 2 g stops at about 8e3 N/m. This bench
builds, per engine and mechanism, a tiny model from a URDF or MJCF string written to a
temporary directory: a fixed base, a pad body of mass m on a prismatic joint along
z, no gravity, no contacts, spring rest position 0. The pad starts 1 mm out and runs free for
0.5 s; then a constant 1 N acts along the joint for 1.5 s. Per (engine, mechanism, k, c, h) it
reports whether the pad stayed bounded (|q| < 1 m and finite throughout), the static stiffness
1 N / (mean deflection over the last 0.2 s) and its relative error against k, and the settling
time of the initial 1 mm (the time after which |q| stays below 1 % of 1 mm during the free
phase; "-" when it never does in 0.5 s).

    .venv/bin/python bench/skin_spring_stability.py [--k 700,1e4,1e5] [--c 0,5,60]
        [--h 0.001,0.0005] [--mass-kg 0.002] [--engines mujoco,dart,pybullet,klampt]
        [--klampt-substeps 4] [--json]

Stability rule (the "pred" column). Semi-implicit Euler on m q'' = -k q - c q', step h:
- Stiffness explicit, damping implicit: v+ = (m v - h k q) / (m + c h), q+ = q + h v+. The step
  map has det = m / (m + c h) and trace = 1 + (m - h^2 k) / (m + c h); Jury's test
  |trace| < 1 + det gives: stable iff k h^2 < 4 m + 2 c h.
- Both explicit: v+ = v - h (k q + c v) / m. det = 1 - c h / m, trace = 2 - (k h^2 + c h) / m;
  stable iff k h^2 + 2 c h < 4 m.
- Both implicit (backward Euler on the spring-damper): unconditionally stable.
With c = 0 the first two are marginal (a bounded, undamped oscillation). For 2 g at 1 ms,
explicit stiffness stops at about 8e3 N/m.

Mechanisms, with the sources they rest on:
- mujoco/implicitfast: joint `stiffness`, `damping`, `springref` under `integrator="implicitfast"`.
  Only velocity derivatives enter the implicit term, so stiffness is explicit and damping
  implicit (MuJoCo docs, Computation > Integrators, and XMLreference `option/integrator`).
- mujoco/discrete: the same joint under `integrator="discrete"` with the Newton solver, which
  solves with M + h D + h^2 K, so joint stiffness is implicit too (same docs; changelog 3.13.0).
- dart/joint_spring: PrismaticJoint `setSpringStiffness`, `setRestPosition`,
  `setDampingCoefficient`, implicit in DART (dart/dynamics/detail/GenericJoint.hpp:
  `updateInvProjArtInertiaImplicitDynamic` adds h c + h^2 k, `updateTotalForceDynamic` uses
  -k (q - q0 + h v) - c v).
- pybullet/position_motor: a POSITION_CONTROL motor set every step with positionGain
  kp = k h^2 / (m + c h) and velocityGain kd = c h / (m + c h), m the pad mass. The motor is a
  velocity-level constraint row with rhs kp (q_t - q) / h + kd (v_t - v) (bullet3
  src/BulletDynamics/Featherstone/btMultiBodyJointMotor.h), which is implicit damping with
  explicit stiffness: stable iff kp < 4 - 2 kd, the first rule above.
- klampt/pid: `setPIDGains([k], [0], [c])` toward 0. The PID torque is computed from the ODE state
  on every sim step and applied explicitly (Klampt Cpp/Simulation/SimRobotController.cpp), so
  the second rule applies with the sim step h_s; `klampt/pid/sub<N>` runs `setSimStep(h / N)`
  inside `simulate(h)`.

Reading the table: with c = 0 an explicit-stiffness mechanism never loses the initial 1 mm
oscillation, so its settle time is "-" and its static stiffness is biased by that residual
oscillation (sampled at h), not by the spring. Implicit mechanisms damp it numerically: at
h sqrt(k / m) >> 1 the pad comes to rest within a few steps, so their pad dynamics are
overdamped even where the static stiffness is exact. Klamp't's C++ code prints to stdout
while loading; file descriptor 1 goes to stderr during the runs to keep the table and JSON clean.

Checked at mujoco 4.0.1, pybullet 3.2.7, dartpy 6.20.0 and klampt 0.10.1: on the default grid
(108 probes, about 10 s on 2 shared cores) every probe's "bounded" matched its "pred".
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

INITIAL_Q_M = 1e-3
FORCE_N = 1.0
FREE_S = 0.5
LOADED_S = 1.5
AVERAGE_S = 0.2
SETTLE_FRACTION = 0.01
BOUND_M = 1.0
JOINT_LIMIT_M = 10.0
EFFORT_N = 1e6

PAD_URDF = """<robot name="skin_probe">
  <link name="world"/>
  <link name="base">
    <inertial><mass value="1"/>
      <inertia ixx="1e-3" iyy="1e-3" izz="1e-3" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="fix" type="fixed">
    <parent link="world"/><child link="base"/><origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="pad">
    <inertial><mass value="{mass_kg}"/>
      <inertia ixx="1e-8" iyy="1e-8" izz="1e-8" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="skin" type="prismatic">
    <parent link="base"/><child link="pad"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-{limit_m}" upper="{limit_m}" effort="{effort_n}" velocity="1e6"/>
    <dynamics damping="0" friction="0"/>
  </joint>
</robot>
"""

PAD_MJCF = """<mujoco model="skin_probe">
  <option timestep="{timestep_s}" integrator="{integrator}" solver="Newton" gravity="0 0 0"/>
  <worldbody>
    <body name="pad">
      <joint name="skin" type="slide" axis="0 0 1" stiffness="{stiffness_n_per_m}"
             damping="{damping_n_s_per_m}" springref="0"/>
      <inertial pos="0 0 0" mass="{mass_kg}" diaginertia="1e-8 1e-8 1e-8"/>
    </body>
  </worldbody>
</mujoco>
"""


@dataclass(frozen=True)
class Case:
    """One probe: the spring, the damper, the step and the pad mass."""

    stiffness_n_per_m: float
    damping_n_s_per_m: float
    timestep_s: float
    mass_kg: float

    @property
    def steps(self) -> tuple[int, int]:
        """Steps in the free phase and in the loaded phase."""
        return round(FREE_S / self.timestep_s), round(LOADED_S / self.timestep_s)


@dataclass
class Result:
    engine: str
    mechanism: str
    stiffness_n_per_m: float
    damping_n_s_per_m: float
    timestep_s: float
    predicted_stable: bool
    bounded: bool
    max_abs_q_m: float
    static_stiffness_n_per_m: float | None
    stiffness_rel_error: float | None
    settling_time_s: float | None
    wall_s: float


# A stepper takes the applied joint force (N) and returns the joint position (m) after one step.
Stepper = Callable[[float], float]


def write_urdf(tmp: Path, mass_kg: float) -> Path:
    path = tmp / f"pad_{mass_kg:g}.urdf"
    if not path.exists():
        path.write_text(PAD_URDF.format(mass_kg=mass_kg, limit_m=JOINT_LIMIT_M, effort_n=EFFORT_N))
    return path


def stable_explicit_stiffness(case: Case) -> bool:
    """Stiffness explicit, damping implicit: k h^2 < 4 m + 2 c h."""
    h = case.timestep_s
    return case.stiffness_n_per_m * h**2 < 4 * case.mass_kg + 2 * case.damping_n_s_per_m * h


def stable_both_explicit(case: Case, timestep_s: float) -> bool:
    """Stiffness and damping explicit: k h^2 + 2 c h < 4 m."""
    h = timestep_s
    return case.stiffness_n_per_m * h**2 + 2 * case.damping_n_s_per_m * h < 4 * case.mass_kg


# --- MuJoCo -------------------------------------------------------------------------------------


def mujoco_stepper(case: Case, tmp: Path, integrator: str) -> Stepper:
    import mujoco

    path = tmp / f"pad_{integrator}.xml"
    path.write_text(
        PAD_MJCF.format(
            timestep_s=case.timestep_s,
            integrator=integrator,
            stiffness_n_per_m=case.stiffness_n_per_m,
            damping_n_s_per_m=case.damping_n_s_per_m,
            mass_kg=case.mass_kg,
        )
    )
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    data.qpos[0] = INITIAL_Q_M

    def step(force_n: float) -> float:
        data.qfrc_applied[0] = force_n
        mujoco.mj_step(model, data)
        return float(data.qpos[0])

    return step


# --- DART ---------------------------------------------------------------------------------------


def dart_stepper(case: Case, tmp: Path) -> Stepper:
    import dartpy as dart

    loader = dart.utils.DartLoader()
    options = loader.getOptions()
    options.mDefaultRootJointType = dart.utils.DartLoaderRootJointType.FIXED
    loader.setOptions(options)
    skeleton = loader.parseSkeleton(str(write_urdf(tmp, case.mass_kg)))
    joint = skeleton.getJoint("skin")
    joint.setSpringStiffness(0, case.stiffness_n_per_m)
    joint.setRestPosition(0, 0.0)
    joint.setDampingCoefficient(0, case.damping_n_s_per_m)
    joint.setPosition(0, INITIAL_Q_M)
    world = dart.simulation.World()
    world.setGravity([0.0, 0.0, 0.0])
    world.setTimeStep(case.timestep_s)
    world.addSkeleton(skeleton)

    def step(force_n: float) -> float:
        joint.setForce(0, force_n)
        world.step()
        return float(joint.getPosition(0))

    return step


# --- PyBullet -----------------------------------------------------------------------------------


def pybullet_gains(case: Case) -> tuple[float, float]:
    """positionGain and velocityGain that make the motor row k and c with implicit damping."""
    h, m, c = case.timestep_s, case.mass_kg, case.damping_n_s_per_m
    return case.stiffness_n_per_m * h**2 / (m + c * h), c * h / (m + c * h)


def pybullet_stepper(case: Case, tmp: Path, clients: list[int]) -> Stepper:
    import pybullet as pb

    client = pb.connect(pb.DIRECT)
    clients.append(client)
    pb.setGravity(0, 0, 0, physicsClientId=client)
    pb.setPhysicsEngineParameter(
        fixedTimeStep=case.timestep_s, numSubSteps=0, physicsClientId=client
    )
    body = pb.loadURDF(
        str(write_urdf(tmp, case.mass_kg)), useFixedBase=True, physicsClientId=client
    )
    joint = next(
        j
        for j in range(pb.getNumJoints(body, physicsClientId=client))
        if pb.getJointInfo(body, j, physicsClientId=client)[1] == b"skin"
    )
    pb.changeDynamics(
        body,
        joint,
        linearDamping=0,
        angularDamping=0,
        jointDamping=0,
        maxJointVelocity=1e6,
        physicsClientId=client,
    )
    pb.resetJointState(body, joint, INITIAL_Q_M, 0.0, physicsClientId=client)
    kp, kd = pybullet_gains(case)

    def step(force_n: float) -> float:
        pb.setJointMotorControl2(
            body,
            joint,
            pb.POSITION_CONTROL,
            targetPosition=0.0,
            targetVelocity=0.0,
            positionGain=kp,
            velocityGain=kd,
            force=EFFORT_N,
            physicsClientId=client,
        )
        if force_n:
            pb.applyExternalForce(
                body, joint, [0, 0, force_n], [0, 0, 0], pb.LINK_FRAME, physicsClientId=client
            )
        pb.stepSimulation(physicsClientId=client)
        return float(pb.getJointState(body, joint, physicsClientId=client)[0])

    return step


# --- Klamp't ------------------------------------------------------------------------------------


def klampt_stepper(case: Case, tmp: Path, substeps: int) -> Stepper:
    import klampt
    from klampt import Simulator, WorldModel

    klampt.set_log_level("WARN")
    world = WorldModel()
    if world.loadElement(str(write_urdf(tmp, case.mass_kg))) < 0:
        raise RuntimeError("Klamp't could not load the probe URDF")
    robot = world.robot(0)
    pad = robot.link("pad")
    config = robot.getConfig()
    config[pad.index] = INITIAL_Q_M
    robot.setConfig(config)
    sim = Simulator(world)
    sim.setGravity([0.0, 0.0, 0.0])
    sim.setSimStep(case.timestep_s / substeps)
    sim.setSetting("adaptiveTimeStepping", "0")
    for setting in ("instabilityConstantEnergyThreshold", "instabilityMaxEnergyThreshold"):
        sim.setSetting(setting, "1e300")
    controller = sim.controller(0)
    drivers = robot.numDrivers()
    controller.setPIDGains(
        [case.stiffness_n_per_m] * drivers, [0.0] * drivers, [case.damping_n_s_per_m] * drivers
    )
    controller.setPIDCommand([0.0] * robot.numLinks(), [0.0] * robot.numLinks())
    body = sim.body(pad)

    def step(force_n: float) -> float:
        if force_n:
            body.applyForceAtCOMLocalPoint([0.0, 0.0, force_n], [0.0, 0.0, 0.0])
        sim.simulate(case.timestep_s)
        return float(sim.getActualConfig(0)[pad.index])

    return step


# --- The probe ----------------------------------------------------------------------------------


def trajectory(step: Stepper, case: Case) -> np.ndarray:
    """Joint positions after each step; cut short (last entry unbounded) once it leaves bounds."""
    free, loaded = case.steps
    q = np.empty(free + loaded)
    for i in range(free + loaded):
        q[i] = step(FORCE_N if i >= free else 0.0)
        if not (math.isfinite(q[i]) and abs(q[i]) < BOUND_M):
            return q[: i + 1]
    return q


def settling_time_s(q_free: np.ndarray, timestep_s: float) -> float | None:
    """Time after which |q| stays under 1 % of the initial offset; None if it never does."""
    above = np.flatnonzero(np.abs(q_free) >= SETTLE_FRACTION * INITIAL_Q_M)
    if len(above) == 0:
        return timestep_s
    if above[-1] == len(q_free) - 1:
        return None
    return float((above[-1] + 2) * timestep_s)


def measure(
    engine: str, mechanism: str, case: Case, predicted: bool, make: Callable[[], Stepper]
) -> Result:
    start = time.perf_counter()
    q = trajectory(make(), case)
    wall_s = time.perf_counter() - start
    free, loaded = case.steps
    bounded = len(q) == free + loaded and bool(np.all(np.abs(q) < BOUND_M))
    stiffness = error = settle = None
    if bounded:
        mean_q_m = float(np.mean(q[-round(AVERAGE_S / case.timestep_s) :]))
        stiffness = FORCE_N / mean_q_m if mean_q_m else math.inf
        error = stiffness / case.stiffness_n_per_m - 1.0
        settle = settling_time_s(q[:free], case.timestep_s)
    finite = q[np.isfinite(q)]
    return Result(
        engine=engine,
        mechanism=mechanism,
        stiffness_n_per_m=case.stiffness_n_per_m,
        damping_n_s_per_m=case.damping_n_s_per_m,
        timestep_s=case.timestep_s,
        predicted_stable=predicted,
        bounded=bounded,
        max_abs_q_m=float(np.max(np.abs(finite))) if len(finite) else math.inf,
        static_stiffness_n_per_m=stiffness,
        stiffness_rel_error=error,
        settling_time_s=settle,
        wall_s=wall_s,
    )


def probes(engine: str, case: Case, tmp: Path, substeps: int, clients: list[int]):
    """(mechanism, predicted stable, stepper factory) for each mechanism of `engine`."""
    h = case.timestep_s
    if engine == "mujoco":
        yield (
            "implicitfast",
            stable_explicit_stiffness(case),
            lambda: mujoco_stepper(case, tmp, "implicitfast"),
        )
        yield "discrete", True, lambda: mujoco_stepper(case, tmp, "discrete")
    elif engine == "dart":
        yield "joint_spring", True, lambda: dart_stepper(case, tmp)
    elif engine == "pybullet":
        yield (
            "position_motor",
            stable_explicit_stiffness(case),
            lambda: pybullet_stepper(case, tmp, clients),
        )
    elif engine == "klampt":
        yield "pid", stable_both_explicit(case, h), lambda: klampt_stepper(case, tmp, 1)
        if substeps > 1:
            yield (
                f"pid/sub{substeps}",
                stable_both_explicit(case, h / substeps),
                lambda: klampt_stepper(case, tmp, substeps),
            )
    else:
        raise ValueError(f"unknown engine {engine!r}")


@contextlib.contextmanager
def stdout_to_stderr() -> Iterator[None]:
    """Send file descriptor 1 to stderr, so the engines' C-level chatter stays out of the table."""
    sys.stdout.flush()
    saved = os.dup(1)
    os.dup2(2, 1)
    try:
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)


def run_all(engines: list[str], cases: list[Case], substeps: int, tmp: Path) -> list[Result]:
    results: list[Result] = []
    clients: list[int] = []
    with stdout_to_stderr():
        try:
            for engine in engines:
                for case in cases:
                    for mechanism, predicted, make in probes(engine, case, tmp, substeps, clients):
                        results.append(measure(engine, mechanism, case, predicted, make))
                        _disconnect(clients)
        finally:
            _disconnect(clients)
    return results


def _disconnect(clients: list[int]) -> None:
    if not clients:
        return
    import pybullet as pb

    while clients:
        pb.disconnect(physicsClientId=clients.pop())


# --- Output -------------------------------------------------------------------------------------


def _fmt(value: float | None, spec: str, none: str = "-") -> str:
    return none if value is None else format(value, spec)


def markdown(results: list[Result]) -> str:
    header = (
        "| engine | mechanism | k (N/m) | c (N s/m) | h (ms) | pred | bounded | max abs q (m) "
        "| static k (N/m) | rel. error | settle (s) |"
    )
    lines = [header, "|" + "---|" * 11]
    for r in results:
        lines.append(
            f"| {r.engine} | {r.mechanism} | {r.stiffness_n_per_m:g} | {r.damping_n_s_per_m:g} "
            f"| {r.timestep_s * 1e3:g} | {'stable' if r.predicted_stable else 'unstable'} "
            f"| {'yes' if r.bounded else 'NO'} | {r.max_abs_q_m:.3g} "
            f"| {_fmt(r.static_stiffness_n_per_m, '.5g')} "
            f"| {_fmt(r.stiffness_rel_error, '+.2e')} | {_fmt(r.settling_time_s, '.4f')} |"
        )
    return "\n".join(lines)


def floats(text: str) -> list[float]:
    return [float(x) for x in text.split(",") if x]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--k", type=floats, default=floats("700,1e4,1e5"), help="N/m")
    parser.add_argument("--c", type=floats, default=floats("0,5,60"), help="N s/m")
    parser.add_argument("--h", type=floats, default=floats("0.001,0.0005"), help="step, s")
    parser.add_argument("--mass-kg", type=float, default=0.002)
    parser.add_argument("--engines", default="mujoco,dart,pybullet,klampt")
    parser.add_argument("--klampt-substeps", type=int, default=4)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    cases = [Case(k, c, h, args.mass_kg) for h in args.h for k in args.k for c in args.c]
    with tempfile.TemporaryDirectory(prefix="skin_probe_") as tmp:
        results = run_all(args.engines.split(","), cases, args.klampt_substeps, Path(tmp))
    if args.json:
        print(json.dumps({"mass_kg": args.mass_kg, "results": [asdict(r) for r in results]}))
    else:
        print(f"Skin spring probe: pad {args.mass_kg * 1e3:g} g, 1 mm release, then 1 N.\n")
        print(markdown(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
