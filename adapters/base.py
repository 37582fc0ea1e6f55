"""The one interface every engine adapter implements, in physical terms and harness types.

Adapters translate; they hold no physics. Every force law lives in `harness.physics` and every
hand law in `harness.model.hand`, and reaches the engine through `set_joint_torques` and
`apply_force`.
Callers never see an engine handle and never branch on the engine. What every adapter does the
same way, whatever the engine, is written once here: `AdapterBase` (solver settings merged and
checked, reported with the time step) and `lookup`/`unknown_name` (the error for an unknown
body or link name).

Conventions shared by all adapters:
    * world frame = grasp frame (`harness.model.scene`); SI units; quaternions are (w, x, y, z);
    * joints are addressed by the names in `scene.hand.joint_names`, in that order, whatever
      order the engine keeps them in (DART and Pinocchio sort by name, MuJoCo and PyBullet
      follow the file);
    * `set_joint_torques` and `apply_force` act during the next `step()` only;
    * after `build`, `reset` and `step`, every query describes the current state (MuJoCo needs
      `mj_step1`/`mj_step2` for that);
    * a contact's friction is the pair's μ, exactly, whatever the engine's combination rule.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any, ClassVar, Protocol, TypeVar, runtime_checkable

import numpy as np

from suctionbench.harness.model.scene import BodyState, Capabilities, Contact, Scene, StepState

T = TypeVar("T")


class DivergenceError(RuntimeError):
    """The simulation blew up (NaN or runaway state); trials record it as an outcome."""


@runtime_checkable
class EngineAdapter(Protocol):
    """A physics engine seen through harness types."""

    name: ClassVar[str]

    def build(self, scene: Scene) -> None:
        """Create the world: the hand from its URDF, the bodies, friction, time step, gravity."""

    def reset(self) -> None:
        """Return to the state right after `build` (time 0)."""

    def step(self) -> None:
        """Advance one time step, applying the torques and forces set since the last step."""

    @property
    def time_s(self) -> float:
        """Simulated time since `build` or `reset`."""

    def engine_version(self) -> str:
        """The engine's version string."""

    def solver_settings(self) -> dict[str, Any]:
        """The solver settings in use (defaults merged with overrides), for the results."""

    def capabilities(self) -> Capabilities:
        """What the engine does natively."""

    def link_names(self) -> tuple[str, ...]:
        """Every hand link the engine kept (fixed links included), in URDF order."""

    def joint_state(self) -> tuple[np.ndarray, np.ndarray]:
        """Joint positions (rad) and velocities (rad/s) in `scene.hand.joint_names` order."""

    def set_joint_state(self, q: np.ndarray, qd: np.ndarray) -> None:
        """Set joint positions and velocities (same order), updating kinematics."""

    def set_joint_torques(self, tau: np.ndarray) -> None:
        """Joint torques (N m) for the next step, same order."""

    def frame_poses(self) -> tuple[np.ndarray, np.ndarray]:
        """World positions (F, 3) and rotations (F, 3, 3) of `scene.hand.frame_names`."""

    def link_poses(self, names: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
        """World positions (N, 3) and rotations (N, 3, 3) of hand link frames (not COMs)."""

    def body_state(self, name: str) -> BodyState:
        """Pose and COM twist of a scene body."""

    def read_state(self, body: str, frames: bool = True) -> StepState:
        """One step's reads in one call: `joint_state`, `body_state(body)` and, with `frames`,
        the positions and z axes of `frame_poses`, with exactly their values."""

    def set_body_state(self, name: str, state: BodyState) -> None:
        """Teleport a free body (pose and twist)."""

    def apply_force(
        self,
        target: str,
        force_n: np.ndarray,
        point_m: np.ndarray,
        torque_nm: np.ndarray | None = None,
    ) -> None:
        """Add a world force at a world point (and a free torque) on a body or hand link."""

    def contacts(self) -> list[Contact]:
        """Active contacts with a positive normal force, named by body or hand link."""

    def set_pair_friction(self, body_a: str, body_b: str, mu: float) -> None:
        """Set the Coulomb μ of a pair (`"hand"` for every hand link) from now on."""

    def diverged(self) -> bool:
        """True when the state holds NaN or inf or runs away."""


class AdapterBase:
    """The engine-independent part of every adapter: its solver settings and name look-ups.

    A subclass sets `name`, `DEFAULT_SOLVER` (every setting with its default) and
    `SOLVER_CHOICES` (setting -> its valid values), and calls `super().__init__(solver)` before
    anything engine-specific. `_scene` is the built scene (None before `build`).
    """

    name: ClassVar[str]
    DEFAULT_SOLVER: ClassVar[dict[str, Any]] = {}
    SOLVER_CHOICES: ClassVar[dict[str, Any]] = {}

    def __init__(self, solver: dict[str, Any] | None = None):
        overrides = dict(solver or {})
        unknown = sorted(set(overrides) - set(self.DEFAULT_SOLVER))
        if unknown:
            raise ValueError(
                f"unknown {self.name} solver setting(s) {unknown}; "
                f"valid: {', '.join(self.DEFAULT_SOLVER)}"
            )
        self._solver = {**self.DEFAULT_SOLVER, **overrides}
        for key, valid in self.SOLVER_CHOICES.items():
            if self._solver[key] not in valid:
                raise ValueError(f"solver {key}={self._solver[key]!r}; valid: {', '.join(valid)}")
        self._scene: Scene | None = None

    def solver_settings(self) -> dict[str, Any]:
        """The solver settings in use (defaults merged with overrides), plus the time step."""
        settings = dict(self._solver)
        if self._scene is not None:
            settings["timestep_s"] = self._scene.timestep_s
        return settings

    def read_state(self, body: str, frames: bool = True) -> StepState:
        """`EngineAdapter.read_state` from the single reads (an adapter may do it cheaper)."""
        return read_state_from_parts(self, body, frames)


def read_state_from_parts(adapter, body: str, frames: bool = True) -> StepState:
    """`read_state` composed of `joint_state`, `body_state` and `frame_poses`."""
    q, qd = adapter.joint_state()
    state = adapter.body_state(body)
    if not frames:
        return StepState(q, qd, state, None, None)
    positions, rotations = adapter.frame_poses()
    return StepState(q, qd, state, positions, rotations[:, :, 2].tolist())


def unknown_name(what: str, name: str, known: Iterable[str]) -> KeyError:
    """The error for a name an adapter does not know: what it should be, and the valid names."""
    return KeyError(f"no {what} {name!r}; valid: {', '.join(known)}")


def lookup(table: Mapping[str, T], name: str, what: str = "body") -> T:
    """`table[name]`, or the `unknown_name` error listing the table's names."""
    try:
        return table[name]
    except KeyError:
        raise unknown_name(what, name, table) from None


def resolve(spec: str) -> type:
    """Import a `"module:Class"` string lazily (importing the registry imports no engine)."""
    import importlib

    module_name, _, class_name = spec.partition(":")
    return getattr(importlib.import_module(module_name), class_name)
