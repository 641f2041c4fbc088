"""Compile parsed steps into one guarded py_trees subtree per command."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from types import MappingProxyType

import py_trees

from executive.errors import SaytreeError
from primitives.behaviours.motion import MotionLeaf
from primitives.context import TaskContext
from trees import follow, grasp, identify, move, place, speak
from trees.build import BuildContext
from trees.root import guard
from trees.step import Step

Factory = Callable[[Step, BuildContext], py_trees.behaviour.Behaviour]

FACTORIES: MappingProxyType[str, Factory] = MappingProxyType(
    {
        "move": move.make_subtree,
        "grasp": grasp.make_subtree,
        "place": place.make_subtree,
        "speak": speak.make_subtree,
        "identify": identify.make_subtree,
        "follow": follow.make_subtree,
    }
)
"""One subtree factory a verb. ``stop``/``pause``/``resume``/``cancel`` are executive signals."""

DEFAULT_TIMEOUT = 600.0  # [s] of sim time a command may run (follow: no timeout)


class CompileError(SaytreeError):
    """Steps that cannot become a tree in the current world (named step and reason)."""

    def __init__(self, index: int, step: Step, problem: str) -> None:
        self.index = index
        self.step = step
        self.problem = problem
        super().__init__(f"step {index + 1} ({step.describe()}): {problem}")


def compile_steps(
    steps: Sequence[Step], ctx: TaskContext, *, name: str, timeout: float | None = None
) -> py_trees.behaviour.Behaviour:
    """Build the guarded subtree of one command: its steps in sequence, under the task guards.

    Args:
        steps: The command's steps, in order.
        ctx: The runtime handles.
        name: The command's node name ("cmd-3: go to the kitchen").
        timeout: Sim seconds the command may run; ``None``: the default (none for follow).

    Raises:
        CompileError: A step refers to something the world cannot provide now.
    """
    build = BuildContext.for_scene(
        ctx, {name, "saytree", "STOP requested?", "Brake to rest", "Idle: hold still"}
    )
    sequence = py_trees.composites.Sequence(name, memory=True)
    for index, step in enumerate(steps):
        factory = FACTORIES.get(step.action)
        if factory is None:
            raise CompileError(index, step, f"{step.action!r} is not an action a subtree exists for")
        try:
            subtree = factory(step, build)
        except SaytreeError as exc:
            raise CompileError(index, step, getattr(exc, "problem", str(exc))) from None
        except KeyError as exc:
            raise CompileError(index, step, f"unknown name {exc}") from None
        for node in subtree.iterate():
            if isinstance(node, MotionLeaf):  # the step's speed and manner are its motions' limits
                node.set_profile(step.speed, step.manner)
        sequence.add_child(subtree)
    if timeout is None:
        timeout = 0.0 if any(s.action == "follow" for s in steps) else DEFAULT_TIMEOUT
    return guard(sequence, ctx, timeout=timeout, exempt=build.exempt)
