"""``saytree parse``: show what commands mean, without running them.

With TEXT, the words form one command and the result is printed for a person (or as one JSON
object with ``--json``). Without TEXT, standard input is read one command per line, as one
conversation (so "put it on the table" after "pick up the red cup" works), and one JSON object
is written per line. The exit code is 0 whenever the input could be read, whatever the statuses;
a missing or bad scene, policy or vision file is one line on stderr and exit code 2.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from executive.errors import InputFileError
from executive.language import CommandParser, ParseResult
from executive.safety import SafetyPolicy
from primitives.errors import SceneError
from primitives.world import Scene
from primitives.yamlio import read_detections_file


def register(subparsers: Any) -> None:
    """Add the ``parse`` subcommand."""
    parser = subparsers.add_parser(
        "parse",
        help="show the steps commands mean (no robot)",
        description="Parse plain-English commands into steps. With no TEXT, read one command per "
        "line from stdin and write one JSON object per line.",
    )
    parser.add_argument("--scene", default="home", help="built-in scene name or scene file (default: home)")
    parser.add_argument(
        "--policy", metavar="FILE", default=None, help="safety policy file (default: built-in)"
    )
    parser.add_argument("--vision", metavar="FILE", default=None, help="detections file (YAML or JSON list)")
    parser.add_argument("--json", action="store_true", help="print JSON instead of text")
    parser.add_argument("text", nargs="*", metavar="TEXT", help="the command (words are joined)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``saytree parse``; return the exit code."""
    scene = Scene.resolve(args.scene)
    policy = SafetyPolicy.load(args.policy) if args.policy else None
    parser = CommandParser(scene, policy=policy)
    if args.vision:
        _load_vision(parser, args.vision)
    if args.text:
        result = parser.parse(" ".join(args.text))
        print(json.dumps(result.to_dict()) if args.json else _human(result))
        return 0
    for line in sys.stdin:
        command = line.strip()
        if not command:
            continue
        print(json.dumps(parser.parse(command).to_dict()), flush=True)
    return 0


def _human(result: ParseResult) -> str:
    return f"{result.text!r} -> {result.describe()}"


def _load_vision(parser: CommandParser, path: str) -> None:
    """Read a detections list (or a mapping with ``detections``) into the parser's scene.

    Raises:
        InputFileError: The file cannot be read, is not a list of detections, or one is invalid.
    """
    file = Path(path)
    data = read_detections_file(file, InputFileError)
    try:
        parser.set_vision(data)
    except SceneError as exc:
        raise InputFileError(str(file), exc.field, exc.problem) from None
