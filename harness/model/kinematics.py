"""Reference kinematics of the compiled hand in Pinocchio, used to check every engine.

Gives, by joint name, orifice poses and the quasi-static force a finger's pad exerts for a
tendon tension (J^T f = tau, Sec. V-B "the tendon force on the finger, used to compute the
pinch force"), which sizes the tendon tension for the 5.5 N maximum pinch (Sec. II-A).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pinocchio as pin


class ReferenceKinematics:
    """Pinocchio model of the hand URDF (fixed base), addressed by joint and frame name."""

    def __init__(self, urdf_path: str):
        self.model = pin.buildModelFromUrdf(str(urdf_path))
        self.data = self.model.createData()
        self.joint_names = tuple(self.model.names[i] for i in range(1, self.model.njoints))
        self._idx_q = {
            name: self.model.joints[self.model.getJointId(name)].idx_q for name in self.joint_names
        }

    def frame_id(self, name: str) -> int:
        """Pinocchio frame id; `KeyError` for an unknown name (Pinocchio returns nframes)."""
        if not self.model.existFrame(name):
            raise KeyError(f"no frame {name!r} in the hand model")
        return self.model.getFrameId(name)

    def q_from_names(self, q_by_name: Mapping[str, float]) -> np.ndarray:
        """Pinocchio's configuration vector from joint angles by name (others zero)."""
        q = pin.neutral(self.model)
        for name, value in q_by_name.items():
            q[self._idx_q[name]] = value
        return q

    def frame_poses(
        self, q_by_name: Mapping[str, float], frames: tuple[str, ...]
    ) -> tuple[np.ndarray, np.ndarray]:
        """World positions (F, 3) and rotations (F, 3, 3) of frames at a configuration."""
        pin.framesForwardKinematics(self.model, self.data, self.q_from_names(q_by_name))
        ids = [self.frame_id(f) for f in frames]
        positions = np.array([self.data.oMf[i].translation for i in ids])
        rotations = np.array([self.data.oMf[i].rotation for i in ids])
        return positions, rotations

    def pad_normal_force(
        self,
        q_by_name: Mapping[str, float],
        frame: str,
        joint_torques_by_name: Mapping[str, float],
    ) -> float:
        """Quasi-static normal force (N) at a pad frame for given joint torques.

        Solves J_n^T f = tau in the least-squares sense over the joints given torques (the
        finger's), where J_n is the row of the frame's world-aligned linear Jacobian along the
        pad normal (frame z) restricted to them: f = J_n tau / (J_n J_n^T). A joint given no
        torque (a skin's prismatic joint, `harness.model.skin`) is taken as locked: the pad
        transmits the force. Positive f pushes along the normal, into an object.
        """
        q = self.q_from_names(q_by_name)
        fid = self.frame_id(frame)
        pin.computeJointJacobians(self.model, self.data, q)
        pin.framesForwardKinematics(self.model, self.data, q)
        jac = pin.getFrameJacobian(self.model, self.data, fid, pin.LOCAL_WORLD_ALIGNED)[:3]
        normal = self.data.oMf[fid].rotation[:, 2]
        j_n = normal @ jac
        dofs = [self.model.joints[self.model.getJointId(n)].idx_v for n in joint_torques_by_name]
        j_n = j_n[dofs]
        tau = np.array(list(joint_torques_by_name.values()), dtype=float)
        return float(j_n @ tau / (j_n @ j_n))
