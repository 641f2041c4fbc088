"""Speed classes and manners as motion limits: the fractions of the robot's limits a motion may use.

A step says how to move (``speed: slow``, ``manner: careful``); the safety policy's ``motion``
table turns that into a :class:`MotionProfile`: scale factors on the Ruckig velocity,
acceleration and jerk limits of the base and of the joints, plus, for the careful manners, a
slower final approach and a smaller release height. Every factor is a fraction of the robot's
limits file, so no class can exceed it (``fast`` is at most 1). A speed class and a manner
compose by the lower factor of each, and the human-proximity guard's slow-down composes the same
way: the lowest limit wins.

Brakes never use a profile: stopping is always as fast as the robot's jerk limits allow.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from primitives.errors import MotionError

DEFAULT_RELEASE_HEIGHT = 0.02  # [m] let go this far above a surface: the object settles, nothing is pressed


def _fraction(what: str, value: float) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise MotionError(f"{what} must be a number in (0, 1], got {value!r}")
    if not 0.0 < value <= 1.0:
        raise MotionError(f"{what} must be in (0, 1], got {value!r}")
    return float(value)


@dataclass(frozen=True, kw_only=True)
class LimitScale:
    """Fractions of the limits file's maximum velocity, acceleration and jerk, each in (0, 1]."""

    velocity: float = 1.0  # [-] of max velocity
    acceleration: float = 1.0  # [-] of max acceleration
    jerk: float = 1.0  # [-] of max jerk

    def __post_init__(self) -> None:
        for name in ("velocity", "acceleration", "jerk"):
            _fraction(f"{name} scale", getattr(self, name))

    @classmethod
    def of(cls, scale: float | LimitScale) -> LimitScale:
        """Return ``scale`` as a :class:`LimitScale` (a bare number scales the velocity only)."""
        if isinstance(scale, LimitScale):
            return scale
        return cls(velocity=_fraction("speed scale", scale))

    def lowest(self, other: LimitScale) -> LimitScale:
        """Return the lower factor of each limit (two constraints that both hold)."""
        if other is FULL or other == self:
            return self  # the usual case, every tick: no new object
        return LimitScale(
            velocity=min(self.velocity, other.velocity),
            acceleration=min(self.acceleration, other.acceleration),
            jerk=min(self.jerk, other.jerk),
        )

    def capped(self, velocity: float) -> LimitScale:
        """Return this scale with the velocity factor at most ``velocity``."""
        if velocity >= self.velocity:
            return self
        return LimitScale(velocity=velocity, acceleration=self.acceleration, jerk=self.jerk)


FULL = LimitScale()
"""The robot's limits as its limits file gives them."""


@dataclass(frozen=True, kw_only=True)
class MotionProfile:
    """How a step's motions run.

    Attributes:
        name: What it was made from (``slow``, ``normal careful``), for dumps and messages.
        scale: Factors on every motion's limits.
        approach: Velocity factor of the last few centimetres of a grasp or a place (reach to
            the object, lower onto the surface), at most ``scale.velocity``.
        release_height: How far above the surface an object is let go [m].
    """

    name: str = "normal"
    scale: LimitScale = FULL
    approach: float = 1.0  # [-] of max velocity
    release_height: float = DEFAULT_RELEASE_HEIGHT  # [m]

    def __post_init__(self) -> None:
        _fraction("approach scale", self.approach)
        if not (math.isfinite(self.release_height) and 0.0 <= self.release_height <= 0.1):
            raise MotionError(f"release height must be within 0..0.1 m, got {self.release_height!r}")

    @property
    def approach_scale(self) -> LimitScale:
        """The scale of the final approach: the profile's, slowed to ``approach``."""
        return self.scale.capped(self.approach)

    def lowest(self, other: MotionProfile) -> MotionProfile:
        """Combine two profiles that both hold: the lower of every factor, the smaller drop."""
        return MotionProfile(
            name=f"{self.name} {other.name}",
            scale=self.scale.lowest(other.scale),
            approach=min(self.approach, other.approach),
            release_height=min(self.release_height, other.release_height),
        )


@dataclass(frozen=True)
class MotionProfiles:
    """The table from speed classes and manners to motion profiles (the policy's ``motion``).

    Attributes:
        speeds: Speed class (``slow``, ``normal``, ``fast``) -> profile; ``normal`` is used when a
            step names no speed.
        manners: Manner (``careful``, ``gentle``) -> profile; manners not listed do not change
            motion (``quietly``).
    """

    speeds: Mapping[str, MotionProfile] = field(
        default_factory=lambda: MappingProxyType({"normal": MotionProfile()})
    )
    manners: Mapping[str, MotionProfile] = field(default_factory=lambda: MappingProxyType({}))

    def resolve(self, speed: str | None, manner: str | None) -> MotionProfile:
        """Return the profile of a step's ``speed`` and ``manner`` (the lower limit of both wins)."""
        base = self.speeds.get(speed or "normal") or self.speeds.get("normal") or MotionProfile()
        extra = self.manners.get(manner or "")
        return base if extra is None else base.lowest(extra)


UNSCALED = MotionProfiles()
"""Every class at the robot's full limits (for contexts built without a policy)."""


__all__ = ["DEFAULT_RELEASE_HEIGHT", "FULL", "UNSCALED", "LimitScale", "MotionProfile", "MotionProfiles"]
