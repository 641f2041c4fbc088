"""`saytree demo` and `saytree dump` as a user runs them."""

from __future__ import annotations

import shutil
import time
from pathlib import Path

import pytest

from executive.cli import main
from executive.recording import read_messages


def test_demo_runs_the_lesson_and_writes_its_outputs(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code = main(["demo", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert code == 0, out
    for command in (
        "Go to the kitchen",
        "Pick up the red cup",
        "Place the cup on the table",
        "Grab the knife quickly",
    ):
        assert command in out
    assert "no-grasp-sharp" in out or "sharp" in out
    assert "red_cup is now on kitchen_table" in out
    assert (tmp_path / "demo.mcap").exists()
    assert (tmp_path / "demo-tree.txt").read_text(encoding="utf-8").startswith("[o] saytree")
    assert '<root BTCPP_format="4"' in (tmp_path / "demo-tree.xml").read_text(encoding="utf-8")
    topics = {t for t, _, _ in read_messages(tmp_path / "demo.mcap")}
    assert "/speech" in topics and "/world/objects" in topics


def test_dump_unicode_shows_the_compiled_command(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["dump", "pick up the red cup and put it on the table"]) == 0
    out = capsys.readouterr().out
    for name in (
        "STOP requested?",
        "Human proximity",
        "Grasp red_cup",
        "Place red_cup on kitchen_table",
        "Idle: hold still",
    ):
        assert name in out


def test_dump_xml_round_trips_through_py_trees_parser(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["dump", "bring me the apple", "--format", "xml", "--check"]) == 0
    captured = capsys.readouterr()
    assert "BTCPP_format" in captured.out
    assert "same shape" in captured.err


def test_dump_with_statuses_after_running(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["dump", "go to the kitchen", "--run-for", "2"]) == 0
    assert "Drive to kitchen [*]" in capsys.readouterr().out


@pytest.mark.skipif(shutil.which("dot") is None, reason="Graphviz 'dot' is not installed")
def test_dump_svg_through_graphviz(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "tree.svg"
    assert main(["dump", "go to the kitchen", "--format", "svg", "--output", str(out)]) == 0
    assert "<svg" in out.read_text(encoding="utf-8")


def test_dump_refuses_binary_to_stdout(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["dump", "go to the kitchen", "--format", "png"]) == 2
    assert "--output" in capsys.readouterr().err


def test_dump_of_a_refused_command(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["dump", "grab the knife"]) == 1
    assert "rejected" in capsys.readouterr().err


def test_dump_round_trips_a_room_by_room_search(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["dump", "find the book", "--format", "xml", "--check"]) == 0
    assert "same shape" in capsys.readouterr().err


def test_speak_without_espeak_is_a_clear_error(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setenv("PATH", "/nonexistent")
    assert main(["demo", "--speak"]) == 2
    assert "espeak-ng is not installed" in capsys.readouterr().err


def test_espeak_speaker_runs_espeak(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    # espeak-ng is a program we do not own: a stand-in on PATH records what it was asked to say.
    said = tmp_path / "said.txt"
    fake = tmp_path / "espeak-ng"
    fake.write_text(f'#!/bin/sh\necho "$@" >> {said}\n', encoding="utf-8")
    fake.chmod(0o755)
    monkeypatch.setenv("PATH", f"{tmp_path}:/usr/bin:/bin")
    from executive.speech import EspeakSpeaker

    speaker = EspeakSpeaker()
    speaker.say("hello there", None)
    for _ in range(100):
        if said.exists() and said.read_text(encoding="utf-8"):
            break
        time.sleep(0.02)  # the stand-in runs as its own process
    assert said.read_text(encoding="utf-8").strip() == "-v en hello there"


def test_demo_exits_1_when_a_command_does_not_end_as_it_should(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # A scene where the red cup is out of the robot's reach: the pick-up fails, so the demo does.
    import json

    from primitives.world import Scene

    home = Scene.builtin("home").to_dict()
    for obj in home["objects"]:
        if obj["id"] == "red_cup":
            obj["position"][2] = 1.9  # far above the table: no grasp reaches it
    scene = tmp_path / "unreachable.json"
    scene.write_text(json.dumps(home), encoding="utf-8")
    code = main(["demo", "--scene", str(scene), "--out", str(tmp_path / "out")])
    out = capsys.readouterr().out
    assert code == 1, out
    assert "Pick up the red cup" in out and "failed" in out
