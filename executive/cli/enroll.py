"""``saytree enroll``: adapt the recogniser to one speaker (:mod:`executive.voice.adapt`)."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

from executive.cli.common import audio_device

if TYPE_CHECKING:
    from executive.voice.audio import Samples

_DESCRIPTION = (
    "Adapt the recogniser's acoustic model to one speaker, in the room the robot works in: read "
    "the scene's commands aloud (--device), or give recordings of them (--recordings), and the "
    "transform learnt from them is saved to OUT. Use it with --adaptation OUT in 'saytree listen', "
    "'saytree repl' and 'saytree parse --audio'. --say VOICE has the synthesiser read them instead "
    "(to try it out). Needs the extra voice (pip install 'saytree[voice]')."
)
DEFAULT_COUNT = 30


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``saytree enroll``."""
    p = sub.add_parser("enroll", help="adapt the recogniser to a speaker's voice", description=_DESCRIPTION)
    p.add_argument("out", metavar="OUT.json", help="where the adaptation is saved")
    p.add_argument(
        "--scene", default="home", help="built-in scene (home, office, flat) or a scene file whose commands are read (default: home)"
    )  # fmt: skip
    source = p.add_mutually_exclusive_group(required=True)
    source.add_argument(
        "--device",
        type=audio_device,
        default=None,
        help="read the prompts into this microphone (number or name)",
    )
    source.add_argument(
        "--recordings",
        metavar="FILE",
        default=None,
        help="a text file of lines 'WAV<TAB>words said' (WAV paths relative to the file)",
    )
    source.add_argument(
        "--say",
        metavar="VOICE",
        default=None,
        help="have the synthesiser read the prompts (en-us, en-us+f2, flite:slt)",
    )
    p.add_argument(
        "--count", type=int, default=DEFAULT_COUNT, help=f"prompts to read (default: {DEFAULT_COUNT})"
    )
    p.add_argument(
        "--seconds",
        type=float,
        default=8.0,
        help="--device: longest recording of one prompt [s] (default: 8)",
    )
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from executive.errors import UsageError
    from executive.voice.adapt import Enrollment, prompts
    from executive.voice.recognizer import Recogniser, RecogniserUnavailableError
    from primitives.world import Scene

    if args.count < 1:
        raise UsageError(f"--count must be at least 1, got {args.count}")
    out = Path(args.out)
    if not out.parent.is_dir():  # said now, not after the whole session
        raise UsageError(f"{args.out}: no folder {str(out.parent)!r} to save the adaptation in")
    scene = Scene.resolve(args.scene)
    try:
        recogniser = Recogniser(scene)
    except RecogniserUnavailableError as exc:
        raise UsageError(str(exc)) from None
    try:
        enrollment = Enrollment(recogniser)
        utterances = _utterances(args, prompts(scene, args.count))
        for n, (samples, words) in enumerate(utterances, start=1):
            frames = enrollment.add(samples, words)
            note = f"{frames / 100:.1f} s of speech" if frames else "did not align to its words; skipped"
            print(f"  {n:3d}  {words!r}: {note}", flush=True)
        adaptation = enrollment.estimate()
    finally:
        recogniser.close()
    try:
        adaptation.save(out)
    except OSError as exc:
        raise UsageError(f"{args.out}: cannot be written ({exc.strerror or exc})") from None
    print(
        f"learnt from {adaptation.utterances} utterances ({adaptation.frames / 100:.0f} s of speech): saved {args.out}; "
        f"use it with --adaptation {args.out}"
    )
    return 0


def _utterances(args: argparse.Namespace, prompts: list[str]) -> Iterator[tuple[Samples, str]]:
    """(samples, words) for each prompt: recorded, read from files, or synthesised."""
    from executive.errors import InputFileError
    from executive.voice.audio import read_wav, render
    from executive.voice.listen import open_microphone, record_utterance

    if args.recordings is not None:
        listing = Path(args.recordings)
        try:
            lines = listing.read_text(encoding="utf-8").splitlines()
        except OSError as exc:
            raise InputFileError(str(listing), "", f"cannot be read ({exc.strerror or exc})") from None
        except UnicodeDecodeError:
            raise InputFileError(str(listing), "", "not a text file of lines 'WAV<TAB>words said'") from None
        for number, line in enumerate(lines, start=1):
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            wav, tab, words = line.partition("\t")
            if not tab or not words.strip() or not wav.strip():
                raise InputFileError(str(listing), f"line {number}", "expected 'WAV<TAB>words said'")
            yield read_wav(listing.parent / wav.strip()), words.strip()
        return
    device: int | str | None = args.device
    if args.say is None:
        with open_microphone(device):  # no microphone: said before the first prompt
            pass
    for n, words in enumerate(prompts, start=1):
        if args.say is not None:
            yield render(words, voice=args.say), words
            continue
        print(f"[{n}/{len(prompts)}] say: {words}", flush=True, file=sys.stdout)
        yield record_utterance(seconds=args.seconds, device=device), words
