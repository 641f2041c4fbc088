"""Executive benchmark: tick cost during the lesson demo, idle and following, against a bare py_trees
tree, stop latency, real-time factors headless and recording.

Prints one JSON object:

- ``demo.tick``: the full ``Executive.tick()`` (tree tick + settle + robot step + clock) during the
  demo, median/p99 [µs]; ``tree_tick``: the root's tick alone, measured on the same ticks;
  ``tree_machinery``: that minus the time spent inside the leaves' own ``update()`` (their motion
  work).
- ``bare_py_trees``: after every demo tick, a plain py_trees tree of the same node count and shape
  (selector, a STOP-like branch, four pass-through decorators, a sequence of leaves that do
  nothing) is ticked once the same way (``tick_once()`` on its root, as the executive ticks its
  own): the pairs share the process, the run and the load. ``tree_overhead_ratio`` is our
  machinery's median over that tree's median.
- ``hand_rolled_same_motion``: a plain py_trees tree whose one running leaf does the same per-tick
  motion work by hand (a Ruckig arm step and a base step sent to the same simulator, stepped the
  same way); ``full_tick_vs_hand_rolled`` is our full tick over it.
- ``idle`` and ``follow``: the full tick of an executive with no command, and following alice.
- ``stop``: for stops requested at 40 random ticks while the robot drives or reaches, how many
  ticks passed before the first braking setpoint (1 = the first tick after the request), and the
  measured time to rest against Ruckig's time-optimal stop duration.
- ``realtime_factor``: sim seconds per wall second for the whole demo (parsing and compiling
  included), nothing instrumented, the best of three runs (``realtime_factor_instrumented``: the
  timed run, less the time its measuring took); ``recording``: the same demo recording an MCAP
  file with the Foxglove channels, at every tick and with ``joint_rate`` decimation.
"""

from __future__ import annotations

import json
import random
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import py_trees

import robot_models
from executive.runtime import Executive
from executive.speech import QuietSpeaker
from primitives.behaviours.base import Leaf
from primitives.behaviours.motion import MotionLeaf
from primitives.behaviours.perception import Say
from primitives.clock import SimClock
from primitives.motion import BaseMotion, JointMotion, JointState
from primitives.robot import SimRobot
from primitives.world import Scene
from trees.registry import node_classes

DEMO = [
    "Go to the kitchen",
    "Pick up the red cup",
    "Place the cup on the table",
    "Say hello to everyone",
    "Stop moving",
]


def percentile(values: list[float], q: float) -> float:
    return float(np.percentile(np.asarray(values), q))


def _time_leaf_work(spent: list[int]) -> None:
    """Wrap every saytree leaf's update() to add its time (the leaf's own work: Ruckig steps,
    commands to the robot, IK at activation is in initialise and not counted) to ``spent``."""
    depth = [0]

    def wrap(original: Any) -> Any:
        def timed(self: Leaf) -> Any:
            depth[0] += 1
            t0 = time.perf_counter_ns()
            try:
                return original(self)
            finally:
                depth[0] -= 1
                if depth[0] == 0:  # count a super().update() chain once
                    spent[0] += time.perf_counter_ns() - t0

        return timed

    classes = {cls for cls in node_classes().values() if issubclass(cls, Leaf)} | {MotionLeaf, Say}
    for cls in classes:
        if "update" in vars(cls):
            cls.update = wrap(vars(cls)["update"])  # type: ignore[method-assign]


def run_realtime(runs: int = 3) -> float:
    """The demo's real-time factor, nothing instrumented (the best of ``runs``: the least disturbed)."""
    best = 0.0
    for _ in range(runs):
        ex = Executive(speaker=QuietSpeaker())
        wall0 = time.perf_counter()
        for text in DEMO:
            handle = ex.submit(text)
            while not handle.done:
                ex.tick()
        best = max(best, ex.clock.now() / (time.perf_counter() - wall0))
    return round(best, 1)


def run_demo() -> dict[str, object]:
    ex = Executive(speaker=QuietSpeaker())
    full: list[float] = []
    tree_only: list[float] = []
    machinery: list[float] = []
    bare: list[float] = []
    counts: list[int] = []
    root = ex.tree.root
    original_tick = root.tick_once
    spent = [0]
    _time_leaf_work(spent)
    bare_trees: dict[int, py_trees.trees.BehaviourTree] = {}

    def timed_tree_tick() -> None:
        spent[0] = 0
        t0 = time.perf_counter_ns()
        original_tick()
        total = time.perf_counter_ns() - t0
        tree_only.append(total / 1000)
        machinery.append((total - spent[0]) / 1000)

    root.tick_once = timed_tree_tick  # type: ignore[method-assign]
    measuring = 0  # [ns] spent on the measurement itself, taken out of the demo's wall time
    wall0 = time.perf_counter()
    for text in DEMO:
        handle = ex.submit(text)
        while not handle.done:
            t0 = time.perf_counter_ns()
            ex.tick()
            t1 = time.perf_counter_ns()
            full.append((t1 - t0) / 1000)
            nodes = sum(1 for _ in root.iterate())
            counts.append(nodes)
            # The bare tree of this tick's node count, ticked right after ours (made on first use).
            tree = bare_trees.get(nodes)
            if tree is None:
                tree = bare_trees[nodes] = trivial_tree(nodes)
            t2 = time.perf_counter_ns()
            tree.root.tick_once()
            t3 = time.perf_counter_ns()
            bare.append((t3 - t2) / 1000)
            measuring += t3 - t1
    wall = time.perf_counter() - wall0 - measuring / 1e9
    sim = ex.clock.now()
    nodes_median = int(statistics.median(counts))
    return {
        "ticks": len(full),
        "nodes_median": nodes_median,
        "tick": _stats(full),
        "tree_tick": _stats(tree_only),
        "tree_machinery": _stats(machinery),
        "bare_py_trees_same_ticks": {"nodes_median": nodes_median, **_stats(bare)},
        "sim_s": round(sim, 2),
        "wall_s": round(wall, 3),
        "realtime_factor_instrumented": round(sim / wall, 1),
        "outcomes": [h.status for h in ex.handles],
        "limit_violations": len(getattr(ex.robot, "violations", [])),
    }


def _stats(samples: list[float]) -> dict[str, float]:
    return {"median_us": round(statistics.median(samples), 1), "p99_us": round(percentile(samples, 99), 1)}


def run_steady(command: str | None, ticks: int = 3000) -> dict[str, object]:
    """The full tick of an executive running one command (or none) for ``ticks`` ticks."""
    ex = Executive(speaker=QuietSpeaker())
    if command is not None:
        ex.submit(command)
    for _ in range(100):  # past activation (planning, IK)
        ex.tick()
    samples = []
    for _ in range(ticks):
        t0 = time.perf_counter_ns()
        ex.tick()
        samples.append((time.perf_counter_ns() - t0) / 1000)
    return {"command": command or "", "ticks": ticks, **_stats(samples)}


def run_recording(joint_rate: float | None) -> dict[str, object]:
    """The demo's real-time factor while recording (Foxglove channels included)."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "demo.mcap"
        ex = Executive(speaker=QuietSpeaker(), record=path, joint_rate=joint_rate)
        wall0 = time.perf_counter()
        for text in DEMO:
            handle = ex.submit(text)
            while not handle.done:
                ex.tick()
        ex.close()
        wall = time.perf_counter() - wall0
        size = path.stat().st_size
    return {
        "joint_rate_hz": joint_rate,
        "realtime_factor": round(ex.clock.now() / wall, 1),
        "wall_s": round(wall, 3),
        "file_kb": round(size / 1024),
    }


class _HandRolledMotion(py_trees.behaviour.Behaviour):
    """A plain py_trees leaf doing the same per-tick motion work as ours, with none of saytree."""

    def __init__(self, name: str, robot: SimRobot, dt: float) -> None:
        super().__init__(name)
        self.robot = robot
        model = robot.model
        self.arm = model.indices("left_arm")
        self.joints = JointMotion(model.limits.subset(self.arm), dt)
        self.base = BaseMotion(model.base_limits, dt)
        self.goals = [model.posture("pregrasp_left")[self.arm], model.posture("home")[self.arm]]
        self.poses = [(5.0, 2.0, 0.0), (1.8, 1.0, 0.0)]
        self.n = 0

    def update(self) -> py_trees.common.Status:
        # Like the demo: one motion at a time, a drive, then an arm move, then a drive...
        if self.n % 2 == 0:
            if self.base.done:
                self.base.start(self.robot.base_state(), self.poses[(self.n // 2) % 2])
            self.robot.command_base(self.base.step())
            if self.base.done:
                self.n += 1
        else:
            if self.joints.done:
                state = self.robot.joint_state()
                current = JointState(q=state.q[self.arm], v=state.v[self.arm], a=state.a[self.arm])
                self.joints.start(current, self.goals[(self.n // 2) % 2])
            self.robot.command_joints(self.arm, self.joints.step())
            if self.joints.done:
                self.n += 1
        return py_trees.common.Status.RUNNING


def bare_tree(nodes: int, robot: SimRobot, dt: float) -> py_trees.trees.BehaviourTree:
    """A plain py_trees tree of the same node count: a selector over a sequence of leaves, one of
    which does the motion step (the rest succeed), as one would hand-roll it."""
    root = py_trees.composites.Selector("root", memory=False)
    task = py_trees.composites.Sequence("task", memory=True)
    root.add_children(
        [py_trees.behaviours.Failure(name="stop?"), task, py_trees.behaviours.Running(name="idle")]
    )
    leaves = max(1, nodes - 4)
    for i in range(leaves):
        if i == leaves // 2:
            task.add_child(_HandRolledMotion(f"leaf{i}", robot, dt))
        else:
            task.add_child(py_trees.behaviours.Success(name=f"leaf{i}"))
    tree = py_trees.trees.BehaviourTree(root)
    tree.setup()
    return tree


def run_bare(nodes: int, ticks: int) -> dict[str, float]:
    """Tick the hand-rolled tree plus the same simulator step, as ``Executive.tick`` does."""
    scene = Scene.builtin("home")
    clock = SimClock()
    robot = SimRobot(robot_models.load("humanoid"), scene, clock)
    dt = 0.01
    tree = bare_tree(nodes, robot, dt)
    samples = []
    for _ in range(ticks):
        t0 = time.perf_counter_ns()
        tree.root.tick_once()
        robot.step(dt)
        clock.advance(dt)
        samples.append((time.perf_counter_ns() - t0) / 1000)
    return {
        "nodes": sum(1 for _ in tree.root.iterate()),
        "median_us": round(statistics.median(samples), 1),
        "p99_us": round(percentile(samples, 99), 1),
        "limit_violations": len(robot.violations),
    }


def trivial_tree(nodes: int) -> py_trees.trees.BehaviourTree:
    """A bare py_trees tree of the same node count and shape as ours, with leaves that do nothing:
    a root selector, a STOP-like branch that fails, four decorators over the task sequence (one
    leaf running, the others done), an idle leaf."""
    root = py_trees.composites.Selector("root", memory=False)
    stop = py_trees.decorators.Inverter(name="stop?", child=py_trees.behaviours.Success(name="no stop"))
    task = py_trees.composites.Sequence("task", memory=True)
    chain: py_trees.behaviour.Behaviour = task
    for i in range(4):
        chain = py_trees.decorators.PassThrough(name=f"guard{i}", child=chain)
    root.add_children([stop, chain, py_trees.behaviours.Running(name="idle")])
    leaves = max(1, nodes - 9)
    for i in range(leaves):
        leaf = py_trees.behaviours.Running if i == leaves // 2 else py_trees.behaviours.Success
        task.add_child(leaf(name=f"leaf{i}"))
    tree = py_trees.trees.BehaviourTree(root)
    tree.setup()
    return tree


def run_stops(trials: int = 40, seed: int = 7) -> dict[str, object]:
    rng = random.Random(seed)
    latencies: list[int] = []
    excess: list[float] = []
    for _ in range(trials):
        ex = Executive(speaker=QuietSpeaker())
        command = rng.choice(["go to the kitchen", "pick up the red cup", "go to the bedroom"])
        ex.submit(command)
        for _ in range(rng.randint(20, 1500)):
            ex.tick()
        ex.submit("stop")
        brake = ex.root.stop_branch.decorated
        ticks = 0
        while brake.status == py_trees.common.Status.INVALID:
            ex.tick()
            ticks += 1
        latencies.append(ticks)
        optimal = float(brake.stop_duration)  # type: ignore[attr-defined]
        start = ex.clock.now() - ex.dt
        while not ex.at_rest():
            ex.tick()
        excess.append(ex.clock.now() - start - optimal)
    return {
        "trials": trials,
        "ticks_to_first_brake_setpoint": {"max": max(latencies), "median": statistics.median(latencies)},
        "rest_minus_optimal_stop_s": {
            "max": round(max(excess), 4),
            "median": round(statistics.median(excess), 4),
        },
    }


def main() -> None:
    realtime = run_realtime()  # before run_demo() wraps the leaves' update() for its timing
    demo = {**run_demo(), "realtime_factor": realtime}
    bare = run_bare(int(demo["nodes_median"]), int(demo["ticks"]))  # type: ignore[call-overload]
    tick = demo["tick"]["median_us"]  # type: ignore[index]
    machinery = demo["tree_machinery"]["median_us"]  # type: ignore[index]
    trivial = demo["bare_py_trees_same_ticks"]["median_us"]  # type: ignore[index]
    result = {
        "benchmark": "executive",
        "demo": demo,
        "tree_overhead_ratio": round(machinery / trivial, 2),
        "hand_rolled_same_motion": bare,
        "full_tick_vs_hand_rolled": round(tick / bare["median_us"], 2),
        "idle": run_steady(None),
        "follow": run_steady("follow alice"),
        "recording": [run_recording(None), run_recording(10.0)],
        "stop": run_stops(),
        "targets": {
            "tick_median_us": 150,
            "tick_p99_us": 400,
            "idle_tick_median_us": 60,
            "tree_overhead_ratio": 1.5,
            "realtime_factor": 100,
            "recording_realtime_factor": 40,
        },
    }
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
