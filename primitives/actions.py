"""The vocabulary every layer shares: the step (one user intent), its enums, and command statuses.

The language front-end produces :class:`Step` s; the policy checks them; the compiler hands each
one to ``trees.<action>.make_subtree(step, ctx)``; the runtime, missions and the network report
a command's :class:`CommandStatus`. The JSON form (``Step.to_dict``) is the contract of
``ParseResult.steps`` in the README: only the fields that are set appear. Nothing heavy is
imported here: the parser, a network client and a mission reader load it without the robot.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from enum import StrEnum
from typing import Any, Literal, get_args


class CommandStatus(StrEnum):
    """What has become of a submitted command (``/language/action_status``, ``CommandHandle.status``).

    Members are strings: ``CommandStatus.FAILED == "failed"``.
    """

    QUEUED = "queued"  # accepted, waiting for the commands ahead of it
    EXECUTING = "executing"  # its subtree is in the task slot
    PAUSED = "paused"  # braked, will resume from where it was
    SUCCEEDED = "succeeded"
    FAILED = "failed"  # a step could not be done (the robot braked)
    REJECTED = "rejected"  # the safety policy refused it (the message names the rule)
    STOPPED = "stopped"  # ended by stop/cancel, braked to rest
    CLARIFY = "clarify"  # a reference matches several entities: the robot asks which
    UNSUPPORTED = "unsupported"  # not understood, or nothing the robot can do


FINAL: frozenset[str] = frozenset(
    {
        CommandStatus.SUCCEEDED,
        CommandStatus.FAILED,
        CommandStatus.REJECTED,
        CommandStatus.STOPPED,
        CommandStatus.CLARIFY,
        CommandStatus.UNSUPPORTED,
    }
)
"""Statuses after which a command gets no more messages."""

CONTROL_ACTIONS = ("stop", "pause", "resume", "cancel", "speed")
"""Signals to the executive about the running command, not subtrees of their own."""
ACTIONS = ("move", "grasp", "place", "speak", "identify", "follow", "wait", "repeat", *CONTROL_ACTIONS)
DIRECTIONS = ("forward", "backward", "left", "right", "away", "out")
RELATIONS = ("on", "in", "near", "to")
SPEEDS = ("slow", "normal", "fast")
Side = Literal["left", "right"]
"""A hand (and its arm)."""
SIDES: tuple[Side, ...] = ("left", "right")
GuardVerdict = Literal["ok", "slow", "halt", "fail", "leaving", "inactive", "clip", "hold"]
"""A ``/safety/event``'s ``verdict``: a guard's (ok, slow, halt, fail, leaving the allowed floor,
inactive once the task ended) or a motion's on the floor plan (clip: a relative move cut short;
hold: following waits)."""
GUARD_VERDICTS: tuple[GuardVerdict, ...] = get_args(GuardVerdict)
EventTopic = Literal["/speech", "/safety/event"]
"""What leaves and guards publish (through ``TaskContext.events``); both are recorded topics."""
EscortRequest = Literal["follow_me", "arrived"]
"""What a robot guiding a person asks of them: to follow it, and (at the goal) that they are there."""
EVENTS = ("arrive", "leave", "see", "at", "robot_at")
"""What a :class:`Condition` waits for (see there)."""
QUERIES = ("name", "pose", "gesture", "list", "biggest", "smallest", "heaviest", "lightest", "thinnest")
"""What an identify step with ``report`` answers besides where and how many (``count``)."""


@dataclass(frozen=True, kw_only=True)
class Condition:
    """Something in the world a step waits for or stops at ("until alice arrives").

    Attributes:
        event: ``arrive`` (``person`` comes to the robot, or into ``place``), ``leave`` (``person``
            goes away from the robot, or out of ``place``), ``see`` (the camera sees ``object`` or
            ``person``), ``at`` (``object`` or ``person`` is at/on/in ``place``), ``robot_at`` (the
            robot is at or in ``place``).
        person: Person id (``operator``: me).
        object: Object id.
        place: Place id.
    """

    event: str
    person: str | None = None
    object: str | None = None
    place: str | None = None

    def to_dict(self) -> dict[str, Any]:
        """Return the JSON form: ``event`` first, then every field that is set."""
        return {k: v for k, v in (("event", self.event), ("person", self.person), ("object", self.object),
                                  ("place", self.place)) if v is not None}  # fmt: skip

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Condition:
        """Build a condition from its JSON form (unknown keys raise ``TypeError``)."""
        return cls(**data)

    def describe(self) -> str:
        """Return a short form, e.g. ``alice arrives`` or ``blue_cup at kitchen_table``."""
        who = self.person or self.object or "I"
        where = f" {self.place}" if self.place else ""
        return {
            "arrive": f"{who} arrives{' at' + where if where else ''}",
            "leave": f"{who} leaves{where}",
            "see": f"I see {who}",
            "at": f"{who} is at{where}",
            "robot_at": f"I am at{where}",
        }.get(self.event, self.event)


@dataclass(frozen=True, kw_only=True)
class Step:
    """One action with its parameters; unset fields are ``None``.

    Attributes:
        action: One of :data:`ACTIONS`.
        target: Place, person or object id to go to or put something on/in (``operator``: me).
        object: Object id to grasp, place or identify.
        source: Place id the object is taken from.
        relation: ``on``, ``in``, ``near`` or ``to`` for place.
        direction: Relative motion direction (``forward``, ``backward``, ``left``, ``right``;
            ``away`` from the entity ``away``; ``out`` to the nearest floor the robot may be on).
        distance: Relative motion distance [m].
        turn: Relative rotation [deg], positive to the left.
        away: Entity id a ``direction: away`` move goes straight away from.
        escort: Person id the robot guides while moving.
        text: What to say.
        to: Person id spoken to.
        type: Object category for identify ("find a cup"), or ``person``.
        person: Person id to identify or follow (``operator``: me).
        area: Place id to search in.
        count: Identify reports how many.
        report: Identify says the answer.
        query: What identify answers (:data:`QUERIES`): a person's ``name``, ``pose`` or
            ``gesture``, the ``list`` of objects in ``area``, or the object of ``type`` there that is
            the ``biggest``/``smallest``/``thinnest`` (by size) or ``heaviest``/``lightest``.
        pose: Identify or count only people in this pose (``standing``, ``sitting``, ``lying``).
        gesture: ... only people making this gesture (``waving``, ``pointing_left`` ...).
        clothes: ... only people wearing this ("blue jacket", "jacket", "blue").
        duration: For ``wait``, how long [s]; for any other step, it ends (succeeded) after this
            long: "follow alice for 2 minutes", "look for the keys for 30 seconds".
        until: A :class:`Condition`: ``wait`` lasts until it holds; any other step ends
            (succeeded) when it holds ("follow alice until bob arrives").
        timeout: How long ``until`` may take [s]; then the step fails, saying so.
        times: For ``repeat``, how many times its ``steps`` run (or until ``until`` holds).
        steps: For ``repeat``, the steps repeated, in order.
        speed: ``slow``, ``normal`` or ``fast``.
        manner: How to do it ("careful", "gentle").
    """

    action: str
    target: str | None = None
    object: str | None = None
    source: str | None = None
    relation: str | None = None
    direction: str | None = None
    distance: float | None = None
    turn: float | None = None
    away: str | None = None
    escort: str | None = None
    text: str | None = None
    to: str | None = None
    type: str | None = None
    person: str | None = None
    area: str | None = None
    count: bool | None = None
    report: bool | None = None
    query: str | None = None
    pose: str | None = None
    gesture: str | None = None
    clothes: str | None = None
    duration: float | None = None
    until: Condition | None = None
    timeout: float | None = None
    times: int | None = None
    steps: tuple[Step, ...] | None = None
    speed: str | None = None
    manner: str | None = None

    def to_dict(self) -> dict[str, Any]:
        """Return the JSON form: ``action`` first, then every field that is set."""
        out: dict[str, Any] = {"action": self.action}
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name == "action" or value is None:
                continue
            if isinstance(value, Condition):
                value = value.to_dict()
            elif f.name == "steps":
                value = [s.to_dict() for s in value]
            out[f.name] = value
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Step:
        """Build a step from its JSON form (unknown keys raise ``TypeError``)."""
        data = dict(data)
        if isinstance(data.get("until"), dict):
            data["until"] = Condition.from_dict(data["until"])
        if isinstance(data.get("steps"), list):
            data["steps"] = tuple(cls.from_dict(s) for s in data["steps"])
        return cls(**data)

    def with_(self, **changes: Any) -> Step:
        """Return a copy with some fields changed."""
        return replace(self, **changes)

    def describe(self) -> str:
        """Return a short human-readable form, e.g. ``place red_cup on kitchen_table``."""
        d = self.to_dict()
        action = d.pop("action")
        parts = [action]
        for key in ("object", "person", "type"):
            if key in d:
                parts.append(str(d.pop(key)))
        if "relation" in d and "target" in d:
            parts.append(f"{d.pop('relation')} {d.pop('target')}")
        if "text" in d:
            parts.append(repr(d.pop("text")))
        if "until" in d and self.until is not None:
            d.pop("until")
            parts.append(f"until {self.until.describe()}")
        if "steps" in d and self.steps is not None:
            d.pop("steps")
            parts.append("[" + "; ".join(s.describe() for s in self.steps) + "]")
        parts.extend(f"{k}={v}" for k, v in d.items())
        return " ".join(parts)
