"""Run ``saytree serve`` in a child process on a free loopback port; flood it (tests, benchmarks).

``python -m executive.network.testing ENDPOINT ROBOT [--kinds ...]`` is the flood itself: one
Zenoh client that sends queries and commands as fast as it can until it is stopped (SIGTERM),
then prints how many it sent as one JSON object. :class:`FloodProcess` runs it.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from types import TracebackType
from typing import TYPE_CHECKING, Any, Self

from executive.errors import SaytreeError

if TYPE_CHECKING:
    from executive.network.client import Stream

FLOOD_KINDS = ("status", "tree", "xml", "command", "garbage")
"""What a flood sends: status queries, tree (json) and tree?format=xml queries, commands
(``turn left a bit``, one client, ids never reused), malformed payloads."""


def free_ports(count: int) -> list[int]:
    """Return ``count`` different TCP ports on 127.0.0.1 that nobody listens on right now."""
    sockets = [socket.socket(socket.AF_INET, socket.SOCK_STREAM) for _ in range(count)]
    try:
        for sock in sockets:
            sock.bind(("127.0.0.1", 0))  # all bound at once: the ports differ
        return [int(sock.getsockname()[1]) for sock in sockets]
    finally:
        for sock in sockets:
            sock.close()


def first_message(stream: Stream, match: Callable[[Any], bool], timeout: float = 30.0) -> Any:
    """Return the first message of a subscription that matches (wall-clock ``timeout`` [s], generous).

    Raises:
        AssertionError: None matched in time (a test's failure, not a timing assertion).
    """
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        message = stream.get(timeout=max(0.0, deadline - time.monotonic()))
        if message is not None and match(message):
            return message
    raise AssertionError("no matching message")


def _terminate(process: subprocess.Popen[bytes], timeout: float) -> int:
    """SIGTERM a child process, kill it if it has not exited within ``timeout`` [s]; its exit code."""
    if process.poll() is None:
        process.send_signal(signal.SIGTERM)
        try:
            process.wait(timeout)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait(timeout)
    return process.returncode


def _read(path: Path) -> str:
    """What a child process has written to its output file so far."""
    try:
        return path.read_text(encoding="utf-8", errors="replace")
    except FileNotFoundError:
        return ""


def _printed(
    process: subprocess.Popen[bytes], output: Callable[[], str], marker: str, timeout: float
) -> bool:
    """Wait until a child process prints ``marker``; ``False`` when it exits or ``timeout`` [s] passes."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if marker in output():
            return True
        if process.poll() is not None:
            return marker in output()
        time.sleep(0.05)
    return False


def free_port() -> int:
    """Return a TCP port on 127.0.0.1 that nobody listens on right now."""
    return free_ports(1)[0]


class ServeProcess:
    """``saytree serve --robot-id ID --listen tcp/127.0.0.1:PORT`` in a child process.

    The log goes to a file (``log_path``), so a chatty server never blocks on a full pipe.

    Args:
        robot_id: The robot's id.
        port: The port to listen on (default: a free one).
        args: More ``saytree serve`` arguments.
        listen: Pass ``--listen`` (``False`` when ``args`` hold a ``--zenoh-config`` that listens
            on ``port``).
        ready_timeout: Seconds to wait for the ready line [s].
    """

    def __init__(
        self,
        robot_id: str,
        *,
        port: int | None = None,
        args: tuple[str, ...] = (),
        listen: bool = True,
        ready_timeout: float = 60.0,
    ) -> None:
        self.robot_id = robot_id
        self.port = port if port is not None else free_port()
        self.endpoint = f"tcp/127.0.0.1:{self.port}"
        self.args = args
        self.listen = listen
        self.ready_timeout = ready_timeout
        self._log_dir = tempfile.TemporaryDirectory(prefix=f"saytree-serve-{robot_id}-")
        self.log_path = Path(self._log_dir.name) / "serve.log"
        self.process: subprocess.Popen[bytes] | None = None

    def launch(self) -> Self:
        """Start the server without waiting for it (see :meth:`wait_ready`)."""
        listen = ("--listen", self.endpoint) if self.listen else ()
        command = [
            sys.executable,
            "-m",
            "executive.cli",
            "serve",
            "--robot-id",
            self.robot_id,
            *listen,
            *self.args,
        ]
        env = {**os.environ, "PYTHONUNBUFFERED": "1"}
        with self.log_path.open("wb") as log:
            self.process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=env)
        return self

    def start(self) -> Self:
        """Start the server and wait until it is ready (:meth:`launch`, then :meth:`wait_ready`)."""
        return self.launch().wait_ready()

    def wait_ready(self) -> Self:
        """Wait for the server's ready line.

        Raises:
            SaytreeError: It exited or did not get ready in time (the log is in the message).
        """
        if self.process is None:
            self.launch()
        assert self.process is not None
        if _printed(self.process, self.log, "ready: robot", self.ready_timeout):
            return self
        log_text = self.log()
        self.stop()
        raise SaytreeError(f"saytree serve {self.robot_id} did not get ready:\n{log_text}")

    def log(self) -> str:
        """Return the server's log so far."""
        return _read(self.log_path)

    def stop(self, timeout: float = 10.0) -> int | None:
        """Ask the server to shut down (SIGTERM), kill it if it does not; return its exit code."""
        if self.process is None:
            return None
        return _terminate(self.process, timeout)

    def close(self) -> None:
        """Stop the server and remove its log."""
        self.stop()
        self._log_dir.cleanup()

    def __enter__(self) -> Self:
        return self.start()

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()


class FloodProcess:
    """A child process that floods a robot with queries and commands until stopped.

    Args:
        endpoint: Where the robot listens.
        robot_id: The robot.
        kinds: What to send, in turn (:data:`FLOOD_KINDS`).
        seconds: The flood stops by itself after this long [s] (a safety net).
    """

    def __init__(
        self, endpoint: str, robot_id: str, *, kinds: Sequence[str] = FLOOD_KINDS, seconds: float = 120.0
    ) -> None:
        self.endpoint = endpoint
        self.robot_id = robot_id
        self.kinds = tuple(kinds)
        self.seconds = seconds
        self._dir = tempfile.TemporaryDirectory(prefix="saytree-flood-")
        self.out_path = Path(self._dir.name) / "flood.out"
        self.process: subprocess.Popen[bytes] | None = None
        self.sent: dict[str, int] = {}

    def start(self, timeout: float = 60.0) -> Self:
        """Start flooding, and return once the first thousand messages are out.

        Raises:
            SaytreeError: The flood did not get going in time.
        """
        command = [
            sys.executable, "-m", "executive.network.testing", self.endpoint, self.robot_id,
            "--kinds", ",".join(self.kinds), "--seconds", str(self.seconds),
        ]  # fmt: skip
        with self.out_path.open("wb") as out:
            self.process = subprocess.Popen(command, stdout=out, stderr=subprocess.STDOUT)
        if _printed(self.process, self.output, "flooding", timeout):
            return self
        output = self.output()
        self.stop()
        raise SaytreeError(f"the flood did not start:\n{output}")

    def output(self) -> str:
        """Return what the flood printed so far."""
        return _read(self.out_path)

    def stop(self, timeout: float = 30.0) -> dict[str, int]:
        """Stop flooding; return how many of each kind were sent (empty if unknown)."""
        if self.process is not None:
            _terminate(self.process, timeout)
        for line in self.output().splitlines():
            if line.startswith("{"):
                self.sent = json.loads(line)
        return self.sent

    def close(self) -> None:
        """Stop flooding and remove the output."""
        self.stop()
        self._dir.cleanup()

    def __enter__(self) -> Self:
        return self.start()

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close()


def _flood(endpoint: str, robot_id: str, kinds: Sequence[str], seconds: float) -> dict[str, int]:
    """Send ``kinds`` in turn as fast as possible until SIGTERM or ``seconds`` [s] pass."""
    from executive.network.protocol import Keys
    from executive.network.session import make_config, open_session, require_zenoh

    zenoh = require_zenoh()
    stop = False

    def on_signal(*_: object) -> None:
        nonlocal stop
        stop = True

    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    session = open_session(make_config(connect=[endpoint]))
    try:
        deadline = time.monotonic() + 10.0
        while not session.info.peers_zid() and time.monotonic() < deadline:
            time.sleep(0.01)
        keys = Keys(robot_id)
        commands = session.declare_publisher(keys.commands, congestion_control=zenoh.CongestionControl.BLOCK)
        selectors = {
            "status": keys.status,
            "tree": f"{keys.tree}?format=json",
            "xml": f"{keys.tree}?format=xml",
        }
        sent = dict.fromkeys(kinds, 0)
        ignore = lambda reply: None  # noqa: E731
        end = time.monotonic() + seconds
        announced = False
        serial = 0
        while not stop and time.monotonic() < end:
            for kind in kinds:
                serial += 1
                if kind in selectors:
                    session.get(selectors[kind], ignore)
                elif kind == "command":
                    payload = {"id": f"flood-{serial}", "text": "turn left a bit", "client": "flood"}
                    commands.put(json.dumps(payload).encode())
                else:
                    commands.put(b'{"id": "flood-garbage", "text": 5' + b"}" * (serial % 3))
                sent[kind] += 1
            if not announced and serial >= 1000:
                announced = True
                print("flooding", flush=True)
        return sent
    finally:
        session.close()


def main(argv: list[str] | None = None) -> int:
    """Flood a robot (see the module docstring)."""
    parser = argparse.ArgumentParser(description="Flood a saytree robot with queries and commands.")
    parser.add_argument("endpoint")
    parser.add_argument("robot_id")
    parser.add_argument("--kinds", default=",".join(FLOOD_KINDS), help=f"of {', '.join(FLOOD_KINDS)}")
    parser.add_argument("--seconds", type=float, default=120.0)
    args = parser.parse_args(argv)
    kinds = [kind for kind in args.kinds.split(",") if kind]
    unknown = sorted(set(kinds) - set(FLOOD_KINDS))
    if unknown or not kinds:
        parser.error(f"--kinds: choose from {', '.join(FLOOD_KINDS)}")
    print(json.dumps(_flood(args.endpoint, args.robot_id, kinds, args.seconds)), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
