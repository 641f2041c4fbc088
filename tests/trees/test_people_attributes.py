"""People as the camera sees them: pose, gesture and clothes on each detection, and the identify
steps that filter on them; simulated walkers stand while they walk.

Steps are given as the parser gives them (scene ids and the new identify fields), so these tests
hold whatever words a command uses. Everything runs on the simulated clock.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from executive.cli import main
from executive.language.result import ParseResult
from executive.missions import MissionRunner, load_mission
from executive.testing import TreeTest
from primitives.actions import Step
from primitives.sensing import sight, wears
from primitives.world import Scene


def people_scene(robot: tuple[float, float, float] | None = None, **changes: dict[str, Any]) -> Scene:
    """The home with people sitting, waving and dressed, and one whose name the robot does not know."""
    data = Scene.builtin("home").to_dict()
    people: dict[str, dict[str, Any]] = {
        "alice": {
            "id": "alice",
            "names": ["alice"],
            "position": [3.3, 3.5],
            "pose": "sitting",
            "clothes": [{"color": "blue", "garment": "jacket"}, {"color": "white", "garment": "T-Shirt"}],
        },
        "carol": {
            "id": "carol",
            "names": ["carol"],
            "position": [1.0, 3.4],
            "pose": "sitting",
            "gesture": "waving",
            "clothes": [{"color": "red", "garment": "sweater"}],
        },
        "visitor": {
            "id": "visitor",
            "names": [],
            "position": [5.5, 3.3],
            "gesture": "raising_left_arm",
            "clothes": [{"color": "blue", "garment": "tshirt"}],
        },
        "bob": {"id": "bob", "names": ["bob"], "position": [3.4, 7.4], "pose": "lying"},
    }
    for person, change in changes.items():
        people[person].update(change)
    data["people"] = list(people.values())
    if robot is not None:
        data["robot"] = {"pose": list(robot)}
    return Scene.from_dict(data)


class Steps:
    """Stands in for the parser: every command means the given steps."""

    def __init__(self, *steps: Step) -> None:
        self.steps = list(steps)

    def parse(self, text: str) -> ParseResult:
        return ParseResult(text=text, status="ok", steps=self.steps)


def run_steps(t: TreeTest, *steps: Step, timeout: float = 300.0) -> str:
    """Run the steps as one command; return its final status."""
    t.ex.parser = Steps(*steps)  # type: ignore[assignment]
    t.submit(" then ".join(s.describe() for s in steps))
    return t.run(timeout).status


def said(t: TreeTest) -> list[str]:
    return [text for text, _ in t.speaker.said]


def test_the_camera_reports_pose_gesture_and_clothes_of_whom_it_sees() -> None:
    t = TreeTest(scene=people_scene(robot=(2.0, 1.2, 1.5708)))  # facing the sofa
    t.tick()
    carol = sight(t.ex.ctx, "carol")
    assert carol is not None
    assert (carol.label, carol.pose, carol.gesture, carol.name) == ("person", "sitting", "waving", "Carol")
    assert carol.clothes == (("red", "sweater"),)
    alice = sight(t.ex.ctx, "alice")
    assert alice is not None and alice.gesture is None
    assert alice.clothes == (("blue", "jacket"), ("white", "t-shirt"))
    assert sight(t.ex.ctx, "visitor") is None  # in the kitchen, behind the wall
    assert sight(t.ex.ctx, "bob") is None


def test_someone_the_robot_does_not_know_is_seen_without_a_name() -> None:
    t = TreeTest(scene=people_scene(robot=(5.0, 2.0, 1.5708)))  # in the kitchen, facing the visitor
    t.tick()
    visitor = sight(t.ex.ctx, "visitor")
    assert visitor is not None
    assert visitor.name is None
    assert (visitor.pose, visitor.gesture, visitor.clothes) == (
        "standing",
        "raising_left_arm",
        (("blue", "t-shirt"),),
    )


@pytest.mark.parametrize(
    ("wanted", "expected"),
    [
        ("blue jacket", True),
        ("jacket", True),
        ("blue", True),
        ("white t-shirt", True),
        ("white t shirt", True),
        ("white tshirt", True),
        ("T-Shirt", True),
        ("a jacket", True),
        ("red jacket", False),
        ("white jacket", False),
        ("red", False),
        ("sweater", False),
    ],
)
def test_clothes_match_as_people_describe_them(wanted: str, expected: bool) -> None:
    assert wears((("blue", "jacket"), ("white", "t-shirt")), wanted) is expected


def test_a_search_with_a_gesture_keeps_only_the_person_making_it() -> None:
    t = TreeTest(scene=people_scene())
    status = run_steps(t, Step(action="identify", type="person", gesture="waving", report=True))
    assert status == "succeeded", t.handle.messages
    assert t.ex.ctx.memory.found == ["carol"]  # alice, sitting by the sofa too, is not waving
    assert said(t)[-1] == "Carol is in the living room."


def test_a_search_by_clothes_goes_on_to_the_room_where_they_are() -> None:
    t = TreeTest(scene=people_scene())
    status = run_steps(t, Step(action="identify", type="person", clothes="blue t shirt", report=True))
    assert status == "succeeded", t.handle.messages
    assert t.ex.ctx.memory.found == ["visitor"]  # alice's t-shirt is white
    assert any(name == "Go to kitchen to look" and s == "SUCCESS" for _, name, s in t.transitions)
    assert said(t)[-1] == "The person is in the kitchen."


def test_a_search_nobody_matches_fails_and_says_what_it_looked_for() -> None:
    t = TreeTest(scene=people_scene())
    status = run_steps(t, Step(action="identify", type="person", area="living_room", pose="lying"))
    assert status == "failed"
    assert "could not find person lying down" in t.handle.message
    assert said(t) == []  # not asked to report


@pytest.mark.parametrize(
    ("filters", "answer"),
    [
        ({"pose": "sitting"}, "There are 2 people sitting in the living room."),
        ({"clothes": "jacket"}, "There is 1 person wearing a jacket in the living room."),
        (
            {"pose": "sitting", "gesture": "waving"},
            "There is 1 person sitting and waving in the living room.",
        ),
        ({"gesture": "pointing_left"}, "There are no people pointing to their left in the living room."),
    ],
)
def test_counting_people_with_filters(filters: dict[str, str], answer: str) -> None:
    t = TreeTest(scene=people_scene())
    step = Step(action="identify", type="person", area="living_room", count=True, report=True, **filters)
    assert run_steps(t, step) == "succeeded", t.handle.messages
    assert said(t)[-1] == answer


def test_a_walker_stands_while_walking_and_sits_again_where_they_stop() -> None:
    scene = people_scene(carol={"path": [[1.0, 2.4]], "speed": 0.5, "start_after": 1.0})
    t = TreeTest(scene=scene)
    carol = t.ex.scene.person("carol")
    poses = []
    for _ in range(400):  # 4 s: sitting 1 s, walking 2 s, then there
        t.tick()
        poses.append(carol.pose)
    assert poses[50] == "sitting"
    assert poses[200] == "standing"
    assert poses[-1] == "sitting"
    assert carol.position == pytest.approx((1.0, 2.4))
    assert [p for i, p in enumerate(poses) if i == 0 or poses[i - 1] != p] == [
        "sitting",
        "standing",
        "sitting",
    ]


def test_a_person_asked_to_follow_gets_up() -> None:
    t = TreeTest(scene=people_scene())
    t.ex.robot.escort("carol", "follow_me")
    assert t.ex.scene.person("carol").pose == "standing"


def write_mission(tmp_path: Path, steps: str) -> Path:
    path = tmp_path / "mission.yaml"
    path.write_text(f"steps:\n{steps}", encoding="utf-8")
    return path


def test_a_mission_person_step_sets_pose_and_gesture(tmp_path: Path) -> None:
    path = write_mission(
        tmp_path,
        "  - person: {id: alice, pose: sitting, gesture: waving}\n"
        "  - person: {id: bob, path: [[3.4, 6.4]], speed: 0.5, pose: sitting}\n"
        "  - wait: 1.0\n",
    )
    runner = MissionRunner(load_mission(path), verbose=False)
    alice, bob = runner.ex.scene.person("alice"), runner.ex.scene.person("bob")
    assert (alice.pose, alice.gesture) == ("standing", None)
    report = runner.run()
    assert report.passed
    assert (alice.pose, alice.gesture) == ("sitting", "waving")  # at once: she has no path
    assert bob.pose == "standing"  # on his way
    runner.tick_until(lambda: False, runner.ex.clock.now() + 2.0)
    assert bob.pose == "sitting"  # there
    assert bob.position == pytest.approx((3.4, 6.4))


def test_a_mission_person_step_can_stop_a_gesture(tmp_path: Path) -> None:
    path = write_mission(tmp_path, "  - person: {id: alice, gesture: none}\n")
    runner = MissionRunner(load_mission(path), verbose=False)
    runner.ex.scene.person("alice").gesture = "waving"
    assert runner.run().passed
    assert runner.ex.scene.person("alice").gesture is None


@pytest.mark.parametrize(
    ("step", "field"),
    [
        ("{id: alice, pose: crouching}", "steps[0].person.pose"),
        ("{id: alice, gesture: clapping}", "steps[0].person.gesture"),
    ],
)
def test_a_mission_person_step_with_a_bad_pose_or_gesture_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], step: str, field: str
) -> None:
    path = write_mission(tmp_path, f"  - person: {step}\n")
    assert main(["run", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"{field}: " in err
    assert "is not one of" in err


def test_how_many_people_are_sitting_said_in_words() -> None:
    t = TreeTest("how many people are sitting in the living room", scene=people_scene())
    assert t.run(300).status == "succeeded", t.handle.messages
    assert said(t)[-1] == "There are 2 people sitting in the living room."
