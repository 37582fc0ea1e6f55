"""The seed's start perturbation: 1 µm, nothing at seed 0, independent per trial, and a trial
that differs from the nominal one in its arithmetic only."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from suctionbench.harness.paths import EXPERIMENTS_DIR
from suctionbench.harness.reproduce import with_perturbation
from suctionbench.harness.runs.schema import load_experiment
from suctionbench.harness.trials.acquisition import AcquisitionTrial, build_scene
from suctionbench.harness.trials.friction import FrictionTrial
from suctionbench.harness.trials.friction import build_scene as friction_scene
from suctionbench.harness.trials.perturbation import START_PERTURBATION_M, start_offset_m
from suctionbench.harness.trials.records import record_key


def test_seed_0_is_the_nominal_trial_bit_for_bit():
    trial = AcquisitionTrial(engine="mujoco", x_m=0.02, y_m=0.01)
    assert np.all(start_offset_m(trial) == 0.0)
    scene, _ = build_scene(trial)
    assert scene.body("object").position_m[0] == 0.02


@pytest.mark.parametrize("seed", [1, 2, 7])
def test_a_perturbed_start_is_one_micrometre_off(seed):
    trial = AcquisitionTrial(engine="mujoco", x_m=0.02, y_m=0.01, seed=seed)
    nominal, _ = build_scene(dataclasses.replace(trial, seed=0))
    moved, _ = build_scene(trial)
    offset = np.subtract(moved.body("object").position_m, nominal.body("object").position_m)
    assert np.linalg.norm(offset) == pytest.approx(START_PERTURBATION_M, rel=1e-6)


def test_neighbouring_trials_are_perturbed_in_different_directions():
    a = start_offset_m(AcquisitionTrial(engine="mujoco", x_m=0.0, seed=1))
    b = start_offset_m(AcquisitionTrial(engine="mujoco", x_m=0.04, seed=1))
    c = start_offset_m(AcquisitionTrial(engine="mujoco", x_m=0.0, seed=2))
    assert abs(a @ b) < 0.99 * START_PERTURBATION_M**2
    assert abs(a @ c) < 0.99 * START_PERTURBATION_M**2


def test_a_resting_pad_is_moved_in_the_plate_plane_only():
    trial = FrictionTrial(engine="mujoco", material="acrylic", medium="water", seed=3)
    nominal = friction_scene(dataclasses.replace(trial, seed=0)).body("pad").position_m
    moved = friction_scene(trial).body("pad").position_m
    assert moved[2] == nominal[2]
    assert np.hypot(moved[0] - nominal[0], moved[1] - nominal[1]) == pytest.approx(1e-6)


def test_perturbation_k_offsets_every_seed_and_changes_every_trial_key():
    exp = load_experiment(EXPERIMENTS_DIR / "pvc_tube_grid.yaml", "ci")
    moved = with_perturbation(exp, 3)
    assert moved.sweep.seeds == [s + 3 for s in exp.sweep.seeds]
    assert with_perturbation(exp, 0) is exp
    assert moved.content_hash() != exp.content_hash()
    trial = AcquisitionTrial(engine="mujoco")
    assert record_key(trial) != record_key(dataclasses.replace(trial, seed=3))


def test_a_perturbed_trial_has_the_nominal_outcome_and_other_arithmetic():
    from suctionbench.harness.trials.acquisition import run_acquisition

    trial = AcquisitionTrial(engine="mujoco", condition="drag", x_m=0.0, y_m=0.5)
    nominal = run_acquisition(trial)
    moved = run_acquisition(dataclasses.replace(trial, seed=1))
    assert moved.outcome == nominal.outcome == "missed"
    assert moved.peak_fingertip_speed_ms == pytest.approx(nominal.peak_fingertip_speed_ms, rel=1e-3)
    assert moved.final_position_m != nominal.final_position_m
