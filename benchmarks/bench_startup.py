"""Start-up: how long the first things a new user types take, wall clock; printed as JSON.

Each command runs ``REPEATS`` times as its own process (the installed ``saytree`` script of this
venv, as a user runs it): ``saytree --help``, ``saytree --version``, ``saytree parse TEXT`` and
``saytree dump TEXT``. For each, the median and the worst wall time, with the machine's load.
It also reports which heavy packages ``import executive.language`` and ``saytree --help`` load
(none of Pinocchio, Ruckig and py_trees may be among them).

Targets (issue 13): ``saytree --help`` <= 0.3 s, ``saytree parse TEXT`` <= 1.5 s, on this 2-core
machine.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
REPEATS = 7
SAYTREE = Path(sys.executable).with_name("saytree")
HEAVY = ("pinocchio", "ruckig", "py_trees", "spacy", "numpy", "mcap", "zenoh", "prompt_toolkit")
COMMANDS = {
    "help": ["--help"],
    "version": ["--version"],
    "parse": ["parse", "go to the kitchen"],
    "dump": ["dump", "go to the kitchen"],
}
TARGETS = {"help": 0.3, "parse": 1.5}


def _time(argv: list[str]) -> float:
    start = time.perf_counter()
    done = subprocess.run(argv, cwd=ROOT, capture_output=True, check=False)
    took = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(argv)} exited {done.returncode}: {done.stderr.decode()[-500:]}")
    return took


def _loaded(code: str) -> list[str]:
    """The heavy top-level packages a snippet of Python leaves in ``sys.modules``."""
    probe = f"{code}\nimport sys\nprint(' '.join(sorted({{m.split('.')[0] for m in sys.modules}})))"
    out = subprocess.run(
        [sys.executable, "-c", probe], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.split()
    return [name for name in HEAVY if name in out]


def main() -> None:
    command = [str(SAYTREE)] if SAYTREE.exists() else [sys.executable, "-m", "executive.cli"]
    results = {}
    for name, args in COMMANDS.items():
        _time([*command, *args])  # warm the file cache once
        times = [_time([*command, *args]) for _ in range(REPEATS)]
        row = {"median_s": round(statistics.median(times), 3), "max_s": round(max(times), 3)}
        if name in TARGETS:
            row["target_s"] = TARGETS[name]
            row["meets_target"] = row["median_s"] <= TARGETS[name]
        results[name] = row
    report = {
        "benchmark": "startup",
        "command": " ".join(command),
        "repeats": REPEATS,
        "cores": os.cpu_count(),
        "load_average_1min": round(os.getloadavg()[0], 2),
        "wall_s": results,
        "heavy_modules": {
            "import executive.language": _loaded("import executive.language"),
            "saytree --help (parser built)": _loaded(
                "from executive.cli import build_parser\nbuild_parser().format_help()"
            ),
        },
    }
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
