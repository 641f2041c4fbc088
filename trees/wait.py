"""``wait``: stay where the robot is, braked and still, for a while or until something happens.

"wait 5 seconds" is a :class:`~primitives.behaviours.conditions.Wait` timer leaf of 5 s (sim
time; a pause freezes it). "wait until alice arrives" is a wait with no end of its own under the
step's ``until`` (and ``timeout``) decorators (:func:`trees.time.bound`).
"""

from __future__ import annotations

import py_trees

from primitives.actions import Step
from primitives.behaviours.conditions import Wait
from primitives.errors import SceneError
from trees.build import BuildContext


def make_subtree(step: Step, ctx: BuildContext) -> py_trees.behaviour.Behaviour:
    """Build the wait leaf (the step's ``until``/``timeout`` are added round it by the compiler)."""
    duration = step.duration
    if duration is None and step.until is None:
        raise SceneError(ctx.scene.source, "steps", "wait needs a duration or something to wait for")
    if duration is not None and not duration > 0:
        raise SceneError(ctx.scene.source, "steps", f"a wait lasts more than 0 s, got {duration!r}")
    name = f"Wait {duration:g} s" if duration is not None else "Wait here"
    return Wait(ctx.unique(name), ctx=ctx.task, duration=float(duration or 0.0))
