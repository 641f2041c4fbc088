"""Jerk-limited joint-space motion with Ruckig: point-to-point moves and braking.

Every plan is one time-optimal Ruckig trajectory from the current state (position, velocity,
acceleration) to the target at rest, synchronised so all joints arrive together. The planners
here add what the community build of Ruckig leaves out or must not be asked for:

- **Position limits.** Ruckig's community build ignores ``min_position``/``max_position``; a
  trajectory that starts moving towards a limit can overshoot it. Every plan's position extrema
  are checked against the joint limits and a violating plan is refused.
- **No intermediate waypoints.** The community build sends trajectories with intermediate
  waypoints to a remote calculation service. :func:`plan_trajectory` refuses any input that has
  them, so that can never happen from here.

The planners are stepped once per control tick (:meth:`JointMotion.step`), the way Ruckig's own
``update`` loop is, so a behaviour's ``update()`` does exactly one step.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
from ruckig import ControlInterface, InputParameter, Result, Ruckig, Trajectory

from primitives.motion.errors import LimitError, MotionError, check_period, finite_vector
from primitives.motion.profile import FULL, LimitScale
from primitives.motion.state import JointState
from robot_models import JointLimits

FloatArray = npt.NDArray[np.float64]

POSITION_MARGIN = 1e-9  # [m | rad] numerical slack when comparing extrema with limits


def plan_trajectory(inp: InputParameter, dt: float) -> Trajectory:
    """Calculate a Ruckig trajectory offline, refusing what must not be calculated.

    Args:
        inp: A fully set Ruckig input.
        dt: Control period [s] the trajectory will be sampled at.

    Returns:
        The time-optimal trajectory.

    Raises:
        MotionError: The input has intermediate waypoints (the community build would send them
            to a remote service), or Ruckig rejects the input.
    """
    if len(inp.intermediate_positions) > 0:
        raise MotionError(
            "intermediate waypoints are refused: the community build of Ruckig would send them to a "
            "remote calculation service; plan one segment at a time instead"
        )
    dofs = inp.degrees_of_freedom
    otg = Ruckig(dofs, dt)  # max_number_of_waypoints stays 0: waypoints cannot be planned here
    trajectory = Trajectory(dofs)
    result = otg.calculate(inp, trajectory)
    if int(result) < 0:
        raise MotionError(f"Ruckig could not plan the trajectory ({_result_name(result)})")
    return trajectory


def _result_name(result: Result) -> str:
    return str(result).split(".")[-1]


def _check_state(state: JointState, n: int, what: str = "current state") -> JointState:
    return JointState(
        q=finite_vector(f"{what} positions", state.q, n),
        v=finite_vector(f"{what} velocities", state.v, n),
        a=finite_vector(f"{what} accelerations", state.a, n),
    )


def check_extrema(trajectory: Trajectory, limits: JointLimits, what: str = "trajectory") -> None:
    """Raise :class:`LimitError` if a trajectory's position extrema leave the joint limits."""
    for i, bound in enumerate(trajectory.position_extrema):
        if bound.min < limits.lower[i] - POSITION_MARGIN:
            raise LimitError(i, bound.min, limits.lower[i], limits.upper[i], what)
        if bound.max > limits.upper[i] + POSITION_MARGIN:
            raise LimitError(i, bound.max, limits.lower[i], limits.upper[i], what)


def _sample(trajectory: Trajectory, t: float) -> JointState:
    pos, vel, acc = trajectory.at_time(min(t, trajectory.duration))
    return JointState(q=np.array(pos), v=np.array(vel), a=np.array(acc))


class JointMotion:
    """Point-to-point motion of a subset of joints, one control step per :meth:`step`.

    Args:
        limits: Limits of the moving joints, in the order of their setpoints
            (``robot.limits.subset(indices)``).
        dt: Control period [s].
    """

    def __init__(self, limits: JointLimits, dt: float) -> None:
        self.limits = limits
        self.dt = check_period(dt)
        self.n = len(limits)
        self._trajectory: Trajectory | None = None
        self._t = 0.0
        self._target = np.zeros(self.n)
        self._scale = FULL
        self._replan = False
        self._last: JointState | None = None

    @property
    def done(self) -> bool:
        """The last setpoint returned is the target, at rest (``True`` before any start)."""
        return self._trajectory is None or (self._t >= self._trajectory.duration and not self._replan)

    @property
    def duration(self) -> float:
        """Duration [s] of the current plan, from its start (0 before any start)."""
        return 0.0 if self._trajectory is None else float(self._trajectory.duration)

    @property
    def time_left(self) -> float:
        """Time [s] until the current plan reaches the target."""
        return max(0.0, self.duration - self._t)

    @property
    def target(self) -> FloatArray:
        """The target positions (a copy)."""
        return self._target.copy()

    def start(
        self, current: JointState, target_q: npt.ArrayLike, *, speed_scale: float | LimitScale = 1.0
    ) -> float:
        """Plan a move from the current state to ``target_q`` at rest.

        Args:
            current: State of the moving joints (positions must be within limits).
            target_q: Target positions of the moving joints.
            speed_scale: Fractions of the limits to use: a :class:`LimitScale`, or a number in
                (0, 1] that scales the velocity only.

        Returns:
            The planned duration [s].

        Raises:
            InvalidTargetError: NaN/inf or wrong-length state or target.
            LimitError: The target or the planned trajectory leaves the position limits.
            MotionError: Bad speed scale, or Ruckig cannot plan.
        """
        state = _check_state(current, self.n)
        target = finite_vector("target positions", target_q, self.n)
        for i in range(self.n):
            if (
                not self.limits.lower[i] - POSITION_MARGIN
                <= target[i]
                <= self.limits.upper[i] + POSITION_MARGIN
            ):
                raise LimitError(
                    i, float(target[i]), float(self.limits.lower[i]), float(self.limits.upper[i])
                )
        target = np.clip(target, self.limits.lower, self.limits.upper)
        scale = LimitScale.of(speed_scale)
        trajectory = self._plan(state, target, scale)
        self._trajectory, self._t, self._target, self._scale = trajectory, 0.0, target, scale
        self._replan = False
        self._last = state
        return float(trajectory.duration)

    def set_speed_scale(self, scale: float | LimitScale) -> None:
        """Change the limit scale; the next :meth:`step` re-plans from the current setpoint.

        Raises:
            MotionError: A factor not in (0, 1].
        """
        new = LimitScale.of(scale)
        if new != self._scale:
            self._scale = new
            self._replan = self._trajectory is not None

    def step(self) -> JointState:
        """Advance one control period and return the setpoint (q, v, a) of the moving joints.

        After the end it keeps returning the target at rest.

        Raises:
            MotionError: Called before :meth:`start`.
        """
        if self._trajectory is None or self._last is None:
            raise MotionError("JointMotion.step() before start()")
        if self._replan:
            self._replan = False
            try:
                trajectory = self._plan(self._last, self._target, self._scale)
            except MotionError:
                trajectory = None  # keep the valid plan already running
            if trajectory is not None:
                self._trajectory, self._t = trajectory, 0.0
        self._t = min(self._t + self.dt, self._trajectory.duration)
        if self._t >= self._trajectory.duration:
            state = JointState.at_rest(self._target)
        else:
            state = _sample(self._trajectory, self._t)
        self._last = state
        return state.copy()

    def sample(self, t: float) -> JointState:
        """Return the state of the current plan at time ``t`` [s] from its start (for checks)."""
        if self._trajectory is None:
            raise MotionError("JointMotion.sample() before start()")
        return _sample(self._trajectory, max(0.0, t))

    def _plan(self, state: JointState, target: FloatArray, scale: LimitScale) -> Trajectory:
        inp = InputParameter(self.n)
        inp.current_position = state.q.tolist()
        inp.current_velocity = state.v.tolist()
        inp.current_acceleration = state.a.tolist()
        inp.target_position = target.tolist()
        inp.target_velocity = [0.0] * self.n
        inp.target_acceleration = [0.0] * self.n
        # Brakes keep the full limits (JointBrake); a planned motion runs within the scaled ones.
        inp.max_velocity = (self.limits.max_velocity * scale.velocity).tolist()
        inp.max_acceleration = (self.limits.max_acceleration * scale.acceleration).tolist()
        inp.max_jerk = (self.limits.max_jerk * scale.jerk).tolist()
        trajectory = plan_trajectory(inp, self.dt)
        check_extrema(trajectory, self.limits)
        return trajectory


class JointBrake:
    """Bring moving joints to rest (v = 0, a = 0) as fast as their jerk limits allow.

    Uses Ruckig's velocity interface; :meth:`start` may be called every control tick with the
    latest setpoint and continues the same stop.

    Args:
        limits: Limits of the joints to brake.
        dt: Control period [s].
    """

    def __init__(self, limits: JointLimits, dt: float) -> None:
        self.limits = limits
        self.dt = check_period(dt)
        self.n = len(limits)
        self._trajectory: Trajectory | None = None
        self._t = 0.0
        self._rest: JointState | None = None

    @property
    def done(self) -> bool:
        """The joints are at rest (``True`` before any start)."""
        return self._trajectory is None or self._t >= self._trajectory.duration

    @property
    def duration(self) -> float:
        """Duration [s] of the current stop."""
        return 0.0 if self._trajectory is None else float(self._trajectory.duration)

    def start(self, current: JointState) -> float:
        """Plan the time-optimal stop from ``current``; return its duration [s].

        Raises:
            InvalidTargetError: NaN/inf or wrong-length state.
            MotionError: Ruckig cannot plan.
        """
        state = _check_state(current, self.n)
        if np.all(np.abs(state.v) < 1e-12) and np.all(np.abs(state.a) < 1e-12):
            state = JointState.at_rest(state.q)  # numerical dust: already at rest
        inp = InputParameter(self.n)
        inp.control_interface = ControlInterface.Velocity
        inp.current_position = state.q.tolist()
        inp.current_velocity = state.v.tolist()
        inp.current_acceleration = state.a.tolist()
        inp.target_velocity = [0.0] * self.n
        inp.target_acceleration = [0.0] * self.n
        inp.max_velocity = self.limits.max_velocity.tolist()
        inp.max_acceleration = self.limits.max_acceleration.tolist()
        inp.max_jerk = self.limits.max_jerk.tolist()
        self._trajectory = plan_trajectory(inp, self.dt)
        self._t = 0.0
        end = _sample(self._trajectory, self._trajectory.duration)
        self._rest = JointState.at_rest(end.q)
        return float(self._trajectory.duration)

    def stop_position(self) -> FloatArray:
        """Where the joints come to rest [m | rad]."""
        if self._rest is None:
            raise MotionError("JointBrake.stop_position() before start()")
        return self._rest.q.copy()

    def step(self) -> JointState:
        """Advance one control period and return the braking setpoint; at rest once done.

        Raises:
            MotionError: Called before :meth:`start`.
        """
        if self._trajectory is None or self._rest is None:
            raise MotionError("JointBrake.step() before start()")
        self._t = min(self._t + self.dt, self._trajectory.duration)
        if self._t >= self._trajectory.duration:
            return self._rest.copy()
        return _sample(self._trajectory, self._t)
