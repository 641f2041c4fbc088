"""Tick-level tests of the guards: slow near people, halt and resume, restricted rooms."""

from __future__ import annotations

import pytest

from executive.testing import TreeTest
from primitives.world import Scene


def test_proximity_slows_the_base_within_the_slow_radius() -> None:
    scene = Scene.builtin("home")
    bob = scene.person("bob")
    bob.position = (3.2, 0.6)  # beside the drive to the kitchen
    t = TreeTest("go to the kitchen", scene=scene)
    events: list[dict[str, object]] = []
    t.ex.on_event(lambda topic, msg, _t: events.append(msg) if topic == "/safety/event" else None)
    limit = t.ex.model.base_limits.max_linear_velocity
    slow_speeds = []
    while not t.handle.done:
        t.tick()
        if t.ex.ctx.gate.speed_scale < 1.0:
            slow_speeds.append(abs(t.ex.robot.base_state().v))
    assert t.handle.status == "succeeded"
    assert any(e["verdict"] == "slow" and "bob" in str(e["message"]) for e in events)
    assert any(e["verdict"] == "ok" for e in events)
    # Once slowed, the base settles under the reduced cap (it brakes down to it, jerk-limited).
    assert slow_speeds and max(slow_speeds[-20:]) <= 0.4 * limit + 1e-6


def test_halt_then_resume_when_the_person_steps_away() -> None:
    scene = Scene.builtin("home")
    bob = scene.person("bob")
    bob.position = (3.0, 1.0)
    bob.path = [(3.0, 1.0), (3.0, 1.0), (3.0, 3.8)]  # stands in the way, then walks off
    bob.speed = 0.2
    t = TreeTest("go to the kitchen", scene=scene)
    statuses = []
    while not t.handle.done:
        t.tick()
        statuses.append("proximity" in t.ex.ctx.gate.holds)
    assert t.handle.status == "succeeded", t.handle.messages
    assert any(statuses)  # it was halted…
    assert not statuses[-1]  # …and resumed
    assert t.ex.robot.violations == []  # type: ignore[attr-defined]


@pytest.mark.parametrize(
    ("command", "why"),
    [("move forward 7 meters", "the sink is in the way"), ("move right 2 meters", "edge of the floor plan")],
)
def test_a_relative_move_stops_short_of_what_is_in_the_way_and_says_why(command: str, why: str) -> None:
    # Relative moves are checked against the floor plan before they start (they used to drive
    # on through the sink, or out of the house until the limits guard failed them).
    t = TreeTest(command)
    handle = t.run()
    assert handle.status == "succeeded"
    assert any(why in m for m in handle.messages)
    base = t.ex.robot.base_state()
    assert t.ex.scene.room_at(base.x, base.y) is not None


def test_a_relative_move_towards_a_restricted_room_stops_short_of_it() -> None:
    scene = Scene.builtin("home")
    scene.robot_pose = (7.0, 3.5, 1.5708)  # in the kitchen, facing the server room's door side
    t = TreeTest("move forward 1.5 meters", scene=scene)
    handle = t.run()
    assert handle.status == "succeeded"
    assert any("restricted server room is in the way" in m for m in handle.messages)
    base = t.ex.robot.base_state()
    assert base.y <= 4.0 - 0.28 + 1e-6  # the whole footprint stays out of the room
    again = t.submit("move forward 1 meter")  # nothing left to go: refused before moving
    t.tick_until(lambda: again.done)
    assert again.status == "failed" and "restricted server room is in the way" in again.message
    assert t.ex.robot.base_state().pose == pytest.approx(base.pose)


def _push_base(t: TreeTest, x: float, y: float) -> None:
    """A fault the plan cannot foresee (a wheel slips): the simulated base is moved by force."""
    robot = t.ex.robot
    robot._base = robot._base.__class__(x, y, robot.base_state().yaw)  # type: ignore[attr-defined]


def test_leaving_the_floor_plan_fails_the_task_and_brakes() -> None:
    t = TreeTest("go to the kitchen")
    t.tick(100)
    _push_base(t, 1.8, -0.5)  # out of the house
    t.tick()
    assert t.handle.status == "failed"
    assert "floor plan" in t.handle.message
    t.tick_until(lambda: t.ex.at_rest(), timeout=10)
    assert t.status("Idle: hold still") == "RUNNING"


def test_entering_a_restricted_room_fails_the_task() -> None:
    scene = Scene.builtin("home")
    scene.robot_pose = (7.0, 3.5, 1.5708)
    t = TreeTest("go to the counter", scene=scene)
    t.tick(10)
    _push_base(t, 7.0, 4.5)  # into the server room
    t.tick()
    assert t.handle.status == "failed"
    assert "restricted server_room" in t.handle.message
