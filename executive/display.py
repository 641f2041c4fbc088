"""Draw behaviour trees: text (py_trees' own), Graphviz dot/svg/png, JSON, and BT.CPP XML on request.

:func:`render` draws a live tree or a ``/tree/snapshot`` dict (:mod:`executive.snapshot`) read back
from a recording (``saytree replay --at``) the same way, except XML, which needs the classes
behind the nodes (:mod:`executive.btcpp_xml`). In dot, svg and png the tree grows left to right,
a chain of guard decorators is one labelled box, the empty task slot is drawn grey (not as a
failure), and ``depth`` cuts the drawing at a depth, saying how many nodes are hidden.
"""

from __future__ import annotations

import json
import shutil
import subprocess
from collections.abc import Iterator, Mapping
from typing import Any

import py_trees
from py_trees.common import ParallelPolicy, Status

from executive.btcpp_xml import to_btcpp_xml
from executive.defaults import DRAWING_FORMATS
from executive.errors import SaytreeError, UsageError
from executive.recording import json_default
from executive.snapshot import root_of, snapshot, snapshot_nodes

FORMATS = DRAWING_FORMATS

Tree = py_trees.behaviour.Behaviour | py_trees.trees.BehaviourTree | Mapping[str, Any]
"""What :func:`render` draws: a root behaviour, a ``BehaviourTree``, or a snapshot dict."""

STATUS_COLOURS: dict[str, tuple[str, str]] = {
    "RUNNING": ("#3d7fd9", "white"),
    "SUCCESS": ("#3a9a4a", "white"),
    "FAILURE": ("#d2423c", "white"),
    "INVALID": ("#d4d4d4", "black"),
}
"""Status -> (fill, font) colour of a node in dot/svg/png renderings."""

_DOT_SHAPES = {
    "sequence": "box",
    "selector": "octagon",
    "parallel": "parallelogram",
    "decorator": "hexagon",
    "composite": "box3d",
    "leaf": "ellipse",
}

_GRAPHVIZ_MISSING = "Graphviz 'dot' not found: apt-get install graphviz (or pick --format dot/ascii/unicode)"


class GraphvizError(SaytreeError):
    """Graphviz is needed for svg/png output and is missing or failed."""


# -- text, from py_trees.display ----------------------------------------------------------------


class _StubLeaf(py_trees.behaviour.Behaviour):
    """A stand-in leaf rebuilt from a snapshot, only ever displayed."""

    def update(self) -> Status:
        return self.status


class _StubDecorator(py_trees.decorators.Decorator):
    """A stand-in decorator rebuilt from a snapshot, only ever displayed."""

    def update(self) -> Status:
        return self.status


class _StubComposite(py_trees.composites.Composite):
    """A stand-in for a custom composite rebuilt from a snapshot, only ever displayed."""

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        yield self


def _stub_tree(tree: Mapping[str, Any]) -> py_trees.behaviour.Behaviour:
    """Rebuild display-only behaviours from a snapshot so ``py_trees.display`` can draw it."""
    nodes = snapshot_nodes(tree)
    children: dict[str | None, list[Mapping[str, Any]]] = {}
    for node in nodes:
        children.setdefault(node["parent"], []).append(node)

    def build(node: Mapping[str, Any]) -> py_trees.behaviour.Behaviour:
        kids = [build(child) for child in children.get(node["id"], [])]
        kind = node.get("kind") or ("composite" if kids else "leaf")
        name = str(node["name"])
        stub: py_trees.behaviour.Behaviour
        if kind == "sequence":
            stub = py_trees.composites.Sequence(name, memory=bool(node.get("memory")), children=kids)
        elif kind == "selector":
            stub = py_trees.composites.Selector(name, memory=bool(node.get("memory")), children=kids)
        elif kind == "parallel":
            stub = py_trees.composites.Parallel(name, policy=ParallelPolicy.SuccessOnAll(), children=kids)
        elif kind == "decorator" and len(kids) == 1:
            stub = _StubDecorator(name, kids[0])
        elif kids:
            stub = _StubComposite(name, children=kids)
        else:
            stub = _StubLeaf(name)
        stub.status = Status(node["status"])
        stub.feedback_message = str(node.get("feedback", ""))
        if isinstance(stub, py_trees.composites.Composite):
            # The live tree's tip (drawn bold) follows current_child: the last child ticked.
            ticked = [kid for kid in kids if kid.status != Status.INVALID]
            stub.current_child = ticked[-1] if ticked else None
        return stub

    return build(children[None][0])


# -- dot -----------------------------------------------------------------------------------------


_DOT_NEWLINE = "\\n"  # a line break inside a DOT label


def _dot_text(text: str) -> str:
    """Escape text for a double-quoted DOT string."""
    return text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", " ")


EMPTY_SLOT = "NoCommand"
"""The type of the task slot's placeholder: it fails by design (the root falls through to idle)."""
QUIET_FAILURES = frozenset({EMPTY_SLOT, "StopGuard"})
"""Node types whose failure is the normal answer (no command, no stop): drawn grey, not red."""
_EMPTY_FILL = ("#f2f2f2", "#777777")


def _quiet(node: Mapping[str, Any]) -> bool:
    return node.get("type") in QUIET_FAILURES and node.get("status") in ("FAILURE", "INVALID")


def _is_chained_decorator(node: Mapping[str, Any], kids: list[Mapping[str, Any]]) -> bool:
    return node.get("kind") == "decorator" and len(kids) == 1


def _dot(tree: Mapping[str, Any], *, show_status: bool, depth: int | None = None) -> str:
    """Write a snapshot as a Graphviz digraph, growing left to right.

    Shapes follow the node kind and fills the status. A chain of single-child decorators (the
    task guards: timeout, limits, holding, human proximity) is one box listing each with its
    status; the empty task slot is grey; below ``depth`` (the root is depth 0) a node's children
    are one "+N nodes" box.
    """
    nodes = snapshot_nodes(tree)
    kids: dict[Any, list[Mapping[str, Any]]] = {}
    for node in nodes:
        kids.setdefault(node["parent"], []).append(node)
    lines = [
        "digraph saytree {",
        '  graph [ordering=out, rankdir=LR, nodesep=0.12, ranksep=0.35, fontname="Helvetica"];',
        '  node [style="filled,rounded", fontname="Helvetica", fontsize=11, penwidth=1.2];',
        '  edge [arrowhead=none, color="#555555"];',
    ]
    edges: list[str] = []

    def colours(node: Mapping[str, Any]) -> tuple[str, str]:
        if _quiet(node):
            return _EMPTY_FILL
        return STATUS_COLOURS[node["status"]] if show_status else ("white", "black")

    def label_of(node: Mapping[str, Any]) -> list[str]:
        kind = str(node.get("kind", "leaf"))
        kind_label = str(node.get("type", kind))
        if kind in ("sequence", "selector"):
            kind_label += " (memory)" if node.get("memory") else " (reactive)"
        label = [_dot_text(str(node["name"])), _dot_text(kind_label)]
        if node.get("type") == EMPTY_SLOT:
            label.append("empty task slot")
        elif _quiet(node) and show_status:
            label.append(_dot_text(str(node.get("feedback") or "no")))
        elif show_status:
            label.append(str(node["status"]))
        return label

    def count(node: Mapping[str, Any]) -> int:
        return 1 + sum(count(kid) for kid in kids.get(node["id"], []))

    def draw(node: Mapping[str, Any], level: int, parent: str | None) -> None:
        node_id = _dot_text(str(node["id"]))
        chain = [node]
        while _is_chained_decorator(chain[-1], kids.get(chain[-1]["id"], [])):
            child = kids[chain[-1]["id"]][0]
            if child.get("kind") != "decorator" or not kids.get(child["id"]):
                break
            chain.append(child)
        if len(chain) > 1:  # the guards, outermost first, as one box
            rows = [
                f"{_dot_text(str(n['name']))}{': ' + str(n['status']) if show_status else ''}" for n in chain
            ]
            fill, font = colours(chain[0])
            lines.append(
                f'  "{node_id}" [label="{_DOT_NEWLINE.join(["guards", *rows])}", shape=hexagon, '
                f'fillcolor="{fill}", fontcolor="{font}"];'
            )
            below = chain[-1]
        else:
            fill, font = colours(node)
            attributes = [
                f'label="{_DOT_NEWLINE.join(label_of(node))}"',
                f"shape={_DOT_SHAPES.get(str(node.get('kind', 'leaf')), 'ellipse')}",
                f'fillcolor="{fill}"',
                f'fontcolor="{font}"',
            ]
            if node.get("type") == EMPTY_SLOT:
                attributes.append('style="filled,rounded,dashed"')
            if node.get("feedback"):
                attributes.append(f'tooltip="{_dot_text(str(node["feedback"]))}"')
            lines.append(f'  "{node_id}" [{", ".join(attributes)}];')
            below = node
        if parent is not None:
            edges.append(f'  "{parent}" -> "{node_id}";')
        children = kids.get(below["id"], [])
        if not children:
            return
        if depth is not None and level >= depth:
            hidden = sum(count(kid) for kid in children)
            more = f"{node_id}/+"
            lines.append(
                f'  "{more}" [label="+{hidden} nodes", shape=note, fillcolor="white", fontcolor="#555555"];'
            )
            edges.append(f'  "{node_id}" -> "{more}";')
            return
        for kid in children:
            draw(kid, level + 1, node_id)

    draw(kids[None][0], 0, None)
    return "\n".join([*lines, *edges, "}"]) + "\n"


def _graphviz(dot: str, fmt: str) -> bytes:
    """Lay out DOT text with Graphviz.

    Raises:
        GraphvizError: ``dot`` is not installed or failed.
    """
    executable = shutil.which("dot")
    if executable is None:
        raise GraphvizError(_GRAPHVIZ_MISSING)
    try:
        result = subprocess.run(
            [executable, f"-T{fmt}"], input=dot.encode("utf-8"), capture_output=True, check=False
        )
    except OSError as exc:
        raise GraphvizError(f"{_GRAPHVIZ_MISSING} ({exc})") from exc
    if result.returncode != 0:
        problem = result.stderr.decode("utf-8", "replace").strip().splitlines()
        raise GraphvizError(
            f"Graphviz 'dot' failed: {problem[0] if problem else f'exit {result.returncode}'}"
        )
    return result.stdout


# -- render --------------------------------------------------------------------------------------


def render(tree: Tree, fmt: str, *, show_status: bool = True, depth: int | None = None) -> str | bytes:
    """Render a tree, live or from a snapshot, in one of :data:`FORMATS`.

    Args:
        tree: A root behaviour, a ``BehaviourTree``, or a snapshot dict (``/tree/snapshot``).
        fmt: ``ascii``/``unicode`` (``py_trees.display``), ``dot`` (Graphviz source, coloured by
            status), ``svg``/``png`` (laid out by Graphviz ``dot``), ``xml`` (BehaviorTree.CPP v4;
            live trees only) or ``json`` (the snapshot).
        show_status: Draw statuses (and feedback messages in text); the JSON always has them.
        depth: dot/svg/png only: draw down to this depth (the root is 0), the rest as counts.

    Returns:
        Text, or bytes for ``png``.

    Raises:
        UsageError: Unknown format, XML asked of a snapshot, or a dict that is not a snapshot.
        GraphvizError: svg/png without a working Graphviz.
    """
    if fmt not in FORMATS:
        raise UsageError(f"unknown format {fmt!r} (choose from {', '.join(FORMATS)})")
    if fmt in ("ascii", "unicode"):
        root = _stub_tree(tree) if isinstance(tree, Mapping) else root_of(tree)
        draw = py_trees.display.ascii_tree if fmt == "ascii" else py_trees.display.unicode_tree
        return draw(root, show_status=show_status)
    if fmt == "xml":
        if isinstance(tree, Mapping):
            raise UsageError("xml needs the live tree: a snapshot keeps no classes or ports")
        return to_btcpp_xml(tree)
    data = tree if isinstance(tree, Mapping) else snapshot(tree)
    if fmt == "json":
        return json.dumps(data, indent=2, ensure_ascii=False, default=json_default) + "\n"
    dot = _dot(data, show_status=show_status, depth=depth)
    if fmt == "dot":
        return dot
    image = _graphviz(dot, fmt)
    return image.decode("utf-8") if fmt == "svg" else image
