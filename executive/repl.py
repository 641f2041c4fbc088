r"""``saytree repl``: type commands at a live prompt while the robot carries them out.

Two threads share the work. The *ticker* thread owns the :class:`~executive.runtime.Executive`:
it ticks it, paced to the wall clock (``--realtime``, the default, ``--rate-scale X`` for X times
real time) or as fast as it can (``--no-realtime``, which stops ticking while the executive is
idle, so an idle REPL costs nothing). The prompt thread never touches the executive directly: every
submission, stop and colon command is handed to the ticker as a call and runs *between two
ticks*. Nothing therefore waits on the executive's lock, a fast simulation cannot starve the
prompt, and a renderer or ``:world`` always sees the state of one tick, never half of one.

Stop latency: Ctrl-C at the prompt (or typing ``stop``) is a call the ticker runs as soon as the
tick in progress ends; when pacing, the ticker spends the time between ticks waiting on its call
queue, so the request is taken at once. The next tick runs the STOP branch, which sends the first
braking setpoint: at most one tick period (10 ms at 100 Hz, divided by ``--rate-scale``) after the
key press.

Status lines (``queued``, ``executing step k/n``, ``succeeded``/``failed`` with the reason) and the
robot's speech are printed as they happen. At a terminal one prompt stays up for the whole
session (Enter hands the line over and clears it), and everything printed goes through
prompt_toolkit's ``patch_stdout``, which draws it above the prompt without garbling what is being
typed; the terminal stays in raw mode meanwhile, so a key pressed while a line prints (Ctrl-C,
Ctrl-D) reaches the prompt. A bottom toolbar shows the robot (base pose, speed, what each hand
holds), the running command and the queue.

When stdin or stdout is not a terminal (``printf 'go to the kitchen\n:quit\n' | saytree repl``)
the REPL reads one line at a time, echoes it (``> go to the kitchen``), and *waits for each
command to end* before reading the next line (at most ``--timeout`` sim seconds; a command still
running then keeps running). A script's output is then the same on every run. Timed
interventions ("stop after 1.5 s") are what mission files are for (``saytree run``).
"""

from __future__ import annotations

import contextlib
import difflib
import math
import os
import queue
import re
import shlex
import sys
import threading
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import Future
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO, TypeVar

from prompt_toolkit import PromptSession
from prompt_toolkit.application import get_app
from prompt_toolkit.auto_suggest import AutoSuggestFromHistory
from prompt_toolkit.buffer import Buffer
from prompt_toolkit.completion import CompleteEvent, Completer, Completion, PathCompleter
from prompt_toolkit.document import Document
from prompt_toolkit.history import FileHistory, History, InMemoryHistory
from prompt_toolkit.input import Input
from prompt_toolkit.key_binding import KeyBindings, KeyPressEvent
from prompt_toolkit.keys import Keys
from prompt_toolkit.patch_stdout import patch_stdout

from executive.defaults import REPL_TIMEOUT
from executive.display import FORMATS, render
from executive.errors import InputFileError, SaytreeError, UsageError
from executive.language import lexicon
from executive.live import LiveViews
from executive.pacing import Pacer
from executive.recording import Recorder
from executive.runtime import CommandHandle, Executive
from executive.snapshot import snapshot
from primitives.robot import SIDES
from primitives.world import BUILTIN_SCENES, Scene
from primitives.yamlio import read_detections_file

T = TypeVar("T")

PROMPT = "saytree> "
ANSWER_PROMPT = "answer> "  # the prompt after a clarifying question
DEFAULT_TIMEOUT = REPL_TIMEOUT  # [sim s] piped input: longest wait for one command before the next line
QUIT_BRAKE_TIMEOUT = 15.0  # [sim s] longest wait for the robot to come to rest on exit
VIEW_PERIOD = 0.05  # [wall s] how often the ticker refreshes the toolbar's view while busy
RECENT_RESULTS = 5  # finished commands :status lists
TURNING = 0.01  # [rad/s] the toolbar shows the yaw rate from this rate up
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")  # all but tab and newline

# Verb phrases offered by tab completion, in the order people reach for them.
VERBS = (
    "go to", "move", "turn", "back up", "come here", "follow", "stop", "pause", "resume",
    "cancel", "pick up", "grab", "put", "put down", "place", "bring", "give", "hand",
    "take", "fetch", "find", "look for", "how many", "say", "tell", "greet", "guide", "escort",
)  # fmt: skip

COLON_COMMANDS: dict[str, str] = {
    ":tree": "the live tree, statuses included",
    ":world": "where everything is: robot, objects, people",
    ":status": "the running command, the queue and the last results",
    ":dump": "FORMAT [FILE] — render the live tree (" + "/".join(FORMATS) + "); svg/png need a FILE",
    ":record": "FILE | off — start or stop an MCAP recording",
    ":vision": "FILE | off — load detections ({detections: [...]} or a list, YAML or JSON)",
    ":scene": "NAME | FILE — start over on another scene (only while nothing runs)",
    ":listen": "[FILE.wav | SECONDS] — hear a spoken command from a file, or the microphone (needs .[voice])",
    ":help": "this list",
    ":quit": "brake, close the recording and leave (also Ctrl-D)",
}
_CLAUSE_STARTS = frozenset(["and", "then", ",", "please"])  # a verb may follow these words
_ALIASES = {":q": ":quit", ":exit": ":quit", ":h": ":help", ":?": ":help"}


def default_history_path() -> Path:
    """Where the prompt history lives: ``$XDG_STATE_HOME/saytree/history``.

    ``XDG_STATE_HOME`` defaults to ``~/.local/state`` (the XDG base directory specification).
    """
    state = os.environ.get("XDG_STATE_HOME", "").strip()
    base = Path(state) if state and Path(state).is_absolute() else Path.home() / ".local" / "state"
    return base / "saytree" / "history"


@dataclass(frozen=True, kw_only=True)
class ReplOptions:
    """How the REPL runs.

    Attributes:
        scene: Built-in scene name or scene file.
        robot: Robot model name.
        record: MCAP file to record to from the start, if any.
        joint_rate: Recordings (this one and any ``:record`` starts) keep joint states, base state
            and ``/tf`` at most this often [Hz of sim time]; ``None``: every tick.
        history: Prompt history file (``None``: :func:`default_history_path`).
        realtime: Pace the simulation to the wall clock.
        rate_scale: Sim seconds per wall second when pacing.
        timeout: Piped input: longest wait for one command [sim s].
        views: Live views (``--groot2``, ``--foxglove``) to show the executive on.
        adaptation: A speaker adaptation file (``saytree enroll``) ``:listen`` decodes with.
        save_adaptation: Where what ``:listen`` learnt of the speaker is saved on leaving, or on
            a new scene (which starts the learning afresh) when it learnt anything.
    """

    scene: str = "home"
    robot: str = "humanoid"
    record: Path | None = None
    joint_rate: float | None = None  # [Hz]
    history: Path | None = None
    realtime: bool = True
    rate_scale: float = 1.0  # [sim s / wall s]
    timeout: float = DEFAULT_TIMEOUT  # [sim s]
    views: LiveViews | None = None  # Groot2 / Foxglove servers the executive is shown on
    adaptation: str | None = None
    save_adaptation: str | None = None


@dataclass(frozen=True, kw_only=True)
class RobotView:
    """What the toolbar shows, captured by the ticker between two ticks.

    Attributes:
        sim_time: [s].
        x: Base position [m].
        y: Base position [m].
        yaw: Base heading [rad].
        speed: Forward speed [m/s].
        turn_rate: Yaw rate [rad/s].
        hands: (side, id of the object held or ``None``) for each gripper.
        command: ``cmd-N status step k/n`` of the running command, if any.
        queue: Commands waiting.
        recording: The file being recorded, if any.
        halted: Why ticking stopped after an internal error, if it did.
    """

    sim_time: float = 0.0
    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0
    speed: float = 0.0
    turn_rate: float = 0.0
    hands: tuple[tuple[str, str | None], ...] = ()
    command: str | None = None
    queue: int = 0
    recording: str | None = None
    halted: str | None = None


def capture_view(ex: Executive, halted: str | None = None) -> RobotView:
    """Capture the toolbar's view of an executive (call between ticks)."""
    base = ex.robot.base_state()
    hands = tuple((side, ex.robot.gripper(side).holding) for side in SIDES)
    current = ex.current
    command = None
    if current is not None:
        command = f"{current.id} {current.status}"
        if current.step is not None and current.steps:
            command += f" step {current.step + 1}/{len(current.steps)}"
    return RobotView(
        sim_time=ex.clock.now(),
        x=base.x,
        y=base.y,
        yaw=base.yaw,
        speed=base.v,
        turn_rate=base.w,
        hands=hands,
        command=command,
        queue=len(ex.queue),
        recording=str(ex.recorder.path) if ex.recorder is not None else None,
        halted=halted,
    )


def format_toolbar(view: RobotView) -> str:
    """One line: base pose and speed, hands, the running command, the queue."""
    yaw = math.degrees(math.remainder(view.yaw, math.tau))
    hands = "  ".join(f"{side}: {held or '-'}" for side, held in view.hands)
    parts = [
        f"t {view.sim_time:.1f} s",
        f"base ({view.x:.2f}, {view.y:.2f}) {yaw:.0f}° {view.speed:.2f} m/s"
        + (f" {math.degrees(view.turn_rate):+.0f}°/s" if abs(view.turn_rate) >= TURNING else ""),
        hands,
        view.command or "idle",
        f"queue {view.queue}",
    ]
    if view.recording:
        parts.append(f"REC {Path(view.recording).name}")
    if view.halted:
        parts.append("HALTED")
    return " │ ".join(parts)


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


# -- the ticker ------------------------------------------------------------------------------------


@dataclass
class _Waiter:
    predicate: Callable[[Executive], bool]
    deadline: float  # [sim s]
    future: Future[bool]


class Ticker:
    """Owns an executive and ticks it on a background thread; everything else is a call.

    Args:
        ex: The executive (from now on touched only through :meth:`call`).
        realtime: Pace ticks to the wall clock.
        rate_scale: Sim seconds per wall second when pacing.
        on_error: Told about an exception raised by a tick (ticking then stops).
    """

    def __init__(
        self,
        ex: Executive,
        *,
        realtime: bool,
        rate_scale: float,
        on_error: Callable[[str], None],
    ) -> None:
        self._ex = ex
        self.realtime = realtime
        self.rate_scale = rate_scale
        self._on_error = on_error
        self._calls: queue.Queue[Callable[[], None] | None] = queue.Queue()
        self._waiters: list[_Waiter] = []
        self._closing = False
        self._halted: str | None = None
        self._pacer = Pacer(ex.clock, rate_scale=rate_scale)
        self._last_view = 0.0
        self.view = capture_view(ex)
        self._thread = threading.Thread(target=self._run, name="saytree-ticker", daemon=True)

    def start(self) -> None:
        """Start ticking."""
        self._thread.start()

    @property
    def halted(self) -> str | None:
        """Why ticking stopped after an internal error, or ``None``."""
        return self._halted

    def call(self, fn: Callable[[Executive], T]) -> T:
        """Run ``fn(executive)`` between two ticks and return what it returns (or raise what it raises).

        Raises:
            UsageError: The ticker has been closed.
        """
        if threading.current_thread() is self._thread:
            return fn(self._ex)
        if self._closing or not self._thread.is_alive():
            raise UsageError("the executive is not running any more")
        future: Future[T] = Future()

        def job() -> None:
            if not future.set_running_or_notify_cancel():
                return
            try:
                future.set_result(fn(self._ex))
            except BaseException as exc:  # handed to the caller's thread
                future.set_exception(exc)

        self._calls.put(job)
        return self._result(future)

    def wait_until(self, predicate: Callable[[Executive], bool], timeout: float) -> bool:
        """Block until ``predicate(executive)`` holds after a tick, or ``timeout`` sim seconds pass.

        Returns:
            Whether the predicate held.
        """
        future: Future[bool] = Future()

        def add(ex: Executive) -> None:
            if predicate(ex):
                future.set_result(True)
            else:
                self._waiters.append(_Waiter(predicate, ex.clock.now() + timeout, future))

        self.call(add)
        return self._result(future)

    def _result(self, future: Future[T]) -> T:
        """Wait for a call's result, giving up if the thread that would set it has died."""
        while True:
            try:
                return future.result(timeout=0.5)
            except TimeoutError:
                if not self._thread.is_alive():
                    raise UsageError("the executive is not running any more") from None

    def replace(self, ex: Executive) -> Executive:
        """Swap in another executive (call from :meth:`call`); returns the old one."""
        old, self._ex = self._ex, ex
        for waiter in self._waiters:
            waiter.future.set_result(False)
        self._waiters.clear()
        self._halted = None
        self._rebase()
        self._publish(force=True)
        return old

    def close(self) -> Executive | None:
        """Stop ticking and join the thread (the executive stays open).

        Returns:
            The executive, now free to be used from this thread; ``None`` if the thread did
            not stop in time (it then still owns the executive).
        """
        self._closing = True
        self._calls.put(None)
        if self._thread.is_alive() and threading.current_thread() is not self._thread:
            self._thread.join(timeout=10.0)
        return None if self._thread.is_alive() else self._ex

    # ------------------------------------------------------------------ the thread

    def _run(self) -> None:
        try:
            self._loop()
        except BaseException as exc:  # the loop itself broke: say so; calls then fail, not hang
            self._halted = f"{type(exc).__name__}: {_one_line(str(exc))}"
            with contextlib.suppress(Exception):
                self._on_error(f"error: the ticker stopped: {self._halted}")
            return
        # Calls queued behind the closing sentinel still get their answer.
        while True:
            try:
                item = self._calls.get_nowait()
            except queue.Empty:
                return
            if item is not None:
                item()

    def _loop(self) -> None:
        self._rebase()
        while not self._closing:
            self._drain()
            if self._closing:
                break
            ex = self._ex
            if self._halted is not None or (not self.realtime and ex.idle):
                # Nothing to tick: no sim time passes, so waiters are settled now.
                self._settle_waiters(final=True)
                self._publish(force=True)
                self._drain(block=True)
                self._rebase()
                continue
            try:
                ex.tick()
            except Exception as exc:  # a bug below us: keep the prompt, stop the tree
                self._halted = f"{type(exc).__name__}: {_one_line(str(exc))}"
                self._on_error(
                    f"error: tick {ex.tick_count} raised {self._halted}; ticking stopped "
                    "(:scene to start over)"
                )
                continue
            self._settle_waiters(final=False)
            self._publish()
            if self.realtime:
                self._pace()

    def _drain(self, *, block: bool = False) -> None:
        """Run the queued calls (waiting for one first when ``block``)."""
        if block:
            self._run_call(self._calls.get())
        while not self._closing:
            try:
                item = self._calls.get_nowait()
            except queue.Empty:
                return
            self._run_call(item)

    def _run_call(self, item: Callable[[], None] | None) -> None:
        if item is None:
            self._closing = True
            return
        item()
        self._settle_waiters(final=False)
        self._publish(force=True)

    def _pace(self) -> None:
        """Wait until the wall clock catches up with the sim clock, running calls meanwhile."""
        self._pacer.wait(self._call_within, stop=lambda: self._closing)

    def _call_within(self, seconds: float) -> None:
        try:
            item = self._calls.get(timeout=seconds)
        except queue.Empty:
            return
        self._run_call(item)

    def _rebase(self) -> None:
        self._pacer = Pacer(self._ex.clock, rate_scale=self.rate_scale)

    def _settle_waiters(self, *, final: bool) -> None:
        if not self._waiters:
            return
        now = self._ex.clock.now()
        keep = []
        for waiter in self._waiters:
            try:
                held = waiter.predicate(self._ex)
            except Exception as exc:  # the waiting thread gets it
                waiter.future.set_exception(exc)
                continue
            if held or final or now >= waiter.deadline:
                waiter.future.set_result(held)
            else:
                keep.append(waiter)
        self._waiters = keep

    def _publish(self, *, force: bool = False) -> None:
        wall = time.monotonic()
        if force or wall - self._last_view >= VIEW_PERIOD:
            self._last_view = wall
            self.view = capture_view(self._ex, self._halted)


# -- recording at run time ---------------------------------------------------------------------------


def start_recording(ex: Executive, path: str | Path) -> Recorder:
    """Start recording a running executive to ``path`` (call between ticks).

    The next tick writes the tree and the objects as they are, so the file stands on its own.

    Raises:
        UsageError: The executive records already.
        RecordingError: The file cannot be created.
    """
    return ex.start_recording(path)


def stop_recording(ex: Executive) -> Recorder | None:
    """Stop and close the executive's recording (call between ticks); returns it, if there was one."""
    return ex.stop_recording()


# -- files -------------------------------------------------------------------------------------------


def load_detections(path: str | Path) -> list[dict[str, Any]]:
    """Read a vision file: ``{detections: [...]}`` or a bare list, as YAML or JSON.

    The entries themselves are validated by :meth:`Executive.set_vision`.

    Raises:
        InputFileError: The file cannot be read, does not parse, or has the wrong shape.
    """
    return read_detections_file(path, InputFileError)


def scene_vocabulary(scene: Scene) -> list[tuple[str, str]]:
    """The phrases tab completion offers for a scene, each with its kind (place, object, person)."""
    out: dict[str, str] = {}
    for place in scene.places.values():
        for name in place.names:
            out.setdefault(name, place.kind)
    for obj in scene.objects.values():
        for name in obj.names:
            out.setdefault(name, "object")
            for word in [obj.color, *obj.attributes]:
                if word:
                    out.setdefault(f"{word} {name}", "object")
    for person in scene.all_people():
        for name in person.names:
            out.setdefault(name, "person")
    return sorted(out.items())


# -- completion ----------------------------------------------------------------------------------------


class ReplCompleter(Completer):
    """Completes verb phrases, the live scene's names, colon commands and their arguments.

    Args:
        vocabulary: Returns the scene phrases (and kinds) to offer; read on every completion, so
            a new scene (``:scene``) is picked up at once.
    """

    def __init__(self, vocabulary: Callable[[], Sequence[tuple[str, str]]]) -> None:
        self._vocabulary = vocabulary
        self._paths = PathCompleter(expanduser=True)

    def get_completions(self, document: Document, complete_event: CompleteEvent) -> Iterable[Completion]:
        text = document.text_before_cursor
        stripped = text.lstrip()
        if stripped.startswith(":"):
            yield from self._colon(stripped, complete_event)
            return
        phrases = [(verb, "verb") for verb in VERBS]
        vocabulary = list(self._vocabulary())
        if not stripped.strip() or text[-1:].isspace():
            # Nothing typed for this word: verbs at the start of a clause, names after.
            words = stripped.lower().split()
            clause_start = not words or words[-1] in _CLAUSE_STARTS
            names = _fitting(vocabulary, stripped)
            pool = phrases + [(c, "command") for c in COLON_COMMANDS] if clause_start else names
            for phrase, meta in pool:
                yield Completion(phrase, start_position=0, display_meta=meta)
            return
        seen: set[str] = set()
        for prefix in _word_suffixes(text, max_words=3):
            low = prefix.lower()
            before = text[: len(text) - len(prefix)].lower().split()
            names = _fitting(vocabulary, " ".join(before))
            pool = phrases + names if not before or before[-1] in _CLAUSE_STARTS else names
            for phrase, meta in pool:
                if phrase not in seen and phrase.startswith(low) and phrase != low:
                    seen.add(phrase)
                    yield Completion(phrase, start_position=-len(prefix), display_meta=meta)

    def _colon(self, text: str, event: CompleteEvent) -> Iterator[Completion]:
        name, _, rest = text.partition(" ")
        if not _:
            for command, meta in COLON_COMMANDS.items():
                if command.startswith(name) and command != name:
                    yield Completion(command, start_position=-len(name), display_meta=meta.split(" — ")[0])
            return
        name = _ALIASES.get(name, name)
        args = rest.split(" ")
        if name == ":dump" and len(args) == 1:
            yield from _choices(args[0], FORMATS)
            return
        if name in (":record", ":vision") and len(args) == 1:
            yield from _choices(args[0], ("off",))
        if name == ":scene" and len(args) == 1:
            yield from _choices(args[0], BUILTIN_SCENES)
        if name in (":dump", ":record", ":vision", ":scene"):
            yield from self._paths.get_completions(Document(args[-1]), event)


_GOAL_WORDS = frozenset(["to", "on", "onto", "in", "into", "inside", "at", "near", "towards", "toward",
                         "under", "behind", "beside", "from"])  # fmt: skip
_PLACE_KINDS = ("place", "room", "furniture", "area")


def fitting_kinds(before: str) -> tuple[str, ...] | None:
    """The kinds of entity the noun phrase being typed may name, by the verb of its clause.

    The clause's verb evokes a frame (``data/frames.yaml``), whose ``roles`` say what its theme
    (the first noun phrase) and its goal (after a preposition) refer to: "go to the" a place or a
    person, "pick up the" an object, "put the cup on the" furniture or a room. ``None`` when the
    clause has no verb with roles (offer every name).
    """
    words = before.lower().replace(",", " , ").split()
    start = max((i + 1 for i, w in enumerate(words) if w in _CLAUSE_STARTS), default=0)
    clause = [w for w in words[start:] if w != "please"]
    for n in range(min(4, len(clause)), 0, -1):
        sense = lexicon.VERBS.get(" ".join(clause[:n]))
        if sense is None:
            continue
        spec = lexicon.SENSES[sense]
        roles = spec.get("roles") or lexicon.ROLES.get(str(spec["frame"]))
        if not roles:
            return None
        goal = "goal" in roles and any(w in _GOAL_WORDS for w in clause[n:])
        return tuple(roles.get("goal" if goal else "theme", ()))
    return None


def _fitting(vocabulary: Sequence[tuple[str, str]], before: str) -> list[tuple[str, str]]:
    """The scene's names whose kind fits the clause being typed (all of them when any may)."""
    kinds = fitting_kinds(before)
    if kinds is None:
        return list(vocabulary)
    places = "place" in kinds
    return [(n, k) for n, k in vocabulary if k in kinds or (places and k not in ("object", "person"))]


def _choices(word: str, options: Iterable[str]) -> Iterator[Completion]:
    for option in options:
        if option.startswith(word) and option != word:
            yield Completion(option, start_position=-len(word))


def _word_suffixes(text: str, *, max_words: int) -> list[str]:
    """The last 1..``max_words`` words of ``text``, longest first (as typed, spaces kept)."""
    starts = [i for i in range(len(text)) if not text[i].isspace() and (i == 0 or text[i - 1].isspace())]
    return [text[i:] for i in starts[-max_words:]]


# -- the REPL --------------------------------------------------------------------------------------------


def _terminal_input() -> Input | None:
    """Open the terminal for the prompt, kept in raw mode while lines are printed above it.

    ``patch_stdout`` prints through ``run_in_terminal``, which puts the terminal back in cooked
    mode for the length of the write so that the code it runs could read a line. Nothing printed
    here reads, and a key pressed during the write would meet the terminal's line discipline
    instead of the prompt: Ctrl-D is swallowed as end of file, Ctrl-C becomes SIGINT (which
    discards the keys typed ahead), and what is typed is echoed into the output. A status line
    can arrive at any moment, so a key pressed while one prints is no corner case.

    Returns:
        The input, or ``None`` (prompt_toolkit's default) where the console is not a POSIX
        terminal.
    """
    if sys.platform == "win32":
        return None
    from prompt_toolkit.input.vt100 import Vt100Input

    class RawWhilePrinting(Vt100Input):
        def cooked_mode(self) -> contextlib.AbstractContextManager[None]:
            return contextlib.nullcontext()

    return RawWhilePrinting(sys.stdin)


class ReplSpeaker:
    """Speech printed through the REPL's output, like its status lines."""

    def __init__(self, emit: Callable[[str], None]) -> None:
        self._emit = emit

    def say(self, text: str, to: str | None = None) -> None:
        """Print ``robot: text`` (``robot → alice: text`` when addressed)."""
        self._emit(f"  robot → {to}: {text}" if to else f"  robot: {text}")


class Repl:
    """The REPL: an executive, its ticker, and what every typed line does.

    Args:
        options: How to run.
        out: Where to print (default: ``sys.stdout`` at the time of printing, which is
            prompt_toolkit's proxy while the prompt is up).

    Raises:
        SaytreeError: The scene, robot or recording cannot be set up.
    """

    def __init__(self, options: ReplOptions, out: TextIO | None = None) -> None:
        if not (math.isfinite(options.rate_scale) and options.rate_scale > 0.0):
            raise UsageError(f"--rate-scale must be a positive number, got {options.rate_scale}")
        if not (math.isfinite(options.timeout) and options.timeout > 0.0):
            raise UsageError(f"--timeout must be a positive number of seconds, got {options.timeout}")
        rate = options.joint_rate  # checked now: without --record, a :record much later first uses it
        if rate is not None and not (math.isfinite(rate) and rate > 0.0):
            raise UsageError(f"--joint-rate must be > 0 Hz, got {rate}")
        self.options = options
        self._out = out
        self._print_lock = threading.Lock()
        self._awaiting_answer = False
        self._piped = False
        ex = self._make_executive(Scene.resolve(options.scene), record=options.record)
        self.vocabulary = scene_vocabulary(ex.scene)
        self.ticker = Ticker(ex, realtime=options.realtime, rate_scale=options.rate_scale, on_error=self.emit)
        self._closed = False
        self._learnt_saved = False  # --save-adaptation written for an earlier scene

    # ------------------------------------------------------------------ output

    def emit(self, text: str, *, raw: bool = False) -> None:
        """Print a block of text as one write (lines from both threads never interleave).

        Args:
            text: The text; a newline is added.
            raw: Keep terminal escape sequences (tree renderings colour their statuses);
                otherwise control characters, which could come from what was typed, are shown
                as ``?``.
        """
        if not raw:
            text = _CONTROL.sub("?", text)
        with self._print_lock:
            stream = self._out or sys.stdout
            stream.write(text.rstrip("\n") + "\n")
            stream.flush()

    def _on_status(self, ex: Executive, handle: CommandHandle, status: str, message: str) -> None:
        if message.startswith("said: "):
            return  # the speaker line ("robot: ...") has shown it already
        self.emit(f"[{ex.clock.now():7.2f} s] {handle.id} {status:<11} {message}")

    def _make_executive(self, scene: Scene, *, record: Path | None = None) -> Executive:
        ex = Executive(
            scene=scene,
            robot=self.options.robot,
            record=record,
            speaker=ReplSpeaker(self.emit),
            joint_rate=self.options.joint_rate,  # also what a later :record keeps
        )
        if self.options.adaptation is not None:
            from executive.voice.recognizer import RecogniserConfig

            ex.voice_config = RecogniserConfig(adaptation=self.options.adaptation)
        if self.options.views is not None:
            self.options.views.attach(ex)  # the first executive starts them; a new scene moves them
        ex.on_status(lambda handle, status, message: self._on_status(ex, handle, status, message))
        return ex

    # ------------------------------------------------------------------ running

    def run(self, stdin: TextIO | None = None) -> int:
        """Run until ``:quit`` or end of input; at a terminal with a prompt, else line by line.

        Returns:
            The exit code: 0, or 130 when piped input was interrupted (Ctrl-C, SIGINT).
        """
        stream = stdin or sys.stdin
        interactive = stdin is None and self._out is None and sys.stdin.isatty() and sys.stdout.isatty()
        try:
            if interactive:
                self._run_prompt()
                return 0
            return self._run_lines(stream)
        finally:
            self.close()

    def _run_prompt(self) -> None:
        # One prompt application runs for the whole session: Enter hands the line to
        # _accept and the prompt stays up. Everything printed meanwhile (status lines from
        # the ticker, what a colon command shows) goes through patch_stdout, which draws it
        # above the live prompt; there is no moment between two prompts for a line to land in.
        keys = KeyBindings()

        @keys.add("c-c")
        @keys.add(Keys.SIGINT)
        def _stop(event: KeyPressEvent) -> None:
            event.current_buffer.reset()
            self.interrupt()

        session: PromptSession[str] = PromptSession(
            input=_terminal_input(),
            history=self._history(),
            completer=ReplCompleter(lambda: self.vocabulary),
            complete_while_typing=False,
            auto_suggest=AutoSuggestFromHistory(),
            bottom_toolbar=lambda: format_toolbar(self.ticker.view),
            refresh_interval=0.2,
            key_bindings=keys,
        )
        session.default_buffer.accept_handler = self._accept
        with patch_stdout(raw=True):
            self.ticker.start()
            self.emit(self._banner())
            with contextlib.suppress(EOFError):  # Ctrl-D on an empty line
                session.prompt(self._prompt)
            self.shutdown()

    def _prompt(self) -> str:
        return ANSWER_PROMPT if self._awaiting_answer else PROMPT

    def _accept(self, buffer: Buffer) -> bool:
        """Enter: echo the line above the prompt and act on it; the prompt stays up."""
        text = buffer.text
        self.emit(f"{self._prompt()}{text}")
        if not self.handle_line(text):
            get_app().exit()
        return False  # clear the line (it goes into the history)

    def _run_lines(self, stream: TextIO) -> int:
        self._piped = True
        self.ticker.start()
        code = 0
        try:
            for line in stream:
                text = line.strip()
                if not text:
                    continue
                self.emit(f"{ANSWER_PROMPT if self._awaiting_answer else '> '}{text}")
                if not self.handle_line(text):
                    break
        except KeyboardInterrupt:
            self.emit("interrupted: stopping the robot")
            code = 130
        self.shutdown()
        return code

    def _history(self) -> History:
        path = self.options.history or default_history_path()
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.touch(exist_ok=True)
        except OSError as exc:
            self.emit(
                f"history: cannot use {path}: {exc.strerror or exc}; this session's history is not kept"
            )
            return InMemoryHistory()
        return FileHistory(str(path))

    def _banner(self) -> str:
        pace = f"real time ×{self.options.rate_scale:g}" if self.options.realtime else "as fast as possible"
        scene = self.ticker.call(lambda ex: ex.scene.name)
        return (
            f"saytree repl · scene {scene} · robot {self.options.robot} · {pace}\n"
            "Say what to do (go to the kitchen); :help lists more. Ctrl-C stops the robot, Ctrl-D leaves."
        )

    # ------------------------------------------------------------------ lines

    def handle_line(self, text: str) -> bool:
        """Act on one line; returns ``False`` when the REPL should end."""
        text = text.strip()
        if not text:
            return True
        try:
            if text.startswith(":"):
                return self._colon(text)
            self.submit(text)
        except SaytreeError as exc:
            self.emit(f"error: {_one_line(str(exc))}")
        except Exception as exc:  # never a traceback at the prompt
            self.emit(f"error: {text.split()[0]}: {type(exc).__name__}: {_one_line(str(exc))}")
        return True

    def submit(self, text: str) -> CommandHandle | None:
        """Submit a command (status lines follow); in piped mode, wait for it to end.

        Returns:
            The command's handle, or ``None`` when the executive is halted.
        """
        if self.ticker.halted:
            self.emit(f"error: the executive is halted ({self.ticker.halted}); :scene to start over")
            return None
        handle = self.ticker.call(lambda ex: ex.submit(text, source="repl"))
        self._awaiting_answer = handle.status == "clarify"
        if self._awaiting_answer:
            self.emit(self.ticker.call(lambda ex: _candidates(ex, handle)))
        if self._piped:
            self._wait_for(handle)
        return handle

    def _wait_for(self, handle: CommandHandle) -> None:
        if not self.ticker.wait_until(lambda ex: handle.done, self.options.timeout):
            self.emit(
                f"{handle.id} still {handle.status} after {self.options.timeout:g} s of sim time; reading on"
            )

    def interrupt(self) -> None:
        """Ctrl-C: stop the robot now (the next tick brakes).

        The acknowledgement is printed between the two ticks, before the one that brakes: a
        stop can take effect within a tick, and the prompt's thread may well run again only
        after the ticker has reported the command stopped.
        """

        def stop(ex: Executive) -> None:
            busy = not ex.idle
            ex.request_stop()
            self.emit("^C stop requested" if busy else "^C nothing is running (Ctrl-D or :quit to leave)")

        try:
            self.ticker.call(stop)
        except SaytreeError as exc:
            self.emit(f"error: {_one_line(str(exc))}")
            return
        self._awaiting_answer = False

    def shutdown(self) -> None:
        """Bring the robot to rest, stop ticking and close the recording."""
        if self._closed:
            return
        if self.ticker.halted is None and self.ticker.call(lambda ex: not ex.idle):
            self.emit("stopping the robot before leaving")
            self.ticker.call(lambda ex: ex.request_stop())
            self.ticker.wait_until(lambda ex: ex.idle, QUIT_BRAKE_TIMEOUT)
        self.close()

    def close(self) -> None:
        """Stop ticking and close the executive (flushes the recording); idempotent."""
        if self._closed:
            return
        self._closed = True
        if self.options.views is not None:
            self.options.views.close()
        ex = self.ticker.close()
        if ex is None:
            self.emit("error: the executive did not stop ticking; the recording may lack its last chunk")
            return
        path = ex.recorder.path if ex.recorder is not None else None
        self._save_learnt(ex)
        ex.close()
        if path is not None:
            self.emit(f"recording saved: {path}")

    def _save_learnt(self, ex: Executive, *, leaving: bool = True) -> None:
        """Save what ``:listen`` learnt of the speaker (``--save-adaptation``), if it learnt anything.

        On leaving, say so when nothing was learnt in this session at all.
        """
        if self.options.save_adaptation is None:
            return
        from executive.voice.adapt import AdaptationError
        from executive.voice.commands import save_learnt

        learnt = ex.voice is not None and ex.voice.learner is not None and ex.voice.learner.adaptations > 0
        if not learnt and (not leaving or self._learnt_saved):
            return  # keep what an earlier scene saved
        try:
            self.emit(save_learnt(ex.voice, self.options.save_adaptation))
            self._learnt_saved = self._learnt_saved or learnt
        except AdaptationError as exc:
            self.emit(f"error: {exc}")

    # ------------------------------------------------------------------ colon commands

    def _colon(self, text: str) -> bool:
        try:
            words = shlex.split(text)  # quotes keep a file name with spaces together
        except ValueError as exc:
            raise UsageError(f"{text.split()[0]}: {exc}") from None
        name = _ALIASES.get(words[0].lower(), words[0].lower())
        args = words[1:]
        if name == ":quit":
            return False
        handlers: dict[str, Callable[[list[str]], None]] = {
            ":help": self._help,
            ":tree": self._tree,
            ":world": self._world,
            ":status": self._status,
            ":dump": self._dump,
            ":record": self._record,
            ":vision": self._vision,
            ":scene": self._scene,
            ":listen": self._listen,
        }
        handler = handlers.get(name)
        if handler is None:
            close = difflib.get_close_matches(name, list(COLON_COMMANDS), n=1)
            hint = f"did you mean {close[0]}? " if close else ""
            self.emit(f"unknown command {name!r}: {hint}:help lists the commands")
            return True
        handler(args)
        return True

    def _help(self, args: list[str]) -> None:
        width = max(len(c) for c in COLON_COMMANDS)
        lines = ["Say what the robot should do, e.g.:", *(f"  {e}" for e in _EXAMPLES), "Commands:"]
        lines += [f"  {command:<{width}}  {text}" for command, text in COLON_COMMANDS.items()]
        lines.append("Keys: Tab completes, Up/Down walk the history, Ctrl-C stops the robot, Ctrl-D leaves.")
        self.emit("\n".join(lines))

    def _tree(self, args: list[str]) -> None:
        if args:
            raise UsageError(":tree takes no arguments (:dump FORMAT for other renderings)")
        self.emit(str(self.ticker.call(lambda ex: render(ex.tree.root, "unicode"))), raw=True)

    def _world(self, args: list[str]) -> None:
        self.emit(self.ticker.call(format_world))

    def _status(self, args: list[str]) -> None:
        self.emit(self.ticker.call(lambda ex: format_status(ex, self.options)))

    def _dump(self, args: list[str]) -> None:
        if not args or len(args) > 2:
            raise UsageError(f"usage: :dump FORMAT [FILE] (FORMAT: {', '.join(FORMATS)})")
        fmt = args[0].lower()
        if fmt not in FORMATS:
            raise UsageError(f"unknown format {fmt!r} (choose from {', '.join(FORMATS)})")
        file = Path(args[1]).expanduser() if len(args) == 2 else None
        if fmt in ("svg", "png") and file is None:
            raise UsageError(f"{fmt} is an image: give a file, e.g. :dump {fmt} tree.{fmt}")
        if fmt in ("svg", "png"):
            # Take the snapshot between ticks; lay it out with Graphviz without holding the ticker.
            data = self.ticker.call(lambda ex: snapshot(ex.tree.root, ex.tick_count))
            content = render(data, fmt)
        else:
            content = self.ticker.call(lambda ex: render(ex.tree.root, fmt))
        if file is None:
            self.emit(str(content), raw=True)
            return
        try:
            if isinstance(content, bytes):
                file.write_bytes(content)
            else:
                file.write_text(content, encoding="utf-8")
        except OSError as exc:
            raise InputFileError(str(file), "", f"cannot write: {exc.strerror or exc}") from None
        self.emit(f"wrote {fmt} tree to {file}")

    def _record(self, args: list[str]) -> None:
        if len(args) != 1:
            current = self.ticker.call(lambda ex: ex.recorder.path if ex.recorder is not None else None)
            state = f"recording to {current}" if current is not None else "not recording"
            self.emit(f"{state} (usage: :record FILE.mcap | :record off)")
            return
        if args[0].lower() == "off":
            recorder = self.ticker.call(stop_recording)
            if recorder is None:
                self.emit("not recording")
            else:
                self.emit(f"recording saved: {recorder.path} ({recorder.messages_written} messages)")
            return
        path = Path(args[0]).expanduser()
        self.ticker.call(lambda ex: start_recording(ex, path))
        self.emit(f"recording to {path} (:record off to stop)")

    def _vision(self, args: list[str]) -> None:
        if len(args) != 1:
            raise UsageError("usage: :vision FILE (YAML or JSON detections) | :vision off")
        if args[0].lower() == "off":
            self.ticker.call(lambda ex: ex.set_vision([], source=":vision off"))
            self.emit("vision cleared")
            return
        file = Path(args[0]).expanduser()
        detections = load_detections(file)
        self.ticker.call(lambda ex: ex.set_vision(detections, source=str(file)))
        self.emit(f"vision: {len(detections)} detection{'s' if len(detections) != 1 else ''} from {file}")

    def _scene(self, args: list[str]) -> None:
        if len(args) != 1:
            raise UsageError(f"usage: :scene NAME | FILE (built-in: {', '.join(BUILTIN_SCENES)})")
        self._ensure_idle()
        scene = Scene.resolve(args[0])
        ex = self._make_executive(scene)

        def swap(current: Executive) -> Executive | None:
            if not (current.idle or self.ticker.halted):
                return None
            return self.ticker.replace(ex)

        old = self.ticker.call(swap)
        if old is None:
            ex.close()
            self._ensure_idle()
            return
        recording = old.recorder.path if old.recorder is not None else None
        self._save_learnt(old, leaving=False)
        old.close()
        self.vocabulary = scene_vocabulary(ex.scene)
        self._awaiting_answer = False
        self.emit(f"scene {ex.scene.name} from {scene.source}: {_scene_summary(ex.scene)}")
        if recording is not None:
            self.emit(f"recording saved: {recording} (:record FILE to record on the new scene)")

    def _listen(self, args: list[str]) -> None:
        """Hear one spoken command (a WAV file, or the microphone) and submit it like a typed one."""
        from executive.voice.audio import RATE, read_wav
        from executive.voice.recognizer import RecogniserUnavailableError

        if len(args) > 1:
            raise UsageError("usage: :listen [FILE.wav | SECONDS]")
        if self.ticker.halted:
            self.emit(f"error: the executive is halted ({self.ticker.halted}); :scene to start over")
            return
        try:
            if args and not re.fullmatch(r"\d+(\.\d+)?", args[0]):
                samples = read_wav(Path(args[0]).expanduser())
            else:
                from executive.voice.listen import record_utterance

                self.emit("listening…")
                samples = record_utterance(seconds=float(args[0]) if args else 5.0)
            ex = self.ticker.call(lambda ex: ex)
            learner = ex.voice.learner if ex.voice is not None else None
            adapted = learner.adaptations if learner is not None else 0
            handle = ex.submit_audio(samples, RATE, source="repl")  # decodes off the ticking thread
        except RecogniserUnavailableError as exc:
            raise UsageError(str(exc)) from None
        last = ex.voice.last if ex.voice is not None else None
        if last is not None:
            self.emit(last.hypothesis.describe())
        learner = ex.voice.learner if ex.voice is not None else None
        if learner is not None and learner.adaptations > adapted:
            self.emit(
                f"  (adapted to your voice, from the last {learner.enrollment.utterances} utterances acted on)"
            )
        self._awaiting_answer = handle.status == "clarify"
        if self._awaiting_answer:
            self.emit("  (answer yes or no)")
        if self._piped:
            self._wait_for(handle)

    def _ensure_idle(self) -> None:
        def busy(ex: Executive) -> str | None:
            if ex.idle or self.ticker.halted:  # a halted executive runs nothing any more
                return None
            handle = ex.current or next(iter(ex.queue), None)
            return f"{handle.id} is still {handle.status}" if handle is not None else "the robot is braking"

        running = self.ticker.call(busy)
        if running is not None:
            raise UsageError(f"{running}; say stop (or Ctrl-C) first")


_EXAMPLES = (
    "go to the kitchen",
    "pick up the red cup and put it on the table",
    "bring me the apple",
    "follow alice",
    "stop",
)


# -- reports --------------------------------------------------------------------------------------------


def _xy(values: Sequence[float]) -> str:
    return "(" + ", ".join(f"{v:.2f}" for v in values) + ")"


def format_world(ex: Executive) -> str:
    """Where everything is: the robot's pose and hands, every object, every person."""
    scene = ex.scene
    base = ex.robot.base_state()
    yaw = math.degrees(math.remainder(base.yaw, math.tau))
    room = scene.room_at(base.x, base.y) or "no room"
    hands = ", ".join(f"{side} hand: {ex.robot.gripper(side).holding or 'empty'}" for side in SIDES)
    lines = [
        f"robot    {_xy((base.x, base.y))} yaw {yaw:.0f}° in {room}, {base.v:.2f} m/s; {hands}",
        "objects",
    ]
    width = max((len(o.id) for o in scene.objects.values()), default=0)
    for obj in scene.objects.values():
        if obj.held_by in SIDES:
            where = f"in the {obj.held_by} hand"
        elif obj.held_by is not None:
            where = f"held by {obj.held_by}"
        elif obj.at is not None:
            where = f"{obj.relation} {obj.at}"
        else:
            where = f"on the floor of {scene.room_at(obj.position[0], obj.position[1]) or 'no room'}"
        lines.append(f"  {obj.id:<{width}}  {where:<24} {_xy(obj.position)}")
    lines.append("people")
    people = list(scene.all_people())
    width = max((len(p.id) for p in people), default=0)
    for person in people:
        room = scene.room_at(*person.position) or person.room or "no room"
        lines.append(f"  {person.id:<{width}}  {_xy(person.position)} in {room}")
    if scene.detections:
        seen = ", ".join(
            f"{d.label}{'=' + d.id if d.id else ''} ({d.confidence:.2f})" for d in scene.detections
        )
        lines.append(f"vision   {seen}")
    return "\n".join(lines)


def format_status(ex: Executive, options: ReplOptions) -> str:
    """The running command, the queue and the latest results."""
    pace = f"real time ×{options.rate_scale:g}" if options.realtime else "as fast as possible"
    record = f"recording to {ex.recorder.path}" if ex.recorder is not None else "not recording"
    lines = [f"sim time {ex.clock.now():.2f} s, tick {ex.tick_count}, {pace}, {record}"]
    current = ex.current
    if current is None:
        lines.append("running: nothing" + ("" if ex.idle else " (braking to rest)"))
    else:
        step = f" step {current.step + 1}/{len(current.steps)}" if current.step is not None else ""
        lines.append(f"running: {current.id} {current.text!r} {current.status}{step}: {current.message}")
    waiting = ex.queue
    lines.append("queue: " + (", ".join(f"{h.id} {h.text!r}" for h in waiting) if waiting else "empty"))
    finished = [h for h in ex.handles if h.done][-RECENT_RESULTS:]
    if finished:
        lines.append("last results:")
        lines += [f"  {h.id} {h.status:<11} {h.message}  ({h.text!r})" for h in finished]
    return "\n".join(lines)


def _candidates(ex: Executive, handle: CommandHandle) -> str:
    """The entities a clarifying question is about, described so the user can tell them apart."""
    candidates = handle.parse.candidates if handle.parse is not None else None
    if not candidates:
        return "  (answer in your own words)"
    lines = []
    for phrase, ids in candidates.items():
        lines.append(f"  {phrase!r} could be: " + "; ".join(_describe(ex.scene, i) for i in ids))
    return "\n".join(lines)


def _describe(scene: Scene, entity_id: str) -> str:
    kind = scene.kind_of(entity_id)
    if kind == "object":
        obj = scene.obj(entity_id)
        words = " ".join(w for w in (obj.color, *obj.attributes, obj.type) if w)
        if obj.held_by is not None:
            return f"{entity_id} ({words}, held by {obj.held_by})"
        return f"{entity_id} ({words} {obj.relation} {obj.at})" if obj.at else f"{entity_id} ({words})"
    if kind == "place":
        place = scene.place(entity_id)
        inside = f" in {place.room}" if place.room else ""
        return f"{entity_id} ({place.kind}{inside})"
    if kind == "person":
        person = scene.person(entity_id)
        return f"{entity_id} (in {scene.room_at(*person.position) or person.room or 'no room'})"
    return entity_id


def _scene_summary(scene: Scene) -> str:
    return f"{len(scene.places)} places, {len(scene.objects)} objects, {len(scene.people)} people"
