"""CommandParser: the conversation, the live scene, questions and their answers; the API contract."""

from __future__ import annotations

from executive.language import STATUSES, CommandParser, ParseResult, parse
from primitives.actions import Step
from primitives.world import SceneObject
from tests.language.scenes import fresh_scene


def test_the_seed_demo_as_one_conversation() -> None:
    parser = CommandParser(fresh_scene("home"))
    vision = [
        {"label": "cup", "confidence": 0.89, "box": [100, 200, 150, 250]},
        {"label": "table", "confidence": 0.92, "box": [50, 300, 300, 400]},
        {"label": "person", "confidence": 0.95, "box": [200, 100, 250, 200]},
    ]
    parser.set_vision(vision)
    got = [parser.parse(t) for t in ("Go to the kitchen", "Pick up the red cup", "Place the cup on the table",
                                     "Say hello to everyone", "Stop moving", "Grab the knife quickly")]  # fmt: skip
    assert [r.status for r in got] == ["ok", "ok", "ok", "ok", "ok", "rejected"]
    assert [[s.to_dict() for s in r.steps] for r in got[:5]] == [
        [{"action": "move", "target": "kitchen"}],
        [{"action": "grasp", "object": "red_cup"}],
        [{"action": "place", "object": "red_cup", "target": "kitchen_table", "relation": "on"}],
        [{"action": "speak", "text": "hello"}],
        [{"action": "stop"}],
    ]
    assert got[5].rule == "no-grasp-sharp"


def test_to_dict_has_exactly_the_documented_keys() -> None:
    result = parse("pick up the red cup and put it on the table", fresh_scene("home"))
    assert result.to_dict() == {
        "text": "pick up the red cup and put it on the table",
        "status": "ok",
        "reason": None,
        "steps": [
            {"action": "grasp", "object": "red_cup"},
            {"action": "place", "object": "red_cup", "target": "kitchen_table", "relation": "on"},
        ],
        "candidates": None,
    }
    replaced = parse("go to the bedroom instead").to_dict()
    assert replaced["replace"] is True and "rule" not in replaced
    rejected = parse("grab the knife").to_dict()
    assert rejected["rule"] == "no-grasp-sharp" and "replace" not in rejected
    assert set(STATUSES) == {"ok", "clarify", "rejected", "unsupported"}


def test_parse_without_a_scene_uses_home_and_remembers_nothing() -> None:
    assert parse("go to the kitchen").steps == [Step(action="move", target="kitchen")]
    assert parse("pick up the red cup").status == "ok"
    assert parse("put it down").status == "unsupported"


def test_the_parser_reads_the_live_scene() -> None:
    scene = fresh_scene("home")
    parser = CommandParser(scene)
    assert parser.parse("pick up the red cup").ok
    cup = scene.obj("red_cup")
    cup.held_by, cup.at = "right", None  # the executive ran the grasp
    assert parser.parse("put it down").steps == [Step(action="place", object="red_cup")]
    cup.held_by, cup.at = None, "counter"  # ... and put it on the counter
    assert parser.parse("where is the cup on the table").status == "unsupported"  # none is left there
    assert CommandParser(scene).parse("pick up the cup on the counter").status == "clarify"  # both are


def test_new_names_are_recognised_on_the_next_parse() -> None:
    scene = fresh_scene("home")
    parser = CommandParser(scene)
    assert parser.parse("pick up the teapot").status == "unsupported"
    scene.objects["teapot"] = SceneObject(id="teapot", type="teapot", names=["teapot"], position=(5.9, 2.6, 0.8), at="kitchen_table")  # fmt: skip
    assert parser.parse("pick up the teapot").steps == [Step(action="grasp", object="teapot")]


def test_vision_breaks_a_tie_and_set_vision_replaces_it() -> None:
    parser = CommandParser(fresh_scene("home"))
    assert parser.parse("pick up the cup").status == "clarify"
    parser.set_vision([{"label": "cup", "id": "blue_cup", "confidence": 0.9}])
    assert parser.parse("pick up the cup").steps == [Step(action="grasp", object="blue_cup")]
    parser.set_vision([])
    parser.reset()
    assert parser.parse("pick up the cup").status == "clarify"


def test_clarify_then_answer() -> None:
    parser = CommandParser(fresh_scene("home"))
    asked = parser.parse("put the cup in the sink")
    assert asked.status == "clarify"
    assert (
        asked.reason
        == "Which cup do you mean: the red cup on the kitchen table or the blue cup on the counter?"
    )
    assert asked.candidates == {"the cup": ["red_cup", "blue_cup"]}
    assert parser.pending_question == asked.reason
    again = parser.parse("the green one")
    assert again.status == "clarify" and again.reason is not None and "green" in again.reason
    done = parser.parse("the one on the counter")
    assert done.status == "ok" and done.text == "put the cup in the sink"
    assert done.steps == [Step(action="place", object="blue_cup", target="sink", relation="in")]
    assert parser.pending_question is None
    assert parser.parse("now pick it up").steps == [Step(action="grasp", object="blue_cup")]


def test_an_answer_that_is_a_new_command_drops_the_question() -> None:
    parser = CommandParser(fresh_scene("home"))
    assert parser.parse("pick up the cup").status == "clarify"
    assert parser.parse("follow me").steps == [Step(action="follow", person="operator")]
    assert parser.pending_question is None
    assert parser.parse("the red one").status == "unsupported"


def test_two_questions_in_one_command_are_asked_one_after_the_other() -> None:
    parser = CommandParser(fresh_scene("office"))
    first = parser.parse("put the mug on the table")
    assert first.candidates == {"the mug": ["white_mug", "green_mug"]}
    second = parser.parse("the green one")
    assert second.status == "clarify" and second.candidates == {
        "the table": ["meeting_table", "coffee_table"]
    }
    done = parser.parse("the meeting table")
    assert done.steps == [Step(action="place", object="green_mug", target="meeting_table", relation="on")]


def test_an_answer_narrowing_but_not_deciding_asks_again() -> None:
    parser = CommandParser(fresh_scene("home"))
    assert parser.parse("pick up the red thing").candidates == {"the red thing": ["red_cup", "apple"]}
    assert parser.parse("the apple").steps == [Step(action="grasp", object="apple")]


def test_rejected_commands_still_count_as_mentioned() -> None:
    parser = CommandParser(fresh_scene("home"))
    assert parser.parse("pick up the knife").status == "rejected"
    assert parser.parse("where is it").steps == [Step(action="identify", object="knife", report=True)]


def test_results_round_trip_and_describe() -> None:
    result = parse("bring me the red cup")
    assert ParseResult.from_dict(result.to_dict()) == result
    assert result.describe().splitlines() == [
        "ok",
        "  1. grasp red_cup",
        "  2. place red_cup to operator speed=slow",
    ]
