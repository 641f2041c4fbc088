"""Subtree factories, one module a verb, plus the guards and the root layout.

Each verb module (``move``, ``grasp``, ``place``, ``speak``, ``identify``, ``follow``) exposes
``make_subtree(step, ctx) -> py_trees.behaviour.Behaviour``; ``stop`` builds the STOP branch.

Names are imported on first use (see :mod:`robot_models.lazy`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from robot_models.lazy import lazy_exports

if TYPE_CHECKING:
    from primitives.actions import ACTIONS, Step
    from trees.build import BuildContext
    from trees.guards import Guard, HoldingGuard, LimitsGuard, ProximityGuard, SimTimeout, StopGuard
    from trees.root import NoCommand, Root, guard, make_root

_EXPORTS = {
    "ACTIONS": "primitives.actions",
    "BuildContext": "trees.build",
    "Guard": "trees.guards",
    "HoldingGuard": "trees.guards",
    "LimitsGuard": "trees.guards",
    "NoCommand": "trees.root",
    "ProximityGuard": "trees.guards",
    "Root": "trees.root",
    "SimTimeout": "trees.guards",
    "Step": "primitives.actions",
    "StopGuard": "trees.guards",
    "guard": "trees.root",
    "make_root": "trees.root",
}

__all__ = [
    "ACTIONS",
    "BuildContext",
    "Guard",
    "HoldingGuard",
    "LimitsGuard",
    "NoCommand",
    "ProximityGuard",
    "Root",
    "SimTimeout",
    "Step",
    "StopGuard",
    "guard",
    "make_root",
]


__getattr__ = lazy_exports(__name__, _EXPORTS)
