"""``saytree demo``: the lesson's demonstration, run for real on the built-in home.

Five commands and one unsafe one, each parsed, checked by the safety policy, compiled to a tree
and executed on the simulated robot; then a table of what happened, a recording and a dump of the
tree as it was when the robot put the cup down.
"""

from __future__ import annotations

import shutil
import time
from pathlib import Path
from typing import TextIO

from executive.btcpp_xml import to_btcpp_xml
from executive.display import render
from executive.live import LiveViews
from executive.pacing import Pacer
from executive.runtime import CommandHandle, Executive
from executive.speech import EspeakSpeaker, PrintSpeaker

DEMO_COMMANDS = (
    "Go to the kitchen",
    "Pick up the red cup",
    "Place the cup on the table",
    "Say hello to everyone",
    "Stop moving",
    "Grab the knife quickly",
)
# The lesson's vision context, with each detection associated with the scene entity it shows.
DEMO_VISION = [
    {"label": "cup", "confidence": 0.89, "box": [100, 200, 150, 250], "id": "red_cup"},
    {"label": "table", "confidence": 0.92, "box": [50, 300, 300, 400], "id": "kitchen_table"},
    {"label": "person", "confidence": 0.95, "box": [200, 100, 250, 200], "id": "operator"},
]


def run_demo(
    *,
    scene: str = "home",
    robot: str = "humanoid",
    out_dir: Path,
    record: Path | None,
    realtime: bool,
    stream: TextIO,
    speak: bool = False,
    views: LiveViews | None = None,
    voice: bool = False,
    joint_rate: float | None = None,
) -> int:
    """Run the demonstration; return 0 when every command ended as it should.

    ``joint_rate`` [Hz] thins the recording's joint states, base state and ``/tf`` (``None``: every tick).

    With ``voice``, each command is rendered to audio by espeak-ng and heard by the recogniser
    (``Executive.submit_audio``); a "Did you say …?" is answered, spoken too, yes or no.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    recording = record if record is not None else out_dir / "demo.mcap"
    speaker = EspeakSpeaker() if speak else PrintSpeaker(stream)
    ex = Executive(scene=scene, robot=robot, record=recording, speaker=speaker, joint_rate=joint_rate)
    if views is not None:
        views.attach(ex)
    ex.set_vision(DEMO_VISION)
    ex.on_status(
        lambda h, status, msg: print(f"  [{ex.clock.now():6.2f} s] {h.id} {status:<10} {msg}", file=stream)
    )
    dumped = False
    wall0 = time.monotonic()
    pacer = Pacer(ex.clock) if realtime else None
    handles = []
    for text in DEMO_COMMANDS:
        print(f"> {text}", file=stream)
        handle = _say(ex, text, stream) if voice else ex.submit(text, source="demo")
        handles.append(handle)
        while not handle.done and ex.clock.now() < handle.submitted_at + 180.0:
            ex.tick()
            if not dumped and _running_leaf(ex).startswith("Release"):
                _write_dumps(ex, out_dir)  # the tree as the robot lets go of the cup
                dumped = True
            if pacer is not None:
                pacer.wait()
        ex.run_until_idle(timeout=10.0)
    wall = time.monotonic() - wall0
    ex.close()
    print(file=stream)
    print(_table(handles), file=stream)
    cup = ex.scene.obj("red_cup")
    print(
        f"\nred_cup is now {cup.relation} {cup.at} at ({cup.position[0]:.2f}, {cup.position[1]:.2f}, {cup.position[2]:.2f})",
        file=stream,
    )
    sim = ex.clock.now()
    print(f"{sim:.1f} s of robot time simulated in {wall:.2f} s ({sim / wall:.0f}x real time)", file=stream)
    print(f"recording: {recording}  (open it in Foxglove, or: saytree replay {recording})", file=stream)
    for name in sorted(p.name for p in out_dir.glob("demo-tree.*")):
        print(f"tree dump: {out_dir / name}", file=stream)
    expected = ["succeeded", "succeeded", "succeeded", "succeeded", "stopped", "rejected"]
    return 0 if [h.status for h in handles] == expected else 1


# How the demo's speaker says a command: the first way, then slower and in another voice when the
# robot heard something else (as a person repeats themselves more clearly).
SPOKEN = (("en-us", 160), ("en-us", 130), ("en-us+f2", 140))


def _say(ex: Executive, text: str, stream: TextIO) -> CommandHandle:
    """Speak a command to the robot (espeak-ng audio through the recogniser).

    The speaker answers "Did you say …?" truthfully: yes when what was heard means the same as
    what was said, otherwise no, and says the command again.
    """
    from executive.language import CommandParser
    from executive.voice.audio import RATE, render

    def means(words: str) -> tuple[str, list[dict[str, object]]]:
        result = CommandParser(ex.scene.copy()).parse(words)
        return result.status, [step.to_dict() for step in result.steps]

    meant = means(text)
    handle: CommandHandle | None = None
    for voice, speed in SPOKEN:
        handle = ex.submit_audio(render(text, voice=voice, speed=speed), RATE, source="demo")
        for _ in range(3):
            last = ex.voice.last if ex.voice is not None else None
            if last is not None:
                print(
                    f"  {last.hypothesis.describe()}",
                    file=stream,
                )
            if handle.status != "clarify" or ex.voice is None or ex.voice.pending is None:
                return handle
            answer = "yes" if means(ex.voice.pending.text) == meant else "no"
            print(f"  robot: {handle.message}\n> {answer}", file=stream)
            handle = ex.submit_audio(render(answer), RATE, source="demo")
            if answer == "no" and handle.status != "clarify":
                break  # dropped: say it again
    assert handle is not None  # SPOKEN is not empty
    return handle


def _running_leaf(ex: Executive) -> str:
    tip = ex.tree.root.tip()
    return tip.name if tip is not None else ""


def _write_dumps(ex: Executive, out_dir: Path) -> None:
    root = ex.tree.root
    (out_dir / "demo-tree.txt").write_text(str(render(root, "unicode")) + "\n", encoding="utf-8")
    (out_dir / "demo-tree.xml").write_text(to_btcpp_xml(root), encoding="utf-8")
    if shutil.which("dot") is not None:
        svg = render(root, "svg")
        (out_dir / "demo-tree.svg").write_bytes(svg if isinstance(svg, bytes) else svg.encode())


def _table(handles: list[CommandHandle]) -> str:
    rows = [("command", "steps", "safety", "outcome")]
    for h in handles:
        steps = "; ".join(s.describe() for s in h.steps) or "-"
        rule = h.parse.rule if h.parse is not None else None
        safety = f"refused ({rule})" if h.status == "rejected" else "allowed"
        outcome = h.status
        if h.status in ("rejected", "failed", "unsupported", "clarify"):
            outcome += f": {h.message}"
        rows.append((h.text, steps, safety, outcome))
    widths = [max(len(r[c]) for r in rows) for c in range(3)]
    lines = [f"{r[0]:<{widths[0]}}  {r[1]:<{widths[1]}}  {r[2]:<{widths[2]}}  {r[3]}" for r in rows]
    lines.insert(1, "  ".join("-" * w for w in widths) + "  -------")
    return "\n".join(lines)
