"""End to end on the home scene: the lesson's demo, refusals, follow, a guard, failure paths."""

from __future__ import annotations

import math

import numpy as np
import pytest

from executive.testing import TreeTest
from primitives.world import Scene

DEMO = [
    "Go to the kitchen",
    "Pick up the red cup",
    "Place the cup on the table",
    "Say hello to everyone",
    "Stop moving",
]


def test_the_lesson_demo_runs_to_completion() -> None:
    t = TreeTest()
    outcomes = []
    for command in DEMO:
        handle = t.submit(command)
        t.run(timeout=180)
        outcomes.append((command, handle.status, handle.message))
    assert [o[1] for o in outcomes] == ["succeeded", "succeeded", "succeeded", "succeeded", "stopped"], (
        outcomes
    )
    cup = t.ex.scene.obj("red_cup")
    assert cup.at == "kitchen_table"
    assert cup.held_by is None
    table = t.ex.scene.place("kitchen_table")
    assert table.contains_point(cup.position[0], cup.position[1])
    assert cup.position[2] == pytest.approx(table.height + cup.size[2] / 2, abs=0.005)
    assert ("hello", None) in t.speaker.said or any("hello" in s.lower() for s, _ in t.speaker.said)
    assert t.ex.robot.violations == []  # type: ignore[attr-defined]


def test_the_knife_is_refused_before_anything_moves() -> None:
    t = TreeTest()
    pose = t.ex.robot.base_state().pose
    q = t.ex.robot.joint_state().q.copy()
    handle = t.submit("Grab the knife quickly")
    assert handle.status == "rejected"
    assert "knife" in handle.message
    t.tick(100)
    assert t.ex.robot.base_state().pose == pytest.approx(pose)
    assert np.allclose(t.ex.robot.joint_state().q, q)
    assert t.ex.idle


def test_follow_alice_tracks_a_scripted_walk() -> None:
    scene = Scene.builtin("home")
    alice = scene.person("alice")
    # Her walk goes round the kitchen table (it used to cross it, and the robot followed her
    # through the table; now it would wait at the table's edge).
    alice.path = [(4.5, 3.0), (5.0, 1.5), (6.5, 1.2)]
    alice.speed = 0.5
    t = TreeTest("follow alice", scene=scene)
    t.tick()
    assert t.status("Go after alice") == "RUNNING"
    gaps = []
    for _ in range(30):
        t.tick(100)
        base = t.ex.robot.base_state()
        a = t.ex.scene.person("alice").position
        gaps.append(math.hypot(a[0] - base.x, a[1] - base.y))
    assert t.handle.status == "executing"
    assert t.status("Follow alice") == "RUNNING"
    # Once she stops at the end of her walk, the robot waits about a metre behind her.
    assert gaps[-1] == pytest.approx(1.0, abs=0.3)
    assert max(gaps[5:]) < 1.5  # it keeps up while she walks (feed-forward of her pace)
    t.stop()
    t.run()
    assert t.handles[0].status == "stopped"


def test_a_person_stepping_close_halts_the_arm_and_it_resumes() -> None:
    scene = Scene.builtin("home")
    bob = scene.person("bob")
    # Bob walks up to the kitchen table while the robot reaches for the cup, then leaves.
    bob.position = (5.0, 3.8)
    bob.path = [(5.0, 3.8), (5.6, 1.9), (5.6, 1.9), (4.5, 3.8)]
    bob.speed = 0.6
    bob.start_after = 9.0
    t = TreeTest("pick up the red cup", scene=scene)
    events = []
    t.ex.on_status(lambda h, s, m: events.append(m))
    halted_still = []
    for _ in range(6000):
        t.tick()
        if "proximity" in t.ex.ctx.gate.holds:
            halted_still.append(float(np.max(np.abs(t.ex.robot.joint_state().v))))
        if t.handle.done:
            break
    assert any("halt" in m for m in t.handle.messages), t.handle.messages
    # While halted the arm came to rest (after its jerk-limited brake).
    assert halted_still and min(halted_still) < 1e-6
    assert t.handle.status == "succeeded", t.handle.messages
    assert t.ex.scene.obj("red_cup").held_by in ("left", "right")


def test_unreachable_object_fails_brakes_and_the_next_command_works() -> None:
    scene = Scene.builtin("home")
    cup = scene.obj("red_cup")
    # In the middle of the big table, out of arm's reach from any side it can be approached.
    cup.position = (6.0, 2.75, 0.80)
    t = TreeTest("pick up the red cup", scene=scene)
    handle = t.run(timeout=120)
    assert handle.status == "failed"
    assert "reach" in handle.message
    t.tick_until(lambda: t.ex.idle)
    nxt = t.submit("go to the living room")
    t.run()
    assert nxt.status == "succeeded"


def test_object_missing_from_the_vision_context_fails_cleanly() -> None:
    t = TreeTest(vision=[{"label": "cup", "confidence": 0.9, "id": "blue_cup"}])
    handle = t.submit("pick up the red cup")
    t.run(timeout=120)
    assert handle.status == "failed"
    assert "vision context" in handle.message
    nxt = t.submit("say done")
    t.run()
    assert nxt.status == "succeeded"


def test_person_lost_fails_follow_and_brakes() -> None:
    t = TreeTest("follow alice")
    t.tick(200)
    assert t.handle.status == "executing"
    # The detector stops reporting Alice (she went behind a door): only a cup is in view.
    t.ex.set_vision([{"label": "cup", "confidence": 0.9, "id": "blue_cup"}])
    handle = t.run(timeout=30)
    assert handle.status == "failed"
    assert "lost alice" in handle.message
    t.tick_until(lambda: t.ex.idle, timeout=10)
    nxt = t.submit("turn left 90 degrees")
    t.run()
    assert nxt.status == "succeeded"


def test_follow_someone_in_another_room_joins_them_first() -> None:
    t = TreeTest("follow Frank", scene="office")  # Frank is in the meeting room, out of sight
    t.tick()
    assert t.status("Join frank") == "RUNNING"
    t.tick_until(lambda: t.status("Follow frank") == "RUNNING", timeout=60)
    base = t.ex.robot.base_state()
    frank = t.ex.scene.person("frank").position
    assert math.hypot(frank[0] - base.x, frank[1] - base.y) == pytest.approx(1.0, abs=0.3)
    t.tick(300)
    assert t.handle.status == "executing"
