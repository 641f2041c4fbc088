"""``saytree replay FILE.mcap`` and ``saytree recover FILE.mcap``: read recordings, mend them.

``replay`` prints the timeline, one line per command, action status, safety event and utterance,
stamped with sim time. ``--at T`` then draws the tree from the last ``/tree/snapshot`` at or
before ``T`` (snapshots are recorded on the ticks where a status changed, so that is the tree as
it stood at ``T``). A recording whose writer was killed replays up to its last complete chunk,
with a warning on stderr.

``recover`` writes an indexed, closed copy of a recording (``run.mcap`` -> ``run.recovered.mcap``
by default) that stock MCAP readers and Foxglove read fast, and never overwrites its input.

Both skip damaged chunks and say so on stderr in one line, naming their byte offsets. Exit
codes: 0 when the file read cleanly (a killed writer's missing tail is not damage), 1 when
damaged chunks were skipped (everything else was still printed or copied), 2 when the file is
not a readable recording or an argument is wrong.
"""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from executive.defaults import EXIT_DAMAGED
from executive.display import render
from executive.errors import UsageError
from executive.recording import (
    RecordingDamage,
    RecordingError,
    describe_damage,
    is_complete,
    json_default,
    read_messages,
    recover,
    recovered_path,
)

TIMELINE_TOPICS = ("/language/command", "/language/action_status", "/safety/event", "/speech")


def _step_text(step: Any) -> str:
    """Write a status's step: an index as itself, a step dict as ``action key=value ...``."""
    if isinstance(step, Mapping):
        fields = " ".join(f"{key}={value}" for key, value in step.items() if key != "action")
        return f"{step.get('action', '?')} {fields}".strip()
    return str(step)


def timeline_line(topic: str, message: Mapping[str, Any], log_time: float) -> str:
    """Format one timeline message as a line: sim time, kind, who, what.

    Args:
        topic: One of :data:`TIMELINE_TOPICS`.
        message: The recorded message (missing fields are shown empty, not refused).
        log_time: Its sim time [s].

    Returns:
        e.g. ``"    12.340 s  status   cmd-3       succeeded  reached kitchen"``.
    """
    if topic == "/language/command":
        kind, who = "command", message.get("id", "")
        what = json.dumps(message.get("text", ""), ensure_ascii=False)
        if message.get("source"):
            what += f"  ({message['source']})"
    elif topic == "/language/action_status":
        kind, who = "status", message.get("id", "")
        what = str(message.get("status", ""))
        if message.get("message"):
            what += f"  {message['message']}"
        if message.get("step") is not None:
            what += f"  (step {_step_text(message['step'])})"
    elif topic == "/safety/event":
        kind, who = "safety", message.get("guard", "")
        what = f"{message.get('verdict', '')}  {message.get('message', '')}"
    else:
        kind, who = "speech", f"→ {message['to']}" if message.get("to") else "→ all"
        what = json.dumps(message.get("text", ""), ensure_ascii=False)
    return f"{log_time:10.3f} s  {kind:<7}  {who!s:<10}  {what}".rstrip()


def replay(path: Path, *, at: float | None = None, format: str = "unicode", plot: Path | None = None) -> int:
    """Print a recording's timeline (up to ``at``) and, with ``at``, the tree at that time.

    Args:
        path: The recording.
        at: Sim time [s] to draw the tree at, or ``None`` for the timeline only.
        format: A tree drawing (``unicode``, ``ascii``) or ``json`` for JSON lines throughout.
        plot: Also draw the run as a floor plan into this PNG.

    Returns:
        0, or :data:`EXIT_DAMAGED` when damaged chunks were skipped.

    Raises:
        RecordingError: The file is not a readable recording, or the snapshot cannot be drawn.
        UsageError: ``--at`` is negative, or no tree snapshot exists at or before it.
    """
    if at is not None and not (math.isfinite(at) and at >= 0.0):
        raise UsageError(f"--at must be a sim time ≥ 0 s, got {at}")
    as_json = format == "json"

    lines: list[str] = []
    damage: list[RecordingDamage] = []
    count = 0
    first_time, last_time = math.inf, -math.inf
    tree: tuple[float, Mapping[str, Any]] | None = None  # the latest snapshot at or before --at
    first_snapshot: float | None = None
    for topic, message, log_time in read_messages(path, on_damage=damage.append):
        count += 1
        first_time, last_time = min(first_time, log_time), max(last_time, log_time)
        if topic == "/tree/snapshot":
            first_snapshot = log_time if first_snapshot is None else min(first_snapshot, log_time)
            if at is not None and log_time <= at and (tree is None or log_time >= tree[0]):
                tree = (log_time, message)
        elif topic in TIMELINE_TOPICS and (at is None or log_time <= at):
            lines.append(
                _json_line(topic, message, log_time) if as_json else timeline_line(topic, message, log_time)
            )
    if not is_complete(path):
        print(
            f"saytree replay: {path} was not closed (its writer stopped early): "
            "replaying it up to its last complete chunk",
            file=sys.stderr,
        )
    if damage:
        print(f"saytree replay: {path}: {describe_damage(damage)}; replaying the rest", file=sys.stderr)
    if at is not None and tree is None:
        when = f"the first is at {first_snapshot:.3f} s" if first_snapshot is not None else "it has none"
        raise UsageError(f"{path}: no /tree/snapshot at or before {at:.3f} s ({when})")

    if not as_json:
        span = f", {first_time:.3f}–{last_time:.3f} s sim time" if count else ""
        print(f"{path}: {count} messages{span}")
    for line in lines:
        print(line)
    status = EXIT_DAMAGED if damage else 0
    if plot is not None:
        from executive.replay_plot import plot_run

        summary = plot_run(path, plot)
        note = f" (not in the recording: {'; '.join(summary.missing)})" if summary.missing else ""
        print(f"floor plan: {summary.out}{note}", file=sys.stderr if as_json else sys.stdout)
    if at is None or tree is None:
        return status
    snapshot_time, snapshot = tree
    if as_json:
        print(_json_line("/tree/snapshot", snapshot, snapshot_time))
        return status
    print(f"\ntree at {at:.3f} s (tick {snapshot.get('tick', '?')}, recorded at {snapshot_time:.3f} s):")
    try:
        drawing = render(snapshot, format)
    except UsageError as exc:
        raise RecordingError(path, f"/tree/snapshot at {snapshot_time:.3f} s: {exc}") from exc
    print(drawing if isinstance(drawing, str) else drawing.decode("utf-8"), end="")
    return status


def recover_file(source: Path, output: Path | None = None, *, force: bool = False) -> int:
    """Write an indexed copy of a recording (``output``, default next to it) and say what it holds.

    Returns:
        0, or :data:`EXIT_DAMAGED` when damaged chunks were skipped.

    Raises:
        RecordingError: The input is not a readable recording, or the output is the input,
            exists (without ``--force``) or cannot be written.
    """
    target = output if output is not None else recovered_path(source)
    recovery = recover(source, target, overwrite=force)
    if not recovery.was_complete:
        print(
            f"saytree recover: {source} was not closed (its writer stopped early): "
            "recovered up to its last complete chunk",
            file=sys.stderr,
        )
    if recovery.damage:
        print(f"saytree recover: {source}: {describe_damage(recovery.damage)}", file=sys.stderr)
    span = (
        f", {recovery.first_time:.3f}–{recovery.last_time:.3f} s sim time"
        if recovery.first_time is not None and recovery.last_time is not None
        else ""
    )
    chunks = "chunk" if recovery.chunks == 1 else "chunks"
    print(f"{source}: recovered {recovery.messages} messages in {recovery.chunks} {chunks}{span} -> {target}")
    return EXIT_DAMAGED if recovery.damage else 0


def _json_line(topic: str, message: Mapping[str, Any], log_time: float) -> str:
    """Write one message as a JSON line ``{"t", "topic", "message"}``."""
    return json.dumps(
        {"t": round(log_time, 9), "topic": topic, "message": message},
        ensure_ascii=False,
        default=json_default,
    )


__all__ = [
    "EXIT_DAMAGED",
    "TIMELINE_TOPICS",
    "recover_file",
    "replay",
    "timeline_line",
]
