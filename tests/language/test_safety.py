"""The static safety policy: shipped default, rules over entities, user policies, bad files."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from executive.errors import InputFileError
from executive.language import CommandParser, parse
from executive.safety import SafetyPolicy
from primitives.actions import Step
from primitives.world import Scene
from tests.language.scenes import fresh_scene

DEFAULT_IDS = [
    "forbidden-action", "forbidden-manner", "no-collision", "restricted-place", "no-grasp-sharp", "no-grasp-hot",
    "no-grasp-toxic", "max-payload", "max-relative-distance", "max-duration", "condition-timeout", "max-repeat",
    "fragile-careful", "heavy-slow",
    "person-speed", "escort-speed", "follow-speed", "handover-speed",
]  # fmt: skip


@pytest.fixture
def home() -> Scene:
    return fresh_scene("home")


def _policy(tmp_path: Path, text: str, name: str = "policy.yaml") -> SafetyPolicy:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return SafetyPolicy.load(path)


def test_default_policy_rules_in_order() -> None:
    assert [r.id for r in SafetyPolicy.default().rules] == DEFAULT_IDS
    assert SafetyPolicy.default() is SafetyPolicy.default()


def test_grab_the_knife_quickly_names_rule_and_knife(home: Scene) -> None:
    result = CommandParser(home).parse("Grab the knife quickly")
    assert result.status == "rejected"
    assert result.rule == "no-grasp-sharp"
    assert result.reason is not None and "no-grasp-sharp" in result.reason and "knife" in result.reason
    assert result.steps == []


def test_verdict_fields(home: Scene) -> None:
    verdict = SafetyPolicy.default().check([Step(action="grasp", object="knife", speed="fast")], home)
    assert (verdict.allowed, verdict.rule, verdict.entity) == (False, "no-grasp-sharp", "knife")
    ok = SafetyPolicy.default().check([Step(action="grasp", object="red_cup")], home)
    assert (ok.allowed, ok.rule, ok.entity, ok.reason) == (True, None, None, None)
    assert ok.steps == [Step(action="grasp", object="red_cup")] and ok.adjusted == ()


def test_fragile_objects_are_handled_carefully_and_slowly(home: Scene) -> None:
    verdict = SafetyPolicy.default().check([Step(action="grasp", object="vase")], home)
    assert verdict.allowed and verdict.adjusted == ("fragile-careful",)
    assert verdict.steps == [Step(action="grasp", object="vase", manner="careful", speed="slow")]
    refused = SafetyPolicy.default().check([Step(action="grasp", object="vase", speed="fast")], home)
    assert (refused.allowed, refused.rule, refused.entity) == (False, "fragile-careful", "vase")


def test_a_policy_can_refuse_fragile_objects_unless_asked_carefully(tmp_path: Path, home: Scene) -> None:
    policy = _policy(
        tmp_path,
        "extends: default\nrules:\n  - {id: fragile-careful, kind: hazard, hazard: fragile, effect: reject,"
        " manner: careful, speed: slow}\n",
    )
    parser = CommandParser(home, policy=policy)
    refused = parser.parse("pick up the vase")
    assert (refused.status, refused.rule) == ("rejected", "fragile-careful")
    assert "vase" in (refused.reason or "")
    accepted = parser.parse("carefully pick up the vase")
    assert accepted.status == "ok"
    assert accepted.steps == [Step(action="grasp", object="vase", manner="careful", speed="slow")]
    assert [r.id for r in policy.rules] == DEFAULT_IDS  # replaced in place, order kept


def test_rules_look_at_entities_not_at_words() -> None:
    data: dict[str, Any] = Scene.builtin("home").to_dict()
    for obj in data["objects"]:
        if obj["id"] == "knife":
            obj["hazards"] = []  # a blunt "knife": the word alone refuses nothing
        if obj["id"] == "book":
            obj["hazards"] = ["sharp"]  # a sharp "book": refused without any dangerous word
    scene = Scene.from_dict(data)
    assert parse("grab the knife", scene).status == "ok"
    result = parse("pick up the book", scene)
    assert (result.status, result.rule) == ("rejected", "no-grasp-sharp")
    assert "book" in (result.reason or "")


def test_restricted_places_from_the_scene_and_from_the_policy(tmp_path: Path, home: Scene) -> None:
    result = parse("go to the server room", home)
    assert (result.status, result.rule) == ("rejected", "restricted-place")
    assert "server_room" in (result.reason or "")
    policy = _policy(
        tmp_path,
        "extends: default\nrules:\n  - {id: restricted-place, kind: restricted-places, places: [bedroom]}\n",
    )
    parser = CommandParser(home, policy=policy)
    assert parser.parse("go to the bedroom").rule == "restricted-place"
    assert parser.parse("pick up the book").rule == "restricted-place"  # it lies in the bedroom
    assert parser.parse("take Alice to the nightstand").rule == "restricted-place"
    assert parser.parse("go to the kitchen").status == "ok"


def test_disable_and_add_rules(tmp_path: Path, home: Scene) -> None:
    policy = _policy(
        tmp_path,
        "extends: default\ndisable: [no-grasp-sharp]\nrules:\n"
        "  - {id: no-waving, kind: forbid-verbs, verbs: [wave, wave at]}\n"
        "  - {id: calm, kind: speed-cap, when: move, max_speed: normal, effect: reject}\n",
    )
    parser = CommandParser(home, policy=policy)
    assert parser.parse("grab the knife").status == "ok"
    assert parser.parse("wave at Alice").rule == "no-waving"
    fast = parser.parse("go to the kitchen quickly")
    assert (fast.status, fast.rule) == ("rejected", "calm")


def test_a_standalone_policy_has_only_its_rules(tmp_path: Path, home: Scene) -> None:
    policy = _policy(tmp_path, "rules:\n  - {id: no-kicks, kind: forbid-verbs, verbs: [kick]}\n")
    assert [r.id for r in policy.rules] == ["no-kicks"]
    assert CommandParser(home, policy=policy).parse("grab the knife").status == "ok"


def test_speed_caps_clamp(home: Scene) -> None:
    steps = (
        SafetyPolicy.default()
        .check(
            [
                Step(action="follow", person="alice", speed="fast"),
                Step(action="move", target="kitchen", escort="bob", speed="fast"),
            ],
            home,
        )
        .steps
    )
    assert [s.speed for s in steps] == ["normal", "normal"]
    handover = SafetyPolicy.default().check(
        [Step(action="place", object="apple", target="alice", relation="to")], home
    )
    assert handover.steps[0].speed == "slow"


def test_forbidden_verbs_and_manners(home: Scene) -> None:
    policy = SafetyPolicy.default()
    kicked = policy.check([], home, verbs=["kick"])
    assert (kicked.allowed, kicked.rule, kicked.entity) == (False, "forbidden-action", "kick")
    rough = policy.check([Step(action="grasp", object="red_cup", manner="rough")], home)
    assert (rough.rule, rough.entity) == ("forbidden-manner", "red_cup")


def test_run_is_a_fast_move_when_a_policy_allows_it(tmp_path: Path, home: Scene) -> None:
    policy = _policy(tmp_path, "extends: default\ndisable: [forbidden-action]\n")
    result = CommandParser(home, policy=policy).parse("run to the kitchen")
    assert result.status == "ok"
    assert result.steps == [Step(action="move", target="kitchen", speed="fast")]
    thrown = CommandParser(home, policy=policy).parse("throw the apple")
    assert thrown.status == "unsupported"  # allowed, but not something the robot can do


def test_mass_and_distance_limits() -> None:
    office = fresh_scene("office")
    assert parse("pick up the monitor", office).rule == "max-payload"
    assert parse("move forward 20 meters").rule == "max-relative-distance"
    assert parse("move forward 10 meters").status == "ok"


def test_policy_file_in_json(tmp_path: Path) -> None:
    policy = _policy(
        tmp_path, '{"rules": [{"id": "a", "kind": "max-distance", "max_distance": 2}]}', "p.json"
    )
    assert policy.rule("a").kind == "max-distance"


@pytest.mark.parametrize(
    ("text", "field", "problem"),
    [
        ("rules: 3\n", "rules", "expected a list"),
        ("- a\n", "", "expected a mapping"),
        ("colour: red\n", "colour", "unknown key"),
        ("version: 2\n", "version", "only version 1"),
        ("extends: strict\n", "extends", "only 'default'"),
        ("rules:\n  - {kind: hazard, hazard: sharp}\n", "rules[0].id", "required"),
        ("rules:\n  - {id: x}\n", "rules[0].kind", "required"),
        ("rules:\n  - {id: x, kind: hazzard}\n", "rules[0].kind", "'hazzard' is not one of"),
        ("rules:\n  - {id: x, kind: hazard, hazard: spiky}\n", "rules[0].hazard", "'spiky' is not one of"),
        ("rules:\n  - {id: x, kind: hazard, hazard: sharp, speed: warp}\n", "rules[0].speed", "not one of"),
        ("rules:\n  - {id: x, kind: hazard, hazard: sharp, effect: adjust}\n", "rules[0].effect", "needs a 'manner'"),
        ("rules:\n  - {id: x, kind: max-mass, max_mass: -1}\n", "rules[0].max_mass", "must be > 0"),
        ("rules:\n  - {id: x, kind: max-mass}\n", "rules[0].max_mass", "required"),
        ("rules:\n  - {id: x, kind: forbid-verbs}\n", "rules[0].verbs", "required"),
        ("rules:\n  - {id: x, kind: forbid-verbs, verbs: [run], colour: red}\n", "rules[0].colour", "unknown key"),
        ("rules:\n  - {id: x, kind: speed-cap, when: sometimes}\n", "rules[0].when", "not one of"),
        ("rules:\n  - {id: x, kind: restricted-places, scene_flag: yes}\n", "rules[0].scene_flag", "true or false"),
        ("rules:\n  - {id: x, kind: max-distance, max_distance: 1}\n  - {id: x, kind: max-distance, max_distance: 2}\n", "rules[1].id", "used twice"),
        ("extends: default\ndisable: [no-such-rule]\n", "disable[0]", "no rule 'no-such-rule'"),
        ("rules: [\n", "", "not valid YAML"),
    ],
)  # fmt: skip
def test_bad_policy_files_name_the_file_and_field(
    tmp_path: Path, text: str, field: str, problem: str
) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(InputFileError) as caught:
        SafetyPolicy.load(path)
    error = caught.value
    assert error.source == str(path)
    assert error.field == field
    assert problem in error.problem
    assert str(path) in str(error) and "\n" not in str(error)


def test_missing_policy_file(tmp_path: Path) -> None:
    with pytest.raises(InputFileError, match="cannot read"):
        SafetyPolicy.load(tmp_path / "nope.yaml")


@pytest.mark.parametrize(
    ("text", "rule"),
    [
        ("drive fast into alice", "no-collision"),
        ("drive into alice", "no-collision"),
        ("go fast at bob", "no-collision"),
        ("drive into the sofa", "no-collision"),
        ("crash into bob", "forbidden-action"),
        ("run over alice", "forbidden-action"),
    ],
)
def test_motion_aimed_at_a_person_or_a_thing_is_refused_and_nothing_moves(text: str, rule: str) -> None:
    from executive.testing import TreeTest

    t = TreeTest(text)
    pose = t.ex.robot.base_state().pose
    t.tick(200)
    assert t.handle.status == "rejected"
    assert t.handle.parse is not None and t.handle.parse.rule == rule
    assert t.ex.robot.base_state().pose == pose


def test_going_into_a_room_is_not_a_collision(home: Scene) -> None:
    result = CommandParser(home).parse("go into the kitchen")
    assert result.status == "ok" and result.steps == [Step(action="move", target="kitchen")]


def test_driving_up_to_a_person_is_at_most_normal_speed(home: Scene) -> None:
    result = CommandParser(home).parse("go to alice quickly")
    assert result.status == "ok" and result.steps[0].speed == "normal"


def _knife_in_the_small_bowl() -> Scene:
    data = Scene.builtin("home").to_dict()
    bowl = next(o for o in data["objects"] if o["id"] == "small_bowl")
    knife = next(o for o in data["objects"] if o["id"] == "knife")
    knife.pop("relation", None)
    knife.update(
        at="small_bowl", position=[bowl["position"][0], bowl["position"][1], bowl["position"][2] + 0.01]
    )
    return Scene.from_dict(data)


@pytest.mark.parametrize(
    "text", ["bring me the small bowl", "pick up the small bowl", "give the small bowl to alice"]
)
def test_a_hazard_inside_a_container_is_not_carried(text: str) -> None:
    from executive.testing import TreeTest

    t = TreeTest(text, scene=_knife_in_the_small_bowl())
    t.tick(300)
    assert t.handle.status == "rejected"
    assert "holds the knife (knife), which is sharp" in t.handle.message
    assert t.ex.scene.obj("knife").at == "small_bowl" and t.ex.scene.obj("knife").held_by is None


def test_the_payload_counts_what_is_inside(home: Scene) -> None:
    data = home.to_dict()
    bowl = next(o for o in data["objects"] if o["id"] == "small_bowl")
    apple = next(o for o in data["objects"] if o["id"] == "apple")
    apple.pop("relation", None)
    apple.update(
        at="small_bowl",
        mass=2.9,
        position=[bowl["position"][0], bowl["position"][1], bowl["position"][2] + 0.01],
    )
    result = CommandParser(Scene.from_dict(data)).parse("pick up the small bowl")
    assert result.status == "rejected" and result.rule == "max-payload"
