"""Bad user files: every surface refuses them with one line naming the file and field, exit 2.

The reader (primitives/yamlio.py) refuses what no file may hold (other encodings, deep nesting,
endless or non-finite numbers, duplicate keys, oversized files); the scene schema refuses what a
scene may not say (containment cycles, unknown holders, implausible sizes, a robot outside the
floor plan or in a restricted room).
"""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import pytest
import yaml

from executive.cli import main
from primitives.errors import SceneError
from primitives.world import MAX_OBJECTS, MAX_PLACES, Scene
from primitives.yamlio import MAX_FILE_BYTES

ROOT = Path(__file__).resolve().parents[2]
SCENE_FILES = sorted((ROOT / "primitives" / "scenes").glob("*.yaml")) + sorted(
    (ROOT / "tests" / "data" / "scenes").glob("*")
)
HOME = Scene.builtin("home").to_dict()
OBJECT_INDEX = {o["id"]: i for i, o in enumerate(HOME["objects"])}


def run_cli(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    code = main(args)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def assert_refused(code: int, err: str, *parts: str) -> None:
    assert code == 2, err
    assert "Traceback" not in err
    assert len(err.strip().splitlines()) == 1, err
    for part in parts:
        assert part in err, err


# ------------------------------------------------------------------ every file, every surface

SURFACES = {
    "scene": lambda f: ["parse", "--scene", str(f), "go to the kitchen"],
    "policy": lambda f: ["parse", "--policy", str(f), "go to the kitchen"],
    "vision": lambda f: ["parse", "--vision", str(f), "go to the kitchen"],
    "mission": lambda f: ["run", str(f), "--quiet"],
}
# Where a number sits in each kind of file, and the field path the error must name.
NUMBER_AT = {
    "scene": ("objects:\n  - {id: cup, position: [1, 1, %s]}\n", "objects[0].position[2]"),
    "policy": ("rules:\n  - {id: heavy, kind: max-mass, max_mass: %s}\n", "rules[0].max_mass"),
    "vision": ("detections:\n  - {label: cup, confidence: %s}\n", "detections[0].confidence"),
    "mission": ("steps:\n  - wait: %s\n", "steps[0].wait"),
}
ENCODINGS = [
    pytest.param(b"name: caf\xe9\n", "not UTF-8 text at byte 9", id="latin-1"),
    pytest.param("name: x\n".encode("utf-16"), "not UTF-8 text at byte 0", id="utf-16"),
    pytest.param("name: x\n".encode("utf-16-le"), "not UTF-8 text at byte 1", id="utf-16-no-bom"),
    pytest.param(bytes(range(256)), "not UTF-8 text at byte 128", id="binary"),
]


@pytest.mark.parametrize("surface", SURFACES)
@pytest.mark.parametrize(("content", "problem"), ENCODINGS)
def test_files_that_are_not_utf8_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], surface: str, content: bytes, problem: str
) -> None:
    path = tmp_path / f"{surface}.yaml"
    path.write_bytes(content)
    code, _, err = run_cli(SURFACES[surface](path), capsys)
    assert_refused(code, err, str(path), problem)


@pytest.mark.parametrize("surface", SURFACES)
def test_a_utf8_byte_order_mark_is_accepted(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], surface: str
) -> None:
    text, _ = NUMBER_AT[surface]
    if surface == "scene":
        text = "places:\n  - {id: hall, kind: room, pose: [1, 1], bounds: [0, 0, 4, 4]}\n" + text
    path = tmp_path / f"{surface}.yaml"
    path.write_bytes(b"\xef\xbb\xbf" + (text % "0.5").encode("utf-8"))
    code, _, err = run_cli(SURFACES[surface](path), capsys)
    assert "not UTF-8" not in err
    assert code in (0, 1), err  # read (2 would be a bad file); a command may still be not ok


@pytest.mark.parametrize("surface", SURFACES)
@pytest.mark.parametrize("suffix", [".yaml", ".json"])
def test_deeply_nested_files_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], surface: str, suffix: str
) -> None:
    path = tmp_path / f"{surface}{suffix}"
    depth = 100_000
    path.write_text('{"steps": ' + "[" * depth + "]" * depth + "}", encoding="utf-8")
    code, _, err = run_cli(SURFACES[surface](path), capsys)
    assert_refused(code, err, str(path), "nest")


@pytest.mark.parametrize("surface", SURFACES)
@pytest.mark.parametrize(
    ("number", "problem"),
    [
        ("9" * 400, "400-digit number is too large"),
        ("-" + "9" * 5000, "5000-digit number is too large"),
        ("1e300", "too large"),
        (".inf", "expected a finite number, got inf"),
        ("-.inf", "expected a finite number, got -inf"),
        (".nan", "expected a finite number, got nan"),
    ],
)
def test_endless_and_non_finite_numbers_are_refused_naming_the_field(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], surface: str, number: str, problem: str
) -> None:
    text, field = NUMBER_AT[surface]
    if number == "1e300":
        number = "1.0e+300"  # a float in YAML; beyond every range a field has
        problem = field
    path = tmp_path / f"{surface}.yaml"
    path.write_text(text % number, encoding="utf-8")
    code, _, err = run_cli(SURFACES[surface](path), capsys)
    assert_refused(code, err, f"{path}: {field}: ", problem)


@pytest.mark.parametrize("surface", SURFACES)
def test_huge_integers_in_json_are_refused_naming_the_field(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], surface: str
) -> None:
    text, field = NUMBER_AT[surface]
    path = tmp_path / f"{surface}.json"
    path.write_text(_as_json(text, "9" * 400), encoding="utf-8")
    code, _, err = run_cli(SURFACES[surface](path), capsys)
    assert_refused(code, err, f"{path}: {field}: ", "400-digit number is too large")


def _as_json(template: str, literal: str) -> str:
    """The template's content as JSON, with ``literal`` written where the number goes."""
    return json.dumps(yaml.safe_load(template % "12345")).replace("12345", literal)


@pytest.mark.parametrize("surface", SURFACES)
@pytest.mark.parametrize("suffix", [".yaml", ".json"])
def test_duplicate_keys_are_refused_naming_key_and_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], surface: str, suffix: str
) -> None:
    path = tmp_path / f"{surface}{suffix}"
    if suffix == ".json":
        path.write_text('{"description": "a", "description": "b"}', encoding="utf-8")
        expected = [f"{path}: description: duplicate key"]
    else:
        path.write_text("# a comment\ndescription: a\ndescription: b\n", encoding="utf-8")
        expected = [f"{path}: description: duplicate key on line 3 (first on line 2)"]
    code, _, err = run_cli(SURFACES[surface](path), capsys)
    assert_refused(code, err, *expected)


@pytest.mark.parametrize("surface", SURFACES)
def test_files_larger_than_the_limit_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], surface: str
) -> None:
    path = tmp_path / f"{surface}.yaml"
    line = "# padding, padding, padding, padding, padding, padding, padding, padding\n"
    path.write_text(line * (MAX_FILE_BYTES // len(line) + 1), encoding="utf-8")
    code, _, err = run_cli(SURFACES[surface](path), capsys)
    assert_refused(code, err, str(path), f"larger than {MAX_FILE_BYTES // 2**20} MB")


def test_aliases_that_expand_without_end_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    lines = ["a: &a [x, x, x, x, x, x, x, x, x, x]"]
    for level in range(1, 9):
        lines.append(
            f"l{level}: &l{level} [" + ", ".join([f"*{'a' if level == 1 else f'l{level - 1}'}"] * 10) + "]"
        )
    path = tmp_path / "laughs.yaml"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    code, _, err = run_cli(["parse", "--scene", str(path), "go"], capsys)
    assert_refused(code, err, str(path), "values (once anchors and aliases expand)")


# ------------------------------------------------------------------ what a scene may say


def home_with(change: Any) -> dict[str, Any]:
    scene = copy.deepcopy(HOME)
    change(scene)
    return scene


def write_scene(tmp_path: Path, scene: dict[str, Any]) -> Path:
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(scene, sort_keys=False), encoding="utf-8")
    return path


def obj(scene: dict[str, Any], object_id: str) -> dict[str, Any]:
    return scene["objects"][OBJECT_INDEX[object_id]]


def _cycle(scene: dict[str, Any]) -> None:
    obj(scene, "bowl")["at"] = "small_bowl"
    obj(scene, "small_bowl")["at"] = "bowl"


@pytest.mark.parametrize(
    "command",
    [
        ["parse", "--scene", "{scene}", "where", "is", "the", "small", "bowl"],
        ["demo", "--scene", "{scene}", "--out", "{out}"],
    ],
)
def test_a_containment_cycle_is_refused_at_load(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], command: list[str]
) -> None:
    path = write_scene(tmp_path, home_with(_cycle))
    args = [{"{scene}": str(path), "{out}": str(tmp_path / "out")}.get(a, a) for a in command]
    code, out, err = run_cli(args, capsys)
    bowl = OBJECT_INDEX["bowl"]
    assert_refused(code, err, f"{path}: objects[{bowl}].at: containment cycle: bowl → small_bowl → bowl")
    assert out == ""


def test_a_mission_on_a_cyclic_scene_runs_nothing(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    scene = write_scene(tmp_path, home_with(_cycle))
    mission = tmp_path / "mission.yaml"
    mission.write_text(
        f"scene: {scene.name}\nsteps:\n  - command: where is the small bowl\n", encoding="utf-8"
    )
    record = tmp_path / "run.mcap"
    code, out, err = run_cli(["run", str(mission), "--record", str(record)], capsys)
    assert_refused(code, err, "containment cycle")
    assert out == ""
    assert not record.exists()


@pytest.mark.parametrize("command", ["where is the small bowl", "find the bowl in the kitchen"])
def test_a_cycle_made_in_a_live_scene_does_not_crash_grounding(command: str) -> None:
    from executive.language import CommandParser

    scene = Scene.builtin("home")
    scene.obj("bowl").at, scene.obj("small_bowl").at = "small_bowl", "bowl"
    result = CommandParser(scene).parse(command)
    assert result.status in ("ok", "clarify", "unsupported"), result.describe()


def test_a_longer_cycle_names_every_container(tmp_path: Path) -> None:
    def change(scene: dict[str, Any]) -> None:
        for object_id in ("bottle", "apple", "kettle"):
            obj(scene, object_id)["contains"] = True
        obj(scene, "bottle")["at"] = "apple"
        obj(scene, "apple")["at"] = "kettle"
        obj(scene, "kettle")["at"] = "bottle"

    with pytest.raises(SceneError) as info:
        Scene.load(write_scene(tmp_path, home_with(change)))
    assert info.value.problem == "containment cycle: bottle → apple → kettle → bottle"


def _set(object_id: str, key: str, value: Any) -> Any:
    return lambda scene: obj(scene, object_id).__setitem__(key, value)


def _person(key: str, value: Any) -> Any:
    return lambda scene: scene["people"][0].__setitem__(key, value)


def _robot(pose: list[float]) -> Any:
    return lambda scene: scene.__setitem__("robot", {"pose": pose})


@pytest.mark.parametrize(
    ("change", "field", "problem"),
    [
        (_set("bowl", "at", "bowl"), "objects[4].at", "'bowl' cannot be at (or in) itself"),
        (_set("red_cup", "held_by", "zorro"), "objects[0].held_by", "'zorro' is neither a hand"),
        (_set("red_cup", "size", [1e300, 0.1, 0.1]), "objects[0].size[0]", "1e+300 is too large"),
        (_set("red_cup", "size", [12.0, 0.1, 0.1]), "objects[0].size[0]", "must be ≤ 10 m, got 12.0"),
        (_set("red_cup", "size", [0.1, 0.0, 0.1]), "objects[0].size[1]", "must be > 0 m"),
        (_set("red_cup", "mass", 1e9), "objects[0].mass", "must be ≤ 2000 kg"),
        (_set("red_cup", "mass", -1), "objects[0].mass", "must be ≥ 0 kg"),
        (_set("red_cup", "position", [50.0, 2.0, 0.8]), "objects[0].position", "outside the floor plan"),
        (_set("red_cup", "position", [5.8, 2.4, -3.0]), "objects[0].position[2]", "must be ≥ 0 m"),
        (_person("path", [[1.0, float("nan")]]), "people[0].path[0][1]", "expected a finite number, got nan"),
        (_person("path", [[1.0, 2.0], [90.0, 2.0]]), "people[0].path[1]", "outside the floor plan"),
        (_person("speed", -0.5), "people[0].speed", "must be ≥ 0 m/s"),
        (_person("speed", 300), "people[0].speed", "must be ≤ 5 m/s"),
        (
            _person("sped", 0.5),
            "people[0].sped",
            "unknown key (allowed: id, names, position, room, path, speed, start_after, pose, gesture, clothes); did you mean 'speed'?",
        ),
        (_robot([7.0, 6.0, 0.0]), "robot.pose", "(7, 6) is inside 'server_room', which is restricted"),
        (_robot([20.0, 20.0, 0.0]), "robot.pose", "(20, 20) is outside every room of the floor plan"),
        (_robot([1.8, 1.0, 90.0]), "robot.pose[2]", "must be ≤ 6.28319 rad"),
        (lambda scene: scene.__setitem__("colour", "red"), "colour", "unknown key"),
    ],
)
def test_implausible_scenes_are_refused_naming_the_field(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], change: Any, field: str, problem: str
) -> None:
    path = write_scene(tmp_path, home_with(change))
    code, _, err = run_cli(["parse", "--scene", str(path), "go to the kitchen"], capsys)
    assert_refused(code, err, f"{path}: {field}: ", problem)


def test_a_scene_without_a_robot_pose_must_have_the_origin_in_a_room(tmp_path: Path) -> None:
    scene = {"places": [{"id": "hall", "kind": "room", "pose": [6, 6], "bounds": [5, 5, 9, 9]}]}
    with pytest.raises(SceneError, match=r"robot\.pose: \(0, 0\) is outside every room"):
        Scene.from_dict(scene)
    scene["robot"] = {"pose": [6, 6, 0]}
    assert Scene.from_dict(scene).robot_pose == (6, 6, 0)


@pytest.mark.parametrize(
    ("section", "most", "entry"),
    [
        ("objects", MAX_OBJECTS, {"id": "cup", "position": [1, 1, 1]}),
        ("places", MAX_PLACES, {"id": "spot", "pose": [1, 1]}),
    ],
)
def test_scenes_have_count_limits(section: str, most: int, entry: dict[str, Any]) -> None:
    scene = {section: [dict(entry, id=f"{entry['id']}_{i}") for i in range(most + 1)]}
    with pytest.raises(SceneError) as info:
        Scene.from_dict(scene, source="big.yaml")
    assert (
        str(info.value) == f"big.yaml: {section}: {most + 1} entries, more than the {most} a scene may have"
    )


@pytest.mark.parametrize("path", SCENE_FILES, ids=[p.name for p in SCENE_FILES])
def test_shipped_and_test_scenes_load(path: Path) -> None:
    scene = Scene.load(path)
    again = Scene.from_dict(scene.to_dict(), source="again")
    assert again.to_dict() == scene.to_dict()
