"""`read_state`: the one read of a step equals the single reads it replaces, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from suctionbench.adapters import ENGINES
from suctionbench.harness.trials.acquisition import AcquisitionTrial, prepare


@pytest.mark.parametrize("engine", list(ENGINES))
def test_read_state_is_joint_body_and_frame_reads_to_the_bit(engine):
    trial = AcquisitionTrial(engine=engine, condition="drag_suction", x_m=0.0, y_m=0.02)
    adapter, hooks = prepare(trial)
    for step in range(300):  # mid-closing: joints, object and orifices all moving
        hooks(step * trial.timestep_s)
        adapter.step()
    q, qd, body, positions, normals = adapter.read_state("object")
    q1, qd1 = adapter.joint_state()
    body1 = adapter.body_state("object")
    positions1, rotations1 = adapter.frame_poses()
    assert np.array_equal(q, q1) and np.array_equal(qd, qd1)
    assert q.shape == (12,) and np.abs(qd).max() > 0.1  # the hand is closing
    for field in ("position_m", "quat_wxyz", "linear_velocity_ms", "angular_velocity_rads"):
        assert np.array_equal(getattr(body, field), getattr(body1, field))
    assert np.array_equal(positions, positions1) and positions.shape == (4, 3)
    assert np.array_equal(np.array(normals), rotations1[:, :, 2])
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-12)  # unit z axes
    without = adapter.read_state("object", frames=False)
    assert without.frame_positions_m is None and without.frame_normals is None
    assert np.array_equal(without.q, q1)
    assert np.array_equal(without.body.position_m, body.position_m)
