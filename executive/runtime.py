"""The executive: takes commands, runs their trees on the robot, one tick at a time.

Each :meth:`Executive.tick` does, in order: start the next queued command when the slot is free
and the robot is at rest; tick the root tree once (STOP branch, guarded task, idle); settle the
outcome of the command (succeeded, failed with the reason, stopped); step the robot one control
period; advance the simulated clock; record. A stop requested between two ticks is therefore
acted on in the very next tick, before anything else moves.

Submissions may come from another thread (the REPL's prompt, a network server): every public
method takes the executive's lock, so a submission waits at most one tick.
"""

from __future__ import annotations

import copy
import itertools
import math
import threading
from collections import deque
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import py_trees
from py_trees.common import Status

import robot_models
from executive.compiler import CompileError, compile_steps
from executive.errors import UsageError
from executive.language import CommandParser, ParseResult
from executive.recording import Recorder
from executive.safety import SafetyPolicy
from executive.snapshot import snapshot
from executive.speech import PrintSpeaker
from primitives.actions import FINAL, CommandStatus, Step
from primitives.clock import Clock, SimClock
from primitives.context import Speaker, TaskContext
from primitives.motion import Kinematics
from primitives.motion.profile import FULL
from primitives.robot import RobotInterface, SimRobot
from primitives.world import Detection, Scene
from trees.root import make_root

if TYPE_CHECKING:
    from executive.voice.commands import VoiceCommands
    from executive.voice.recognizer import RecogniserConfig

REST_VELOCITY = 1e-4  # [m/s or rad/s] below this on every axis the robot is at rest
HANDLE_HISTORY = 1000  # ended commands ``handles`` keeps, at least (commands still going are all kept)

StatusCallback = Callable[["CommandHandle", str, str], None]
EventCallback = Callable[[str, dict[str, Any], float], None]
EventWants = Callable[[str, float], bool]
"""``wants(topic, sim_time)``: whether a listener would use a streamed message made now."""
STREAMED_TOPICS = ("/joint_states", "/robot/base")
"""The topics made every tick, and only for a recorder or a listener that wants them now."""


@dataclass
class CommandHandle:
    """One submitted command and how it is going.

    Attributes:
        id: ``cmd-N``, unique within the executive.
        text: What was said.
        source: Who said it (``api``, ``repl``, ``mission``…).
        status: ``queued``, ``executing``, ``paused``, or a final status: ``succeeded``,
            ``failed``, ``rejected``, ``stopped``, ``clarify``, ``unsupported``.
        parse: The parse result.
        messages: Every status message, oldest first (the last one says why it ended).
        step: Index of the step executing now (0-based), ``None`` before and after.
        submitted_at / started_at / ended_at: Sim times [s].
    """

    id: str
    text: str
    source: str
    status: str = "queued"
    parse: ParseResult | None = None
    messages: list[str] = field(default_factory=list)
    step: int | None = None
    submitted_at: float = 0.0
    started_at: float | None = None
    ended_at: float | None = None

    @property
    def steps(self) -> list[Step]:
        """The parsed steps (empty when the command was not understood)."""
        return list(self.parse.steps) if self.parse is not None else []

    @property
    def done(self) -> bool:
        """Whether the command has reached a final status."""
        return self.status in FINAL

    @property
    def message(self) -> str:
        """The latest status message."""
        return self.messages[-1] if self.messages else ""


class Executive:
    """Runs plain-English commands as behaviour trees on a (simulated) robot.

    Args:
        scene: A :class:`Scene`, a built-in scene name, a scene file, or ``None`` for ``home``.
            The executive works on its own copy: ``ex.scene`` is the live world.
        robot: Robot model name (``humanoid``).
        tick_rate: Ticks per second [Hz]; each tick is one control period.
        clock: A clock; ``None`` makes a :class:`SimClock` advanced by every tick.
        record: An MCAP file to record to, or ``None``.
        speaker: Where speech goes (default: printed).
        policy: The safety policy (default: the shipped one).
        robot_interface: A robot driver; ``None`` makes a :class:`SimRobot` on the scene.
        queue_limit: Most commands that may wait; a task command past it is ``rejected``
            ("queue full"). Stop, pause, resume and cancel are never refused. ``None``: no limit.
        joint_rate: Recordings keep joint states, base state and ``/tf`` at most this often
            [Hz of sim time]; ``None``: every tick.
    """

    def __init__(
        self,
        scene: Scene | str | Path | None = None,
        robot: str = "humanoid",
        *,
        tick_rate: float = 100.0,
        clock: Clock | None = None,
        record: str | Path | None = None,
        speaker: Speaker | None = None,
        policy: SafetyPolicy | None = None,
        robot_interface: RobotInterface | None = None,
        queue_limit: int | None = None,
        joint_rate: float | None = None,  # [Hz]
    ) -> None:
        if queue_limit is not None and queue_limit < 1:
            raise UsageError(f"queue_limit must be at least 1, got {queue_limit}")
        self.queue_limit = queue_limit
        if not (math.isfinite(tick_rate) and 1.0 <= tick_rate <= 2000.0):
            raise UsageError(f"tick_rate must be within 1..2000 Hz, got {tick_rate}")
        self.scene = Scene.resolve(scene).copy()
        self.model = robot_models.load(robot)
        self.tick_rate = float(tick_rate)
        self.dt = 1.0 / self.tick_rate
        self.clock: Clock = clock if clock is not None else SimClock()
        self.robot: RobotInterface = (
            robot_interface
            if robot_interface is not None
            else SimRobot(self.model, self.scene, self._sim_clock())
        )
        self.kinematics = Kinematics(self.model)
        policy = policy if policy is not None else SafetyPolicy.default()
        self.ctx = TaskContext(
            robot=self.robot,
            model=self.model,
            kinematics=self.kinematics,
            scene=self.scene,
            clock=self.clock,
            dt=self.dt,
            speaker=speaker if speaker is not None else PrintSpeaker(),
            events=self._event,
            profiles=policy.motion,
        )
        self.parser = CommandParser(self.scene, policy=policy)
        self.root = make_root(self.ctx)
        self.tree: py_trees.trees.BehaviourTree = self.root.tree
        self.tree.setup()
        self.joint_rate = joint_rate
        self.recorder: Recorder | None = (
            Recorder.decimated(record, joint_rate) if record is not None else None
        )
        self.tick_count = 0
        self.handles: list[CommandHandle] = []
        self._ids = itertools.count(1)
        self._queue: deque[CommandHandle] = deque()
        self._current: CommandHandle | None = None
        self._stops: list[CommandHandle] = []  # stop/cancel commands waiting for the brake
        self._clear_queue_on_stop = False
        self._callbacks: list[StatusCallback] = []
        self._listeners: list[EventCallback] = []
        self._wants: list[EventWants | None] = []  # per listener; None: wants every message
        self._was_idle = True
        self._lock = threading.RLock()
        self._last_signature: tuple[Any, ...] = ()
        self._last_objects: tuple[Any, ...] = ()
        self._raw_objects: tuple[Any, ...] = ()  # as they were last compared, unrounded
        self._rounded_positions: dict[tuple[float, ...], tuple[float, ...]] = {}
        self.voice: VoiceCommands | None = None  # spoken commands, made by the first submit_audio
        self.voice_config: RecogniserConfig | None = None  # how that first submit_audio decodes
        if self.recorder is not None:
            self._feed_foxglove()

    def _feed_foxglove(self) -> None:
        """Give recordings Foxglove's channels (/tf, /robot_description, /scene, /log)."""
        from executive.foxglove_scene import FoxgloveFeed  # the robot's URDF is read only when recording

        FoxgloveFeed.attach(self)

    # ------------------------------------------------------------------ public API

    def submit(
        self, text: str, *, source: str = "api", heard: Mapping[str, Any] | None = None
    ) -> CommandHandle:
        """Parse a command and queue it (or act on it: stop, pause, resume, cancel).

        Args:
            text: The command.
            source: Who said it.
            heard: For a spoken command, what the recogniser heard (``hypothesis``,
                ``confidence``), recorded with it on ``/language/command``.

        Returns:
            The command's handle; refused and not-understood commands are final at once. While a
            spoken command waits for "Did you say …?", a yes or no answers it (:mod:`executive.voice`).
        """
        with self._lock:
            if self.voice is not None and heard is None:
                answered = self.voice.answer(text, source=source)
                if answered is not None:
                    return answered
            handle = self._new_handle(text, source, heard)
            return self._accept(handle, self.parser.parse(text))

    def submit_steps(self, steps: Sequence[Step], *, text: str = "", source: str = "api") -> CommandHandle:
        """Queue steps built in code, without parsing: the safety policy checks them as it checks a parse.

        For tests of your own trees and for programs that plan in steps, not words. Control
        steps (``stop``, ``pause`` …) act as they do when said.

        Args:
            steps: The steps, in order.
            text: What to call the command (default: the steps described).
            source: Who sent it.
        """
        text = text or "; ".join(step.describe() for step in steps)
        with self._lock:
            handle = self._new_handle(text, source, None)
            verdict = self.parser.policy.check(list(steps), self.scene)
            result = (
                ParseResult(text, "ok", steps=verdict.steps)
                if verdict.allowed
                else ParseResult(text, "rejected", verdict.reason, rule=verdict.rule)
            )
            return self._accept(handle, result)

    def _accept(self, handle: CommandHandle, result: ParseResult) -> CommandHandle:
        """Act on a command's meaning: refuse it, stop/pause/resume/cancel, or queue it (holding the lock)."""
        handle.parse = result
        self._record("/language/parse", {"id": handle.id, **result.to_dict()})
        if result.status != "ok":
            self._set(handle, result.status, result.reason or result.status)
            return handle
        actions = [s.action for s in result.steps]
        if "stop" in actions:
            rest = result.ignored or "; ".join(s.describe() for s in result.steps if s.action != "stop")
            ignored = f"; not acted on: {rest!r}" if rest else ""
            self._set(handle, "executing", f"stop requested{ignored}")
            self._request_stop(handle, clear_queue=True)
        elif actions == ["speed"]:
            self._set_speed(handle, result.steps[0].speed or "normal")
        elif actions == ["pause"]:
            self._pause(handle)
        elif actions == ["resume"]:
            self._resume(handle)
        elif actions == ["cancel"]:
            if self._current is None:
                self._set(handle, "succeeded", "nothing to cancel")
            else:
                self._set(handle, "executing", f"cancelling {self._current.id}")
                self._request_stop(handle, clear_queue=False)
        else:
            steps = [s for s in result.steps if s.action != "cancel"]
            handle.parse = ParseResult(
                text=result.text,
                status=result.status,
                reason=result.reason,
                steps=steps,
                candidates=result.candidates,
                replace=result.replace,
                rule=result.rule,
            )
            if self.queue_limit is not None and len(self._queue) >= self.queue_limit and not result.replace:
                self._set(
                    handle,
                    "rejected",
                    f"queue full: {len(self._queue)} commands are waiting (limit {self.queue_limit}); "
                    "try again later, or say stop to clear the queue",
                )
            elif result.replace and self._current is not None:
                self._queue.appendleft(handle)
                self._set(handle, "queued", f"replaces {self._current.id}")
                self._request_stop(None, clear_queue=False)
            else:
                self._queue.append(handle)
                ahead = len(self._queue) - 1 + (self._current is not None)
                endless = [h for h in (self._current, *self._queue) if h is not None and _endless(h)]
                note = (
                    f"; {endless[0].id} ({endless[0].text.strip()[:40]}) runs until it is stopped: "
                    "say 'stop' or 'cancel' to end it"
                    if endless and endless[0] is not handle
                    else ""
                )
                self._set(handle, "queued", (f"{ahead} ahead" if ahead else "next") + note)
        return handle

    def submit_audio(self, samples: Any, rate: float, *, source: str = "voice") -> CommandHandle:
        """Recognise a spoken command and submit it, or ask "Did you say …?" when unsure.

        Args:
            samples: Mono audio (integers as 16-bit PCM, floats within -1..1), or frames x channels.
            rate: Its sample rate [Hz]; converted to the recogniser's 16 kHz.
            source: Who said it.

        Raises:
            AudioError: The samples cannot be converted.
            RecogniserUnavailableError: The recogniser (extra ``voice``) is not installed.
        """
        from executive.voice.commands import VoiceCommands  # the recogniser loads on first use

        with self._lock:
            if self.voice is None:
                self.voice = VoiceCommands(self, recogniser=self.voice_config)
            voice = self.voice
        return voice.submit_audio(samples, rate, source=source)  # decodes without holding up the ticks

    def record_unparsed(
        self, text: str, *, source: str, status: str, message: str, heard: Mapping[str, Any] | None = None
    ) -> CommandHandle:
        """Record a command that ends at once without being parsed or acted on.

        A spoken command the robot is unsure of ("Did you say …?", status ``clarify``) and a "no"
        to that question are such commands.
        """
        with self._lock:
            handle = self._new_handle(text, source, heard)
            self._set(handle, status, message)
            return handle

    def probe_parser(self) -> CommandParser:
        """Return a copy of the command parser that parses without changing anything here.

        It has the parser's policy, and copies of the scene and of the conversation, taken between
        ticks: the voice layer reads what it heard with it on its own thread.
        """
        with self._lock:
            probe = copy.copy(self.parser)
            probe.scene = self.scene.copy()
            probe.discourse = self.parser.discourse.copy()
            return probe

    def request_stop(self) -> None:
        """Stop now: brake everything in the next tick, end the running command, clear the queue."""
        with self._lock:
            self._request_stop(None, clear_queue=True)

    def set_vision(
        self, detections: list[Detection] | list[dict[str, Any]], *, source: str = "<vision>"
    ) -> None:
        """Replace the vision context (used by grounding and by the perception leaves)."""
        with self._lock:
            self.scene.set_detections(detections, source=source)

    def on_status(self, callback: StatusCallback) -> None:
        """Call ``callback(handle, status, message)`` on every status change."""
        self._callbacks.append(callback)

    def on_event(self, callback: EventCallback, *, wants: EventWants | None = None) -> None:
        """Call ``callback(topic, message, sim_time)`` for every message of the recording table.

        The same messages a recording gets (commands, parses, statuses, tree snapshots on change,
        joint states and base state every tick, world objects when they move, safety events,
        speech), whether or not a recording is open. Called on the ticking thread.

        ``wants(topic, sim_time)`` lets a listener that thins the streamed topics
        (:data:`STREAMED_TOPICS`) say which ticks it would use: a tick no recorder and no listener
        wants does not make them at all. Every listener still gets every message that is made.
        """
        with self._lock:
            self._listeners.append(callback)
            self._wants.append(wants)

    def start_recording(self, path: str | Path) -> Recorder:
        """Start recording to an MCAP file; the next tick writes the tree and the objects as they are.

        Raises:
            UsageError: A recording is open already (stop it first).
            RecordingError: The file cannot be created.
        """
        with self._lock:
            if self.recorder is not None:
                raise UsageError(f"already recording to {self.recorder.path} (stop that recording first)")
            self.recorder = Recorder.decimated(path, self.joint_rate)
            self._last_signature = ()
            self._last_objects = ()
        self._feed_foxglove()
        return self.recorder

    def stop_recording(self) -> Recorder | None:
        """Close the current recording and return it (``None`` when there was none)."""
        with self._lock:
            recorder, self.recorder = self.recorder, None
            if recorder is not None:
                recorder.close()
            return recorder

    @property
    def current(self) -> CommandHandle | None:
        """The command executing now."""
        return self._current

    @property
    def queue(self) -> list[CommandHandle]:
        """Commands waiting to start."""
        return list(self._queue)

    @property
    def idle(self) -> bool:
        """Nothing running, nothing queued, no stop in progress, robot at rest."""
        return (
            self._current is None and not self._queue and not self.ctx.gate.stop_requested and self.at_rest()
        )

    def at_rest(self) -> bool:
        """Whether base and joints are still (below ``REST_VELOCITY``)."""
        base = self.robot.base_state()
        if not (abs(base.v) < REST_VELOCITY and abs(base.w) < REST_VELOCITY):
            return False
        v = self.robot.joint_state().v
        return not v.size or float(np.abs(v).max()) < REST_VELOCITY

    def tick(self) -> None:
        """Run one control period (see the module docstring for the order of things)."""
        with self._lock:
            self._start_next()
            tree = self.tree
            if tree.visitors or tree.pre_tick_handlers or tree.post_tick_handlers:
                tree.tick()
            else:  # BehaviourTree.tick() without visitors: the same tick, minus a walk of every node
                tree.root.tick_once()
                tree.count += 1
            self.tick_count += 1
            self._settle()
            self.robot.step(self.dt)
            if isinstance(self.clock, SimClock):
                self.clock.advance(self.dt)
            self._record_tick()
            if self.recorder is not None:
                idle = self.idle
                if idle and not self._was_idle:
                    self.recorder.flush()  # sim time may stop while idle: do not keep a chunk open
                self._was_idle = idle

    def run_until_idle(self, timeout: float = 120.0) -> bool:
        """Tick until idle or ``timeout`` sim seconds pass; return whether it became idle."""
        end = self.clock.now() + timeout
        while not self.idle:
            if self.clock.now() >= end:
                return False
            self.tick()
        return True

    def run_until(self, handle: CommandHandle, timeout: float = 120.0) -> bool:
        """Tick until a command is final or ``timeout`` sim seconds pass."""
        end = self.clock.now() + timeout
        while not handle.done:
            if self.clock.now() >= end:
                return False
            self.tick()
        return True

    def run_for(self, seconds: float) -> None:
        """Tick for a stretch of sim time."""
        for _ in range(max(0, round(seconds * self.tick_rate))):
            self.tick()

    def close(self) -> None:
        """Flush and close the recording, and remove the voice layer's model files (idempotent)."""
        with self._lock:
            if self.recorder is not None:
                self.recorder.close()
            voice = self.voice
        if voice is not None:
            voice.close()

    def __enter__(self) -> Executive:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ------------------------------------------------------------------ internals

    def _new_handle(self, text: str, source: str, heard: Mapping[str, Any] | None) -> CommandHandle:
        handle = CommandHandle(
            id=f"cmd-{next(self._ids)}", text=text, source=source, submitted_at=self.clock.now()
        )
        self.handles.append(handle)
        if len(self.handles) > 2 * HANDLE_HISTORY:  # a robot that runs for days forgets old commands
            ended = [h for h in self.handles if h.done][: len(self.handles) - HANDLE_HISTORY]
            gone = {id(h) for h in ended}
            self.handles = [h for h in self.handles if id(h) not in gone]
        self._record("/language/command", {"id": handle.id, "text": text, "source": source, **(heard or {})})
        return handle

    def _sim_clock(self) -> SimClock:
        if isinstance(self.clock, SimClock):
            return self.clock
        raise UsageError("the simulated robot needs a SimClock; pass robot_interface for another clock")

    def _set(self, handle: CommandHandle, status: str, message: str) -> None:
        handle.status = status = CommandStatus(status)  # a misspelt status is a ValueError here
        handle.messages.append(message)
        if status in FINAL:
            handle.ended_at = self.clock.now()
            handle.step = None
        step_text = None
        if handle.step is not None and handle.parse is not None and handle.step < len(handle.parse.steps):
            step_text = handle.parse.steps[handle.step].describe()
        self._record(
            "/language/action_status",
            {"id": handle.id, "status": status, "message": message, "step": step_text},
        )
        for callback in list(self._callbacks):
            callback(handle, status, message)

    def _request_stop(self, handle: CommandHandle | None, *, clear_queue: bool) -> None:
        self.ctx.gate.stop_requested = True
        self._clear_queue_on_stop = self._clear_queue_on_stop or clear_queue
        if handle is not None:
            self._stops.append(handle)

    def _pause(self, handle: CommandHandle) -> None:
        if self._current is None:
            self._set(handle, "succeeded", "nothing to pause")
            return
        self.ctx.gate.hold("pause", "paused")
        self._set(self._current, "paused", "paused: braking, will resume from here")
        self._set(handle, "succeeded", f"paused {self._current.id}")

    def _set_speed(self, handle: CommandHandle, speed: str) -> None:
        """Cap the running command's motions at a speed class; "faster" lifts the cap (never past its own)."""
        if self._current is None:
            self._set(handle, "succeeded", f"nothing is moving; say {speed!r} with the next command")
            return
        gate = self.ctx.gate
        gate.limit = self.ctx.profiles.resolve(speed, None).scale if speed == "slow" else FULL
        what = "slowing down" if speed == "slow" else "back to its own speed"
        self._set(handle, "succeeded", f"{self._current.id}: {what}")

    def _resume(self, handle: CommandHandle) -> None:
        if "pause" not in self.ctx.gate.holds:
            self._set(handle, "succeeded", "nothing is paused")
            return
        self.ctx.gate.release("pause")
        if self._current is not None:
            self._set(self._current, "executing", "resumed: re-planning from here")
            self._set(handle, "succeeded", f"resumed {self._current.id}")
        else:
            self._set(handle, "succeeded", "resumed")

    def _start_next(self) -> None:
        if self._current is not None or not self._queue or self.ctx.gate.stop_requested or not self.at_rest():
            return
        handle = self._queue.popleft()
        assert handle.parse is not None  # queued handles are parsed
        # An answered question runs the command it completed: name the subtree after that.
        name = f"{handle.id}: {handle.parse.text.strip()[:60]}"
        try:
            subtree = compile_steps(handle.parse.steps, self.ctx, name=name)
        except CompileError as exc:
            self._set(handle, "failed", str(exc))
            return
        self.ctx.memory.found.clear()
        self.ctx.memory.sightings.clear()
        self.ctx.memory.failure = ""
        self.root.load(subtree)
        self._current = handle
        handle.started_at = self.clock.now()
        handle.step = 0
        steps = handle.parse.steps
        self._set(handle, "executing", f"executing step 1/{len(steps)}: {steps[0].describe()}")

    def _settle(self) -> None:
        gate = self.ctx.gate
        if gate.stop_requested:
            if self.root.stop_branch.status == Status.SUCCESS:
                self._finish_stop()
            return
        handle = self._current
        if handle is None:
            return
        task = self.root.task
        if task.status == Status.SUCCESS:
            self._end_current("succeeded", "done")
        elif task.status == Status.FAILURE:
            reason = self.ctx.memory.failure or _failure_message(task) or "failed"
            self._end_current("failed", reason)
        else:
            self._track_step(handle)

    def _track_step(self, handle: CommandHandle) -> None:
        command = _command_sequence(self.root.task)
        running = command.current_child
        if running is None or handle.parse is None:
            return
        index = command.children.index(running)
        if index != handle.step and index < len(handle.parse.steps):
            handle.step = index
            if handle.status == "executing":
                total = len(handle.parse.steps)
                self._set(
                    handle,
                    "executing",
                    f"executing step {index + 1}/{total}: {handle.parse.steps[index].describe()}",
                )

    def _end_current(self, status: str, message: str) -> None:
        handle = self._current
        assert handle is not None
        self._current = None
        self.root.unload()
        self.ctx.gate.release("pause")
        self.ctx.gate.limit = FULL
        self._set(handle, status, message)

    def _finish_stop(self) -> None:
        gate = self.ctx.gate
        gate.stop_requested = False
        gate.release("pause")
        if self._current is not None:
            self._end_current("stopped", "stopped: braked to rest")
        if self._clear_queue_on_stop:
            while self._queue:
                self._set(self._queue.popleft(), "stopped", "cleared from the queue by stop")
        self._clear_queue_on_stop = False
        for handle in self._stops:
            self._set(
                handle,
                "stopped" if handle.steps and handle.steps[0].action == "stop" else "succeeded",
                "at rest",
            )
        self._stops.clear()

    def _event(self, topic: str, message: dict[str, Any]) -> None:
        self._record(topic, message)
        if topic == "/speech" and self._current is not None:
            # What the robot says while it runs a command (an answer, a greeting) is a status message of it.
            self._set(self._current, self._current.status, f"said: {message.get('text', '')}")
        if topic == "/safety/event" and self._current is not None and message.get("verdict") != "inactive":
            # A guard verdict is a status message of the running command too.
            self._set(
                self._current, self._current.status, f"safety: {message['guard']}: {message['message']}"
            )

    def _record(self, topic: str, message: dict[str, Any]) -> None:
        now = self.clock.now()
        if self.recorder is not None:
            self.recorder.write(topic, message, now)
        for listener in self._listeners:
            listener(topic, message, now)

    def _streamed_wanted(self, topic: str) -> bool:
        """Whether a recorder or a listener wants a streamed topic's message this tick."""
        now = self.clock.now()
        if self.recorder is not None and self.recorder.wants(topic, now):
            return True
        return any(wants is None or wants(topic, now) for wants in self._wants)

    def _record_tick(self) -> None:
        if self.recorder is None and not self._listeners:
            return
        if self._streamed_wanted("/joint_states"):
            joints = self.robot.joint_state()
            names = list(self.model.joint_names)
            self._record(
                "/joint_states", {"name": names, "position": joints.q.tolist(), "velocity": joints.v.tolist()}
            )
        if self._streamed_wanted("/robot/base"):
            base = self.robot.base_state()
            self._record(
                "/robot/base",
                {"x": base.x, "y": base.y, "yaw": base.yaw, "vx": base.vx, "vy": base.vy, "vyaw": base.w},
            )
        signature = tuple(node.status for node in self.tree.root.iterate())
        if signature != self._last_signature:
            self._last_signature = signature
            self._record("/tree/snapshot", snapshot(self.tree.root, self.tick_count))
        raw = tuple((o.id, o.position, o.held_by) for o in self.scene.objects.values())
        if raw == self._raw_objects and self._last_objects:
            return  # nothing moved: rounding the positions again could only give the same
        self._raw_objects = raw
        objects = tuple((i, self._rounded(p), h) for i, p, h in raw)
        if objects != self._last_objects:
            self._last_objects = objects
            moved = [{"id": i, "position": list(p), "held_by": h} for i, p, h in objects]
            self._record("/world/objects", {"objects": moved})

    def _rounded(self, position: tuple[float, ...]) -> tuple[float, ...]:
        """A position to 0.1 mm, as recorded (remembered: most objects stand still)."""
        if not isinstance(position, tuple):  # set by hand as a list: not a key
            return tuple(round(v, 4) for v in position)
        rounded = self._rounded_positions.get(position)
        if rounded is None:
            if len(self._rounded_positions) > 4 * len(self.scene.objects) + 64:
                self._rounded_positions.clear()  # the positions a carried object passed through
            rounded = self._rounded_positions[position] = tuple(round(v, 4) for v in position)
        return rounded


def _endless(handle: CommandHandle) -> bool:
    """Whether a command runs until it is stopped (following someone with no destination, no end)."""
    return any(
        s.action == "follow" and s.target is None and s.duration is None and s.until is None
        for s in handle.steps
    )


def _command_sequence(task: py_trees.behaviour.Behaviour) -> py_trees.composites.Composite:
    """The command's step sequence inside its guard chain."""
    node = task
    while isinstance(node, py_trees.decorators.Decorator):
        node = node.decorated
    assert isinstance(node, py_trees.composites.Composite)
    return node


def _failure_message(task: py_trees.behaviour.Behaviour) -> str:
    for node in task.iterate():
        if node.status == Status.FAILURE and node.feedback_message:
            return str(node.feedback_message)
    return ""
