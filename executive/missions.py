"""Mission scripts: commands with timing and expectations, run headless (``saytree run``).

A mission is a YAML file (see the README)::

    scene: home            # a built-in scene name or a path relative to this file
    robot: humanoid
    tick_rate: 100         # Hz
    steps:
      - command: "go to the kitchen"
        expect: succeeded  # succeeded | failed | rejected | stopped | clarify | unsupported
        timeout: 60        # sim seconds
      - command: "stop"
        after: 1.5         # sim seconds after the previous command started
        expect: stopped
      - vision: {detections: [{label: cup, confidence: 0.9, id: blue_cup}]}
      - wait: 2.0
      - person: {id: bob, path: [[5.0, 3.8], [5.6, 1.9]], speed: 0.6}
      - person: {id: alice, pose: sitting, gesture: waving}   # gesture: none stops one
      - check: {red_cup: kitchen_table}   # where objects are now (a place, a hand, a person)

A command or check step starts when the previous command has ended, or ``after`` seconds after
that command started; vision, wait and person steps happen at once (or ``after``). A person
step's ``pose`` is the one they take where their walk ends (at once when it has no path; they
stand while they walk) and its ``gesture`` the one they make from then on. Every command's
expectation is checked when it ends (or times out). Exit code 0 when every expectation held, 1
when one failed, 2 for a bad file or bad arguments.

The whole file is validated against its scene before the first step runs: the people a step
walks, the objects and places a check names, the detections of a vision step, and every
duration (at most :data:`MAX_SECONDS`).
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

from executive.errors import InputFileError
from executive.live import LiveViews
from executive.pacing import Pacer
from executive.runtime import CommandHandle, Executive
from executive.speech import EspeakSpeaker, PrintSpeaker, QuietSpeaker
from primitives.actions import FINAL
from primitives.errors import SceneError
from primitives.robot import SimRobot
from primitives.world import BUILTIN_SCENES, HANDS, Scene, Walk, no_such_scene, read_detections, read_walk
from primitives.yamlio import FieldReader, Range, read_data_file

EXPECTATIONS = ("succeeded", "failed", "rejected", "stopped", "clarify", "unsupported")
DEFAULT_TIMEOUT = 120.0  # [s] of sim time for a command with no timeout
MAX_SECONDS = 600.0  # [s] of sim time: the most a wait, an after or a timeout may be
_SECONDS = Range(0.0, MAX_SECONDS, "s")
MAX_STEPS = 1000
FLOOR = "floor"  # where a check finds an object that is neither at a place nor held
_TOP_KEYS = ("scene", "robot", "tick_rate", "steps", "name", "description")
_STEP_KEYS = {
    "command": ("command", "expect", "timeout", "after", "expect_message"),
    "vision": ("vision", "after"),
    "wait": ("wait",),
    "person": ("person", "after"),
    "check": ("check",),
}


@dataclass(frozen=True, kw_only=True)
class MissionStep:
    """One validated mission step.

    Attributes:
        kind: ``command``, ``vision``, ``wait``, ``person`` or ``check``.
        index: Position in the file's ``steps`` (0-based).
        command: The text to submit.
        expect: Expected final status.
        expect_message: A substring the final message must contain.
        timeout: Sim seconds the command may take [s].
        after: Start this long after the previous command started [s] (``None``: after it ends).
        wait: Sim seconds to let pass [s].
        data: The validated payload: a vision step's ``list[Detection]``, a person step's
            :class:`~primitives.world.Walk`, a check step's ``{object id: where}``.
    """

    kind: str
    index: int
    command: str = ""
    expect: str | None = None
    expect_message: str | None = None
    timeout: float = DEFAULT_TIMEOUT
    after: float | None = None
    wait: float = 0.0
    data: Any = None


@dataclass(frozen=True, kw_only=True)
class Mission:
    """A validated mission file."""

    path: Path
    name: str
    scene: Scene
    robot: str
    tick_rate: float
    steps: tuple[MissionStep, ...]


@dataclass
class Outcome:
    """What happened to one command or check step."""

    step: MissionStep
    handle: CommandHandle | None = None
    status: str = ""
    message: str = ""
    passed: bool = True
    duration: float = 0.0  # [s] sim time from submission to the end


@dataclass
class MissionReport:
    """The result of a mission run."""

    mission: Mission
    outcomes: list[Outcome] = field(default_factory=list)
    sim_time: float = 0.0  # [s]
    wall_time: float = 0.0  # [s]

    @property
    def passed(self) -> bool:
        """Whether every expectation held."""
        return all(o.passed for o in self.outcomes)


def load_mission(path: str | Path, *, scene: str | None = None, robot: str | None = None) -> Mission:
    """Read and validate a mission file (``scene``/``robot`` override the file's).

    Every step is checked against the mission's scene here, so that a bad step stops the
    mission before anything has run.

    Raises:
        InputFileError: The file is missing, not YAML, or a field is wrong (named in the error).
        SceneError: The mission's scene is invalid.
    """
    file = Path(path)
    data = read_data_file(file, InputFileError)
    src = str(file)
    if not isinstance(data, dict):
        raise InputFileError(src, "", "a mission is a mapping with 'steps'")
    top = FieldReader(src, "", data, _TOP_KEYS, error=InputFileError)
    top.text("name"), top.text("description")
    scene_spec = scene if scene is not None else top.text("scene", "home")
    assert scene_spec is not None
    if scene is None and scene_spec not in BUILTIN_SCENES and not (file.parent / scene_spec).exists():
        raise InputFileError(src, "scene", no_such_scene(scene_spec))  # the file says which mission
    mission_scene = Scene.resolve(scene_spec, base=file.parent)
    robot_name = robot if robot is not None else top.text("robot", "humanoid")
    assert robot_name is not None
    tick_rate = top.number("tick_rate", 100.0, Range(1.0, 2000.0, "Hz"))
    raw_steps = top.items("steps", MAX_STEPS, "mission")
    if not raw_steps:
        raise InputFileError(src, "steps", "expected a non-empty list of steps")
    try:
        steps = tuple(_read_step(src, i, raw, mission_scene) for i, raw in enumerate(raw_steps))
    except SceneError as exc:  # a step's person or detections, checked by the scene's own schema
        raise InputFileError(exc.source, exc.field, exc.problem) from None
    return Mission(
        path=file,
        name=str(data.get("name") or file.stem),
        scene=mission_scene,
        robot=robot_name,
        tick_rate=float(tick_rate or 100.0),
        steps=steps,
    )


def _read_step(src: str, index: int, raw: Any, scene: Scene) -> MissionStep:
    where = f"steps[{index}]"
    if not isinstance(raw, dict):
        raise InputFileError(src, where, "expected a mapping with one of: " + ", ".join(_STEP_KEYS))
    kinds = [k for k in _STEP_KEYS if k in raw]
    if len(kinds) != 1:
        raise InputFileError(src, where, "needs exactly one of: " + ", ".join(_STEP_KEYS))
    kind = kinds[0]
    r = FieldReader(src, where, raw, error=InputFileError)
    r.reject_unknown(_STEP_KEYS[kind], where=f"for a {kind} step")
    after = r.number("after", None, _SECONDS)
    if kind == "command":
        return MissionStep(
            kind=kind,
            index=index,
            command=r.req_str("command"),
            expect=r.text("expect", choices=EXPECTATIONS),
            expect_message=r.text("expect_message"),
            timeout=r.number("timeout", DEFAULT_TIMEOUT, _SECONDS) or DEFAULT_TIMEOUT,
            after=after,
        )
    if kind == "wait":
        return MissionStep(kind=kind, index=index, wait=r.number("wait", 0.0, _SECONDS) or 0.0)
    payload = raw[kind]
    field = f"{where}.{kind}"
    data: Any
    if kind == "vision":
        if isinstance(payload, dict):
            FieldReader(src, field, payload, ("detections", "timestamp"), error=InputFileError)
            payload, field = payload.get("detections") or [], f"{field}.detections"
        data = read_detections(payload, source=src, known=scene, field=field)
    elif kind == "person":
        data = read_walk(payload, scene=scene, source=src, field=field)
    else:
        data = _read_check(src, field, payload, scene)
    return MissionStep(kind=kind, index=index, after=after, data=data)


def _read_check(src: str, field: str, payload: Any, scene: Scene) -> dict[str, str]:
    """Validate ``{object id: where}``: where is a place, a container, a hand, a person or the floor."""
    if not isinstance(payload, dict) or not payload:
        raise InputFileError(src, field, "expected {object_id: where, ...}")
    for item, place in payload.items():
        if scene.kind_of(str(item)) != "object":
            raise InputFileError(src, f"{field}.{item}", f"no object {item!r} in the scene")
        if not isinstance(place, str) or not (
            place in HANDS or place == FLOOR or scene.kind_of(place) is not None
        ):
            raise InputFileError(
                src,
                f"{field}.{item}",
                f"{place!r} is no place, object or person of the scene, nor {', '.join(HANDS)} or {FLOOR}",
            )
    return {str(k): v for k, v in payload.items()}


class MissionRunner:
    """Runs a mission on an executive, optionally paced to the wall clock and dumping trees.

    Args:
        mission: The validated mission.
        record: MCAP file to record to.
        joint_rate: Record joint states, base state and ``/tf`` at most this often [Hz of sim
            time]; ``None``: every tick.
        realtime: Pace the simulation to the wall clock.
        dump_dir: Write a tree snapshot every ``dump_every`` ticks into this folder.
        dump_every: [ticks].
        dump_format: Any ``saytree dump`` format.
        verbose: Print status lines as commands progress.
        speak: Say the robot's lines out loud (espeak-ng).
        out: Where to print.
    """

    def __init__(
        self,
        mission: Mission,
        *,
        record: str | Path | None = None,
        joint_rate: float | None = None,  # [Hz]
        realtime: bool = False,
        dump_dir: str | Path | None = None,
        dump_every: int = 0,
        dump_format: str = "unicode",
        verbose: bool = True,
        out: TextIO | None = None,
        speak: bool = False,
        views: LiveViews | None = None,
    ) -> None:
        self.mission = mission
        self.out = out or sys.stdout
        self.verbose = verbose
        self.ex = Executive(
            scene=mission.scene,
            robot=mission.robot,
            tick_rate=mission.tick_rate,
            record=record,
            joint_rate=joint_rate,
            speaker=EspeakSpeaker() if speak else PrintSpeaker(self.out) if verbose else QuietSpeaker(),
        )
        if views is not None:
            views.attach(self.ex)
        self.realtime = realtime
        self.dump_dir = Path(dump_dir) if dump_dir is not None else None
        self.dump_every = dump_every
        self.dump_format = dump_format
        self.dumps_written = 0
        if verbose:
            self.ex.on_status(self._print_status)
        self._wall_origin = 0.0
        self._sim_origin = 0.0
        self._pacer: Pacer | None = None

    def _print_status(self, handle: CommandHandle, status: str, message: str) -> None:
        print(
            f"  [{self.ex.clock.now():7.2f} s] {handle.id} {status:<10} {message}", file=self.out, flush=True
        )

    def tick(self) -> None:
        """One executive tick, plus pacing and dumps."""
        self.ex.tick()
        if self.dump_dir is not None and self.dump_every > 0 and self.ex.tick_count % self.dump_every == 0:
            self._dump()
        if self._pacer is not None:
            self._pacer.wait()

    def _dump(self) -> None:
        from executive.display import render

        assert self.dump_dir is not None
        self.dump_dir.mkdir(parents=True, exist_ok=True)
        ext = {"unicode": "txt", "ascii": "txt"}.get(self.dump_format, self.dump_format)
        content = render(self.ex.tree.root, self.dump_format)
        path = self.dump_dir / f"tree_{self.ex.tick_count:06d}.{ext}"
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content, encoding="utf-8")
        self.dumps_written += 1

    def tick_until(self, done: Callable[[], bool], deadline: float) -> None:
        """Tick until ``done()`` or the sim clock reaches ``deadline``."""
        while not done() and self.ex.clock.now() < deadline:
            self.tick()

    def run(self) -> MissionReport:
        """Run every step, then wait for pending commands; return the report."""
        report = MissionReport(mission=self.mission)
        self._wall_origin = time.monotonic()
        self._sim_origin = self.ex.clock.now()
        self._pacer = Pacer(self.ex.clock) if self.realtime else None
        pending: list[tuple[Outcome, float]] = []
        previous: CommandHandle | None = None
        previous_deadline = 0.0
        try:
            for step in self.mission.steps:
                if step.after is not None:
                    start = (
                        previous.submitted_at if previous is not None else self.ex.clock.now()
                    ) + step.after
                    self.tick_until(lambda: False, start)
                elif previous is not None and step.kind in ("command", "check"):
                    prev = previous
                    self.tick_until(lambda p=prev: p.done, previous_deadline)  # type: ignore[misc]
                if step.kind == "command":
                    if self.verbose:
                        print(f"> {step.command}", file=self.out, flush=True)
                    handle = self.ex.submit(step.command, source="mission")
                    outcome = Outcome(step=step, handle=handle)
                    report.outcomes.append(outcome)
                    previous, previous_deadline = handle, self.ex.clock.now() + step.timeout
                    pending.append((outcome, previous_deadline))
                elif step.kind == "vision":
                    self.ex.set_vision(step.data, source=f"{self.mission.path}: steps[{step.index}].vision")
                elif step.kind == "wait":
                    self.tick_until(lambda: False, self.ex.clock.now() + step.wait)
                elif step.kind == "person":
                    self._move_person(step)
                elif step.kind == "check":
                    report.outcomes.append(self._check(step))
            for outcome, deadline in pending:
                assert outcome.handle is not None
                handle = outcome.handle
                self.tick_until(lambda h=handle: h.done, deadline)  # type: ignore[misc]
            self.tick_until(lambda: self.ex.idle, self.ex.clock.now() + 30.0)
        finally:
            self.ex.close()
        for outcome, _ in pending:
            self._judge(outcome)
        report.sim_time = self.ex.clock.now() - self._sim_origin
        report.wall_time = time.monotonic() - self._wall_origin
        return report

    def _move_person(self, step: MissionStep) -> None:
        walk: Walk = step.data
        person = self.ex.scene.person(walk.person)
        person.path = list(walk.path)
        if walk.speed is not None:
            person.speed = walk.speed
        person.start_after = self.ex.clock.now() + walk.start_after
        if walk.gesture is not None:
            person.gesture = None if walk.gesture == "none" else walk.gesture
        assert isinstance(self.ex.robot, SimRobot)  # a mission always runs on the simulator
        self.ex.robot.walk(person.id, pose=walk.pose)

    def _check(self, step: MissionStep) -> Outcome:
        scene = self.ex.scene
        problems = []
        for item, where in step.data.items():
            if scene.kind_of(str(item)) != "object":
                problems.append(f"no object {item!r}")
                continue
            obj = scene.obj(str(item))
            actual = obj.held_by or obj.at or FLOOR
            if actual != where:
                problems.append(f"{item} is at {actual}, not {where}")
        message = "; ".join(problems) or "as expected"
        return Outcome(
            step=step, status="ok" if not problems else "mismatch", message=message, passed=not problems
        )

    def _judge(self, outcome: Outcome) -> None:
        handle = outcome.handle
        assert handle is not None
        step = outcome.step
        outcome.status = handle.status if handle.done else f"{handle.status} (timed out)"
        outcome.message = handle.message
        end = handle.ended_at if handle.ended_at is not None else self.ex.clock.now()
        outcome.duration = end - handle.submitted_at
        ok = handle.status in FINAL
        if step.expect is not None:
            ok = handle.done and handle.status == step.expect
        if step.expect_message is not None:
            ok = ok and step.expect_message.lower() in " ".join(handle.messages).lower()
        outcome.passed = ok


def format_report(report: MissionReport) -> str:
    """The summary table printed at the end of a run."""
    rows = [("#", "step", "expected", "got", "time [s]", "result")]
    for i, o in enumerate(report.outcomes, 1):
        if o.step.kind == "check":
            rows.append(
                (
                    str(i),
                    f"check {', '.join(f'{k}@{v}' for k, v in o.step.data.items())}",
                    "-",
                    o.status,
                    "",
                    _mark(o),
                )
            )
            continue
        rows.append(
            (str(i), o.step.command[:44], o.step.expect or "(any)", o.status, f"{o.duration:.2f}", _mark(o))
        )
    widths = [max(len(r[c]) for r in rows) for c in range(len(rows[0]))]
    lines = ["  ".join(cell.ljust(widths[c]) for c, cell in enumerate(row)).rstrip() for row in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    failed = [o for o in report.outcomes if not o.passed]
    for o in failed:
        lines.append(f"  step {o.step.index}: {o.message}")
    speed = report.sim_time / report.wall_time if report.wall_time > 0 else float("inf")
    verdict = "PASS" if report.passed else "FAIL"
    lines.append(
        f"{verdict}: {sum(o.passed for o in report.outcomes)}/{len(report.outcomes)} held; "
        f"{report.sim_time:.1f} s simulated in {report.wall_time:.2f} s ({speed:.0f}x real time)"
    )
    return "\n".join(lines)


def _mark(o: Outcome) -> str:
    return "ok" if o.passed else "FAILED"
