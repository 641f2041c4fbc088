"""Robot descriptions loaded into a typed :class:`RobotModel`: Pinocchio model, limits, frames, postures.

A robot is a directory of three files: the URDF (kinematics, position/velocity/effort limits), a
``limits.yaml`` with what URDF cannot hold (acceleration and jerk limits, base and gripper
limits) and a ``robot.yaml`` with the semantics the executive works with (joint groups, frame
roles, named postures, and tool frames the URDF lacks: ``tool_frames`` adds a frame at a fixed
offset from a link, so every hand has a tool frame that follows saytree's convention, z the
approach axis and y the finger-closing axis, whatever axes the published hand links have). The
Pinocchio model holds only the actuated upper body on a fixed base: the mobile base (x, y, yaw)
is driven separately, and the gripper fingers are locked out of ``q`` and driven through the
gripper API.

Every name lookup is checked here, at the edge: Pinocchio's ``getFrameId`` returns
``len(frames)`` for an unknown name, which would index past the end of ``data.oMf``.
"""

from __future__ import annotations

import importlib.metadata
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import pinocchio as pin
import yaml

from robot_models.errors import ModelError, UnknownNameError

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.intp]

KNOWN_ROBOTS = ("humanoid", "talos", "tiago")
REQUIRED_GROUPS = ("torso", "left_arm", "right_arm", "head", "left_arm_torso", "right_arm_torso")
REQUIRED_FRAMES = ("base", "left_tcp", "right_tcp", "head_camera")
REQUIRED_POSTURES = ("home", "carry", "pregrasp_left", "pregrasp_right", "handover_left", "handover_right")


@dataclass(frozen=True, kw_only=True)
class JointLimits:
    """Per-joint limits, each array ordered like the joints they were taken for.

    Units are [m], [m/s], … for prismatic joints and [rad], [rad/s], … for revolute ones.
    """

    lower: FloatArray  # [m | rad]
    upper: FloatArray  # [m | rad]
    max_velocity: FloatArray  # [m/s | rad/s]
    max_acceleration: FloatArray  # [m/s² | rad/s²]
    max_jerk: FloatArray  # [m/s³ | rad/s³]
    effort: FloatArray  # [N | N·m]

    def __post_init__(self) -> None:
        n = len(self.lower)
        for name in ("upper", "max_velocity", "max_acceleration", "max_jerk", "effort"):
            if len(getattr(self, name)) != n:
                raise ModelError(f"JointLimits.{name} has {len(getattr(self, name))} entries, expected {n}")
        if np.any(self.lower > self.upper):
            raise ModelError("JointLimits: a lower limit is above its upper limit")
        for name in ("max_velocity", "max_acceleration", "max_jerk"):
            if np.any(~np.isfinite(getattr(self, name))) or np.any(getattr(self, name) <= 0):
                raise ModelError(f"JointLimits.{name} must be finite and > 0")

    def __len__(self) -> int:
        return len(self.lower)

    def subset(self, indices: Sequence[int] | IntArray) -> JointLimits:
        """Return the limits of some joints, in the order of ``indices``."""
        idx = np.asarray(indices, dtype=np.intp)
        return JointLimits(
            lower=self.lower[idx].copy(),
            upper=self.upper[idx].copy(),
            max_velocity=self.max_velocity[idx].copy(),
            max_acceleration=self.max_acceleration[idx].copy(),
            max_jerk=self.max_jerk[idx].copy(),
            effort=self.effort[idx].copy(),
        )


@dataclass(frozen=True, kw_only=True)
class BaseLimits:
    """Limits of the differential-drive mobile base."""

    max_linear_velocity: float  # [m/s]
    max_linear_acceleration: float  # [m/s²]
    max_linear_jerk: float  # [m/s³]
    max_angular_velocity: float  # [rad/s]
    max_angular_acceleration: float  # [rad/s²]
    max_angular_jerk: float  # [rad/s³]

    def __post_init__(self) -> None:
        for name, value in vars(self).items():
            if not math.isfinite(value) or value <= 0:
                raise ModelError(f"BaseLimits.{name} must be finite and > 0, got {value!r}")


@dataclass(frozen=True, kw_only=True)
class GripperSpec:
    """A parallel gripper, the same on both hands."""

    max_opening: float  # [m] distance between the fingers when fully open
    closing_time: float  # [s] from fully open to fully closed (and back)
    attach_tolerance: float  # [m] object centre to TCP distance within which a closing grip holds it


@dataclass(frozen=True)
class RobotDescription:
    """Where a robot's files are and how to turn its URDF into the upper-body model."""

    urdf: Path
    limits: Path
    semantics: Path
    locked_joints: tuple[str, ...] = ()


@dataclass
class RobotModel:
    """A loaded robot: Pinocchio model and data plus everything the executive needs by name.

    Attributes:
        name: The robot's name (``humanoid``, ``talos``, ``tiago``).
        model: Fixed-base upper body; ``base_link`` is the origin of the base frame and the mobile
            base (x, y, yaw) is not in it. ``model.nq == len(joint_names)``, one entry per joint.
        data: Pinocchio data for ``model`` (scratch space: not thread-safe).
        joint_names: Every actuated joint, in ``q`` order.
        limits: Limits of every joint, in ``q`` order.
        base_limits: Limits of the mobile base.
        groups: Group name → joint names (``left_arm``, ``left_arm_torso``, ``head``, …).
        frames: Role → frame name (``base``, ``left_tcp``, ``right_tcp``, ``head_camera``).
        postures: Posture name → full ``q``.
        gripper: The grippers' opening, closing time and attach tolerance.
    """

    name: str
    model: pin.Model
    data: pin.Data
    joint_names: tuple[str, ...]
    limits: JointLimits
    base_limits: BaseLimits
    groups: dict[str, tuple[str, ...]]
    frames: dict[str, str]
    postures: dict[str, FloatArray]
    gripper: GripperSpec
    _joint_index: dict[str, int] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        self._joint_index = {n: i for i, n in enumerate(self.joint_names)}

    @property
    def nq(self) -> int:
        """Number of joints in ``q``."""
        return len(self.joint_names)

    def frame_name(self, name_or_role: str) -> str:
        """Resolve a role (``left_tcp``) or a frame name to the frame name.

        Raises:
            UnknownNameError: Neither a role nor a frame of the model.
        """
        name = self.frames.get(name_or_role, name_or_role)
        if not self.model.existFrame(name):
            known = list(self.frames) + [f.name for f in self.model.frames]
            raise UnknownNameError("frame", name_or_role, known)
        return name

    def frame_id(self, name_or_role: str) -> int:
        """Return the Pinocchio frame id of a role or frame name.

        Raises:
            UnknownNameError: Neither a role nor a frame of the model.
        """
        return int(self.model.getFrameId(self.frame_name(name_or_role)))

    def indices(self, group_or_joint_names: str | Iterable[str]) -> IntArray:
        """Return the ``q`` indices of a group, a joint, or a list of joint names.

        Raises:
            UnknownNameError: A name is neither a group nor a joint.
        """
        if isinstance(group_or_joint_names, str):
            if group_or_joint_names in self.groups:
                names: Iterable[str] = self.groups[group_or_joint_names]
            elif group_or_joint_names in self._joint_index:
                names = (group_or_joint_names,)
            else:
                raise UnknownNameError(
                    "group or joint", group_or_joint_names, list(self.groups) + list(self.joint_names)
                )
        else:
            names = group_or_joint_names
        out = []
        for joint in names:
            if joint not in self._joint_index:
                raise UnknownNameError("joint", joint, list(self.joint_names))
            out.append(self._joint_index[joint])
        return np.asarray(out, dtype=np.intp)

    def posture(self, name: str) -> FloatArray:
        """Return a copy of a named posture's full ``q``.

        Raises:
            UnknownNameError: No posture of that name.
        """
        try:
            return self.postures[name].copy()
        except KeyError:
            raise UnknownNameError("posture", name, list(self.postures)) from None

    def clamp(self, q: npt.ArrayLike) -> FloatArray:
        """Return ``q`` clipped into the joint position limits."""
        return np.clip(np.asarray(q, dtype=np.float64), self.limits.lower, self.limits.upper)

    def within_limits(self, q: npt.ArrayLike, tolerance: float = 1e-9) -> bool:
        """Tell whether a full ``q`` is finite and inside the position limits (± ``tolerance``)."""
        arr = np.asarray(q, dtype=np.float64)
        return bool(
            arr.shape == (self.nq,)
            and np.all(np.isfinite(arr))
            and np.all(arr >= self.limits.lower - tolerance)
            and np.all(arr <= self.limits.upper + tolerance)
        )


# ---------------------------------------------------------------------------------------- loading


def load(name: str = "humanoid") -> RobotModel:
    """Load a robot by name.

    ``humanoid`` is saytree's own robot, described in this package. ``talos`` and ``tiago`` load
    PAL Robotics' published models from the ``example-robot-data`` package (``pip install -e
    ".[robots]"``), with saytree's limits and semantics files for them.

    Raises:
        ModelError: Unknown robot (the message names the known ones), the optional package is
            missing, or a description file is inconsistent.
    """
    if name == "humanoid":
        return load_description("humanoid", _builtin_description("humanoid"))
    if name in ("talos", "tiago"):
        return _load_example_robot(name)
    raise ModelError(f"unknown robot {name!r} (known: {', '.join(KNOWN_ROBOTS)})")


def example_robots_available() -> bool:
    """Tell whether the optional ``example-robot-data`` package (its robot files) is installed."""
    return _example_robot_dir() is not None


def _builtin_description(
    name: str, urdf: Path | None = None, locked: tuple[str, ...] = ()
) -> RobotDescription:
    folder = Path(str(resources.files("robot_models").joinpath(name)))
    return RobotDescription(
        urdf=urdf if urdf is not None else folder / f"{name}.urdf",
        limits=folder / "limits.yaml",
        semantics=folder / "robot.yaml",
        locked_joints=locked,
    )


def load_description(name: str, description: RobotDescription) -> RobotModel:
    """Build a :class:`RobotModel` from a URDF, a limits file and a semantics file.

    Joints listed under ``locked_joints`` in the semantics file (gripper fingers, legs, wheels)
    are locked at their reference value; every other joint must be a 1-DoF revolute or prismatic
    joint and gets an acceleration and jerk limit from the limits file.

    Raises:
        ModelError: A file is missing or unreadable, or the files disagree with each other.
    """
    try:
        full = pin.buildModelFromUrdf(str(description.urdf))
    except (OSError, RuntimeError, ValueError) as exc:
        raise ModelError(f"{name}: cannot load URDF {description.urdf}: {exc}") from None
    limits_doc = _read_yaml(description.limits)
    semantics = _read_yaml(description.semantics)
    locked = tuple(description.locked_joints) + tuple(semantics.get("locked_joints", ()))
    if semantics.get("lock_unlisted", False):
        listed = {str(j) for joints in (semantics.get("groups") or {}).values() for j in joints}
        locked += tuple(n for n in full.names[1:] if n not in listed and n not in locked)
    model = _lock_joints(name, full, locked, semantics.get("locked_values", {}))
    if "floor_frame" in semantics:
        _put_frame_on_floor(model, str(semantics["floor_frame"]))
    _add_tool_frames(model, semantics.get("tool_frames"), description.semantics)
    joint_names = tuple(model.names[1:])
    for jid in range(1, model.njoints):
        if model.joints[jid].nq != 1 or model.joints[jid].nv != 1:
            raise ModelError(
                f"{name}: joint {model.names[jid]!r} has {model.joints[jid].nq} position coordinates; "
                "only 1-DoF joints are supported (lock it in robot.yaml)"
            )
    limits = _joint_limits(name, model, joint_names, limits_doc, description.limits)
    base_limits = _base_limits(name, limits_doc, description.limits)
    gripper = _gripper(name, limits_doc, description.limits)
    data = model.createData()
    robot = RobotModel(
        name=name,
        model=model,
        data=data,
        joint_names=joint_names,
        limits=limits,
        base_limits=base_limits,
        groups={},
        frames={},
        postures={},
        gripper=gripper,
    )
    robot.groups.update(_groups(name, robot, semantics, description.semantics))
    robot.frames.update(_frames(name, model, semantics, description.semantics))
    robot.postures.update(_postures(name, robot, semantics, description.semantics))
    return robot


def _read_yaml(path: Path) -> dict[str, Any]:
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise ModelError(f"cannot read {path}: {exc.strerror or exc}") from None
    except yaml.YAMLError as exc:
        raise ModelError(f"{path}: not valid YAML: {exc}") from None
    if not isinstance(data, dict):
        raise ModelError(f"{path}: expected a mapping at the top level")
    return data


def _lock_joints(name: str, full: pin.Model, locked: Sequence[str], values: Mapping[str, float]) -> pin.Model:
    if not locked:
        return full
    reference = pin.neutral(full)
    ids = []
    for joint in locked:
        if not full.existJointName(joint):
            raise UnknownNameError("joint", joint, list(full.names[1:]))
        jid = full.getJointId(joint)
        ids.append(jid)
        if joint in values:
            reference[full.joints[jid].idx_q] = float(values[joint])
    return pin.buildReducedModel(full, ids, reference)


def _put_frame_on_floor(model: pin.Model, frame: str) -> None:
    """Shift the model's root so ``frame`` is at z = 0 in the neutral configuration.

    Legged robots (TALOS) are described from the pelvis; the base frame of saytree is on the
    floor under the robot.
    """
    if not model.existFrame(frame):
        raise UnknownNameError("frame", frame, [f.name for f in model.frames])
    data = model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    lift = pin.SE3(np.eye(3), np.array([0.0, 0.0, -float(data.oMf[model.getFrameId(frame)].translation[2])]))
    for jid in range(1, model.njoints):
        if model.parents[jid] == 0:
            model.jointPlacements[jid] = lift * model.jointPlacements[jid]
    for fid in range(len(model.frames)):
        entry = model.frames[fid]
        if entry.parentJoint == 0 and entry.name != "universe":
            entry.placement = lift * entry.placement
            model.frames[fid] = entry


def _add_tool_frames(model: pin.Model, raw: Any, path: Path) -> None:
    """Add the ``tool_frames`` of a semantics file to the model as operational frames.

    Each entry is ``name: {parent: <frame>, xyz: [x, y, z], rpy: [roll, pitch, yaw]}``, the
    placement in the parent frame, in URDF's conventions ([m]; [rad], fixed axes x, y, z). A
    published hand frame whose axes do not follow saytree's tool convention (z the approach axis,
    y the finger-closing axis, the origin between the fingers) gets a tool frame declared this
    way; FK, IK and Jacobians treat it like any other frame of its parent's link.
    """
    if raw is None:
        return
    if not isinstance(raw, dict):
        raise ModelError(f"{path}: 'tool_frames' must map frame names to {{parent, xyz, rpy}}")
    for frame, entry in raw.items():
        where = f"tool_frames.{frame}"
        if not isinstance(entry, dict) or "parent" not in entry:
            raise ModelError(f"{path}: {where}: expected a mapping with 'parent', 'xyz' and 'rpy'")
        unknown = sorted(set(entry) - {"parent", "xyz", "rpy"})
        if unknown:
            raise ModelError(f"{path}: {where}: unknown keys {', '.join(map(str, unknown))}")
        name, parent = str(frame), str(entry["parent"])
        if model.existFrame(name):
            raise ModelError(f"{path}: {where}: the model already has a frame called {name!r}")
        if not model.existFrame(parent):
            raise UnknownNameError("frame", parent, [f.name for f in model.frames])
        xyz = _vector3(path, f"{where}.xyz", entry.get("xyz", [0.0, 0.0, 0.0]))
        rpy = _vector3(path, f"{where}.rpy", entry.get("rpy", [0.0, 0.0, 0.0]))
        parent_id = model.getFrameId(parent)
        parent_frame = model.frames[parent_id]
        offset = pin.SE3(pin.rpy.rpyToMatrix(*rpy), xyz)
        model.addFrame(
            pin.Frame(
                name,
                parent_frame.parentJoint,
                parent_id,
                parent_frame.placement * offset,
                pin.FrameType.OP_FRAME,
            )
        )


def _vector3(path: Path, where: str, value: Any) -> FloatArray:
    if not isinstance(value, list) or len(value) != 3:
        raise ModelError(f"{path}: {where}: expected a list of 3 numbers, got {value!r}")
    return np.array([_number(path, f"{where}[{i}]", v) for i, v in enumerate(value)])


def _number(path: Path, where: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ModelError(f"{path}: {where}: expected a finite number, got {value!r}")
    return float(value)


def _joint_limits(
    name: str, model: pin.Model, joint_names: tuple[str, ...], doc: Mapping[str, Any], path: Path
) -> JointLimits:
    joints = doc.get("joints")
    if not isinstance(joints, dict):
        raise ModelError(f"{path}: 'joints' must map joint names to their limits")
    unknown = [j for j in joints if j not in joint_names]
    if unknown:
        raise UnknownNameError("joint", unknown[0], list(joint_names))
    n = len(joint_names)
    acc, jerk = np.zeros(n), np.zeros(n)
    lower = np.array(model.lowerPositionLimit, dtype=np.float64)
    upper = np.array(model.upperPositionLimit, dtype=np.float64)
    velocity = np.array(model.velocityLimit, dtype=np.float64)
    effort = np.array(model.effortLimit, dtype=np.float64)
    for i, joint in enumerate(joint_names):
        entry = joints.get(joint)
        if not isinstance(entry, dict) or "max_acceleration" not in entry or "max_jerk" not in entry:
            raise ModelError(f"{path}: joints.{joint}: needs max_acceleration and max_jerk")
        acc[i] = _number(path, f"joints.{joint}.max_acceleration", entry["max_acceleration"])
        jerk[i] = _number(path, f"joints.{joint}.max_jerk", entry["max_jerk"])
        # The limits file may tighten what the URDF says (never widen it).
        if "max_velocity" in entry:
            velocity[i] = min(
                velocity[i], _number(path, f"joints.{joint}.max_velocity", entry["max_velocity"])
            )
        if "lower" in entry:
            lower[i] = max(lower[i], _number(path, f"joints.{joint}.lower", entry["lower"]))
        if "upper" in entry:
            upper[i] = min(upper[i], _number(path, f"joints.{joint}.upper", entry["upper"]))
    if not (np.all(np.isfinite(lower)) and np.all(np.isfinite(upper))):
        raise ModelError(f"{name}: every joint needs finite position limits")
    # keep the Pinocchio model consistent with the (possibly tightened) limits
    model.lowerPositionLimit = lower.copy()
    model.upperPositionLimit = upper.copy()
    model.velocityLimit = velocity.copy()
    return JointLimits(
        lower=lower, upper=upper, max_velocity=velocity, max_acceleration=acc, max_jerk=jerk, effort=effort
    )


def _base_limits(name: str, doc: Mapping[str, Any], path: Path) -> BaseLimits:
    base = doc.get("base")
    keys = (
        "max_linear_velocity", "max_linear_acceleration", "max_linear_jerk",
        "max_angular_velocity", "max_angular_acceleration", "max_angular_jerk",
    )  # fmt: skip
    if not isinstance(base, dict) or any(k not in base for k in keys):
        raise ModelError(f"{path}: 'base' needs {', '.join(keys)}")
    values = {k: _number(path, f"base.{k}", base[k]) for k in keys}
    return BaseLimits(**values)


def _gripper(name: str, doc: Mapping[str, Any], path: Path) -> GripperSpec:
    grip = doc.get("gripper")
    keys = ("max_opening", "closing_time", "attach_tolerance")
    if not isinstance(grip, dict) or any(k not in grip for k in keys):
        raise ModelError(f"{path}: 'gripper' needs {', '.join(keys)}")
    values = {k: _number(path, f"gripper.{k}", grip[k]) for k in keys}
    if min(values.values()) <= 0:
        raise ModelError(f"{path}: gripper values must be > 0")
    return GripperSpec(**values)


def _groups(
    name: str, robot: RobotModel, semantics: Mapping[str, Any], path: Path
) -> dict[str, tuple[str, ...]]:
    raw = semantics.get("groups")
    if not isinstance(raw, dict):
        raise ModelError(f"{path}: 'groups' must map group names to lists of joints")
    groups: dict[str, tuple[str, ...]] = {}
    for group, joints in raw.items():
        if not isinstance(joints, list) or not joints:
            raise ModelError(f"{path}: groups.{group}: expected a non-empty list of joint names")
        robot.indices([str(j) for j in joints])  # raises UnknownNameError for a typo
        groups[str(group)] = tuple(str(j) for j in joints)
    missing = [g for g in REQUIRED_GROUPS if g not in groups]
    if missing:
        raise ModelError(f"{path}: missing groups {', '.join(missing)}")
    return groups


def _frames(name: str, model: pin.Model, semantics: Mapping[str, Any], path: Path) -> dict[str, str]:
    raw = semantics.get("frames")
    if not isinstance(raw, dict):
        raise ModelError(f"{path}: 'frames' must map roles to frame names")
    frames = {str(role): str(frame) for role, frame in raw.items()}
    for role, frame in frames.items():
        if not model.existFrame(frame):
            raise UnknownNameError("frame", frame, [f.name for f in model.frames])
        del role
    missing = [r for r in REQUIRED_FRAMES if r not in frames]
    if missing:
        raise ModelError(f"{path}: missing frame roles {', '.join(missing)}")
    return frames


def _postures(
    name: str, robot: RobotModel, semantics: Mapping[str, Any], path: Path
) -> dict[str, FloatArray]:
    raw = semantics.get("postures")
    if not isinstance(raw, dict) or "home" not in raw:
        raise ModelError(f"{path}: 'postures' must map names to joint values and include 'home'")
    postures: dict[str, FloatArray] = {}
    neutral = robot.clamp(np.zeros(robot.nq))

    def build(posture: str, stack: tuple[str, ...]) -> FloatArray:
        if posture in postures:
            return postures[posture]
        entry = raw.get(posture)
        if not isinstance(entry, dict):
            raise ModelError(f"{path}: postures.{posture}: expected a mapping of joint values")
        parent = entry.get("extends")
        if parent is not None and parent in stack:
            raise ModelError(f"{path}: postures.{posture}: 'extends' loops through {parent!r}")
        q = build(str(parent), (*stack, posture)).copy() if parent is not None else neutral.copy()
        for joint, value in entry.items():
            if joint == "extends":
                continue
            q[robot.indices([str(joint)])[0]] = _number(path, f"postures.{posture}.{joint}", value)
        if not robot.within_limits(q, 1e-9):
            bad = [
                robot.joint_names[i]
                for i in np.flatnonzero((q < robot.limits.lower) | (q > robot.limits.upper))
            ]
            raise ModelError(f"{path}: postures.{posture}: outside the limits of {', '.join(bad)}")
        postures[posture] = q
        return q

    for posture in raw:
        build(str(posture), ())
    missing = [p for p in REQUIRED_POSTURES if p not in postures]
    if missing:
        raise ModelError(f"{path}: missing postures {', '.join(missing)}")
    return postures


# ------------------------------------------------------------------ optional: example-robot-data

_EXAMPLE_ROBOT_URDFS = {
    "talos": "talos_data/robots/talos_reduced.urdf",
    "tiago": "tiago_description/robots/tiago_dual.urdf",
}


def _example_robot_dir() -> Path | None:
    """The ``robots`` folder the ``example-robot-data`` package installs, if it is installed."""
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        return None
    folder = Path(str(dist.locate_file("cmeel.prefix/share/example-robot-data/robots")))
    return folder if folder.is_dir() else None


def _load_example_robot(name: str) -> RobotModel:
    folder = _example_robot_dir()
    if folder is None:
        raise ModelError(
            f"robot {name!r} needs the optional package example-robot-data "
            '(pip install -e ".[robots]"); built-in: humanoid'
        )
    urdf = folder / _EXAMPLE_ROBOT_URDFS[name]
    if not urdf.exists():
        raise ModelError(f"example-robot-data has no {_EXAMPLE_ROBOT_URDFS[name]} (found {folder})")
    return load_description(name, _builtin_description(name, urdf=urdf))
