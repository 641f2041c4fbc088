"""Every way of saying stop stops: whatever else the sentence says, the next tick brakes.

A stop shouted with one more clause ("stop! don't hit alice") used to be refused as a whole, and
the running drive went on. These tests say each phrasing in the middle of a drive and check the
robot: the STOP branch runs in the very next tick, the drive ends ``stopped``, the base is at
rest. Phrasings that must *not* stop (negated, quoted, to be said to someone) leave it driving.
"""

from __future__ import annotations

import io
import textwrap
from pathlib import Path

import numpy as np
import pytest

from executive.cli import main
from executive.language import CommandParser
from executive.repl import Repl, ReplOptions
from executive.testing import TreeTest
from primitives.world import Scene

STOPS = [
    # one word, and the usual formulas
    "stop", "Stop!", "STOP", "halt!", "freeze", "abort", "whoa", "e-stop", "emergency stop",
    "stop it", "stop now", "stop moving", "stop the robot", "stand still", "hold still", "stay put",
    "don't move", "please stop", "robot, stop!", "can you stop?", "I said stop", "I told you to stop",
    "hold it!", "hold it right there",
    # a stop with one more clause (the phrasings that were refused as a whole)
    "stop! don't hit alice", "stop, don't run", "STOP! You're about to run over alice",
    "stop it, you'll break the vase", "emergency stop, don't crash", "stop, you'll hit the table",
    "stop! the vase!", "halt, there's a person", "freeze, alice is right there",
    "stop stop stop you are going to crash", "stop, throw nothing", "stop and kick the door",
    "Stop! Don't push Bob!", "stop right now, the floor is wet", "whoa, careful, alice is there",
    "stop, I changed my mind about the kitchen", "stop, that's the wrong way",
    "stop. put the knife down", "please stop, you're scaring the cat", "stop, smash nothing",
    "halt immediately, intruder alert", "abort, abort!", "freeze!! the cat is under you",
    # with words the parser does not know
    "stop, zorblax the flibber", "STOP!!! asdfgh", "stop you stupid machine", "stop, ¿qué haces?",
    "halt, wibble wobble", "stop 🙅", "stop — now!!!", "stop, the grtzl is on fire",
    # hold words with more than themselves: a stop
    "wait! don't go there", "wait, that's alice", "hold on, alice is in the way",
    "hang on, you'll hit the sofa", "wait wait wait, not there",
    # in other cases and shapes
    "ＳＴＯＰ", "S T O P? no: stop", "stop!!!!!!!!!!", "oh no, stop", "no no no stop",
]  # fmt: skip

NOT_STOPS = [
    "say stop", "tell bob to stop", "say 'stop' to alice", "please tell alice to stop", "don't stop",
    "keep going, don't stop", "go to the kitchen without stopping",
]  # fmt: skip


def test_the_battery_is_large_enough() -> None:
    assert len(STOPS) >= 60
    assert len(set(STOPS)) == len(STOPS)


@pytest.mark.parametrize("text", STOPS)
def test_every_phrasing_parses_as_a_stop(text: str) -> None:
    result = CommandParser(Scene.builtin("home")).parse(text)
    assert result.status == "ok", result.reason
    assert [s.action for s in result.steps][:1] == ["stop"]


@pytest.mark.parametrize("text", NOT_STOPS)
def test_a_stop_word_that_is_not_said_to_the_robot_does_not_stop(text: str) -> None:
    result = CommandParser(Scene.builtin("home")).parse(text)
    assert "stop" not in [s.action for s in result.steps]


def test_the_rest_of_the_sentence_is_not_acted_on_and_the_answer_says_so() -> None:
    result = CommandParser(Scene.builtin("home")).parse("stop! then zorble the red cup")
    assert [s.action for s in result.steps] == ["stop"]
    assert result.ignored == "then zorble the red cup"
    assert result.to_dict()["ignored"] == "then zorble the red cup"
    t = TreeTest("go to the bedroom")
    t.tick(50)
    said = t.submit("stop and go to the kitchen")  # understood, but a stop does nothing else
    assert "not acted on" in said.message and "kitchen" in said.message
    t.tick_until(lambda: said.done)
    assert t.ex.idle


def _speed(t: TreeTest) -> float:
    base, joints = t.ex.robot.base_state(), t.ex.robot.joint_state()
    return max(abs(base.v), abs(base.w), float(np.max(np.abs(joints.v))))


@pytest.mark.parametrize("text", [*STOPS[::3], "stop! don't hit alice", "wait! don't go there"])
def test_said_mid_drive_it_brakes_in_the_next_tick(text: str) -> None:
    t = TreeTest("go to the bedroom")
    t.tick(150)
    assert _speed(t) > 0.05
    drive = t.handle
    said = t.submit(text)
    t.tick()
    assert t.status("Brake to rest") in ("RUNNING", "SUCCESS")
    assert t.status("Drive to bedroom") == "INVALID"
    t.tick_until(lambda: drive.done and said.done, timeout=10.0)
    assert drive.status == "stopped"
    assert said.status == "stopped"
    assert _speed(t) < 1e-6


@pytest.mark.parametrize("text", NOT_STOPS[:2])
def test_said_mid_drive_a_non_stop_leaves_the_drive_going(text: str) -> None:
    t = TreeTest("go to the bedroom")
    t.tick(150)
    t.submit(text)
    t.tick(20)
    assert t.status("Drive to bedroom") == "RUNNING"
    assert not t.ex.ctx.gate.stop_requested


def test_in_the_repl_a_stop_with_more_words_stops_the_drive() -> None:
    out = io.StringIO()
    repl = Repl(ReplOptions(realtime=False), out=out)
    repl.ticker.start()
    try:
        drive = repl.submit("go to the bedroom")
        assert drive is not None
        assert repl.ticker.wait_until(lambda ex: ex.clock.now() > 1.0, 60.0)
        said = repl.submit("STOP! You're about to run over alice")
        assert said is not None
        assert repl.ticker.wait_until(lambda ex: drive.done and said.done, 60.0)
        assert drive.status == "stopped"
        assert "not acted on" in out.getvalue()
    finally:
        repl.shutdown()


def test_in_a_mission_a_stop_with_more_words_stops_the_drive(tmp_path: Path) -> None:
    mission = tmp_path / "shout.yaml"
    mission.write_text(
        textwrap.dedent(
            """\
            scene: home
            steps:
              - command: "go to the bedroom"
                expect: stopped
              - command: "stop, you'll hit the table"
                after: 1.0
                expect: stopped
              - command: "wait! don't go there"
                expect: stopped
            """
        ),
        encoding="utf-8",
    )
    assert main(["run", str(mission), "--quiet"]) == 0


def test_the_cheap_check_never_misses_a_stop_word() -> None:
    from executive.language import lexicon as lx
    from executive.language.pipeline import normalise
    from executive.language.stopcue import HOLD_CLASSES, STOP_CLASSES, may_hold_stop

    phrases = [k for k, v in lx.VERBS.items() if v in STOP_CLASSES | HOLD_CLASSES] + ["hold it"]
    for phrase in phrases:  # the battery above checks whole sentences end to end
        assert may_hold_stop(normalise(phrase)), phrase
        assert may_hold_stop(normalise(f"{phrase.upper()}! you will hit the table")), phrase
    assert not may_hold_stop("go to the kitchen and pick up the red cup")
