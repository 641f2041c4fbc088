"""``saytree dump TEXT --format …``: draw the tree a command compiles to."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from executive.cli.common import add_common
from executive.defaults import DRAWING_FORMATS
from executive.errors import UsageError


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add ``saytree dump``."""
    p = sub.add_parser(
        "dump",
        help="draw the tree a command compiles to",
        description="Compile a command on the scene and draw the executive's tree with it loaded.",
    )
    p.add_argument("text", nargs="+", metavar="TEXT", help="the command")
    p.add_argument("--format", "-f", choices=DRAWING_FORMATS, default="unicode")
    p.add_argument("--output", "-o", metavar="FILE", default=None, help="write to FILE (svg/png need one)")
    p.add_argument("--subtree", action="store_true", help="only the command's subtree, not the whole root")
    p.add_argument(
        "--run-for", type=float, default=0.0, metavar="S", help="tick S sim seconds first (live statuses)"
    )
    p.add_argument(
        "--depth", type=int, default=None, metavar="N", help="dot/svg/png: draw N levels, the rest as counts"
    )
    p.add_argument("--check", action="store_true", help="re-load the XML with py_trees' parser and compare")
    add_common(p, record=False)
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from executive.btcpp_xml import from_btcpp_xml, same_shape, to_btcpp_xml
    from executive.display import render
    from executive.runtime import Executive
    from executive.speech import QuietSpeaker
    from trees.registry import node_registry

    text = " ".join(args.text)
    if args.format in ("svg", "png") and args.output is None:
        raise UsageError(f"--format {args.format} is binary or large: give --output FILE")
    if args.run_for < 0:
        raise UsageError("--run-for must be ≥ 0")
    ex = Executive(scene=args.scene, robot=args.robot, speaker=QuietSpeaker())
    handle = ex.submit(text, source="dump")
    if handle.done:
        print(f"saytree dump: {text!r} is {handle.status}: {handle.message}", file=sys.stderr)
        return 1
    ex.tick()  # the command starts: its subtree is in the task slot
    ex.run_for(args.run_for)
    root = ex.root.task if args.subtree else ex.tree.root
    if args.depth is not None and args.depth < 0:
        raise UsageError("--depth must be ≥ 0")
    content = render(root, args.format, show_status=args.run_for > 0, depth=args.depth)
    if args.output is not None:
        path = Path(args.output)
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content if content.endswith("\n") else content + "\n", encoding="utf-8")
        print(f"wrote {path} ({args.format})")
    else:
        sys.stdout.write(content if isinstance(content, str) else content.decode())
        if isinstance(content, str) and not content.endswith("\n"):
            sys.stdout.write("\n")
    if args.check:
        rebuilt = from_btcpp_xml(to_btcpp_xml(root), node_registry(ex.ctx))
        differences = same_shape(root, rebuilt)
        if differences:
            print("round trip: DIFFERENT\n  " + "\n  ".join(differences), file=sys.stderr)
            return 1
        count = sum(1 for _ in root.iterate())
        print(
            f"round trip through py_trees' XML parser: same shape, names and parameters ({count} nodes)",
            file=sys.stderr,
        )
    return 0
