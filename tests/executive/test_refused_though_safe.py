"""Safe commands that used to be refused, and a command that waited for ever behind a follow."""

from __future__ import annotations

import math

import pytest

from executive.language import CommandParser
from executive.testing import TreeTest
from primitives.world import Scene


@pytest.mark.parametrize(
    ("text", "away", "distance"),
    [
        ("move away from the knife", "knife", 1.0),
        ("step away from the knife", "knife", 0.5),
        ("back away from the kettle", "kettle", 1.0),
    ],
)
def test_moving_away_from_a_hazard_moves_away_from_it(text: str, away: str, distance: float) -> None:
    scene = Scene.builtin("home")
    knife = scene.obj(away).position
    scene.robot_pose = (7.0, 1.5, math.atan2(knife[1] - 1.5, knife[0] - 7.0))  # by the counter, facing it
    t = TreeTest(scene=scene)
    before = t.ex.robot.base_state()
    handle = t.submit(text)
    t.tick_until(lambda: handle.done, timeout=60.0)
    assert handle.status == "succeeded", handle.messages
    after = t.ex.robot.base_state()
    gained = math.dist(knife[:2], (after.x, after.y)) - math.dist(knife[:2], (before.x, before.y))
    assert gained > 0.5 * distance  # straight away from it (clipped by the floor plan at most)
    assert after.yaw == pytest.approx(before.yaw, abs=0.05)  # backed away, still facing it


def test_hurry_up_and_go_is_a_fast_move() -> None:
    result = CommandParser(Scene.builtin("home")).parse("hurry up and go to the kitchen")
    assert result.status == "ok"
    assert [(s.action, s.target, s.speed) for s in result.steps] == [("move", "kitchen", "fast")]


def test_where_is_a_restricted_room_is_answered_without_going_there() -> None:
    t = TreeTest("where is the server room")
    pose = t.ex.robot.base_state().pose
    t.run()
    assert t.handle.status == "succeeded"
    assert "next to the kitchen" in t.speaker.said[-1][0]
    assert "restricted" in t.speaker.said[-1][0]
    assert t.ex.robot.base_state().pose == pytest.approx(pose, abs=0.2)  # faces nobody, goes nowhere


@pytest.mark.parametrize("text", ["find the sharp knife", "where is the hot kettle", "find the fragile vase"])
def test_a_hazard_word_describes_the_object(text: str) -> None:
    result = CommandParser(Scene.builtin("home")).parse(text)
    assert result.status == "ok", result.reason
    assert result.steps[0].action == "identify"


def test_a_command_after_an_endless_follow_is_refused_with_how_to_say_it() -> None:
    result = CommandParser(Scene.builtin("home")).parse("follow alice then go to the kitchen")
    assert result.status == "unsupported"
    assert result.reason is not None and "has no end" in result.reason
    bounded = CommandParser(Scene.builtin("home")).parse("follow alice to the kitchen and then say hello")
    assert bounded.status == "ok"


def test_queued_behind_a_follow_it_says_what_to_do() -> None:
    t = TreeTest("follow alice")
    t.tick(10)
    queued = t.submit("go to the kitchen")
    assert queued.status == "queued"
    assert "runs until it is stopped" in queued.message
