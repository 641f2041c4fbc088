"""Errors raised by the world model, the motion backend and the robot interface."""

from __future__ import annotations

from robot_models.errors import FieldError, SaytreeError


class SceneError(FieldError):
    """A scene file or dictionary is invalid (``source``, ``field``, ``problem`` as for any field)."""


class MotionError(SaytreeError):
    """A motion request cannot be planned or executed."""


class IKError(MotionError):
    """Inverse kinematics found no solution within tolerance.

    Attributes:
        frame: The tool frame that was to reach the target.
        position_error: Best residual position error [m].
        rotation_error: Best residual rotation error [rad].
    """

    def __init__(self, frame: str, position_error: float, rotation_error: float, why: str = "") -> None:
        self.frame = frame
        self.position_error = position_error
        self.rotation_error = rotation_error
        extra = f" ({why})" if why else ""
        super().__init__(
            f"no IK solution for {frame}: best residual {position_error * 1000:.1f} mm, "
            f"{rotation_error * 57.29578:.1f} deg{extra}"
        )
