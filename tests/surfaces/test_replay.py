from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import py_trees
import pytest
from py_trees.common import Status

from executive import Executive, cli, replay
from executive.cli import replay as replay_cli
from executive.display import render
from executive.errors import SaytreeError, UsageError
from executive.recording import Recorder, RecordingError, is_complete
from executive.snapshot import snapshot
from tests.surfaces.mcap_records import chunk_records, overwrite, stock_messages

DT = 0.01  # [s] control period of the recorded run


def make_tree() -> py_trees.behaviour.Behaviour:
    walk = py_trees.behaviours.StatusQueue(
        name="Walk to kitchen", queue=[Status.RUNNING] * 3, eventually=Status.SUCCESS
    )
    say = py_trees.behaviours.Success(name="Say done")
    task = py_trees.composites.Sequence("Task", memory=True, children=[walk, say])
    return py_trees.composites.Selector(
        "Root", memory=False, children=[task, py_trees.behaviours.Running("Idle")]
    )


def record_run(path: Path, *, close: bool = True) -> tuple[Recorder, dict[int, dict[str, object]]]:
    """Record a short run the way the executive does: every tick, plus events as they happen."""
    recorder = Recorder(path)
    recorder.write("/language/command", {"id": "cmd-1", "text": "go to the kitchen", "source": "repl"}, 0.0)
    recorder.write(
        "/language/parse",
        {
            "id": "cmd-1",
            "text": "go to the kitchen",
            "status": "ok",
            "reason": None,
            "steps": [{"action": "move", "target": "kitchen"}],
            "candidates": None,
        },
        0.0,
    )
    recorder.write(
        "/language/action_status", {"id": "cmd-1", "status": "queued", "message": "", "step": None}, 0.0
    )
    root = make_tree()
    snapshots: dict[int, dict[str, object]] = {}
    previous: list[str] = []
    for tick in range(1, 7):
        log_time = tick * DT
        root.tick_once()
        message = snapshot(root, tick)
        current = [node["status"] for node in message["nodes"]]
        if current != previous:
            recorder.write("/tree/snapshot", message, log_time)
            snapshots[tick] = message
            previous = current
        recorder.write(
            "/joint_states", {"name": ["knee"], "position": [0.1 * tick], "velocity": [0.1]}, log_time
        )
        recorder.write(
            "/robot/base",
            {"x": tick * 0.1, "y": 0.0, "yaw": 0.0, "vx": 1.0, "vy": 0.0, "vyaw": 0.0},
            log_time,
        )
        if tick == 1:
            recorder.write(
                "/language/action_status",
                {
                    "id": "cmd-1",
                    "status": "executing",
                    "message": "",
                    "step": {"action": "move", "target": "kitchen"},
                },
                log_time,
            )
        if tick == 2:
            recorder.write(
                "/safety/event",
                {"guard": "Proximity", "verdict": "slow", "message": "alice at 0.9 m"},
                log_time,
            )
        if tick == 4:
            recorder.write("/speech", {"text": "I am in the kitchen", "to": "operator"}, log_time)
            recorder.write(
                "/language/action_status",
                {"id": "cmd-1", "status": "succeeded", "message": "reached kitchen", "step": 0},
                log_time,
            )
    if close:
        recorder.close()
    else:
        recorder.flush()
    return recorder, snapshots


def replay_main(argv: list[str], command: str = "replay") -> int:
    parser = argparse.ArgumentParser(prog="saytree")
    replay_cli.register(parser.add_subparsers(dest="command"))
    args = parser.parse_args([command, *argv])
    return int(args.func(args))


def record_executive_run(path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Record a real run of the executive: ten sim seconds, one chunk a sim second."""
    with Executive(scene="home", robot="humanoid", record=path) as ex:
        ex.submit("go to the kitchen")
        ex.run_until_idle(timeout=60.0)
        ex.submit("say hello")
        ex.run_until_idle(timeout=60.0)
    capsys.readouterr()  # the robot's speech


def test_timeline_lists_commands_statuses_safety_and_speech(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "run.mcap"
    record_run(path)
    assert replay_main([str(path)]) == 0
    out = capsys.readouterr()
    assert out.err == ""
    assert out.out.splitlines() == [
        f"{path}: 21 messages, 0.000–0.060 s sim time",
        '     0.000 s  command  cmd-1       "go to the kitchen"  (repl)',
        "     0.000 s  status   cmd-1       queued",
        "     0.010 s  status   cmd-1       executing  (step move target=kitchen)",
        "     0.020 s  safety   Proximity   slow  alice at 0.9 m",
        '     0.040 s  speech   → operator  "I am in the kitchen"',
        "     0.040 s  status   cmd-1       succeeded  reached kitchen  (step 0)",
    ]


@pytest.mark.parametrize(("at", "shown"), [(0.01, 1), (0.035, 1), (0.04, 4), (99.0, 4)])
def test_at_draws_the_tree_from_the_last_snapshot_at_or_before_t(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], at: float, shown: int
) -> None:
    path = tmp_path / "run.mcap"
    _, snapshots = record_run(path)
    assert sorted(snapshots) == [1, 4]  # statuses changed on these ticks only
    assert replay_main([str(path), "--at", str(at)]) == 0
    out = capsys.readouterr().out
    header = f"tree at {at:.3f} s (tick {shown}, recorded at {shown * DT:.3f} s):"
    assert header in out
    assert out.split(header + "\n", 1)[1] == render(snapshots[shown], "unicode")


def test_at_shows_running_then_success(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "run.mcap"
    record_run(path)
    replay_main([str(path), "--at", "0.02", "--format", "ascii"])
    during = capsys.readouterr().out
    assert "--> Walk to kitchen [*]" in during
    assert "succeeded" not in during  # the timeline stops at --at
    replay_main([str(path), "--at", "0.05", "--format", "ascii"])
    after = capsys.readouterr().out
    assert "--> Walk to kitchen [o]" in after
    assert "--> Say done [o]" in after


def test_json_format_prints_json_lines(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "run.mcap"
    _, snapshots = record_run(path)
    assert replay_main([str(path), "--at", "0.045", "--format", "json"]) == 0
    records = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [(record["t"], record["topic"]) for record in records] == [
        (0.0, "/language/command"),
        (0.0, "/language/action_status"),
        (0.01, "/language/action_status"),
        (0.02, "/safety/event"),
        (0.04, "/speech"),
        (0.04, "/language/action_status"),
        (0.04, "/tree/snapshot"),
    ]
    assert records[-1]["message"] == json.loads(json.dumps(snapshots[4]))


def test_a_killed_run_replays_with_a_warning(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "run.mcap"
    recorder, _ = record_run(path, close=False)  # flushed chunks, no summary or footer
    assert replay_main([str(path), "--at", "0.06"]) == 0
    out = capsys.readouterr()
    assert "was not closed" in out.err
    assert "succeeded  reached kitchen" in out.out
    assert "tree at 0.060 s (tick 4" in out.out
    recorder.close()


def test_at_before_the_first_snapshot_is_a_usage_error(tmp_path: Path) -> None:
    path = tmp_path / "run.mcap"
    record_run(path)
    with pytest.raises(
        UsageError, match=r"no /tree/snapshot at or before 0\.005 s \(the first is at 0\.010 s\)"
    ):
        replay_main([str(path), "--at", "0.005"])
    with pytest.raises(UsageError, match="--at must be a sim time"):
        replay_main([str(path), "--at", "-1"])


def test_recording_without_snapshots(tmp_path: Path) -> None:
    path = tmp_path / "run.mcap"
    with Recorder(path) as recorder:
        recorder.write("/speech", {"text": "hi", "to": None}, 1.0)
    assert replay_main([str(path)]) == 0
    with pytest.raises(UsageError, match="it has none"):
        replay_main([str(path), "--at", "2"])


def _bad_file(tmp_path: Path, contents: bytes | str | None) -> Path:
    """A path that is no recording: missing (None), empty, not MCAP, or a directory."""
    path = tmp_path / "bad.mcap"
    if contents == "directory":
        path.mkdir()
    elif isinstance(contents, bytes):
        path.write_bytes(contents)
    return path


@pytest.mark.parametrize("contents", [None, b"", b"not a recording at all", "directory"])
def test_missing_or_corrupt_file_is_one_line_and_exit_2(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
    contents: bytes | str | None,
) -> None:
    path = _bad_file(tmp_path, contents)
    with pytest.raises(RecordingError) as raised:
        replay_main([str(path)])
    assert str(path) in str(raised.value)
    assert isinstance(raised.value, SaytreeError)

    monkeypatch.setattr(cli, "SUBCOMMANDS", ("executive.cli.replay",))  # only this surface: decoupled
    assert cli.main(["replay", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"saytree replay: {path}: ")
    assert err.count("\n") == 1


def test_cli_dispatches_replay(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "run.mcap"
    record_run(path)
    monkeypatch.setattr(cli, "SUBCOMMANDS", ("executive.cli.replay",))
    assert cli.main(["replay", str(path), "--at", "0.03"]) == 0
    assert "tree at 0.030 s (tick 1, recorded at 0.010 s):" in capsys.readouterr().out


def test_help_mentions_the_options(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        replay_main(["--help"])
    out = capsys.readouterr().out
    assert "--at T" in out
    assert "{unicode,ascii,json}" in out


def test_timeline_line_tolerates_missing_fields() -> None:
    assert (
        replay.timeline_line("/speech", {"text": "hello"}, 1.5)
        == '     1.500 s  speech   → all       "hello"'
    )
    assert replay.timeline_line("/safety/event", {}, 0.0) == "     0.000 s  safety"


def test_copying_a_recording_keeps_it_replayable(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "run.mcap"
    record_run(path)
    copy = tmp_path / "copy.mcap"
    shutil.copy(path, copy)
    assert replay_main([str(copy)]) == 0
    assert "succeeded" in capsys.readouterr().out


def test_a_damaged_chunk_is_skipped_and_everything_else_replayed(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "run.mcap"
    record_executive_run(path, capsys)
    assert replay_main([str(path)]) == 0
    intact = capsys.readouterr().out.splitlines()
    chunks = chunk_records(path)
    bad = chunks[len(chunks) // 2]
    start, end = min(bad.log_times) / 1e9, max(bad.log_times) / 1e9
    overwrite(path, bad.offset + bad.length // 2, bytes(16))  # inside its compressed records

    monkeypatch.setattr(cli, "SUBCOMMANDS", ("executive.cli.replay",))
    assert cli.main(["replay", str(path)]) == replay.EXIT_DAMAGED
    out = capsys.readouterr()
    [warning] = out.err.splitlines()
    assert warning.startswith(
        f"saytree replay: {path}: skipped 1 damaged chunk at byte offset {bad.offset} ("
    )
    assert warning.endswith("; replaying the rest")
    header, *timeline = out.out.splitlines()
    total = int(intact[0].split(": ")[1].split()[0])
    assert header.startswith(f"{path}: {total - len(bad.log_times)} messages, 0.000–")
    times = [float(line.split()[0]) for line in intact[1:]]
    assert any(t < start for t in times) and any(t > end for t in times)  # lines on both sides
    assert timeline == [line for line, t in zip(intact[1:], times, strict=True) if not start <= t <= end]
    assert '     0.000 s  command  cmd-1       "go to the kitchen"  (api)' in timeline
    assert any("cmd-2       succeeded" in line for line in timeline)


def test_recover_writes_an_indexed_copy_of_a_killed_recording(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    complete = tmp_path / "complete.mcap"
    record_executive_run(complete, capsys)
    chunks = chunk_records(complete)
    path = tmp_path / "run.mcap"
    path.write_bytes(complete.read_bytes()[: chunks[6].offset + chunks[6].length // 2])  # killed in chunk 6
    kept = sum(len(chunk.log_times) for chunk in chunks[:6])
    last = max(chunks[5].log_times) / 1e9
    monkeypatch.setattr(cli, "SUBCOMMANDS", ("executive.cli.replay",))

    assert cli.main(["recover", str(path)]) == 0
    out = capsys.readouterr()
    copy = tmp_path / "run.recovered.mcap"
    assert (
        out.out == f"{path}: recovered {kept} messages in 6 chunks, 0.000–{last:.3f} s sim time -> {copy}\n"
    )
    assert out.err == (
        f"saytree recover: {path} was not closed (its writer stopped early): recovered up to its last complete chunk\n"
    )
    assert is_complete(copy)
    assert len(stock_messages(copy)) == kept
    assert replay_main([str(copy)]) == 0
    assert capsys.readouterr().err == ""

    assert cli.main(["recover", str(path)]) == 2
    assert capsys.readouterr().err == (
        f"saytree recover: {copy}: already exists, not overwritten (saytree recover --force replaces it)\n"
    )
    assert cli.main(["recover", str(path), "--force"]) == 0
    elsewhere = tmp_path / "elsewhere.mcap"
    assert cli.main(["recover", str(path), "-o", str(elsewhere)]) == 0
    assert f"-> {elsewhere}" in capsys.readouterr().out
    original = path.read_bytes()
    assert cli.main(["recover", str(path), "-o", str(path), "--force"]) == 2
    assert "is the input" in capsys.readouterr().err
    assert path.read_bytes() == original


def test_recover_reports_a_damaged_chunk_and_exits_1(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "run.mcap"
    record_executive_run(path, capsys)
    bad = chunk_records(path)[3]
    overwrite(path, bad.offset + bad.length // 2, bytes(16))
    monkeypatch.setattr(cli, "SUBCOMMANDS", ("executive.cli.replay",))
    assert cli.main(["recover", str(path)]) == replay.EXIT_DAMAGED
    out = capsys.readouterr()
    [warning] = out.err.splitlines()
    assert warning.startswith(
        f"saytree recover: {path}: skipped 1 damaged chunk at byte offset {bad.offset} ("
    )
    copy = tmp_path / "run.recovered.mcap"
    assert out.out.endswith(f"-> {copy}\n")
    assert replay_main([str(copy)]) == 0  # the copy holds no damage
    assert capsys.readouterr().err == ""


@pytest.mark.parametrize("contents", [None, b"", b"not a recording at all", "directory"])
def test_recover_of_a_bad_file_is_one_line_and_exit_2(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
    contents: bytes | str | None,
) -> None:
    path = _bad_file(tmp_path, contents)
    monkeypatch.setattr(cli, "SUBCOMMANDS", ("executive.cli.replay",))
    assert cli.main(["recover", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"saytree recover: {path}: ")
    assert err.count("\n") == 1
    assert sorted(item.name for item in tmp_path.iterdir()) == ([] if contents is None else ["bad.mcap"])


def test_recover_help_names_the_options_and_exit_codes(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        replay_main(["--help"], command="recover")
    out = capsys.readouterr().out
    assert "-o OUT.mcap, --output OUT.mcap" in out
    assert "--force" in out
    assert "1 damaged chunks skipped" in " ".join(out.split())
