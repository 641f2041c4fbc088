"""BehaviorTree.CPP v4 XML: write saytree's trees for Groot2, read them back through py_trees' parser.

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
import tempfile
import types
import typing
import xml.etree.ElementTree as ET
from collections.abc import Callable, Mapping, Sequence
from enum import Enum
from pathlib import Path
from typing import Any

import py_trees
from py_trees.common import ParallelPolicy
from py_trees.parsers.behaviour_tree_xml import parse_behaviour_tree_xml
from py_trees.ports import PortsMixin

from executive.errors import InputFileError, UsageError
from executive.snapshot import parameters_of, root_of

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
    if typing.get_origin(annotation) is typing.Literal:  # a typed word: mode="near", stage="lift"
        return "std::string"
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
        parameters = parameters_of(node) or {}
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
    main.append(_xml_element(root_of(root), models))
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
            ("parameters", _comparable(parameters_of(x)), _comparable(parameters_of(y))),
        ]
        for what, left, right in checks:
            if left != right:
                differences.append(f"{node_id}: {what} {left!r} != {right!r}")
        if len(x.children) != len(y.children):
            differences.append(f"{node_id} ({x.name}): {len(x.children)} children != {len(y.children)}")
        for index, (left_child, right_child) in enumerate(zip(x.children, y.children, strict=False)):
            compare(left_child, right_child, f"{node_id}/{index}")

    compare(root_of(a), root_of(b), "0")
    return differences
