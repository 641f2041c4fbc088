"""Two robots served on loopback, driven over Zenoh the way a console elsewhere would.

Both servers run as ``saytree serve`` child processes on free ports; r2 gets its endpoint from a
``--zenoh-config`` file. Commands go through ``saytree send`` (in-process, and once as a child
process), state through the status and tree queries, presence through liveliness.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from collections.abc import Iterator

import pytest

from executive import cli
from executive.network import MISSING_MESSAGE, QUEUE_LIMIT, NetworkError

zenoh = pytest.importorskip("zenoh", reason=MISSING_MESSAGE)

from executive.network.client import RobotClient  # noqa: E402
from executive.network.testing import ServeProcess, free_ports  # noqa: E402
from executive.network.testing import first_message as until  # noqa: E402

TIMEOUT = 30.0  # [s] generous: nothing here is a timing assertion


@pytest.fixture(scope="module")
def robots(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, ServeProcess]]:
    port, other = free_ports(2)
    config = tmp_path_factory.mktemp("zenoh") / "r2.json5"
    config.write_text(
        "// a robot configured through Zenoh's own file\n"
        "{\n"
        '  mode: "peer",\n'
        f'  listen: {{ endpoints: ["tcp/127.0.0.1:{port}"] }},\n'
        "  scouting: { multicast: { enabled: false } },\n"
        "}\n",
        encoding="utf-8",
    )
    servers = {
        "r1": ServeProcess("r1", port=other),
        "r2": ServeProcess("r2", port=port, listen=False, args=("--zenoh-config", str(config))),
    }
    try:
        for server in servers.values():
            server.launch()
        for server in servers.values():
            server.wait_ready()
        yield servers
    finally:
        for server in servers.values():
            server.close()


@pytest.fixture(scope="module")
def client(robots: dict[str, ServeProcess]) -> Iterator[RobotClient]:
    with RobotClient(connect=[server.endpoint for server in robots.values()]) as console:
        for robot_id in robots:
            assert console.wait_for(robot_id, timeout=TIMEOUT) is not None, robots[robot_id].log()
        yield console


def send(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str]:
    """Run ``saytree send`` in-process; return its exit code and output."""
    code = cli.main(["send", *argv])
    return code, capsys.readouterr().out


def test_fleet_lists_both_robots_with_their_state(
    robots: dict[str, ServeProcess], client: RobotClient, capsys: pytest.CaptureFixture[str]
) -> None:
    connect = [arg for server in robots.values() for arg in ("--connect", server.endpoint)]
    assert cli.main(["fleet", *connect, "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [row["robot"] for row in rows] == ["r1", "r2"]
    assert {row["state"] for row in rows} <= {"idle", "settling"}
    assert cli.main(["fleet", *connect]) == 0
    table = capsys.readouterr().out.splitlines()
    assert table[0].split() == ["ROBOT", "STATE", "QUEUED", "RUNNING"]
    assert [line.split()[0] for line in table[1:]] == ["r1", "r2"]


def test_send_wait_follows_a_command_to_success(
    robots: dict[str, ServeProcess], client: RobotClient, capsys: pytest.CaptureFixture[str]
) -> None:
    speech = client.subscribe("r1", "speech")
    parses = client.subscribe("r1", "parse", lambda m: m["id"] == "hello-1")
    client.wait_for("r1")
    code, out = send(
        capsys, "--robot", "r1", "--connect", robots["r1"].endpoint, "--id", "hello-1", "--wait", "say hello"
    )
    assert code == 0, out
    lines = out.splitlines()
    assert lines[0].startswith("r1 hello-1 queued")
    assert lines[-1] == "r1 hello-1 succeeded: done"
    assert until(speech, lambda m: True) == {"text": "hello", "to": None}
    parse = until(parses, lambda m: True)
    assert parse["status"] == "ok"
    assert parse["steps"] == [{"action": "speak", "text": "hello"}]


def test_the_robot_streams_its_tree_joints_and_safety_events(client: RobotClient) -> None:
    snapshots = client.subscribe("r1", "tree_snapshot")
    joints = client.subscribe("r1", "joint_states")
    safety = client.subscribe("r1", "safety_event")
    client.wait_for("r1")
    watch = client.send("r1", "say good morning")
    final = watch.wait(TIMEOUT)
    assert final is not None and final["status"] == "succeeded", watch.history
    snapshot = until(snapshots, lambda m: any("good morning" in node["name"] for node in m["nodes"]))
    assert {"id", "name", "type", "status", "parent"} <= set(snapshot["nodes"][0])
    state = until(joints, lambda m: True)
    assert len(state["name"]) == len(state["position"]) == len(state["velocity"]) > 0
    event = until(safety, lambda m: True)  # the operator stands close to the robot at home
    assert set(event) == {"guard", "verdict", "message"}
    assert event["guard"] and event["verdict"] and event["message"]


def test_send_as_a_child_process_finds_the_only_robot_there(robots: dict[str, ServeProcess]) -> None:
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "executive.cli",
            "send",
            "--connect",
            robots["r1"].endpoint,
            "--wait",
            "turn left a bit",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.splitlines()[-1].endswith("succeeded: done")


def test_send_without_wait_returns_once_acknowledged_and_refusals_exit_1(
    robots: dict[str, ServeProcess], capsys: pytest.CaptureFixture[str]
) -> None:
    endpoint = robots["r1"].endpoint
    code, out = send(capsys, "--robot", "r1", "--connect", endpoint, "jump over the table")
    assert code == 1
    assert " unsupported: " in out or " rejected: " in out
    code, out = send(capsys, "--robot", "r1", "--connect", endpoint, "--wait", "look at the red cup")
    assert code == 0, out


def test_stop_over_the_network_preempts_one_robot_mid_motion(
    robots: dict[str, ServeProcess], client: RobotClient, capsys: pytest.CaptureFixture[str]
) -> None:
    statuses = client.subscribe("r2", "action_status")
    base = client.subscribe("r2", "base")
    client.wait_for("r2")
    endpoint = robots["r2"].endpoint
    code, out = send(capsys, "--robot", "r2", "--connect", endpoint, "--id", "walk", "go to the kitchen")
    assert code == 0, out  # acknowledged
    until(statuses, lambda m: m["id"] == "walk" and m["status"] == "executing")
    until(base, lambda m: abs(m["vx"]) + abs(m["vy"]) + abs(m["vyaw"]) > 0.05)  # it moves
    assert (client.status("r2") or {})["state"] == "executing"
    assert (client.status("r1") or {})["state"] == "idle"

    code, out = send(capsys, "--robot", "r2", "--connect", endpoint, "--id", "halt", "--wait", "stop")
    assert code == 0, out
    received = statuses.drain()
    halt = [m for m in received if m["id"] == "halt"]
    requested = next(m for m in halt if m["message"] == "stop requested")
    braking = next(m for m in halt if m["message"].startswith("braking"))
    # Submitted between two ticks, braked on in the very next one.
    assert braking["message"].endswith(f"tick {requested['tick'] + 1}")
    walk = [m["status"] for m in received if m["id"] == "walk"]
    assert walk[-1] == "stopped"  # ended before the stop that ended it

    status = client.status("r2") or {}
    assert status["state"] == "idle"
    assert status["running"] is None and status["queue"] == []
    assert status["base"]["v"] == 0.0
    assert (client.status("r1") or {})["state"] == "idle"  # the other robot never noticed


def test_status_and_tree_queries(client: RobotClient) -> None:
    status = client.status("r1") or {}
    assert status["robot"] == "r1"
    assert status["queue_limit"] == QUEUE_LIMIT
    assert status["scene"] == "home"
    assert status["tick_rate"] == 100.0
    assert status["tick"] > 0
    assert set(client.statuses()) == {"r1", "r2"}

    tree = json.loads(client.tree("r1") or "{}")
    names = [node["name"] for node in tree["nodes"]]
    assert names[0] == "saytree"
    assert "Idle: hold still" in names
    assert tree["nodes"][0]["parent"] is None
    ascii_dump = client.tree("r1", "ascii")
    assert isinstance(ascii_dump, str)
    assert "Idle: hold still" in ascii_dump
    xml = client.tree("r2", "xml")
    assert isinstance(xml, str)
    assert xml.lstrip().startswith("<")
    assert "BTCPP_format" in xml
    with pytest.raises(NetworkError, match="unknown format 'yaml'"):
        client.tree("r1", "yaml")


def test_malformed_payloads_get_a_rejected_status_and_the_server_carries_on(client: RobotClient) -> None:
    statuses = client.subscribe("r1", "action_status", lambda m: m["status"] == "rejected")
    client.wait_for("r1")
    payloads = [
        b"go to the kitchen",
        b"\xff\xfe",
        b"[1, 2, 3]",
        b'{"id": 42, "text": "stop"}',
        b'{"id": "m-1"}',
        b'{"id": "m-2", "text": 7}',
        b'{"id": "m-3", "text": {"say": "hi"}}',
        json.dumps({"id": "m-4", "text": "go " * 700}).encode(),
        b'{"id": "m-5", "text": "stop", "source": ["x"]}',
        json.dumps({"id": "m-6", "text": "go " * 350_000}).encode(),
        b'{"id": "m-7", "text": "stop", "priority": ' + b"9" * 4301 + b"}",
    ]
    for payload in payloads:
        client.publish_raw("r1", payload)
    problems = [until(statuses, lambda m: True)["message"] for _ in payloads]
    assert any("not JSON" in p for p in problems)
    assert any("not UTF-8" in p for p in problems)
    assert any("got an array" in p for p in problems)
    assert any("'id' must be a string" in p for p in problems)
    assert any("missing 'text'" in p for p in problems)
    assert any("'text' is too long: 2100 characters" in p for p in problems)
    assert any("'source' must be a string" in p for p in problems)
    assert any(p.startswith("payload too large: 1050") for p in problems)
    assert any("4301 digits" in p for p in problems)
    assert (client.status("r1") or {})["state"] == "idle"  # still serving


def test_liveliness_tracks_a_robot_that_leaves(
    robots: dict[str, ServeProcess], client: RobotClient, capsys: pytest.CaptureFixture[str]
) -> None:
    changes: list[tuple[str, bool]] = []
    client.watch_robots(lambda robot, alive: changes.append((robot, alive)))
    statuses = client.subscribe("r2", "action_status", lambda m: m["id"] == "late")
    client.wait_for("r2")
    client.publish_command("r2", "go to the kitchen", command_id="late")
    until(statuses, lambda m: m["status"] == "executing")
    assert client.robots() == ["r1", "r2"]

    assert robots["r2"].stop() == 0  # SIGTERM: a clean shutdown
    last = until(statuses, lambda m: m["status"] not in ("queued", "executing"))
    assert last["status"] == "stopped"  # a pending command still gets its final status
    assert "shut down" in last["message"]
    deadline = time.monotonic() + TIMEOUT
    while ("r2", False) not in changes and time.monotonic() < deadline:
        time.sleep(0.05)
    assert ("r1", True) in changes and ("r2", True) in changes and ("r2", False) in changes
    assert client.robots() == ["r1"]
    assert cli.main(["fleet", "--connect", robots["r1"].endpoint, "--json"]) == 0
    assert [row["robot"] for row in json.loads(capsys.readouterr().out)] == ["r1"]
