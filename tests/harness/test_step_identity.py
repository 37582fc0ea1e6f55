"""Issue 12 point 4: the cheaper per-step hooks give the same trials to the bit.

The hooks (`harness.trials.acquisition.HarnessHooks`, `harness.model.hand`,
`harness.model.tendon_drive`, `harness.model.water`, the adapters' `read_state`) were rewritten
for speed (`bench/step_overhead.py`); these trials' outcome numbers and every engine input of
their steps are compared, exactly, with those the harness gave before
(`step_identity_expectations.py`).
"""

from __future__ import annotations

import hashlib

import numpy as np
import pytest
from step_identity_expectations import CASES, EXPECTED, RECORDED_ON

from suctionbench.harness.model.hand_model import FINGERS
from suctionbench.harness.trials.acquisition import AcquisitionTrial, prepare, run_acquisition

_STEPS = 1500
_PARAMS = [pytest.param(*key.split("/"), id=key) for key in EXPECTED]
_FLAGS_THAT_PICK_KERNELS = ("avx2", "avx512f", "amx_tile")


def machine_fingerprint() -> dict:
    """The BLAS build and the CPU features and model, as `RECORDED_ON` gives them."""
    blas = np.show_config(mode="dicts")["Build Dependencies"]["blas"]
    flags: set[str] = set()
    model = ""
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as cpuinfo:
            for line in cpuinfo:
                if line.startswith("flags") and not flags:
                    flags = set(line.split(":", 1)[1].split())
                elif line.startswith("model name") and not model:
                    model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    return {
        "blas": blas.get("openblas configuration", blas.get("name")),
        "cpu_flags": tuple(f for f in _FLAGS_THAT_PICK_KERNELS if f in flags),
        "cpu_model": model,
    }


# Bit-exact numbers hold only where they were recorded: elsewhere the BLAS may choose other
# kernels and round the harness's small products differently (the module docstring of
# step_identity_expectations.py); re-record them there from commit ae7faeb.
pytestmark = pytest.mark.skipif(
    machine_fingerprint() != RECORDED_ON,
    reason=f"recorded on {RECORDED_ON}, this machine is {machine_fingerprint()}",
)


def inputs_digest(trial: AcquisitionTrial, steps: int = _STEPS) -> str:
    """sha256 of every torque vector, applied force and friction change the hooks hand the
    engine over `steps` steps, in order (float64 bytes)."""
    adapter, hooks = prepare(trial)
    digest = hashlib.sha256()
    apply_force, set_torques = adapter.apply_force, adapter.set_joint_torques
    set_friction = adapter.set_pair_friction

    def recording_apply_force(target, force_n, point_m, torque_nm=None):
        digest.update(target.encode())
        digest.update(np.asarray(force_n, float).tobytes())
        digest.update(np.asarray(point_m, float).tobytes())
        if torque_nm is not None:
            digest.update(np.asarray(torque_nm, float).tobytes())
        apply_force(target, force_n, point_m, torque_nm)

    def recording_set_torques(tau):
        digest.update(np.asarray(tau, float).tobytes())
        set_torques(tau)

    def recording_set_friction(a, b, mu):
        digest.update(f"{a}{b}{mu!r}".encode())
        set_friction(a, b, mu)

    adapter.apply_force = recording_apply_force
    adapter.set_joint_torques = recording_set_torques
    adapter.set_pair_friction = recording_set_friction
    for step in range(steps):
        hooks(step * trial.timestep_s)
        adapter.step()
    return digest.hexdigest()


@pytest.mark.parametrize(("engine", "case"), _PARAMS)
def test_trial_outcome_numbers_are_those_before_the_faster_hooks(engine, case):
    expected = EXPECTED[f"{engine}/{case}"]
    result = run_acquisition(AcquisitionTrial(engine=engine, end_when_settled=False, **CASES[case]))
    assert result.outcome == expected["outcome"]
    assert result.steps == expected["steps"] == _STEPS
    assert result.final_position_m == expected["final_position_m"]  # exact floats
    assert result.peak_suction_n == expected["peak_suction_n"]
    assert result.peak_drag_n == expected["peak_drag_n"]
    assert result.final_angular_speed_rads == expected["final_angular_speed_rads"]
    assert result.final_palm_gap_m == expected["final_palm_gap_m"]
    assert result.closing_time_s == expected["closing_time_s"]
    assert result.peak_fingertip_speed_ms == expected["peak_fingertip_speed_ms"]
    assert result.palm_contact is expected["palm_contact"]
    contacts = tuple(result.finger_contacts[f] for f in FINGERS)
    assert contacts == expected["finger_contacts"]


@pytest.mark.parametrize(("engine", "case"), _PARAMS)
def test_every_engine_input_of_the_trial_is_the_same_to_the_bit(engine, case):
    trial = AcquisitionTrial(engine=engine, **CASES[case])
    assert inputs_digest(trial) == EXPECTED[f"{engine}/{case}"]["inputs_sha256"]
