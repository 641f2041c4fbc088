"""The README's example outputs are what the commands print (timings masked).

Every fenced block with ``$ COMMAND`` lines is run: each command in a shell (the venv's
``saytree`` first on ``PATH``, in a fresh folder holding the repository's ``examples``), and the
lines shown under it must appear in its output in that order (the README may leave lines out; a
``…`` stands for the rest of a line, or, alone, for lines left out). Comments just above a block
say more:

- ``<!-- output of: CMD -->``: the block has no ``$`` lines; it is the output of ``CMD``.
- ``<!-- setup: CMD -->``: run ``CMD`` first, unchecked (e.g. the demo whose recording is replayed).
- ``<!-- unchecked: WHY -->``: not run here, and why (two machines, a kill -9, the user's files).

Times that depend on the machine are masked on both sides: the real-time factor and the wall
time of a run.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
MASKS = (
    (re.compile(r"simulated in \d+(\.\d+)? s"), "simulated in <wall> s"),
    (re.compile(r"\(\d+x real time"), "(<N>x real time"),
)
_NOTE = re.compile(r"<!--\s*(output of|setup|unchecked):\s*(.*?)\s*-->")


@dataclass
class Block:
    """One fenced block of the README and what to do with it."""

    line: int  # where it starts (1-based)
    commands: list[tuple[str, list[str]]] = field(default_factory=list)  # (command, lines shown)
    setup: list[str] = field(default_factory=list)
    unchecked: str | None = None


def blocks(text: str) -> list[Block]:
    """The README's blocks that show commands, with the notes above them."""
    found: list[Block] = []
    lines = text.splitlines()
    notes: list[tuple[str, str]] = []
    i = 0
    while i < len(lines):
        line = lines[i]
        note = _NOTE.search(line)
        if note:
            notes.append((note.group(1), note.group(2)))
        if line.startswith("```"):
            language = line[3:].strip()
            start = i + 1
            j = start
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            body = lines[start:j]
            block = Block(line=start)
            for kind, value in notes:
                if kind == "output of":
                    block.commands.append((value, list(body)))
                elif kind == "setup":
                    block.setup.append(value)
                else:
                    block.unchecked = value
            if language not in ("python", "yaml", "json", "json5") and not block.commands:
                for row in body:
                    if row.startswith("$ "):
                        block.commands.append((row[2:], []))
                    elif block.commands:
                        block.commands[-1][1].append(row)
            if block.commands and any("saytree" in c for c, _ in block.commands):
                found.append(block)
            notes = []
            i = j + 1
            continue
        if line.strip() and not note:
            notes = []
        i += 1
    return found


def _mask(line: str) -> str:
    for pattern, replacement in MASKS:
        line = pattern.sub(replacement, line)
    return line.rstrip()


def _pattern(shown: str) -> re.Pattern[str]:
    parts = [re.escape(part) for part in _mask(shown).split("…")]
    return re.compile(".*".join(parts) + ("" if parts[-1] else ".*"))


def missing_lines(shown: list[str], printed: str) -> list[str]:
    """The shown lines that do not appear, in order, in what was printed."""
    actual = [_mask(line) for line in printed.splitlines()]
    at = 0
    missing = []
    for line in shown:
        if not line.strip() or line.strip() == "…":
            continue
        pattern = _pattern(line)
        for k in range(at, len(actual)):
            if pattern.fullmatch(actual[k]):
                at = k + 1
                break
        else:
            missing.append(line)
    return missing


def _run(command: str, cwd: Path) -> str:
    bin_dir = Path(sys.executable).parent
    env = {**os.environ, "PATH": f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}", "COLUMNS": "100"}
    done = subprocess.run(
        ["bash", "-c", command], cwd=cwd, env=env, capture_output=True, text=True, timeout=600, check=False
    )
    return done.stdout + done.stderr


ALL = blocks(README.read_text(encoding="utf-8"))


def test_the_readme_has_checked_blocks() -> None:
    checked = [b for b in ALL if b.unchecked is None]
    assert len(checked) >= 8
    assert all(b.unchecked for b in ALL if b.unchecked is not None)  # a reason every time


@pytest.mark.parametrize(
    "block", [b for b in ALL if b.unchecked is None], ids=lambda b: f"README.md:{b.line}"
)
def test_readme_block_prints_what_it_shows(block: Block, tmp_path: Path) -> None:
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    for command in block.setup:
        _run(command, tmp_path)
    problems = []
    for command, shown in block.commands:
        printed = _run(command, tmp_path)
        missing = missing_lines(shown, printed)
        if missing:
            problems.append(
                f"$ {command}\n  not printed:\n    " + "\n    ".join(missing) + "\n  printed:\n" + printed
            )
    assert not problems, "\n".join(problems)


def test_matching_rules() -> None:
    printed = "a\n39.5 s of robot time simulated in 0.88 s (45x real time)\nb 12\nc\n"
    assert missing_lines(["39.5 s of robot time simulated in 1.23 s (32x real time)", "c"], printed) == []
    assert missing_lines(["b …", "…", "c"], printed) == []
    assert missing_lines(["c", "a"], printed) == ["a"]  # order matters
    assert missing_lines(["40.0 s of robot time simulated in 0.88 s (45x real time)"], printed)


def _yaml_blocks() -> list[str]:
    text = README.read_text(encoding="utf-8")
    return [part.split("```", 1)[0] for part in text.split("```yaml\n")[1:]]


def test_the_mission_shown_is_the_shipped_file() -> None:
    import yaml

    shown = next(b for b in _yaml_blocks() if b.startswith("# examples/missions/"))
    path = ROOT / shown.splitlines()[0].removeprefix("# ").strip()
    assert yaml.safe_load(shown) == yaml.safe_load(path.read_text(encoding="utf-8"))


def test_the_scene_excerpt_matches_the_built_in_home() -> None:
    import yaml

    shown = yaml.safe_load(next(b for b in _yaml_blocks() if b.startswith("name: home")))
    home = yaml.safe_load((ROOT / "primitives/scenes/home.yaml").read_text(encoding="utf-8"))
    assert shown["robot"] == home["robot"] and shown["operator"] == home["operator"]
    for key in ("places", "objects", "people"):
        by_id = {entry["id"]: entry for entry in home[key]}
        for entry in shown[key]:
            assert entry["id"] in by_id, (key, entry["id"])
            real = by_id[entry["id"]]
            assert {k: real.get(k) for k in entry} == entry, (key, entry["id"])
    detections = {d.get("id"): d for d in home.get("detections", [])}
    for entry in shown.get("detections", []):
        assert detections.get(entry.get("id")) == entry
