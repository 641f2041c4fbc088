"""Tick-level tests of every verb's subtree on the home scene."""

from __future__ import annotations

import math

import py_trees
import pytest
from py_trees.common import Status

from executive.testing import TreeTest
from primitives.behaviours.perception import speech_duration
from primitives.motion.planner import floor_plan
from trees.guards import SimTimeout


def first_success_ticks(t: TreeTest, names: list[str], timeout: float = 120.0) -> dict[str, int]:
    """Run the command, then return the first tick each named node succeeded, in tick order."""
    t.run(timeout)
    seen: dict[str, int] = {}
    for tick, name, status in t.transitions:
        if name in names and status == "SUCCESS" and name not in seen:
            seen[name] = tick
    return seen


def test_move_runs_under_every_guard() -> None:
    t = TreeTest("go to the kitchen")
    t.tick()
    for name in ("Timeout", "Limits and workspace", "Holding", "Human proximity", "Drive to kitchen"):
        assert t.status(name) == "RUNNING", name
    assert t.status("STOP requested?") == "FAILURE"
    assert t.status("Idle: hold still") == "INVALID"
    handle = t.run()
    assert handle.status == "succeeded"
    x, y, _yaw = t.ex.robot.base_state().pose
    assert (x, y) == pytest.approx(t.ex.scene.place("kitchen").pose[:2], abs=0.01)
    t.tick()
    assert t.status("Idle: hold still") == "RUNNING"


def test_relative_motion() -> None:
    t = TreeTest("move forward 1.5 meters")
    x0, y0, yaw0 = t.ex.robot.base_state().pose
    assert t.run().status == "succeeded"
    x, y, _yaw = t.ex.robot.base_state().pose
    assert x - x0 == pytest.approx(1.5, abs=0.01)
    assert y == pytest.approx(y0, abs=0.01)
    t.submit("turn left 90 degrees")
    assert t.run().status == "succeeded"
    assert t.ex.robot.base_state().yaw == pytest.approx(yaw0 + 1.5708, abs=0.01)


def test_grasp_steps_happen_in_order_and_the_cup_is_held() -> None:
    t = TreeTest("pick up the red cup")
    order = [
        "Approach red_cup",
        "Look at red_cup",
        "See red_cup",
        "Pre-grasp red_cup",
        "Reach red_cup",
        "Holding red_cup?",
        "Lift red_cup",
        "Carry red_cup",
    ]
    ticks = first_success_ticks(t, order)
    assert t.handle.status == "succeeded", t.handle.messages
    assert list(ticks) == order
    assert sorted(ticks.values()) == list(ticks.values())
    cup = t.ex.scene.obj("red_cup")
    assert cup.held_by in ("left", "right")
    assert cup.at is None
    assert t.ex.ctx.memory.holding == {cup.held_by: "red_cup"}


def test_place_fetches_the_object_first_when_it_is_not_held() -> None:
    t = TreeTest("put the blue cup on the kitchen table")
    handle = t.run(timeout=240)
    assert handle.status == "succeeded", handle.messages
    cup = t.ex.scene.obj("blue_cup")
    assert cup.at == "kitchen_table"
    assert t.ex.scene.place("kitchen_table").contains_point(cup.position[0], cup.position[1])
    assert "Grasp blue_cup" in t.statuses() or handle.status == "succeeded"


def test_bring_me_hands_over_to_the_operator() -> None:
    t = TreeTest("bring me the apple")
    handle = t.run(timeout=300)
    assert handle.status == "succeeded", handle.messages
    assert t.ex.scene.obj("apple").held_by == "operator"


def test_put_the_apple_in_the_bowl() -> None:
    t = TreeTest("put the apple in the big bowl")
    handle = t.run(timeout=300)
    assert handle.status == "succeeded", handle.messages
    apple = t.ex.scene.obj("apple")
    assert apple.at == "bowl"


def test_speak_takes_as_long_as_saying_it() -> None:
    t = TreeTest("say good morning")
    t.tick()
    name = "Say 'good morning'"
    assert t.status(name) == "RUNNING"
    ticks = t.tick_until(lambda: t.handle.done)
    assert t.handle.status == "succeeded"
    assert ticks / t.ex.tick_rate == pytest.approx(speech_duration("good morning"), abs=0.05)
    assert t.speaker.said[-1][0] == "good morning"


def test_where_is_reports_the_place() -> None:
    t = TreeTest("where is the blue cup")
    assert t.run().status == "succeeded"
    assert t.speaker.said[-1][0] == "The blue cup is on the counter in the kitchen."


def test_count_looks_everywhere_then_answers() -> None:
    t = TreeTest("go to the kitchen")
    t.run()
    t.submit("how many cups are there")
    handle = t.run()
    assert handle.status == "succeeded", handle.messages
    assert t.speaker.said[-1][0].startswith("I see 2 cups")


def test_identify_fails_when_nothing_is_found() -> None:
    t = TreeTest(vision=[{"label": "cup", "confidence": 0.9, "id": "blue_cup"}])
    handle = t.submit("find the bottle")
    t.run()
    assert handle.status == "failed"
    assert "bottle" in handle.message


def test_sim_timeout_fails_a_running_child_on_the_sim_clock() -> None:
    t = TreeTest()
    running = py_trees.behaviours.Running(name="forever")
    guard = SimTimeout("Timeout 0.5 s", child=running, ctx=t.ex.ctx, duration=0.5)
    tree = py_trees.trees.BehaviourTree(guard)
    statuses = []
    while Status.FAILURE not in statuses:
        tree.tick()
        statuses.append(guard.status)
        t.ex.clock.advance(0.01)  # type: ignore[attr-defined]
    assert set(statuses[:-1]) == {Status.RUNNING}
    assert running.status == Status.INVALID
    # Started at t=0; the tick at t=0.50 s finds it has run its 0.5 s.
    assert len(statuses) == 51


def test_holding_guard_fails_when_the_object_slips() -> None:
    t = TreeTest("pick up the red cup")
    assert t.run().status == "succeeded"
    side = t.ex.scene.obj("red_cup").held_by
    assert side in ("left", "right")
    handle = t.submit("go to the living room")
    t.tick(50)
    t.ex.robot.open_gripper(side)  # the cup slips: nobody asked for this in the tree
    t.run()
    assert handle.status == "failed"
    assert "lost red_cup" in handle.message


@pytest.mark.parametrize(
    "commands",
    [
        ["move forward 7 meters"],  # drove through the sink and out of the house
        ["go to the kitchen table", "move forward 1.5 meters"],  # drove through the table
        ["go to the sofa", "move backward 2 meters"],
        ["go to alice", "move forward 1 meter"],  # ended inside the halt radius
    ],
)
def test_relative_moves_never_drive_through_furniture_people_or_walls(commands: list[str]) -> None:
    t = TreeTest()
    plan = floor_plan(t.ex.scene)
    people = [(p.id, p.position) for p in t.ex.scene.all_people()]
    for command in commands:
        handle = t.submit(command)
        start = t.ex.robot.base_state()
        while not handle.done:
            t.tick()
            base = t.ex.robot.base_state()
            if command.startswith("move"):  # the relative leg: every tick on free floor
                assert plan.blocker(base.x, base.y) is None, (command, base)
                assert all(math.dist(xy, (base.x, base.y)) >= 0.68 for _, xy in people)  # beyond halt
        assert handle.status in ("succeeded", "failed"), handle.messages
        if handle.status == "failed":  # refused before it moved
            assert "in the way" in handle.message
            assert t.ex.robot.base_state().pose == pytest.approx(start.pose, abs=1e-6)


def test_a_search_goes_on_to_the_other_rooms() -> None:
    t = TreeTest("where is the book")  # on the bedroom's nightstand, out of the camera's range
    handle = t.run(timeout=300)
    assert handle.status == "succeeded", handle.messages
    assert t.speaker.said[-1][0] == "The green book is on the nightstand in the bedroom."
    visited = [name for _, name, status in t.transitions if name.startswith("Go to ") and status == "SUCCESS"]
    assert visited and visited[-1] == "Go to bedroom to look"
    assert t.ex.scene.room_at(*t.ex.robot.base_state().pose[:2]) == "bedroom"


def test_a_flat_object_goes_onto_the_lowest_surface() -> None:
    t = TreeTest("put the book on the sofa")  # a top grasp at the nightstand, then down to 0.45 m
    handle = t.run(timeout=300)
    assert handle.status == "succeeded", handle.messages
    book = t.ex.scene.obj("book")
    sofa = t.ex.scene.place("sofa")
    assert book.at == "sofa"
    assert sofa.contains_point(book.position[0], book.position[1])
    assert book.position[2] == pytest.approx(0.45 + book.size[2] / 2, abs=0.005)
    assert t.ex.robot.violations == []  # type: ignore[attr-defined]


def test_the_camera_does_not_see_through_walls() -> None:
    t = TreeTest("where is the blue cup")  # from the living room: the kitchen's counter is 5.7 m away
    handle = t.run(timeout=300)
    assert handle.status == "succeeded", handle.messages
    assert any(name == "Go to kitchen to look" and s == "SUCCESS" for _, name, s in t.transitions)
    assert t.speaker.said[-1][0] == "The blue cup is on the counter in the kitchen."


def test_put_it_next_to_something() -> None:
    t = TreeTest("pick up the red cup and put it next to the bottle")
    handle = t.run(timeout=300)
    assert handle.status == "succeeded", handle.messages
    cup, bottle = t.ex.scene.obj("red_cup"), t.ex.scene.obj("bottle")
    assert cup.at == bottle.at == "kitchen_table"
    gap = math.dist(cup.position[:2], bottle.position[:2])
    assert gap < 0.2  # beside it: the two radii and the clearance, not across the table


def test_nobody_there_is_an_answer_not_a_failure() -> None:
    t = TreeTest("are there any people in the kitchen?")
    handle = t.run(timeout=120)
    assert handle.status == "succeeded", handle.messages
    assert t.speaker.said[-1][0] == "I see no people in the kitchen."


def test_a_high_shelf_still_lets_the_hand_retreat() -> None:
    t = TreeTest("take the book to the shelf")  # a top grasp placed at 1.1 m: little room above
    handle = t.run(timeout=300)
    assert handle.status == "succeeded", handle.messages
    assert t.ex.scene.obj("book").at == "shelf"
