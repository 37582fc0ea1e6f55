"""Each engine's default time step: the step at which its trials' outcomes are converged.

Measured by `bench/timestep_convergence.py` on the CI PVC grid (`docs/engine_findings.md`):
halving the step from 1 ms changes 2-3 % of MuJoCo's, PyBullet's and DART's grasp outcomes
(boundary trials any small change tips, the same as halving again), so 1 ms is converged for
them. Klamp't changes 14 % from 1 to 0.5 ms, 5 % from 0.5 to 0.25 ms and 3 % from 0.25 to
0.125 ms, and its held grasps chatter (12 of 86 trials end `unsettled` at 1 ms, none at
0.25 ms): its outcomes converge at 0.25 ms, which costs about 4.6 times 1 ms.

A trial, or an experiment's `timing.timestep_s` (one number for every engine, or one per
engine), that states a step runs at that step; only an unstated one takes the default.
"""

from __future__ import annotations

CONVERGED_TIMESTEP_S: dict[str, float] = {
    "mujoco": 1e-3,
    "pybullet": 1e-3,
    "dart": 1e-3,
    "klampt": 2.5e-4,
}
FALLBACK_TIMESTEP_S = 1e-3
"""The step of an engine without a measured one (a test double, a newly added adapter)."""


def default_timestep_s(engine: str) -> float:
    """The converged default step of `engine` [s]."""
    return CONVERGED_TIMESTEP_S.get(engine, FALLBACK_TIMESTEP_S)


def resolve_timestep(trial) -> None:
    """Sets a frozen trial's unstated `timestep_s` (None) to its engine's default, in
    ``__post_init__``, so that its record and its hash carry the step it runs."""
    if trial.timestep_s is None:
        object.__setattr__(trial, "timestep_s", default_timestep_s(trial.engine))
    elif not trial.timestep_s > 0.0:
        raise ValueError(f"timestep_s must be > 0, got {trial.timestep_s!r}")
