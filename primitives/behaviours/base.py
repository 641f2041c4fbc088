"""The base class of saytree's leaves: ports-based py_trees behaviours with typed parameters.

Every leaf is a :class:`py_trees.ports.PortsMixin` behaviour, so py_trees' XML parser can rebuild
a dumped tree from saytree's node registry. A leaf's parameters are its keyword-only
constructor arguments (scene ids, numbers, words), listed in ``PARAMETERS``; the runtime handles
come in ``ctx`` and are bound by the registry (``functools.partial(cls, ctx=ctx)``).
"""

from __future__ import annotations

from typing import Any, ClassVar, get_args

import py_trees
from py_trees.ports import PortInformation, PortsMixin

from primitives.context import TaskContext


class Leaf(PortsMixin, py_trees.behaviour.Behaviour, register=False):
    """A saytree leaf: configuration in ``__init__``, one control step per ``update()``.

    Subclasses declare ``PARAMETERS`` and store every parameter under an attribute of the same
    name (and ports, where a leaf exchanges data on the blackboard). Concrete subclasses register
    themselves in py_trees' ports registry under their class name; abstract intermediates pass
    ``register=False``.
    """

    INPUT_PORTS: dict[str, PortInformation] = {}  # noqa: RUF012 - py_trees' declaration style
    OUTPUT_PORTS: dict[str, PortInformation] = {}  # noqa: RUF012
    PARAMETERS: ClassVar[tuple[str, ...]] = ()

    def __init__(self, name: str, *, ctx: TaskContext, behaviour_class_name: str | None = None) -> None:
        super().__init__(name=name, behaviour_class_name=behaviour_class_name)
        self.ctx = ctx

    def terminate(self, new_status: py_trees.common.Status) -> None:
        """Remember why this leaf failed: the executive reports the latest failure."""
        if new_status == py_trees.common.Status.FAILURE and self.feedback_message:
            self.ctx.memory.failure = f"{self.name}: {self.feedback_message}"

    def parameters(self) -> dict[str, Any]:
        """Return the constructor parameters (what a dump writes and the XML parser passes back)."""
        return {key: getattr(self, key) for key in self.PARAMETERS}


def one_of(leaf: str, parameter: str, value: Any, kind: Any) -> Any:
    """Check a typed parameter (a ``Literal``) when a leaf is built: a misspelt word is an error.

    Raises:
        ValueError: ``value`` is not one of ``kind``'s words (the message names the leaf).
    """
    allowed = get_args(kind)
    if value not in allowed:
        raise ValueError(f"{leaf!r}: {parameter} {value!r} is not one of {', '.join(map(str, allowed))}")
    return value
