"""Identify steps that answer questions (``query``) from what the camera saw, and say the answer.

Steps are given as the parser gives them, so these tests hold whatever words a command uses.
What is said is read back from the ``/speech`` events; everything runs on the simulated clock.
"""

from __future__ import annotations

from typing import Any

import pytest
from test_people_attributes import people_scene, run_steps

from executive.testing import TreeTest
from primitives.actions import Step
from primitives.world import Scene


def speech(t: TreeTest) -> list[dict[str, Any]]:
    """Every ``/speech`` message from now on (the list fills as the executive ticks)."""
    out: list[dict[str, Any]] = []
    t.ex.on_event(lambda topic, message, _now: out.append(dict(message)) if topic == "/speech" else None)
    return out


def ask(
    scene: Scene | str, timeout: float = 300.0, vision: list[dict[str, Any]] | None = None, **fields: Any
) -> tuple[TreeTest, str, list[dict[str, Any]]]:
    """Run one identify step that reports; return the test, the command's status and the speech."""
    t = TreeTest(scene=scene, vision=vision)
    spoken = speech(t)
    status = run_steps(t, Step(action="identify", report=True, **fields), timeout=timeout)
    return t, status, spoken


def test_the_name_of_someone_out_of_view_is_asked_after_finding_them() -> None:
    t, status, spoken = ask(people_scene(), person="bob", query="name")
    assert status == "succeeded", t.handle.messages
    assert [m["text"] for m in spoken] == ["Their name is Bob."]
    looked = [name for _, name, s in t.transitions if s == "SUCCESS" and name.startswith("Go to ")]
    assert looked and looked[-1] == "Go to bedroom to look"  # he is in the bedroom: searched first
    assert t.ex.scene.room_at(*t.ex.robot.base_state().pose[:2]) == "bedroom"


def test_someone_whose_name_the_robot_does_not_know() -> None:
    t, status, spoken = ask(people_scene(), person="visitor", query="name")
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == "I don't know their name."


def test_the_full_name_is_said() -> None:
    t, status, spoken = ask("office", person="sam_lee", query="name")
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == "Their name is Sam Lee."


@pytest.mark.parametrize(
    ("person", "query", "answer"),
    [
        ("carol", "pose", "Carol is sitting."),
        ("bob", "pose", "Bob is lying down."),
        ("visitor", "pose", "The person is standing."),
        ("carol", "gesture", "Carol is waving."),
        ("visitor", "gesture", "The person is raising their left arm."),
        ("alice", "gesture", "Alice is not making any gesture."),
    ],
)
def test_pose_and_gesture_questions(person: str, query: str, answer: str) -> None:
    t, status, spoken = ask(people_scene(), person=person, query=query)
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == answer


def test_the_pose_is_what_the_camera_sees_now_not_what_the_scene_file_said() -> None:
    scene = people_scene(carol={"path": [[1.0, 2.6], [3.0, 2.6]], "speed": 0.4})  # walking: standing
    t, status, spoken = ask(scene, person="carol", query="pose")
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == "Carol is standing."


def test_a_question_about_a_person_of_a_description() -> None:
    t, status, spoken = ask(people_scene(), type="person", clothes="blue tshirt", query="gesture")
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == "The person is raising their left arm."


def test_a_question_about_someone_never_seen_fails() -> None:
    vision = [{"label": "cup", "confidence": 0.9, "id": "red_cup"}]  # the camera shows only a cup
    t, status, spoken = ask(people_scene(), vision=vision, person="bob", query="name")
    assert status == "failed"
    assert spoken[-1]["text"] == "I could not find Bob."
    assert "could not find bob" in t.handle.message


def test_listing_what_is_on_a_table() -> None:
    t, status, spoken = ask("home", type="object", area="kitchen_table", query="list")
    assert status == "succeeded", t.handle.messages
    text = spoken[-1]["text"]
    assert text.startswith("On the table I see ") and text.endswith(".")
    items = text.removeprefix("On the table I see ").removesuffix(".").replace(" and ", ", ").split(", ")
    assert sorted(items) == ["a green bottle", "a red cup", "a white bowl"]
    assert not any(name.startswith("Turn to look") for _, name, _s in t.transitions)  # a head scan did


def test_listing_says_only_what_the_camera_sees() -> None:
    vision = [{"label": "cup", "confidence": 0.9, "id": "red_cup"}, {"label": "bowl", "id": "bowl"}]
    t, status, spoken = ask("home", vision=vision, type="object", area="kitchen_table", query="list")
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == "On the table I see a red cup and a white bowl."  # not the bottle


def test_listing_nothing_is_an_answer() -> None:
    t, status, spoken = ask("home", type="object", area="sofa", query="list")
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == "I see nothing on the sofa."


def test_listing_a_type_in_a_container() -> None:
    t, status, spoken = ask("home", type="cup", area="sink", query="list")
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == "I see no cups in the sink."


def test_two_of_a_kind_are_counted_in_a_list() -> None:
    scene = Scene.builtin("home")
    scene.obj("blue_cup").color = "red"
    scene.obj("blue_cup").position = (6.0, 2.7, 0.80)
    scene.obj("blue_cup").at = "kitchen_table"
    t, status, spoken = ask(scene, type="cup", area="kitchen_table", query="list")
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == "On the table I see two red cups."


@pytest.mark.parametrize(
    ("query", "answer"),
    [
        ("biggest", "The biggest object on the counter is the black kettle."),  # by volume
        ("smallest", "The smallest object on the counter is the knife."),
        ("thinnest", "The thinnest object on the counter is the knife."),  # 3 cm across
        ("heaviest", "The heaviest object on the counter is the black kettle."),
        ("lightest", "The lightest object on the counter is the knife."),
    ],
)
def test_superlatives_over_what_is_on_the_counter(query: str, answer: str) -> None:
    t, status, spoken = ask("home", type="object", area="counter", query=query)
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == answer


def test_a_superlative_by_size_is_not_one_by_mass() -> None:
    scene = Scene.builtin("home")
    scene.obj("small_bowl").mass = 2.0  # a small bowl of stone: the heaviest, not the biggest
    _, _, spoken = ask(scene, type="object", area="counter", query="heaviest")
    assert spoken[-1]["text"] == "The heaviest object on the counter is the white bowl."
    _, _, spoken = ask(scene, type="object", area="counter", query="biggest")
    assert spoken[-1]["text"] == "The biggest object on the counter is the black kettle."


def test_a_superlative_of_a_type_with_one_seen() -> None:
    t, status, spoken = ask("home", type="vase", area="shelf", query="biggest")
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == "The only vase on the shelf is the vase."


def test_a_superlative_tie_names_both() -> None:
    t, status, spoken = ask("home", type="cup", area="kitchen", query="heaviest", timeout=400)
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == "The heaviest cups in the kitchen are the red cup and the blue cup."


def test_a_superlative_with_nothing_there() -> None:
    t, status, spoken = ask("home", type="cup", area="shelf", query="lightest")
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == "I see no cups on the shelf."


def test_an_answer_goes_to_whom_the_step_says() -> None:
    t, status, spoken = ask(people_scene(), person="carol", query="pose", to="alice")
    assert status == "succeeded", t.handle.messages
    assert spoken[-1] == {"text": "Carol is sitting.", "to": "alice"}


def test_a_count_in_an_area_names_the_area() -> None:
    t, status, spoken = ask("home", type="cup", area="counter", count=True)
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == "I see 1 cup on the counter: the blue cup on the counter."


def with_drinks_on_the_table() -> Scene:
    data = Scene.builtin("home").to_dict()
    data["objects"] += [
        {"id": "cola", "type": "can", "names": ["can", "cola"], "color": "red", "at": "kitchen_table",
         "relation": "on", "position": [5.9, 2.75, 0.81], "size": [0.066, 0.066, 0.12], "mass": 0.35},
        {"id": "juice", "type": "carton", "names": ["carton", "juice"], "color": "orange",
         "at": "kitchen_table", "relation": "on", "position": [6.2, 2.75, 0.85],
         "size": [0.07, 0.07, 0.2], "mass": 1.05},
    ]  # fmt: skip
    return Scene.from_dict(data)


@pytest.mark.parametrize(
    ("query", "answer"),
    [
        ("heaviest", "The heaviest drink on the table is the orange carton."),  # 1.05 kg
        ("lightest", "The lightest drink on the table is the red can."),  # 0.35 kg
        ("biggest", "The biggest drink on the table is the green bottle."),  # 1.18 l
        ("thinnest", "The thinnest drink on the table is the red can."),  # 6.6 cm across
    ],
)
def test_a_category_word_picks_among_the_objects_of_that_kind(query: str, answer: str) -> None:
    t, status, spoken = ask(with_drinks_on_the_table(), type="drink", area="kitchen_table", query=query)
    assert status == "succeeded", t.handle.messages
    assert spoken[-1]["text"] == answer  # the cup and the bowl are no drinks


def test_a_list_of_a_category() -> None:
    t, status, spoken = ask(with_drinks_on_the_table(), type="drink", area="kitchen_table", query="list")
    assert status == "succeeded", t.handle.messages
    text = spoken[-1]["text"]
    items = text.removeprefix("On the table I see ").removesuffix(".").replace(" and ", ", ").split(", ")
    assert sorted(items) == ["a green bottle", "a red can", "an orange carton"]


def test_a_question_in_words_is_answered_from_the_camera() -> None:
    t = TreeTest("what is the heaviest drink on the table", scene=with_drinks_on_the_table())
    assert t.run(300).status == "succeeded", t.handle.messages
    assert t.speaker.said[-1][0] == "The heaviest drink on the table is the orange carton."


def test_the_answer_is_a_status_message_of_the_command() -> None:
    t, status, _ = ask(people_scene(), person="carol", query="pose")
    assert status == "succeeded"
    assert "said: Carol is sitting." in t.handle.messages
