"""saytree's node registry: every leaf and guard class by tag, bound to the runtime handles.

This is what py_trees' XML parser needs to rebuild a dumped tree
(``executive.btcpp_xml.from_btcpp_xml(xml, node_registry(ctx))``).
"""

from __future__ import annotations

import functools
from collections.abc import Callable

import py_trees
from py_trees.ports import get_ports_registry

# Imported for their classes: defining a concrete ports-based class registers it.
from primitives.behaviours import conditions, manipulation, motion, people, perception
from primitives.behaviours.base import Leaf
from primitives.context import TaskContext
from trees import guards, root, time
from trees.guards import Guard
from trees.time import Bound

_MODULES = (conditions, manipulation, motion, people, perception, guards, root, time)


def node_classes() -> dict[str, type[py_trees.behaviour.Behaviour]]:
    """Every concrete saytree leaf, guard and time decorator class, by tag.

    Read from py_trees' own ports registry (a concrete ports-based class registers itself under
    its class name when it is defined), keeping saytree's classes.
    """
    saytree = {module.__name__ for module in _MODULES}
    return {
        tag: cls
        for tag, cls in get_ports_registry().items()
        if cls.__module__ in saytree and issubclass(cls, Leaf | Guard | Bound)
    }


def node_registry(ctx: TaskContext) -> dict[str, Callable[..., py_trees.behaviour.Behaviour]]:
    """Tag -> constructor with ``ctx`` bound, for py_trees' XML parser."""
    registry: dict[str, Callable[..., py_trees.behaviour.Behaviour]] = {}
    for name, cls in node_classes().items():
        registry[name] = functools.partial(cls, ctx=ctx)  # type: ignore[call-arg]
    return registry
