"""Who may command a robot: loopback by default, exact keys only, ids per client, TLS with access control."""

from __future__ import annotations

import contextlib
import json
import shutil
import socket
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from executive import cli
from executive.network import DEFAULT_ENDPOINT, MISSING_MESSAGE

zenoh = pytest.importorskip("zenoh", reason=MISSING_MESSAGE)

from executive.network.client import RobotClient, Stream  # noqa: E402
from executive.network.protocol import DEFAULT_PORT, Keys  # noqa: E402
from executive.network.server import ServeOptions  # noqa: E402
from executive.network.testing import ServeProcess, free_ports  # noqa: E402
from executive.network.tls import SECURE_ENDPOINT  # noqa: E402

TIMEOUT = 60.0  # [s] generous: nothing here is a timing assertion
NO_CERTIFICATES = "neither the cryptography package nor the openssl command is there to make certificates"


def first(stream: Stream, timeout: float = TIMEOUT) -> Any:
    message = stream.get(timeout=timeout)
    assert message is not None, "no message"
    return message


# ------------------------------------------------------------------------- listening on loopback


def test_serve_listens_on_loopback_unless_told_otherwise() -> None:
    assert ServeOptions(robot_id="r1").endpoints() == ((DEFAULT_ENDPOINT,), ())
    assert f"tcp/127.0.0.1:{DEFAULT_PORT}" == DEFAULT_ENDPOINT
    assert ServeOptions(robot_id="r1", secure="certs").endpoints() == ((SECURE_ENDPOINT,), ())
    assert f"tls/127.0.0.1:{DEFAULT_PORT}" == SECURE_ENDPOINT


def _sockets_of(pid: int) -> set[str]:
    """The inodes of a process's sockets."""
    inodes = set()
    for fd in Path(f"/proc/{pid}/fd").iterdir():
        with contextlib.suppress(FileNotFoundError):  # closed meanwhile
            target = str(fd.readlink())
            if target.startswith("socket:["):
                inodes.add(target[len("socket:[") : -1])
    return inodes


def _address(hex_address: str) -> str:
    host = hex_address.split(":")[0]
    if len(host) == 8:
        return socket.inet_ntop(socket.AF_INET, bytes.fromhex(host)[::-1])
    words = [bytes.fromhex(host[i : i + 8])[::-1] for i in range(0, 32, 8)]
    return socket.inet_ntop(socket.AF_INET6, b"".join(words))


@pytest.mark.skipif(not Path("/proc/net/tcp").exists(), reason="needs Linux's /proc/net")
def test_with_no_endpoint_every_socket_serve_listens_on_is_loopback() -> None:
    with socket.socket() as probe:
        try:
            probe.bind(("127.0.0.1", DEFAULT_PORT))
        except OSError:
            pytest.skip(f"port {DEFAULT_PORT} is taken on this machine")
    with ServeProcess("r1", port=DEFAULT_PORT, listen=False, args=("--quiet",)) as server:
        assert server.process is not None
        inodes = _sockets_of(server.process.pid)
        bound: list[tuple[str, str]] = []
        for table in ("tcp", "tcp6", "udp", "udp6"):
            for line in Path(f"/proc/net/{table}").read_text().splitlines()[1:]:
                fields = line.split()
                listening = table.startswith("udp") or fields[3] == "0A"
                if fields[9] in inodes and listening:
                    bound.append((table, _address(fields[1])))
    assert ("tcp", "127.0.0.1") in bound
    assert all(address in ("127.0.0.1", "::1") for _, address in bound), bound


# ------------------------------------------------------------------------- keys and ids


@pytest.fixture(scope="module")
def robot() -> Iterator[ServeProcess]:
    with ServeProcess("r1") as server:
        yield server


@pytest.fixture(scope="module")
def console(robot: ServeProcess) -> Iterator[RobotClient]:
    with RobotClient(connect=[robot.endpoint]) as client:
        assert client.wait_for("r1", timeout=TIMEOUT) is not None, robot.log()
        yield client


@pytest.mark.parametrize("key", ["saytree/**", "saytree/*/language/commands", "saytree/r1/**"])
def test_a_put_on_a_wildcard_commands_no_robot(key: str, console: RobotClient) -> None:
    command_id = f"wild-{key}"
    statuses = console.subscribe("r1", "action_status", lambda m: m["id"] == command_id and "status" in m)
    console.wait_for("r1")  # (the put below reaches this console's own subscriber too: hence "status")
    before = console.status("r1") or {}
    payload = {"id": command_id, "text": "go to the kitchen"}
    console.session.put(key, json.dumps(payload).encode())
    answer = first(statuses)
    assert answer["status"] == "rejected"
    assert answer["message"] == f"commands are taken on {Keys('r1').commands} exactly, not on {key}"
    after = console.status("r1") or {}
    assert after["state"] == "idle" and after["base"] == before["base"]  # it did not move


def test_two_consoles_may_both_number_their_commands_from_one(robot: ServeProcess) -> None:
    with RobotClient(connect=[robot.endpoint]) as a, RobotClient(connect=[robot.endpoint]) as b:
        for client in (a, b):
            assert client.wait_for("r1", timeout=TIMEOUT) is not None
        drive = a.send("r1", "go to the kitchen", command_id="1")
        while (message := drive.next(TIMEOUT)) is not None and message["status"] != "executing":
            pass
        halt = b.send("r1", "stop", command_id="1")  # b's "1" is not a's
        b_final = halt.wait(TIMEOUT)
        a_final = drive.wait(TIMEOUT)
    assert b_final is not None and (b_final["status"], b_final["message"]) == ("stopped", "at rest")
    assert a_final is not None and a_final["status"] == "stopped", drive.history
    assert a_final["message"] == "stopped: braked to rest"
    assert {m["client"] for m in drive.history} == {a.client_id}
    assert {m["client"] for m in halt.history} == {b.client_id}
    assert "rejected" not in [m["status"] for m in drive.history + halt.history]


def test_a_number_too_long_for_python_gets_a_rejected_status(console: RobotClient) -> None:
    statuses = console.subscribe("r1", "action_status", lambda m: m["id"] == "digits")
    console.wait_for("r1")
    console.publish_raw("r1", b'{"id": "digits", "text": "stop", "n": ' + b"1" * 4301 + b"}")
    answer = first(statuses)
    assert answer["status"] == "rejected"
    assert answer["message"] == "a number in the payload has 4301 digits (limit 100)"
    assert (console.status("r1") or {})["state"] == "idle"


# ------------------------------------------------------------------------- TLS and access control


def _make_certificates(directory: Path) -> Path:
    if shutil.which("openssl") is None:
        pytest.skip(NO_CERTIFICATES)
    assert cli.main(["certs", str(directory)]) == 0
    return directory


@pytest.fixture(scope="module")
def certificates(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return _make_certificates(tmp_path_factory.mktemp("tls"))


@pytest.fixture(scope="module")
def secure_robot(certificates: Path) -> Iterator[tuple[ServeProcess, str, str]]:
    tls_port, tcp_port = free_ports(2)
    tls, tcp = f"tls/127.0.0.1:{tls_port}", f"tcp/127.0.0.1:{tcp_port}"
    args = ("--secure", str(certificates), "--listen", tls, "--listen", tcp)
    with ServeProcess("r1", port=tls_port, listen=False, args=args) as server:
        assert "mutual TLS" in server.log()
        yield server, tls, tcp


@pytest.fixture(scope="module")
def tls_console(certificates: Path, secure_robot: tuple[ServeProcess, str, str]) -> Iterator[RobotClient]:
    server, tls, _ = secure_robot
    with RobotClient(secure=str(certificates), connect=[tls]) as client:
        assert client.wait_for("r1", timeout=TIMEOUT) is not None, server.log()
        yield client


def test_a_console_with_a_certificate_from_the_ca_commands_the_robot_over_tls(
    tls_console: RobotClient, capsys: pytest.CaptureFixture[str], certificates: Path, secure_robot: Any
) -> None:
    assert tls_console.robots() == ["r1"]
    watch = tls_console.send("r1", "say hello")
    final = watch.wait(TIMEOUT)
    assert final is not None and final["status"] == "succeeded", watch.history
    _, tls, _ = secure_robot
    argv = [
        "send",
        "--secure",
        str(certificates),
        "--connect",
        tls,
        "--robot",
        "r1",
        "--wait",
        "turn left a bit",
    ]
    assert cli.main(argv) == 0
    assert capsys.readouterr().out.splitlines()[-1].endswith("succeeded: done")


def test_a_plain_tcp_console_can_neither_see_nor_command_the_robot(
    secure_robot: tuple[ServeProcess, str, str], tls_console: RobotClient
) -> None:
    server, tls, tcp = secure_robot
    seen = tls_console.subscribe("r1", "action_status")
    tls_console.wait_for("r1")
    before = tls_console.status("r1") or {}
    for endpoint in (tcp, tls.replace("tls/", "tcp/")):  # the TCP listener, and the TLS port in clear
        with RobotClient(connect=[endpoint], link_timeout=5.0) as intruder:
            assert intruder.robots(timeout=1.0) == []
            assert intruder.status("r1", timeout=1.0) is None
            intruder.publish_command("r1", "go to the kitchen", command_id="intruder")
            intruder.session.put("saytree/**", b'{"id": "intruder", "text": "go to the kitchen"}')
    # What the robot does next, it does after what the intruders sent had reached it.
    watch = tls_console.send("r1", "say done")
    final = watch.wait(TIMEOUT)
    assert final is not None and final["status"] == "succeeded"
    assert "intruder" not in [m["id"] for m in seen.drain()]
    after = tls_console.status("r1") or {}
    assert after["base"] == before["base"]
    assert after["network"]["commands"]["queued"] == before["network"]["commands"]["queued"] + 1
    assert "intruder" not in server.log()


def test_a_tls_console_without_a_certificate_of_the_ca_is_refused(
    tmp_path: Path, certificates: Path, secure_robot: tuple[ServeProcess, str, str]
) -> None:
    _, tls, _ = secure_robot
    only_ca = tmp_path / "only-ca.json5"  # trusts the robot but has no certificate to show
    only_ca.write_text(
        json.dumps(
            {
                "mode": "peer",
                "scouting": {"multicast": {"enabled": False}, "gossip": {"enabled": False}},
                "connect": {"endpoints": [tls]},
                "transport": {"link": {"tls": {"root_ca_certificate": str(certificates / "ca.pem")}}},
            }
        ),
        encoding="utf-8",
    )
    with RobotClient(zenoh_config=str(only_ca), link_timeout=5.0) as stranger:
        assert stranger.robots(timeout=1.0) == []
    other = _make_certificates(tmp_path / "other-ca")  # a certificate, from another authority
    with RobotClient(secure=str(other), connect=[tls], link_timeout=5.0) as stranger:
        assert stranger.robots(timeout=1.0) == []
        assert stranger.status("r1", timeout=1.0) is None


def test_secure_needs_its_certificates(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["serve", "--robot-id", "r1", "--secure", str(tmp_path / "none")]) == 2
    assert "none: no such directory (make one with: saytree certs" in capsys.readouterr().err
    assert cli.main(["send", "--secure", str(tmp_path), "stop"]) == 2
    assert f"{tmp_path / 'ca.pem'}: missing" in capsys.readouterr().err


def test_certs_never_overwrites(certificates: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["certs", str(certificates)]) == 2
    assert "exists already" in capsys.readouterr().err


def test_certs_refuses_a_console_named_like_the_robot(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    if shutil.which("openssl") is None:
        pytest.skip(NO_CERTIFICATES)
    assert cli.main(["certs", str(tmp_path / "c"), "--console", "robot"]) == 2
    assert "console name 'robot'" in capsys.readouterr().err
    assert not (tmp_path / "c").exists()
