"""Jerk-limited motion of the differential-drive base with Ruckig: go to a pose, and brake.

A differential drive cannot move sideways, so a move to a pose (x, y, yaw) is three straight
segments, each one time-optimal Ruckig trajectory from rest to rest: turn on the spot towards the
goal, drive straight to it with the heading aligned, turn to the goal's yaw. Turns are skipped
when they are tiny, and a move that starts while the base is still moving first brakes (or, when
it is already driving nearly straight at the goal, keeps driving and corrects at the end).

Poses along turns and straight drives are exact functions of the trajectory; along a braking arc
(both speeds non-zero) the position is integrated from the trajectory's speeds, so a pose change
always matches the velocity that produced it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ruckig import ControlInterface, InputParameter, Trajectory

from primitives.motion.errors import InvalidTargetError, MotionError, check_period
from primitives.motion.profile import FULL, LimitScale
from primitives.motion.state import BaseState, wrap_angle
from primitives.motion.trajectory import plan_trajectory
from robot_models import BaseLimits

POSITION_TOLERANCE = 0.005  # [m] a goal closer than this needs no drive
YAW_TOLERANCE = 0.003  # [rad] a heading error below this needs no turn
KEEP_DRIVING_ANGLE = 0.1  # [rad] a moving base this well aimed keeps driving instead of braking
_SUBSTEPS = 4  # integration substeps per control period along arcs


@dataclass
class _Segment:
    """One rest-to-rest (or braking) piece of a base motion."""

    kind: str  # "turn", "drive" or "arc"
    trajectory: Trajectory
    start: BaseState  # pose at the start of the segment
    target: float  # turn: yaw [rad]; drive: distance [m]; arc: unused

    @property
    def duration(self) -> float:
        return float(self.trajectory.duration)


def _finite(what: str, *values: float) -> None:
    for value in values:
        if not isinstance(value, int | float) or not math.isfinite(value):
            raise InvalidTargetError(what, f"contains NaN, infinity or a non-number: {value!r}")


def _check_state(state: BaseState) -> BaseState:
    _finite("base state", state.x, state.y, state.yaw, state.v, state.w, state.a, state.alpha)
    return state.copy()


def _one_dof(position: float, velocity: float, acceleration: float, target: float, v_max: float,
             a_max: float, j_max: float, dt: float) -> Trajectory:  # fmt: skip
    inp = InputParameter(1)
    inp.current_position = [position]
    inp.current_velocity = [velocity]
    inp.current_acceleration = [acceleration]
    inp.target_position = [target]
    inp.target_velocity = [0.0]
    inp.target_acceleration = [0.0]
    inp.max_velocity = [v_max]
    inp.max_acceleration = [a_max]
    inp.max_jerk = [j_max]
    return plan_trajectory(inp, dt)


def _brake_trajectory(state: BaseState, limits: BaseLimits, dt: float) -> Trajectory:
    """Two-DoF (distance, yaw) velocity-interface stop of both speeds."""
    return _velocity_trajectory(state, limits, dt, 0.0, 0.0)


def _velocity_trajectory(
    state: BaseState,
    limits: BaseLimits,
    dt: float,
    target_v: float,
    target_w: float,
    scale: LimitScale = FULL,
) -> Trajectory:
    """Two-DoF (distance, yaw) velocity-interface change of both speeds to the targets."""
    inp = InputParameter(2)
    inp.control_interface = ControlInterface.Velocity
    inp.current_position = [0.0, state.yaw]
    inp.current_velocity = [state.v, state.w]
    inp.current_acceleration = [state.a, state.alpha]
    inp.target_velocity = [target_v, target_w]
    inp.target_acceleration = [0.0, 0.0]
    inp.max_velocity = [
        limits.max_linear_velocity * scale.velocity,
        limits.max_angular_velocity * scale.velocity,
    ]
    inp.max_acceleration = [
        limits.max_linear_acceleration * scale.acceleration,
        limits.max_angular_acceleration * scale.acceleration,
    ]
    inp.max_jerk = [limits.max_linear_jerk * scale.jerk, limits.max_angular_jerk * scale.jerk]
    return plan_trajectory(inp, dt)


def _arc_state(segment: _Segment, previous: BaseState, t_previous: float, t: float) -> BaseState:
    """Sample an arc segment at ``t``, integrating x, y from ``previous`` (sampled at ``t_previous``)."""
    x, y = previous.x, previous.y
    h = (t - t_previous) / _SUBSTEPS
    for k in range(_SUBSTEPS):
        pos, vel, _ = segment.trajectory.at_time(t_previous + (k + 0.5) * h)
        x += vel[0] * math.cos(pos[1]) * h
        y += vel[0] * math.sin(pos[1]) * h
    pos, vel, acc = segment.trajectory.at_time(t)
    return BaseState(x, y, pos[1], vel[0], vel[1], acc[0], acc[1])


def _sample(segment: _Segment, t: float) -> BaseState:
    """Sample a turn or drive segment at ``t`` (exact)."""
    pos, vel, acc = segment.trajectory.at_time(min(t, segment.duration))
    s = segment.start
    if segment.kind == "turn":
        return BaseState(s.x, s.y, pos[0], 0.0, vel[0], 0.0, acc[0])
    return BaseState(
        s.x + pos[0] * math.cos(s.yaw), s.y + pos[0] * math.sin(s.yaw), s.yaw, vel[0], 0.0, acc[0], 0.0
    )


class BaseMotion:
    """Drive the base to a pose (x, y, yaw), one control step per :meth:`step`.

    Args:
        limits: The base's limits.
        dt: Control period [s].
    """

    def __init__(self, limits: BaseLimits, dt: float) -> None:
        self.limits = limits
        self.dt = check_period(dt)
        self._segments: list[_Segment] = []
        self._index = 0
        self._t = 0.0
        self._state: BaseState | None = None
        self._goal = (0.0, 0.0, 0.0)
        self._scale = FULL
        self._reverse = False
        self._replan = False
        self._elapsed = 0.0
        self._reaims = 0

    # ---------------------------------------------------------------------------- properties

    @property
    def done(self) -> bool:
        """Every segment has run: the base is at the goal, at rest (``True`` before any start)."""
        return self._index >= len(self._segments)

    @property
    def duration(self) -> float:
        """Planned duration [s] of the whole motion, from its start."""
        return self._elapsed + sum(seg.duration for seg in self._segments[self._index :]) - self._t

    @property
    def remaining_distance(self) -> float:
        """Straight-line distance [m] from the current setpoint to the goal position."""
        if self._state is None:
            return 0.0
        return math.hypot(self._goal[0] - self._state.x, self._goal[1] - self._state.y)

    @property
    def goal(self) -> tuple[float, float, float]:
        """The goal pose x, y [m], yaw [rad]."""
        return self._goal

    # ------------------------------------------------------------------------------- control

    def start(
        self,
        current: BaseState,
        goal: tuple[float, float, float],
        *,
        speed_scale: float | LimitScale = 1.0,
        allow_reverse: bool = False,
    ) -> float:
        """Plan the motion from the current base state to ``goal``; return its duration [s].

        Args:
            current: The base's current state (it may be moving).
            goal: x, y [m], yaw [rad] in the world frame (a place's ``pose``).
            speed_scale: Fractions of the limits to use: a :class:`LimitScale`, or a number in
                (0, 1] that scales the velocity only.
            allow_reverse: Drive backwards to a goal behind the robot instead of turning round.

        Raises:
            InvalidTargetError: NaN/inf in the state or the goal.
            MotionError: Bad speed scale, or Ruckig cannot plan.
        """
        state = _check_state(current)
        if len(goal) != 3:
            raise InvalidTargetError("base goal", f"expected (x, y, yaw), got {goal!r}")
        _finite("base goal", *goal)
        self._goal = (float(goal[0]), float(goal[1]), float(goal[2]))
        self._scale = LimitScale.of(speed_scale)
        self._reverse = bool(allow_reverse)
        self._state = state
        self._elapsed = 0.0
        self._reaims = 0
        self._replan = False
        self._segments = self._plan_from(state)
        self._index, self._t = 0, 0.0
        return self.duration

    def set_speed_scale(self, scale: float | LimitScale) -> None:
        """Change the limit scale; the next :meth:`step` re-plans the running segment.

        Raises:
            MotionError: A factor not in (0, 1].
        """
        new = LimitScale.of(scale)
        if new != self._scale:
            self._scale = new
            self._replan = not self.done

    def step(self) -> BaseState:
        """Advance one control period and return the base setpoint; at the goal, at rest, once done.

        Raises:
            MotionError: Called before :meth:`start`.
        """
        if self._state is None:
            raise MotionError("BaseMotion.step() before start()")
        if self.done:
            rest = self._state.copy()
            rest.v = rest.w = rest.a = rest.alpha = 0.0
            return rest
        if self._replan:
            self._replan = False
            self._rescale_segment()
        segment = self._segments[self._index]
        t_previous, self._t = self._t, min(self._t + self.dt, segment.duration)
        if segment.kind == "arc":
            state = _arc_state(segment, self._state, t_previous, self._t)
        else:
            state = _sample(segment, self._t)
        if self._t >= segment.duration:
            state.v = state.w = state.a = state.alpha = 0.0
            self._elapsed += segment.duration
            self._index += 1
            self._t = 0.0
            if segment.kind == "arc" or (segment.kind == "drive" and segment.start.v != 0.0):
                # the pose after a braking arc or a kept-up drive is only known now: aim again
                self._segments = self._segments[: self._index] + self._plan_from(state)
            elif self.done and self._reaims < 1 and self.remaining_distance > 2 * POSITION_TOLERANCE:
                self._reaims += 1
                self._segments = self._segments + self._plan_from(state)
        self._state = state
        return state.copy()

    # ------------------------------------------------------------------------------ planning

    def _plan_from(self, state: BaseState) -> list[_Segment]:
        """Segments from ``state`` to the goal: brake or keep driving if moving, then turn-drive-turn."""
        gx, gy, gyaw = self._goal
        dx, dy = gx - state.x, gy - state.y
        distance = math.hypot(dx, dy)
        moving = not state.at_rest()
        segments: list[_Segment] = []
        if moving:
            bearing = math.atan2(dy, dx)
            aim = wrap_angle(bearing - state.yaw)
            if (
                state.v > 0
                and abs(state.w) < 1e-3
                and abs(state.alpha) < 1e-3
                and abs(aim) < KEEP_DRIVING_ANGLE
                and distance > POSITION_TOLERANCE
            ):
                along = distance * math.cos(aim)
                start = BaseState(state.x, state.y, state.yaw, state.v, 0.0, state.a, 0.0)
                return [self._drive(start, along)]
            return [_Segment("arc", _brake_trajectory(state, self.limits, self.dt), state.copy(), 0.0)]
        pose = state.copy()
        if distance > POSITION_TOLERANCE:
            bearing = math.atan2(dy, dx)
            sign = 1.0
            if self._reverse and abs(wrap_angle(bearing - pose.yaw)) > math.pi / 2:
                bearing, sign = bearing + math.pi, -1.0
            heading = pose.yaw + wrap_angle(bearing - pose.yaw)
            if abs(heading - pose.yaw) > YAW_TOLERANCE:
                segments.append(self._turn(pose, heading))
                pose = BaseState(pose.x, pose.y, heading)
            segments.append(self._drive(pose, sign * distance))
            pose = BaseState(
                pose.x + sign * distance * math.cos(pose.yaw),
                pose.y + sign * distance * math.sin(pose.yaw),
                pose.yaw,
            )
        final = pose.yaw + wrap_angle(gyaw - pose.yaw)
        if abs(final - pose.yaw) > YAW_TOLERANCE:
            segments.append(self._turn(pose, final))
        return segments

    def _turn(self, state: BaseState, yaw: float) -> _Segment:
        lim = self.limits
        trajectory = _one_dof(
            state.yaw, state.w, state.alpha, yaw, lim.max_angular_velocity * self._scale.velocity,
            lim.max_angular_acceleration * self._scale.acceleration,
            lim.max_angular_jerk * self._scale.jerk, self.dt,
        )  # fmt: skip
        return _Segment("turn", trajectory, BaseState(state.x, state.y, state.yaw), yaw)

    def _drive(self, state: BaseState, distance: float) -> _Segment:
        lim = self.limits
        trajectory = _one_dof(
            0.0, state.v, state.a, distance, lim.max_linear_velocity * self._scale.velocity,
            lim.max_linear_acceleration * self._scale.acceleration,
            lim.max_linear_jerk * self._scale.jerk, self.dt,
        )  # fmt: skip
        return _Segment("drive", trajectory, BaseState(state.x, state.y, state.yaw, state.v), distance)

    def _rescale_segment(self) -> None:
        """Re-plan the running turn or drive from the current setpoint with the new speed scale."""
        if self.done or self._state is None:
            return
        segment = self._segments[self._index]
        state = self._state
        if segment.kind == "turn":
            new = self._turn(state, segment.target)
        elif segment.kind == "drive":
            travelled = math.hypot(state.x - segment.start.x, state.y - segment.start.y)
            travelled = math.copysign(travelled, segment.target)
            origin = BaseState(state.x, state.y, segment.start.yaw, state.v, 0.0, state.a, 0.0)
            new = self._drive(origin, segment.target - travelled)
            new.start = BaseState(state.x, state.y, segment.start.yaw, state.v)
        else:
            return  # braking arcs use the full limits anyway
        self._elapsed += self._t
        self._segments[self._index] = new
        self._t = 0.0
        # later segments keep their targets; plan them again with the new scale
        rest = self._segments[self._index + 1 :]
        self._segments = self._segments[: self._index + 1]
        pose = BaseState(*_end_pose(new))
        for later in rest:
            if later.kind == "turn":
                seg = self._turn(pose, later.target)
                pose = BaseState(pose.x, pose.y, later.target)
            else:
                seg = self._drive(pose, later.target)
                pose = BaseState(*_end_pose(seg))
            self._segments.append(seg)


def _end_pose(segment: _Segment) -> tuple[float, float, float]:
    s = segment.start
    if segment.kind == "turn":
        return (s.x, s.y, segment.target)
    return (s.x + segment.target * math.cos(s.yaw), s.y + segment.target * math.sin(s.yaw), s.yaw)


class BaseBrake:
    """Bring the base to rest (v = w = 0) as fast as its jerk limits allow.

    Uses Ruckig's velocity interface on forward distance and yaw; the pose follows the braking
    arc. :meth:`start` may be called every control tick with the latest setpoint.

    Args:
        limits: The base's limits.
        dt: Control period [s].
    """

    def __init__(self, limits: BaseLimits, dt: float) -> None:
        self.limits = limits
        self.dt = check_period(dt)
        self._segment: _Segment | None = None
        self._t = 0.0
        self._state: BaseState | None = None

    @property
    def done(self) -> bool:
        """The base is at rest (``True`` before any start)."""
        return self._segment is None or self._t >= self._segment.duration

    @property
    def duration(self) -> float:
        """Duration [s] of the current stop."""
        return 0.0 if self._segment is None else self._segment.duration

    def start(self, current: BaseState) -> float:
        """Plan the time-optimal stop from ``current``; return its duration [s].

        Raises:
            InvalidTargetError: NaN/inf in the state.
            MotionError: Ruckig cannot plan.
        """
        state = _check_state(current)
        self._segment = _Segment("arc", _brake_trajectory(state, self.limits, self.dt), state.copy(), 0.0)
        self._t = 0.0
        self._state = state
        return self._segment.duration

    def step(self) -> BaseState:
        """Advance one control period and return the braking setpoint; at rest once done.

        Raises:
            MotionError: Called before :meth:`start`.
        """
        if self._segment is None or self._state is None:
            raise MotionError("BaseBrake.step() before start()")
        if self.done:
            rest = self._state.copy()
            rest.v = rest.w = rest.a = rest.alpha = 0.0
            return rest
        t_previous, self._t = self._t, min(self._t + self.dt, self._segment.duration)
        state = _arc_state(self._segment, self._state, t_previous, self._t)
        if self.done:
            state.v = state.w = state.a = state.alpha = 0.0
        self._state = state
        return state.copy()


class BaseVelocityTracker:
    """Track a commanded forward speed and yaw rate, jerk-limited (Ruckig's velocity interface).

    For behaviours that steer continuously (following a walking person) rather than go to a
    pose: every control period, :meth:`step` plans the time-optimal, jerk-limited change from the
    current speeds towards the commanded ones and returns the state one period along it.

    Args:
        limits: The base's limits.
        dt: Control period [s].
    """

    def __init__(self, limits: BaseLimits, dt: float) -> None:
        self.limits = limits
        self.dt = check_period(dt)

    def step(
        self, current: BaseState, target_v: float, target_w: float, *, speed_scale: float | LimitScale = 1.0
    ) -> BaseState:
        """Return the next setpoint towards forward speed ``target_v`` [m/s] and yaw rate ``target_w`` [rad/s].

        Targets beyond the (scaled) velocity limits are clamped to them.

        Raises:
            InvalidTargetError: NaN/inf in the state or the targets.
            MotionError: A bad speed scale, or Ruckig cannot plan.
        """
        state = _check_state(current)
        _finite("speed target", target_v, target_w)
        scale = LimitScale.of(speed_scale)
        v_max = self.limits.max_linear_velocity * scale.velocity
        w_max = self.limits.max_angular_velocity * scale.velocity
        v = max(-v_max, min(v_max, target_v))
        w = max(-w_max, min(w_max, target_w))
        trajectory = _velocity_trajectory(state, self.limits, self.dt, v, w, scale)
        segment = _Segment("arc", trajectory, state, 0.0)
        return _arc_state(segment, state, 0.0, self.dt)
