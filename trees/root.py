"""The root layout: STOP first, then the guarded task, then idle.

::

    saytree                      Selector(memory=False): re-decides every tick
      ├─ STOP requested?          StopGuard → Brake to rest
      ├─ Task                     the command's guarded subtree (or "No command")
      └─ Idle: hold still         Brake(hold=True): brakes whatever moves, then holds

Because the selector has no memory, a stop request preempts the task in the tick it arrives;
because idle is a brake, a task that fails mid-motion is braked in the same tick too, and the
executive starts the next command only once the robot is at rest.
"""

from __future__ import annotations

from dataclasses import dataclass

import py_trees
from py_trees.common import Status

from primitives.behaviours.base import Leaf
from primitives.behaviours.motion import Brake
from primitives.context import TaskContext
from trees import stop
from trees.guards import HoldingGuard, LimitsGuard, ProximityGuard, SimTimeout


class NoCommand(Leaf):
    """The task slot when no command runs: fails, so the root falls through to idle."""

    def update(self) -> Status:
        return Status.FAILURE


@dataclass
class Root:
    """The root selector and handles to its branches.

    Attributes:
        tree: The py_trees tree (``tree.root`` is the selector).
        stop_branch: The STOP guard.
        task_slot: Where the current command's guarded subtree sits.
        idle: The idle brake.
    """

    tree: py_trees.trees.BehaviourTree
    stop_branch: py_trees.behaviour.Behaviour
    idle: Brake
    ctx: TaskContext

    @property
    def selector(self) -> py_trees.composites.Selector:
        """The root selector."""
        root = self.tree.root
        assert isinstance(root, py_trees.composites.Selector)
        return root

    @property
    def task(self) -> py_trees.behaviour.Behaviour:
        """The task branch currently in the slot."""
        return self.selector.children[1]

    def load(self, subtree: py_trees.behaviour.Behaviour) -> None:
        """Put a command's guarded subtree in the task slot (the slot must be idle)."""
        old = self.task
        if old.status == Status.RUNNING:
            old.stop(Status.INVALID)
        self.tree.replace_subtree(old.id, subtree)

    def unload(self) -> None:
        """Empty the task slot."""
        self.load(NoCommand("No command", ctx=self.ctx))


def make_root(ctx: TaskContext) -> Root:
    """Build the root tree (with an empty task slot)."""
    stop_branch = stop.make_subtree(ctx)
    idle = Brake("Idle: hold still", ctx=ctx, hold=True)
    selector = py_trees.composites.Selector("saytree", memory=False)
    selector.add_children([stop_branch, NoCommand("No command", ctx=ctx), idle])
    tree = py_trees.trees.BehaviourTree(selector)
    tree.setup()  # every node acquires its handles; a command's subtree is set up when compiled
    return Root(tree=tree, stop_branch=stop_branch, idle=idle, ctx=ctx)


def guard(
    subtree: py_trees.behaviour.Behaviour, ctx: TaskContext, *, timeout: float = 0.0, exempt: str = ""
) -> py_trees.behaviour.Behaviour:
    """Wrap a command's subtree in the task guards: timeout, limits, holding, human proximity."""
    proximity = ProximityGuard("Human proximity", child=subtree, ctx=ctx, exempt=exempt)
    holding = HoldingGuard("Holding", child=proximity, ctx=ctx)
    limits = LimitsGuard("Limits and workspace", child=holding, ctx=ctx)
    return SimTimeout("Timeout", child=limits, ctx=ctx, duration=timeout)
