"""Opening Zenoh sessions: the optional import, the configuration saytree starts from.

Without ``--zenoh-config``, every saytree node is a Zenoh *peer* with scouting off (neither
multicast nor gossip: a node talks to the endpoints it is given and to the peers that connect to
it, nothing else):
``serve`` listens on the endpoints it is given (``tcp/127.0.0.1:7447`` by default: loopback
only) or connects to the ones it is given; ``send`` and ``fleet`` listen nowhere and connect to
``tcp/127.0.0.1:7447`` unless told otherwise. ``--secure DIR`` adds mutual TLS and access
control to that (:mod:`executive.network.tls`; ``tls/127.0.0.1:7447`` by default).

With ``--zenoh-config FILE`` (Zenoh's JSON5 configuration) the file is used as it is: mode,
scouting, TLS, authentication and access control are Zenoh's, and only ``--listen`` and
``--connect`` given on the command line override the file's endpoints.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from types import ModuleType
from typing import Any

from executive.errors import SaytreeError

MISSING_MESSAGE = "Zenoh is not installed: pip install -e '.[network]'"


class NetworkError(SaytreeError):
    """The network cannot be used: Zenoh missing, a bad endpoint or configuration, a busy port."""


class ZenohMissingError(NetworkError):
    """The optional ``eclipse-zenoh`` package is not installed."""

    def __init__(self) -> None:
        super().__init__(MISSING_MESSAGE)


_logging_started = False


def require_zenoh() -> ModuleType:
    """Import Zenoh (and route its logs: ``RUST_LOG``, errors only by default).

    Raises:
        ZenohMissingError: ``eclipse-zenoh`` is not installed.
    """
    global _logging_started
    try:
        import zenoh
    except ImportError:
        raise ZenohMissingError() from None
    if not _logging_started:
        _logging_started = True
        zenoh.init_log_from_env_or("error")
    return zenoh  # type: ignore[no-any-return]  # (Any when type-checked without zenoh installed)


def zenoh_message(exc: BaseException) -> str:
    """Return a Zenoh error's text without the Rust source locations it carries."""
    text = str(exc)
    text = re.sub(r"\s+at /\S+?\.rs:\d+\.?", "", text)
    return text.strip() or type(exc).__name__


def make_config(
    *,
    listen: Sequence[str] = (),
    connect: Sequence[str] = (),
    config_file: str | Path | None = None,
    settings: Mapping[str, Any] | None = None,
) -> Any:
    """Build the Zenoh configuration of one saytree node.

    Args:
        listen: Endpoints to listen on (``tcp/127.0.0.1:7447``...).
        connect: Endpoints to connect to.
        config_file: A Zenoh JSON5 configuration to start from; then ``listen``/``connect`` are
            applied only when not empty, and nothing else is changed.
        settings: More Zenoh settings (``{"transport/link/tls": {...}}``), on top of saytree's
            defaults; not with ``config_file``.

    Returns:
        A ``zenoh.Config``.

    Raises:
        NetworkError: The file cannot be read, or an endpoint is malformed.
    """
    zenoh = require_zenoh()
    if config_file is not None and settings:
        raise NetworkError("a Zenoh configuration file and --secure cannot be combined: choose one")
    if config_file is not None:
        path = Path(config_file)
        if not path.is_file():
            raise NetworkError(f"{path}: no such Zenoh configuration file")
        try:
            config = zenoh.Config.from_file(str(path))
        except zenoh.ZError as exc:
            raise NetworkError(f"{path}: not a valid Zenoh configuration: {zenoh_message(exc)}") from None
    else:
        config = zenoh.Config()
        _insert(config, "mode", "peer")
        _insert(config, "scouting/multicast/enabled", False)
        _insert(config, "scouting/gossip/enabled", False)
        _insert(config, "listen/endpoints", list(listen))
        _insert(config, "connect/endpoints", list(connect))
        for key, value in (settings or {}).items():
            _insert(config, key, value)
        return config
    if listen:
        _insert(config, "listen/endpoints", list(listen))
    if connect:
        _insert(config, "connect/endpoints", list(connect))
    return config


def _insert(config: Any, key: str, value: Any) -> None:
    zenoh = require_zenoh()
    try:
        config.insert_json5(key, json.dumps(value))
    except zenoh.ZError as exc:
        raise NetworkError(f"bad Zenoh setting {key} = {json.dumps(value)}: {zenoh_message(exc)}") from None


def open_session(config: Any) -> Any:
    """Open a Zenoh session.

    Raises:
        NetworkError: Zenoh refused (a port already in use, an unreachable required endpoint...).
    """
    zenoh = require_zenoh()
    try:
        return zenoh.open(config)
    except zenoh.ZError as exc:
        raise NetworkError(f"cannot open a Zenoh session: {zenoh_message(exc)}") from None
