"""A mission is validated whole, against its scene, before any step runs.

A bad step refuses the file (exit 2, one line naming file and field) and the robot never
moves: nothing is printed, nothing is recorded.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from executive.cli import main
from executive.errors import InputFileError
from executive.missions import MAX_SECONDS, MAX_STEPS, MissionRunner, load_mission
from primitives.world import Walk

FIRST = '  - command: "go to the kitchen"\n    expect: succeeded\n'


def write(tmp_path: Path, steps: str, head: str = "") -> Path:
    path = tmp_path / "mission.yaml"
    path.write_text(f"{head}steps:\n{steps}", encoding="utf-8")
    return path


def refuse(tmp_path: Path, capsys: pytest.CaptureFixture[str], path: Path) -> str:
    record = tmp_path / "run.mcap"
    code = main(["run", str(path), "--record", str(record)])
    captured = capsys.readouterr()
    assert code == 2, captured.out + captured.err
    assert captured.out == ""  # not one step ran
    assert not record.exists()
    assert "Traceback" not in captured.err
    assert len(captured.err.strip().splitlines()) == 1, captured.err
    return captured.err


@pytest.mark.parametrize(
    ("step", "field", "problem"),
    [
        (
            "  - person: {id: bob, path: [[5.0, 3.8]], speed: fast}\n",
            "steps[1].person.speed",
            "expected a finite number, got 'fast'",
        ),
        (
            "  - person: {id: bob, path: [[a, 1]]}\n",
            "steps[1].person.path[0][0]",
            "expected a finite number, got 'a'",
        ),
        (
            "  - person: {id: bob, path: [[5.0, .nan]]}\n",
            "steps[1].person.path[0][1]",
            "expected a finite number, got nan",
        ),
        ("  - person: {id: bob, path: [5.0, 3.8]}\n", "steps[1].person.path[0]", "expected [x, y]"),
        ("  - person: {id: bob, path: [[50.0, 3.8]]}\n", "steps[1].person.path[0]", "outside the floor plan"),
        (
            "  - person: {id: bob, path: [[5.0, 3.8]], speed: -1}\n",
            "steps[1].person.speed",
            "must be ≥ 0 m/s",
        ),
        (
            "  - person: {id: bob, path: [[5.0, 3.8]], sped: 1}\n",
            "steps[1].person.sped",
            "did you mean 'speed'?",
        ),
        (
            "  - person: {id: zorro, path: [[5.0, 3.8]]}\n",
            "steps[1].person.id",
            "no person 'zorro' in the scene",
        ),
        ("  - person: [bob]\n", "steps[1].person", "expected a mapping"),
        ("  - wait: .inf\n", "steps[1].wait", "expected a finite number, got inf"),
        ("  - wait: .nan\n", "steps[1].wait", "expected a finite number, got nan"),
        ("  - {command: stop, after: .inf}\n", "steps[1].after", "expected a finite number, got inf"),
        ("  - {command: stop, timeout: .inf}\n", "steps[1].timeout", "expected a finite number, got inf"),
        ("  - {command: stop, timeout: .nan}\n", "steps[1].timeout", "expected a finite number, got nan"),
        (f"  - wait: {MAX_SECONDS + 1:g}\n", "steps[1].wait", f"must be ≤ {MAX_SECONDS:g} s"),
        ("  - {command: stop, timeout: 100000}\n", "steps[1].timeout", f"must be ≤ {MAX_SECONDS:g} s"),
        ("  - {command: stop, after: -2}\n", "steps[1].after", "must be ≥ 0 s"),
        ("  - {command: stop, timout: 3}\n", "steps[1].timout", "did you mean 'timeout'?"),
        (
            "  - vision: {detections: [{label: cup, confidence: 1.5}]}\n",
            "steps[1].vision.detections[0].confidence",
            "must be ≤ 1",
        ),
        (
            "  - vision: {detections: [{label: cup, id: zorro}]}\n",
            "steps[1].vision.detections[0].id",
            "no entity 'zorro'",
        ),
        ("  - vision: {detection: []}\n", "steps[1].vision.detection", "did you mean 'detections'?"),
        ("  - vision: [{label: cup, colour: red}]\n", "steps[1].vision[0].colour", "unknown key"),
        ("  - check: {zorro: kitchen_table}\n", "steps[1].check.zorro", "no object 'zorro' in the scene"),
        ("  - check: {red_cup: tabel}\n", "steps[1].check.red_cup", "'tabel' is no place, object or person"),
    ],
)
def test_a_bad_step_refuses_the_mission_before_any_step_runs(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], step: str, field: str, problem: str
) -> None:
    path = write(tmp_path, FIRST + step)
    err = refuse(tmp_path, capsys, path)
    assert f"{path}: {field}: " in err
    assert problem in err


@pytest.mark.parametrize(
    ("head", "field", "problem"),
    [
        ("stepz: []\n", "stepz", "did you mean 'steps'?"),
        ("name: 5\n", "name", "expected a non-empty string"),
        ("tick_rate: .nan\n", "tick_rate", "expected a finite number, got nan"),
        ("tick_rate: .inf\n", "tick_rate", "expected a finite number, got inf"),
    ],
)
def test_bad_top_level_fields_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], head: str, field: str, problem: str
) -> None:
    path = write(tmp_path, FIRST, head)
    err = refuse(tmp_path, capsys, path)
    assert f"{path}: {field}: " in err
    assert problem in err


def test_a_mission_has_a_step_limit(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write(tmp_path, "  - wait: 0\n" * (MAX_STEPS + 1))
    err = refuse(tmp_path, capsys, path)
    assert f"{path}: steps: {MAX_STEPS + 1} entries, more than the {MAX_STEPS} a mission may have" in err


def test_steps_are_checked_against_the_scene_the_command_line_chose(tmp_path: Path) -> None:
    path = write(tmp_path, "  - person: {id: alice, path: [[4.5, 3.0]]}\n")
    assert load_mission(path).steps[0].data == Walk(
        person="alice", path=((4.5, 3.0),), speed=None, start_after=0.0
    )
    with pytest.raises(InputFileError) as info:
        load_mission(path, scene="office")
    assert info.value.field == "steps[0].person.id"


def test_a_scripted_walk_moves_the_person_at_the_speed_it_says(tmp_path: Path) -> None:
    path = write(
        tmp_path,
        "  - person: {id: bob, path: [[3.4, 6.4]], speed: 0.5, start_after: 1.0}\n  - wait: 3.0\n",
    )
    runner = MissionRunner(load_mission(path), verbose=False)
    report = runner.run()
    assert report.passed
    bob = runner.ex.scene.person("bob")
    # Bob starts at (3.4, 7.4); after 1 s standing and 2 s at 0.5 m/s he has walked about 1 m.
    assert bob.speed == 0.5
    assert bob.position[1] == pytest.approx(6.4, abs=0.15)
