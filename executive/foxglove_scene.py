"""What Foxglove's own panels draw, made from a run: ``/tf``, ``/robot_description``, ``/scene``, ``/log``.

A :class:`FoxgloveFeed` listens to an executive (:meth:`Executive.on_event
<executive.runtime.Executive.on_event>`: every message of the recording table, on the ticking
thread) and turns the run into Foxglove's well-known messages (:mod:`executive.foxglove_schemas`),
encoded once as JSON and handed to its sinks: the executive's open recording, whichever it is at
the time, and any live sinks (:mod:`executive.foxglove_live`).

- ``/tf`` (``foxglove.FrameTransforms``), every control tick: ``world`` → the URDF's root link
  (the base pose), and one transform per URDF joint, parent link → child link: the joint's origin
  times its motion at the current joint value (revolute and continuous: a rotation about the
  axis; prismatic: a translation along it; fixed: the origin alone). These are the local
  transforms Pinocchio's forward kinematics composes; they are computed for every joint at once
  with numpy, one pass per tick, and written from a template, so the whole message costs tens of
  microseconds. Gripper fingers follow the grippers' opening; mimic joints their leader.
- ``/robot_description`` (``std_msgs/String``-shaped: ``{"data": urdf}``), once per sink, as
  Foxglove's 3D panel reads it; a recording also carries the URDF as an attachment and a
  ``saytree.robot`` metadata record.
- ``/scene`` (``foxglove.SceneUpdate``), on the ticks where something changed and at most
  :data:`SCENE_PERIOD` apart: rooms (floor, low walls from ``bounds``, name; restricted rooms
  tinted red), areas, furniture boxes, objects (boxes, cylinders or spheres with their size and
  colour; one held in a hand is drawn in the hand's tool frame, so it moves with the gripper
  through ``/tf``), people (body, head and name label, walking), the base path the running move
  planned (a line) and its goal pose (an arrow). Each message carries the whole scene, with
  deletions for what is gone: Foxglove shows the last message of a topic after a seek, so a
  recording scrubbed to any time shows the whole world as it was.
- ``/log`` (``foxglove.Log``): commands, action statuses, safety events and speech, worded like
  the demo's transcript (``name`` is the command id, the guard, or ``speech``).

Every message's timestamps are the sink's epoch plus sim time, as the recording's log times are.
"""

from __future__ import annotations

import functools
import json
import math
import re
import threading
import time
import weakref
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from executive.errors import UsageError
from executive.foxglove_schemas import (
    DELETE_MATCHING_ID,
    LINE_STRIP,
    LOG_ERROR,
    LOG_INFO,
    LOG_WARNING,
)
from executive.recording import Recorder, encode_json, json_default

if TYPE_CHECKING:
    from executive.runtime import Executive
    from robot_models import RobotModel

WORLD_FRAME = "world"
SCENE_PERIOD = 0.05  # [sim s] shortest time between two /scene messages (20 Hz)
SCENE_BUDGET = 400_000  # [byte per sim s] a big scene's updates are spaced to stay within this
SCENE_CHECK = 0.05  # [sim s] how often objects, people and the plan are looked at for changes
POSITION_STEP = 0.01  # [m] an object or person has moved when it moved this far (rounded)
FOXGLOVE_TOPICS_DRAWN = ("/tf", "/robot_description", "/scene", "/log")
LOG_TOPICS = ("/language/command", "/language/action_status", "/safety/event", "/speech")

FloatArray = npt.NDArray[np.float64]


# ---------------------------------------------------------------------------------------------- URDF


@dataclass(frozen=True)
class UrdfJoint:
    """One URDF joint: where its child link sits on its parent, and how it moves.

    Attributes:
        name: Joint name.
        kind: ``revolute``, ``continuous``, ``prismatic``, ``fixed``, ``planar`` or ``floating``.
        parent, child: Link names.
        xyz: Origin translation [m].
        quat: Origin rotation, x, y, z, w.
        axis: Unit motion axis in the joint frame.
        mimic: ``(leader joint, multiplier, offset)`` for a mimic joint.
        lower, upper: Position limits (``-inf``/``inf`` when the URDF has none).
    """

    name: str
    kind: str
    parent: str
    child: str
    xyz: tuple[float, float, float]
    quat: tuple[float, float, float, float]
    axis: tuple[float, float, float]
    mimic: tuple[str, float, float] | None = None
    lower: float = -math.inf
    upper: float = math.inf


@dataclass(frozen=True)
class Urdf:
    """A parsed URDF: its text, links, joints (in file order) and root link."""

    name: str
    text: str
    links: tuple[str, ...]
    joints: tuple[UrdfJoint, ...]
    root: str


def _floats(text: str | None, count: int, default: float) -> tuple[float, ...]:
    if not text:
        return (default,) * count
    values = tuple(float(v) for v in text.split())
    if len(values) != count:
        raise ValueError(f"expected {count} numbers, got {text!r}")
    return values


def _rpy_quaternion(rpy: Sequence[float]) -> tuple[float, float, float, float]:
    """URDF roll-pitch-yaw (fixed axes x, y, z) as a quaternion x, y, z, w."""
    q = pin.Quaternion(pin.rpy.rpyToMatrix(float(rpy[0]), float(rpy[1]), float(rpy[2])))
    q.normalize()
    return (float(q.x), float(q.y), float(q.z), float(q.w))


def parse_urdf(text: str, *, source: str = "<urdf>") -> Urdf:
    """Read the kinematic tree of a URDF: links, joints (origin, axis, type, mimic), root.

    Raises:
        UsageError: Not a URDF with one root link.
    """
    try:
        robot = ET.fromstring(text)
    except ET.ParseError as exc:
        raise UsageError(f"{source}: not XML: {exc}") from exc
    if robot.tag != "robot":
        raise UsageError(f"{source}: not a URDF (root element <{robot.tag}>)")
    links = tuple(link.get("name", "") for link in robot.findall("link"))
    joints: list[UrdfJoint] = []
    try:
        for joint in robot.findall("joint"):
            origin = joint.find("origin")
            axis_element = joint.find("axis")
            mimic = joint.find("mimic")
            limit = joint.find("limit")
            axis = np.asarray(
                _floats(axis_element.get("xyz") if axis_element is not None else None, 3, 0.0) or (1.0, 0, 0)
            )
            norm = float(np.linalg.norm(axis))
            axis = axis / norm if norm > 0 else np.array([1.0, 0.0, 0.0])
            parent, child = joint.find("parent"), joint.find("child")
            if parent is None or child is None:
                raise ValueError(f"joint {joint.get('name')!r} lacks a parent or child link")
            joints.append(
                UrdfJoint(
                    name=joint.get("name", ""),
                    kind=joint.get("type", "fixed"),
                    parent=parent.get("link", ""),
                    child=child.get("link", ""),
                    xyz=_floats(origin.get("xyz") if origin is not None else None, 3, 0.0),  # type: ignore[arg-type]
                    quat=_rpy_quaternion(_floats(origin.get("rpy") if origin is not None else None, 3, 0.0)),
                    axis=(float(axis[0]), float(axis[1]), float(axis[2])),
                    mimic=(
                        (
                            mimic.get("joint", ""),
                            float(mimic.get("multiplier", "1")),
                            float(mimic.get("offset", "0")),
                        )
                        if mimic is not None
                        else None
                    ),
                    lower=float(limit.get("lower", "-inf")) if limit is not None else -math.inf,
                    upper=float(limit.get("upper", "inf")) if limit is not None else math.inf,
                )
            )
    except ValueError as exc:
        raise UsageError(f"{source}: {exc}") from exc
    children = {j.child for j in joints}
    roots = [link for link in links if link not in children]
    if len(roots) != 1:
        raise UsageError(f"{source}: expected one root link, found {roots}")
    return Urdf(name=robot.get("name", ""), text=text, links=links, joints=tuple(joints), root=roots[0])


def urdf_path(model: RobotModel) -> Path:
    """Return the URDF file a loaded robot model was built from.

    Raises:
        UsageError: The model's URDF cannot be found.
    """
    given = getattr(model, "urdf_path", None) or getattr(model, "urdf", None)
    if isinstance(given, str | Path) and Path(given).is_file():
        return Path(given)
    from robot_models import model as models  # the loader knows where each robot's files are

    if model.name in getattr(models, "_EXAMPLE_ROBOT_URDFS", {}):
        folder = models._example_robot_dir()
        if folder is not None:
            return Path(folder) / models._EXAMPLE_ROBOT_URDFS[model.name]
    path = Path(str(resources.files("robot_models").joinpath(model.name, f"{model.name}.urdf")))
    if not path.is_file():
        raise UsageError(f"robot {model.name!r}: no URDF found (looked for {path})")
    return path


# ---------------------------------------------------------------------------------------------- /tf


def _quat_mul(a: FloatArray, b: FloatArray) -> FloatArray:
    """Row-wise quaternion products a ⊗ b of (n, 4) arrays of x, y, z, w."""
    ax, ay, az, aw = a[:, 0], a[:, 1], a[:, 2], a[:, 3]
    bx, by, bz, bw = b[:, 0], b[:, 1], b[:, 2], b[:, 3]
    return np.column_stack(
        (
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        )
    )


def _json_str(text: str) -> str:
    return json.dumps(text, ensure_ascii=False)


def _number(value: float) -> str:
    """A constant number, short: 6 decimals, trailing zeros dropped (``0``, ``0.15``, ``-0.707107``)."""
    text = f"{float(value):.6f}".rstrip("0").rstrip(".")
    return "0" if text in ("", "-0") else text


def _vector(v: Sequence[float]) -> str:
    return f'{{"x":{_number(v[0])},"y":{_number(v[1])},"z":{_number(v[2])}}}'


def _quaternion(q: Sequence[float]) -> str:
    return f'{{"x":{_number(q[0])},"y":{_number(q[1])},"z":{_number(q[2])},"w":{_number(q[3])}}}'


class TransformTree:
    """The ``/tf`` message of a robot for given joint values and base pose, fast.

    Joints in ``q`` move with it, gripper fingers with the grippers' opening, mimic joints with
    their leader; a joint the model locked (legs, wheels) is fixed where the model fixed it (its
    transform is read from the model's frames once). Every moving joint's value is one linear
    map of ``q`` and the openings; a revolute joint's rotation is linear in the cosine and sine
    of its half angle (origin ⊗ (axis sin, cos)), a prismatic joint's translation in its value,
    so the whole tree is one matrix product per tick. The message is a template with constant
    text wherever a transform does not move.

    Args:
        urdf: The parsed URDF.
        model: The loaded model (its joint order, locked joints, root placement).

    Attributes:
        frames: Every frame the message names (``world`` and each link).
    """

    def __init__(self, urdf: Urdf, model: RobotModel) -> None:
        self.urdf = urdf
        joints = list(urdf.joints)
        index = {j.name: i for i, j in enumerate(joints)}
        in_q = {name: i for i, name in enumerate(model.joint_names)}
        nq = len(model.joint_names)
        moving = ("revolute", "continuous", "prismatic")
        # source[i]: a row of the map from [q, left opening, right opening, 1] to joint i's value
        source: dict[int, FloatArray] = {}
        for i, joint in enumerate(joints):
            if joint.kind not in moving:
                continue
            row = np.zeros(nq + 3)
            if joint.name in in_q:
                row[in_q[joint.name]] = 1.0
            elif joint.mimic is None and (side := _finger_side(joint.name)) is not None:
                row[nq + (0 if side == "left" else 1)] = 0.5  # each finger moves half the opening
            else:
                continue
            source[i] = row
        for i, joint in enumerate(joints):
            if (
                joint.kind in moving
                and i not in source
                and joint.mimic
                and index.get(joint.mimic[0]) in source
            ):
                row = source[index[joint.mimic[0]]] * joint.mimic[1]
                row[nq + 2] += joint.mimic[2]
                source[i] = row
        # A moving joint nothing drives was locked by the model: fixed where the model has it.
        locked = _locked_placements(
            model, [j for i, j in enumerate(joints) if j.kind in moving and i not in source]
        )
        joints = [
            UrdfJoint(j.name, "fixed", j.parent, j.child, *locked[j.name]) if j.name in locked else j
            for j in joints
        ]
        revolute = [i for i in source if joints[i].kind in ("revolute", "continuous")]
        prismatic = [i for i in source if joints[i].kind == "prismatic"]
        driven = revolute + prismatic
        self._nq = nq
        self._select = np.array([source[i] for i in driven]).reshape(len(driven), nq + 3)
        self._n_rev = len(revolute)
        # out = kinematics @ [1, cos(h_rev), sin(h_rev), d_pri]: 4 numbers a revolute, 3 a prismatic joint
        n_rev, n_pri = len(revolute), len(prismatic)
        self._kinematics = np.zeros((4 * n_rev + 3 * n_pri, 1 + 2 * n_rev + n_pri))
        for k, i in enumerate(revolute):
            origin = np.array(joints[i].quat)
            turned = _quat_mul(origin[None, :], np.array([[*joints[i].axis, 0.0]]))[0]
            self._kinematics[4 * k : 4 * k + 4, 1 + k] = origin
            self._kinematics[4 * k : 4 * k + 4, 1 + n_rev + k] = turned
        for k, i in enumerate(prismatic):
            rotation = pin.Quaternion(*_wxyz(joints[i].quat)).toRotationMatrix()
            rows = slice(4 * n_rev + 3 * k, 4 * n_rev + 3 * k + 3)
            self._kinematics[rows, 0] = joints[i].xyz
            self._kinematics[rows, 1 + 2 * n_rev + k] = rotation @ np.array(joints[i].axis)
        # The base pose: world -> root (then where the model puts the root link on the base), or
        # the URDF's own planar or floating joint when it has one.
        base_joints = [i for i, j in enumerate(joints) if j.kind in ("planar", "floating")]
        self._base: tuple[str, str, _Rigid, _Rigid] | None = None
        constant: list[tuple[str, str, Sequence[float], Sequence[float]]] = []
        if base_joints:
            joint = joints[base_joints[0]]
            self._base = (joint.parent, joint.child, (joint.xyz, joint.quat), _IDENTITY)
            if urdf.root != WORLD_FRAME:
                constant.append((WORLD_FRAME, urdf.root, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)))
        elif urdf.root != WORLD_FRAME:
            offset = _root_offset(model, urdf.root)
            post: _Rigid = (
                tuple(float(v) for v in offset.translation),
                _xyzw(pin.Quaternion(offset.rotation)),
            )
            if offset.isIdentity():
                post = _IDENTITY
            self._base = (WORLD_FRAME, urdf.root, _IDENTITY, post)
        for i, joint in enumerate(joints):
            if i not in source and i not in base_joints[:1]:
                constant.append((joint.parent, joint.child, joint.xyz, joint.quat))
        tools = _tool_frames(model, set(urdf.links))
        constant.extend(tools)
        self.frames = (WORLD_FRAME, *urdf.links) if urdf.root != WORLD_FRAME else urdf.links
        self.frames = (*self.frames, *(child for _, child, _, _ in tools))
        pose = '"translation":{"x":%.6f,"y":%.6f,"z":%.6f},"rotation":{"x":%.6f,"y":%.6f,"z":%.6f,"w":%.6f}}'
        turn = '"rotation":{"x":%.6f,"y":%.6f,"z":%.6f,"w":%.6f}}'
        slide = '"translation":{"x":%.6f,"y":%.6f,"z":%.6f},"rotation":'
        # The message is the stamp joined with pieces: the head, then each transform after its
        # timestamp (up to the next one's). A moving transform's piece is re-formatted only when
        # its numbers changed.
        bodies: list[str] = []
        if self._base is not None:
            bodies.append(_names(self._base[0], self._base[1]) + pose)
        for i in revolute:
            bodies.append(
                _names(joints[i].parent, joints[i].child)
                + '"translation":'
                + _vector(joints[i].xyz)
                + ","
                + turn
            )
        for i in prismatic:
            bodies.append(
                _names(joints[i].parent, joints[i].child) + slide + _quaternion(joints[i].quat) + "}"
            )
        for parent, child, xyz, quat in constant:
            text = (
                _names(parent, child)
                + '"translation":'
                + _vector(xyz)
                + ',"rotation":'
                + _quaternion(quat)
                + "}"
            )
            bodies.append(text.replace("%%", "%"))
        last = len(bodies) - 1
        self._templates = [
            "," + body + (',{"timestamp":' if k < last else "]}") for k, body in enumerate(bodies)
        ]
        # A moving piece holds its template until the first message formats it.
        self._texts = ['{"transforms":[{"timestamp":', *self._templates]
        self._base_piece = 1 if self._base is not None else 0
        first = self._base_piece + 1
        self._rev_pieces = list(range(first, first + n_rev))
        self._pri_pieces = list(range(first + n_rev, first + n_rev + n_pri))
        # Which pieces move with each input (q's entries, the two openings), and their numbers.
        self._slices = {piece: (4 * k, 4 * k + 4) for k, piece in enumerate(self._rev_pieces)}
        self._slices.update(
            {piece: (4 * n_rev + 3 * k, 4 * n_rev + 3 * k + 3) for k, piece in enumerate(self._pri_pieces)}
        )
        self._moving_pieces = [*self._rev_pieces, *self._pri_pieces]
        self._dependents: list[list[int]] = [
            [
                piece
                for piece, row in zip(self._moving_pieces, self._select, strict=True)
                if row[column] != 0.0
            ]
            for column in range(nq + 3)
        ]
        self._x = np.zeros(nq + 3)
        self._x[nq + 2] = 1.0
        self._last_x = self._x.copy()
        self._features = np.zeros(1 + 2 * n_rev + n_pri)
        self._features[0] = 1.0
        self._fresh = True
        self._last_base: list[float] | None = None

    def message(
        self,
        q: FloatArray,
        openings: Mapping[str, float],
        base: tuple[float, float, float],
        stamp: str,
    ) -> str:
        """The ``/tf`` message (JSON text) for ``q``, the grippers' openings [m] and a base pose x, y, yaw."""
        texts, templates = self._texts, self._templates
        x, last, nq = self._x, self._last_x, self._nq
        x[:nq] = q
        x[nq] = openings.get("left", 0.0)
        x[nq + 1] = openings.get("right", 0.0)
        if self._fresh:
            pieces: Iterable[int] = self._moving_pieces
        else:
            changed = np.flatnonzero(x != last).tolist()
            pieces = {piece for column in changed for piece in self._dependents[column]}
        if pieces:
            if not math.isfinite(float(x.sum())):  # JSON has no NaN
                x[:] = np.nan_to_num(x)
            values = self._select @ x  # within the limits: q is, and the fingers move half the opening
            n_rev, features = self._n_rev, self._features
            half = values[:n_rev] * 0.5
            np.cos(half, out=features[1 : 1 + n_rev])
            np.sin(half, out=features[1 + n_rev : 1 + 2 * n_rev])
            features[1 + 2 * n_rev :] = values[n_rev:]
            numbers = (self._kinematics @ features).tolist()
            for piece in pieces:
                start, stop = self._slices[piece]
                texts[piece] = templates[piece - 1] % tuple(numbers[start:stop])
            self._fresh = False
        self._x, self._last_x = last, x  # this tick's values are the next tick's last ones
        if self._base is not None:
            pose = _base_pose(base, self._base[2], self._base[3])
            if pose != self._last_base:
                texts[1] = templates[0] % tuple(pose)
                self._last_base = pose
        return stamp.join(texts)

    def local_transforms(
        self, q: FloatArray, openings: Mapping[str, float], base: tuple[float, float, float]
    ) -> list[tuple[str, str, tuple[float, float, float], tuple[float, float, float, float]]]:
        """Every transform of the message as ``(parent, child, translation, rotation xyzw)``."""
        message = json.loads(self.message(q, openings, base, '{"sec":0,"nsec":0}'))
        return [
            (
                t["parent_frame_id"],
                t["child_frame_id"],
                (t["translation"]["x"], t["translation"]["y"], t["translation"]["z"]),
                (t["rotation"]["x"], t["rotation"]["y"], t["rotation"]["z"], t["rotation"]["w"]),
            )
            for t in message["transforms"]
        ]


_STAMP = "\x01"  # where each transform's timestamp goes (json.dumps escapes control characters)
_STAMPED = '{"timestamp":' + _STAMP + ","
_Rigid = tuple[Sequence[float], Sequence[float]]  # translation, rotation x y z w
_IDENTITY: _Rigid = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))


def _names(parent: str, child: str) -> str:
    text = f'"parent_frame_id":{_json_str(parent)},"child_frame_id":{_json_str(child)},'
    return text.replace("%", "%%")


def _qmul(a: Sequence[float], b: Sequence[float]) -> tuple[float, float, float, float]:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    )


def _rotate(q: Sequence[float], v: Sequence[float]) -> tuple[float, float, float]:
    x, y, z, _ = _qmul(_qmul(q, (v[0], v[1], v[2], 0.0)), (-q[0], -q[1], -q[2], q[3]))
    return (x, y, z)


def _base_pose(base: tuple[float, float, float], pre: _Rigid, post: _Rigid) -> list[float]:
    """The pose pre ∘ (x, y, yaw) ∘ post, as translation and quaternion."""
    x, y, yaw = (v if math.isfinite(v) else 0.0 for v in base)
    if pre is _IDENTITY and post is _IDENTITY:
        return [x, y, 0.0, 0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0)]
    turn = (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))
    rotation = _qmul(turn, post[1])
    px, py, pz = _rotate(turn, post[0])
    translation = (x + px, y + py, pz)
    if pre is not _IDENTITY:
        moved = _rotate(pre[1], translation)
        translation = (pre[0][0] + moved[0], pre[0][1] + moved[1], pre[0][2] + moved[2])
        rotation = _qmul(pre[1], rotation)
    return [*translation, *rotation]


def _locked_placements(
    model: RobotModel, joints: Sequence[UrdfJoint]
) -> dict[
    str, tuple[tuple[float, float, float], tuple[float, float, float, float], tuple[float, float, float]]
]:
    """For joints the model locked: (origin xyz, origin quaternion, axis) of the link where it is fixed."""
    pmodel = model.model
    data = pmodel.createData()
    pin.framesForwardKinematics(pmodel, data, pin.neutral(pmodel))
    out = {}
    for joint in joints:
        if pmodel.existFrame(joint.parent) and pmodel.existFrame(joint.child):
            relative = data.oMf[pmodel.getFrameId(joint.parent)].actInv(
                data.oMf[pmodel.getFrameId(joint.child)]
            )
            t = relative.translation
            out[joint.name] = (
                (float(t[0]), float(t[1]), float(t[2])),
                _xyzw(pin.Quaternion(relative.rotation)),
                joint.axis,
            )
        else:  # not in the model at all: at its origin
            out[joint.name] = (joint.xyz, joint.quat, joint.axis)
    return out


def _wxyz(q: Sequence[float]) -> tuple[float, float, float, float]:
    return (float(q[3]), float(q[0]), float(q[1]), float(q[2]))


def _xyzw(q: pin.Quaternion) -> tuple[float, float, float, float]:
    return (float(q.x), float(q.y), float(q.z), float(q.w))


_FINGER = re.compile(r"gripper_(left|right)_.*finger", re.IGNORECASE)


def _tool_frames(
    model: RobotModel, links: set[str]
) -> list[tuple[str, str, Sequence[float], Sequence[float]]]:
    """The model's operational frames that are no URDF link (declared ``tool_frames``), fixed to their parent link."""
    out: list[tuple[str, str, Sequence[float], Sequence[float]]] = []
    frames = model.model.frames
    for frame in frames:
        if frame.type != pin.FrameType.OP_FRAME or frame.name in links:
            continue
        parent = frames[frame.parentFrame]
        if parent.name not in links:
            continue
        local = parent.placement.inverse() * frame.placement
        out.append(
            (
                parent.name,
                frame.name,
                tuple(float(v) for v in local.translation),
                _xyzw(pin.Quaternion(local.rotation)),
            )
        )
    return out


def _finger_side(joint: str) -> str | None:
    match = _FINGER.search(joint)
    return match.group(1).lower() if match else None


def _root_offset(model: RobotModel, root: str) -> pin.SE3:
    """Where the model puts the URDF's root link on the base frame (identity unless shifted)."""
    pmodel = model.model
    if pmodel.existFrame(root):
        frame = pmodel.frames[pmodel.getFrameId(root)]
        if frame.parentJoint == 0:
            return pin.SE3(frame.placement)
    return pin.SE3.Identity()


# -------------------------------------------------------------------------------------------- /scene

_COLOURS: dict[str, tuple[float, float, float]] = {
    "red": (0.85, 0.12, 0.12),
    "green": (0.15, 0.6, 0.2),
    "blue": (0.15, 0.35, 0.85),
    "yellow": (0.95, 0.85, 0.15),
    "orange": (0.95, 0.55, 0.1),
    "purple": (0.55, 0.25, 0.7),
    "pink": (0.95, 0.5, 0.7),
    "brown": (0.5, 0.32, 0.18),
    "black": (0.1, 0.1, 0.1),
    "white": (0.95, 0.95, 0.95),
    "grey": (0.55, 0.55, 0.55),
    "gray": (0.55, 0.55, 0.55),
    "silver": (0.75, 0.75, 0.78),
    "gold": (0.85, 0.7, 0.2),
    "beige": (0.9, 0.85, 0.7),
    "cyan": (0.2, 0.8, 0.85),
    "violet": (0.55, 0.3, 0.8),
}
_ROUND_TYPES = frozenset(("cup", "mug", "glass", "bottle", "can", "jar", "vase", "kettle", "pot", "candle"))
_BALL_TYPES = frozenset(("apple", "orange", "ball", "lemon", "tomato", "peach", "onion"))
_BOWL_TYPES = frozenset(("bowl",))
_FLOOR = (0.86, 0.84, 0.78, 1.0)
_RESTRICTED_FLOOR = (0.95, 0.35, 0.3, 0.75)
_AREA_FLOOR = (0.6, 0.75, 0.9, 0.35)
_WALL = (0.45, 0.45, 0.5, 0.45)
_FURNITURE = (0.55, 0.38, 0.22, 1.0)
_OBJECT = (0.7, 0.7, 0.72, 1.0)
_OPERATOR = (0.2, 0.65, 0.3, 1.0)
_PERSON = (0.2, 0.45, 0.8, 1.0)
_SKIN = (0.93, 0.78, 0.65, 1.0)
_LABEL = (0.1, 0.1, 0.1, 1.0)
_PLAN = (1.0, 0.55, 0.0, 1.0)
WALL_HEIGHT = 0.6  # [m]
WALL_THICKNESS = 0.05  # [m]

Rgba = tuple[float, float, float, float]


def _color(rgba: Rgba) -> dict[str, float]:
    return {"r": rgba[0], "g": rgba[1], "b": rgba[2], "a": rgba[3]}


def _pose(x: float, y: float, z: float, q: Sequence[float] = (0.0, 0.0, 0.0, 1.0)) -> dict[str, Any]:
    return {
        "position": {"x": x, "y": y, "z": z},
        "orientation": {"x": q[0], "y": q[1], "z": q[2], "w": q[3]},
    }


def _yaw(yaw: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))


def _cube(pose: dict[str, Any], size: Sequence[float], rgba: Rgba) -> dict[str, Any]:
    return {"pose": pose, "size": {"x": size[0], "y": size[1], "z": size[2]}, "color": _color(rgba)}


def _cylinder(
    pose: dict[str, Any], size: Sequence[float], rgba: Rgba, bottom: float = 1.0, top: float = 1.0
) -> dict[str, Any]:
    return {
        "pose": pose,
        "size": {"x": size[0], "y": size[1], "z": size[2]},
        "bottom_scale": bottom,
        "top_scale": top,
        "color": _color(rgba),
    }


def _text(pose: dict[str, Any], text: str, size: float, rgba: Rgba = _LABEL) -> dict[str, Any]:
    return {
        "pose": pose,
        "billboard": True,
        "font_size": size,
        "scale_invariant": True,
        "color": _color(rgba),
        "text": text,
    }


def _entity(
    entity_id: str,
    shapes: Mapping[str, list[dict[str, Any]]],
    *,
    frame: str = WORLD_FRAME,
    frame_locked: bool = False,
    metadata: Mapping[str, str] | None = None,
) -> dict[str, Any]:
    """A scene entity without its timestamp (added when it is encoded); ``shapes``: kind -> primitives."""
    entity: dict[str, Any] = {
        "frame_id": frame,
        "id": entity_id,
        "lifetime": {"sec": 0, "nsec": 0},
        "frame_locked": frame_locked,
        "metadata": [{"key": k, "value": v} for k, v in (metadata or {}).items()],
    }
    for kind in ("arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"):
        entity[kind] = list(shapes.get(kind, []))
    return entity


def _place_entities(place: Any) -> list[dict[str, Any]]:
    """A room, area or piece of furniture as scene entities."""
    label = place.names[0] if place.names else place.id
    meta = {"kind": place.kind, "id": place.id}
    if place.bounds is not None and place.kind != "furniture":
        x0, y0, x1, y1 = place.bounds
        cx, cy, w, h = (x0 + x1) / 2, (y0 + y1) / 2, x1 - x0, y1 - y0
        if place.restricted:
            label += " (restricted)"
            meta["restricted"] = "true"
        if place.kind == "room":
            floor = _RESTRICTED_FLOOR if place.restricted else _FLOOR
            t, hh = WALL_THICKNESS, WALL_HEIGHT
            cubes = [
                _cube(_pose(cx, cy, -0.011), (w, h, 0.02), floor),
                _cube(_pose(cx, y0, hh / 2), (w, t, hh), _WALL),
                _cube(_pose(cx, y1, hh / 2), (w, t, hh), _WALL),
                _cube(_pose(x0, cy, hh / 2), (t, h, hh), _WALL),
                _cube(_pose(x1, cy, hh / 2), (t, h, hh), _WALL),
            ]
        else:
            cubes = [
                _cube(
                    _pose(cx, cy, 0.002),
                    (w, h, 0.004),
                    _RESTRICTED_FLOOR if place.restricted else _AREA_FLOOR,
                )
            ]
        return [
            _entity(
                f"{place.kind}/{place.id}",
                {"cubes": cubes, "texts": [_text(_pose(cx, cy, 0.05), label, 16.0)]},
                metadata=meta,
            )
        ]
    if place.kind == "furniture":
        x, y = (place.position[0], place.position[1]) if place.position is not None else place.pose[:2]
        sx, sy = place.size if place.size is not None else (0.5, 0.5)
        top = place.height if place.height is not None else 0.75
        return [
            _entity(
                f"furniture/{place.id}",
                {
                    "cubes": [_cube(_pose(x, y, top / 2), (sx, sy, max(top, 0.02)), _FURNITURE)],
                    "texts": [_text(_pose(x, y, top + 0.15), label, 12.0)],
                },
                metadata=meta,
            )
        ]
    return []


def _object_shape(obj: Any, pose: dict[str, Any]) -> dict[str, list[dict[str, Any]]]:
    """An object's primitive: a cylinder, a sphere or a box of its size and colour."""
    rgb = _COLOURS.get((obj.color or "").lower())
    rgba: Rgba = (*rgb, 1.0) if rgb is not None else _OBJECT
    sx, sy, sz = obj.size
    kind = (obj.type or "").lower()
    if kind in _BALL_TYPES:
        return {"spheres": [_cube(pose, (sx, sy, sz), rgba)]}
    if kind in _BOWL_TYPES:
        return {"cylinders": [_cylinder(pose, (sx, sy, sz), rgba, bottom=0.6, top=1.0)]}
    if kind in _ROUND_TYPES:
        return {"cylinders": [_cylinder(pose, (sx, sy, sz), rgba)]}
    return {"cubes": [_cube(pose, (sx, sy, sz), rgba)]}


def _person_entity(person: Any, operator_id: str) -> dict[str, Any]:
    """A person: body, head and a label with their name, pose and gesture."""
    x, y = person.position
    colour = _OPERATOR if person.id == operator_id else _PERSON
    name = person.names[0].title() if (person.names and person.named) else "person"
    if person.id == operator_id:
        name = f"{name} (operator)" if name.lower() not in ("me", "operator") else "operator"
    label = name
    if person.pose != "standing":
        label += f", {person.pose}"
    if person.gesture:
        label += f", {person.gesture.replace('_', ' ')}"
    if person.pose == "lying":
        body = _cylinder(
            _pose(x, y, 0.2, (0.0, math.sqrt(0.5), 0.0, math.sqrt(0.5))), (0.4, 0.4, 1.4), colour
        )
        head_z, head = 0.2, (x + 0.85, y)
    else:
        height = 0.75 if person.pose == "sitting" else 1.45
        body = _cylinder(_pose(x, y, height / 2), (0.42, 0.42, height), colour, bottom=0.9, top=1.0)
        head_z, head = height + 0.14, (x, y)
    return _entity(
        f"person/{person.id}",
        {
            "cylinders": [body],
            "spheres": [_cube(_pose(head[0], head[1], head_z), (0.24, 0.24, 0.26), _SKIN)],
            "texts": [_text(_pose(head[0], head[1], head_z + 0.35), label, 14.0)],
        },
        metadata={"kind": "person", "id": person.id, "pose": person.pose, "gesture": person.gesture or ""},
    )


def _plan_entities(
    path: Sequence[tuple[float, float]], goal: tuple[float, float, float]
) -> list[dict[str, Any]]:
    """The planned base path (a line on the floor) and the goal pose (an arrow)."""
    points = [{"x": px, "y": py, "z": 0.03} for px, py in path]
    line = {
        "type": LINE_STRIP,
        "pose": _pose(0.0, 0.0, 0.0),
        "thickness": 0.04,
        "scale_invariant": False,
        "points": points,
        "color": _color(_PLAN),
        "colors": [],
        "indices": [],
    }
    arrow = {
        "pose": _pose(goal[0], goal[1], 0.05, _yaw(goal[2])),
        "shaft_length": 0.35,
        "shaft_diameter": 0.05,
        "head_length": 0.15,
        "head_diameter": 0.12,
        "color": _color(_PLAN),
    }
    meta = {"kind": "plan", "goal": f"{goal[0]:.2f} {goal[1]:.2f} {math.degrees(goal[2]):.0f}°"}
    return [
        _entity("plan/path", {"lines": [line] if len(points) >= 2 else []}, metadata=meta),
        _entity("plan/goal", {"arrows": [arrow]}, metadata=meta),
    ]


# ------------------------------------------------------------------------------------------ the feed


class FoxgloveSink(Protocol):
    """Where a :class:`FoxgloveFeed` sends its messages."""

    @property
    def epoch_ns(self) -> int:
        """Wall-clock time of sim time 0 [ns]: timestamps are this plus sim time."""
        ...

    def wants(self, topic: str) -> bool:
        """Whether anyone would read a message on ``topic`` now (skip encoding it otherwise)."""
        ...

    def publish(self, topic: str, data: bytes, sim_time: float) -> None:
        """Send one JSON-encoded message stamped with a sim time [s]."""
        ...


class _RecorderSink:
    """The executive's open recording, as a sink of the Foxglove channels."""

    def __init__(self, recorder: Recorder, sim_time: float) -> None:
        self.recorder = recorder
        self._epoch = recorder.epoch_for(sim_time)

    @property
    def epoch_ns(self) -> int:
        return self._epoch

    def wants(self, topic: str) -> bool:
        # The recording's decimation (joint_rate) may drop /tf now: then it is not even made.
        return topic in FOXGLOVE_TOPICS_DRAWN and self.recorder.wants(topic)

    def publish(self, topic: str, data: bytes, sim_time: float) -> None:
        self.recorder.write_json(topic, data, sim_time)


@dataclass
class _SinkState:
    """What a sink has been sent: the latched messages once, then everything as it comes."""

    sink: FoxgloveSink
    started: bool = False
    forwards: bool = False  # it also gets the recording table's topics (live sinks do)


def stamp_json(epoch_ns: int, sim_time: float) -> str:
    """A Foxglove time ``{"sec", "nsec"}`` (JSON text) for a sim time on an epoch."""
    sec, nsec = divmod(epoch_ns + round(sim_time * 1e9), 1_000_000_000)
    return '{"sec":%d,"nsec":%d}' % (sec, nsec)  # noqa: UP031


_FEEDS: weakref.WeakKeyDictionary[Executive, FoxgloveFeed] = weakref.WeakKeyDictionary()
_FEEDS_LOCK = threading.Lock()


class FoxgloveFeed:
    """Derive Foxglove's channels from an executive's run and send them to its recording and live sinks.

    Use :meth:`attach` (one feed per executive). From then on every recording the executive
    opens gets ``/tf``, ``/robot_description``, ``/scene`` and ``/log``, and sinks added with
    :meth:`add_sink` get them too, with the recording table's own topics.

    Args:
        ex: The executive.
    """

    def __init__(self, ex: Executive) -> None:
        self.ex = ex
        try:
            path: Path | None = urdf_path(ex.model)
            assert path is not None
            self.urdf = parse_urdf(path.read_text(encoding="utf-8"), source=str(path))
        except (UsageError, OSError, UnicodeDecodeError):
            # No URDF to show: /tf still places the base, and there is no robot description.
            path = None
            base = ex.model.frames.get("base", "base_link")
            self.urdf = Urdf(name=ex.model.name, text="", links=(base,), joints=(), root=base)
        self.urdf_file = path
        self.tree = TransformTree(self.urdf, ex.model)
        self._description = json.dumps({"data": self.urdf.text}, ensure_ascii=False).encode("utf-8")
        links = set(self.tree.frames)
        # Hand -> its tool frame, when /tf names it (a URDF link or a declared tool frame): a held
        # object is drawn there.
        self._tcp_frames = {
            side: frame
            for side in ("left", "right")
            if (frame := ex.model.frames.get(f"{side}_tcp", "")) in links
        }
        self._sinks: list[_SinkState] = []  # replaced, never changed in place: read without a lock
        self._recorder: Recorder | None = None
        self._recorder_state: _SinkState | None = None
        self._states_of: list[_SinkState] | None = None  # the sink list ``_states`` was made from
        self._states: list[_SinkState] = []
        self._forwarding = False
        # The scene: entity id -> (version, sim time, entity without timestamp).
        self._entities: dict[str, tuple[int, float, dict[str, Any]]] = {}
        self._signatures: dict[str, Any] = {}
        self._encoded: dict[int, dict[str, tuple[int, bytes]]] = {}  # epoch -> id -> (version, JSON)
        self._removed: list[str] = []
        self._version = 0
        self._scene_dirty = True
        self._objects_dirty = True
        self._last_scene = -math.inf
        self._next_scene = -math.inf
        self._last_check = -math.inf
        self._open: dict[str, float] = {}
        self._scene_size = 0
        self._build_static()

    @classmethod
    def attach(cls, ex: Executive) -> FoxgloveFeed:
        """Return the executive's feed, making it (and listening to the executive) the first time."""
        with _FEEDS_LOCK:
            feed = _FEEDS.get(ex)
            if feed is None:
                feed = cls(ex)
                _FEEDS[ex] = feed
                ex.on_event(feed.on_event)
            return feed

    @property
    def epoch_ns(self) -> int:
        """The epoch a new live sink should use: the open recording's, else now less sim time."""
        recorder = self.ex.recorder
        now = self.ex.clock.now()
        if recorder is not None:
            return recorder.epoch_for(now)
        epoch = time.time_ns() - round(now * 1e9)
        return epoch - epoch % 1_000_000

    def add_sink(self, sink: FoxgloveSink, *, forward: bool = True) -> None:
        """Send the Foxglove channels (and, with ``forward``, the recording table's topics) to ``sink``.

        Safe from any thread: the sink gets its first messages at the next tick.
        """
        with _FEEDS_LOCK:
            self._sinks = [*self._sinks, _SinkState(sink, forwards=forward)]

    def remove_sink(self, sink: FoxgloveSink) -> None:
        """Stop sending to ``sink`` (safe from any thread)."""
        with _FEEDS_LOCK:
            self._sinks = [s for s in self._sinks if s.sink is not sink]

    # ------------------------------------------------------------------ events

    def on_event(self, topic: str, message: dict[str, Any], now: float) -> None:
        """The executive's event listener: derive and send (called on the ticking thread)."""
        recorder = self.ex.recorder
        sinks = self._sinks
        if not sinks and recorder is None:
            return
        if recorder is not self._recorder or sinks is not self._states_of:
            self._restate(recorder, sinks, now)
        states = self._states
        if topic == "/robot/base":
            self._tick(states, message, now)
        elif topic == "/world/objects":
            self._objects_dirty = True
        elif topic in LOG_TOPICS:
            log = _log_entry(topic, message)
            if log is not None:
                self._send(states, "/log", lambda epoch: _log_json(epoch, now, *log), now)
        if self._forwarding:
            forwards = [s for s in states if s.forwards and s.sink.wants(topic)]
            if forwards:
                data = encode_json(message)
                for state in forwards:
                    state.sink.publish(topic, data, now)

    def _restate(self, recorder: Recorder | None, sinks: list[_SinkState], now: float) -> None:
        """The sinks changed (a recording opened or closed, a live sink came or went)."""
        if recorder is not self._recorder:
            self._recorder = recorder
            self._recorder_state = _SinkState(_RecorderSink(recorder, now)) if recorder is not None else None
        self._states_of = sinks
        self._states = [*sinks, *([self._recorder_state] if self._recorder_state is not None else [])]
        self._forwarding = any(s.forwards for s in self._states)

    def _send(
        self, states: Iterable[_SinkState], topic: str, encode: Callable[[int], str | bytes], now: float
    ) -> None:
        """Encode a message once per epoch and send it to every sink that wants it."""
        by_epoch: dict[int, bytes] = {}
        for state in states:
            if not state.sink.wants(topic):
                continue
            epoch = state.sink.epoch_ns
            data = by_epoch.get(epoch)
            if data is None:
                text = encode(epoch)
                data = text.encode("utf-8") if isinstance(text, str) else text
                by_epoch[epoch] = data
            state.sink.publish(topic, data, now)

    def _tick(self, states: list[_SinkState], base_message: Mapping[str, Any], now: float) -> None:
        """Once per control tick: latched messages for new sinks, the scene when it changed, /tf."""
        for state in states:
            if getattr(state.sink, "resend", False):  # a live client subscribed: latch again
                state.sink.resend = False  # type: ignore[attr-defined]
                state.started = False
        fresh = [s for s in states if not s.started]
        for state in states:
            # A live sink whose viewer may have lost a /scene (its server drops the oldest message
            # when a slow client's backlog fills): the whole scene again, nothing else.
            if state.started and getattr(state.sink, "refresh", False):
                state.sink.refresh = False  # type: ignore[attr-defined]
                fresh.append(state)
        for state in fresh:
            if not state.started:
                state.started = True
                self._start(state, now)
        check_due = now - self._last_check >= SCENE_CHECK or now < self._last_check
        if check_due:
            self._last_check = now
            self._open = self._openings()  # the fingers: 20 steps a second are plenty to draw
        # A sink about to get the whole scene gets it as it is now: objects and people are only
        # looked at while someone wants /scene, so bring them up to date first.
        if (check_due or fresh) and any(s.sink.wants("/scene") for s in states):
            self._update_scene(now)
        scene_due = self._scene_dirty and now >= self._next_scene
        if scene_due or fresh:
            targets = states if scene_due else fresh
            self._send(targets, "/scene", lambda epoch: self._scene_json(epoch, now), now)
            if scene_due:
                self._scene_dirty = False
                self._removed = []
                self._last_scene = now
                self._next_scene = now + max(SCENE_PERIOD, self._scene_size / SCENE_BUDGET)
        if any(s.sink.wants("/tf") for s in states):
            q = self.ex.robot.joint_state().q
            openings = self._open
            base = (float(base_message["x"]), float(base_message["y"]), float(base_message["yaw"]))
            self._send(
                states, "/tf", lambda epoch: self.tree.message(q, openings, base, stamp_json(epoch, now)), now
            )

    def _start(self, state: _SinkState, now: float) -> None:
        """A new sink: the robot description first (and, in a recording, the URDF file itself)."""
        sink = state.sink
        if self.urdf_file is None:
            return
        if isinstance(sink, _RecorderSink):
            sink.recorder.attach(self.urdf_file.name, self.urdf.text.encode("utf-8"), "application/xml", now)
            sink.recorder.add_metadata(
                "saytree.robot",
                {
                    "robot": self.ex.model.name,
                    "urdf": self.urdf_file.name,
                    "scene": self.ex.scene.name,
                    "world_frame": WORLD_FRAME,
                    "base_frame": self.urdf.root,
                },
            )
        if sink.wants("/robot_description"):
            sink.publish("/robot_description", self._description, now)

    def _openings(self) -> dict[str, float]:
        openings: dict[str, float] = {}
        for side in ("left", "right"):
            try:
                openings[side] = float(self.ex.robot.gripper(side).opening)
            except Exception:  # a driver without that gripper
                openings[side] = self.ex.model.gripper.max_opening
        return openings

    # ------------------------------------------------------------------ the scene

    def _set(self, entity_id: str, signature: Any, build: Callable[[], dict[str, Any]], now: float) -> None:
        """Replace an entity when its signature changed."""
        if self._signatures.get(entity_id, _MISSING) == signature:
            return
        self._signatures[entity_id] = signature
        self._version += 1
        self._entities[entity_id] = (self._version, now, build())
        self._scene_dirty = True
        if entity_id in self._removed:
            self._removed.remove(entity_id)

    def _drop(self, entity_id: str) -> None:
        if entity_id in self._entities:
            del self._entities[entity_id]
            self._signatures.pop(entity_id, None)
            self._removed.append(entity_id)
            self._scene_dirty = True

    def _build_static(self) -> None:
        scene = self.ex.scene
        rooms = [p for p in scene.places.values() if p.kind != "furniture"]
        furniture = [p for p in scene.places.values() if p.kind == "furniture"]
        for place in rooms + furniture:  # floors under furniture
            for entity in _place_entities(place):
                self._version += 1
                self._entities[entity["id"]] = (self._version, self.ex.clock.now(), entity)
                self._signatures[entity["id"]] = "static"

    def _update_scene(self, now: float) -> None:
        if self._objects_dirty:
            self._objects_dirty = False
            for obj in self.ex.scene.objects.values():
                self._update_object(obj, now)
            gone = {k for k in self._entities if k.startswith("object/")} - {
                f"object/{o}" for o in self.ex.scene.objects
            }
            for entity_id in gone:
                self._drop(entity_id)
        operator = self.ex.scene.operator.id
        for person in self.ex.scene.all_people():
            signature = (
                round(person.position[0] / POSITION_STEP),
                round(person.position[1] / POSITION_STEP),
                person.pose,
                person.gesture,
                tuple(person.names),
            )
            self._set(
                f"person/{person.id}", signature, functools.partial(_person_entity, person, operator), now
            )
        self._update_plan(now)

    def _update_object(self, obj: Any, now: float) -> None:
        entity_id = f"object/{obj.id}"
        held = obj.held_by
        frame = self._tcp_frames.get(held, "") if held is not None else ""
        if frame:
            signature: Any = ("hand", held, obj.size, obj.color)
            if self._signatures.get(entity_id) == signature:
                return
        meta = {"kind": "object", "id": obj.id, "type": obj.type, "color": obj.color or ""}
        if frame:

            def build() -> dict[str, Any]:
                tcp = self.ex.robot.tcp_world(str(held))
                local = tcp.actInv(np.asarray(obj.position, dtype=np.float64))
                rotation = _xyzw(pin.Quaternion(tcp.rotation.T))  # upright as it was taken
                pose = _pose(float(local[0]), float(local[1]), float(local[2]), rotation)
                return _entity(
                    entity_id,
                    _object_shape(obj, pose),
                    frame=frame,
                    frame_locked=True,
                    metadata={**meta, "held_by": str(held)},
                )

            self._set(entity_id, signature, build, now)
            return
        x, y, z = obj.position
        signature = (
            "world",
            round(x / POSITION_STEP),
            round(y / POSITION_STEP),
            round(z / POSITION_STEP),
            held,
        )
        self._set(
            entity_id,
            signature,
            lambda: _entity(
                entity_id,
                _object_shape(obj, _pose(x, y, z)),
                metadata={**meta, "held_by": held or "", "at": obj.at or ""},
            ),
            now,
        )

    def _update_plan(self, now: float) -> None:
        plan = _planned_path(self.ex)
        if plan is None:
            self._drop("plan/path")
            self._drop("plan/goal")
            return
        signature, path, goal = plan
        entities = _plan_entities(path, goal)
        for entity in entities:
            self._set(entity["id"], signature, functools.partial(dict, entity), now)

    def _scene_json(self, epoch: int, now: float) -> bytes:
        """The whole scene as one SceneUpdate, each entity encoded once per version."""
        cache = self._encoded.setdefault(epoch, {})
        if len(self._encoded) > 4:  # epochs of sinks long gone
            for old in [e for e in self._encoded if e != epoch][:-3]:
                del self._encoded[old]
        parts: list[bytes] = []
        for entity_id, (version, stamp, entity) in self._entities.items():
            cached = cache.get(entity_id)
            if cached is None or cached[0] != version:
                text = json.dumps(
                    {"timestamp": json.loads(stamp_json(epoch, stamp)), **entity},
                    separators=(",", ":"),
                    ensure_ascii=False,
                    default=json_default,
                )
                cached = (version, text.encode("utf-8"))
                cache[entity_id] = cached
            parts.append(cached[1])
        for entity_id in [k for k in cache if k not in self._entities]:
            del cache[entity_id]
        deleted = stamp_json(epoch, now)
        deletions = ",".join(
            '{"timestamp":%s,"type":%d,"id":%s}' % (deleted, DELETE_MATCHING_ID, _json_str(i))  # noqa: UP031
            for i in self._removed
        )
        data = b'{"deletions":[' + deletions.encode("utf-8") + b'],"entities":[' + b",".join(parts) + b"]}"
        self._scene_size = len(data)
        return data


_MISSING = object()


def _planned_path(
    ex: Executive,
) -> tuple[Any, list[tuple[float, float]], tuple[float, float, float]] | None:
    """The running base motion's plan: (signature, floor path from here, goal pose), if one runs."""
    from primitives.behaviours.motion import BaseLeaf

    tip = ex.tree.root.tip()
    if not isinstance(tip, BaseLeaf) or tip.goal is None:
        return None
    goal = (float(tip.goal[0]), float(tip.goal[1]), float(tip.goal[2]))
    legs = [(float(leg[0]), float(leg[1])) for leg in getattr(tip, "_legs", ())]
    motion = getattr(tip, "_motion", None)
    current = getattr(motion, "goal", None)
    ahead = [(float(current[0]), float(current[1]))] if current is not None else []
    signature = (id(tip), goal, tuple(ahead), tuple(legs))
    base = ex.robot.base_state()
    path = [(float(base.x), float(base.y)), *ahead, *legs]
    if math.dist(path[-1], goal[:2]) > 1e-6:
        path.append(goal[:2])
    return signature, path, goal


# --------------------------------------------------------------------------------------------- /log

_STATUS_LEVELS = {
    "failed": LOG_ERROR,
    "rejected": LOG_WARNING,
    "stopped": LOG_WARNING,
    "clarify": LOG_WARNING,
    "unsupported": LOG_WARNING,
}
_VERDICT_LEVELS = {"fail": LOG_ERROR, "halt": LOG_WARNING, "slow": LOG_WARNING, "clip": LOG_WARNING}


def _log_entry(topic: str, message: Mapping[str, Any]) -> tuple[int, str, str] | None:
    """A recording-table message as a log line: (level, name, text), or ``None``."""
    if topic == "/language/command":
        source = f"  ({message['source']})" if message.get("source") else ""
        return (
            LOG_INFO,
            str(message.get("id", "")),
            f"command {json.dumps(message.get('text', ''), ensure_ascii=False)}{source}",
        )
    if topic == "/language/action_status":
        status = str(message.get("status", ""))
        text = status + (f"  {message['message']}" if message.get("message") else "")
        if message.get("step"):
            text += f"  (step {message['step']})"
        return _STATUS_LEVELS.get(status, LOG_INFO), str(message.get("id", "")), text
    if topic == "/safety/event":
        verdict, said = str(message.get("verdict", "")), str(message.get("message", ""))
        text = said if said.startswith(verdict) else f"{verdict}: {said}"
        return _VERDICT_LEVELS.get(verdict, LOG_INFO), str(message.get("guard", "safety")), text
    if topic == "/speech":
        to = f" → {message['to']}" if message.get("to") else ""
        return LOG_INFO, "speech", f"said{to}: {json.dumps(message.get('text', ''), ensure_ascii=False)}"
    return None


def _log_json(epoch: int, now: float, level: int, name: str, text: str) -> str:
    return '{"timestamp":%s,"level":%d,"message":%s,"name":%s,"file":"","line":0}' % (  # noqa: UP031
        stamp_json(epoch, now),
        level,
        _json_str(text),
        _json_str(name),
    )


def record_foxglove(ex: Executive) -> FoxgloveFeed:
    """Give every recording of ``ex`` (the open one and any later) the Foxglove channels."""
    return FoxgloveFeed.attach(ex)


__all__ = [
    "FOXGLOVE_TOPICS_DRAWN",
    "WORLD_FRAME",
    "FoxgloveFeed",
    "FoxgloveSink",
    "TransformTree",
    "Urdf",
    "UrdfJoint",
    "parse_urdf",
    "record_foxglove",
    "stamp_json",
    "urdf_path",
]
