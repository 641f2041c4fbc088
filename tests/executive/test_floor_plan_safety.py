"""The robot never goes where it must not: following stops at a restricted room, and a robot that is
somewhere it may not be (a restricted room, off the plan) can always be brought out.

Each test checks where the simulated base really went, tick by tick.
"""

from __future__ import annotations

import pytest

from executive.testing import TreeTest
from primitives.motion.planner import floor_plan
from primitives.world import Scene


def _walking_into_the_server_room() -> Scene:
    scene = Scene.builtin("home")
    alice = scene.person("alice")
    alice.path = [tuple(alice.position), (5.0, 3.6), (7.0, 3.6), (7.0, 6.5)]  # kitchen, then the server room
    alice.speed = 0.5
    return scene


def test_follow_stops_at_the_restricted_room_and_says_why() -> None:
    t = TreeTest("follow alice", scene=_walking_into_the_server_room())
    t.ex.robot.walk("alice")  # type: ignore[attr-defined]
    plan = floor_plan(t.ex.scene)
    deepest = 0.0
    while not t.handle.done and t.ex.clock.now() < 90.0:
        t.tick()
        base = t.ex.robot.base_state()
        deepest = max(deepest, plan.depth(base.x, base.y))
        assert t.ex.scene.room_at(base.x, base.y) != "server_room"
    assert deepest == 0.0
    assert any("the restricted server room is ahead" in m for m in t.handle.messages)
    assert t.handle.status == "failed"
    assert "went where I may not follow (the restricted server room)" in t.handle.message
    assert t.ex.at_rest() or t.tick_until(lambda: t.ex.at_rest(), timeout=5.0) >= 0


def test_follow_to_a_restricted_room_is_refused_and_nothing_moves() -> None:
    t = TreeTest("follow bob to the server room")
    pose = t.ex.robot.base_state().pose
    t.tick(100)
    assert t.handle.status == "rejected"
    assert "restricted-place" in t.handle.message
    assert t.ex.robot.base_state().pose == pose


def test_follow_to_a_place_ends_on_arrival() -> None:
    scene = Scene.builtin("home")
    alice = scene.person("alice")
    alice.path = [tuple(alice.position), (4.5, 3.0), (5.0, 1.5)]
    alice.speed = 0.5
    t = TreeTest("follow alice to the kitchen", scene=scene)
    t.ex.robot.walk("alice")  # type: ignore[attr-defined]
    t.tick_until(lambda: t.handle.done, timeout=120.0)
    assert t.handle.status == "succeeded"
    base = t.ex.robot.base_state()
    assert t.ex.scene.room_at(base.x, base.y) == "kitchen"


def _in_the_server_room() -> Scene:
    scene = Scene.builtin("home")
    scene.robot_pose = (7.0, 4.6, 1.5708)  # 0.6 m into the server room, facing further in
    return scene


@pytest.mark.parametrize(
    "command", ["move backward 1 meter", "get out", "get out of the server room", "go to the kitchen"]
)
def test_a_robot_in_a_restricted_room_can_be_brought_out(command: str) -> None:
    t = TreeTest(command, scene=_in_the_server_room())
    plan = floor_plan(t.ex.scene)
    depth = plan.depth(7.0, 4.6)
    while not t.handle.done:
        t.tick()
        base = t.ex.robot.base_state()
        now = plan.depth(base.x, base.y)
        assert now <= depth + 0.005  # only ever outwards
        depth = min(depth, now)
    assert t.handle.status == "succeeded", t.handle.messages
    base = t.ex.robot.base_state()
    assert plan.allowed_at(base.x, base.y)
    after = t.submit("go to the living room")  # and every command works again
    t.tick_until(lambda: after.done, timeout=120.0)
    assert after.status == "succeeded"


def test_a_robot_in_a_restricted_room_is_not_moved_deeper() -> None:
    t = TreeTest("move forward 1 meter", scene=_in_the_server_room())
    t.tick_until(lambda: t.handle.done, timeout=30.0)
    assert t.handle.status == "failed"
    assert "restricted server room" in t.handle.message
    assert t.ex.robot.base_state().pose == pytest.approx((7.0, 4.6, 1.5708))
