"""Show behaviour trees: text and Graphviz renderings, tick snapshots, BehaviorTree.CPP XML.

A *snapshot* (:func:`snapshot`) is the ``/tree/snapshot`` message: one dict a node, in pre-order.
Node ids are position paths from the root (``"0"``, ``"0/2"``, ``"0/2/1"``: the root's third
child's second child). They are readable, the same in every run and on every tick while the
tree keeps its shape, which is what lets a replay or a Foxglove panel follow a node; when the
executive swaps a subtree, the new nodes inherit the ids of the positions they take, so compare
``name``/``type`` too when following a node across commands.

Everything :func:`render` draws from a live tree it can also draw from a snapshot read back from a
recording (``saytree replay --at``), except XML, which needs the classes behind the nodes.

XML is BehaviorTree.CPP v4, so Groot2 opens a dump and py_trees' own parser
(``py_trees.parsers.behaviour_tree_xml``) rebuilds the tree from saytree's node registry
(:func:`from_btcpp_xml`). Composites map onto BT.CPP's memory semantics::

    Sequence(memory=True)   <-> Sequence          Selector(memory=True)   <-> Fallback
    Sequence(memory=False)  <-> ReactiveSequence  Selector(memory=False)  <-> ReactiveFallback
    Parallel(SuccessOnAll)  <-> Parallel success_count="-1" failure_count="1"
    Parallel(SuccessOnOne)  <-> Parallel success_count="1"  failure_count="1"

and py_trees' decorators onto BT.CPP's where one means the same (``FailureIsSuccess`` <->
``ForceSuccess``, ``SuccessIsFailure`` <-> ``ForceFailure``, ``Retry`` <-> ``RetryUntilSuccessful``,
``Repeat``, ``Timeout``, ``Inverter``). Leaves and guards are written as
``<Tag name="..." param="..."/>`` with their ``parameters()`` as attributes, and listed with
their ports in ``<TreeNodesModel>``; a leaf class may set ``BTCPP_KIND = "Condition"`` to be
modelled as a condition (default ``Action``).

Limits of the XML round trip: py_trees' parser requires node names to be unique along each path
(siblings must not share a name); nodes whose configuration is code (``EternalGuard``'s
condition, plain py_trees behaviours) are written for viewing but cannot be read back; a
parameter that is ``None`` is omitted (the constructor's default must be ``None``); strings
must not contain ``{`` or ``}`` (BT.CPP's blackboard references) and list items not ``,``/``;``.
"""

from __future__ import annotations

import functools
import inspect
import json
import shutil
import subprocess
import tempfile
import types
import typing
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterator, Mapping, Sequence
from enum import Enum
from pathlib import Path
from typing import Any

import py_trees
from py_trees.common import ParallelPolicy, Status
from py_trees.parsers.behaviour_tree_xml import parse_behaviour_tree_xml
from py_trees.ports import PortsMixin

from executive.defaults import DRAWING_FORMATS
from executive.errors import InputFileError, SaytreeError, UsageError
from executive.recording import json_default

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


# -- snapshots ---------------------------------------------------------------------------------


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


def _parameters(node: py_trees.behaviour.Behaviour) -> dict[str, Any] | None:
    """Return a saytree node's ``parameters()``, or ``None`` for nodes without them."""
    parameters = getattr(node, "parameters", None)
    if not callable(parameters):
        return None
    return dict(parameters())


def _root_of(
    tree: py_trees.behaviour.Behaviour | py_trees.trees.BehaviourTree,
) -> py_trees.behaviour.Behaviour:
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
    for node_id, node in _walk(_root_of(root)):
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
        parameters = _parameters(node)
        if parameters is not None:
            entry["params"] = parameters
        if node.feedback_message:
            entry["feedback"] = node.feedback_message
        for child in node.children:
            parents[id(child)] = node_id
        nodes.append(entry)
    return {"tick": tick, "nodes": nodes}


def _snapshot_nodes(tree: Mapping[str, Any]) -> list[Mapping[str, Any]]:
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
        if node["status"] not in STATUS_COLOURS:
            raise UsageError(f"not a tree snapshot: node {node['id']} has status {node['status']!r}")
    ids = [node["id"] for node in nodes]
    if len(set(ids)) != len(ids):
        raise UsageError("not a tree snapshot: node ids repeat")
    if [node["parent"] for node in nodes].count(None) != 1:
        raise UsageError("not a tree snapshot: it needs exactly one root (parent null)")
    return nodes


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
    nodes = _snapshot_nodes(tree)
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


def _dot(tree: Mapping[str, Any], *, show_status: bool) -> str:
    """Write a snapshot as a Graphviz digraph: shape by node kind, fill colour by status."""
    lines = [
        "digraph saytree {",
        '  graph [ordering=out, rankdir=TB, nodesep=0.25, ranksep=0.45, fontname="Helvetica"];',
        '  node [style="filled,rounded", fontname="Helvetica", fontsize=11, penwidth=1.2];',
        '  edge [arrowhead=none, color="#555555"];',
    ]
    edges = []
    for node in _snapshot_nodes(tree):
        kind = str(node.get("kind", "leaf"))
        kind_label = str(node.get("type", kind))
        if kind in ("sequence", "selector"):
            kind_label += " (memory)" if node.get("memory") else " (reactive)"
        label = [_dot_text(str(node["name"])), _dot_text(kind_label)]
        fill, font = STATUS_COLOURS[node["status"]] if show_status else ("white", "black")
        if show_status:
            label.append(node["status"])
        attributes = [
            f'label="{_DOT_NEWLINE.join(label)}"',
            f"shape={_DOT_SHAPES.get(kind, 'ellipse')}",
            f'fillcolor="{fill}"',
            f'fontcolor="{font}"',
        ]
        if node.get("feedback"):
            attributes.append(f'tooltip="{_dot_text(str(node["feedback"]))}"')
        lines.append(f'  "{_dot_text(str(node["id"]))}" [{", ".join(attributes)}];')
        if node["parent"] is not None:
            edges.append(f'  "{_dot_text(str(node["parent"]))}" -> "{_dot_text(str(node["id"]))}";')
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


def render(tree: Tree, fmt: str, *, show_status: bool = True) -> str | bytes:
    """Render a tree, live or from a snapshot, in one of :data:`FORMATS`.

    Args:
        tree: A root behaviour, a ``BehaviourTree``, or a snapshot dict (``/tree/snapshot``).
        fmt: ``ascii``/``unicode`` (``py_trees.display``), ``dot`` (Graphviz source, coloured by
            status), ``svg``/``png`` (laid out by Graphviz ``dot``), ``xml`` (BehaviorTree.CPP v4;
            live trees only) or ``json`` (the snapshot).
        show_status: Draw statuses (and feedback messages in text); the JSON always has them.

    Returns:
        Text, or bytes for ``png``.

    Raises:
        UsageError: Unknown format, XML asked of a snapshot, or a dict that is not a snapshot.
        GraphvizError: svg/png without a working Graphviz.
    """
    if fmt not in FORMATS:
        raise UsageError(f"unknown format {fmt!r} (choose from {', '.join(FORMATS)})")
    if fmt in ("ascii", "unicode"):
        root = _stub_tree(tree) if isinstance(tree, Mapping) else _root_of(tree)
        draw = py_trees.display.ascii_tree if fmt == "ascii" else py_trees.display.unicode_tree
        return draw(root, show_status=show_status)
    if fmt == "xml":
        if isinstance(tree, Mapping):
            raise UsageError("xml needs the live tree: a snapshot keeps no classes or ports")
        return to_btcpp_xml(tree)
    data = tree if isinstance(tree, Mapping) else snapshot(tree)
    if fmt == "json":
        return json.dumps(data, indent=2, ensure_ascii=False, default=json_default) + "\n"
    dot = _dot(data, show_status=show_status)
    if fmt == "dot":
        return dot
    image = _graphviz(dot, fmt)
    return image.decode("utf-8") if fmt == "svg" else image


# -- BehaviorTree.CPP XML: export ------------------------------------------------------------------

# py_trees decorator -> (BT.CPP tag, {py_trees attribute: (BT.CPP attribute, to BT.CPP value)})
_DECORATORS_OUT: dict[
    type[py_trees.behaviour.Behaviour], tuple[str, dict[str, tuple[str, Callable[[Any], Any]]]]
] = {
    py_trees.decorators.Inverter: ("Inverter", {}),
    py_trees.decorators.FailureIsSuccess: ("ForceSuccess", {}),
    py_trees.decorators.SuccessIsFailure: ("ForceFailure", {}),
    py_trees.decorators.Retry: ("RetryUntilSuccessful", {"num_failures": ("num_attempts", int)}),
    py_trees.decorators.Repeat: ("Repeat", {"num_success": ("num_cycles", int)}),
    py_trees.decorators.Timeout: ("Timeout", {"duration": ("msec", lambda seconds: seconds * 1000.0)}),
}

# BT.CPP nodes that Groot2 knows already: they stay out of <TreeNodesModel>.
_BTCPP_BUILTINS = frozenset(
    {
        "Sequence",
        "ReactiveSequence",
        "SequenceWithMemory",
        "Fallback",
        "ReactiveFallback",
        "Parallel",
        "Inverter",
        "ForceSuccess",
        "ForceFailure",
        "RetryUntilSuccessful",
        "Repeat",
        "Timeout",
    }
)

_CPP_TYPES = {float: "double", int: "int", str: "std::string", bool: "bool"}


def _xml_scalar(node: str, key: str, value: Any) -> str:
    """Write one parameter value the way py_trees' parser converts it back.

    Raises:
        UsageError: The value has no XML form.
    """
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        return repr(value)
    if isinstance(value, str):
        return value
    if isinstance(value, Enum):
        return value.name
    raise UsageError(f"{node}: parameter {key}={value!r} has no BehaviorTree.CPP XML form")


def _xml_value(node: str, key: str, value: Any) -> str:
    """Write a parameter value: scalars as themselves, sequences ``;``-separated (BT.CPP's way)."""
    if isinstance(value, list | tuple):
        return ";".join(_xml_scalar(node, key, item) for item in value)
    return _xml_scalar(node, key, value)


def _number(value: float) -> str:
    """Write a number without a gratuitous ``.0`` (BT.CPP reads ``msec`` as an integer)."""
    return str(int(value)) if float(value).is_integer() else repr(float(value))


def _resolved_hints(cls: type) -> dict[str, Any]:
    """Return the constructor parameter types of ``cls`` with string annotations evaluated.

    Modules using ``from __future__ import annotations`` keep annotations as strings, which
    py_trees' parser cannot convert XML attributes to; each one is evaluated in the globals of
    the ``__init__`` that declares it (most-derived first, as the parser looks them up).
    Annotations that do not resolve at run time (``TYPE_CHECKING`` imports) are left out.
    """
    hints: dict[str, Any] = {}
    for klass in cls.__mro__:
        init = vars(klass).get("__init__")
        if not inspect.isfunction(init):
            continue
        for name, annotation in init.__annotations__.items():
            if name in hints or name == "return":
                continue
            holder = types.SimpleNamespace(__annotations__={name: annotation})
            try:
                hints[name] = typing.get_type_hints(holder, globalns=init.__globals__)[name]
            except (NameError, TypeError, SyntaxError, AttributeError):
                continue
    return hints


def _cpp_type(annotation: Any) -> str | None:
    """Map a parameter type to the C++ type name Groot2 shows, if there is an obvious one."""
    if annotation in _CPP_TYPES:
        return _CPP_TYPES[annotation]
    arguments = [argument for argument in typing.get_args(annotation) if argument is not type(None)]
    if len(arguments) == 1 and typing.get_origin(annotation) in (typing.Union, types.UnionType):
        return _CPP_TYPES.get(arguments[0])
    return None


def _model(cls: type, kind: str, parameters: Sequence[str]) -> ET.Element:
    """Describe a node class for Groot2's ``<TreeNodesModel>``: its kind and ports."""
    element = ET.Element(kind)
    hints = _resolved_hints(cls)
    ports: dict[str, str] = {}
    if issubclass(cls, PortsMixin):
        ports.update(dict.fromkeys(cls.input_ports(), "input_port"))
        ports.update(dict.fromkeys(cls.output_ports(), "output_port"))
    ports.update(dict.fromkeys(parameters, "input_port"))
    for name, direction in ports.items():
        port = ET.SubElement(element, direction, name=name)
        cpp_type = _cpp_type(hints.get(name))
        if cpp_type is not None:
            port.set("type", cpp_type)
    return element


def _xml_element(node: py_trees.behaviour.Behaviour, models: dict[str, ET.Element]) -> ET.Element:
    """Write one node (and its subtree) as BT.CPP XML, collecting the models of custom nodes.

    Raises:
        UsageError: A parallel policy or parameter BT.CPP cannot express.
    """
    attributes: dict[str, str] = {"name": node.name}
    model_kind = "Action"
    if isinstance(node, py_trees.composites.Parallel):
        tag = "Parallel"
        policy = node.policy
        if isinstance(policy, ParallelPolicy.SuccessOnOne):
            attributes["success_count"] = "1"
        elif isinstance(policy, ParallelPolicy.SuccessOnAll) and policy.synchronise:
            attributes["success_count"] = "-1"
        else:
            raise UsageError(
                f"{node.name}: parallel policy {type(policy).__name__}"
                f"(synchronise={policy.synchronise}) has no BehaviorTree.CPP equivalent"
            )
        attributes["failure_count"] = "1"
    elif isinstance(node, py_trees.composites.Sequence) and not isinstance(node, PortsMixin):
        tag = "Sequence" if node.memory else "ReactiveSequence"
    elif isinstance(node, py_trees.composites.Selector) and not isinstance(node, PortsMixin):
        tag = "Fallback" if node.memory else "ReactiveFallback"
    elif type(node) in _DECORATORS_OUT:
        tag, renames = _DECORATORS_OUT[type(node)]
        for attribute, (btcpp_attribute, convert) in renames.items():
            attributes[btcpp_attribute] = _number(convert(getattr(node, attribute)))
    else:
        tag = node.behaviour_class_name if isinstance(node, PortsMixin) else type(node).__name__
        if isinstance(node, py_trees.decorators.Decorator):
            model_kind = "Decorator"
        elif isinstance(node, py_trees.composites.Composite):
            model_kind = "Control"
        else:
            model_kind = str(getattr(node, "BTCPP_KIND", "Action"))
        parameters = _parameters(node) or {}
        for key, value in parameters.items():
            if value is not None:
                attributes[key] = _xml_value(node.name, key, value)
        if tag not in models and tag not in _BTCPP_BUILTINS:
            models[tag] = _model(type(node), model_kind, list(parameters))
            models[tag].set("ID", tag)
    element = ET.Element(tag, attributes)
    for child in node.children:
        element.append(_xml_element(child, models))
    return element


def to_btcpp_xml(root: py_trees.behaviour.Behaviour | py_trees.trees.BehaviourTree) -> str:
    """Write a tree as BehaviorTree.CPP v4 XML that Groot2 opens and :func:`from_btcpp_xml` reads.

    Args:
        root: The root behaviour (or a ``BehaviourTree``).

    Returns:
        ``<root BTCPP_format="4" main_tree_to_execute="MainTree">`` with the tree as
        ``<BehaviorTree ID="MainTree">`` and every custom node class in ``<TreeNodesModel>``.

    Raises:
        UsageError: The tree holds something BT.CPP XML cannot express (see the module notes).
    """
    models: dict[str, ET.Element] = {}
    document = ET.Element("root", {"BTCPP_format": "4", "main_tree_to_execute": "MainTree"})
    main = ET.SubElement(document, "BehaviorTree", ID="MainTree")
    main.append(_xml_element(_root_of(root), models))
    model = ET.SubElement(document, "TreeNodesModel")
    for tag in sorted(models):
        model.append(models[tag])
    ET.indent(document, space="  ")
    return ET.tostring(document, encoding="unicode") + "\n"


# -- BehaviorTree.CPP XML: import ------------------------------------------------------------------

# BT.CPP control node -> (py_trees parser tag, memory)
_CONTROLS_IN = {
    "Sequence": ("Sequence", "true"),
    "SequenceWithMemory": ("Sequence", "true"),
    "ReactiveSequence": ("Sequence", "false"),
    "Fallback": ("Fallback", "true"),
    "ReactiveFallback": ("Fallback", "false"),
}

# BT.CPP decorator -> (py_trees parser tag, {BT.CPP attribute: (py_trees attribute, converter)})
_DECORATORS_IN: dict[str, tuple[str, dict[str, tuple[str, Callable[[str], str]]]]] = {
    "ForceSuccess": ("FailureIsSuccess", {}),
    "ForceFailure": ("SuccessIsFailure", {}),
    "RetryUntilSuccessful": ("Retry", {"num_attempts": ("num_failures", str)}),
    "Repeat": ("Repeat", {"num_cycles": ("num_success", str)}),
    "Timeout": ("Timeout", {"msec": ("duration", lambda msec: repr(float(msec) / 1000.0))}),
}

_EXPLICIT_KINDS = frozenset({"Action", "Condition", "Decorator", "Control", "SubTree"})


def _to_parser_vocabulary(element: ET.Element, registry: Mapping[str, Any], source: str) -> None:
    """Rewrite BT.CPP node names in place to the tags py_trees' parser understands.

    Registry entries win, as in the parser: a tag the registry defines is left alone.

    Raises:
        InputFileError: A Parallel whose thresholds py_trees cannot express.
    """
    if element.tag in _EXPLICIT_KINDS - {"SubTree"} and "ID" in element.attrib:
        element.tag = element.attrib.pop("ID")  # <Action ID="Walk"/> is BT.CPP's long form of <Walk/>
    tag = element.tag
    if tag not in registry:
        if tag in _CONTROLS_IN:
            element.tag, memory = _CONTROLS_IN[tag]
            element.set("memory", memory)
        elif tag == "Parallel":
            element.set("policy", _parallel_policy(element, source))
            element.attrib.pop("success_count", None)
            element.attrib.pop("failure_count", None)
        elif tag in _DECORATORS_IN:
            element.tag, renames = _DECORATORS_IN[tag]
            for btcpp_attribute, (attribute, convert) in renames.items():
                if btcpp_attribute in element.attrib:
                    element.set(attribute, convert(element.attrib.pop(btcpp_attribute)))
    for child in element:
        _to_parser_vocabulary(child, registry, source)


def _parallel_policy(element: ET.Element, source: str) -> str:
    """Map a BT.CPP Parallel's thresholds to a py_trees parallel policy name.

    Raises:
        InputFileError: Thresholds py_trees cannot express.
    """
    name = element.get("name", "Parallel")
    success_count = element.get("success_count", "-1").strip()
    failure_count = element.get("failure_count", "1").strip()
    if failure_count != "1":
        raise InputFileError(
            source, name, f"failure_count={failure_count}: py_trees parallels fail on the first failure"
        )
    if success_count == "1":
        return "success_on_one"
    if success_count in ("-1", str(len(element))):
        return "success_on_all"
    raise InputFileError(source, name, f"success_count={success_count}: py_trees needs 1 or all (-1)")


def _typed_entry(entry: Any) -> Any:
    """Wrap a registry entry so py_trees' parser sees evaluated constructor types.

    The parser converts XML attribute strings by the constructor's annotations, read with
    ``inspect.signature``; a partial carrying an evaluated ``__signature__`` gives it real types
    without touching the class. Anything that is not a class or a partial of one is passed on
    untouched for the parser to judge.
    """
    if isinstance(entry, functools.partial):
        typed = functools.partial(entry.func, *entry.args, **entry.keywords)
    elif inspect.isclass(entry):
        typed = functools.partial(entry)
    else:
        return entry
    if not inspect.isclass(typed.func):
        return entry
    try:
        signature = inspect.signature(typed)
    except (TypeError, ValueError):
        return entry
    hints = _resolved_hints(typed.func)
    typed.__signature__ = signature.replace(  # type: ignore[attr-defined]
        parameters=[
            parameter.replace(annotation=hints.get(parameter.name, parameter.annotation))
            for parameter in signature.parameters.values()
        ]
    )
    return typed


def _strip_parent_prefixes(node: py_trees.behaviour.Behaviour, ancestors: tuple[str, ...] = ()) -> None:
    """Give parsed nodes back their own names.

    py_trees' parser names a node ``<parent name>.<name>`` (the nearest explicitly named
    ancestor); the nearest ancestor whose parsed name prefixes the node's is stripped.
    """
    parsed = node.name
    for ancestor in reversed(ancestors):
        if parsed.startswith(ancestor + "."):
            node.name = parsed[len(ancestor) + 1 :]
            break
    for child in node.children:
        _strip_parent_prefixes(child, (*ancestors, parsed))


def from_btcpp_xml(
    xml: str | Path, registry: Mapping[str, Callable[..., py_trees.behaviour.Behaviour]]
) -> py_trees.behaviour.Behaviour:
    """Rebuild a tree from BehaviorTree.CPP v4 XML with py_trees' parser and a node registry.

    Args:
        xml: XML text (a string starting with ``<``), or the path of an XML file (its
            ``<Include>``/``<Import>`` paths resolve next to it).
        registry: Tag -> node class, or ``functools.partial(cls, ctx=ctx)`` to bind runtime
            handles. Composites and py_trees' decorators need no entry.

    Returns:
        The root behaviour, nodes named as in the XML (without the parser's parent prefixes).

    Raises:
        InputFileError: The file cannot be read, is not XML, or does not build a tree (unknown
            tag, duplicate names, a constructor that refused its parameters...).
    """
    if isinstance(xml, Path) or not xml.lstrip().startswith("<"):
        path = Path(xml)
        source, search_paths = str(path), [str(path.resolve().parent)]
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise InputFileError(source, "", f"cannot read the tree: {exc}") from exc
    else:
        source, search_paths, text = "<xml>", [], xml
    try:
        document = ET.fromstring(text)
    except ET.ParseError as exc:
        raise InputFileError(source, "", f"not well-formed XML: {exc}") from exc
    for tree in document.findall("BehaviorTree"):
        _to_parser_vocabulary(tree, registry, source)
    typed_registry = {tag: _typed_entry(entry) for tag, entry in registry.items()}
    with tempfile.TemporaryDirectory(prefix="saytree-xml-") as scratch:
        rewritten = Path(scratch) / "tree.xml"
        rewritten.write_text(ET.tostring(document, encoding="unicode"), encoding="utf-8")
        try:
            root = parse_behaviour_tree_xml(
                str(rewritten), node_registry=typed_registry, search_paths=search_paths
            )
        except (
            ET.ParseError,
            AssertionError,  # the parser asserts a <BehaviorTree> has exactly one child
            KeyError,
            NotImplementedError,
            RuntimeError,
            TypeError,
            ValueError,
            OSError,
        ) as exc:
            raise InputFileError(source, "", f"cannot build the tree: {exc}") from exc
    _strip_parent_prefixes(root)
    return root


# -- comparison ----------------------------------------------------------------------------------


def _comparable(value: Any) -> Any:
    """Normalise a parameter value for comparison (a tuple and a list of the same items match)."""
    if isinstance(value, list | tuple):
        return [_comparable(item) for item in value]
    if isinstance(value, Mapping):
        return {key: _comparable(item) for key, item in value.items()}
    return value


def _policy(node: py_trees.behaviour.Behaviour) -> str | None:
    policy = getattr(node, "policy", None)
    if not isinstance(node, py_trees.composites.Parallel) or policy is None:
        return None
    return f"{type(policy).__name__}(synchronise={policy.synchronise})"


def same_shape(
    a: py_trees.behaviour.Behaviour | py_trees.trees.BehaviourTree,
    b: py_trees.behaviour.Behaviour | py_trees.trees.BehaviourTree,
) -> list[str]:
    """List how two trees differ in structure, names, node types, memory, policies or parameters.

    Args:
        a: One tree (e.g. the compiled one).
        b: The other (e.g. rebuilt from its XML dump).

    Returns:
        One line a difference, prefixed with the node's position id; empty when the trees match.
    """
    differences: list[str] = []

    def compare(x: py_trees.behaviour.Behaviour, y: py_trees.behaviour.Behaviour, node_id: str) -> None:
        checks = [
            ("type", type(x).__name__, type(y).__name__),
            ("name", x.name, y.name),
            ("memory", getattr(x, "memory", None), getattr(y, "memory", None)),
            ("policy", _policy(x), _policy(y)),
            ("parameters", _comparable(_parameters(x)), _comparable(_parameters(y))),
        ]
        for what, left, right in checks:
            if left != right:
                differences.append(f"{node_id}: {what} {left!r} != {right!r}")
        if len(x.children) != len(y.children):
            differences.append(f"{node_id} ({x.name}): {len(x.children)} children != {len(y.children)}")
        for index, (left_child, right_child) in enumerate(zip(x.children, y.children, strict=False)):
            compare(left_child, right_child, f"{node_id}/{index}")

    compare(_root_of(a), _root_of(b), "0")
    return differences


__all__ = [
    "FORMATS",
    "STATUS_COLOURS",
    "GraphvizError",
    "from_btcpp_xml",
    "render",
    "same_shape",
    "snapshot",
    "to_btcpp_xml",
]
