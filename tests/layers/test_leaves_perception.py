"""Perception and speech leaves on a bare tree: LookAt, MoveHead, Detect, Say, Report."""

from __future__ import annotations

import math

import numpy as np
import py_trees
import pytest
from py_trees.common import Status

from primitives.behaviours import Detect, LookAt, MoveHead, Report, Say
from primitives.behaviours.perception import speech_duration
from primitives.sensing import CAMERA_HFOV, camera_pose
from primitives.world import Scene
from tests.layers.bench import Bench


def bench_at(x: float, y: float, yaw: float) -> Bench:
    scene = Scene.builtin("home")
    scene.robot_pose = (x, y, yaw)
    return Bench(scene)


def head(bench: Bench) -> np.ndarray:
    return np.asarray(bench.robot.joint_state().q[bench.ctx.model.indices("head")])


def step_of(bench: Bench, *children: py_trees.behaviour.Behaviour) -> py_trees.composites.Sequence:
    """An identify step's shape: looks, then the report, in one sequence."""
    return py_trees.composites.Sequence("Identify", memory=True, children=list(children))


# -- LookAt, MoveHead ---------------------------------------------------------------------------


def test_look_at_turns_the_head_until_the_camera_faces_the_target(bench: Bench) -> None:
    assert head(bench) == pytest.approx([0.0, 0.0])
    look = LookAt("Look at alice", ctx=bench.ctx, target="alice")  # to the robot's left
    assert bench.tick(look) == Status.RUNNING
    status, _ = bench.run(look)
    assert status == Status.SUCCESS
    pan, _tilt = head(bench)
    assert pan > 0.5  # positive is to the left
    x, y, yaw = camera_pose(bench.ctx)
    ax, ay = bench.scene.person("alice").position
    off = math.atan2(ay - y, ax - x) - yaw
    assert abs(math.atan2(math.sin(off), math.cos(off))) < math.radians(3)
    assert bench.robot.base_state().pose == pytest.approx(bench.scene.robot_pose)  # the base stays


def test_look_at_something_unknown_fails_and_says_what(bench: Bench) -> None:
    look = LookAt("Look at unicorn", ctx=bench.ctx, target="unicorn")
    assert bench.tick(look) == Status.FAILURE
    assert look.feedback_message.startswith("cannot look at unicorn")
    assert head(bench) == pytest.approx([0.0, 0.0])


def test_move_head_is_clipped_to_the_head_limits(bench: Bench) -> None:
    move = MoveHead("Head pan", ctx=bench.ctx, pan=3.0, tilt=0.2)
    assert bench.run(move)[0] == Status.SUCCESS
    upper = bench.ctx.model.limits.upper[bench.ctx.model.indices("head")]
    assert head(bench) == pytest.approx([upper[0], 0.2], abs=1e-4)
    assert bench.robot.violations == []


# -- Detect -------------------------------------------------------------------------------------


def test_detect_sees_what_the_look_brought_into_view(bench: Bench) -> None:
    before = Detect("See alice", ctx=bench.ctx, item="alice")
    assert bench.tick(before) == Status.FAILURE  # 57 degrees to the left, outside the 70 degree view
    assert before.feedback_message == "cannot see alice"
    assert bench.ctx.memory.found == []
    bench.run(LookAt("Look at alice", ctx=bench.ctx, target="alice"))
    after = Detect("See alice", ctx=bench.ctx, item="alice", seen="looks")
    assert bench.tick(after) == Status.SUCCESS
    assert after.feedback_message == "sees alice"
    assert list(bench.ctx.memory.sightings["looks"]["See alice"]) == ["alice"]  # on the blackboard
    assert bench.ctx.memory.found == ["alice"]


def test_detect_does_not_see_through_the_wall_into_the_next_room() -> None:
    bench = bench_at(3.6, 2.2, 0.0)  # in the living room, facing the kitchen's table 2.2 m away
    cup = bench.scene.obj("red_cup").position
    x, y, yaw = camera_pose(bench.ctx)
    assert abs(math.atan2(cup[1] - y, cup[0] - x) - yaw) < CAMERA_HFOV / 2  # in the field of view
    detect = Detect("See red_cup", ctx=bench.ctx, item="red_cup")
    assert bench.tick(detect) == Status.FAILURE
    assert detect.feedback_message == "cannot see red_cup"


@pytest.mark.parametrize(("yaw", "seen"), [(0.0, True), (math.pi, False), (math.pi / 2, False)])
def test_detect_sees_only_within_the_field_of_view(yaw: float, seen: bool) -> None:
    bench = bench_at(5.0, 2.0, yaw)  # in the kitchen: facing the table, away from it, to the side
    detect = Detect("See red_cup", ctx=bench.ctx, item="red_cup")
    assert bench.tick(detect) == (Status.SUCCESS if seen else Status.FAILURE)


def test_detect_a_kind_sees_every_one_in_view() -> None:
    bench = bench_at(5.0, 2.0, 0.0)
    detect = Detect("See cups", ctx=bench.ctx, kind="cup", seen="cups")
    assert bench.tick(detect) == Status.SUCCESS
    assert sorted(bench.ctx.memory.sightings["cups"]["See cups"]) == ["blue_cup", "red_cup"]


def test_detect_accumulating_always_succeeds_and_adds_to_what_was_found(bench: Bench) -> None:
    first = Detect("Count cups", ctx=bench.ctx, kind="cup", accumulate=True)
    assert bench.tick(first) == Status.SUCCESS
    assert first.feedback_message == "seen so far: nothing"
    bench.ctx.memory.found.append("bottle")  # an earlier look's
    bench.run(LookAt("Look at alice", ctx=bench.ctx, target="alice"))
    people = Detect("Count people", ctx=bench.ctx, kind="person", accumulate=True)
    assert bench.tick(people) == Status.SUCCESS
    assert bench.ctx.memory.found == ["bottle", "alice"]
    assert people.feedback_message == "seen so far: bottle, alice"


def test_detect_with_a_vision_context_trusts_it_over_the_camera() -> None:
    bench = bench_at(5.0, 2.0, 0.0)  # the camera would see both cups
    bench.ex.set_vision([{"label": "cup", "id": "blue_cup"}])
    red = Detect("See red_cup", ctx=bench.ctx, item="red_cup")
    assert bench.tick(red) == Status.FAILURE
    assert red.feedback_message == "red_cup is not in the vision context (it shows: blue_cup)"
    assert bench.tick(Detect("See blue_cup", ctx=bench.ctx, item="blue_cup")) == Status.SUCCESS


# -- Say ----------------------------------------------------------------------------------------


def test_say_takes_the_speech_time_and_publishes_it_once(bench: Bench) -> None:
    text = "hello there, alice"
    say = Say("Say hello", ctx=bench.ctx, text=text, to="alice")
    start = bench.clock.now()
    assert bench.tick(say) == Status.RUNNING
    assert say.feedback_message == f"saying {text!r}"
    status, ticks = bench.run(say)
    assert status == Status.SUCCESS
    took = bench.clock.now() - start
    assert took == pytest.approx(speech_duration(text), abs=2 * bench.dt)
    assert bench.topic("/speech") == [{"text": text, "to": "alice"}]
    assert bench.speaker.said == [(text, "alice")]
    assert bench.ctx.memory.said == [text]
    assert ticks > 1


def test_say_a_misspelt_escort_request_is_an_error(bench: Bench) -> None:
    with pytest.raises(ValueError, match="escort 'come_along'"):
        Say("Ask", ctx=bench.ctx, text="follow me", to="alice", escort="come_along")  # type: ignore[arg-type]


def test_say_again_says_it_again(bench: Bench) -> None:
    say = Say("Say hi", ctx=bench.ctx, text="hi")
    bench.run(say)
    bench.run(say)  # ended: the next tick initialises it anew
    assert [m["text"] for m in bench.topic("/speech")] == ["hi", "hi"]


# -- Report -------------------------------------------------------------------------------------


def test_report_says_where_the_detected_item_is() -> None:
    bench = bench_at(5.0, 2.0, 0.0)
    step = step_of(
        bench,
        Detect("See red_cup", ctx=bench.ctx, item="red_cup", seen="step"),
        Report("Report red_cup", ctx=bench.ctx, item="red_cup", seen="step"),
    )
    assert bench.run(step)[0] == Status.SUCCESS
    assert bench.speaker.said == [("The red cup is on the table in the kitchen.", None)]


def test_report_counts_what_the_detect_saw_not_what_the_scene_holds() -> None:
    bench = bench_at(5.0, 2.0, 0.8)  # turned left: the red cup in view, the blue one not
    step = step_of(
        bench,
        Detect("Count cups", ctx=bench.ctx, kind="cup", accumulate=True, seen="step"),
        Report("Report cups", ctx=bench.ctx, kind="cup", count=True, seen="step"),
    )
    assert bench.run(step)[0] == Status.SUCCESS
    assert bench.speaker.said == [("I see 1 cup in the kitchen: the red cup on the table.", None)]


def test_report_of_a_search_that_found_nothing_says_so_and_fails(bench: Bench) -> None:
    step = step_of(
        bench,
        py_trees.decorators.FailureIsSuccess(
            name="Searched", child=Detect("See red_cup", ctx=bench.ctx, item="red_cup")
        ),
        Report("Report red_cup", ctx=bench.ctx, item="red_cup"),
    )
    status, _ = bench.run(step)
    assert status == Status.FAILURE
    report = step.children[-1]
    assert report.feedback_message == "could not find red_cup"
    assert bench.speaker.said == [("I could not find the red cup.", None)]


def test_a_silent_report_fails_the_same_without_a_word(bench: Bench) -> None:
    step = step_of(
        bench,
        py_trees.decorators.FailureIsSuccess(
            name="Searched", child=Detect("See red_cup", ctx=bench.ctx, item="red_cup")
        ),
        Report("Report red_cup", ctx=bench.ctx, item="red_cup", speak=False),
    )
    assert bench.run(step)[0] == Status.FAILURE
    assert bench.speaker.said == [] and bench.topic("/speech") == []
