"""Waits, durations, conditions and repeats, tick by tick on the sim clock with scripted walkers.

The commands are given as the steps the parser gives for them (``SCRIPTS``), so that these tests
are about the trees: a stand-in parser answers them and passes everything else (stop, pause,
resume) to the real one.
"""

from __future__ import annotations

import math
import shutil
from typing import Any

import numpy as np
import py_trees
import pytest

from executive.btcpp_xml import from_btcpp_xml, same_shape, to_btcpp_xml
from executive.compiler import CompileError, compile_steps
from executive.display import render
from executive.language import CommandParser, ParseResult
from executive.snapshot import snapshot
from executive.testing import TreeTest
from primitives.actions import Step
from primitives.behaviours.conditions import (
    ARRIVAL_RADIUS,
    InSight,
    IsAt,
    PersonArrived,
    PersonLeft,
    RobotAt,
    Wait,
)
from primitives.world import Scene
from trees.registry import node_registry

SCRIPTS: dict[str, list[dict[str, Any]]] = {
    "wait 5 seconds and then go to the kitchen": [
        {"action": "wait", "duration": 5.0},
        {"action": "move", "target": "kitchen"},
    ],
    "wait 10 seconds": [{"action": "wait", "duration": 10.0}],
    "wait here until alice arrives": [
        {"action": "wait", "until": {"event": "arrive", "person": "alice"}, "timeout": 120.0}
    ],
    "follow alice for 30 seconds": [{"action": "follow", "person": "alice", "duration": 30.0}],
    "follow alice for 30 seconds and then say done": [
        {"action": "follow", "person": "alice", "duration": 30.0},
        {"action": "speak", "text": "done"},
    ],
    "go back and forth between the kitchen and the living room three times": [
        {
            "action": "repeat",
            "times": 3,
            "steps": [{"action": "move", "target": "kitchen"}, {"action": "move", "target": "living_room"}],
        }
    ],
    "keep looking for the book until you see it": [
        {
            "action": "repeat",
            "until": {"event": "see", "object": "book"},
            "timeout": 120.0,
            "steps": [{"action": "identify", "object": "book"}],
        }
    ],
    "when bob comes to the kitchen, tell him hello": [
        {
            "action": "wait",
            "until": {"event": "arrive", "person": "bob", "place": "kitchen"},
            "timeout": 120.0,
        },
        {"action": "speak", "text": "hello", "to": "bob"},
    ],
    "look for the book for 10 seconds": [{"action": "identify", "object": "book", "duration": 10.0}],
    "go to the kitchen slowly twice": [
        {"action": "repeat", "times": 2, "speed": "slow", "steps": [{"action": "move", "target": "kitchen"}]}
    ],
    "go to the kitchen until you are in the kitchen and then say here": [
        {"action": "move", "target": "kitchen_table", "until": {"event": "robot_at", "place": "kitchen"}},
        {"action": "speak", "text": "here"},
    ],
}


ALICE_WALK = [[3.5, 3.6], [3.5, 1.5], [3.0, 0.6]]
"""Alice's slow walk down the living room, away from the sofa (3.1 m)."""


class Scripted:
    """Answers the commands of ``SCRIPTS`` with their steps; everything else goes to the parser."""

    def __init__(self, parser: CommandParser) -> None:
        self.parser = parser

    def parse(self, text: str) -> ParseResult:
        if text in SCRIPTS:
            return ParseResult(text=text, status="ok", steps=[Step.from_dict(s) for s in SCRIPTS[text]])
        return self.parser.parse(text)


def scripted(scene: Scene | None = None) -> TreeTest:
    t = TreeTest(scene=scene)
    t.ex.parser = Scripted(t.ex.parser)  # type: ignore[assignment]
    return t


def walking(person: str, path: list[list[float]], *, speed: float, start_after: float = 0.0) -> Scene:
    """The home scene with one person scripted to walk a path."""
    scene = Scene.default().copy()
    someone = scene.person(person)
    someone.path = [(float(x), float(y)) for x, y in path]
    someone.speed = speed
    someone.start_after = start_after
    return scene


def speed(t: TreeTest) -> float:
    base = t.ex.robot.base_state()
    joints = t.ex.robot.joint_state()
    return max(abs(base.v), abs(base.w), float(np.max(np.abs(joints.v))))


def distance_to_robot(t: TreeTest, person: str) -> float:
    base = t.ex.robot.base_state()
    p = t.ex.scene.person(person).position
    return math.hypot(p[0] - base.x, p[1] - base.y)


# -- must show -------------------------------------------------------------------------------------


def test_wait_5_s_then_move_starts_moving_5_s_after_the_command_starts() -> None:
    t = scripted()
    handle = t.submit("wait 5 seconds and then go to the kitchen")
    start_pose = t.ex.robot.base_state().pose
    moved_at = None
    while moved_at is None:
        tick_time = t.ex.clock.now()
        t.tick()
        base = t.ex.robot.base_state()
        if abs(base.v) > 1e-9 or abs(base.w) > 1e-9:
            moved_at = tick_time
        else:
            assert base.pose == pytest.approx(start_pose, abs=1e-12)
        assert t.ex.clock.now() < 10.0, "the robot never moved"
    assert handle.started_at is not None
    assert moved_at - handle.started_at == pytest.approx(5.0, abs=t.ex.dt + 1e-9)
    t.run(timeout=60.0)
    assert handle.status == "succeeded"
    assert t.ex.scene.room_at(*t.ex.robot.base_state().pose[:2]) == "kitchen"


def test_follow_for_30_s_succeeds_30_s_after_following_starts_and_brakes_to_rest() -> None:
    # Alice walks slowly from the sofa down the living room (31 s of walking).
    scene = walking("alice", ALICE_WALK, speed=0.1)
    t = scripted(scene)
    handle = t.submit("follow alice for 30 seconds")
    t.run(timeout=60.0)
    assert handle.status == "succeeded", handle.messages
    following = [
        tick for tick, name, status in t.transitions if name == "Follow alice" and status == "RUNNING"
    ]
    started = (following[0] - 1) * t.ex.dt  # the tick it first ran began at this time
    assert handle.ended_at is not None
    assert handle.ended_at - started == pytest.approx(30.0, abs=t.ex.dt + 1e-9)
    assert speed(t) > 0.01  # still moving when the time was up: the brake takes it from here
    t.tick_until(lambda: t.ex.at_rest(), timeout=3.0)
    assert t.ex.idle
    assert t.ex.robot.violations == []  # type: ignore[attr-defined]


def test_a_bounded_follow_with_a_step_after_it_comes_to_rest_first() -> None:
    scene = walking("alice", ALICE_WALK, speed=0.1)
    t = scripted(scene)
    handle = t.submit("follow alice for 30 seconds and then say done")
    t.tick_until(lambda: "said: done" in handle.messages, timeout=60.0)
    assert t.ex.at_rest()  # braked to rest before the next step started
    t.run(timeout=10.0)
    assert handle.status == "succeeded"
    assert t.ex.robot.violations == []  # type: ignore[attr-defined]


def test_wait_until_alice_arrives_succeeds_within_1_s_of_her_arrival() -> None:
    # Robot at (1.8, 1.0); alice sets off from the sofa towards it after 12 s.
    scene = walking("alice", [[3.5, 3.6], [2.6, 1.6]], speed=0.5, start_after=12.0)
    t = scripted(scene)
    handle = t.submit("wait here until alice arrives")
    arrived = None
    while not handle.done:
        t.tick()
        if arrived is None and distance_to_robot(t, "alice") <= ARRIVAL_RADIUS:
            arrived = t.ex.clock.now()  # she is within the radius from this time on
        assert t.ex.clock.now() < 60.0
    assert handle.status == "succeeded", handle.messages
    assert arrived is not None and arrived > 12.0
    assert handle.ended_at is not None
    assert 0.0 <= handle.ended_at - arrived <= 1.0


def test_wait_until_alice_arrives_with_nobody_coming_fails_at_the_timeout() -> None:
    t = scripted()
    handle = t.submit("wait here until alice arrives")
    t.run(timeout=200.0)
    assert handle.status == "failed"
    assert handle.message == "gave up after 120 s: alice did not arrive"
    assert handle.started_at is not None and handle.ended_at is not None
    assert handle.ended_at - handle.started_at == pytest.approx(120.0, abs=t.ex.dt + 1e-9)


def test_back_and_forth_three_times_is_six_arrivals_in_order() -> None:
    t = scripted()
    handle = t.submit("go back and forth between the kitchen and the living room three times")
    drives = ("Drive to kitchen", "Drive to living_room")
    last = dict.fromkeys(drives, "INVALID")
    arrivals: list[tuple[str, str | None, float]] = []
    while not handle.done:
        t.tick()
        for name in drives:
            status = t.status(name) if not handle.done else "SUCCESS"
            if status == "SUCCESS" and last[name] != "SUCCESS":
                base = t.ex.robot.base_state()
                goal = t.ex.scene.place(name.removeprefix("Drive to ")).pose
                arrivals.append(
                    (name, t.ex.scene.room_at(base.x, base.y), math.dist(base.pose[:2], goal[:2]))
                )
            last[name] = status
        assert t.ex.clock.now() < 200.0
    assert handle.status == "succeeded", handle.messages
    assert [(name, room) for name, room, _ in arrivals] == [
        ("Drive to kitchen", "kitchen"),
        ("Drive to living_room", "living_room"),
    ] * 3
    assert all(off < 0.05 for _, _, off in arrivals)


@pytest.mark.parametrize(
    ("command", "node", "ticks"),
    [
        ("wait 10 seconds", "Wait 10 s", 300),
        ("follow alice for 30 seconds", "For 30 s", 800),
        ("go back and forth between the kitchen and the living room three times", "Repeat 3 times", 1500),
    ],
)
def test_stop_ends_a_wait_a_bounded_follow_and_a_repeat_in_the_next_tick(
    command: str, node: str, ticks: int
) -> None:
    scene = walking("alice", ALICE_WALK, speed=0.1)
    t = scripted(scene)
    handle = t.submit(command)
    t.tick(ticks)
    assert t.status(node) == "RUNNING"
    moving = speed(t) > 0.01
    bounded = t.node(node)
    t.stop()
    t.tick()
    assert bounded.status == py_trees.common.Status.INVALID
    assert t.status("Brake to rest") in ("RUNNING", "SUCCESS")
    if not moving:
        assert handle.status == "stopped"  # at rest already: stopped in that very tick
    t.tick_until(lambda: handle.done, timeout=5.0)
    assert handle.status == "stopped"
    t.tick_until(lambda: t.ex.idle, timeout=5.0)
    assert t.ex.robot.violations == []  # type: ignore[attr-defined]


def test_pause_freezes_a_wait_and_resume_continues_it() -> None:
    t = scripted()
    handle = t.submit("wait 10 seconds")
    t.tick(300)  # 3 s of waiting
    t.submit("pause")
    t.tick(500)  # 5 s paused
    wait = t.node("Wait 10 s")
    assert isinstance(wait, Wait)
    assert wait.status == py_trees.common.Status.RUNNING
    assert wait.timer.elapsed == pytest.approx(3.0, abs=t.ex.dt + 1e-9)
    assert handle.status == "paused"
    t.submit("resume")
    t.tick_until(lambda: handle.done, timeout=20.0)
    assert handle.status == "succeeded"
    assert handle.started_at is not None and handle.ended_at is not None
    assert handle.ended_at - handle.started_at == pytest.approx(15.0, abs=2 * t.ex.dt + 1e-9)


def test_pause_freezes_the_timeout_of_a_wait_until() -> None:
    t = scripted()
    handle = t.submit("wait here until alice arrives")
    t.tick(1000)
    t.submit("pause")
    t.tick(3000)  # paused for 30 s
    give_up, wait = t.node("Give up after 120 s"), t.node("Wait here")
    assert give_up.timer.elapsed == pytest.approx(10.0, abs=t.ex.dt + 1e-9)  # type: ignore[attr-defined]
    assert wait.timer.elapsed == pytest.approx(10.0, abs=t.ex.dt + 1e-9)  # type: ignore[attr-defined]
    assert "(paused)" in wait.feedback_message
    t.submit("resume")
    t.tick_until(lambda: handle.done, timeout=200.0)
    assert handle.status == "failed"
    assert handle.started_at is not None and handle.ended_at is not None
    assert handle.ended_at - handle.started_at == pytest.approx(150.0, abs=2 * t.ex.dt + 1e-9)


# -- dumps -------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("command", "names", "params"),
    [
        (
            "wait 5 seconds and then go to the kitchen",
            ["Wait 5 s", "Drive to kitchen"],
            {"Wait 5 s": {"duration": 5.0}},
        ),
        (
            "wait here until alice arrives",
            ["Until alice arrives", "Give up after 120 s", "Wait here"],
            {
                "Until alice arrives": {
                    "event": "arrive",
                    "person": "alice",
                    "item": "",
                    "place": "",
                    "settle": False,
                },
                "Give up after 120 s": {"duration": 120.0, "reason": "alice did not arrive"},
                "Wait here": {"duration": 0.0},
            },
        ),
        (
            "follow alice for 30 seconds",
            ["For 30 s", "Follow alice"],
            {"For 30 s": {"duration": 30.0, "settle": False}},
        ),
        (
            "go back and forth between the kitchen and the living room three times",
            ["Repeat 3 times", "Each time", "Drive to kitchen", "Drive to living_room"],
            {},
        ),
        (
            "keep looking for the book until you see it",
            ["Until I see book", "Give up after 120 s", "Repeat until I see book", "Try again"],
            {
                "Until I see book": {
                    "event": "see",
                    "person": "",
                    "item": "book",
                    "place": "",
                    "settle": False,
                }
            },
        ),
        (
            "when bob comes to the kitchen, tell him hello",
            ["Until bob arrives at kitchen", "Wait here", "Say 'hello'"],
            {"Give up after 120 s": {"duration": 120.0, "reason": "bob did not arrive in kitchen"}},
        ),
    ],
)
def test_dumps_show_the_new_nodes_with_their_parameters_and_the_xml_round_trips(
    command: str, names: list[str], params: dict[str, dict[str, Any]]
) -> None:
    t = scripted()
    t.submit(command)
    t.tick()
    root = t.ex.tree.root
    text = render(root, "unicode", show_status=False)
    ascii_text = render(root, "ascii", show_status=False)
    for name in names:
        assert name in text and name in ascii_text
    nodes = {n["name"]: n for n in snapshot(root)["nodes"]}
    for name, expected in params.items():
        assert nodes[name]["params"] == expected
    dot = render(root, "dot")
    assert isinstance(dot, str)
    for name in names:
        assert name in dot
    xml = to_btcpp_xml(root)
    assert isinstance(xml, str)
    rebuilt = from_btcpp_xml(xml, node_registry(t.ex.ctx))
    assert same_shape(root, rebuilt) == []


def test_xml_writes_the_time_nodes_as_btcpp_nodes_with_attributes() -> None:
    t = scripted()
    t.submit("go back and forth between the kitchen and the living room three times")
    t.tick()
    xml = to_btcpp_xml(t.ex.tree.root)
    assert '<Repeat name="Repeat 3 times" num_cycles="3">' in xml
    t = scripted()
    t.submit("wait here until alice arrives")
    t.tick()
    xml = to_btcpp_xml(t.ex.tree.root)
    assert (
        '<Until name="Until alice arrives" event="arrive" person="alice" item="" place="" settle="false">'
        in xml
    )
    assert '<GiveUpAfter name="Give up after 120 s" duration="120.0" reason="alice did not arrive">' in xml
    assert '<Wait name="Wait here" duration="0.0" />' in xml
    assert '<Decorator ID="Until">' in xml


@pytest.mark.skipif(shutil.which("dot") is None, reason="Graphviz 'dot' is not installed")
def test_svg_dump_of_a_repeat() -> None:
    t = scripted()
    t.submit("go back and forth between the kitchen and the living room three times")
    t.tick()
    svg = render(t.ex.root.task, "svg")
    assert isinstance(svg, str) and "Repeat 3 times" in svg


def test_rebuilt_wait_ticks_like_the_original() -> None:
    t = scripted()
    t.submit("wait 5 seconds and then go to the kitchen")
    t.tick()
    rebuilt = from_btcpp_xml(to_btcpp_xml(t.ex.root.task), node_registry(t.ex.ctx))
    wait = next(n for n in rebuilt.iterate() if isinstance(n, Wait))
    assert wait.duration == 5.0


# -- the pieces ------------------------------------------------------------------------------------


def test_conditions_read_the_live_world() -> None:
    t = TreeTest()
    ctx = t.ex.ctx
    scene = t.ex.scene
    near = PersonArrived("alice here?", ctx=ctx, person="alice")
    assert near.holds()[0] is False  # 3.1 m away
    assert "3.1 m away" in near.holds()[1]
    scene.person("alice").position = (2.6, 1.6)
    assert near.holds()[0] is True
    assert PersonLeft("alice gone?", ctx=ctx, person="alice").holds()[0] is False
    in_kitchen = PersonArrived("bob in kitchen?", ctx=ctx, person="bob", place="kitchen")
    assert in_kitchen.holds()[0] is False
    scene.person("bob").position = (5.0, 1.0)
    assert in_kitchen.holds()[0] is True
    assert PersonArrived("bob at table?", ctx=ctx, person="bob", place="kitchen_table").holds()[0] is True
    assert PersonArrived("bob at sofa?", ctx=ctx, person="bob", place="sofa").holds()[0] is False
    assert IsAt("cup on table?", ctx=ctx, item="red_cup", place="kitchen_table").holds()[0] is True
    assert IsAt("cup in kitchen?", ctx=ctx, item="red_cup", place="kitchen").holds()[0] is True
    assert IsAt("cup on counter?", ctx=ctx, item="red_cup", place="counter").holds()[0] is False
    assert IsAt("bob at the table?", ctx=ctx, item="bob", place="kitchen_table").holds()[0] is True
    assert RobotAt("in living room?", ctx=ctx, place="living_room").holds()[0] is True
    assert RobotAt("at the sofa?", ctx=ctx, place="sofa").holds()[0] is False
    assert InSight("see the book?", ctx=ctx, item="book").holds()[0] is False  # in the bedroom
    assert InSight("see the vase?", ctx=ctx, item="vase").holds() == (False, "I do not see vase")  # behind


def test_a_condition_the_world_cannot_check_is_a_compile_error() -> None:
    t = TreeTest()
    for until, problem in [
        ({"event": "arrive", "person": "zed"}, "needs a person"),
        ({"event": "arrive", "person": "alice", "place": "garage"}, "no place 'garage'"),
        ({"event": "at", "object": "red_cup"}, "needs a place"),
        ({"event": "dance", "person": "alice"}, "not a condition I can check"),
    ]:
        step = Step.from_dict({"action": "wait", "until": until, "timeout": 10.0})
        with pytest.raises(CompileError, match=problem):
            compile_steps([step], t.ex.ctx, name="cmd")


@pytest.mark.parametrize(
    ("step", "problem"),
    [
        ({"action": "wait"}, "wait needs a duration"),
        ({"action": "wait", "duration": 0.0}, "more than 0 s"),
        ({"action": "repeat", "times": 2}, "needs steps"),
        ({"action": "repeat", "steps": [{"action": "speak", "text": "hi"}]}, "number of times"),
        ({"action": "repeat", "times": 0, "steps": [{"action": "speak", "text": "hi"}]}, "at least once"),
        (
            {"action": "repeat", "times": 2, "steps": [{"action": "follow", "person": "zed"}]},
            "repeated step",
        ),
    ],
)
def test_steps_that_cannot_be_built_are_named(step: dict[str, Any], problem: str) -> None:
    t = TreeTest()
    with pytest.raises(CompileError, match=problem):
        compile_steps([Step.from_dict(step)], t.ex.ctx, name="cmd")


def test_repeated_steps_take_the_repeat_speed() -> None:
    t = scripted()
    t.submit("go to the kitchen slowly twice")
    t.tick()
    drive = t.node("Drive to kitchen")
    assert drive.speed == "slow"  # type: ignore[attr-defined]
    repeat = t.node("Repeat twice")
    t.run(timeout=120.0)
    assert t.handle.status == "succeeded"
    assert repeat.success == 2  # type: ignore[attr-defined]  # the second round ran (nowhere left to go)


def test_a_repeat_until_tries_again_after_a_failed_round() -> None:
    # The book is in the bedroom: the search finds it there (a round may fail before that).
    t = scripted()
    handle = t.submit("keep looking for the book until you see it")
    t.run(timeout=150.0)
    assert handle.status == "succeeded", handle.messages
    assert InSight("book?", ctx=t.ex.ctx, item="book").holds()[0]


def test_until_ends_a_drive_and_comes_to_rest_before_the_next_step() -> None:
    t = scripted()
    handle = t.submit("go to the kitchen until you are in the kitchen and then say here")
    t.tick_until(lambda: "said: here" in handle.messages, timeout=60.0)
    base = t.ex.robot.base_state()
    assert t.ex.scene.room_at(base.x, base.y) == "kitchen"
    assert math.dist(base.pose[:2], t.ex.scene.place("kitchen_table").pose[:2]) > 0.3  # cut short
    assert t.ex.at_rest()
    t.run(timeout=10.0)
    assert handle.status == "succeeded"
    assert t.ex.robot.violations == []  # type: ignore[attr-defined]


def test_a_bounded_search_says_what_it_found() -> None:
    t = scripted()
    handle = t.submit("look for the book for 10 seconds")
    t.run(timeout=30.0)
    assert handle.status == "succeeded"
    assert "said: I could not find the green book." in handle.messages  # the search stopped at 10 s
    assert handle.ended_at is not None and 10.0 <= handle.ended_at < 16.0


def test_a_bounded_follow_is_not_announced_as_endless() -> None:
    t = scripted()
    t.submit("follow alice for 30 seconds")
    queued = t.submit("wait 10 seconds")
    assert "runs until it is stopped" not in queued.message
