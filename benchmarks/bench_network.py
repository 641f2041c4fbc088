"""Network benchmark: command round trip and stop latency through Zenoh on loopback, then floods.

Starts ``saytree serve`` in a child process (100 Hz, real time) and a client in this one, then,
``N`` times: publish a short motion command and time until its ``executing`` status arrives
(command round trip); once it moves, publish ``stop`` and time until the stop's ``executing``
acknowledgement arrives (stop acknowledged), and until the status naming the tick in which the
STOP branch took over arrives (stop in effect: braking commanded).

Then the flood scenario, on a fresh server: ``--flooders`` child processes send status, tree and
tree-as-XML queries, commands and malformed payloads as fast as they can, while the robot drives
and is stopped ``--flood-stops`` times (latency in ticks, from the tick the stop arrived in to the
braking tick, and in wall time); then a burst of 1,000 commands from one client; then SIGTERM
while flooded (time to exit). Overruns (ticks that ended after their deadline) and the server's
resident memory are read before and after. Prints one JSON object.

Expected bound: stop in effect <= one tick period (10 ms) + two network trips; the command round
trip waits for the next tick too (a command starts in a tick). Under a flood: braking in the
tick after the stop arrived (<= 2 ticks), memory flat, exit within about a second.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import signal
import statistics
import sys
import time
from contextlib import ExitStack
from pathlib import Path
from typing import Any

import numpy as np

from executive.network import FINAL
from executive.network.client import RobotClient, Stream, new_command_id
from executive.network.session import MISSING_MESSAGE, ZenohMissingError, require_zenoh
from executive.network.testing import FLOOD_KINDS, FloodProcess, ServeProcess

ROBOT = "bench"
MOTION = "turn left a bit"


def _ms(values: list[float]) -> dict[str, float]:
    return {
        "median": round(statistics.median(values) * 1e3, 3),
        "p99": round(float(np.percentile(values, 99)) * 1e3, 3),
        "max": round(max(values) * 1e3, 3),
    }


class Statuses:
    """Every action_status message, by command id, with its arrival time."""

    def __init__(self, stream: Stream) -> None:
        self.stream = stream
        self.seen: dict[str, list[tuple[float, dict[str, Any]]]] = {}

    def until(self, command_id: str, match: Any, timeout: float = 10.0) -> tuple[float, dict[str, Any]]:
        """Return (arrival time, message) of the first message of ``command_id`` matching ``match``."""
        deadline = time.monotonic() + timeout
        while True:
            for arrived, message in self.seen.get(command_id, []):
                if match(message):
                    return arrived, message
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError(
                    f"{command_id}: no matching status in {timeout} s: {self.seen.get(command_id)}"
                )
            message = self.stream.get(timeout=left)
            if message is not None:
                self.seen.setdefault(message["id"], []).append((time.monotonic(), message))


def run(n: int) -> dict[str, Any]:
    round_trip: list[float] = []
    stop_ack: list[float] = []
    stop_effect: list[float] = []
    query: list[float] = []
    ack_to_effect: list[float] = []
    rng = random.Random(6)
    with ServeProcess(ROBOT, args=("--quiet",)) as server, RobotClient(connect=[server.endpoint]) as client:
        if client.wait_for(ROBOT, timeout=30.0) is None:
            raise RuntimeError("the robot does not answer")
        statuses = Statuses(client.subscribe(ROBOT, "action_status"))
        client.wait_for(ROBOT)  # the robot now knows the subscription
        for _ in range(n):
            t0 = time.monotonic()
            client.status(ROBOT)
            query.append(time.monotonic() - t0)
            time.sleep(rng.uniform(0.0, 0.01))  # sample every phase of the 10 ms tick
            move = new_command_id("bench")
            t0 = time.monotonic()
            client.publish_command(ROBOT, MOTION, command_id=move)
            arrived, _ = statuses.until(move, lambda m: m["status"] == "executing")
            round_trip.append(arrived - t0)
            time.sleep(0.05 + rng.uniform(0.0, 0.01))  # let it get going
            stop = new_command_id("bench")
            t0 = time.monotonic()
            client.publish_command(ROBOT, "stop", command_id=stop)
            acked, _ = statuses.until(stop, lambda m: m["status"] == "executing")
            stop_ack.append(acked - t0)
            arrived, _ = statuses.until(
                stop, lambda m: m["message"].startswith("braking") or m["status"] in FINAL
            )
            stop_effect.append(arrived - t0)
            ack_to_effect.append(arrived - acked)
            statuses.until(stop, lambda m: m["status"] in FINAL)
            statuses.until(move, lambda m: m["status"] in FINAL)
        overruns = (client.status(ROBOT) or {}).get("overruns")
    return {
        "benchmark": "network",
        "transport": "zenoh tcp loopback",
        "tick_rate_hz": 100,
        "samples": n,
        "command_round_trip_ms": _ms(round_trip),
        "stop_acknowledged_ms": _ms(stop_ack),
        "stop_in_effect_ms": _ms(stop_effect),
        "stop_acknowledged_to_in_effect_ms": _ms(ack_to_effect),
        "status_query_ms": _ms(query),
        "server_overruns": overruns,
        "notes": (
            "round trip: publish -> 'executing' status; stop acknowledged: publish stop -> its "
            "'executing' status; stop in effect: publish stop -> status of the tick whose STOP "
            "branch took over (bound: one tick period + network)"
        ),
    }


def _rss_mb(pid: int) -> float:
    """Resident memory of a process [MB] (Linux; NaN elsewhere)."""
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return round(int(line.split()[1]) / 1024, 1)
    except OSError:
        pass
    return float("nan")


def _status(client: RobotClient) -> dict[str, Any]:
    """The robot's status, asked until it answers (a flood may fill its query ring)."""
    deadline = time.monotonic() + 60.0
    while time.monotonic() < deadline:
        status = client.status(ROBOT, timeout=2.0)
        if status is not None:
            return status
    raise RuntimeError("the robot stopped answering its status query")


def flood(stops: int, flooders: int) -> dict[str, Any]:
    """Stops under a flood, a burst of commands, and SIGTERM under a flood."""
    stop_ticks: list[int] = []
    stop_wall: list[float] = []
    with ServeProcess(ROBOT, args=("--quiet",)) as server, RobotClient(connect=[server.endpoint]) as client:
        assert server.process is not None
        pid = server.process.pid
        if client.wait_for(ROBOT, timeout=30.0) is None:
            raise RuntimeError("the robot does not answer")
        statuses = Statuses(client.subscribe(ROBOT, "action_status"))
        client.wait_for(ROBOT)
        time.sleep(1.0)  # past the first ticks (imports, caches)
        before = _status(client)
        rss_before = _rss_mb(pid)
        with ExitStack() as floods:
            started = time.monotonic()
            sent = [floods.enter_context(FloodProcess(server.endpoint, ROBOT)) for _ in range(flooders)]
            for _ in range(stops):
                drive = new_command_id("bench")
                client.publish_command(ROBOT, "go to the bedroom", command_id=drive)
                statuses.until(drive, lambda m: m["status"] == "executing", timeout=60.0)
                time.sleep(1.0)  # driving, flooded
                halt = new_command_id("bench")
                t0 = time.monotonic()
                client.publish_command(ROBOT, "stop", command_id=halt)
                arrived, braking = statuses.until(
                    halt, lambda m: m["message"].startswith("braking") or m["status"] in FINAL, timeout=60.0
                )
                stop_wall.append(arrived - t0)
                if braking["message"].startswith("braking"):
                    stop_ticks.append(braking["tick"] - braking["received_tick"])
                statuses.until(halt, lambda m: m["status"] in FINAL, timeout=60.0)
                statuses.until(drive, lambda m: m["status"] in FINAL, timeout=60.0)
            flooded_for = time.monotonic() - started
            counts = [f.stop() for f in sent]
        after_flood = _status(client)
        rss_after = _rss_mb(pid)

        burst = [new_command_id("burst") for _ in range(1000)]
        t0 = time.monotonic()
        for command_id in burst:
            client.publish_command(ROBOT, "turn left a bit", command_id=command_id)
        for command_id in burst:
            statuses.until(command_id, lambda m: True, timeout=60.0)
        burst_answered = time.monotonic() - t0
        halt = new_command_id("bench")
        client.publish_command(ROBOT, "stop", command_id=halt)
        statuses.until(halt, lambda m: m["status"] in FINAL, timeout=60.0)
        after_burst = _status(client)

        with FloodProcess(server.endpoint, ROBOT):
            t0 = time.monotonic()
            server.process.send_signal(signal.SIGTERM)
            code = server.process.wait(60.0)
            exit_s = time.monotonic() - t0
    network = after_flood["network"]
    return {
        "flooders": flooders,
        "flood_kinds": list(FLOOD_KINDS),
        "flooded_s": round(flooded_for, 1),
        "flood_sent": {k: sum(c.get(k, 0) for c in counts) for k in FLOOD_KINDS},
        "stops": len(stop_wall),
        "stop_braking_ticks_after_arrival": {"max": max(stop_ticks, default=None), "all": stop_ticks},
        "stop_in_effect_ms": _ms(stop_wall),
        "overruns_before": before["overruns"],
        "overruns_during_flood": after_flood["overruns"] - before["overruns"],
        "ticks_during_flood": after_flood["tick"] - before["tick"],
        "worst_overrun_ms": after_flood["worst_overrun_ms"],
        "server_commands": network["commands"],
        "server_queries": network["queries"],
        "server_outbox": network["outbox"],
        "rss_mb_before": rss_before,
        "rss_mb_after": rss_after,
        "burst_1000_commands_answered_s": round(burst_answered, 3),
        "overruns_during_burst": after_burst["overruns"] - after_flood["overruns"],
        "burst_queued": after_burst["network"]["commands"]["queued"] - network["commands"]["queued"],
        "sigterm_exit_s": round(exit_s, 3),
        "sigterm_exit_code": code,
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=100, help="commands to time (default 100)")
    parser.add_argument("--flood-stops", type=int, default=5, help="stops timed under a flood (default 5)")
    parser.add_argument("--flooders", type=int, default=1, help="flooding processes (default 1)")
    args = parser.parse_args()
    try:
        require_zenoh()
    except ZenohMissingError:
        print(json.dumps({"benchmark": "network", "skipped": MISSING_MESSAGE}))
        return 0
    result = run(args.n)
    result["flood"] = flood(args.flood_stops, args.flooders)
    result["load_average"] = list(os.getloadavg())
    print(json.dumps(result, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
