"""``speak``: say something, turning to the person first when it is addressed to someone."""

from __future__ import annotations

import py_trees

from primitives.actions import Step
from primitives.behaviours.motion import LookAt
from primitives.behaviours.perception import Say
from trees.build import BuildContext


def make_subtree(step: Step, ctx: BuildContext) -> py_trees.behaviour.Behaviour:
    """Build the subtree for a speak step (a look at the listener, then the utterance)."""
    text = step.text or ""
    say = Say(ctx.unique(f"Say {text!r}"), ctx=ctx.task, text=text, to=step.to or "")
    if not step.to or ctx.scene.kind_of(step.to) != "person":
        return say
    root = py_trees.composites.Sequence(ctx.unique(f"Speak to {step.to}"), memory=True)
    root.add_children([LookAt(ctx.unique(f"Face {step.to}"), ctx=ctx.task, target=step.to), say])
    return root
