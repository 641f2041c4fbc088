"""A robot served on loopback, flooded with queries and commands by another client.

The flood runs in a child process (:class:`FloodProcess`) against a ``saytree serve`` child
process, while an operator drives the robot from this one. Nothing here times the wall clock:
the stop's latency is counted in the executive's ticks (the tick a command arrived in is on its
statuses), and the deadlines are only there so that a hung server fails instead of hanging.
"""

from __future__ import annotations

import signal
import subprocess
import time
from collections import Counter
from collections.abc import Iterator
from typing import Any

import pytest

from executive.network import MISSING_MESSAGE

zenoh = pytest.importorskip("zenoh", reason=MISSING_MESSAGE)

from executive.network.client import CommandWatch, RobotClient  # noqa: E402
from executive.network.testing import FloodProcess, ServeProcess  # noqa: E402

TIMEOUT = 60.0  # [s] generous: a hung server fails, a slow machine passes
FLOOD = ("xml", "xml", "xml", "status", "xml", "xml", "xml", "command", "xml", "tree", "xml", "garbage")
"""Mostly what costs a robot most to answer: its live tree as XML."""
BRAKE_TICKS = (
    1  # a stop received while tick k runs (received_tick k) is submitted after it and braked on in k + 1
)


@pytest.fixture
def robot() -> Iterator[ServeProcess]:
    with ServeProcess("r1", args=("--quiet",)) as server:
        yield server


@pytest.fixture
def operator(robot: ServeProcess) -> Iterator[RobotClient]:
    with RobotClient(connect=[robot.endpoint]) as console:
        assert console.wait_for("r1", timeout=TIMEOUT) is not None, robot.log()
        yield console


def follow(watch: CommandWatch, until: set[str], timeout: float = TIMEOUT) -> list[dict[str, Any]]:
    """Return the command's statuses up to the first one in ``until`` (or all, on a deadline)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        message = watch.next(timeout=max(0.0, deadline - time.monotonic()))
        if message is not None and message["status"] in until:
            break
    return watch.history


def status_after_flood(operator: RobotClient) -> dict[str, Any]:
    """The robot's status, asked again until it answers (a flood may have just filled its ring)."""
    deadline = time.monotonic() + TIMEOUT
    while time.monotonic() < deadline:
        status = operator.status("r1", timeout=2.0)
        if status is not None:
            return status
    raise AssertionError("the robot does not answer its status query any more")


def test_a_stop_brakes_in_the_next_tick_however_hard_the_robot_is_flooded(
    robot: ServeProcess, operator: RobotClient
) -> None:
    base = operator.subscribe("r1", "base")
    operator.wait_for("r1")
    drive = operator.send("r1", "go to the bedroom", command_id="drive")
    follow(drive, {"executing"})
    deadline = time.monotonic() + TIMEOUT
    while time.monotonic() < deadline:  # it moves
        message = base.get(timeout=1.0)
        if message is not None and abs(message["vx"]) + abs(message["vyaw"]) > 0.05:
            break
    with FloodProcess(robot.endpoint, "r1", kinds=FLOOD) as flood:
        halt = operator.send("r1", "stop", command_id="halt")
        history = follow(halt, {"stopped", "succeeded"})
        sent = flood.stop()
    assert history and history[-1]["status"] == "stopped", (history, robot.log())
    braking = next(m for m in history if m["message"].startswith("braking"))
    assert braking["tick"] - braking["received_tick"] <= BRAKE_TICKS
    assert braking["message"].endswith(f"tick {braking['tick']}")
    assert follow(drive, {"stopped", "succeeded", "failed"})[-1]["status"] == "stopped"
    assert sum(sent.values()) >= 1000  # the flood did reach the robot

    last = operator.send("r1", "stop")  # the flood's last commands may have started meanwhile
    assert follow(last, {"stopped", "succeeded"})[-1]["status"] == "stopped"
    status = status_after_flood(operator)
    assert status["state"] == "idle"
    assert status["base"]["v"] == 0.0
    commands = status["network"]["commands"]
    assert commands["peak_waiting"] <= commands["inbox_limit"]
    assert commands["peak_waiting_stops"] <= commands["stop_limit"]
    assert commands["refused"] + commands["dropped"] > 0  # the flood's commands were turned away
    queries = status["network"]["queries"]
    assert queries["status"]["answered"] + queries["tree"]["answered"] > 0


def test_a_burst_of_commands_is_handed_to_the_executive_a_few_a_tick(
    robot: ServeProcess, operator: RobotClient
) -> None:
    statuses = operator.subscribe("r1", "action_status", lambda m: str(m["id"]).startswith("burst-"))
    operator.wait_for("r1")
    ids = [f"burst-{i}" for i in range(1000)]
    for command_id in ids:
        operator.publish_command("r1", "turn left a bit", command_id=command_id)
    first: dict[str, dict[str, Any]] = {}
    deadline = time.monotonic() + TIMEOUT
    while len(first) < len(ids) and time.monotonic() < deadline:
        message = statuses.get(timeout=1.0)
        if message is not None:
            first.setdefault(message["id"], message)
    assert set(first) == set(ids), robot.log()  # every command got an answer
    queued = [m for m in first.values() if m["status"] == "queued"]
    refused = [m for m in first.values() if m["status"] == "rejected"]
    assert len(queued) + len(refused) == len(ids)
    assert max(Counter(m["tick"] for m in queued).values()) <= 8  # a few a tick, never all at once
    assert any("rate limit" in m["message"] for m in refused)
    assert all("rate limit" in m["message"] or "queue full" in m["message"] for m in refused)

    halt = operator.send("r1", "stop")  # a stop is never rate-limited
    final = halt.wait(TIMEOUT)
    assert final is not None and final["status"] == "stopped", halt.history
    assert (status_after_flood(operator))["state"] == "idle"


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_serve_exits_cleanly_on_a_signal_during_a_flood(sig: signal.Signals) -> None:
    with ServeProcess("r1", args=("--quiet",)) as server, FloodProcess(server.endpoint, "r1", kinds=FLOOD):
        assert server.process is not None
        server.process.send_signal(sig)
        try:
            code = server.process.wait(TIMEOUT)
        except subprocess.TimeoutExpired:
            pytest.fail(f"serve did not exit within {TIMEOUT:g} s of {sig.name}:\n{server.log()}")
        assert code == 0, server.log()
        assert "Traceback" not in server.log()
