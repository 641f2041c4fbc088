"""``--secure DIR``: Zenoh over mutual TLS, with access control, from one directory of certificates.

The directory holds a certificate authority and the certificates it signed::

    ca.pem                      the authority (both sides trust it)
    robot.pem, robot.key        the robot's (``saytree serve --secure DIR``)
    console.pem, console.key    a console's (``saytree send/fleet --secure DIR``)

``saytree certs DIR`` makes such a directory with the ``openssl`` command. Every link is TLS,
and *mutual*: the robot accepts a console only with a certificate signed by ``ca.pem``, the
console a robot only with one too, for the name or address it connects to. On top, the robot's
access control denies everything by default and allows, on TLS links only, exactly: commands
put on its own commands key, subscriptions, queries and liveliness under ``saytree/``, and its
own publications, replies, declarations and token. A console on a plain TCP link (a ``--listen tcp/...``
added next to the TLS one) can neither command, nor query, nor watch the robot.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from executive.network.protocol import DEFAULT_PORT, PREFIX, Keys
from executive.network.session import NetworkError

SECURE_ENDPOINT = f"tls/127.0.0.1:{DEFAULT_PORT}"
"""Where ``serve --secure`` listens and ``send/fleet --secure`` connect when told nothing."""

Role = Literal["robot", "console"]
_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]{0,63}")


@dataclass(frozen=True)
class Credentials:
    """The files one side presents and trusts."""

    ca: Path
    certificate: Path
    key: Path


def credentials(directory: str | Path, role: Role) -> Credentials:
    """Find ``ca.pem`` and the role's ``.pem``/``.key`` in ``directory``.

    Raises:
        NetworkError: The directory or one of the files is missing.
    """
    root = Path(directory)
    if not root.is_dir():
        raise NetworkError(f"{root}: no such directory (make one with: saytree certs {root})")
    found = Credentials(ca=root / "ca.pem", certificate=root / f"{role}.pem", key=root / f"{role}.key")
    for path in (found.ca, found.certificate, found.key):
        if not path.is_file():
            raise NetworkError(f"{path}: missing; --secure needs ca.pem, {role}.pem and {role}.key there")
    return found


def robot_settings(found: Credentials, robot_id: str) -> dict[str, Any]:
    """Zenoh settings of a robot: mutual TLS, and access control for TLS links only."""
    keys = Keys(robot_id)
    everything = [f"{PREFIX}/**"]
    own = [f"{keys.root}/**"]
    rules = [
        _rule("commands", ["ingress"], ["put"], [keys.commands]),
        _rule(
            "watch",
            ["ingress"],
            ["declare_subscriber", "query", "liveliness_query", "declare_liveliness_subscriber"],
            everything,
        ),
        _rule(
            "serve",
            ["egress"],
            ["put", "reply", "declare_subscriber", "declare_queryable", "liveliness_token"],
            own,
        ),
    ]
    return {
        "transport/link/tls": {
            "root_ca_certificate": str(found.ca),
            "listen_certificate": str(found.certificate),
            "listen_private_key": str(found.key),
            "connect_certificate": str(found.certificate),
            "connect_private_key": str(found.key),
            "enable_mtls": True,
        },
        "access_control": {
            "enabled": True,
            "default_permission": "deny",
            "rules": rules,
            "subjects": [{"id": "tls-consoles", "link_protocols": ["tls"]}],
            "policies": [{"rules": [rule["id"] for rule in rules], "subjects": ["tls-consoles"]}],
        },
    }


def console_settings(found: Credentials) -> dict[str, Any]:
    """Zenoh settings of a console: mutual TLS."""
    return {
        "transport/link/tls": {
            "root_ca_certificate": str(found.ca),
            "connect_certificate": str(found.certificate),
            "connect_private_key": str(found.key),
            "enable_mtls": True,
        }
    }


def _rule(rule_id: str, flows: list[str], messages: list[str], key_exprs: list[str]) -> dict[str, Any]:
    return {
        "id": rule_id,
        "permission": "allow",
        "flows": flows,
        "messages": messages,
        "key_exprs": key_exprs,
    }


def make_certificates(
    directory: str | Path,
    *,
    hosts: Sequence[str] = ("localhost", "127.0.0.1"),
    consoles: Sequence[str] = ("console",),
    days: int = 365,
) -> list[Path]:
    """Make a certificate authority, a robot certificate and console certificates with ``openssl``.

    Args:
        directory: Where to write them (created; existing files are never overwritten).
        hosts: Names and IP addresses consoles reach the robot by (the robot certificate's).
        consoles: One certificate per name; the first is ``console.pem``/``console.key``, the
            others ``<name>.pem``/``<name>.key``.
        days: How long they are valid.

    Returns:
        The files written.

    Raises:
        NetworkError: ``openssl`` is missing or failed, or a file exists already.
    """
    openssl = shutil.which("openssl")
    if openssl is None:
        raise NetworkError("openssl not found: install OpenSSL to make certificates")
    if not hosts or not consoles:
        raise NetworkError("certificates need at least one host and one console")
    if days < 1:
        raise NetworkError(f"certificates must be valid at least 1 day, got {days}")
    for name in consoles:
        if not _NAME.fullmatch(name) or name in ("ca", "robot"):
            raise NetworkError(
                f"console name {name!r} must be letters, digits, '_', '.' or '-', and not 'ca' or 'robot'"
            )
    root = Path(directory)
    names = {"robot": "robot", **{name: "console" if i == 0 else name for i, name in enumerate(consoles)}}
    targets = [root / f for f in ("ca.pem", "ca.key")] + [
        root / f"{stem}.{ext}" for stem in names.values() for ext in ("pem", "key")
    ]
    existing = [str(path) for path in targets if path.exists()]
    if existing:
        raise NetworkError(f"{existing[0]}: exists already; choose another directory")
    root.mkdir(parents=True, exist_ok=True)

    def run(*args: str) -> None:
        done = subprocess.run([openssl, *args], capture_output=True, text=True, check=False)
        if done.returncode != 0:
            raise NetworkError(f"openssl {args[0]} failed: {done.stderr.strip().splitlines()[-1:]}")

    key_args = ("-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes")
    run(
        "req", "-x509", *key_args, "-keyout", str(root / "ca.key"), "-out", str(root / "ca.pem"),
        "-days", str(days), "-subj", "/CN=saytree CA",
        "-addext", "basicConstraints=critical,CA:TRUE", "-addext", "keyUsage=critical,keyCertSign,cRLSign",
    )  # fmt: skip
    with tempfile.TemporaryDirectory(prefix="saytree-certs-") as scratch:
        for common_name, stem in names.items():
            if stem == "robot":
                alt = ",".join(f"IP:{h}" if _is_address(h) else f"DNS:{h}" for h in hosts)
                usage = "serverAuth,clientAuth"
            else:
                alt, usage = f"DNS:{common_name}", "clientAuth"
            extensions = Path(scratch) / f"{stem}.cnf"
            extensions.write_text(
                f"subjectAltName={alt}\nbasicConstraints=CA:FALSE\nextendedKeyUsage={usage}\n",
                encoding="utf-8",
            )
            request = Path(scratch) / f"{stem}.csr"
            run(
                "req", *key_args, "-keyout", str(root / f"{stem}.key"), "-out", str(request),
                "-subj", f"/CN={common_name}",
            )  # fmt: skip
            run(
                "x509", "-req", "-in", str(request), "-CA", str(root / "ca.pem"),
                "-CAkey", str(root / "ca.key"), "-CAcreateserial", "-CAserial", str(Path(scratch) / "ca.srl"),
                "-out", str(root / f"{stem}.pem"), "-days", str(days), "-extfile", str(extensions),
            )  # fmt: skip
    for path in targets:
        if path.suffix == ".key":
            path.chmod(0o600)
    return targets


def _is_address(host: str) -> bool:
    import ipaddress

    try:
        ipaddress.ip_address(host)
    except ValueError:
        return False
    return True
