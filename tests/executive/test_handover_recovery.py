"""A hand-over that is interrupted leaves the robot ready: the next command runs, nobody is blocked.

A stop while the arm was held out to Alice used to leave every later command halted by the
proximity guard ("blocked: alice stayed within 0.60 m for 30 s"): her distance to the extended
hand counted as someone standing in the way. Now the person a hand is out to counts from the
base only until the hand is back away from them.
"""

from __future__ import annotations

import pytest

from executive.testing import TreeTest
from primitives.motion.planner import floor_plan
from primitives.world import Scene


def _running_leaf(t: TreeTest) -> str:
    leaves = [n.name for n in t.ex.tree.root.iterate() if n.status.name == "RUNNING" and not n.children]
    return leaves[-1] if leaves else ""


@pytest.mark.parametrize(
    ("stage", "then"),
    [
        ("Hold out", "bring me the apple"),
        ("Let go", "bring me the apple"),
        ("Let go", "move backward 1 meter"),
    ],
)
def test_a_stop_during_a_hand_over_leaves_the_robot_ready(stage: str, then: str) -> None:
    t = TreeTest("give the red cup to alice")
    t.tick_until(lambda: _running_leaf(t).startswith(stage), timeout=120.0)
    t.tick(20)
    t.stop()
    t.tick_until(lambda: t.ex.idle, timeout=10.0)
    after = t.submit(then)
    t.tick_until(lambda: after.done, timeout=150.0)
    assert after.status == "succeeded", after.messages


@pytest.mark.parametrize("on_the_sofa", [True, False])
def test_the_hand_over_pose_keeps_the_footprint_off_the_furniture(on_the_sofa: bool) -> None:
    scene = Scene.builtin("home")
    if on_the_sofa:
        scene.person("alice").position = (2.0, 3.6)  # the pose on the line from the robot is on the sofa
    t = TreeTest("give the red cup to alice", scene=scene)
    plan = floor_plan(t.ex.scene)
    t.tick_until(lambda: _running_leaf(t).startswith("Hold out"), timeout=120.0)
    base = t.ex.robot.base_state()
    assert plan.blocker(base.x, base.y) is None
    t.tick_until(lambda: t.handle.done, timeout=120.0)
    assert t.handle.status == "succeeded", t.handle.messages
    assert t.ex.scene.obj("red_cup").held_by == "alice"
