"""saytree's error hierarchy, in one place for users.

Every build or setup fault saytree raises on purpose is a :class:`SaytreeError`; the command line
turns one into a one-line message on stderr and exit code 2. Task outcomes (a grasp that failed,
a command that was refused) are statuses, not exceptions.
"""

from __future__ import annotations

from primitives.errors import IKError, MotionError, SceneError
from robot_models.errors import FieldError, ModelError, SaytreeError, UnknownNameError


class UsageError(SaytreeError):
    """A command-line argument or API argument is wrong."""


class InputFileError(FieldError):
    """A user file (mission, policy, vision context) is invalid (``source``, ``field``, ``problem``)."""


__all__ = [
    "FieldError",
    "IKError",
    "InputFileError",
    "ModelError",
    "MotionError",
    "SaytreeError",
    "SceneError",
    "UnknownNameError",
    "UsageError",
]
