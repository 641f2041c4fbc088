"""The robot interface the executive drives, and a kinematic simulation of it.

:class:`RobotInterface` is what a real driver would implement: read the joint and base state,
send one setpoint per control period, open and close the grippers. :class:`SimRobot` is the
default implementation: it applies setpoints exactly (a perfectly tracking kinematic robot), on
the executive's simulated clock, and keeps the scene in step with it: held objects move with the
hand, released objects fall onto what is below them, people walk their scripted paths.

Nothing in the simulation teleports. Every setpoint is checked against the position, velocity
and acceleration limits and against the previous one (a position change the velocities do not
explain is a jump); a setpoint that breaks a rule is clamped and recorded in
:attr:`SimRobot.violations`, which tests assert stays empty.
"""

from __future__ import annotations

import itertools
import math
from abc import ABC, abstractmethod
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from primitives.actions import SIDES, EscortRequest
from primitives.clock import SimClock
from primitives.motion.errors import InvalidTargetError, MotionError
from primitives.motion.kinematics import Kinematics
from primitives.motion.state import BaseState, JointState
from primitives.world import Person, Place, Scene, SceneObject
from robot_models import RobotModel, UnknownNameError

FloatArray = npt.NDArray[np.float64]

HANDOVER_DISTANCE = 0.6  # [m] a gripper opening this close to a person hands the object over
GRAVITY = 9.81  # [m/s²]
SUPPORT_SLACK = 0.03  # [m] a surface this far above an object's bottom still catches it
CONTAINER_FLOOR = 0.01  # [m] thickness of a container object's bottom
CONTAINER_DEPTH = 0.15  # [m] how far below its rim a container place's floor is (as world.py)
MAX_VIOLATIONS = 1000  # recorded messages kept (the count goes on)
_CHECKED_INDICES = 256  # read-only joint index arrays whose check is remembered


@dataclass(frozen=True)
class GripperState:
    """What one gripper is doing.

    Attributes:
        opening: Distance between the fingers [m].
        moving: The fingers are opening or closing.
        closed: Closing has finished (on an object, or fully).
        holding: Id of the object held, if any.
    """

    opening: float
    moving: bool
    closed: bool
    holding: str | None


class RobotInterface(ABC):
    """A robot the executive can drive one control period at a time.

    Attributes:
        model: The robot's model (names, limits, postures).
    """

    model: RobotModel

    @abstractmethod
    def joint_state(self) -> JointState:
        """Return the state of every joint, in ``model.joint_names`` order."""

    @abstractmethod
    def base_state(self) -> BaseState:
        """Return the base's pose and speeds in the world frame."""

    @abstractmethod
    def command_joints(self, indices: npt.ArrayLike, setpoint: JointState) -> None:
        """Send the setpoint of some joints for the coming control period.

        Raises:
            InvalidTargetError: Non-finite or mis-shaped setpoint.
            MotionError: An index is not a joint of the model.
        """

    @abstractmethod
    def command_base(self, setpoint: BaseState) -> None:
        """Send the base setpoint for the coming control period.

        Raises:
            InvalidTargetError: Non-finite setpoint.
        """

    @abstractmethod
    def open_gripper(self, side: str) -> None:
        """Start opening a gripper (``left``/``right``); it releases what it holds."""

    @abstractmethod
    def close_gripper(self, side: str) -> None:
        """Start closing a gripper; it holds an object that is between its fingers."""

    @abstractmethod
    def gripper(self, side: str) -> GripperState:
        """Return the state of a gripper."""

    @abstractmethod
    def step(self, dt: float) -> None:
        """Advance one control period of ``dt`` seconds, applying the commands sent for it."""

    @abstractmethod
    def base_to_world(self) -> pin.SE3:
        """Return the pose of the base frame in the world."""

    @abstractmethod
    def tcp_world(self, side: str) -> pin.SE3:
        """Return the pose of the ``left`` or ``right`` tool centre point in the world."""

    def escort(self, person: str, request: EscortRequest) -> None:  # noqa: B027 - optional hook
        """Hear that the robot asked ``person`` to follow it, or told them they are there.

        A real driver may track the person from here; the simulator makes them walk.
        """


FOLLOW_GAP = 1.0  # [m] how far behind the robot a simulated person asked to follow stays


@dataclass
class _Gripper:
    opening: float
    target: float
    holding: str | None = None
    offset: FloatArray = field(default_factory=lambda: np.zeros(3))  # object centre in the TCP frame [m]
    contents: dict[str, FloatArray] = field(default_factory=dict)  # objects inside the held one: offset [m]


@dataclass
class _Fall:
    rest_z: float  # [m]
    speed: float = 0.0  # [m/s] downwards


@dataclass
class _Walk:
    route: list[tuple[float, float]]
    lengths: list[float]
    speed: float
    start_after: float
    pose: str  # before setting off
    end_pose: str  # once at the end of the route


class SimRobot(RobotInterface):
    """Kinematic simulation of the robot, the objects it handles and the people around it.

    The simulation starts with the base at ``scene.robot_pose`` and the joints in the ``home``
    posture, at rest. It mutates the scene: object ``position``/``at``/``relation``/``held_by``,
    people's ``position`` along their paths, and ``scene.robot_pose``. ``step(dt)`` does not
    advance the clock; the executive does, and people walk by the clock's time.

    Args:
        model: The robot model.
        scene: The live scene (mutated).
        clock: The executive's simulated clock.

    Attributes:
        violations: Every setpoint that broke a limit or jumped, as a message (clamped when applied).
        violation_count: How many there were (the list keeps the first ``MAX_VIOLATIONS``).
    """

    def __init__(self, model: RobotModel, scene: Scene, clock: SimClock) -> None:
        self.model = model
        self.scene = scene
        self.clock = clock
        self.kinematics = Kinematics(model)
        self.violations: list[str] = []
        self.violation_count = 0
        home = model.posture("home")
        self._joints = JointState.at_rest(home)
        self._commanded = np.zeros(model.nq, dtype=bool)
        self._command = JointState.at_rest(home)
        x, y, yaw = scene.robot_pose
        self._base = BaseState(x, y, yaw)
        self._base_command: BaseState | None = None
        spec = model.gripper
        self._grippers: dict[str, _Gripper] = {
            side: _Gripper(spec.max_opening, spec.max_opening) for side in SIDES
        }
        self._falls: dict[str, _Fall] = {}
        self._carried: dict[str, tuple[str, FloatArray]] = {}  # object -> (person, offset xy)
        self._walks = {p.id: _walk_of(p) for p in scene.all_people() if p.path and p.speed > 0}
        self._followers: dict[str, float] = {}  # person -> walking speed [m/s] while following the robot
        self._tcp_frames = {side: model.frame_id(f"{side}_tcp") for side in SIDES}
        self._tcp_cache: dict[str, pin.SE3] = {}
        lim = model.limits
        self._lower, self._upper = lim.lower, lim.upper
        self._vmax, self._amax, self._jmax = lim.max_velocity, lim.max_acceleration, lim.max_jerk
        self._every_joint = np.arange(model.nq, dtype=np.intp)
        # Read-only index arrays already checked (the leaves' own), by id: array and whether it
        # is every joint in order.
        self._checked_indices: dict[int, tuple[npt.NDArray[np.intp], bool]] = {}
        self._bounds: tuple[float, _Bounds] | None = None  # tolerance bands for the last dt

    # ------------------------------------------------------------------------------- reading

    def joint_state(self) -> JointState:
        """Return the state of every joint (a copy)."""
        return self._joints.copy()

    def base_state(self) -> BaseState:
        """Return the base state (a copy)."""
        return self._base.copy()

    def gripper(self, side: str) -> GripperState:
        """Return the state of the ``left`` or ``right`` gripper.

        Raises:
            UnknownNameError: Not a gripper side.
        """
        g = self._gripper(side)
        moving = abs(g.opening - g.target) > 1e-12
        return GripperState(
            opening=g.opening,
            moving=moving,
            closed=not moving and g.target < self.model.gripper.max_opening,
            holding=g.holding,
        )

    def base_to_world(self) -> pin.SE3:
        """Return the pose of the base frame in the world."""
        b = self._base
        return pin.SE3(pin.utils.rpyToMatrix(0.0, 0.0, b.yaw), np.array([b.x, b.y, 0.0]))

    def tcp_world(self, side: str) -> pin.SE3:
        """Return the pose of a tool centre point in the world.

        Raises:
            UnknownNameError: Not a gripper side.
        """
        self._gripper(side)
        if not self._tcp_cache:  # both tools from one forward pass, valid until the next step()
            base = self.base_to_world()
            poses = self.kinematics.fk_many(self._joints.q, [f"{s}_tcp" for s in SIDES])
            self._tcp_cache = {s: base * pose for s, pose in zip(SIDES, poses, strict=True)}
        return self._tcp_cache[side]

    # ------------------------------------------------------------------------------- commands

    def command_joints(self, indices: npt.ArrayLike, setpoint: JointState) -> None:
        """Send the setpoint of the joints at ``indices`` for the coming control period.

        Raises:
            InvalidTargetError: Non-finite or mis-shaped setpoint.
            MotionError: An index is not a joint of the model.
        """
        idx = _index_vector(indices)
        every = self._checked_indices.get(id(idx))
        if every is None or every[0] is not idx:
            if idx.size and (idx.min() < 0 or idx.max() >= self.model.nq):
                raise MotionError(f"joint indices {idx.tolist()} outside 0..{self.model.nq - 1}")
            every = (idx, idx.size == self.model.nq and bool(np.array_equal(idx, self._every_joint)))
            if not idx.flags.writeable and len(self._checked_indices) < _CHECKED_INDICES:
                self._checked_indices[id(idx)] = every  # read-only: it stays what was checked
        q, v, a = (_float_vector(getattr(setpoint, name)) for name in ("q", "v", "a"))
        for name, arr in (("q", q), ("v", v), ("a", a)):
            if arr.shape != idx.shape:
                raise InvalidTargetError(
                    "joint setpoint", f"{name} has {arr.size} values for {idx.size} joints"
                )
        for name, arr in (("q", q), ("v", v), ("a", a)):
            if not np.isfinite(arr).all():
                raise InvalidTargetError("joint setpoint", f"{name} contains NaN or infinity")
        if every[1]:  # every joint in model order (what the brakes command every tick)
            self._command.q[:], self._command.v[:], self._command.a[:] = q, v, a
            self._commanded.fill(True)
            return
        self._command.q[idx], self._command.v[idx], self._command.a[idx] = q, v, a
        self._commanded[idx] = True

    def command_base(self, setpoint: BaseState) -> None:
        """Send the base setpoint for the coming control period.

        Raises:
            InvalidTargetError: Non-finite setpoint.
        """
        values = (setpoint.x, setpoint.y, setpoint.yaw, setpoint.v, setpoint.w, setpoint.a, setpoint.alpha)
        if not all(isinstance(v, int | float) and math.isfinite(v) for v in values):
            raise InvalidTargetError("base setpoint", "contains NaN or infinity")
        self._base_command = setpoint.copy()

    def open_gripper(self, side: str) -> None:
        """Start opening a gripper; what it holds is released at once.

        Raises:
            UnknownNameError: Not a gripper side.
        """
        g = self._gripper(side)
        g.target = self.model.gripper.max_opening
        if g.holding is not None:
            self._release(g)

    def close_gripper(self, side: str) -> None:
        """Start closing a gripper.

        Raises:
            UnknownNameError: Not a gripper side.
        """
        g = self._gripper(side)
        if g.holding is None:
            g.target = 0.0

    # ------------------------------------------------------------------------------- stepping

    def step(self, dt: float) -> None:
        """Apply this period's setpoints, move the grippers, objects and people.

        Raises:
            MotionError: ``dt`` is not a positive number.
        """
        if not (isinstance(dt, int | float) and math.isfinite(dt) and dt > 0):
            raise MotionError(f"control period must be > 0, got {dt!r}")
        self._tcp_cache.clear()
        self._step_joints(dt)
        self._step_base(dt)
        for side in SIDES:
            self._step_gripper(side, dt)
        self._step_objects(dt)
        self._step_people(dt)
        self.scene.robot_pose = self._base.pose

    def _violation(self, message: str) -> None:
        self.violation_count += 1
        if len(self.violations) < MAX_VIOLATIONS:
            self.violations.append(f"t={self.clock.now():.3f}s: {message}")

    def _step_joints(self, dt: float) -> None:
        old, cmd, mask = self._joints, self._command, self._commanded
        if not (old.v.any() or cmd.v.any() or cmd.a.any()) and (cmd.q == old.q).all():
            # Standing still and told (or left) to stay where they are: nothing can break a
            # limit or jump, and the state is the one it was.
            if old.a.any():
                self._joints = JointState(q=old.q.copy(), v=old.v.copy(), a=np.zeros_like(old.a))
                self._command = self._joints.copy()
            mask.fill(False)
            return
        names = self.model.joint_names
        bounds = self._bounds_for(dt)
        q, v, a = old.q.copy(), np.zeros_like(old.v), np.zeros_like(old.a)
        # held joints: their last setpoint's position, at rest
        held = ~mask
        if held.any() and old.v.any():
            stopped = held & (np.abs(old.v) > bounds.v_stop)
            for i in np.flatnonzero(stopped):
                self._violation(
                    f"{names[i]}: no setpoint while moving at {old.v[i]:.4f} (stopped without braking)"
                )
        if mask.any():
            idx: slice | npt.NDArray[np.intp] = slice(None) if mask.all() else np.flatnonzero(mask)
            new_q, new_v, new_a = cmd.q[idx], cmd.v[idx], cmd.a[idx]  # read only
            lo, hi = self._lower[idx], self._upper[idx]
            vmax, amax = self._vmax[idx], self._amax[idx]
            old_q = old.q[idx]
            expected = old_q + dt * (old.v[idx] + new_v) / 2
            jump = np.abs(new_q - expected) > bounds.tol_q[idx]
            bad = (
                jump
                | (new_q < bounds.q_low[idx])
                | (new_q > bounds.q_high[idx])
                | (np.abs(new_v) > bounds.v_max[idx])
                | (np.abs(new_a) > bounds.a_max[idx])
            )
            if bad.any():
                self._joint_violations(idx, new_q, new_v, new_a, old_q, jump, bounds)
            if jump.any():
                new_q = np.where(jump, old_q + np.clip(new_q - old_q, -vmax * dt, vmax * dt), new_q)
            q[idx] = np.minimum(np.maximum(new_q, lo), hi)
            v[idx] = np.minimum(np.maximum(new_v, -vmax), vmax)
            a[idx] = np.minimum(np.maximum(new_a, -amax), amax)
        self._joints = JointState(q=q, v=v, a=a)
        # uncommanded joints hold this position next period
        self._command = self._joints.copy()
        mask.fill(False)

    def _bounds_for(self, dt: float) -> _Bounds:
        """The limits with the checks' tolerances, for a control period (made once per ``dt``)."""
        if self._bounds is None or self._bounds[0] != dt:
            self._bounds = (
                dt,
                _Bounds(
                    q_low=self._lower - 1e-7,
                    q_high=self._upper + 1e-7,
                    v_max=self._vmax * (1 + 1e-6) + 1e-9,
                    a_max=self._amax * (1 + 1e-6) + 1e-9,
                    tol_q=self._jmax * dt**3 / 2 + 1e-7,
                    v_stop=self._amax * dt * (1 + 1e-6) + 1e-9,
                ),
            )
        return self._bounds[1]

    def _joint_violations(
        self,
        idx: slice | npt.NDArray[np.intp],
        new_q: FloatArray,
        new_v: FloatArray,
        new_a: FloatArray,
        old_q: FloatArray,
        jump: npt.NDArray[np.bool_],
        bounds: _Bounds,
    ) -> None:
        """Record what a joint setpoint broke, by check then by joint."""
        names = self.model.joint_names
        joint = self._every_joint[idx]
        checks = (
            ("position", (new_q < bounds.q_low[idx]) | (new_q > bounds.q_high[idx]), new_q),
            ("velocity", np.abs(new_v) > bounds.v_max[idx], new_v),
            ("acceleration", np.abs(new_a) > bounds.a_max[idx], new_a),
            ("jump", jump, new_q - old_q),
        )
        for what, bad, values in checks:
            for k in np.flatnonzero(bad):
                self._violation(f"{names[joint[k]]}: {what} {values[k]:.5f} breaks its limit or its velocity")

    def _step_base(self, dt: float) -> None:
        old, cmd = self._base, self._base_command
        self._base_command = None
        lim = self.model.base_limits
        if cmd is None:
            if abs(old.v) > lim.max_linear_acceleration * dt * (1 + 1e-6) + 1e-9 or (
                abs(old.w) > lim.max_angular_acceleration * dt * (1 + 1e-6) + 1e-9
            ):
                self._violation(f"base: no setpoint while moving (v={old.v:.3f}, w={old.w:.3f})")
            self._base = BaseState(old.x, old.y, old.yaw)
            return
        if (cmd.x, cmd.y, cmd.yaw) == (old.x, old.y, old.yaw) and not (
            cmd.v or cmd.w or cmd.a or cmd.alpha or old.v or old.w
        ):
            self._base = BaseState(old.x, old.y, old.yaw)  # held still where it stands: nothing to check
            return
        new = cmd.copy()
        for what, value, limit in (
            ("linear velocity", new.v, lim.max_linear_velocity),
            ("angular velocity", new.w, lim.max_angular_velocity),
            ("linear acceleration", new.a, lim.max_linear_acceleration),
            ("angular acceleration", new.alpha, lim.max_angular_acceleration),
        ):
            if abs(value) > limit * (1 + 1e-6) + 1e-9:
                self._violation(f"base: {what} {value:.4f} above its limit {limit}")
        new.v = _clamp(new.v, lim.max_linear_velocity)
        new.w = _clamp(new.w, lim.max_angular_velocity)
        new.a = _clamp(new.a, lim.max_linear_acceleration)
        new.alpha = _clamp(new.alpha, lim.max_angular_acceleration)
        # the pose change must be what the speeds produce, along the heading (no sideways slip)
        tol_yaw = lim.max_angular_jerk * dt**3 / 2 + 1e-7
        expected_yaw = old.yaw + dt * (old.w + new.w) / 2
        if abs(new.yaw - expected_yaw) > tol_yaw:
            self._violation(f"base: yaw jumped by {new.yaw - old.yaw:.5f} rad at w={new.w:.4f}")
            new.yaw = old.yaw + _clamp(new.yaw - old.yaw, lim.max_angular_velocity * dt)
        mid_yaw = (old.yaw + new.yaw) / 2
        step = dt * (old.v + new.v) / 2
        ex, ey = old.x + step * math.cos(mid_yaw), old.y + step * math.sin(mid_yaw)
        tol_xy = lim.max_linear_jerk * dt**3 / 2 + abs(step) * abs(new.yaw - old.yaw) ** 2 + 1e-6
        if math.hypot(new.x - ex, new.y - ey) > tol_xy:
            self._violation(
                f"base: position jumped by ({new.x - old.x:.5f}, {new.y - old.y:.5f}) m at v={new.v:.4f}"
            )
            new.x, new.y = ex, ey
        self._base = new

    # ------------------------------------------------------------------------------- grippers

    def _gripper(self, side: str) -> _Gripper:
        if side not in self._grippers:
            raise UnknownNameError("gripper side", side, list(SIDES))
        return self._grippers[side]

    def _step_gripper(self, side: str, dt: float) -> None:
        g = self._grippers[side]
        spec = self.model.gripper
        if abs(g.opening - g.target) <= 1e-12:
            return
        rate = spec.max_opening / spec.closing_time
        if g.target > g.opening:
            g.opening = min(g.target, g.opening + rate * dt)
            return
        g.opening = max(g.target, g.opening - rate * dt)
        candidate = self._object_between_fingers(side)
        if candidate is not None and g.opening <= _width(candidate):
            g.opening = g.target = _width(candidate)
            self._attach(side, g, candidate)

    def _object_between_fingers(self, side: str) -> SceneObject | None:
        spec = self.model.gripper
        tcp = self.tcp_world(side).translation
        best: tuple[float, SceneObject] | None = None
        for obj in self.scene.objects.values():
            if obj.held_by is not None or _width(obj) >= spec.max_opening:
                continue
            distance = float(np.linalg.norm(np.asarray(obj.position) - tcp))
            if distance <= spec.attach_tolerance and (best is None or distance < best[0]):
                best = (distance, obj)
        return None if best is None else best[1]

    def _attach(self, side: str, g: _Gripper, obj: SceneObject) -> None:
        transform_tcp_to_world = self.tcp_world(side)
        g.holding = obj.id
        g.offset = transform_tcp_to_world.actInv(np.asarray(obj.position, dtype=np.float64))
        g.contents = {o.id: np.asarray(o.position) - np.asarray(obj.position) for o in self._inside(obj.id)}
        self._falls.pop(obj.id, None)
        obj.held_by, obj.at = side, None

    def _inside(self, container_id: str) -> list[SceneObject]:
        """Objects in a container, and in containers inside it."""
        found: list[SceneObject] = []
        frontier = [container_id]
        while frontier:
            current = frontier.pop()
            for o in self.scene.objects.values():
                if o.at == current and o.held_by is None and o.id not in (f.id for f in found):
                    found.append(o)
                    frontier.append(o.id)
        return found

    def _release(self, g: _Gripper) -> None:
        assert g.holding is not None  # callers check
        obj = self.scene.obj(g.holding)
        g.holding = None
        g.contents = {}
        x, y, z = obj.position
        person = self._person_near(x, y)
        if person is not None:
            obj.held_by, obj.at = person.id, None
            self._carried[obj.id] = (person.id, np.array([x - person.position[0], y - person.position[1]]))
            return
        obj.held_by = None
        at, relation, rest_z = self._landing(obj)
        obj.at, obj.relation = at, relation
        if rest_z < z:
            self._falls[obj.id] = _Fall(rest_z)
        else:
            obj.position = (x, y, rest_z)

    def _person_near(self, x: float, y: float) -> Person | None:
        best: tuple[float, Person] | None = None
        for person in self.scene.all_people():
            distance = math.hypot(person.position[0] - x, person.position[1] - y)
            if distance <= HANDOVER_DISTANCE and (best is None or distance < best[0]):
                best = (distance, person)
        return None if best is None else best[1]

    def _landing(self, obj: SceneObject) -> tuple[str | None, str, float]:
        """Where an object let go of comes to rest: the highest surface below it, else the floor."""
        x, y, z = obj.position
        half = obj.size[2] / 2
        bottom = z - half
        best: tuple[float, str | None, str] = (half, self.scene.room_at(x, y), "on")
        inside = {o.id for o in self._inside(obj.id)}
        for other in self.scene.objects.values():
            if not other.contains or other.id == obj.id or other.id in inside or other.held_by is not None:
                continue
            ox, oy, oz = other.position
            sx, sy, sz = other.size
            if abs(x - ox) <= sx / 2 and abs(y - oy) <= sy / 2 and oz + sz / 2 <= bottom + SUPPORT_SLACK:
                floor = oz - sz / 2 + CONTAINER_FLOOR
                if floor + half > best[0]:
                    best = (floor + half, other.id, "in")
        for place in self.scene.places.values():
            if place.kind != "furniture" or not (place.supports or place.contains):
                continue
            top = _surface(place)
            if place.contains_point(x, y) and top is not None and top <= bottom + SUPPORT_SLACK:
                rest = (top - CONTAINER_DEPTH if place.contains and not place.supports else top) + half
                relation = "in" if place.contains and not place.supports else "on"
                if rest > best[0]:
                    best = (rest, place.id, relation)
        return best[1], best[2], best[0]

    # ------------------------------------------------------------------------------- objects

    def _step_objects(self, dt: float) -> None:
        for side in SIDES:
            g = self._grippers[side]
            if g.holding is None:
                continue
            position = self.tcp_world(side).act(g.offset)
            obj = self.scene.obj(g.holding)
            obj.position = (float(position[0]), float(position[1]), float(position[2]))
            for inner_id, offset in g.contents.items():
                inner = self.scene.obj(inner_id)
                p = position + offset
                inner.position = (float(p[0]), float(p[1]), float(p[2]))
        for object_id, fall in list(self._falls.items()):
            obj = self.scene.obj(object_id)
            fall.speed += GRAVITY * dt
            z = max(fall.rest_z, obj.position[2] - fall.speed * dt)
            obj.position = (obj.position[0], obj.position[1], z)
            if z <= fall.rest_z:
                del self._falls[object_id]
        for object_id, (person_id, offset) in list(self._carried.items()):
            obj = self.scene.obj(object_id)
            if obj.held_by != person_id:
                del self._carried[object_id]
                continue
            person = self.scene.person(person_id)
            obj.position = (person.position[0] + offset[0], person.position[1] + offset[1], obj.position[2])

    def _step_people(self, dt: float) -> None:
        now = self.clock.now()
        for person_id, walk in self._walks.items():
            person = self.scene.person(person_id)
            person.position = _walk_position(walk, now)
            person.room = self.scene.room_at(*person.position) or person.room
            person.pose = _walk_pose(walk, now)
        for person_id, speed in self._followers.items():
            # A person asked to follow walks towards the robot and stops a metre behind it; when
            # the robot comes closer, they step back.
            person = self.scene.person(person_id)
            dx, dy = self._base.x - person.position[0], self._base.y - person.position[1]
            gap = math.hypot(dx, dy)
            if gap > FOLLOW_GAP:
                k = min(speed * dt, gap - FOLLOW_GAP) / gap
            elif 1e-9 < gap < FOLLOW_GAP - 0.25:  # the robot comes towards them: they step back
                k = -min(speed * dt, FOLLOW_GAP - 0.25 - gap) / gap
            else:
                continue
            person.position = (person.position[0] + k * dx, person.position[1] + k * dy)
            person.room = self.scene.room_at(*person.position) or person.room

    def escort(self, person: str, request: EscortRequest) -> None:
        """The simulated people's side of an escort.

        Asked to follow (``follow_me``), a person walks after the robot (at their ``speed``,
        stopping ``FOLLOW_GAP`` behind it) until told they are there (``arrived``); a scripted
        walk of theirs ends.
        """
        if self.scene.kind_of(person) != "person":
            return
        if request == "follow_me":
            self._walks.pop(person, None)
            self._followers[person] = max(0.3, self.scene.person(person).speed)
            self.scene.person(person).pose = "standing"  # they get up to walk
        else:
            self._followers.pop(person, None)

    def walk(self, person_id: str, *, pose: str | None = None) -> None:
        """(Re)start a person's scripted walk from where they stand now.

        Reads the person's ``path``, ``speed`` and ``start_after`` (an absolute sim time [s]) as
        they are now, so a mission can send someone walking mid-run. They keep their pose until
        they set off, stand while they walk, and take ``pose`` (default: the one they had) when
        they stop; with no path to walk, they take ``pose`` at once.
        """
        person = self.scene.person(person_id)
        end = self._walks[person_id].end_pose if person_id in self._walks else person.pose
        if pose is not None:
            end = pose
        if person.path and person.speed > 0:
            self._walks[person_id] = _walk_of(person, end_pose=end)
        else:
            self._walks.pop(person_id, None)
            person.pose = end

    def falling(self) -> bool:
        """Tell whether a released object is still falling."""
        return bool(self._falls)


@dataclass(frozen=True)
class _Bounds:
    """Joint limits widened by the simulator's tolerances (beyond them a setpoint is a violation)."""

    q_low: FloatArray  # [m | rad]
    q_high: FloatArray  # [m | rad]
    v_max: FloatArray  # [m/s | rad/s]
    a_max: FloatArray  # [m/s² | rad/s²]
    tol_q: FloatArray  # [m | rad] position change the velocities do not explain
    v_stop: FloatArray  # [m/s | rad/s] a joint left without a setpoint may be this fast


def _clamp(value: float, limit: float) -> float:
    """``value`` within ``[-limit, limit]`` (``float(np.clip(...))`` for one finite number)."""
    return float(min(max(value, -limit), limit))


def _index_vector(indices: npt.ArrayLike) -> npt.NDArray[np.intp]:
    """Joint indices as a flat ``intp`` array (the leaves' own arrays pass through as they are)."""
    if isinstance(indices, np.ndarray) and indices.dtype == np.intp and indices.ndim == 1:
        return indices
    return np.asarray(indices, dtype=np.intp).reshape(-1)


def _float_vector(values: npt.ArrayLike) -> FloatArray:
    """A setpoint array as a flat float64 array (no copy when it is one already)."""
    if isinstance(values, np.ndarray) and values.dtype == np.float64 and values.ndim == 1:
        return values
    return np.asarray(values, dtype=np.float64).reshape(-1)


def _width(obj: SceneObject) -> float:
    """The narrowest extent of an object: what the fingers close on [m]."""
    return float(min(obj.size))


def _surface(place: Place) -> float | None:
    return place.height


def _walk_of(person: Person, *, end_pose: str | None = None) -> _Walk:
    route = [(float(person.position[0]), float(person.position[1]))] + [
        (float(x), float(y)) for x, y in person.path
    ]
    lengths = [math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in itertools.pairwise(route)]
    return _Walk(
        route=route,
        lengths=lengths,
        speed=person.speed,
        start_after=person.start_after,
        pose=person.pose,
        end_pose=end_pose or person.pose,
    )


def _walk_pose(walk: _Walk, now: float) -> str:
    """A walker's pose: theirs until they set off, standing on the way, the end pose once there."""
    if now < walk.start_after:
        return walk.pose
    travelled = (now - walk.start_after) * walk.speed
    return "standing" if travelled < sum(walk.lengths) else walk.end_pose


def _walk_position(walk: _Walk, now: float) -> tuple[float, float]:
    """Where a person walking a route at constant speed is at time ``now`` [s]."""
    travelled = max(0.0, now - walk.start_after) * walk.speed
    for (a, b), length in zip(itertools.pairwise(walk.route), walk.lengths, strict=True):
        if travelled <= length and length > 0:
            f = travelled / length
            return (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]))
        travelled -= length
    return walk.route[-1]


__all__ = ["HANDOVER_DISTANCE", "SIDES", "GripperState", "RobotInterface", "SimRobot"]
