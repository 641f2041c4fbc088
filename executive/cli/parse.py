"""``saytree parse``: show what commands mean, without running them.

With TEXT, the words form one command and the result is printed for a person (or as one JSON
object with ``--json``). Without TEXT, standard input is read one command per line, as one
conversation (so "put it on the table" after "pick up the red cup" works), and one JSON object
is written per line.

Exit codes: 0 when every command is ``ok`` (ready to run), 1 when one is not (``clarify``,
``rejected`` or ``unsupported``: the output says which and why), 2 for bad input (a missing or bad
scene, policy or vision file: one line on stderr naming the file and field).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from executive.language import CommandParser, ParseResult

EXIT_NOT_OK = 1  # a command is not ready to run: clarify, rejected or unsupported


def register(subparsers: Any) -> None:
    """Add the ``parse`` subcommand."""
    parser = subparsers.add_parser(
        "parse",
        help="show the steps commands mean (no robot)",
        description="Parse plain-English commands into steps. With no TEXT, read one command per "
        "line from stdin and write one JSON object per line.",
        epilog="exit codes: 0 every command is ok (ready to run); 1 one is clarify, rejected or "
        "unsupported; 2 bad input (scene, policy or vision file)",
    )
    parser.add_argument(
        "--scene", default="home", help="built-in scene (home, office, flat) or a scene file (default: home)"
    )
    parser.add_argument(
        "--policy", metavar="FILE", default=None, help="safety policy file (default: built-in)"
    )
    parser.add_argument("--vision", metavar="FILE", default=None, help="detections file (YAML or JSON list)")
    parser.add_argument("--json", action="store_true", help="print JSON instead of text")
    parser.add_argument(
        "--audio",
        metavar="FILE.wav",
        default=None,
        help="hear the command from a WAV file (16 kHz mono, or converted) instead of TEXT (needs .[voice])",
    )
    parser.add_argument(
        "--adaptation",
        metavar="FILE.json",
        default=None,
        help="with --audio: decode with the recogniser adapted to a speaker (saved by 'saytree enroll')",
    )
    parser.add_argument("text", nargs="*", metavar="TEXT", help="the command (words are joined)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run ``saytree parse``; return the exit code."""
    from executive.language import CommandParser
    from executive.safety import SafetyPolicy
    from primitives.world import Scene

    scene = Scene.resolve(args.scene)
    policy = SafetyPolicy.load(args.policy) if args.policy else None
    parser = CommandParser(scene, policy=policy)
    if args.vision:
        _load_vision(parser, args.vision)
    if args.audio:
        return _hear(parser, args)
    if args.text:
        result = parser.parse(" ".join(args.text))
        print(json.dumps(result.to_dict()) if args.json else _human(result))
        return 0 if result.ok else EXIT_NOT_OK
    code = 0
    for line in sys.stdin:
        command = line.strip()
        if not command:
            continue
        result = parser.parse(command)
        print(json.dumps(result.to_dict()), flush=True)
        if not result.ok:
            code = EXIT_NOT_OK
    return code


def _hear(parser: CommandParser, args: argparse.Namespace) -> int:
    """``--audio``: recognise the file, then parse what was heard (or ask "Did you say …?")."""
    from executive.errors import UsageError
    from executive.voice.commands import parse_audio
    from executive.voice.recognizer import RecogniserConfig, RecogniserUnavailableError

    if args.text:
        raise UsageError("give either TEXT or --audio FILE.wav, not both")
    try:
        config = RecogniserConfig(adaptation=args.adaptation)
        result, heard = parse_audio(args.audio, parser, config=config)
    except RecogniserUnavailableError as exc:
        raise UsageError(str(exc)) from None
    if args.json:
        print(json.dumps({**result.to_dict(), "heard": heard.to_dict()}))
    else:
        print(heard.describe())
        print(_human(result))
    return 0 if result.ok else EXIT_NOT_OK


def _human(result: ParseResult) -> str:
    return f"{result.text!r} -> {result.describe()}"


def _load_vision(parser: CommandParser, path: str) -> None:
    """Read a detections list (or a mapping with ``detections``) into the parser's scene.

    Raises:
        InputFileError: The file cannot be read, is not a list of detections, or one is invalid.
    """
    from executive.errors import InputFileError
    from primitives.errors import SceneError
    from primitives.yamlio import read_detections_file

    file = Path(path)
    data = read_detections_file(file, InputFileError)
    try:
        parser.set_vision(data)
    except SceneError as exc:
        raise InputFileError(str(file), exc.field, exc.problem) from None
