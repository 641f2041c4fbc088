"""``--joint-rate HZ`` wherever a recording is made: ``saytree run``, ``repl`` (and its ``:record``), ``serve``.

Each surface records the same run twice, with every tick and at :data:`RATE`. The full recording
has one ``/joint_states`` a tick; its first and last give the recorded sim time, over which the
thinned one keeps what :data:`RATE` gives (the first tick's, then one a period). Runs are
tick-exact (``--no-realtime``, a fixed number of serve ticks), so both recordings cover the same
ticks.
"""

from __future__ import annotations

import io
import itertools
import math
from collections.abc import Callable
from pathlib import Path

import pytest

from executive import cli
from executive.network import MISSING_MESSAGE
from executive.recording import is_complete, read_messages

RATE = 10.0  # [Hz]
DT = 0.01  # [s] the executive's tick at its default 100 Hz
COMMAND = "turn left a bit"  # a second or so of motion, then idle

Record = Callable[[Path, float | None], None]
"""Make a recording at ``path`` with this joint rate [Hz] (``None``: the option left out)."""


def rate_option(rate: float | None) -> tuple[str, ...]:
    return ("--joint-rate", f"{rate:g}") if rate is not None else ()


def joint_state_times(path: Path) -> list[float]:
    assert is_complete(path), path
    return [m.log_time for m in read_messages(path) if m.topic == "/joint_states"]


def check_rates(record: Record, tmp_path: Path, *, ticks: int | None = None) -> None:
    """Record every tick and at ``RATE``; check each recording's ``/joint_states`` count."""
    full, thin = tmp_path / "full.mcap", tmp_path / "thin.mcap"
    record(full, None)
    record(thin, RATE)

    every = joint_state_times(full)
    assert len(every) > 1
    assert all(b - a == pytest.approx(DT, abs=1e-6) for a, b in itertools.pairwise(every))
    if ticks is not None:
        assert len(every) == ticks
    sim_time = every[-1] - every[0]  # [s] recorded, first tick to last
    assert sim_time >= 0.5  # long enough for the rate to show
    assert len(every) == round(sim_time / DT) + 1  # one per tick

    thinned = joint_state_times(thin)
    assert len(thinned) == math.floor(sim_time * RATE + 1e-6) + 1
    assert thinned[0] == pytest.approx(every[0])
    assert all(b - a == pytest.approx(1.0 / RATE, abs=1e-6) for a, b in itertools.pairwise(thinned))


# -- saytree run ------------------------------------------------------------------------------------------


def test_run_records_joint_states_at_the_joint_rate(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    mission = tmp_path / "turn.yaml"
    mission.write_text(f'steps:\n  - command: "{COMMAND}"\n    expect: succeeded\n', encoding="utf-8")

    def record(path: Path, rate: float | None) -> None:
        assert cli.main(["run", str(mission), "--quiet", "--record", str(path), *rate_option(rate)]) == 0
        assert f"recording: {path}" in capsys.readouterr().out

    check_rates(record, tmp_path)


# -- saytree repl -----------------------------------------------------------------------------------------


def repl(argv: list[str], lines: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Run ``saytree repl --no-realtime`` in-process on piped lines."""
    monkeypatch.setattr("sys.stdin", io.StringIO(lines))
    history = str(tmp_path / "history")
    assert cli.main(["repl", "--no-realtime", "--history", history, *argv]) == 0


def test_repl_records_joint_states_at_the_joint_rate(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    def record(path: Path, rate: float | None) -> None:
        repl(["--record", str(path), *rate_option(rate)], f"{COMMAND}\n", tmp_path, monkeypatch)
        assert f"recording saved: {path}" in capsys.readouterr().out

    check_rates(record, tmp_path)


def test_the_repls_record_command_keeps_the_joint_rate(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    def record(path: Path, rate: float | None) -> None:
        repl([*rate_option(rate)], f":record {path}\n{COMMAND}\n:record off\n", tmp_path, monkeypatch)
        assert f"recording saved: {path}" in capsys.readouterr().out

    check_rates(record, tmp_path)


def test_a_repl_made_in_python_refuses_a_rate_that_is_not_positive() -> None:
    from executive.errors import UsageError
    from executive.repl import Repl, ReplOptions

    with pytest.raises(UsageError, match="--joint-rate must be > 0 Hz, got 0"):
        Repl(ReplOptions(realtime=False, joint_rate=0.0), out=io.StringIO())


# -- saytree serve ----------------------------------------------------------------------------------------

SERVE_TICKS = 100  # 1 s of sim time, paced to the wall clock


def test_serve_records_joint_states_at_the_joint_rate(tmp_path: Path) -> None:
    pytest.importorskip("zenoh", reason=MISSING_MESSAGE)
    from executive.network.server import RobotServer, ServeOptions
    from executive.network.testing import free_port

    def record(path: Path, rate: float | None) -> None:
        server = RobotServer(
            ServeOptions(
                robot_id="r1",
                listen=(f"tcp/127.0.0.1:{free_port()}",),
                record=str(path),
                joint_rate=rate,
            )
        )
        server.run(ticks=SERVE_TICKS)  # closes the server and its recording

    check_rates(record, tmp_path, ticks=SERVE_TICKS)


# -- a rate that is not positive --------------------------------------------------------------------------


@pytest.mark.parametrize(
    "argv",
    [
        ["demo"],
        ["run", "mission.yaml"],
        ["repl"],
        ["serve", "--robot-id", "r1"],
    ],
    ids=lambda argv: argv[0],
)
@pytest.mark.parametrize("rate", ["0", "-5"])
def test_a_joint_rate_that_is_not_positive_is_a_usage_error(
    argv: list[str], rate: str, capsys: pytest.CaptureFixture[str]
) -> None:
    with pytest.raises(SystemExit) as done:
        cli.main([*argv, "--joint-rate", rate])
    assert done.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith(f"usage: saytree {argv[0]} ")
    assert f"error: argument --joint-rate: must be > 0 Hz, got {rate}" in err
    assert "Traceback" not in err
