"""A project's own experiments gated on its own baselines (`check --baselines DIR`), as the
copyable workflow `examples/github-actions-own-experiments.yml` does."""

from __future__ import annotations

import subprocess
import sys

import pytest

from suctionbench.harness.paths import EXPERIMENTS_DIR

LIGHT_SPHERE = EXPERIMENTS_DIR / "examples" / "light_sphere.yaml"


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "suctionbench.harness.cli", *args], capture_output=True, text=True
    )


def _run(tmp_path, name: str, text: str) -> str:
    path = tmp_path / f"{name}.yaml"
    path.write_text(text, encoding="utf-8")
    out = tmp_path / "runs" / name
    done = _cli("run", str(path), "--profile", "ci", "--engines", "mujoco", "--out", str(out))
    assert done.returncode == 0, done.stderr
    return str(out)


@pytest.mark.slow
def test_a_projects_baseline_is_written_to_its_folder_and_gates_its_runs(tmp_path):
    text = LIGHT_SPHERE.read_text(encoding="utf-8")
    run = _run(tmp_path, "sphere", text)
    baselines = tmp_path / "baselines" / "sphere"
    accepted = _cli("check", run, "--accept", "--baselines", str(baselines))
    assert accepted.returncode == 0, accepted.stderr
    assert (baselines / "ci.json").is_file()
    assert _cli("check", run, "--baselines", str(baselines)).returncode == 0
    # The same experiment with a 12 cm sphere: its grasp region and speeds move.
    bigger = _run(tmp_path, "bigger", text.replace("diameter_m: 0.05", "diameter_m: 0.12"))
    checked = _cli("check", bigger, "--baselines", str(baselines))
    assert checked.returncode == 1
    assert "FAIL     baseline.light_sphere." in checked.stdout


@pytest.mark.slow
def test_a_named_baseline_folder_without_the_profiles_file_is_exit_2(tmp_path):
    run = _run(tmp_path, "sphere", LIGHT_SPHERE.read_text(encoding="utf-8"))
    empty = tmp_path / "no-baselines-here"
    done = _cli("check", run, "--baselines", str(empty))
    assert done.returncode == 2
    (line,) = done.stderr.strip().splitlines()
    assert f"{empty / 'ci.json'}: no baseline for profile ci" in line
    assert not empty.exists()
