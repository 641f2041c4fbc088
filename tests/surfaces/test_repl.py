"""``saytree repl``: driven through a pseudo-terminal, through a pipe, and in-process.

The terminal tests read the REPL as a terminal would (:mod:`tests.surfaces.terminal`): status
lines from what was printed, the toolbar from the screen's bottom row, cursor position requests
answered with the real position. They run the simulation as fast as it goes (``--no-realtime``)
and never depend on how fast the machine is: a command that must still be running when a key
is pressed is one that never ends by itself (``follow alice``). Every wait is on text, never on
time (Up, to recall a line, is pressed again every half second until the history has loaded).
"""

from __future__ import annotations

import io
import json
import os
import re
import subprocess
import sys
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from prompt_toolkit.completion import CompleteEvent
from prompt_toolkit.document import Document
from py_trees.common import Status

from executive.errors import InputFileError
from executive.recording import is_complete, read_messages
from executive.repl import (
    COLON_COMMANDS,
    Repl,
    ReplCompleter,
    ReplOptions,
    RobotView,
    default_history_path,
    format_toolbar,
    load_detections,
    scene_vocabulary,
)
from executive.runtime import Executive
from primitives.world import MAX_DETECTIONS, Scene
from tests.surfaces.terminal import TIMEOUT, Screen, Terminal

ROOT = Path(__file__).resolve().parents[2]
HOME = Scene.builtin("home")
ENDLESS = "follow alice"  # runs until it is stopped, however fast the simulation goes


def xy(*values: float) -> str:
    """A position as the REPL prints it, as a regular expression."""
    return re.escape("(" + ", ".join(f"{v:.2f}" for v in values) + ")")


def status(command: str, state: str, message: str = "") -> str:
    """A status line (``[  1.23 s] cmd-1 stopped     stopped: braked to rest``), as a regular expression.

    Anchored on the sim-time stamp, so that the toolbar's ``cmd-1 executing step 1/1`` is no match.
    """
    return rf"\[ *\d+\.\d\d s\] {command} +{state}\b" + (rf" +{message}" if message else "")


KITCHEN = xy(*HOME.places["kitchen"].pose[:2])  # where "go to the kitchen" ends
START = xy(*HOME.robot_pose[:2])


@pytest.fixture
def terminal(tmp_path: Path) -> Iterator[Callable[..., Terminal]]:
    started: list[Terminal] = []

    def start(*args: str) -> Terminal:
        environment = dict(os.environ, TERM="xterm")
        environment.pop("PROMPT_TOOLKIT_NO_CPR", None)
        argv = [sys.executable, "-m", "executive.cli", "repl", "--history", str(tmp_path / "history"), *args]
        term = Terminal(argv, ROOT, environment)
        started.append(term)
        term.expect_prompt()
        return term

    yield start
    for term in started:
        term.close()


def piped(text: str, *args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "executive.cli", "repl", *args],
        input=text,
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=dict(os.environ, **(env or {})),
        timeout=TIMEOUT * 2,
        check=False,
    )


def run_lines(text: str, **options: object) -> str:
    """Run the REPL in-process on piped lines; return what it printed."""
    out = io.StringIO()
    repl = Repl(ReplOptions(realtime=False, **options), out=out)  # type: ignore[arg-type]
    assert repl.run(stdin=io.StringIO(text)) == 0
    return out.getvalue()


# -- through a terminal -------------------------------------------------------------------------------


def test_command_succeeds_with_status_lines_and_toolbar(terminal: Callable[..., Terminal]) -> None:
    term = terminal("--no-realtime")
    term.line("go to the kitchen")
    term.expect(status("cmd-1", "queued"))
    term.expect(status("cmd-1", "executing", "executing step 1/1: move"))
    term.expect(status("cmd-1", "succeeded"))
    term.expect_toolbar(rf"base {KITCHEN} .* idle │ queue 0")  # the toolbar follows the robot
    term.line(":quit")
    assert term.wait_exit() == 0


def test_stop_ends_the_running_command(terminal: Callable[..., Terminal]) -> None:
    term = terminal("--no-realtime")
    term.line(ENDLESS)
    term.expect(status("cmd-1", "executing"))
    term.line("stop")
    term.expect(status("cmd-2", "executing", "stop requested"))
    term.expect(status("cmd-1", "stopped", "stopped: braked to rest"))
    term.expect(status("cmd-2", "stopped", "at rest"))
    term.line(":world")
    term.expect(r"robot +\([0-9., -]+\) yaw -?\d+° in \w+, -?0\.00 m/s")  # at rest
    term.control("d")
    assert term.wait_exit() == 0


def test_ctrl_c_stops_the_robot(terminal: Callable[..., Terminal]) -> None:
    term = terminal("--no-realtime")
    term.line(ENDLESS)
    term.expect(status("cmd-1", "executing"))
    term.control("c")
    term.expect(r"\^C stop requested")
    term.expect(status("cmd-1", "stopped", "stopped: braked to rest"))
    term.expect_toolbar(r"idle │ queue 0")
    term.control("c")
    term.expect(r"\^C nothing is running")
    term.line(":quit")
    assert term.wait_exit() == 0


def test_ctrl_d_pressed_while_a_long_listing_prints_leaves(
    terminal: Callable[..., Terminal], tmp_path: Path
) -> None:
    # A listing far longer than the pseudo-terminal holds: the REPL is still writing it when
    # the key arrives, and a key must reach the prompt then as at any other moment.
    seen = tmp_path / "seen.json"
    labels = [f"cup-{i:04d}-on-the-kitchen-table" for i in range(MAX_DETECTIONS)]
    seen.write_text(json.dumps([{"label": label, "confidence": 0.5} for label in labels]), encoding="utf-8")
    term = terminal("--no-realtime")
    term.line(f":vision {seen}")
    term.expect(rf"vision: {MAX_DETECTIONS} detections from")
    term.line(":world")
    term.expect(r"vision +cup-0000")  # the listing has begun; some 40 kB are still to come
    term.control("d")
    term.expect(rf"{labels[-1]} \(0\.50\)")  # the listing arrives whole
    assert term.wait_exit() == 0


def test_tree_shows_the_running_command(terminal: Callable[..., Terminal]) -> None:
    term = terminal("--no-realtime")
    term.line(":tree")
    term.expect(r"STOP requested\?")
    term.expect(r"Idle")
    term.line(ENDLESS)
    term.expect(status("cmd-1", "executing"))
    term.line(":tree")
    term.expect(rf"cmd-1: {ENDLESS}")
    term.control("c")
    term.expect(status("cmd-1", "stopped"))
    term.line(":quit")
    assert term.wait_exit() == 0


def test_clarification_takes_the_answer(terminal: Callable[..., Terminal]) -> None:
    term = terminal("--no-realtime")
    term.line("pick up the cup")
    term.expect(status("cmd-1", "clarify"))
    term.expect(r"could be: .*red_cup.*blue_cup|could be: .*blue_cup.*red_cup")
    term.expect_prompt(r"answer>")
    term.line("the red one")
    term.expect(status("cmd-2", "executing", r"executing step 1/\d+: grasp red_cup"))
    term.expect(status("cmd-2", "succeeded"))
    term.expect_toolbar(r"right: red_cup|left: red_cup")  # the cup is in a hand
    term.line(":quit")
    assert term.wait_exit() == 0


def test_bad_vision_file_is_one_line_and_the_repl_goes_on(
    terminal: Callable[..., Terminal], tmp_path: Path
) -> None:
    bad = tmp_path / "vision.yaml"
    bad.write_text("detections:\n  - {label: cup, confidence: 7}\n", encoding="utf-8")
    term = terminal("--no-realtime")
    term.line(f":vision {bad}")
    term.expect(r"error: .*vision\.yaml: detections\[0\]\.confidence: must be ≤ 1")
    term.line(":status")
    term.expect(r"sim time")
    term.line(":quit")
    assert term.wait_exit() == 0
    assert "Traceback" not in term.screen.log


def test_ctrl_d_closes_the_recording_and_history_survives(
    terminal: Callable[..., Terminal], tmp_path: Path
) -> None:
    recording = tmp_path / "run.mcap"
    term = terminal("--no-realtime", "--record", str(recording))
    term.line("go to the kitchen")
    term.expect(status("cmd-1", "succeeded"))
    term.control("d")
    term.expect(r"recording saved: .*run\.mcap")
    assert term.wait_exit() == 0
    assert is_complete(recording)
    assert "go to the kitchen" in (tmp_path / "history").read_text(encoding="utf-8")

    again = terminal("--no-realtime")
    again.recall("go to the kitchen")
    again.line("")
    again.expect(status("cmd-1", "executing", "executing step 1/1: move target=kitchen"))
    again.line(":quit")
    assert again.wait_exit() == 0


def test_tab_completes_and_world_lists_robot_objects_and_people(terminal: Callable[..., Terminal]) -> None:
    term = terminal("--no-realtime")
    term.keys(":wor\t")
    term.expect_prompt(r"saytree> :world\b")
    term.keys("\r")
    cup, alice = HOME.obj("red_cup"), HOME.person("alice")
    term.expect(rf"robot +{START} yaw -?\d+° in {HOME.room_at(*HOME.robot_pose[:2])}")
    term.expect(rf"red_cup +on kitchen_table +{xy(*cup.position)}")
    term.expect(rf"alice +{xy(*alice.position)} in {HOME.room_at(*alice.position)}")
    term.keys("go to the bedr\t")
    term.expect_prompt(r"saytree> go to the bedroom\b")
    term.control("c")  # drop the line
    term.expect_prompt(r"saytree>$")
    term.line(":quit")
    assert term.wait_exit() == 0


# -- through a pipe ---------------------------------------------------------------------------------------


def test_piped_stdin_runs_each_command_to_its_end() -> None:
    result = piped("go to the kitchen\n:world\n:quit\n", "--no-realtime")
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "> go to the kitchen" in out
    assert re.search(r"cmd-1 +succeeded", out)
    # :world was read only once the command had ended: the robot is in the kitchen by then.
    assert re.search(rf"robot +{KITCHEN} yaw -?\d+° in kitchen", out)
    assert "Traceback" not in result.stderr


def test_piped_end_of_input_exits_cleanly(tmp_path: Path) -> None:
    recording = tmp_path / "piped.mcap"
    result = piped("go to the kitchen\n", "--no-realtime", "--record", str(recording))
    assert result.returncode == 0, result.stderr
    assert "recording saved" in result.stdout
    assert is_complete(recording)


def test_piped_bad_option_is_a_usage_error() -> None:
    result = piped("", "--rate-scale", "0")
    assert result.returncode == 2
    assert "rate-scale" in result.stderr
    assert "Traceback" not in result.stderr


# -- in-process, line by line ---------------------------------------------------------------------------


def test_speech_is_printed_with_the_status_lines() -> None:
    out = run_lines("say hello to alice\n")
    lines = out.splitlines()
    spoken = lines.index("  robot → alice: hello")
    executing = next(i for i, line in enumerate(lines) if re.search(r"cmd-1 +executing", line))
    succeeded = next(i for i, line in enumerate(lines) if re.search(r"cmd-1 +succeeded", line))
    assert executing < spoken < succeeded


def test_a_stop_between_two_ticks_brakes_in_the_next_one() -> None:
    repl = Repl(ReplOptions(realtime=True, rate_scale=2.0), out=io.StringIO())
    repl.ticker.start()
    ticks: dict[str, int] = {}

    def stop_once_moving(ex: Executive) -> bool:
        # Evaluated between two ticks, where the ticker also runs the prompt's calls.
        if "stop" not in ticks:
            if not ex.at_rest():
                ex.request_stop()
                ticks["stop"] = ex.tick_count
            return False
        if ex.root.stop_branch.status in (Status.RUNNING, Status.SUCCESS):
            ticks["braking"] = ex.tick_count
            return True
        return False

    try:
        repl.handle_line("go to the bedroom")
        assert repl.ticker.wait_until(stop_once_moving, 30.0)
        assert ticks["braking"] == ticks["stop"] + 1
    finally:
        repl.shutdown()


def test_ctrl_c_is_acknowledged_before_the_robot_reports_it_stopped(monkeypatch: pytest.MonkeyPatch) -> None:
    out = io.StringIO()
    repl = Repl(ReplOptions(realtime=False), out=out)
    repl.ticker.start()
    try:
        handle = repl.submit(ENDLESS)
        assert handle is not None
        assert repl.ticker.wait_until(lambda ex: not ex.at_rest(), 30.0)
        call = repl.ticker.call
        lagged: list[bool] = []

        def call_then_lag(fn: Callable[[Executive], object]) -> object:
            result = call(fn)
            if not lagged:  # the prompt's thread runs again only once the robot is at rest
                lagged.append(True)
                assert repl.ticker.wait_until(lambda ex: handle.done, 30.0)
            return result

        monkeypatch.setattr(repl.ticker, "call", call_then_lag)
        repl.interrupt()
    finally:
        repl.shutdown()
    lines = out.getvalue().splitlines()
    stopped = next(i for i, line in enumerate(lines) if re.search(status("cmd-1", "stopped"), line))
    assert lines.index("^C stop requested") < stopped, out.getvalue()


def test_clarification_piped() -> None:
    out = run_lines("pick up the cup\nthe red one\n")
    assert re.search(r"cmd-1 +clarify", out)
    assert "answer> the red one" in out
    assert re.search(r"cmd-2 +succeeded", out)


@pytest.mark.parametrize(
    ("content", "name", "problem"),
    [
        ("detections: [{label: cup, confidence: 7}]\n", "v.yaml", r"detections\[0\]\.confidence"),
        ("- {label: cup, id: no_such_thing}\n", "v.yaml", r"detections\[0\]\.id: no entity"),
        ("detections: {label: cup}\n", "v.yaml", r"v\.yaml: detections: expected"),
        ("seen: []\n", "v.yaml", r"v\.yaml: seen: unknown key"),
        ("detections: [\n", "v.yaml", r"v\.yaml: not valid YAML"),
        ('{"detections": [}', "v.json", r"v\.json: not valid JSON"),
    ],
)
def test_bad_vision_files(tmp_path: Path, content: str, name: str, problem: str) -> None:
    file = tmp_path / name
    file.write_text(content, encoding="utf-8")
    out = run_lines(f":vision {file}\n:status\n")
    errors = [line for line in out.splitlines() if line.startswith("error:")]
    assert len(errors) == 1 and re.search(problem, errors[0]), out
    assert "sim time" in out  # the REPL went on


def test_vision_file_is_loaded(tmp_path: Path) -> None:
    file = tmp_path / "seen.json"
    file.write_text(json.dumps({"detections": [{"label": "cup", "confidence": 0.9, "id": "blue_cup"}]}))
    out = run_lines(f":vision {file}\n:world\n:vision off\n")
    assert "vision: 1 detection from" in out
    assert "cup=blue_cup (0.90)" in out
    assert "vision cleared" in out


def test_missing_vision_file() -> None:
    out = run_lines(":vision /no/such/file.yaml\n")
    assert "error: /no/such/file.yaml: cannot read" in out


def test_record_at_run_time(tmp_path: Path) -> None:
    file = tmp_path / "live.mcap"
    out = run_lines(f":record {file}\n:record {file}\ngo to the kitchen\n:record off\n:record off\n")
    assert f"recording to {file}" in out
    assert "already recording" in out
    assert "recording saved" in out and "not recording" in out
    assert is_complete(file)
    topics = {m.topic for m in read_messages(file)}
    assert {"/language/command", "/language/action_status", "/tree/snapshot", "/robot/base"} <= topics


def test_dump_formats(tmp_path: Path) -> None:
    dot = tmp_path / "my tree.dot"
    out = run_lines(f':dump json\n:dump dot "{dot}"\n:dump svg\n:dump gif\n:dump\n:dump dot "open\n')
    assert '"nodes"' in out
    assert dot.read_text(encoding="utf-8").startswith("digraph")
    assert "svg is an image: give a file" in out
    assert "unknown format 'gif'" in out
    assert "usage: :dump FORMAT [FILE]" in out
    assert "error: :dump: No closing quotation" in out


def test_dump_without_graphviz(tmp_path: Path) -> None:
    empty = tmp_path / "bin"
    empty.mkdir()
    result = piped(f":dump png {tmp_path / 't.png'}\n:quit\n", "--no-realtime", env={"PATH": str(empty)})
    assert result.returncode == 0, result.stderr
    assert "Graphviz 'dot' not found" in result.stdout
    assert not (tmp_path / "t.png").exists()


def test_unknown_colon_command() -> None:
    out = run_lines(":foo\n:tre\n:help\n")
    assert "unknown command ':foo'" in out
    assert "did you mean :tree?" in out
    for command in COLON_COMMANDS:
        assert command in out


def test_scene_switch(tmp_path: Path) -> None:
    data = Scene.builtin("home").to_dict()
    data["name"] = "flat"
    data["people"] = []
    file = tmp_path / "flat.json"
    file.write_text(json.dumps(data), encoding="utf-8")
    bad = tmp_path / "bad.yaml"
    bad.write_text("places: [{id: x}]\n", encoding="utf-8")
    out = run_lines(f"go to the kitchen\n:scene {bad}\n:scene {file}\n:world\n:status\n")
    assert re.search(r"error: .*bad\.yaml: places\[0\]", out)
    assert "scene flat from" in out
    world = out.split("scene flat from", 1)[1]
    assert re.search(rf"robot +{START}", world)  # a fresh start
    assert "alice" not in world


def test_scene_switch_refused_while_running() -> None:
    out = io.StringIO()
    repl = Repl(ReplOptions(realtime=False), out=out)
    repl.ticker.start()
    try:
        repl.handle_line(ENDLESS)
        repl.handle_line(":scene home")
        assert re.search(r"error: cmd-1 is still (queued|executing); say stop", out.getvalue())
    finally:
        repl.shutdown()
    assert re.search(r"cmd-1 +stopped", out.getvalue())


# -- pieces -----------------------------------------------------------------------------------------------


def completions(text: str) -> list[str]:
    completer = ReplCompleter(lambda: scene_vocabulary(Scene.builtin("home")))
    return [
        c.text for c in completer.get_completions(Document(text), CompleteEvent(completion_requested=True))
    ]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("pi", "pick up"),
        ("go to the kit", "kitchen"),
        ("put it on the kitchen t", "kitchen table"),
        ("bring me the red c", "red cup"),
        ("follow al", "alice"),
        (":tr", ":tree"),
        (":dump s", "svg"),
        (":record o", "off"),
        (":scene ho", "home"),
    ],
)
def test_completion(text: str, expected: str) -> None:
    assert expected in completions(text)


def test_completion_offers_verbs_first_and_names_later() -> None:
    assert "go to" in completions("")
    assert "kitchen" not in completions("")
    assert "kitchen" in completions("go to the ")
    assert "cancel" not in completions("pick up the c")
    assert "cup" in completions("pick up the c")
    assert "put" in completions("pick up the cup and pu")


def test_toolbar_text() -> None:
    view = RobotView(
        sim_time=3.25,
        x=1.5,
        y=2.0,
        yaw=1.5708,
        speed=0.4,
        hands=(("left", None), ("right", "red_cup")),
        command="cmd-2 executing step 2/3",
        queue=1,
        recording="/tmp/run.mcap",
    )
    text = format_toolbar(view)
    for part in (
        "t 3.2 s",
        "base (1.50, 2.00) 90° 0.40 m/s",
        "left: -",
        "right: red_cup",
        "cmd-2 executing step 2/3",
    ):
        assert part in text
    assert "queue 1" in text and "REC run.mcap" in text


def test_screen_shows_redraws_and_reports_the_cursor() -> None:
    screen = Screen(3, 30)
    assert screen.feed("saytree> \r\n\nt 0.1 s │ idle\x1b[") == []  # a sequence cut off mid-way
    assert screen.feed("6n") == ["\x1b[3;15R"]
    screen.feed("\x1b[0;7m\r\x1b[4C2\x1b[2A\r\x1b[9Cgo\x1b[0m")  # rewrite only the cells that change
    assert (screen.line(0), screen.line(-1), screen.cursor_line) == (
        "saytree> go",
        "t 0.2 s │ idle",
        "saytree> go",
    )
    assert screen.log == "saytree> \n\nt 0.1 s │ idle2go"


def test_history_location(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path))
    assert default_history_path() == tmp_path / "saytree" / "history"
    monkeypatch.delenv("XDG_STATE_HOME")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert default_history_path() == tmp_path / "home" / ".local" / "state" / "saytree" / "history"


def test_load_detections_shapes(tmp_path: Path) -> None:
    listed = tmp_path / "list.yaml"
    listed.write_text("- {label: cup, confidence: 0.5}\n", encoding="utf-8")
    assert load_detections(listed) == [{"label": "cup", "confidence": 0.5}]
    empty = tmp_path / "empty.yaml"
    empty.write_text("detections: []\n", encoding="utf-8")
    assert load_detections(empty) == []
    scalar = tmp_path / "scalar.yaml"
    scalar.write_text("7\n", encoding="utf-8")
    with pytest.raises(InputFileError, match=r"scalar\.yaml: detections: expected a list"):
        load_detections(scalar)
