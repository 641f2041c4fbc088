"""saytree on the network, over Zenoh (``pip install -e '.[network]'``).

A robot runs ``saytree serve --robot-id r1``; a tablet, a voice front-end or a fleet console
elsewhere talks to it with ``saytree send``/``saytree fleet`` or :class:`RobotClient`. Key
expressions mirror the recording topics of ``DESIGN.md`` under ``saytree/<robot id>/``:

=====================================  =========  ==============================================
key expression                         direction  message (JSON)
=====================================  =========  ==============================================
``saytree/ID/language/commands``       in         ``{id?, text, source?, client?}``, put on
                                                  exactly this key (a wildcard put is refused)
``saytree/ID/language/action_status``  out        ``{id, client, status, message, step,
                                                  step_text, handle, tick, received_tick,
                                                  time, robot}``
``saytree/ID/language/parse``          out        ``{id, client, handle, ...ParseResult}``
``saytree/ID/tree/snapshot``           out        ``{tick, nodes}`` on change, rate-limited
``saytree/ID/joint_states``            out        ``{name, position, velocity}``, decimated
``saytree/ID/robot/base``              out        ``{x, y, yaw, vx, vy, vyaw}``, decimated
``saytree/ID/world/objects``           out        ``{objects: [{id, position, held_by}]}``
                                                  when anything moved, decimated
``saytree/ID/speech``                  out        ``{text, to}``
``saytree/ID/safety/event``            out        ``{guard, verdict, message}``
``saytree/ID/status``                  query      state, running command, queue, timing,
                                                  network counts (``?client=`` for its rate)
``saytree/ID/tree?format=F``           query      a dump: ascii, unicode, dot, svg, png, xml,
                                                  json (default)
``saytree/ID/alive``                   liveliness present while the server runs
=====================================  =========  ==============================================

``id`` is the client's command id (the server makes one up when a command has none), and
``client`` the client's own id (its Zenoh session id): ids are per client, so two consoles may
both number their commands from 1. Every command gets a final status, malformed ones too
(``rejected``, naming the problem); only a flood past the answer rate is dropped unanswered
(:mod:`executive.network.inbox`). ``handle`` is the executive's own id (``cmd-N``), ``tick``
the executive's tick count when the status was set, ``received_tick`` the tick running when the
command arrived (or the last one, between ticks): a stop's braking ``tick`` is the one after it.

The control loop never waits on the network: see :mod:`executive.network.server` for who does
what, :mod:`executive.network.tls` for ``--secure``.

Zenoh is optional: without it, ``serve``/``send``/``fleet`` print how to install it and exit 2.
"""

from executive.network.inbox import Limits
from executive.network.protocol import (
    DEFAULT_ENDPOINT,
    FINAL,
    INBOX_LIMIT,
    MAX_TEXT_CHARS,
    QUEUE_LIMIT,
    Command,
    Keys,
    Rejection,
    decode_command,
)
from executive.network.session import MISSING_MESSAGE, NetworkError, ZenohMissingError

__all__ = [
    "DEFAULT_ENDPOINT",
    "FINAL",
    "INBOX_LIMIT",
    "MAX_TEXT_CHARS",
    "MISSING_MESSAGE",
    "QUEUE_LIMIT",
    "Command",
    "Keys",
    "Limits",
    "NetworkError",
    "Rejection",
    "ZenohMissingError",
    "decode_command",
]
