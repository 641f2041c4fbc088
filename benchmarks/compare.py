"""Set each figure of ``benchmarks/results/*.json`` against the committed results: ratios, worse ones flagged.

``python benchmarks/compare.py [--against REV] [NAME ...]`` reads every results file (or those
named: ``executive``, ``fleet``…) as it is in the working tree and as it is in ``REV`` (default
``HEAD``: the last committed results), and prints, for every number that both have, the old
value, the new one and new/old. A figure whose name says which way is better (times, ratios of
cost, overruns: lower; real-time factors, rates, speed-ups, accuracies: higher) is flagged
``WORSE`` when it moved the wrong way by more than ``--tolerance`` (default 25 %: wall-clock
figures on a shared machine vary that much). Both runs' loads are printed, since a figure taken
at load 3 is not one taken at load 0.3. The exit code is 0 either way: a regression is for a
person to read, not for a build to fail on timing.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"
SKIP = ("machine", "targets")  # not figures
HIGHER = ("realtime_factor", "speedup", "faster", "accuracy", "per_s", "robots_braked", "hz")
LOWER = ("_us", "_ms", "_s", "ratio", "overrun", "_mb", "vs_hand_rolled", "ticks_to", "median", "p99", "max")


def figures(value: Any, prefix: str = "") -> Iterator[tuple[str, float]]:
    """Every number in a results object, by its dotted path (list items by index)."""
    if isinstance(value, bool):
        return
    if isinstance(value, int | float):
        yield prefix, float(value)
    elif isinstance(value, dict):
        for key, item in value.items():
            if not prefix and key in SKIP:
                continue
            yield from figures(item, f"{prefix}.{key}" if prefix else str(key))
    elif isinstance(value, list):
        for i, item in enumerate(value):
            yield from figures(item, f"{prefix}[{i}]")


def better(path: str) -> str:
    """``higher``, ``lower`` or ``""`` (unknown) for a figure's path."""
    name = path.lower()
    if any(word in name for word in HIGHER):
        return "higher"
    if any(word in name for word in LOWER):
        return "lower"
    return ""


def committed(name: str, rev: str) -> Any:
    """The results file as committed in ``rev`` (``None`` when it is not there)."""
    relative = (RESULTS / f"{name}.json").relative_to(HERE.parent).as_posix()
    done = subprocess.run(
        ["git", "-C", str(HERE.parent), "show", f"{rev}:{relative}"],
        capture_output=True,
        text=True,
        check=False,
    )
    return json.loads(done.stdout) if done.returncode == 0 else None


def compare(name: str, rev: str, tolerance: float) -> int:
    """Print one results file's figures against ``rev``'s; return how many got worse."""
    path = RESULTS / f"{name}.json"
    new = json.loads(path.read_text(encoding="utf-8"))
    old = committed(name, rev)
    machine = new.get("machine", {})
    print(f"== {name}: now {machine.get('date', '?')} load {machine.get('load_before', '?')}", end="")
    if old is None:
        print(f"; nothing committed in {rev} to compare with")
        return 0
    then = old.get("machine", {})
    print(f"; {rev} {then.get('date', '?')} load {then.get('load_before', '?')}")
    before = dict(figures(old))
    worse = 0
    for key, value in figures(new):
        if key not in before:
            continue
        was = before[key]
        ratio = value / was if was else (1.0 if value == was else float("inf"))
        direction = better(key)
        flag = ""
        if (direction == "lower" and ratio > 1 + tolerance) or (
            direction == "higher" and ratio < 1 / (1 + tolerance)
        ):
            flag = "  WORSE"
            worse += 1
        if value != was or flag:
            print(f"  {key:60s} {was:>12.6g} -> {value:<12.6g} x{ratio:6.2f}{flag}")
    return worse


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help="results to compare (default: every results/*.json)")
    parser.add_argument(
        "--against", default="HEAD", metavar="REV", help="the commit to compare with (default HEAD)"
    )
    parser.add_argument("--tolerance", type=float, default=0.25, help="flag a move past this fraction (0.25)")
    options = parser.parse_args()
    names = options.names or sorted(p.stem for p in RESULTS.glob("*.json"))
    worse = sum(compare(name, options.against, options.tolerance) for name in names)
    print(f"{worse} figures worse by more than {options.tolerance:.0%}" if worse else "no figure got worse")
    return 0


if __name__ == "__main__":
    sys.exit(main())
