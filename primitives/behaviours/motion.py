"""Motion leaves: drive the base, move joint groups, reach with a hand, look, brake.

Each leaf plans in ``initialise()`` and sends exactly one Ruckig setpoint per ``update()``.
All of them obey the task context's :class:`~primitives.context.MotionGate`: while the gate is
halted (pause, a person too close) they brake to rest with the jerk-limited brake and hold; when
it opens again they re-plan from wherever the robot now is. ``terminate()`` drops the motion;
whatever runs next (the STOP branch, the idle brake, the next step) commands the robot in the
same tick, so the robot is never left without a setpoint while it moves.
"""

from __future__ import annotations

import math
from typing import Any, ClassVar, Literal

import numpy as np
import numpy.typing as npt
import pinocchio as pin
from py_trees.common import Status

from primitives.actions import Side
from primitives.behaviours.base import Leaf, one_of
from primitives.context import TaskContext
from primitives.errors import IKError, SceneError
from primitives.geometry import (
    person_standoff_pose,
    place_point,
    stand_pose_facing,
    support_place,
    world_to_base,
)
from primitives.motion import (
    ApproachTarget,
    BaseBrake,
    BaseMotion,
    BaseState,
    BaseVelocityTracker,
    JointBrake,
    JointMotion,
    JointState,
)
from primitives.motion.errors import InvalidTargetError
from primitives.motion.planner import floor_plan
from primitives.motion.profile import LimitScale, MotionProfile
from primitives.sensing import camera_pose, in_view, visible
from primitives.world import Place, Scene
from robot_models.errors import SaytreeError, UnknownNameError

DriveMode = Literal["at", "near", "grasp", "place"]
"""Where :class:`DriveTo` stops: at the place's pose, near an entity (stand-off), facing an object
to grasp, facing the spot to put the item down on."""
ReachStage = Literal["pregrasp", "grasp", "lift", "above", "place", "retreat"]
"""The stage of a grasp or a place a :class:`Reach` moves the hand to."""

APPROACH_DISTANCE = 0.10  # [m] pre-grasp / retreat distance along the approach axis
MIN_RELATIVE_MOVE = 0.03  # [m] a relative move the floor plan cuts shorter than this is refused
AIM_PERIOD = 0.1  # [s] a follower detouring round furniture chooses its footstep this often
TRAIL_SPACING = 0.2  # [m] footsteps of a followed person are remembered this far apart
TRAIL_POINTS = 150  # footsteps remembered (30 m of walking)
ARRIVED_NEAR = 1.5  # [m] following someone "to" furniture ends this close to its standing pose
LIFT_HEIGHT = 0.08  # [m] lift after grasping, above the surface before placing


class MotionLeaf(Leaf, register=False):
    """A leaf that drives part of the robot along a Ruckig trajectory, under the motion gate.

    Subclasses implement :meth:`plan` (start a trajectory from the current state, return its
    duration), :meth:`step_motion` (one setpoint; return whether the goal is reached) and the
    two brake hooks. A planning error becomes FAILURE with a message a person can act on.

    ``speed`` and ``manner`` are the step's (``slow``, ``careful``): the policy's motion table
    (``ctx.profiles``) turns them into scale factors on the velocity, acceleration and jerk
    limits. The proximity guard's slow-down caps the velocity factor further; the lower wins.
    """

    PROFILE_PARAMETERS: ClassVar[tuple[str, ...]] = ("speed", "manner")

    def __init__(
        self,
        name: str,
        *,
        ctx: TaskContext,
        speed: str = "normal",
        manner: str = "",
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, ctx=ctx, behaviour_class_name=behaviour_class_name)
        self._error: str | None = None
        self._braking = False
        self.speed = speed
        self.manner = manner
        self.profile: MotionProfile = ctx.profiles.resolve(speed, manner)
        self._scale = self.profile.scale

    def set_profile(self, speed: str | None, manner: str | None) -> None:
        """Run with a step's speed class and manner (before the tree is set up)."""
        self.speed = speed or "normal"
        self.manner = manner or ""
        self.profile = self.ctx.profiles.resolve(self.speed, self.manner)

    def profile_scale(self) -> LimitScale:
        """The limit factors this leaf's motion runs with, before the proximity guard's cap."""
        return self.profile.scale

    def current_scale(self) -> LimitScale:
        """The limit factors in effect now: the profile's, capped by the motion gate."""
        gate = self.ctx.gate
        return self.profile_scale().capped(gate.speed_scale).lowest(gate.limit)

    def describe_limits(self, scale: LimitScale) -> str:
        """Say what the limits are, for the dump ("≤ 0.60 m/s")."""
        return f"≤ {scale.velocity:.0%} of joint speed"

    def initialise(self) -> None:
        self._error = None
        self._braking = False
        self._scale = self.current_scale()
        if self.ctx.gate.halted:
            self.start_brake()
            self._braking = True
            return
        self._plan_or_fail()

    def update(self) -> Status:
        if self._error is not None:
            self.feedback_message = self._error
            return Status.FAILURE
        gate = self.ctx.gate
        if gate.halted:
            if not self._braking:
                self.start_brake()
                self._braking = True
            self.step_brake()
            self.feedback_message = f"holding: {gate.reason}" if gate.reason else "holding"
            return Status.RUNNING
        if self._braking:
            # Resume: re-plan from where the robot is now.
            self._braking = False
            self._scale = self.current_scale()
            if not self._plan_or_fail():
                self.feedback_message = self._error or ""
                return Status.FAILURE
        elif (scale := self.current_scale()) != self._scale:
            self._scale = scale
            self.rescale(self._scale)
        if self.step_motion():
            return Status.SUCCESS
        return Status.RUNNING

    def _plan_or_fail(self) -> bool:
        try:
            duration = self.plan(self._scale)
        except SaytreeError as exc:
            self._error = self.describe_failure(exc)
            return False
        note = self.plan_note()
        self.feedback_message = f"planned {duration:.2f} s, {self.describe_limits(self._scale)}" + (
            f"; {note}" if note else ""
        )
        return True

    def plan_note(self) -> str:
        """Something the plan changed that a person should know ("only 1.2 of 3 m forward: …")."""
        return ""

    def describe_failure(self, exc: Exception) -> str:
        """Turn a planning error into a status message (subclasses add what they were doing)."""
        return str(exc)

    def plan(self, speed_scale: LimitScale) -> float:
        """Start a trajectory from the current state and return its duration [s]."""
        raise NotImplementedError

    def rescale(self, speed_scale: LimitScale) -> None:
        """Apply new limit factors to the running trajectory."""
        raise NotImplementedError

    def step_motion(self) -> bool:
        """Send one setpoint; return whether the goal has been reached."""
        raise NotImplementedError

    def start_brake(self) -> None:
        """Start a jerk-limited brake of the parts this leaf moves."""
        raise NotImplementedError

    def step_brake(self) -> None:
        """Send one braking (or holding) setpoint."""
        raise NotImplementedError


class BaseLeaf(MotionLeaf, register=False):
    """Drives the mobile base to a goal pose computed at activation, through waypoints.

    Each leg between waypoints is one turn-drive-turn :class:`BaseMotion`; intermediate waypoints
    take the heading of the next leg, so the robot turns once at each corner.
    """

    def __init__(
        self,
        name: str,
        *,
        ctx: TaskContext,
        speed: str = "normal",
        manner: str = "",
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, ctx=ctx, speed=speed, manner=manner, behaviour_class_name=behaviour_class_name)
        self._motion = BaseMotion(ctx.model.base_limits, ctx.dt)
        self._brake = BaseBrake(ctx.model.base_limits, ctx.dt)
        self.goal: tuple[float, float, float] | None = None
        self._legs: list[tuple[float, float, float]] = []

    def goal_pose(self) -> tuple[float, float, float]:
        """Return the goal pose x, y [m], yaw [rad] in the world."""
        raise NotImplementedError

    def waypoints(self, start: tuple[float, float], goal: tuple[float, float]) -> list[tuple[float, float]]:
        """Floor points to drive through, the goal last (default: straight there)."""
        del start
        return [goal]

    def allow_reverse(self) -> bool:
        """Whether the base may back up to the goal instead of turning around."""
        return False

    def describe_limits(self, scale: LimitScale) -> str:
        return f"≤ {self.ctx.model.base_limits.max_linear_velocity * scale.velocity:.2f} m/s"

    def plan(self, speed_scale: LimitScale) -> float:
        self.goal = self.goal_pose()
        state = self.ctx.robot.base_state()
        points = self.waypoints((state.x, state.y), self.goal[:2])
        legs: list[tuple[float, float, float]] = []
        for k, there in enumerate(points[:-1]):  # corners; their heading is set when the leg starts
            here = (state.x, state.y) if k == 0 else points[k - 1]
            legs.append((there[0], there[1], math.atan2(there[1] - here[1], there[0] - here[0])))
        legs.append(self.goal)
        self._legs = legs
        return self._start_leg(speed_scale)

    def _start_leg(self, speed_scale: LimitScale) -> float:
        leg = self._legs.pop(0)
        if self._legs:  # a corner: face the next leg before leaving it
            nxt = self._legs[0]
            leg = (leg[0], leg[1], math.atan2(nxt[1] - leg[1], nxt[0] - leg[0]))
        return self._motion.start(
            self.ctx.robot.base_state(), leg, speed_scale=speed_scale, allow_reverse=self.allow_reverse()
        )

    def rescale(self, speed_scale: LimitScale) -> None:
        self._motion.set_speed_scale(speed_scale)

    def step_motion(self) -> bool:
        self.ctx.robot.command_base(self._motion.step())
        if self._motion.done and self._legs:
            self._start_leg(self._scale)
            return False
        return self._motion.done

    def start_brake(self) -> None:
        self._brake.start(self.ctx.robot.base_state())

    def step_brake(self) -> None:
        self.ctx.robot.command_base(self._brake.step())


class DriveTo(BaseLeaf):
    """Drive to where the robot should stand for a target.

    ``mode`` says what for: ``at`` a place's standing pose; ``grasp`` facing an object with the
    ``side`` arm; ``place`` facing the free spot of ``item`` on the target; ``near`` a person or
    object, ``standoff`` metres short of it, facing it. The path keeps clear of the people
    standing around, except ``ignore`` (the person being escorted) and a person target.
    """

    PARAMETERS = (
        "target",
        "mode",
        "side",
        "item",
        "standoff",
        "ignore",
        "near",
        *MotionLeaf.PROFILE_PARAMETERS,
    )

    def __init__(
        self,
        name: str,
        *,
        ctx: TaskContext,
        target: str,
        mode: DriveMode = "at",
        side: Side = "left",
        item: str = "",
        standoff: float = 1.0,
        ignore: str = "",
        near: str = "",
        speed: str = "normal",
        manner: str = "",
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, ctx=ctx, speed=speed, manner=manner, behaviour_class_name=behaviour_class_name)
        self.ignore = ignore  # a person the path need not keep clear of (the one being escorted)
        self.near = near  # place mode: put the item next to this entity
        self.target = target
        self.mode = one_of(name, "mode", mode, DriveMode)
        self.side = one_of(name, "side", side, Side)
        self.item = item
        self.standoff = standoff  # [m]

    def goal_pose(self) -> tuple[float, float, float]:
        scene = self.ctx.scene
        kind = scene.kind_of(self.target)
        if kind is None:
            raise SceneError(scene.source, "", f"nothing called {self.target!r} in the scene")
        if kind == "person" or self.mode == "near":
            xy = _entity_xy(self.ctx, self.target)
            state = self.ctx.robot.base_state()
            return _free_standoff(scene, (state.x, state.y, state.yaw), xy, self.standoff)
        if self.mode == "place" and self.item:
            spot = place_point(scene, self.target, scene.obj(self.item), self.near)
            return stand_pose_facing(_support(scene, self.target), spot, self.side)
        if kind == "object":
            return stand_pose_facing(_support(scene, self.target), scene.obj(self.target).position, self.side)
        return scene.place(self.target).pose

    def waypoints(self, start: tuple[float, float], goal: tuple[float, float]) -> list[tuple[float, float]]:
        scene = self.ctx.scene
        skip = {self.target, self.ignore} if scene.kind_of(self.target) == "person" else {self.ignore}
        people = [p.position for p in scene.all_people() if p.id not in skip]
        return floor_plan(scene).plan(start, goal, people)

    def describe_failure(self, exc: Exception) -> str:
        return f"cannot drive to {self.target}: {exc}"


class DriveRelative(BaseLeaf):
    """Drive a distance in a direction and/or turn, relative to where the robot is."""

    PARAMETERS = ("direction", "distance", "turn", "away", *MotionLeaf.PROFILE_PARAMETERS)

    def __init__(
        self,
        name: str,
        *,
        ctx: TaskContext,
        direction: str = "forward",
        distance: float = 0.0,
        turn: float = 0.0,
        away: str = "",
        speed: str = "normal",
        manner: str = "",
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, ctx=ctx, speed=speed, manner=manner, behaviour_class_name=behaviour_class_name)
        self.direction = direction
        self.distance = distance  # [m]
        self.turn = turn  # [deg], positive to the left
        self.away = away  # direction "away": the entity to move straight away from
        self._origin: tuple[float, float, float] | None = None
        self.note = ""  # why the move is shorter than asked, when it is

    def initialise(self) -> None:
        state = self.ctx.robot.base_state()
        self._origin = (state.x, state.y, state.yaw)
        super().initialise()

    def goal_pose(self) -> tuple[float, float, float]:
        """The pose ``distance`` along the direction, as far as the floor plan lets the base go.

        The straight line is checked like a planned path: it stops short of furniture, of
        people (keeping the planner's clearance), of restricted rooms and of the plan's edge,
        and says so; when not even a few centimetres are free the move is refused. From where
        the base may not be (a restricted room, off the plan) it may move only outwards, and
        ``out`` drives to the nearest free floor.
        """
        assert self._origin is not None  # set in initialise()
        x, y, yaw = self._origin
        self.note = ""
        plan = floor_plan(self.ctx.scene)
        if self.direction == "out":
            point = plan.nearest_free(x, y) if plan.blocker(x, y) is not None else (x, y)
            if point is None:
                raise InvalidTargetError("relative move", "there is no free floor to move out to")
            return (point[0], point[1], math.atan2(point[1] - y, point[0] - x) if point != (x, y) else yaw)
        if self.direction == "away":
            there = _entity_xy(self.ctx, self.away)
            course = math.atan2(y - there[1], x - there[0])  # from it, through the robot
        else:
            heading = {"forward": 0.0, "backward": math.pi, "left": math.pi / 2, "right": -math.pi / 2}[
                self.direction
            ]
            if self.direction in ("left", "right") and self.distance == 0.0:
                heading = 0.0
            course = yaw + heading
        goal = (x + self.distance * math.cos(course), y + self.distance * math.sin(course))
        final_yaw = yaw + math.radians(self.turn)
        if self.direction in ("left", "right") and self.distance > 0:
            final_yaw = course + math.radians(self.turn)
        if self.distance <= 0.0:
            return (x, y, final_yaw)
        scene = self.ctx.scene
        people = [(scene.spoken_name(p.id), p.position) for p in scene.all_people()]
        reached, why = plan.clip((x, y), goal, people)
        travel = math.dist((x, y), reached)
        if why is not None:
            if travel < MIN_RELATIVE_MOVE:
                raise InvalidTargetError(
                    "relative move", f"I can't move {self.direction} from here: {why} {_be(why)} in the way"
                )
            self.note = (
                f"only {travel:.2f} of {self.distance:g} m {self.direction}: {why} {_be(why)} in the way"
            )
            self.ctx.events(
                "/safety/event", {"guard": "Floor plan", "verdict": "clip", "message": f"moving {self.note}"}
            )
        return (reached[0], reached[1], final_yaw)

    def plan_note(self) -> str:
        return self.note

    def describe_failure(self, exc: Exception) -> str:
        return str(getattr(exc, "problem", exc))

    def allow_reverse(self) -> bool:
        return self.direction in ("backward", "away")  # backing away keeps facing what it leaves


class FollowPerson(BaseLeaf):
    """Keep ``distance`` behind a walking person, steering continuously, until stopped or lost.

    The robot never follows anyone where it may not go: when the floor just ahead (its stopping
    distance and a margin) is a restricted room, the plan's edge or furniture, it stops there,
    says why and waits, turning to keep the person in view; it follows on when they come back.
    With ``until`` (a place id: "follow alice to the kitchen") it succeeds on arriving there.

    A pursuit law turns the person's bearing and distance into a forward speed and a yaw rate,
    which a jerk-limited velocity tracker follows: the robot turns towards the person while it
    drives, slows as it closes in, and backs off a little when they come too close. Returns
    RUNNING while following; FAILURE when the camera has been looking their way without seeing
    them (vision context, camera range) for ``lost_timeout`` seconds of the executive's clock.
    """

    PARAMETERS = (
        "person",
        "distance",
        "lost_timeout",
        "sensor_range",
        "until",
        *MotionLeaf.PROFILE_PARAMETERS,
    )
    LOOKAHEAD = 0.15  # [m] beyond the stopping distance, the floor ahead must be free
    HEADING_GAIN = 1.8  # [1/s] yaw rate per radian of bearing error
    DISTANCE_GAIN = 0.9  # [1/s] forward speed per metre of distance error
    BACK_OFF_SPEED = 0.15  # [m/s] slowest reverse when the person comes closer than ``distance``

    def __init__(
        self,
        name: str,
        *,
        ctx: TaskContext,
        person: str,
        distance: float = 1.0,
        lost_timeout: float = 5.0,
        sensor_range: float = 6.0,
        until: str = "",
        speed: str = "normal",
        manner: str = "",
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, ctx=ctx, speed=speed, manner=manner, behaviour_class_name=behaviour_class_name)
        self.person = person
        self.distance = distance  # [m]
        self.lost_timeout = lost_timeout  # [s]
        self.sensor_range = sensor_range  # [m]
        self.until = until  # a place: following ends there
        self._tracker = BaseVelocityTracker(ctx.model.base_limits, ctx.dt)
        self._held_back = ""  # what keeps the robot from following on, while it does
        self._last_seen = 0.0

    def initialise(self) -> None:
        self._last_seen = self.ctx.clock.now()
        self._last_xy: tuple[float, float] | None = None
        self._trail: list[tuple[float, float]] = []  # where the person walked, oldest first
        self._detour = False
        self._aim = (0.0, 0.0)  # the footstep driven to while detouring
        self._aimed_at = -math.inf  # [s] when the footstep was chosen
        self._plan = floor_plan(self.ctx.scene)  # furniture does not move while following
        super().initialise()

    def plan(self, speed_scale: LimitScale) -> float:
        _entity_xy(self.ctx, self.person)  # raises a named error for an unknown person
        return 0.0

    def rescale(self, speed_scale: LimitScale) -> None:
        """The scale is applied on every step."""

    def step_motion(self) -> bool:
        xy = _entity_xy(self.ctx, self.person)
        state = self.ctx.robot.base_state()
        now = self.ctx.clock.now()
        dx, dy = xy[0] - state.x, xy[1] - state.y
        gap = math.hypot(dx, dy)
        looking = in_view(camera_pose(self.ctx), xy, any_range=True)
        if (gap <= self.sensor_range and visible(self.ctx, self.person)) or not looking:
            # Seen, or still turning towards where they were: only looking and not seeing counts.
            self._last_seen = now
        elif now - self._last_seen >= self.lost_timeout:
            self._error = f"lost {self.person}: out of sight for {self.lost_timeout:.1f} s"
        if not self._trail or math.dist(self._trail[-1], xy) > TRAIL_SPACING:
            self._trail = [*self._trail[-(TRAIL_POINTS - 1) :], xy]
        blocked = self._floor_ahead(state, gap)
        aim = self._aim if self._detour else xy
        if (self._detour or blocked is not None) and now - self._aimed_at >= AIM_PERIOD:
            # The straight line to them is not free: walk in their footsteps instead (the choice
            # is made again every AIM_PERIOD, not every tick: it checks lines on the floor plan).
            aim = self._aim = self._footstep(state, xy)
            self._aimed_at = now
            self._detour = aim != xy
        if aim != xy:
            blocked = self._floor_ahead(state, math.dist(aim, (state.x, state.y)))
        heading = math.atan2(aim[1] - state.y, aim[0] - state.x)
        bearing = math.atan2(math.sin(heading - state.yaw), math.cos(heading - state.yaw))
        # Feed forward how fast they walk away (along the line to them), so the robot does not lag.
        away = 0.0
        if self._last_xy is not None and gap > 1e-6:
            vx, vy = (xy[0] - self._last_xy[0]) / self.ctx.dt, (xy[1] - self._last_xy[1]) / self.ctx.dt
            away = max(0.0, (vx * dx + vy * dy) / gap)
        self._last_xy = xy
        target_w = self.HEADING_GAIN * bearing
        target_v = (self.DISTANCE_GAIN * (gap - self.distance) + away) * max(0.0, math.cos(bearing))
        target_v = max(-self.BACK_OFF_SPEED, target_v)
        if target_v <= 0.0:
            blocked = None
        if blocked is not None:
            target_v = 0.0
        if blocked is not None and blocked != self._held_back:
            self._held_back = blocked  # said once for each new thing in the way
            self.ctx.events(
                "/safety/event",
                {"guard": "Floor plan", "verdict": "hold", "message": f"waiting: {blocked} is ahead"},
            )
        if self._error is not None and self._held_back.startswith("the restricted"):
            self._error = f"lost {self.person}: they went where I may not follow ({self._held_back})"
        if self._error is not None:
            target_v = target_w = 0.0
        self.ctx.robot.command_base(self._tracker.step(state, target_v, target_w, speed_scale=self._scale))
        self.feedback_message = f"following {self.person} at {gap:.2f} m" + (
            f"; waiting: {blocked} is ahead" if blocked else ""
        )
        return bool(self.until) and self._arrived(state)

    def _footstep(self, state: BaseState, xy: tuple[float, float]) -> tuple[float, float]:
        """The newest point of the person's trail the robot can drive straight to (them, if it can)."""
        plan = self._plan
        here = (state.x, state.y)
        if plan.segment_free(here, xy):
            return xy
        passed = [k for k, point in enumerate(self._trail) if math.dist(point, here) <= TRAIL_SPACING]
        if passed:
            self._trail = self._trail[passed[-1] + 1 :]  # footsteps the robot has reached are behind it
        for point in reversed(self._trail):
            if plan.segment_free(here, point):
                return point
        return xy

    def _floor_ahead(self, state: BaseState, up_to: float) -> str | None:
        """What is on the floor within the robot's stopping distance ahead (at most ``up_to`` [m]), if it may not go there."""
        limits = self.ctx.model.base_limits
        stopping = state.v**2 / (2.0 * limits.max_linear_acceleration) + abs(state.v) * 0.3 + self.LOOKAHEAD
        stopping = min(stopping, max(up_to, 0.05))
        plan = self._plan
        if plan.blocker(state.x, state.y) is not None:
            return None  # already somewhere it may not be: the limits guard decides
        for k in (0.5, 1.0):
            ahead = (
                state.x + k * stopping * math.cos(state.yaw),
                state.y + k * stopping * math.sin(state.yaw),
            )
            blocked = plan.blocker(*ahead)
            if blocked is not None:
                return blocked
        return None

    def _arrived(self, state: BaseState) -> bool:
        scene = self.ctx.scene
        if scene.kind_of(self.until) != "place":
            return False
        place = scene.place(self.until)
        if place.kind == "room":
            return scene.room_at(state.x, state.y) == self.until
        return math.hypot(place.pose[0] - state.x, place.pose[1] - state.y) <= ARRIVED_NEAR

    def update(self) -> Status:
        status = super().update()
        if self._error is not None:
            self.feedback_message = self._error
            return Status.FAILURE
        return status


class JointLeaf(MotionLeaf, register=False):
    """Moves one joint group to a goal computed at activation."""

    def __init__(
        self,
        name: str,
        *,
        ctx: TaskContext,
        group: str,
        speed: str = "normal",
        manner: str = "",
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, ctx=ctx, speed=speed, manner=manner, behaviour_class_name=behaviour_class_name)
        self.group = group
        self._ready = False
        self._indices: npt.NDArray[np.intp]
        self._motion: JointMotion
        self._brake: JointBrake

    def setup(self, **kwargs: Any) -> None:
        """Acquire the joint group's indices and limits from the robot model.

        Raises:
            UnknownNameError: The model has no such group (or a posture, a frame a subclass needs).
        """
        super().setup(**kwargs)
        self._indices = _read_only(self.ctx.model.indices(self.group))
        limits = self.ctx.model.limits.subset(self._indices)
        self._motion = JointMotion(limits, self.ctx.dt)
        self._brake = JointBrake(limits, self.ctx.dt)
        self._ready = True

    def initialise(self) -> None:
        if not self._ready:  # a tree ticked without setup(): set up now, as py_trees would have
            self.setup()
        super().initialise()

    def goal_q(self) -> np.ndarray:
        """Return the goal positions of the group's joints."""
        raise NotImplementedError

    def _current(self) -> JointState:
        full = self.ctx.robot.joint_state()
        i = self._indices
        return JointState(q=full.q[i].copy(), v=full.v[i].copy(), a=full.a[i].copy())

    def plan(self, speed_scale: LimitScale) -> float:
        return self._motion.start(self._current(), self.goal_q(), speed_scale=speed_scale)

    def rescale(self, speed_scale: LimitScale) -> None:
        self._motion.set_speed_scale(speed_scale)

    def step_motion(self) -> bool:
        self.ctx.robot.command_joints(self._indices, self._motion.step())
        return self._motion.done

    def start_brake(self) -> None:
        self._brake.start(self._current())

    def step_brake(self) -> None:
        self.ctx.robot.command_joints(self._indices, self._brake.step())


class MovePosture(JointLeaf):
    """Move a joint group to a named posture (``home``, ``carry``…)."""

    PARAMETERS = ("posture", "group", *MotionLeaf.PROFILE_PARAMETERS)

    def __init__(
        self,
        name: str,
        *,
        ctx: TaskContext,
        posture: str,
        group: str,
        speed: str = "normal",
        manner: str = "",
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(
            name, ctx=ctx, group=group, speed=speed, manner=manner, behaviour_class_name=behaviour_class_name
        )
        self.posture = posture
        self._goal: np.ndarray

    def setup(self, **kwargs: Any) -> None:
        super().setup(**kwargs)
        self._goal = self.ctx.model.posture(self.posture)[self._indices]

    def goal_q(self) -> np.ndarray:
        return self._goal


class LookAt(JointLeaf):
    """Point the head camera at an entity (object, place or person)."""

    PARAMETERS = ("target", *MotionLeaf.PROFILE_PARAMETERS)

    def __init__(
        self,
        name: str,
        *,
        ctx: TaskContext,
        target: str,
        speed: str = "normal",
        manner: str = "",
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(
            name, ctx=ctx, group="head", speed=speed, manner=manner, behaviour_class_name=behaviour_class_name
        )
        self.target = target

    def goal_q(self) -> np.ndarray:
        point = _entity_point(self.ctx, self.target)
        state = self.ctx.robot.base_state()
        local = world_to_base((state.x, state.y, state.yaw), point)
        q = self.ctx.kinematics.look_at(self.ctx.robot.joint_state().q, local)
        return np.asarray(q[self._indices])

    def describe_failure(self, exc: Exception) -> str:
        return f"cannot look at {self.target}: {exc}"


class Reach(JointLeaf):
    """Move a hand (arm + torso lift) to a stage of a grasp or place, solved by IK at activation.

    Stages: ``pregrasp`` (``APPROACH_DISTANCE`` back along the approach axis), ``grasp`` (tool at
    the object's grasp point), ``lift`` (``LIFT_HEIGHT`` up), ``above`` (over the free spot of
    ``item`` on ``target``), ``place`` (at that spot), ``retreat`` (back along the approach axis).
    Tall objects are taken from the side (horizontal approach towards the object); flat ones
    from above.
    """

    PARAMETERS = ("side", "stage", "item", "target", "near", *MotionLeaf.PROFILE_PARAMETERS)

    def __init__(
        self,
        name: str,
        *,
        ctx: TaskContext,
        side: Side,
        stage: ReachStage,
        item: str,
        target: str = "",
        near: str = "",
        speed: str = "normal",
        manner: str = "",
        behaviour_class_name: str | None = None,
    ) -> None:
        one_of(name, "side", side, Side)
        one_of(name, "stage", stage, ReachStage)
        super().__init__(
            name,
            ctx=ctx,
            group=f"{side}_arm_torso",
            speed=speed,
            manner=manner,
            behaviour_class_name=behaviour_class_name,
        )
        self.near = near  # place stages: the spot is next to this entity
        self.side = side
        self.stage = stage
        self.item = item
        self.target = target
        self._frame = ""

    def setup(self, **kwargs: Any) -> None:
        super().setup(**kwargs)
        frame = f"{self.side}_tcp"
        if frame not in self.ctx.model.frames:
            raise UnknownNameError("frame", frame, sorted(self.ctx.model.frames))
        self._frame = self.ctx.model.frames[frame]

    def goal_q(self) -> np.ndarray:
        ctx = self.ctx
        obj = ctx.scene.obj(self.item)
        state = ctx.robot.base_state()
        pose = (state.x, state.y, state.yaw)
        q_now = ctx.robot.joint_state().q
        if self.stage in ("lift", "retreat"):
            return self._move_away(q_now)
        if self.stage in ("above", "place"):
            world_point = np.array(place_point(ctx.scene, self.target, obj, self.near))
            lift = LIFT_HEIGHT if self.stage == "above" else self.profile.release_height
            world_point = world_point + np.array([0.0, 0.0, lift])
        else:
            world_point = np.array(obj.position)
        local = world_to_base(pose, world_point)
        axis = _approach_axis(local, obj.size)
        grasp_point = local.copy()
        if axis[2] < -0.5:  # from above: fingers around the top of the object
            grasp_point[2] += obj.size[2] / 2 - min(0.03, obj.size[2] / 2)
        if self.stage == "pregrasp":
            grasp_point = grasp_point - APPROACH_DISTANCE * axis
        target = ApproachTarget(position=grasp_point, approach_axis=axis)
        solution = ctx.kinematics.solve_ik(self._frame, target, q_now, group=self.group)
        return np.asarray(solution.q[self._indices])

    def profile_scale(self) -> LimitScale:
        """The last centimetres onto the object or the surface run at the profile's approach speed."""
        return self.profile.approach_scale if self.stage in ("grasp", "place") else self.profile.scale

    def _move_away(self, q_now: np.ndarray) -> np.ndarray:
        """Lift (up) or retreat (back along the approach axis), as far as the arm allows.

        At the edge of the workspace (a high shelf) the full distance may be out of reach; a
        shorter move still clears the object, so shorter ones are tried before giving up.
        """
        ctx = self.ctx
        tcp = ctx.kinematics.fk(q_now, self._frame)
        direction = np.array([0.0, 0.0, 1.0]) if self.stage == "lift" else -np.array(tcp.rotation[:, 2])
        full = LIFT_HEIGHT if self.stage == "lift" else APPROACH_DISTANCE
        error: IKError | None = None
        for fraction in (1.0, 0.6, 0.3):
            target = pin.SE3(tcp.rotation, np.array(tcp.translation) + fraction * full * direction)
            try:
                solution = ctx.kinematics.solve_ik(self._frame, target, q_now, group=self.group)
            except IKError as exc:
                error = exc
                continue
            return np.asarray(solution.q[self._indices])
        assert error is not None
        raise error

    def describe_failure(self, exc: Exception) -> str:
        return f"cannot reach {self.item} ({self.stage}) with the {self.side} arm: {exc}"


class Brake(Leaf):
    """Bring base and every joint to rest with jerk-limited braking; optionally hold there.

    The STOP branch uses ``hold=False`` (SUCCESS once at rest, so the executive can end the
    command ``stopped``); the idle branch uses ``hold=True`` (brakes whatever was left moving,
    then holds still, RUNNING).
    """

    PARAMETERS = ("hold",)

    def __init__(
        self, name: str, *, ctx: TaskContext, hold: bool = False, behaviour_class_name: str | None = None
    ) -> None:
        super().__init__(name, ctx=ctx, behaviour_class_name=behaviour_class_name)
        self.hold = hold
        self._indices = _read_only(np.arange(len(ctx.model.joint_names)))
        self._joints = JointBrake(ctx.model.limits, ctx.dt)
        self._base = BaseBrake(ctx.model.base_limits, ctx.dt)
        self.stop_duration = 0.0  # [s] time-optimal stopping time planned at activation

    def initialise(self) -> None:
        self.stop_duration = max(
            self._joints.start(self.ctx.robot.joint_state()), self._base.start(self.ctx.robot.base_state())
        )
        self.feedback_message = f"braking, at rest in {self.stop_duration:.2f} s"

    def update(self) -> Status:
        self.ctx.robot.command_joints(self._indices, self._joints.step())
        self.ctx.robot.command_base(self._base.step())
        if self._joints.done and self._base.done:
            self.feedback_message = "at rest"
            return Status.RUNNING if self.hold else Status.SUCCESS
        return Status.RUNNING


def _read_only(indices: npt.ArrayLike) -> npt.NDArray[np.intp]:
    """A leaf's joint indices, frozen: the robot checks a read-only index array only once."""
    frozen = np.array(indices, dtype=np.intp)
    frozen.setflags(write=False)
    return frozen


def _free_standoff(
    scene: Scene, robot_pose: tuple[float, float, float], xy: tuple[float, float], standoff: float
) -> tuple[float, float, float]:
    """Where to stand ``standoff`` short of someone, facing them, with the whole footprint on free floor.

    The pose on the line from the robot comes first; when that is on a sofa's edge or in a
    restricted room, the nearest free pose around them at the same distance (then a little
    farther) is taken.
    """
    pose = person_standoff_pose(robot_pose, xy, standoff)
    plan = floor_plan(scene)
    if plan.blocker(pose[0], pose[1]) is None:
        return pose
    approach = math.atan2(robot_pose[1] - xy[1], robot_pose[0] - xy[0])
    for radius in (standoff, standoff + 0.15, standoff + 0.3):
        for k in range(1, 19):  # every 10 degrees, alternating either side of the approach
            angle = approach + math.radians(10 * ((k + 1) // 2)) * (1 if k % 2 else -1)
            x, y = xy[0] + radius * math.cos(angle), xy[1] + radius * math.sin(angle)
            if plan.blocker(x, y) is None:
                return (x, y, math.atan2(xy[1] - y, xy[0] - x))
    return pose  # nowhere free around them: the planner and the guards decide


def _support(scene: Scene, target: str) -> Place:
    try:
        return support_place(scene, target)
    except ValueError as exc:
        raise SceneError(scene.source, "", str(exc)) from None


def _entity_xy(ctx: TaskContext, entity: str) -> tuple[float, float]:
    point = _entity_point(ctx, entity)
    return (float(point[0]), float(point[1]))


def _entity_point(ctx: TaskContext, entity: str) -> np.ndarray:
    """World point of an entity: an object's centre, a person's head, a place's surface."""
    scene = ctx.scene
    kind = scene.kind_of(entity)
    if kind == "object":
        return np.array(scene.obj(entity).position)
    if kind == "person":
        p = scene.person(entity)
        return np.array([p.position[0], p.position[1], 1.6])
    if kind == "place":
        place = scene.place(entity)
        if place.position is not None:
            return np.array([place.position[0], place.position[1], place.height or 0.0])
        return np.array([place.pose[0], place.pose[1], 1.0])
    raise SceneError(scene.source, "", f"nothing called {entity!r} in the scene")


def _approach_axis(local: np.ndarray, size: tuple[float, float, float]) -> np.ndarray:
    """Approach from above for flat objects, else horizontally from the robot towards them."""
    if size[2] < 0.06:
        return np.array([0.0, 0.0, -1.0])
    horizontal = np.array([local[0], local[1], 0.0])
    norm = float(np.linalg.norm(horizontal))
    if norm < 1e-6:
        return np.array([1.0, 0.0, 0.0])
    return horizontal / norm


__all__ = [
    "BaseState",
    "Brake",
    "DriveRelative",
    "DriveTo",
    "FollowPerson",
    "LookAt",
    "MotionLeaf",
    "MovePosture",
    "Reach",
]


def _be(subject: str) -> str:
    return "are" if subject == "you" else "is"
