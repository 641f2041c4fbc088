"""Forward and inverse kinematics of the upper body, in the base frame.

IK is damped least squares on Pinocchio's analytic frame Jacobian, restricted to one joint group
(the other joints stay where the seed has them), with joint limits enforced by clamping and an
active set: a joint pinned at a limit is taken out of the next step, so the others make up for
it. It starts from the caller's seed (warm start), then from named postures, then from seeded
random restarts, and reports the best residual when none reaches the tolerance.

Tool frames follow one convention: **z is the approach axis** (from the wrist out between the
fingers) and **y is the finger-closing axis**. An :class:`ApproachTarget` fixes the tool's
position and z axis and leaves the rotation about z free, which is what most grasps need: a side
grasp of a cup has a horizontal approach axis, a top grasp points z down.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from primitives.errors import IKError, MotionError
from primitives.motion.errors import InvalidTargetError, finite_vector
from robot_models import RobotModel

FloatArray = npt.NDArray[np.float64]

_WORLD = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
_ROTATION_WEIGHT = 0.3  # [m/rad] how much one radian of orientation error counts against one metre
_MAX_STEP = 0.4  # [rad | m] largest change of one joint in one iteration
_DAMPING = 1e-4  # squared damping floor of the least-squares step


@dataclass(frozen=True)
class ApproachTarget:
    """A tool target with a free rotation about the approach axis.

    Attributes:
        position: Where the tool centre point goes, in the base frame [m], shape (3,).
        approach_axis: Unit vector in the base frame the tool's z axis must point along; it is
            normalised on construction.
    """

    position: FloatArray
    approach_axis: FloatArray

    def __post_init__(self) -> None:
        position = finite_vector("approach target position", self.position, 3)
        axis = finite_vector("approach axis", self.approach_axis, 3)
        norm = float(np.linalg.norm(axis))
        if norm < 1e-9:
            raise InvalidTargetError("approach axis", "has zero length")
        object.__setattr__(self, "position", position)
        object.__setattr__(self, "approach_axis", axis / norm)


@dataclass(frozen=True)
class IKSolution:
    """A joint configuration that puts a tool frame on its target.

    Attributes:
        q: Full joint configuration (only the group's joints differ from the seed), in limits.
        position_error: Remaining position error [m].
        rotation_error: Remaining rotation error [rad] (approach-axis angle for an ApproachTarget).
        iterations: Least-squares iterations used over all attempts.
        seed_used: Which start converged: ``seed``, a posture name, or ``random-N``.
    """

    q: FloatArray
    position_error: float
    rotation_error: float
    iterations: int
    seed_used: str


class Kinematics:
    """FK, IK and gaze for one robot model. Holds its own Pinocchio data: one per thread.

    Args:
        robot: The loaded robot model.
        max_iterations: Iterations per start before trying the next one.
        random_restarts: Random starts tried after the seed and the postures.
    """

    def __init__(self, robot: RobotModel, *, max_iterations: int = 40, random_restarts: int = 6) -> None:
        self.robot = robot
        self.model = robot.model
        self.data = robot.model.createData()
        self.max_iterations = max_iterations
        self.random_restarts = random_restarts
        self._chains: dict[int, frozenset[int]] = {}
        self._frame_ids: dict[str, int] = {}
        self._lift = (
            robot.joint_names.index("torso_lift_joint") if "torso_lift_joint" in robot.joint_names else -1
        )

    # ------------------------------------------------------------------------------------ FK

    def fk(self, q: npt.ArrayLike, frame: str) -> pin.SE3:
        """Return the pose of a frame (or role) in the base frame.

        Raises:
            UnknownNameError: Unknown frame or role.
            InvalidTargetError: ``q`` has the wrong length or is not finite.
        """
        return self.fk_many(q, (frame,))[0]

    def fk_many(self, q: npt.ArrayLike, frames: Sequence[str]) -> list[pin.SE3]:
        """Return the poses of several frames in the base frame, from one forward pass.

        Raises:
            UnknownNameError: Unknown frame or role.
            InvalidTargetError: ``q`` has the wrong length or is not finite.
        """
        frame_ids = [self._frame_id(frame) for frame in frames]
        config = self._check_q(q)
        pin.forwardKinematics(self.model, self.data, config)
        return [pin.updateFramePlacement(self.model, self.data, i).copy() for i in frame_ids]

    def _frame_id(self, frame: str) -> int:
        """A frame's id, looked up once (every tick asks for the same few)."""
        found = self._frame_ids.get(frame)
        if found is None:
            found = self._frame_ids[frame] = self.robot.frame_id(frame)
        return found

    # ------------------------------------------------------------------------------------ IK

    def solve_ik(
        self,
        frame: str,
        target: pin.SE3 | ApproachTarget,
        q_seed: npt.ArrayLike,
        *,
        group: str = "left_arm_torso",
        position_tolerance: float = 1e-3,
        rotation_tolerance: float = math.radians(1.0),
        seeds: Sequence[str] | None = None,
    ) -> IKSolution:
        """Find joint values of ``group`` that put ``frame`` on ``target``, within joint limits.

        Args:
            frame: Tool frame or role (``left_tcp``).
            target: Full pose, or position plus approach axis, in the base frame.
            q_seed: Full configuration to start from; joints outside ``group`` keep its values.
            group: Joint group that may move (``left_arm``, ``left_arm_torso`` for whole-body reach).
            position_tolerance: Accepted position error [m].
            rotation_tolerance: Accepted rotation error [rad].
            seeds: Postures to restart from, in order, after ``q_seed``; ``None`` picks the
                pre-grasp posture of the arm, ``home`` and ``carry``.

        Returns:
            The solution with its residuals.

        Raises:
            UnknownNameError: Unknown frame, group or seed posture.
            InvalidTargetError: Non-finite target or seed, or a zero approach axis.
            MotionError: The group does not move the frame.
            IKError: No start reached the tolerance; carries the best residual.
        """
        frame_id = self.robot.frame_id(frame)
        indices = self.robot.indices(group)
        seed = self.robot.clamp(self._check_q(q_seed))
        goal = _check_target(target)
        if not any(int(i) in self._chain(frame_id) for i in indices):
            raise MotionError(f"group {group!r} does not move frame {self.robot.frame_name(frame)!r}")
        if position_tolerance <= 0 or rotation_tolerance <= 0:
            raise MotionError("IK tolerances must be > 0")
        starts = self._starts(seed, indices, frame, goal, seeds)
        lower = self.robot.limits.lower[indices]
        upper = self.robot.limits.upper[indices]
        best: tuple[float, float, FloatArray] | None = None
        total = 0
        rng = np.random.default_rng(7)
        for attempt in range(len(starts) + self.random_restarts):
            if attempt < len(starts):
                name, q = starts[attempt]
            else:
                name, q = f"random-{attempt - len(starts) + 1}", seed.copy()
                q[indices] = rng.uniform(lower, upper)
            q, pos_err, rot_err, used = self._dls(
                frame_id, goal, q, indices, lower, upper, position_tolerance, rotation_tolerance
            )
            total += used
            if pos_err <= position_tolerance and rot_err <= rotation_tolerance:
                return IKSolution(q, pos_err, rot_err, total, name)
            score = pos_err / position_tolerance + rot_err / rotation_tolerance
            if best is None or score < best[0] / position_tolerance + best[1] / rotation_tolerance:
                best = (pos_err, rot_err, q)
        assert best is not None  # at least the seed was tried
        raise IKError(
            self.robot.frame_name(frame), best[0], best[1], "target out of reach or at a joint limit"
        )

    def _chain(self, frame_id: int) -> frozenset[int]:
        """Indices in ``q`` of the joints that move a frame."""
        if frame_id not in self._chains:
            supports = self.model.supports[self.model.frames[frame_id].parentJoint]
            self._chains[frame_id] = frozenset(int(self.model.joints[j].idx_v) for j in supports if j > 0)
        return self._chains[frame_id]

    def _starts(
        self,
        seed: FloatArray,
        indices: npt.NDArray[np.intp],
        frame: str,
        goal: pin.SE3 | ApproachTarget,
        seeds: Sequence[str] | None,
    ) -> list[tuple[str, FloatArray]]:
        """The seed, then postures (group joints only), with a torso lift suited to the height."""
        if seeds is None:
            side = "right" if "right" in frame else "left"
            seeds = [p for p in (f"pregrasp_{side}", "home", "carry") if p in self.robot.postures]
        starts: list[tuple[str, FloatArray]] = [("seed", seed.copy())]
        height = float(goal.position[2] if isinstance(goal, ApproachTarget) else goal.translation[2])
        for name in seeds:
            q = seed.copy()
            q[indices] = self.robot.posture(name)[indices]
            if self._lift >= 0 and self._lift in indices:
                q[self._lift] = self._lift_for_height(height)
            starts.append((name, q))
        return starts

    def _lift_for_height(self, height: float) -> float:
        """Torso lift that puts the shoulders about 0.25 m above a target height [m]."""
        lo, hi = self.robot.limits.lower[self._lift], self.robot.limits.upper[self._lift]
        shoulder = getattr(self, "_shoulder_height", None)
        if shoulder is None:
            q = self.robot.clamp(np.zeros(self.robot.nq))
            q[self._lift] = lo
            frame = (
                "arm_left_1_link"
                if self.model.existFrame("arm_left_1_link")
                else self.robot.frames["left_tcp"]
            )
            shoulder = float(self.fk(q, frame).translation[2])
            self._shoulder_height = shoulder
        return float(np.clip(height + 0.25 - shoulder + lo, lo, hi))

    def _dls(
        self,
        frame_id: int,
        goal: pin.SE3 | ApproachTarget,
        q: FloatArray,
        indices: npt.NDArray[np.intp],
        lower: FloatArray,
        upper: FloatArray,
        position_tolerance: float,
        rotation_tolerance: float,
    ) -> tuple[FloatArray, float, float, int]:
        model, data = self.model, self.data
        approach = isinstance(goal, ApproachTarget)
        if isinstance(goal, ApproachTarget):
            p_des, axis_des, rot_des = goal.position, goal.approach_axis, np.eye(3)
        else:
            p_des, axis_des, rot_des = goal.translation, np.zeros(3), goal.rotation
        pos_err = rot_err = math.inf
        for iteration in range(1, self.max_iterations + 1):
            jac = pin.computeFrameJacobian(model, data, q, frame_id, _WORLD)[:, indices]
            placement = data.oMf[frame_id]
            rotation = placement.rotation
            e_pos = p_des - placement.translation
            if approach:
                z = rotation[:, 2]
                cross = _cross(z, axis_des)
                sin, cos = float(np.linalg.norm(cross)), float(z @ axis_des)
                rot_err = math.atan2(sin, cos)
                # aligned or exactly opposite: turn about the tool x axis
                e_rot = cross * (rot_err / sin) if sin > 1e-9 else rotation[:, 0] * rot_err
                # rotation about z is free: keep only the components that tilt z
                projector = np.eye(3) - np.outer(z, z)
                j_rot = projector @ jac[3:]
                e_rot = projector @ e_rot
            else:
                e_rot = pin.log3(rot_des @ rotation.T)
                rot_err = float(np.linalg.norm(e_rot))
                j_rot = jac[3:]
            pos_err = float(np.linalg.norm(e_pos))
            if pos_err <= position_tolerance and rot_err <= rotation_tolerance:
                return q, pos_err, rot_err, iteration - 1
            j = np.vstack((jac[:3], _ROTATION_WEIGHT * j_rot))
            e = np.concatenate((e_pos, _ROTATION_WEIGHT * e_rot))
            damping = _DAMPING + 0.01 * float(e @ e)
            sub = q[indices]
            step = _dls_step(j, e, damping)
            new = sub + step
            pinned = ((new < lower) & (step < 0)) | ((new > upper) & (step > 0))
            if pinned.any() and not pinned.all():
                j_free = j.copy()
                j_free[:, pinned] = 0.0
                step = _dls_step(j_free, e, damping)
                new = sub + step
            q = q.copy()
            q[indices] = np.clip(new, lower, upper)
        return q, pos_err, rot_err, self.max_iterations

    # ---------------------------------------------------------------------------------- gaze

    def look_at(self, q: npt.ArrayLike, point_in_base: npt.ArrayLike) -> FloatArray:
        """Return ``q`` with head pan and tilt set so the camera's optical axis passes the point.

        Pan and tilt are clipped to their limits, so a point behind the head is looked at as
        nearly as the neck allows.

        Raises:
            InvalidTargetError: Non-finite ``q`` or point.
            UnknownNameError: The robot has no ``head`` group of two joints.
        """
        config = self._check_q(q).copy()
        point = finite_vector("gaze point", point_in_base, 3)
        pan_i, tilt_i = (int(i) for i in self.robot.indices("head"))
        pan_id = self.model.getJointId(self.robot.joint_names[pan_i])
        tilt_id = self.model.getJointId(self.robot.joint_names[tilt_i])
        limits = self.robot.limits
        config[pan_i] = 0.0
        config[tilt_i] = 0.0
        pin.forwardKinematics(self.model, self.data, config)
        local = self.data.oMi[pan_id].actInv(point)
        config[pan_i] = float(
            np.clip(math.atan2(local[1], local[0]), limits.lower[pan_i], limits.upper[pan_i])
        )
        pin.forwardKinematics(self.model, self.data, config)
        local = self.data.oMi[tilt_id].actInv(point)
        # a positive tilt about the joint's y axis pitches its x axis (the optical axis) down
        tilt = math.atan2(-local[2], math.hypot(local[0], local[1]))
        config[tilt_i] = float(np.clip(tilt, limits.lower[tilt_i], limits.upper[tilt_i]))
        return config

    # ---------------------------------------------------------------------------------- checks

    def _check_q(self, q: npt.ArrayLike) -> FloatArray:
        if (
            isinstance(q, np.ndarray)
            and q.dtype == np.float64
            and q.shape == (self.robot.nq,)
            and np.isfinite(q).all()
        ):
            return q  # already a finite configuration (the robot's own): read, never written
        return finite_vector("joint configuration", q, self.robot.nq)


def _cross(a: FloatArray, b: FloatArray) -> FloatArray:
    """Cross product of two 3-vectors (``np.cross`` is slow for one pair)."""
    return np.array((a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]))


def _dls_step(j: FloatArray, e: FloatArray, damping: float) -> FloatArray:
    gram = j @ j.T
    gram[np.diag_indices_from(gram)] += damping
    step: FloatArray = j.T @ np.linalg.solve(gram, e)
    largest = float(np.max(np.abs(step))) if step.size else 0.0
    if largest > _MAX_STEP:
        step *= _MAX_STEP / largest
    return step


def _check_target(target: pin.SE3 | ApproachTarget) -> pin.SE3 | ApproachTarget:
    if isinstance(target, ApproachTarget):
        return target
    if not isinstance(target, pin.SE3):
        raise InvalidTargetError(
            "IK target", f"expected pin.SE3 or ApproachTarget, got {type(target).__name__}"
        )
    if not (np.all(np.isfinite(target.translation)) and np.all(np.isfinite(target.rotation))):
        raise InvalidTargetError("IK target", "contains NaN or infinity")
    rotation = np.asarray(target.rotation)
    if not np.allclose(rotation @ rotation.T, np.eye(3), atol=1e-6) or np.linalg.det(rotation) < 0:
        raise InvalidTargetError("IK target", "rotation is not a rotation matrix")
    return target
