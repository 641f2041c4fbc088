"""``saytree listen``: run the robot on spoken commands from a microphone (:mod:`executive.voice.listen`)."""

from __future__ import annotations

import argparse

from executive.cli.common import add_adaptation, add_common, audio_device

_DESCRIPTION = (
    "Listen to a microphone and run what is said on the simulated robot. The recogniser is "
    "constrained to the scene's own commands; 'stop' or 'halt' brakes at once, even while another "
    "utterance is being decoded; a command not heard surely is asked back ('Did you say "
    "...?': answer yes or no). Needs the extra voice (pip install 'saytree[voice]') and a sound card."
)


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``saytree listen``."""
    p = sub.add_parser("listen", help="run spoken commands from a microphone", description=_DESCRIPTION)
    add_common(p)
    p.add_argument(
        "--device",
        type=audio_device,
        default=None,
        help="input device number or name (default: the system's)",
    )
    p.add_argument("--seconds", type=float, default=None, help="stop listening after this long [s]")
    add_adaptation(p)
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from executive.errors import UsageError
    from executive.voice.listen import listen
    from executive.voice.recognizer import RecogniserUnavailableError

    try:
        return listen(
            scene=args.scene,
            robot=args.robot,
            record=args.record,
            device=args.device,
            seconds=args.seconds,
            adaptation=args.adaptation,
            save_adaptation=args.save_adaptation,
        )
    except RecogniserUnavailableError as exc:
        raise UsageError(str(exc)) from None
