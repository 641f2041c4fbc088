"""The root of saytree's error hierarchy.

Build and setup faults raise a subclass of :class:`SaytreeError`; task outcomes are statuses.
The root lives in the lowest package so every package can raise it while imports still flow
downward; ``executive.errors`` re-exports the whole hierarchy for users.
"""

from __future__ import annotations


class SaytreeError(Exception):
    """Base class of every error saytree raises on purpose."""


class FieldError(SaytreeError):
    """A field of a user's file (or dictionary) is wrong: which file, which field, what is wrong.

    Attributes:
        source: The file (or ``<dict>``, ``<built-in home>``).
        field: The path of the offending field, e.g. ``objects[3].at`` (empty: the file itself).
        problem: What is wrong with it.
    """

    def __init__(self, source: str, field: str, problem: str) -> None:
        self.source = source
        self.field = field
        self.problem = problem
        where = f"{source}: {field}" if field else source
        super().__init__(f"{where}: {problem}")


class ModelError(SaytreeError):
    """A robot description cannot be loaded or is inconsistent."""


class UnknownNameError(ModelError):
    """A frame, joint or posture name is not part of the robot model.

    Attributes:
        kind: What was looked up (``frame``, ``joint``, ``posture``).
        name: The name that was asked for.
        known: The names that exist, to help the caller fix a typo.
    """

    def __init__(self, kind: str, name: str, known: list[str]) -> None:
        self.kind = kind
        self.name = name
        self.known = sorted(known)
        shown = ", ".join(self.known[:12]) + (" …" if len(self.known) > 12 else "")
        super().__init__(f"unknown {kind} {name!r} (known: {shown})")
