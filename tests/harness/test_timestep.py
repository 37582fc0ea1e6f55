"""Each engine steps at its converged default unless the experiment or the trial says
otherwise, and the step a trial ran is in its record."""

from __future__ import annotations

import subprocess
import sys

import pytest

from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.runs.experiments import expand
from suctionbench.harness.runs.schema import Experiment, load_experiment
from suctionbench.harness.trials.acquisition import AcquisitionTrial
from suctionbench.harness.trials.friction import FrictionTrial
from suctionbench.harness.trials.timestep import CONVERGED_TIMESTEP_S

LIGHT_SPHERE = EXPERIMENTS_DIR / "examples" / "light_sphere.yaml"


def test_an_unstated_step_is_the_engines_converged_default():
    assert AcquisitionTrial(engine="klampt").timestep_s == 2.5e-4
    assert AcquisitionTrial(engine="mujoco").timestep_s == 1e-3
    assert FrictionTrial(engine="klampt", material="acrylic", medium="water").timestep_s == 2.5e-4
    assert AcquisitionTrial(engine="klampt", timestep_s=1e-3).timestep_s == 1e-3
    assert CONVERGED_TIMESTEP_S == {
        "mujoco": 1e-3, "pybullet": 1e-3, "dart": 1e-3, "klampt": 2.5e-4
    }  # fmt: skip


def _steps(timing) -> dict[str, set[float]]:
    data = load_experiment(LIGHT_SPHERE, "ci").model_dump(mode="json", exclude_none=True)
    data["timing"] = timing
    trials = expand(Experiment.model_validate(data))
    out: dict[str, set[float]] = {}
    for trial in trials:
        out.setdefault(trial.engine, set()).add(trial.timestep_s)
    return out


@pytest.mark.parametrize(
    ("timing", "expected"),
    [
        ({}, {"mujoco": 1e-3, "pybullet": 1e-3, "dart": 1e-3, "klampt": 2.5e-4}),
        ({"timestep_s": 5e-4}, {"mujoco": 5e-4, "pybullet": 5e-4, "dart": 5e-4, "klampt": 5e-4}),
        (
            {"timestep_s": {"klampt": 5e-4, "dart": 2e-3}},
            {"mujoco": 1e-3, "pybullet": 1e-3, "dart": 2e-3, "klampt": 5e-4},
        ),
    ],
    ids=["defaults", "one_for_all", "per_engine"],
)
def test_the_experiments_step_reaches_each_engines_trials(timing, expected):
    assert _steps(timing) == {engine: {step} for engine, step in expected.items()}


@pytest.mark.parametrize(
    ("step", "message"),
    [
        ("{klamp: 0.0005}", "timestep for unknown engine(s) 'klamp'; valid: "),
        ("0.02", "timing.timestep_s: the step must be in (0, 0.01] s, got 0.02"),
        ("{klampt: -1}", "timing.timestep_s: the step of klampt must be in (0, 0.01] s, got -1"),
        ("fast", "timing.timestep_s: the step must be a number of seconds, or one per engine"),
    ],
    ids=["unknown_engine", "too_long", "negative_for_one_engine", "not_a_number"],
)
def test_a_bad_step_is_one_line_naming_file_field_and_engine_and_exit_2(tmp_path, step, message):
    text = LIGHT_SPHERE.read_text(encoding="utf-8").replace(
        "timing: {", f"timing: {{timestep_s: {step}, "
    )
    path = tmp_path / "bad_step.yaml"
    path.write_text(text, encoding="utf-8")
    done = subprocess.run(
        [sys.executable, "-m", "suctionbench.harness.cli", "validate", str(path)],
        capture_output=True,
        text=True,
    )
    assert done.returncode == 2
    (line,) = done.stderr.strip().splitlines()
    assert line.startswith(f"{path}:13: timing.timestep_s: ") and message in line
