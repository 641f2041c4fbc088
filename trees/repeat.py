"""``repeat``: run a few steps again and again, a number of times or until something happens.

::

    Repeat 3 times               py_trees Repeat(num_success=3): one round after another
      └─ Each time               Sequence(memory): the steps, in order, each under its own bounds
          ├─ Drive to kitchen
          └─ Drive to living_room

A round that succeeds starts again from its first step in the next tick (every node of the round
is initialised again: a drive plans anew from where the robot is). A failed round fails the
repeat when it counts rounds; a repeat that runs ``until`` something happens (and no count) takes
a failed round as one more try (``Try again``: "keep looking for the keys until you see them"),
its ``until``/``timeout`` decorators (:func:`trees.time.bound`) end it.
"""

from __future__ import annotations

from collections.abc import Callable

import py_trees

from primitives.actions import Step
from primitives.errors import SceneError
from trees.build import BuildContext

StepCompiler = Callable[[Step], py_trees.behaviour.Behaviour]
"""Builds one repeated step's subtree with the same treatment as a command's steps."""


def make_subtree(step: Step, ctx: BuildContext, compile_step: StepCompiler) -> py_trees.behaviour.Behaviour:
    """Build the repeat: its steps (compiled by ``compile_step``) in a round, under py_trees' Repeat.

    Raises:
        SceneError: No steps to repeat, or neither a count (at least 1) nor a condition.
    """
    source = ctx.scene.source
    if not step.steps:
        raise SceneError(source, "steps", "repeat needs steps to repeat")
    times = step.times
    if times is None and step.until is None:
        raise SceneError(source, "steps", "repeat needs a number of times or something to wait for")
    if times is not None and (isinstance(times, bool) or not isinstance(times, int) or times < 1):
        raise SceneError(source, "steps", f"repeat runs at least once, got times={times!r}")
    name = (
        _label(times) if times is not None else f"Repeat until {step.until.describe()}" if step.until else ""
    )
    label = ctx.unique(name)
    parts = [compile_step(s) for s in step.steps]
    round_: py_trees.behaviour.Behaviour
    if len(parts) == 1:
        round_ = parts[0]
    else:
        round_ = py_trees.composites.Sequence(ctx.unique("Each time"), memory=True, children=parts)
    if times is None:
        round_ = py_trees.decorators.FailureIsSuccess(name=ctx.unique("Try again"), child=round_)
    return py_trees.decorators.Repeat(
        name=label, child=round_, num_success=times if times is not None else -1
    )


def _label(times: int) -> str:
    return {1: "Do once", 2: "Repeat twice"}.get(times, f"Repeat {times} times")
