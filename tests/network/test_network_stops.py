"""A stop said with more words stops a robot over the network too, in the tick after it arrives."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from executive.network import MISSING_MESSAGE

zenoh = pytest.importorskip("zenoh", reason=MISSING_MESSAGE)

from executive.network.client import RobotClient  # noqa: E402
from executive.network.testing import ServeProcess, free_ports  # noqa: E402
from executive.network.testing import first_message as until  # noqa: E402

TIMEOUT = 30.0  # [s] generous: nothing here is a timing assertion


@pytest.fixture(scope="module")
def robot() -> Iterator[ServeProcess]:
    (port,) = free_ports(1)
    server = ServeProcess("r7", port=port)
    try:
        server.launch()
        server.wait_ready()
        yield server
    finally:
        server.close()


@pytest.fixture(scope="module")
def client(robot: ServeProcess) -> Iterator[RobotClient]:
    with RobotClient(connect=[robot.endpoint]) as console:
        assert console.wait_for("r7", timeout=TIMEOUT) is not None, robot.log()
        yield console


@pytest.mark.parametrize(
    "text",
    [
        "stop! don't hit alice",
        "STOP! You're about to run over alice",
        "emergency stop, don't crash",
        "wait! not there",
    ],
)
def test_a_stop_with_more_words_brakes_the_robot_in_the_next_tick(client: RobotClient, text: str) -> None:
    statuses = client.subscribe("r7", "action_status")
    base = client.subscribe("r7", "base")
    drive = client.send("r7", "go to the bedroom")
    until(statuses, lambda m: m["id"] == drive.id and m["status"] == "executing")
    until(base, lambda m: abs(m["vx"]) + abs(m["vy"]) + abs(m["vyaw"]) > 0.05)
    said = client.send("r7", text)
    final = said.wait(timeout=TIMEOUT)
    assert final is not None and final["status"] == "stopped", final
    received = statuses.drain()
    mine = [m for m in received if m["id"] == said.id]
    requested = next(m for m in mine if m["message"].startswith("stop requested"))
    assert "not acted on" in requested["message"] or text.startswith("wait")
    braking = next(m for m in mine if m["message"].startswith("braking"))
    assert braking["message"].endswith(f"tick {requested['tick'] + 1}")
    if not any(m["id"] == drive.id and m["status"] == "stopped" for m in received):
        until(statuses, lambda m: m["id"] == drive.id and m["status"] == "stopped")
    status = client.status("r7") or {}
    assert status["state"] == "idle" and status["base"]["v"] == 0.0
