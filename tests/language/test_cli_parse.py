"""``saytree parse``: text and JSON output, stdin sessions, and one-line errors for bad files."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from executive.cli import main
from executive.language import parse
from primitives.world import Scene

DEMO = ["Go to the kitchen", "Pick up the red cup", "Place the cup on the table", "Say hello to everyone",
        "Stop moving", "Grab the knife quickly"]  # fmt: skip


def _run(capsys: pytest.CaptureFixture[str], argv: list[str], stdin: str | None = None, monkeypatch: pytest.MonkeyPatch | None = None) -> tuple[int, str, str]:  # fmt: skip
    if stdin is not None:
        assert monkeypatch is not None
        monkeypatch.setattr("sys.stdin", io.StringIO(stdin))
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


def test_text_output_for_people(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _run(
        capsys, ["parse", "pick", "up", "the", "red", "cup", "and", "put", "it", "on", "the", "table"]
    )
    assert code == 0 and err == ""
    assert out.splitlines() == [
        "'pick up the red cup and put it on the table' -> ok",
        "  1. grasp red_cup",
        "  2. place red_cup on kitchen_table",
    ]


def test_text_output_for_a_refusal_and_a_question(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = _run(capsys, ["parse", "Grab the knife quickly"])
    assert out.startswith(
        "'Grab the knife quickly' -> rejected (no-grasp-sharp): Refused by rule no-grasp-sharp"
    )
    assert code == 1
    code, out, _ = _run(capsys, ["parse", "pick up the cup"])
    assert "Which cup do you mean" in out and "red_cup, blue_cup" in out
    assert code == 1


def test_the_exit_code_says_whether_every_command_is_ready_to_run(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    assert _run(capsys, ["parse", "fly", "to", "the", "moon"])[0] == 1  # unsupported
    assert _run(capsys, ["parse", "--json", "go", "to", "the", "kitchen"])[0] == 0
    assert _run(capsys, ["parse"], "go to the kitchen\nsay hello\n", monkeypatch)[0] == 0
    assert _run(capsys, ["parse"], "go to the kitchen\nfly to the moon\n", monkeypatch)[0] == 1


def test_json_output_is_the_parse_result(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = _run(capsys, ["parse", "--json", "bring me the red cup"])
    assert code == 0
    assert json.loads(out) == parse("bring me the red cup").to_dict()


def test_stdin_is_one_conversation_one_json_line_each(capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch) -> None:  # fmt: skip
    code, out, err = _run(capsys, ["parse"], "\n".join(DEMO) + "\n\n", monkeypatch)
    assert code == 1 and err == ""  # the knife is refused: a script sees that one was not ok
    lines = [json.loads(line) for line in out.splitlines()]
    assert [d["text"] for d in lines] == DEMO
    assert [d["status"] for d in lines] == ["ok", "ok", "ok", "ok", "ok", "rejected"]
    assert lines[2]["steps"] == [
        {"action": "place", "object": "red_cup", "target": "kitchen_table", "relation": "on"}
    ]
    assert lines[3]["steps"] == [{"action": "speak", "text": "hello"}]
    assert lines[5]["rule"] == "no-grasp-sharp"


def test_office_scene_by_name_and_by_file(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    _, out, _ = _run(capsys, ["parse", "--scene", "office", "--json", "go to the break room"])
    assert json.loads(out)["steps"] == [{"action": "move", "target": "break_room"}]
    path = tmp_path / "office.yaml"
    path.write_text(json.dumps(Scene.builtin("office").to_dict()), encoding="utf-8")
    _, out, _ = _run(capsys, ["parse", "--scene", str(path), "--json", "follow Frank"])
    assert json.loads(out)["steps"] == [{"action": "follow", "person": "frank"}]


def test_vision_file(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    vision = tmp_path / "vision.yaml"
    vision.write_text("detections:\n  - {label: cup, confidence: 0.9, id: blue_cup}\n", encoding="utf-8")
    _, out, _ = _run(capsys, ["parse", "--vision", str(vision), "--json", "pick up the cup"])
    assert json.loads(out)["steps"] == [{"action": "grasp", "object": "blue_cup"}]


def test_policy_file(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    policy = tmp_path / "policy.yaml"
    policy.write_text("extends: default\ndisable: [no-grasp-sharp]\n", encoding="utf-8")
    _, out, _ = _run(capsys, ["parse", "--policy", str(policy), "--json", "grab the knife"])
    assert json.loads(out)["status"] == "ok"


@pytest.mark.parametrize(
    ("option", "content", "expected"),
    [
        ("--scene", None, "no built-in scene and no scene file"),  # names the built-ins too (issue 13)
        (
            "--scene",
            "objects:\n  - {id: cup, at: nowhere, position: [0, 0, 0]}\n",
            "objects[0].at: no place",
        ),
        ("--policy", None, "cannot read"),
        (
            "--policy",
            "rules:\n  - {id: x, kind: hazard, hazard: spiky}\n",
            "rules[0].hazard: 'spiky' is not one of",
        ),
        ("--policy", "rules: [\n", "not valid YAML"),
        ("--vision", "- {label: cup, confidence: 7}\n", "detections[0].confidence"),
        ("--vision", "- {label: cup, id: unicorn}\n", "detections[0].id: no entity 'unicorn'"),
        ("--vision", "42\n", "detections: expected a list"),
    ],
)
def test_bad_files_are_one_line_and_exit_2(capsys: pytest.CaptureFixture[str], tmp_path: Path, option: str, content: str | None, expected: str) -> None:  # fmt: skip
    path = tmp_path / "input.yaml"
    if content is not None:
        path.write_text(content, encoding="utf-8")
    code, out, err = _run(capsys, ["parse", option, str(path), "go to the kitchen"])
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and "Traceback" not in err
    assert err.startswith("saytree parse: ") and str(path) in err and expected in err


def test_help(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as done:
        main(["parse", "--help"])
    assert done.value.code == 0
    assert "--scene" in capsys.readouterr().out
