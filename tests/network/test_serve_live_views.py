"""``saytree serve --foxglove --groot2``: the network's robot shown live in Foxglove and Groot2.

The server runs as a user starts it, in its own process; a Foxglove WebSocket client and a Groot2
client (both written from the protocols in the surface tests) connect to the ports it names, and
SIGINT ends it cleanly. Waits are bounded reads of the process's output, never a pace.
"""

from __future__ import annotations

import os
import re
import selectors
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("zenoh")
pytest.importorskip("foxglove")
pytest.importorskip("zmq")

from tests.surfaces.test_foxglove_live import FoxgloveClient
from tests.surfaces.test_groot2 import Groot2Client

REPO = Path(__file__).resolve().parents[2]
PATIENCE = 60.0  # [s] a bound on every wait, never a pace
FOXGLOVE_LINE = r"ws://127\.0\.0\.1:(\d+)"
GROOT2_LINE = r"Groot2: monitor mode, connect to \S+ port (\d+)"


def _lines_until(process: subprocess.Popen[str], wanted: list[str]) -> dict[str, re.Match[str]]:
    """Read the process's stderr and stdout until a line matches each pattern."""
    found: dict[str, re.Match[str]] = {}
    selector = selectors.DefaultSelector()
    assert process.stdout is not None and process.stderr is not None
    selector.register(process.stdout, selectors.EVENT_READ)
    selector.register(process.stderr, selectors.EVENT_READ)
    seen: list[str] = []
    deadline = time.monotonic() + PATIENCE
    while len(found) < len(wanted) and time.monotonic() < deadline:
        for key, _ in selector.select(timeout=1.0):
            line = key.fileobj.readline()  # type: ignore[union-attr]
            if not line:
                continue
            seen.append(line)
            for pattern in wanted:
                if pattern not in found and (match := re.search(pattern, line)):
                    found[pattern] = match
        if process.poll() is not None:
            break
    assert len(found) == len(wanted), seen
    return found


def test_serve_publishes_the_robot_to_foxglove_and_its_tree_to_groot2() -> None:
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")])}
    process = subprocess.Popen(
        [
            sys.executable, "-m", "executive.cli", "serve", "--robot-id", "shown", "--quiet",
            "--listen", "tcp/127.0.0.1:0", "--foxglove", "127.0.0.1:0", "--groot2", "0",
        ],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, cwd=REPO,
    )  # fmt: skip
    try:
        found = _lines_until(process, [FOXGLOVE_LINE, GROOT2_LINE, r"^ready:"])
        client = FoxgloveClient("127.0.0.1", int(found[FOXGLOVE_LINE].group(1)))
        deadline = time.monotonic() + PATIENCE
        while "/tf" not in client.channels and time.monotonic() < deadline:
            client.pump(timeout=1.0)
        client.subscribe(["/tf", "/scene"])
        while not (client.received["/tf"] and client.received["/scene"]) and time.monotonic() < deadline:
            client.pump(timeout=1.0)
        assert client.received["/tf"] and client.received["/scene"]
        client.close()
        groot2 = Groot2Client(f"tcp://127.0.0.1:{found[GROOT2_LINE].group(1)}")
        try:
            _, document = groot2.tree()
            assert document.find(".//BehaviorTree") is not None
        finally:
            groot2.close()
        process.send_signal(signal.SIGINT)
        assert process.wait(timeout=PATIENCE) == 0
    finally:
        process.kill()
        process.wait()
