"""Tick snapshots: a tree's shape and statuses as one JSON-able dict, the ``/tree/snapshot`` message.

A *snapshot* (:func:`snapshot`) is the ``/tree/snapshot`` message: one dict a node, in pre-order.
Node ids are position paths from the root (``"0"``, ``"0/2"``, ``"0/2/1"``: the root's third
child's second child). They are readable, the same in every run and on every tick while the
tree keeps its shape, which is what lets a replay or a Foxglove panel follow a node; when the
executive swaps a subtree, the new nodes inherit the ids of the positions they take, so compare
``name``/``type`` too when following a node across commands.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

import py_trees

from executive.errors import UsageError

STATUSES = ("RUNNING", "SUCCESS", "FAILURE", "INVALID")
"""py_trees' status values, as a snapshot writes them."""


def _kind(node: py_trees.behaviour.Behaviour) -> str:
    """Classify a node the way the renderers draw it."""
    if isinstance(node, py_trees.composites.Parallel):
        return "parallel"
    if isinstance(node, py_trees.composites.Sequence):
        return "sequence"
    if isinstance(node, py_trees.composites.Selector):
        return "selector"
    if isinstance(node, py_trees.decorators.Decorator):
        return "decorator"
    if isinstance(node, py_trees.composites.Composite):
        return "composite"
    return "leaf"


def parameters_of(node: py_trees.behaviour.Behaviour) -> dict[str, Any] | None:
    """Return a saytree node's ``parameters()``, or ``None`` for nodes without them."""
    parameters = getattr(node, "parameters", None)
    if not callable(parameters):
        return None
    return dict(parameters())


def root_of(
    tree: py_trees.behaviour.Behaviour | py_trees.trees.BehaviourTree,
) -> py_trees.behaviour.Behaviour:
    """The root behaviour of a tree or of a behaviour (itself)."""
    return tree.root if isinstance(tree, py_trees.trees.BehaviourTree) else tree


def _walk(
    node: py_trees.behaviour.Behaviour, node_id: str = "0"
) -> Iterator[tuple[str, py_trees.behaviour.Behaviour]]:
    """Yield ``(id, node)`` in pre-order, ids being position paths."""
    yield node_id, node
    for index, child in enumerate(node.children):
        yield from _walk(child, f"{node_id}/{index}")


def snapshot(
    root: py_trees.behaviour.Behaviour | py_trees.trees.BehaviourTree, tick: int = 0
) -> dict[str, Any]:
    """Capture the tree's shape and statuses: the ``/tree/snapshot`` message.

    Args:
        root: The root behaviour (or a ``BehaviourTree``).
        tick: The tick count to stamp the snapshot with.

    Returns:
        ``{tick, nodes}``, each node ``{id, name, type, status, parent, kind}`` plus ``memory``
        (sequences and selectors), ``params`` (nodes with ``parameters()``) and ``feedback``
        (when the node has a feedback message).
    """
    nodes: list[dict[str, Any]] = []
    parents: dict[int, str] = {}
    for node_id, node in _walk(root_of(root)):
        kind = _kind(node)
        entry: dict[str, Any] = {
            "id": node_id,
            "name": node.name,
            "type": type(node).__name__,
            "status": node.status.value,
            "parent": parents.get(id(node)),
            "kind": kind,
        }
        if kind in ("sequence", "selector"):
            entry["memory"] = bool(getattr(node, "memory", False))
        parameters = parameters_of(node)
        if parameters is not None:
            entry["params"] = parameters
        if node.feedback_message:
            entry["feedback"] = node.feedback_message
        for child in node.children:
            parents[id(child)] = node_id
        nodes.append(entry)
    return {"tick": tick, "nodes": nodes}


def snapshot_nodes(tree: Mapping[str, Any]) -> list[Mapping[str, Any]]:
    """Return a snapshot's nodes after checking the fields the renderers need.

    Raises:
        UsageError: The dict is not a snapshot.
    """
    nodes = tree.get("nodes")
    if not isinstance(nodes, list) or not nodes:
        raise UsageError("not a tree snapshot: it has no nodes")
    for node in nodes:
        if not isinstance(node, Mapping) or not {"id", "name", "status", "parent"} <= node.keys():
            raise UsageError(f"not a tree snapshot: node {node!r} lacks id, name, status or parent")
        if node["status"] not in STATUSES:
            raise UsageError(f"not a tree snapshot: node {node['id']} has status {node['status']!r}")
    ids = [node["id"] for node in nodes]
    if len(set(ids)) != len(ids):
        raise UsageError("not a tree snapshot: node ids repeat")
    if [node["parent"] for node in nodes].count(None) != 1:
        raise UsageError("not a tree snapshot: it needs exactly one root (parent null)")
    return nodes
