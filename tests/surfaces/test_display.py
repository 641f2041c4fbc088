from __future__ import annotations

import functools
import json
import shutil
import subprocess
import xml.etree.ElementTree as ET
from enum import Enum
from pathlib import Path
from typing import Any, ClassVar

import py_trees
import pytest
from py_trees.common import ParallelPolicy, Status
from py_trees.ports import PortsMixin

from executive import display
from executive.btcpp_xml import from_btcpp_xml, same_shape, to_btcpp_xml
from executive.display import FORMATS, GraphvizError, render
from executive.errors import InputFileError, UsageError
from executive.recording import Recorder, json_default, read_messages
from executive.snapshot import snapshot
from primitives.behaviours.base import Leaf


class Speed(Enum):
    SLOW = "slow"
    FAST = "fast"


class Walk(Leaf, register=False):
    """RUNNING for ``steps`` ticks, then SUCCESS."""

    INPUT_PORTS: ClassVar[dict[str, Any]] = {}
    OUTPUT_PORTS: ClassVar[dict[str, Any]] = {}
    PARAMETERS = ("target", "distance", "steps", "careful", "speed", "via")

    def __init__(
        self,
        name: str,
        *,
        ctx: Any,
        target: str,
        distance: float = 1.0,
        steps: int = 1,
        careful: bool = False,
        speed: Speed = Speed.SLOW,
        via: tuple[float, float] = (0.0, 0.0),
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name, ctx=ctx, behaviour_class_name=behaviour_class_name)
        self.target = target
        self.distance = distance
        self.steps = steps
        self.careful = careful
        self.speed = speed
        self.via = via
        self._ticks = 0

    def initialise(self) -> None:
        self._ticks = 0

    def update(self) -> Status:
        self._ticks += 1
        if self._ticks <= self.steps:
            self.feedback_message = f"{self.distance * self._ticks / (self.steps + 1):.2f} m to {self.target}"
            return Status.RUNNING
        self.feedback_message = "arrived"
        return Status.SUCCESS


class Check(Leaf, register=False):
    """A condition: SUCCESS or FAILURE at once."""

    INPUT_PORTS: ClassVar[dict[str, Any]] = {}
    OUTPUT_PORTS: ClassVar[dict[str, Any]] = {}
    PARAMETERS = ("ok",)
    BTCPP_KIND = "Condition"

    def __init__(self, name: str, *, ctx: Any, ok: bool, behaviour_class_name: str | None = None) -> None:
        super().__init__(name, ctx=ctx, behaviour_class_name=behaviour_class_name)
        self.ok = ok

    def update(self) -> Status:
        return Status.SUCCESS if self.ok else Status.FAILURE


class Shield(PortsMixin, py_trees.decorators.Decorator, register=False):
    """A guard-like decorator with a parameter: passes its child's status through."""

    INPUT_PORTS: ClassVar[dict[str, Any]] = {}
    OUTPUT_PORTS: ClassVar[dict[str, Any]] = {}

    def __init__(
        self,
        name: str,
        *,
        child: py_trees.behaviour.Behaviour,
        ctx: Any,
        radius: float,
        behaviour_class_name: str | None = None,
    ) -> None:
        super().__init__(name=name, child=child, behaviour_class_name=behaviour_class_name)
        self.ctx = ctx
        self.radius = radius

    def parameters(self) -> dict[str, Any]:
        return {"radius": self.radius}

    def update(self) -> Status:
        return self.decorated.status


REGISTRY = {
    "Walk": functools.partial(Walk, ctx=None),
    "Check": functools.partial(Check, ctx=None),
    "Shield": functools.partial(Shield, ctx=None),
}


def make_tree() -> py_trees.behaviour.Behaviour:
    """Root = Selector(memory=False) over a shielded task and an idle branch."""
    task = py_trees.composites.Sequence(
        "Task",
        memory=True,
        children=[
            Walk(
                "Approach", ctx=None, target="kitchen", distance=2.5, steps=2, careful=True, via=(1.5, -0.25)
            ),
            py_trees.composites.Parallel(
                "Look and reach",
                policy=ParallelPolicy.SuccessOnAll(),
                children=[
                    Walk("Look", ctx=None, target="red_cup", steps=1, speed=Speed.FAST),
                    py_trees.decorators.FailureIsSuccess("Try", Check("Cup visible", ctx=None, ok=False)),
                ],
            ),
            py_trees.composites.Parallel(
                "Either",
                policy=ParallelPolicy.SuccessOnOne(),
                children=[
                    Walk("Fast", ctx=None, target="table", steps=0),
                    Walk("Slow", ctx=None, target="table", steps=5),
                ],
            ),
            py_trees.decorators.Retry("Retry grasp", Check("Grasped", ctx=None, ok=True), num_failures=3),
        ],
    )
    idle = py_trees.composites.Selector(
        "Idle",
        memory=True,
        children=[
            py_trees.decorators.Inverter("Not moving", Check("Moving", ctx=None, ok=True)),
            Walk("Hold", ctx=None, target="here"),
        ],
    )
    return py_trees.composites.Selector(
        "Root",
        memory=False,
        children=[
            Shield("Proximity", child=task, ctx=None, radius=0.8),
            py_trees.composites.Sequence(
                "Idle branch", memory=False, children=[Check("Nothing to do", ctx=None, ok=True), idle]
            ),
        ],
    )


def statuses(root: py_trees.behaviour.Behaviour) -> dict[str, str]:
    return {node["name"]: node["status"] for node in snapshot(root)["nodes"]}


# -- snapshots -----------------------------------------------------------------------------------


def test_snapshot_ids_are_position_paths_in_pre_order() -> None:
    nodes = snapshot(make_tree(), tick=7)["nodes"]
    by_id = {node["id"]: node for node in nodes}
    assert [node["id"] for node in nodes][:6] == ["0", "0/0", "0/0/0", "0/0/0/0", "0/0/0/1", "0/0/0/1/0"]
    assert by_id["0"]["parent"] is None
    for node in nodes[1:]:
        assert node["parent"] == node["id"].rsplit("/", 1)[0]
    assert by_id["0/0/0/1/1"] == {
        "id": "0/0/0/1/1",
        "name": "Try",
        "type": "FailureIsSuccess",
        "status": "INVALID",
        "parent": "0/0/0/1",
        "kind": "decorator",
    }
    assert by_id["0"]["kind"] == "selector"
    assert by_id["0"]["memory"] is False
    assert by_id["0/0/0"]["memory"] is True
    assert by_id["0/0"]["params"] == {"radius": 0.8}
    assert by_id["0/0/0/0"]["params"]["via"] == (1.5, -0.25)


def test_snapshot_follows_statuses_tick_by_tick() -> None:
    root = make_tree()
    assert set(statuses(root).values()) == {"INVALID"}

    root.tick_once()
    after_1 = statuses(root)
    assert after_1["Root"] == "RUNNING"
    assert after_1["Approach"] == "RUNNING"
    assert after_1["Look"] == "INVALID"

    root.tick_once()
    root.tick_once()
    after_3 = statuses(root)
    assert after_3["Approach"] == "SUCCESS"
    assert after_3["Look"] == "RUNNING"
    assert after_3["Cup visible"] == "FAILURE"
    assert after_3["Try"] == "SUCCESS"

    root.tick_once()
    after_4 = statuses(root)
    assert after_4["Look and reach"] == "SUCCESS"
    assert after_4["Either"] == "SUCCESS"
    assert after_4["Grasped"] == "SUCCESS"
    assert after_4["Root"] == "SUCCESS"
    assert after_4["Idle branch"] == "INVALID"


def test_snapshot_carries_feedback_and_records_as_a_tree_snapshot(tmp_path: Path) -> None:
    root = make_tree()
    root.tick_once()
    message = snapshot(root, tick=1)
    approach = next(node for node in message["nodes"] if node["name"] == "Approach")
    assert approach["feedback"] == "0.83 m to kitchen"
    with Recorder(tmp_path / "run.mcap") as recorder:
        recorder.write("/tree/snapshot", message, 0.01)
    [(_, recorded, _)] = read_messages(tmp_path / "run.mcap")
    assert recorded["tick"] == 1
    assert recorded["nodes"][3]["params"]["speed"] == "SLOW"
    assert recorded["nodes"][3]["params"]["via"] == [1.5, -0.25]


# -- text ----------------------------------------------------------------------------------------


@pytest.mark.parametrize("fmt", ["ascii", "unicode"])
def test_text_rendering_shows_statuses_and_matches_the_snapshot_rendering(fmt: str) -> None:
    root = make_tree()
    for _ in range(3):
        root.tick_once()
    live = render(root, fmt)
    assert isinstance(live, str)
    lines = live.splitlines()
    assert lines[0].startswith("[o] Root [")
    assert any("{-} Task [" in line for line in lines)
    assert any("--> Look [*] -- 0.50 m to red_cup" in line for line in lines)
    # A snapshot read back from a recording draws the same text (JSON turns tuples into lists).
    recorded = json.loads(json.dumps(snapshot(root), default=json_default))
    assert render(recorded, fmt) == live


def test_text_rendering_without_status() -> None:
    root = make_tree()
    root.tick_once()
    text = render(root, "unicode", show_status=False)
    assert isinstance(text, str)
    assert text.splitlines()[:3] == ["[o] Root", "    -^- Proximity", "        {-} Task"]
    assert "[*]" not in text


# -- dot, svg, png -------------------------------------------------------------------------------


def test_dot_colours_nodes_by_status() -> None:
    root = make_tree()
    root.tick_once()
    dot = render(root, "dot")
    assert isinstance(dot, str)
    assert dot.startswith("digraph saytree {")
    running, _ = display.STATUS_COLOURS["RUNNING"]
    invalid, _ = display.STATUS_COLOURS["INVALID"]
    assert f'"0/0/0/0" [label="Approach\\nWalk\\nRUNNING", shape=ellipse, fillcolor="{running}"' in dot
    assert (
        f'"0/1" [label="Idle branch\\nSequence (reactive)\\nINVALID", shape=box, fillcolor="{invalid}"' in dot
    )
    assert '"0/0/0" -> "0/0/0/1";' in dot
    assert 'tooltip="0.83 m to kitchen"' in dot


def test_dot_without_status_is_uncoloured() -> None:
    dot = render(make_tree(), "dot", show_status=False)
    assert isinstance(dot, str)
    assert 'fillcolor="white"' in dot
    assert "INVALID" not in dot


def test_dot_escapes_quotes_in_names() -> None:
    root = py_trees.composites.Sequence(
        'Say "hi"', memory=True, children=[Walk("W\\1", ctx=None, target="x")]
    )
    dot = render(root, "dot")
    assert isinstance(dot, str)
    assert 'label="Say \\"hi\\"' in dot
    assert 'label="W\\\\1' in dot


@pytest.mark.skipif(shutil.which("dot") is None, reason="Graphviz 'dot' is not installed")
def test_graphviz_accepts_the_dot_and_renders_svg_and_png() -> None:
    root = make_tree()
    root.tick_once()
    dot = render(root, "dot")
    assert isinstance(dot, str)
    checked = subprocess.run(["dot", "-Tcanon"], input=dot, capture_output=True, text=True, check=False)
    assert checked.returncode == 0, checked.stderr
    assert checked.stderr == ""
    svg = render(root, "svg")
    assert isinstance(svg, str)
    assert "<svg" in svg
    assert "Approach" in svg
    png = render(root, "png")
    assert isinstance(png, bytes)
    assert png.startswith(b"\x89PNG\r\n\x1a\n")


@pytest.mark.parametrize("fmt", ["svg", "png"])
def test_missing_graphviz_is_a_clear_error(monkeypatch: pytest.MonkeyPatch, fmt: str) -> None:
    monkeypatch.setattr(display.shutil, "which", lambda name: None)
    with pytest.raises(GraphvizError, match="Graphviz 'dot' not found: apt-get install graphviz"):
        render(make_tree(), fmt)


# -- json ----------------------------------------------------------------------------------------


def test_json_is_the_snapshot() -> None:
    root = make_tree()
    root.tick_once()
    text = render(root, "json")
    assert isinstance(text, str)
    assert json.loads(text) == json.loads(json.dumps(snapshot(root), default=json_default))


def test_every_format_renders() -> None:
    root = make_tree()
    root.tick_once()
    graphviz = shutil.which("dot") is not None
    for fmt in FORMATS:
        if fmt in ("svg", "png") and not graphviz:
            continue
        assert render(root, fmt)


@pytest.mark.parametrize(
    ("tree", "fmt", "match"),
    [
        ("live", "html", "unknown format 'html'"),
        ("snapshot", "xml", "xml needs the live tree"),
        ({"tick": 0, "nodes": []}, "unicode", "not a tree snapshot"),
        ({"tick": 0, "nodes": [{"id": "0", "name": "x", "status": "DONE", "parent": None}]}, "dot", "status"),
        (
            {"tick": 0, "nodes": [{"id": "0", "name": n, "status": "RUNNING", "parent": None} for n in "ab"]},
            "ascii",
            "node ids repeat",
        ),
        (
            {"tick": 0, "nodes": [{"id": "0", "name": "x", "status": "RUNNING", "parent": "1"}]},
            "ascii",
            "one root",
        ),
    ],
)
def test_render_errors(tree: Any, fmt: str, match: str) -> None:
    if tree == "live":
        tree = make_tree()
    elif tree == "snapshot":
        tree = snapshot(make_tree())
    with pytest.raises(UsageError, match=match):
        render(tree, fmt)


# -- BehaviorTree.CPP XML ------------------------------------------------------------------------


def test_xml_is_btcpp_v4_with_a_node_model() -> None:
    document = ET.fromstring(to_btcpp_xml(make_tree()))
    assert document.tag == "root"
    assert document.attrib == {"BTCPP_format": "4", "main_tree_to_execute": "MainTree"}
    [main] = document.findall("BehaviorTree")
    assert main.get("ID") == "MainTree"
    [root] = list(main)
    assert (root.tag, root.get("name")) == ("ReactiveFallback", "Root")
    shield = root[0]
    assert (shield.tag, shield.attrib) == ("Shield", {"name": "Proximity", "radius": "0.8"})
    task = shield[0]
    assert task.tag == "Sequence"
    approach = task[0]
    assert approach.attrib == {
        "name": "Approach",
        "target": "kitchen",
        "distance": "2.5",
        "steps": "2",
        "careful": "true",
        "speed": "SLOW",
        "via": "1.5;-0.25",
    }
    assert task[1].tag == "Parallel"
    assert task[1].attrib == {"name": "Look and reach", "success_count": "-1", "failure_count": "1"}
    assert task[1][1].tag == "ForceSuccess"
    assert task[2].attrib == {"name": "Either", "success_count": "1", "failure_count": "1"}
    assert (task[3].tag, task[3].get("num_attempts")) == ("RetryUntilSuccessful", "3")
    assert root[1].tag == "ReactiveSequence"
    assert root[1][1].tag == "Fallback"

    model = document.find("TreeNodesModel")
    assert model is not None
    kinds = {(node.tag, node.get("ID")) for node in model}
    assert kinds == {("Action", "Walk"), ("Condition", "Check"), ("Decorator", "Shield")}
    walk = model.find("Action[@ID='Walk']")
    assert walk is not None
    ports = {port.get("name"): (port.tag, port.get("type")) for port in walk}
    assert ports == {
        "target": ("input_port", "std::string"),
        "distance": ("input_port", "double"),
        "steps": ("input_port", "int"),
        "careful": ("input_port", "bool"),
        "speed": ("input_port", None),
        "via": ("input_port", None),
    }


def test_xml_round_trip_through_py_trees_parser_keeps_the_shape() -> None:
    original = make_tree()
    rebuilt = from_btcpp_xml(to_btcpp_xml(original), REGISTRY)
    assert same_shape(original, rebuilt) == []
    approach = rebuilt.children[0].children[0].children[0]
    assert isinstance(approach, Walk)
    assert approach.parameters() == {
        "target": "kitchen",
        "distance": 2.5,
        "steps": 2,
        "careful": True,
        "speed": Speed.SLOW,
        "via": (1.5, -0.25),
    }


def test_rebuilt_tree_ticks_like_the_original() -> None:
    original = make_tree()
    rebuilt = from_btcpp_xml(to_btcpp_xml(original), REGISTRY)
    for _ in range(5):
        original.tick_once()
        rebuilt.tick_once()
        assert statuses(rebuilt) == statuses(original)


def test_xml_round_trip_from_a_file(tmp_path: Path) -> None:
    original = make_tree()
    path = tmp_path / "tree.xml"
    path.write_text(to_btcpp_xml(original), encoding="utf-8")
    assert same_shape(original, from_btcpp_xml(path, REGISTRY)) == []
    assert same_shape(original, from_btcpp_xml(str(path), REGISTRY)) == []


def test_xml_written_in_btcpp_vocabulary_reads_back() -> None:
    xml = """
    <root BTCPP_format="4" main_tree_to_execute="MainTree">
      <BehaviorTree ID="MainTree">
        <ReactiveSequence name="Main">
          <Action ID="Walk" name="Go" target="sink" distance="3"/>
          <Fallback name="Options">
            <Timeout name="Limit" msec="1500"><Check name="Ready" ok="yes"/></Timeout>
            <Repeat name="Twice" num_cycles="2"><Walk name="Pace" target="door"/></Repeat>
          </Fallback>
          <Parallel name="All" success_count="2">
            <ForceFailure name="Never"><Check name="A" ok="true"/></ForceFailure>
            <Inverter name="Invert"><Check name="B" ok="false"/></Inverter>
          </Parallel>
          <ReactiveFallback name="Reactive"><Check name="C" ok="0"/></ReactiveFallback>
        </ReactiveSequence>
      </BehaviorTree>
    </root>
    """
    root = from_btcpp_xml(xml, REGISTRY)
    assert isinstance(root, py_trees.composites.Sequence)
    assert (root.name, root.memory) == ("Main", False)
    go, options, parallel, reactive = root.children
    assert isinstance(go, Walk)
    assert (go.name, go.target, go.distance) == ("Go", "sink", 3.0)
    assert isinstance(options, py_trees.composites.Selector)
    assert options.memory is True
    limit, twice = options.children
    assert isinstance(limit, py_trees.decorators.Timeout)
    assert limit.duration == 1.5
    assert isinstance(limit.decorated, Check)
    assert limit.decorated.ok is True
    assert isinstance(twice, py_trees.decorators.Repeat)
    assert twice.num_success == 2
    assert isinstance(parallel, py_trees.composites.Parallel)
    assert isinstance(parallel.policy, ParallelPolicy.SuccessOnAll)
    assert isinstance(parallel.children[0], py_trees.decorators.SuccessIsFailure)
    assert isinstance(parallel.children[1], py_trees.decorators.Inverter)
    assert isinstance(reactive, py_trees.composites.Selector)
    assert reactive.memory is False
    assert [node.name for node in root.iterate()][-1] == "Main"


def test_timeout_round_trips_in_milliseconds() -> None:
    original = py_trees.decorators.Timeout("Limit", Walk("Go", ctx=None, target="x"), duration=2.25)
    xml = to_btcpp_xml(original)
    assert '<Timeout name="Limit" msec="2250">' in xml
    assert same_shape(original, from_btcpp_xml(xml, REGISTRY)) == []


@pytest.mark.parametrize(
    ("xml", "match"),
    [
        ("<root><BehaviorTree ID='MainTree'><Sequence", "not well-formed XML"),
        (
            "<root main_tree_to_execute='MainTree'><BehaviorTree ID='MainTree'><Fly name='f'/></BehaviorTree></root>",
            "cannot build the tree",
        ),
        (
            "<root main_tree_to_execute='MainTree'><BehaviorTree ID='MainTree'><Sequence name='s'>"
            "<Check name='same' ok='true'/><Check name='same' ok='true'/></Sequence></BehaviorTree></root>",
            "Duplicate node name",
        ),
        (
            "<root main_tree_to_execute='MainTree'><BehaviorTree ID='MainTree'>"
            "<Parallel name='p' failure_count='2'><Check name='a' ok='true'/></Parallel></BehaviorTree></root>",
            "failure_count=2",
        ),
    ],
)
def test_xml_that_does_not_build_a_tree_is_an_input_file_error(xml: str, match: str) -> None:
    with pytest.raises(InputFileError, match=match):
        from_btcpp_xml(xml, REGISTRY)


def test_missing_xml_file_is_an_input_file_error(tmp_path: Path) -> None:
    with pytest.raises(InputFileError, match="cannot read the tree"):
        from_btcpp_xml(tmp_path / "nope.xml", REGISTRY)


def test_trees_btcpp_cannot_express_are_refused() -> None:
    a, b = Check("A", ctx=None, ok=True), Check("B", ctx=None, ok=True)
    selected = py_trees.composites.Parallel(
        "P", policy=ParallelPolicy.SuccessOnSelected([a]), children=[a, b]
    )
    with pytest.raises(UsageError, match="SuccessOnSelected"):
        to_btcpp_xml(selected)
    weird = Walk("W", ctx=None, target="x")
    weird.target = {"not": "a scalar"}  # type: ignore[assignment]
    with pytest.raises(UsageError, match="parameter target"):
        to_btcpp_xml(weird)


# -- same_shape ----------------------------------------------------------------------------------


def test_same_shape_reports_each_difference() -> None:
    a, b = make_tree(), make_tree()
    assert same_shape(a, b) == []
    b.children[0].children[0].children[0].distance = 3.0  # type: ignore[attr-defined]
    b.children[1].name = "Rest"
    b.children[1].children[1].memory = False  # type: ignore[attr-defined]
    b.children[1].children[1].add_child(Walk("Extra", ctx=None, target="y"))
    assert same_shape(a, b) == [
        "0/0/0/0: parameters {'target': 'kitchen', 'distance': 2.5, 'steps': 2, 'careful': True, "
        "'speed': <Speed.SLOW: 'slow'>, 'via': [1.5, -0.25]} != {'target': 'kitchen', 'distance': 3.0, "
        "'steps': 2, 'careful': True, 'speed': <Speed.SLOW: 'slow'>, 'via': [1.5, -0.25]}",
        "0/1: name 'Idle branch' != 'Rest'",
        "0/1/1: memory True != False",
        "0/1/1 (Idle): 2 children != 3",
    ]


def test_same_shape_reports_types_and_policies() -> None:
    a = py_trees.composites.Parallel(
        "P", policy=ParallelPolicy.SuccessOnAll(), children=[Check("A", ctx=None, ok=True)]
    )
    b = py_trees.composites.Parallel(
        "P", policy=ParallelPolicy.SuccessOnOne(), children=[Walk("A", ctx=None, target="x")]
    )
    differences = same_shape(a, b)
    assert differences[0] == "0: policy 'SuccessOnAll(synchronise=True)' != 'SuccessOnOne(synchronise=False)'"
    assert differences[1] == "0/0: type 'Check' != 'Walk'"


def _dot_of(text: str | None, depth: int | None = None) -> str:
    from executive.runtime import Executive
    from executive.speech import QuietSpeaker

    ex = Executive(speaker=QuietSpeaker())
    if text is not None:
        ex.submit(text)
    ex.tick()
    out = render(ex.tree.root, "dot", depth=depth)
    assert isinstance(out, str)
    return out


def test_dot_grows_left_to_right_with_the_guards_as_one_box() -> None:
    dot = _dot_of("pick up the red cup")
    assert "rankdir=LR" in dot
    guards = [line for line in dot.splitlines() if 'label="guards' in line]
    assert len(guards) == 1
    for name in ("Timeout", "Limits and workspace", "Holding", "Human proximity"):
        assert name in guards[0]
        assert f'label="{name}\\n' not in dot  # not drawn again as a node of its own


def test_the_idle_task_slot_is_drawn_empty_not_failed() -> None:
    dot = _dot_of(None)
    slot = next(line for line in dot.splitlines() if "No command" in line)
    failure, _ = display.STATUS_COLOURS["FAILURE"]
    assert "empty task slot" in slot and failure not in slot and "dashed" in slot


def test_depth_cuts_the_drawing_and_counts_what_is_hidden() -> None:
    full = _dot_of("pick up the red cup")
    cut = _dot_of("pick up the red cup", depth=2)
    assert "Approach red_cup" in full and "Approach red_cup" not in cut
    hidden = [line for line in cut.splitlines() if "nodes" in line and "+" in line and "label" in line]
    assert hidden and all(int(line.split('label="+')[1].split()[0]) > 0 for line in hidden)
