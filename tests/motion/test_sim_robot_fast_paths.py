"""The simulator's shortcuts change nothing it does: holding still, every joint at once, checked indices."""

from __future__ import annotations

import numpy as np
import pytest

import robot_models
from primitives.clock import SimClock
from primitives.motion import InvalidTargetError, JointState, MotionError
from primitives.robot import SimRobot
from primitives.world import Scene

ROBOT = robot_models.load("humanoid")
DT = 0.01
EVERY = np.arange(ROBOT.nq, dtype=np.intp)


def _sim() -> tuple[SimRobot, SimClock]:
    clock = SimClock()
    return SimRobot(ROBOT, Scene.builtin("home"), clock), clock


def _read_only(indices: np.ndarray) -> np.ndarray:
    frozen = np.array(indices, dtype=np.intp)
    frozen.setflags(write=False)
    return frozen


def _move_every_joint(sim: SimRobot, clock: SimClock, ticks: int, indices: np.ndarray) -> None:
    """Accelerate every joint gently, as the jerk limits allow, from rest."""
    state = sim.joint_state()
    jerk = ROBOT.limits.max_jerk * 0.1
    for _ in range(ticks):
        a = state.a + jerk * DT
        v = state.v + (state.a + a) / 2 * DT
        q = state.q + (state.v + v) / 2 * DT
        state = JointState(q=q, v=v, a=a)
        sim.command_joints(indices, state)
        sim.step(DT)
        clock.advance(DT)


@pytest.mark.parametrize("commanded", ["every joint", "no joint", "the left arm"])
def test_holding_still_keeps_the_state_and_breaks_nothing(commanded: str) -> None:
    sim, clock = _sim()
    before = sim.joint_state()
    indices = {"every joint": EVERY, "no joint": None, "the left arm": ROBOT.indices("left_arm")}[commanded]
    for _ in range(5):
        if indices is not None:
            sim.command_joints(indices, JointState.at_rest(before.q[indices]))
        sim.step(DT)
        clock.advance(DT)
    after = sim.joint_state()
    np.testing.assert_array_equal(after.q, before.q)
    assert not after.v.any() and not after.a.any()
    assert sim.violations == []


@pytest.mark.parametrize("frozen", [False, True])
def test_every_joint_at_once_moves_as_the_same_joints_one_by_one(frozen: bool) -> None:
    whole, clock_whole = _sim()
    split, clock_split = _sim()
    indices = _read_only(EVERY) if frozen else EVERY.copy()
    _move_every_joint(whole, clock_whole, 20, indices)
    state = split.joint_state()
    jerk = ROBOT.limits.max_jerk * 0.1
    halves = (EVERY[: ROBOT.nq // 2], EVERY[ROBOT.nq // 2 :])
    for _ in range(20):  # the same setpoints, sent as two commands
        a = state.a + jerk * DT
        v = state.v + (state.a + a) / 2 * DT
        q = state.q + (state.v + v) / 2 * DT
        state = JointState(q=q, v=v, a=a)
        for half in halves:
            split.command_joints(half, state.subset(half))
        split.step(DT)
        clock_split.advance(DT)
    np.testing.assert_allclose(whole.joint_state().q, split.joint_state().q, rtol=0, atol=1e-12)
    np.testing.assert_allclose(whole.joint_state().v, split.joint_state().v, rtol=0, atol=1e-12)
    assert whole.violations == split.violations == []


def test_a_jump_of_every_joint_is_recorded_for_each_and_clamped() -> None:
    sim, _ = _sim()
    start = sim.joint_state()
    target = JointState.at_rest(np.clip(start.q + 0.2, ROBOT.limits.lower, ROBOT.limits.upper))
    sim.command_joints(EVERY, target)
    sim.step(DT)
    moved = np.flatnonzero(target.q != start.q)
    jumps = [v for v in sim.violations if ": jump " in v]
    assert len(jumps) == len(moved) > 0
    step = np.abs(sim.joint_state().q - start.q)
    assert np.all(step <= ROBOT.limits.max_velocity * DT + 1e-12)


def test_a_read_only_index_array_out_of_range_is_refused() -> None:
    sim, _ = _sim()
    bad = _read_only(np.array([0, ROBOT.nq]))
    with pytest.raises(MotionError, match="outside"):
        sim.command_joints(bad, JointState.at_rest(np.zeros(2)))
    with pytest.raises(MotionError, match="outside"):  # refused again: a refusal is not remembered
        sim.command_joints(bad, JointState.at_rest(np.zeros(2)))


def test_a_writeable_index_array_is_checked_every_time() -> None:
    sim, _ = _sim()
    indices = np.array([0, 1], dtype=np.intp)
    q = sim.joint_state().q[indices]
    sim.command_joints(indices, JointState.at_rest(q))
    indices[1] = -1  # changed after a first, valid command
    with pytest.raises(MotionError, match="outside"):
        sim.command_joints(indices, JointState.at_rest(q))


@pytest.mark.parametrize("name", ["q", "v", "a"])
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_a_non_finite_setpoint_names_its_array(name: str, bad: float) -> None:
    sim, _ = _sim()
    state = JointState.at_rest(sim.joint_state().q)
    getattr(state, name)[3] = bad
    with pytest.raises(InvalidTargetError, match=f"{name} contains NaN or infinity"):
        sim.command_joints(EVERY, state)


def test_huge_finite_setpoints_are_not_taken_for_infinity() -> None:
    sim, _ = _sim()
    state = JointState.at_rest(sim.joint_state().q)
    state.q[:] = 1e308  # their sum overflows; each is finite: a limit violation, not a NaN
    sim.command_joints(EVERY, state)
    sim.step(DT)
    assert any(": position " in v for v in sim.violations)
