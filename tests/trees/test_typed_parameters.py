"""Cross-layer words are typed: a misspelt stage, mode or side is an error when the leaf is built."""

from __future__ import annotations

import pytest

from executive.runtime import Executive
from executive.speech import QuietSpeaker
from primitives.behaviours.motion import DriveTo, Reach


@pytest.fixture(scope="module")
def ctx():  # type: ignore[no-untyped-def]
    ex = Executive(speaker=QuietSpeaker())
    return ex.ctx


def test_a_misspelt_stage_is_an_error_not_a_default(ctx) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=r"'Reach red_cup': stage 'pregasp' is not one of pregrasp, grasp"):
        Reach("Reach red_cup", ctx=ctx, side="left", stage="pregasp", item="red_cup")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="side 'middle'"):
        Reach("Reach red_cup", ctx=ctx, side="middle", stage="grasp", item="red_cup")  # type: ignore[arg-type]


def test_a_misspelt_drive_mode_is_an_error(ctx) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match="mode 'nearby' is not one of at, near, grasp, place"):
        DriveTo("Drive", ctx=ctx, target="kitchen", mode="nearby")  # type: ignore[arg-type]
    assert DriveTo("Drive", ctx=ctx, target="kitchen", mode="near").mode == "near"


def test_people_follow_a_typed_escort_request_not_words_in_a_sentence() -> None:
    ex = Executive(speaker=QuietSpeaker())
    start = ex.scene.person("bob").position
    handle = ex.submit("tell bob follow me")  # words, not an escort: bob stays where he is
    ex.run_until_idle(timeout=60.0)
    assert handle.status == "succeeded"
    for _ in range(300):
        ex.tick()
    assert ex.scene.person("bob").position == start
    ex.robot.escort("bob", "follow_me")
    for _ in range(300):
        ex.tick()
    assert ex.scene.person("bob").position != start
    with pytest.raises(ValueError, match="escort 'follow' is not one of follow_me, arrived"):
        from primitives.behaviours.perception import Say

        Say("Ask", ctx=ex.ctx, text="hi", to="bob", escort="follow")  # type: ignore[arg-type]


def test_leaves_acquire_model_handles_in_setup_and_a_bad_name_is_a_compile_error(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from executive.compiler import CompileError, compile_steps
    from primitives.actions import Step

    ex = Executive(speaker=QuietSpeaker())
    leaf = Reach("Reach red_cup", ctx=ex.ctx, side="left", stage="grasp", item="red_cup")  # no lookup yet
    monkeypatch.delitem(ex.model.frames, "left_tcp")
    monkeypatch.delitem(ex.model.frames, "right_tcp")
    with pytest.raises(Exception, match="left_tcp") as raised:
        leaf.setup()
    assert not isinstance(raised.value, KeyError)
    with pytest.raises(CompileError, match=r"step 1 \(grasp red_cup\).*frame.*tcp"):
        compile_steps([Step(action="grasp", object="red_cup")], ex.ctx, name="cmd-1: pick up the red cup")


def test_the_operator_in_the_way_is_you() -> None:
    ex = Executive(speaker=QuietSpeaker())
    handle = ex.submit("move backward 1 m")  # the operator stands behind the robot at the start
    ex.run_until_idle(timeout=60.0)
    notes = [m for m in handle.messages if "in the way" in m]
    assert notes and all("you are in the way" in m for m in notes), handle.messages
    assert ex.scene.spoken_name("alice") == "Alice"


def test_what_leaves_publish_is_recorded_and_safety_verdicts_are_a_closed_set() -> None:
    from typing import get_args

    from executive.recording import RECORDED_TOPICS
    from primitives.actions import GUARD_VERDICTS, EventTopic

    assert set(get_args(EventTopic)) <= set(RECORDED_TOPICS)
    assert RECORDED_TOPICS["/safety/event"]["properties"]["verdict"]["enum"] == list(GUARD_VERDICTS)
    ex = Executive(speaker=QuietSpeaker())
    verdicts: list[str] = []
    ex.on_event(
        lambda topic, message, _t: verdicts.append(message["verdict"]) if topic == "/safety/event" else None
    )
    ex.submit("move backward 1 m")
    ex.run_until_idle(timeout=60.0)
    assert verdicts and set(verdicts) <= set(GUARD_VERDICTS)
